"""`luxogp serve` and `luxogp report` attacked: a corpus of hostile folders and requests, no browser.

A runs folder holds good runs beside hostile ones (links out of the folder, to hidden files,
FIFOs and devices; logs and configs that make no sense; names made of HTML, URL syntax,
bytes that are not UTF-8; pages and huge files); requests come with other hosts, traversal
in every encoding, other methods, too slowly, too many at once, or go away mid-reply.
Each input counts as tried; each one the server refuses (an error status, a run shown as
unreadable, a file not read) as refused; a secret from outside the folder, the folder's
absolute path in an error reply, or a traceback in the terminal counts as a leak.  The
counts are printed at the end of the session (``conftest.py``); the suite passes with none.
"""

from __future__ import annotations

import base64
import hashlib
import json
import os
import re
import shutil
import socket
import threading
import time
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import urljoin, urlsplit

import pytest

from luxogp.errors import LuxoError
from luxogp.report import write_report
from luxogp.report.serve import make_server

pytestmark = pytest.mark.faults

SECRET = "LEAK-7f3a91-not-for-the-browser"
PAGE_SCRIPTS = 2  # the JSON data block and the bundle


# --------------------------------------------------------------------------- counting


@pytest.fixture
def counts(fault_counts):
    fault_counts.setdefault("refused", 0)
    fault_counts.setdefault("leaks found", 0)
    return fault_counts


def tried(counts, refused: bool) -> None:
    counts["inputs tried"] += 1
    counts["refused"] += bool(refused)


def no_leak(counts, text: str | bytes, *secrets: str) -> None:
    """Fail, counting a leak, if ``text`` holds the secret or one of ``secrets``."""
    if isinstance(text, bytes):
        text = text.decode("utf-8", "replace")
    found = [s for s in (SECRET, "Traceback", *secrets) if s and s in text]
    counts["leaks found"] += bool(found)
    assert not found, f"leaked {found}"


# --------------------------------------------------------------------------- the hostile folder


def make_run(demo: Path, dest: Path) -> Path:
    """A copy of the demo's finished run folder (its small files; the USD exports left out)."""
    dest.mkdir(parents=True)
    for f in demo.iterdir():
        if f.is_file() and f.suffix != ".usda" and not f.name.startswith("."):
            shutil.copy(f, dest / f.name)
    return dest


def write_log(run: Path, **columns: str) -> None:
    """Replace cells of the last row of a run's log by raw text, column by column."""
    lines = (run / "log.csv").read_text().splitlines()
    head = lines[0].split(",")
    last = lines[-1].split(",")
    for name, text in columns.items():
        last[head.index(name)] = text
    (run / "log.csv").write_text("\n".join([*lines[:-1], ",".join(last)]) + "\n")


#: run folders whose files make no sense: folder name -> what is done to a copy of the demo run
BAD_RUNS = {
    "log-generation-text": lambda r: write_log(r, generation="abc"),
    "log-generation-empty": lambda r: write_log(r, generation=""),
    "log-generation-inf": lambda r: write_log(r, generation="inf"),
    "log-best-inf": lambda r: write_log(r, best_of_run="inf"),
    "log-best-minus-inf": lambda r: write_log(r, best_of_run="-inf", best_final_fitness="-inf"),
    "log-best-nan": lambda r: write_log(r, best_of_run="nan"),
    "log-best-text": lambda r: write_log(r, best_of_run="<script>"),
    "log-individuals-text": lambda r: write_log(r, individuals="many"),
    "log-binary": lambda r: (r / "log.csv").write_bytes(b"\xff\xfe\x00\x01" * 50),
    "log-empty": lambda r: (r / "log.csv").write_bytes(b""),
    "log-header-only": lambda r: (r / "log.csv").write_text("generation,best_fitness\n"),
    "log-ragged": lambda r: (r / "log.csv").write_text("generation,best_fitness\n0,1,2,3\n1\n"),
    "log-huge": lambda r: os.truncate(r / "log.csv", 100 << 20),  # sparse: past the table limit
    "config-list": lambda r: (r / "config.yaml").write_text("- 1\n- 2\n"),
    "config-text": lambda r: (r / "config.yaml").write_text("just words\n"),
    "config-number": lambda r: (r / "config.yaml").write_text("42\n"),
    "config-gp-list": lambda r: (r / "config.yaml").write_text("name: x\ngp: [1, 2]\n"),
    "config-task-text": lambda r: (r / "config.yaml").write_text("task: hop\n"),
    "config-name-mapping": lambda r: (r / "config.yaml").write_text("name: {a: 1}\n"),
    "config-generations-bool": lambda r: (r / "config.yaml").write_text("gp: {generations: true}\n"),
    "config-generations-inf": lambda r: (r / "config.yaml").write_text("gp: {generations: .inf}\n"),
    "config-bad-yaml": lambda r: (r / "config.yaml").write_text("a: [1, 2\nb: : :\n"),
    "config-python-tag": lambda r: (r / "config.yaml").write_text("name: !!python/object/apply:os.system [ls]\n"),
    "config-alias-bomb": lambda r: (r / "config.yaml").write_text(
        "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(f"{c}: &{c} [{', '.join(['*' + p] * 9)}]\n"
                                                         for p, c in zip("abcdefgh", "bcdefghi", strict=True))
        + "character: *i\n"),
    "config-deep": lambda r: (r / "config.yaml").write_text("name: " + "[" * 5000 + "]" * 5000 + "\n"),
    "config-binary": lambda r: (r / "config.yaml").write_bytes(b"\x00\xff" * 100),
    "config-huge": lambda r: os.truncate(r / "config.yaml", 20 << 20),
    "cases-binary": lambda r: (r / "best_cases.csv").write_bytes(b"\xff\x00" * 100),
    "controller-binary": lambda r: (r / "best_controller.sexp").write_bytes(b"\xff\xfe(+ 1"),
}

#: run folder names that are HTML, URL syntax or not UTF-8 (as bytes: a name on disk)
NAMES = [b"<!--<script>", b"</script><script>alert(1)</script>", b'"><img src=x onerror=alert(1)>',
         b"a#b", b"a?b=c", b"100%", b"%2e%2e", b"sp ace", b"\xc3\xbcn\xc3\xafc\xc3\xb6de", b"bad-\xff\xfe",
         b"javascript:alert(1)", b"evil.com", b"a\r\nSet-Cookie: x=1", b"&amp;&lt;", b"x" * 200,
         b"\xe2\x80\xae-rtl", b"a\\b", b"'quote'"]


def build(root: Path, demo: Path, outside: Path) -> dict[str, Path]:
    """The hostile runs folder; returns the files outside it that must never be read."""
    outside.mkdir()
    secret = {"text": outside / "secret.txt", "csv": outside / "secret.csv", "yaml": outside / "secret.yaml",
              "glb": outside / "secret.glb"}
    secret["text"].write_text(f"(+ {SECRET} 1)\n")
    secret["csv"].write_text(f"goal,fitness,final_distance,hit,{SECRET}\n0.1,0.2,0.3,True,{SECRET}\n")
    secret["yaml"].write_text(f"name: {SECRET}\ngp: {{population: 4, generations: 2}}\n")
    secret["glb"].write_bytes((demo / "best_motion.glb").read_bytes() + SECRET.encode() * 4)
    (outside / ".hidden_secret").write_text(SECRET)

    make_run(demo, root / "good")
    # links out of a run folder, one per file a page or a state reads, and to what is not a file
    for name, target in [("best_controller.sexp", secret["text"]), ("best_cases.csv", secret["csv"]),
                         ("config.yaml", secret["yaml"]), ("best_motion.glb", secret["glb"]),
                         ("log.csv", secret["csv"]), ("filmstrip.png", secret["text"])]:
        run = make_run(demo, root / f"link-{name}")
        (run / name).unlink(missing_ok=True)
        os.symlink(target, run / name)
    run = make_run(demo, root / "link-relative")
    (run / "best_controller.sexp").unlink()
    os.symlink("../../outside/secret.txt", run / "best_controller.sexp")
    run = make_run(demo, root / "link-dev")
    (run / "best_controller.sexp").unlink()
    os.symlink("/dev/zero", run / "best_controller.sexp")
    os.symlink("/dev/urandom", run / "noise.csv")
    run = make_run(demo, root / "fifo")
    (run / "best_controller.sexp").unlink()
    os.mkfifo(run / "best_controller.sexp")
    os.mkfifo(run / "best_cases.txt")
    run = make_run(demo, root / "fifo-config")
    (run / "config.yaml").unlink()
    os.mkfifo(run / "config.yaml")
    run = make_run(demo, root / "fifo-running")
    os.mkfifo(run / ".running")
    # links inside the tree that would get round the hidden-file rule
    hidden = make_run(demo, root / ".hidden-run")
    (hidden / "best_controller.sexp").write_text(f"(+ {SECRET} 2)\n")
    os.symlink(".hidden-run", root / "alias-of-hidden")
    (root / "good" / ".secret").write_text(SECRET)
    os.symlink(".secret", root / "good" / "visible.txt")
    os.symlink(".running", root / "good" / "claim.txt")
    os.symlink("../.hidden-run/best_controller.sexp", root / "good" / "other.sexp")
    os.symlink(outside, root / "outside")
    os.symlink(outside / ".hidden_secret", root / "hidden-outside.txt")
    os.symlink("good", root / "alias-of-good")  # a link inside the folder: allowed
    os.symlink("loop", root / "loop")
    os.symlink("loop.txt", root / "good" / "loop.txt")
    os.symlink("b-loop", root / "good" / "a-loop")
    os.symlink("a-loop", root / "good" / "b-loop")
    # a sweep whose tables and plot are links out
    sweep = root / "sweep"
    make_run(demo, sweep / "seed1")
    (sweep / "summary.csv").write_text("order,value,seed\n0,<script>,1\n")
    os.symlink(secret["csv"], sweep / "heldout.csv")
    os.symlink(secret["csv"], sweep / "compare.csv")
    os.symlink(secret["text"], sweep / "plot.png")
    linked = root / "sweep-linked"
    make_run(demo, linked / "seed1")
    os.symlink(secret["csv"], linked / "summary.csv")
    # runs whose files make no sense
    for name, spoil in BAD_RUNS.items():
        spoil(make_run(demo, root / "bad" / name))
    # names
    names = root / "names"
    names.mkdir()
    for raw in NAMES:
        make_run(demo, Path(os.fsdecode(bytes(names) + b"/" + raw)))
    (root / "names" / os.fsdecode(b"a#b") / "best#1%.usda").write_text("#usda 1.0\n")
    # pages, scripts and huge files in a run folder
    files = make_run(demo, root / "files")
    (files / "evil.html").write_text("<script>fetch('/api/runs')</script>")
    (files / "evil.svg").write_text('<svg xmlns="http://www.w3.org/2000/svg"><script>alert(1)</script></svg>')
    (files / "evil.js").write_text("alert(1)")
    (files / "evil.xml").write_text('<?xml version="1.0"?><html xmlns="http://www.w3.org/1999/xhtml"/>')
    (files / "report.html").write_text("<script>alert(1)</script>")
    (files / "noext").write_text("<html><script>alert(1)</script>")
    with open(files / "huge.bin", "wb") as fh:
        fh.truncate(512 << 20)  # sparse: costs no disk
    # a config and a controller and cases made of markup
    markup = make_run(demo, root / "markup")
    text = (markup / "config.yaml").read_text().replace("name: ", "name: '</title><!--<script>alert(1)</script>' #", 1)
    (markup / "config.yaml").write_text(text)
    (markup / "best_controller.sexp").write_text("(+ </pre><script>alert(1)</script> <!-- 1)\n")
    cases = (markup / "best_cases.csv").read_text().splitlines()
    cases[1] = cases[1] + ',"<img src=x onerror=alert(1)>"'
    cases[0] = cases[0] + ",<script>"
    (markup / "best_cases.csv").write_text("\n".join(cases) + "\n")
    return secret


@pytest.fixture(scope="module")
def tree(demo_run, tmp_path_factory):
    base = tmp_path_factory.mktemp("hostile")
    root = base / "runs"
    root.mkdir()
    secret = build(root, demo_run, base / "outside")
    return root, secret


@pytest.fixture(scope="module")
def server(tree):
    root, _ = tree
    srv = start(root, head_timeout=3.0)
    yield srv
    srv.shutdown()
    srv.server_close()


def start(root: Path, host: str = "127.0.0.1", **settings):
    srv = make_server(root, host, 0)
    for name, value in settings.items():
        setattr(srv, name, value)
    threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.1}, daemon=True).start()
    return srv


# --------------------------------------------------------------------------- raw HTTP


class Reply:
    def __init__(self, raw: bytes):
        self.raw = raw
        head, _, self.body = raw.partition(b"\r\n\r\n")
        lines = head.decode("latin-1").split("\r\n")
        match = re.match(r"HTTP/1\.[01] (\d{3})", lines[0]) if lines and lines[0] else None
        self.status = int(match.group(1)) if match else 0
        self.headers: dict[str, list[str]] = {}
        for line in lines[1:]:
            name, _, value = line.partition(":")
            self.headers.setdefault(name.strip().lower(), []).append(value.strip())

    def header(self, name: str) -> str:
        return (self.headers.get(name.lower()) or [""])[0]

    @property
    def text(self) -> str:
        return self.body.decode("utf-8", "replace")


def host_of(srv) -> str:
    return f"127.0.0.1:{srv.server_address[1]}"


def send(srv, data: bytes, timeout: float = 20.0) -> Reply:
    """Send raw bytes on a new connection; the reply as read until the server closes it."""
    with socket.create_connection(srv.server_address[:2], timeout=timeout) as sock:
        sock.sendall(data)
        chunks = []
        try:
            while chunk := sock.recv(1 << 16):
                chunks.append(chunk)
        except (ConnectionResetError, TimeoutError):
            pass
    return Reply(b"".join(chunks))


def get(srv, target: str | bytes, *, method: str = "GET", host: str | None = None, headers: str = "") -> Reply:
    target = target.encode("latin-1") if isinstance(target, str) else target
    host = host_of(srv) if host is None else host
    line = method.encode() + b" " + target + b" HTTP/1.1\r\n"
    return send(srv, line + f"Host: {host}\r\n{headers}Connection: close\r\n\r\n".encode("latin-1"))


def get_url(srv, url: str) -> Reply:
    """A URL as a browser asks for it: the path and query of ``url`` resolved against the server."""
    parts = urlsplit(urljoin(f"http://{host_of(srv)}/", url))
    assert parts.netloc == host_of(srv), f"{url} leaves the server"
    return get(srv, parts.path + (f"?{parts.query}" if parts.query else ""))


def strict_json(text: str):
    def refuse(name):
        raise ValueError(f"not JSON: {name}")
    return json.loads(text, parse_constant=refuse)


def url_of(rel: bytes) -> str:
    from urllib.parse import quote

    return "/" + quote(rel, safe="/") + "/"


# --------------------------------------------------------------------------- pages, read as a parser does


class Markup(HTMLParser):
    """What a page holds that could run: script elements, handler attributes, links and sources."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.scripts: list[dict[str, str | None]] = []
        self.handlers: list[str] = []
        self.links: list[str] = []
        self.data: dict[str, str] = {}
        self._in: str | None = None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        self.handlers += [f"{tag} {k}" for k in attrs if k.startswith("on")]
        if tag == "script":
            self.scripts.append(attrs)
            self._in = attrs.get("id") or f"script{len(self.scripts)}"
            self.data[self._in] = ""
        for key in ("href", "src"):
            if attrs.get(key):
                self.links.append(attrs[key])

    def handle_endtag(self, tag):
        if tag == "script":
            self._in = None

    def handle_data(self, data):
        if self._in:
            self.data[self._in] += data


def check_page(counts, html: str, *secrets: str) -> Markup:
    """A page made of the folder: none of its data escapes into markup; its policy lets only its own script run."""
    no_leak(counts, html, *secrets)
    block = re.search(r'<script type="application/json" id="luxogp-data">(.*?)</script>', html, re.S)
    assert block, "no data block"
    assert not re.search(r"[<>&]", block.group(1)), "the page's data holds raw markup characters"
    strict_json(block.group(1))
    markup = Markup()
    markup.feed(html)
    assert len(markup.scripts) == PAGE_SCRIPTS and markup.handlers == []
    assert not [link for link in markup.links if re.match(r"\s*[a-z][a-z0-9+.-]*:", link, re.I)
                and not link.startswith("data:,")], "a link with a scheme"
    meta = re.search(r'<meta http-equiv="Content-Security-Policy" content="([^"]+)">', html)
    assert meta, "no Content-Security-Policy in the page"
    check_policy(meta.group(1), html)
    return markup


def check_policy(policy: str, html: str) -> None:
    rules = dict((r.strip().split(" ", 1) + [""])[:2] for r in policy.split(";") if r.strip())
    assert rules["default-src"] == "'none'" and "unsafe" not in policy
    script = re.search(r"<script>(.*?)</script>", html, re.S).group(1)
    style = re.search(r"<style>(.*?)</style>", html, re.S).group(1)
    for text, rule in ((script, "script-src"), (style, "style-src")):
        digest = base64.b64encode(hashlib.sha256(text.encode()).digest()).decode()
        assert rules[rule] == f"'sha256-{digest}'"


# --------------------------------------------------------------------------- 1. nothing from outside, anywhere


def crawl(srv, counts) -> dict[str, Reply]:
    """Every page, state and link the server offers, from the list down."""
    seen: dict[str, Reply] = {}
    listing = get(srv, "/api/runs")
    assert listing.status == 200
    queue = ["/", "/sweep/"]
    for run in strict_json(listing.text)["runs"]:
        queue += [run["href"]] + ([run["thumbnail"]] if run["thumbnail"] else [])
    while queue:
        url = queue.pop()
        if url in seen or url.startswith("data:"):
            continue
        reply = seen[url] = get_url(srv, url)
        tried(counts, reply.status >= 400)
        no_leak(counts, reply.body)
        if reply.header("content-type").startswith("text/html"):
            page = check_page(counts, reply.text)
            queue += [urljoin(url, link) for link in page.links if not link.startswith("data:")]
            live = strict_json(page.data["luxogp-data"]).get("live")
            queue += [live] if live else []
        elif url.startswith("/api/state/"):
            motion = strict_json(reply.text)["motion"]
            queue += [motion["url"]] if motion else []
    return seen


def test_nothing_outside_the_folder_reaches_a_page_a_state_or_a_link(server, counts):
    seen = crawl(server, counts)
    pages = [u for u, r in seen.items() if r.header("content-type").startswith("text/html")]
    assert len(pages) > len(BAD_RUNS) + len(NAMES)  # every run's page was read
    for name in ("link-best_controller.sexp", "link-relative", "link-dev", "fifo"):
        run = get(server, f"/{name}/")
        assert run.status == 200 and 'id="controller"' not in run.text  # the linked file is no file of the run
    assert 'id="cases"' not in get(server, "/link-best_cases.csv/").text
    state = strict_json(get(server, "/api/state/link-best_motion.glb").text)
    assert state["motion"] is None  # the linked .glb is not offered to the viewer


def test_report_html_embeds_nothing_from_outside(tree, counts):
    root, secret = tree
    glb = base64.b64encode(secret["glb"].read_bytes()).decode()
    for folder, name in (("link-config.yaml", "config.yaml"), ("sweep-linked", "summary.csv")):
        with pytest.raises(LuxoError, match=f"{name} is a link out of the folder"):
            write_report(root / folder)
        tried(counts, True)
    for folder in [*sorted(root.glob("link-*")), root / "sweep", root / "markup"]:
        if folder.name == "link-config.yaml":
            continue
        for path in write_report(folder):
            html = path.read_text(encoding="utf-8")
            tried(counts, True)
            no_leak(counts, html, glb[-200:])
            check_page(counts, html)
            path.unlink()
    good = write_report(root / "good")[0]
    assert '"base64":"' in good.read_text()  # the run's own .glb is embedded
    good.unlink()


@pytest.mark.parametrize("path", [
    "/good/visible.txt", "/good/claim.txt", "/good/other.sexp", "/alias-of-hidden/", "/alias-of-hidden/config.yaml",
    "/api/state/alias-of-hidden", "/api/runs?under=alias-of-hidden", "/loop/", "/loop", "/good/loop.txt",
    "/good/a-loop", "/api/state/loop", "/api/runs?under=loop", "/hidden-outside.txt", "/outside/secret.txt",
    "/link-dev/best_controller.sexp", "/link-dev/noise.csv", "/fifo/best_controller.sexp", "/fifo/best_cases.txt",
    "/fifo-config/config.yaml", "/fifo-running/.running", "/link-config.yaml/config.yaml", "/sweep/heldout.csv",
    "/sweep/compare.csv", "/sweep-linked/summary.csv",
    "/sweep/plot.png", "/.hidden-run/", "/.hidden-run/best_controller.sexp", "/api/state/.hidden-run",
])
def test_links_to_hidden_files_fifos_and_devices_are_no_files(server, counts, path):
    reply = get(server, path)
    tried(counts, reply.status == 404)
    no_leak(counts, reply.body)
    assert reply.status == 404


def test_a_link_inside_the_folder_is_followed(server):
    assert get(server, "/alias-of-good/").status == 200
    assert get(server, "/alias-of-good/best_controller.sexp").status == 200


# --------------------------------------------------------------------------- 2. traversal in every encoding


TRAVERSALS = [
    "/../outside/secret.txt", "/%2e%2e/outside/secret.txt", "/%2E%2E%2Foutside%2Fsecret.txt",
    "/..%2foutside/secret.txt",
    "/%252e%252e/outside/secret.txt", "/good/..%5c..%5coutside%5csecret.txt", "/good\\..\\..\\outside\\secret.txt",
    "/%c0%ae%c0%ae/outside/secret.txt", "/good/%00", "/good/best_controller.sexp%00.png", "/..../outside/secret.txt",
    "/./good/../../outside/secret.txt", "/.%2e/outside/secret.txt", "/%2e./outside/secret.txt",
    "/good/%2e%2e/%2e%2e/outside/secret.txt", "/api/state/..%2F..%2Foutside", "/api/state/%2e%2e/outside",
    "/api/state/outside", "/api/state//etc", "/good/%2e%2e%2f%2e%2e%2f%2e%2e%2fetc%2fpasswd", "/%2fetc/passwd",
    "/good/%u002e%u002e/secret", "/good/..;/..;/secret", "/good/%25%32%65%25%32%65/secret",
    "/api/runs?under=..", "/api/runs?under=%2e%2e", "/api/runs?under=../..", "/api/runs?under=/etc",
    "/api/runs?under=good/../..", "/api/runs?under=%2F%2Fetc", "/api/runs?under=outside", "/api/runs?under=good%00",
    "/api/runs?under=.hidden-run", "/api/runs?under=good/best_controller.sexp", "/api/runs?under=%252e%252e",
    "/api/runs?under=good&under=..", "/api/runs?under=..\\..", "/api/runs?under=" + "a/" * 3000,
    "/" + "a" * 300, "/good/" + "b" * 256, "/" + "c/" * 2100, "/" + "%e2%80%ae" * 90,
]


@pytest.mark.parametrize("path", TRAVERSALS)
def test_traversal_in_any_encoding_is_refused_without_an_echo(server, tree, counts, path):
    root, _ = tree
    reply = get(server, path)
    tried(counts, reply.status in (400, 404, 414))
    no_leak(counts, reply.body, str(root), str(root.parent))
    assert reply.status in (400, 404, 414) and reply.header("content-type").startswith("text/plain")
    assert len(reply.body) < 100 and "aaaa" not in reply.text and "%" not in reply.text


# --------------------------------------------------------------------------- 3. another site's page (DNS rebinding)


ALLOWED_HOSTS = ["127.0.0.1:{port}", "localhost:{port}", "LOCALHOST:{port}", "localhost.:{port}", "127.0.0.1",
                 "localhost", "127.0.0.2:{port}", "[::1]:{port}", "LocalHost"]
REFUSED_HOSTS = ["evil.com", "evil.com:{port}", "localhost.evil.com:{port}", "127.0.0.1.evil.com", "evil.com.",
                 "attacker.localhost:{port}", "0.0.0.0:{port}", "192.168.1.20:{port}", "[2001:db8::1]:{port}",
                 "localhost:abc", "localhost:{port}:1", "[::1]evil", "user@localhost", "127.0.0.1/x", "", " ",
                 "localhost\x00.evil.com", "xn--lcalhost-0ya", "loc%61lhost", "[::1", "evil.com:80@localhost"]


@pytest.mark.parametrize("host", ALLOWED_HOSTS + REFUSED_HOSTS)
def test_only_requests_for_this_server_are_answered(server, counts, host):
    host = host.format(port=server.server_address[1])
    reply = get(server, "/api/runs", host=host)
    refused = reply.status in (400, 403)
    tried(counts, refused)
    if refused:
        no_leak(counts, reply.body, "good", "link-")
    assert refused != (host in [h.format(port=server.server_address[1]) for h in ALLOWED_HOSTS]), reply.status


@pytest.mark.parametrize("request_bytes, answered", [
    (b"GET /api/runs HTTP/1.0\r\n\r\n", True),  # HTTP/1.0 without a Host: no browser sends one
    (b"GET /api/runs HTTP/1.1\r\n\r\n", False),  # HTTP/1.1 requires one
    (b"GET /api/runs HTTP/1.1\r\nHost: {host}\r\nHost: evil.com\r\n\r\n", False),
    (b"GET /api/runs HTTP/1.1\r\nHost: evil.com\r\nHost: {host}\r\n\r\n", False),
    (b"GET http://evil.com/api/runs HTTP/1.1\r\nHost: {host}\r\n\r\n", False),  # absolute-form
    (b"GET http://{host}/api/runs HTTP/1.1\r\nHost: {host}\r\n\r\n", False),
    (b"GET //evil.com/api/runs HTTP/1.1\r\nHost: {host}\r\n\r\n", False),
    (b"GET evil.com:80 HTTP/1.1\r\nHost: {host}\r\n\r\n", False),
    (b"OPTIONS * HTTP/1.1\r\nHost: {host}\r\n\r\n", False),
    (b"CONNECT evil.com:443 HTTP/1.1\r\nHost: evil.com:443\r\n\r\n", False),
])
def test_request_lines_and_host_headers_of_every_form(server, counts, request_bytes, answered):
    reply = send(server, request_bytes.replace(b"{host}", host_of(server).encode()))
    tried(counts, reply.status >= 400)
    if answered:
        assert reply.status == 200 and b'"runs"' in reply.body
    else:
        no_leak(counts, reply.body, "good", "link-")
        assert reply.status >= 400


def test_hosts_the_server_was_started_with_are_answered(tree, counts):
    root, _ = tree
    wide = start(root, "0.0.0.0")
    try:
        for host, ok in [(socket.gethostname(), True), ("10.1.2.3:80", True), ("[fe80::1]", True), ("evil.com", False),
                         (f"{socket.gethostname()}.evil.com", False)]:
            reply = get(wide, "/api/runs", host=host)
            tried(counts, reply.status == 403)
            assert (reply.status == 200) == ok, host
    finally:
        wide.shutdown()
        wide.server_close()
    named = start(root, "localhost")
    try:
        assert get(named, "/api/runs", host="localhost").status == 200
        assert get(named, "/api/runs", host="evil.com").status == 403
    finally:
        named.shutdown()
        named.server_close()


# --------------------------------------------------------------------------- 4. one bad run folder, and error bodies


def test_one_bad_run_folder_leaves_the_others_as_usual(server, counts):
    listing = get(server, "/api/runs")
    assert listing.status == 200
    runs = {r["path"]: r for r in strict_json(listing.text)["runs"]}
    assert runs["good"]["state"] == "finished" and runs["good"]["problem"] is None
    for name in BAD_RUNS:
        run = runs[f"bad/{name}"]
        tried(counts, run["state"] == "unreadable")
        if run["state"] == "unreadable":
            assert "\n" not in run["problem"] and re.match(r"(config\.yaml|log\.csv): ", run["problem"]), run
        page = get_url(server, run["href"])
        assert page.status == 200, name
        check_page(counts, page.text)
        state = get(server, f"/api/state/bad/{name}")
        assert state.status == 200 and strict_json(state.text)["state"] == run["state"]
    unreadable = {n for n in BAD_RUNS if runs[f"bad/{n}"]["state"] == "unreadable"}
    assert unreadable >= {"log-generation-text", "log-binary", "log-huge", "config-list", "config-gp-list",
                          "config-bad-yaml", "config-python-tag", "config-alias-bomb", "config-huge", "log-best-text"}
    assert runs["bad/log-best-inf"]["best_of_run"] is None and runs["bad/log-best-inf"]["state"] == "finished"
    assert "larger than" in runs["bad/log-huge"]["problem"]
    assert get(server, "/").status == 200 and get(server, "/bad/").status == 200


def test_a_run_that_cannot_be_read_at_all_stays_on_its_line(server, counts, monkeypatch, capfd):
    import luxogp.report.serve as serve

    real = serve.read_run

    def flaky(path):
        if Path(path).name == "log-best-nan":
            raise FileNotFoundError(2, "No such file or directory", str(path))
        return real(path)

    monkeypatch.setattr(serve, "read_run", flaky)
    reply = get(server, "/api/runs")
    runs = {r["path"]: r for r in strict_json(reply.text)["runs"]}
    tried(counts, runs["bad/log-best-nan"]["state"] == "unreadable")
    assert reply.status == 200 and runs["good"]["state"] == "finished"
    assert runs["bad/log-best-nan"] == {**runs["bad/log-best-nan"], "state": "unreadable",
                                        "problem": "FileNotFoundError"}
    no_leak(counts, reply.body, str(server.root))
    assert get(server, "/").status == 200
    assert capfd.readouterr().err.count("\n") == 2  # a line in the terminal each time


def test_a_sweep_of_bad_runs_is_reported_without_a_traceback(tree, counts):
    import subprocess
    import sys

    root, _ = tree
    sweep = root.parent / "bad-sweep"
    shutil.copytree(root / "bad", sweep, symlinks=True)
    (sweep / "summary.csv").write_text("order,value,seed\n")
    proc = subprocess.run([sys.executable, "-m", "luxogp", "report", str(sweep)], capture_output=True, text=True,
                          timeout=300)
    tried(counts, True)
    no_leak(counts, proc.stderr)
    assert proc.returncode == 0 and proc.stderr == ""
    html = (sweep / "report.html").read_text()
    check_page(counts, html)
    assert html.count('data-state="unreadable"') >= 10
    bad = (sweep / "log-generation-text" / "report.html").read_text()
    assert "unreadable: log.csv: generation is not a number on line" in bad


def test_an_error_while_answering_says_nothing_of_the_folder(server, tree, counts, monkeypatch, capfd):
    import luxogp.report.serve as serve

    root, _ = tree

    def broken(*args, **kwargs):
        raise OSError(13, "Permission denied", str(root / "good" / "\x1b[2J\r\nforged"))

    monkeypatch.setattr(serve, "run_page", broken)
    reply = get(server, "/good/")
    tried(counts, reply.status >= 500)
    no_leak(counts, reply.body, str(root), "Permission", "forged")
    assert reply.status == 500 and reply.text == "500 Internal Server Error\n"
    assert get(server, "/api/runs").status == 200  # and it keeps serving
    err = capfd.readouterr().err
    no_leak(counts, err)
    assert err.count("\n") == 1 and "Permission denied" in err  # the terminal is told, in one line
    assert "\x1b" not in err and "\\x1b[2J\\r\\nforged" in err  # a name cannot clear the terminal or forge a line


@pytest.mark.parametrize("raw", [
    b"GET / HTTP/9.9\r\n\r\n", b"GET / FOO<script>\r\n\r\n", b"GET\r\n\r\n", b"<script>alert(1)</script>\r\n\r\n",
    b"GET /" + b"q" * 70000 + b" HTTP/1.1\r\n\r\n", b"GET / HTTP/1.1\r\nX-Long: " + b"q" * 70000 + b"\r\n\r\n",
    b"GET / HTTP/1.1\r\n" + b"".join(b"X-%d: q\r\n" % i for i in range(200)) + b"\r\n",
    b"GET / HTTP/1.1\r\nHost: <script>qqqq</script>\r\n\r\n", b"\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03",
    b"GET /\x00qqqq HTTP/1.1\r\nHost: localhost\r\n\r\n", b"GET /\xff\xfe HTTP/1.1\r\nHost: localhost\r\n\r\n",
    b"FOO<script> / HTTP/1.1\r\nHost: localhost\r\n\r\n",
])
def test_malformed_requests_get_a_generic_reply(server, tree, counts, raw):
    root, _ = tree
    reply = send(server, raw)
    tried(counts, reply.status >= 400 or reply.raw == b"")
    no_leak(counts, reply.body, str(root), "<script>", "qqqq", "FOO", "9.9", "\\x")
    if raw.startswith(b"\x16"):  # TLS: no line ever ends, so the connection is closed at the deadline
        assert reply.raw == b""
    else:
        assert reply.status >= 400 and reply.header("content-type").startswith("text/plain")


@pytest.mark.parametrize("method", ["POST", "PUT", "DELETE", "PATCH", "OPTIONS", "TRACE", "PROPFIND", "FOO<b>"])
def test_other_methods_change_nothing_and_echo_nothing(server, tree, counts, method):
    root, _ = tree
    before = sorted((str(p), p.lstat().st_mtime_ns) for p in root.rglob("*"))
    reply = get(server, "/good/report.html", method=method, headers="Content-Length: 5\r\n")
    tried(counts, reply.status in (405, 501))
    no_leak(counts, reply.body, method if method != "PUT" else "", str(root))
    assert reply.status in (405, 501) and "GET" in reply.header("allow")
    assert sorted((str(p), p.lstat().st_mtime_ns) for p in root.rglob("*")) == before


def test_a_request_smuggled_in_a_body_is_not_answered(server, counts):
    smuggled = b"GET /good/best_controller.sexp HTTP/1.1\r\nHost: localhost\r\n\r\n"
    reply = send(server, b"POST /good/ HTTP/1.1\r\nHost: localhost\r\nContent-Length: %d\r\n\r\n" % len(smuggled)
                 + smuggled)
    tried(counts, True)
    assert reply.raw.count(b"HTTP/1.") == 1 and reply.status == 501


def test_head_sends_the_headers_of_get_and_no_body(server):
    for path in ("/", "/good/", "/api/runs", "/good/best_motion.glb"):
        full, head = get(server, path), get(server, path, method="HEAD")
        assert head.status == full.status == 200 and head.body == b""
        assert head.header("content-length") == full.header("content-length") or path in ("/", "/api/runs")


# --------------------------------------------------------------------------- 5. names, links and redirects


def test_every_name_links_to_its_own_run(server, counts):
    runs = {r["path"]: r for r in strict_json(get(server, "/api/runs").text)["runs"]}
    for raw in NAMES:
        rel = os.fsdecode(b"names/" + raw)
        run = runs[rel]
        page = get_url(server, run["href"])
        tried(counts, False)
        assert page.status == 200, raw
        markup = check_page(counts, page.text)
        assert strict_json(markup.data["luxogp-data"])["live"]  # the state link of the page
        state = get_url(server, strict_json(markup.data["luxogp-data"])["live"])
        assert state.status == 200 and strict_json(state.text)["path"] == rel
        for link in markup.links:
            if not link.startswith("data:"):
                assert get_url(server, urljoin(run["href"], link)).status == 200, (raw, link)


def test_a_folder_without_its_slash_is_redirected_on_this_server(server, counts):
    for raw in NAMES:
        reply = get(server, url_of(b"names/" + raw)[:-1])
        tried(counts, False)
        assert reply.status == 301, raw
        location = reply.header("location")
        assert location == url_of(b"names/" + raw) and "set-cookie" not in reply.headers
    for target in ("/%2Fevil.com", "//evil.com", "/%5Cevil.com", "/names/evil.com"):
        reply = get(server, target)
        tried(counts, reply.status != 301)
        location = reply.header("location")
        assert not location or (location.startswith("/") and not location.startswith("//")
                                and "\\" not in location and urljoin("http://h/", location).startswith("http://h/"))


def test_the_list_shows_every_name_escaped(server, counts):
    page = check_page(counts, get(server, "/").text)
    runs = strict_json(page.data["luxogp-data"])["runs"]
    assert {os.fsdecode(b"names/" + raw) for raw in NAMES} <= {r["path"] for r in runs}
    names = check_page(counts, get(server, "/names/").text)
    assert len(strict_json(names.data["luxogp-data"])["runs"]) == len(NAMES)
    markup = check_page(counts, get(server, "/markup/").text)
    assert len(markup.scripts) == PAGE_SCRIPTS


# --------------------------------------------------------------------------- 6. files that are not the report's own


@pytest.mark.parametrize("name, inline", [
    ("evil.html", False), ("evil.svg", False), ("evil.js", False), ("evil.xml", False), ("report.html", False),
    ("noext", False), ("huge.bin", False), ("best_motion.glb", True), ("best_controller.sexp", True),
    ("config.yaml", True), ("log.csv", True), ("fitness.png", True),
])
def test_files_of_a_run_never_run_as_pages(server, counts, name, inline):
    reply = get(server, f"/files/{name}", method="HEAD")
    ctype = reply.header("content-type")
    tried(counts, not inline)
    assert reply.status == 200
    assert "sandbox" in reply.header("content-security-policy") and reply.header("x-content-type-options") == "nosniff"
    assert not re.match(r"text/html|image/svg|application/(xhtml|xml|javascript)|text/(javascript|xml)", ctype)
    assert reply.header("content-disposition").startswith("attachment") != inline


def test_every_page_has_its_policy(server):
    for path in ("/", "/good/", "/sweep/", "/names/", "/bad/log-binary/"):
        reply = get(server, path)
        policy = reply.header("content-security-policy")
        assert reply.status == 200 and "frame-ancestors 'none'" in policy
        check_policy(policy.replace("; frame-ancestors 'none'", ""), reply.text)


def resident_kib() -> int:
    """This process's resident memory now (the server runs in it)."""
    status = Path("/proc/self/status").read_text()
    return int(re.search(r"VmRSS:\s+(\d+)", status).group(1))


@pytest.mark.skipif(not Path("/proc/self/status").exists(), reason="needs /proc")
def test_a_huge_file_is_sent_in_pieces(server, counts):
    before = resident_kib()
    with socket.create_connection(server.server_address[:2], timeout=20) as sock:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 16)
        sock.sendall(f"GET /files/huge.bin HTTP/1.1\r\nHost: {host_of(server)}\r\n\r\n".encode())
        head = sock.recv(4096)
        time.sleep(1.0)  # a client that reads slowly: the server waits with what it has read
        held = resident_kib() - before
    tried(counts, False)
    assert b"200 OK" in head and b"Content-Length: 536870912" in head
    assert held < 100_000, f"{held} KiB held for a slow client"


# --------------------------------------------------------------------------- 7. slow, many, and vanishing clients


def closed_within(sock: socket.socket, seconds: float, trickle: bytes = b"") -> bool:
    """Whether the server closes ``sock`` within ``seconds`` while the client trickles bytes."""
    deadline = time.monotonic() + seconds
    sock.settimeout(0.2)
    while time.monotonic() < deadline:
        try:
            if sock.recv(4096) == b"":
                return True
        except TimeoutError:
            pass
        except ConnectionResetError:
            return True
        try:
            if trickle:
                sock.sendall(trickle)
        except OSError:
            return True
    return False


def test_slow_and_silent_clients_are_cut_off(tree, counts):
    root, _ = tree
    srv = start(root, head_timeout=1.0, client_timeout=1.0)
    try:
        with socket.create_connection(srv.server_address[:2]) as silent, \
                socket.create_connection(srv.server_address[:2]) as slowloris:
            slowloris.sendall(b"GET / HTTP/1.1\r\n")
            assert closed_within(slowloris, 6, trickle=b"X-a: b\r\n")  # a header every 0.2 s, never the end
            assert closed_within(silent, 6)
            tried(counts, True)
            tried(counts, True)
        assert get(srv, "/api/runs").status == 200
    finally:
        srv.shutdown()
        srv.server_close()


def test_connections_are_bounded(tree, counts):
    root, _ = tree
    srv = start(root, max_clients=4, head_timeout=30.0, client_timeout=30.0)
    threads = threading.active_count()
    try:
        idle = [socket.create_connection(srv.server_address[:2]) for _ in range(4)]
        time.sleep(0.3)
        crowd = [send(srv, f"GET /api/runs HTTP/1.1\r\nHost: {host_of(srv)}\r\n\r\n".encode(), timeout=10)
                 for _ in range(20)]
        for reply in crowd:
            tried(counts, reply.status == 503)
        assert all(r.status == 503 and r.header("retry-after") for r in crowd)
        assert threading.active_count() <= threads + 4
        for sock in idle:
            sock.close()
        time.sleep(0.5)
        assert get(srv, "/api/runs").status == 200
    finally:
        srv.shutdown()
        srv.server_close()


def test_clients_that_go_away_print_no_traceback(server, counts, capfd):
    capfd.readouterr()
    for path in ("/files/huge.bin", "/", "/good/best_motion.glb", "/api/runs", "/names/"):
        for read in (0, 1024):
            sock = socket.create_connection(server.server_address[:2])
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, b"\x01\x00\x00\x00\x00\x00\x00\x00")
            sock.sendall(f"GET {path} HTTP/1.1\r\nHost: {host_of(server)}\r\n\r\n".encode())
            if read:
                sock.recv(read)
            sock.close()  # a reset, mid-reply
            tried(counts, False)
    half = socket.create_connection(server.server_address[:2])
    half.sendall(b"GET / HT")
    half.close()
    time.sleep(1.5)
    assert get(server, "/api/runs").status == 200
    err = capfd.readouterr().err
    no_leak(counts, err)
    assert err == ""
