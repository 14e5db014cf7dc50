"""``luxogp serve``: the runs under a folder, in the browser, as they run.

A small HTTP server on loopback (by default) that only reads: ``/`` lists the runs with their
state, generation, best fitness and a thumbnail; ``/<run>/`` is the run's report, made from the
folder as it is now, which polls ``/api/state/<run>`` and redraws as generations finish;
``/<run>/<file>`` is a file of the folder.

What it promises: nothing outside the folder is read, served or embedded (no ``..``, no hidden
files, no symbolic link that leads out of the folder or to a hidden file, a FIFO or a device,
checked on the path with its links resolved); it answers only requests addressed to it by a
name it was started with (a ``Host`` allow-list against DNS rebinding); its error replies say
nothing about the folder; one bad run folder shows as ``unreadable`` and the others as usual;
a slow or vanished client costs at most one of a bounded number of threads for a bounded time.
"""

from __future__ import annotations

import contextlib
import ipaddress
import json
import os
import socket
import stat
import sys
import threading
import time
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any
from urllib.parse import parse_qs, unquote_to_bytes

from luxogp.errors import LuxoError
from luxogp.report.folder import RunFolder, find_runs, inside, is_run_folder, is_sweep_folder, read_run, when
from luxogp.report.page import index_page, policy, run_page, sweep_page, url_path
from luxogp.results.folder import PREVIEW

API_RUNS = "/api/runs"
API_STATE = "/api/state/"
#: the types of the files a report shows or reads itself; any other file is sent as a download
OWN_TYPES = {".glb": "model/gltf-binary", ".gltf": "model/gltf+json", ".png": "image/png", ".gif": "image/gif",
             ".jpg": "image/jpeg", ".jpeg": "image/jpeg", ".webp": "image/webp", ".csv": "text/csv",
             ".json": "application/json", ".sexp": "text/plain", ".yaml": "text/plain", ".yml": "text/plain",
             ".usda": "text/plain", ".txt": "text/plain", ".log": "text/plain", ".md": "text/plain"}
#: what a file of a run folder may do when opened on its own: nothing
FILE_POLICY = "default-src 'none'; sandbox; frame-ancestors 'none'"
NAME_MAX = 255  # bytes in one path segment, as on Linux and macOS
PATH_MAX = 4096
CHUNK = 1 << 16


class RunsServer(ThreadingHTTPServer):
    """The server of ``luxogp serve``: at most ``max_clients`` connections at once, each with deadlines."""

    daemon_threads = True
    request_queue_size = 64
    #: seconds a client has to send a request's line and headers (a slowloris client is cut off)
    head_timeout = 20.0
    #: seconds a read or write of a connection may stall
    client_timeout = 20.0
    max_clients = 32
    #: the class that answers its requests (None: :class:`Handler`, defined below)
    handler: type | None = None

    def __init__(self, root: Path, address: tuple[str, int], host: str | None = None) -> None:
        self.root = Path(os.path.realpath(root))
        if ":" in address[0]:
            self.address_family = socket.AF_INET6
        super().__init__(address, self.handler or Handler)
        self.allowed_hosts = allowed_hosts(host or address[0], self.server_address[0])
        self.clients = 0  # connections being answered, each by a thread
        self.clients_lock = threading.Lock()
        self.deadlines: dict[socket.socket, float] = {}
        self.deadlines_lock = threading.Lock()
        self.refused_hosts: set[str] = set()

    @property
    def url(self) -> str:
        host, port = self.server_address[:2]
        host = f"[{host}]" if ":" in host else host
        return f"http://{host}:{port}/"

    # ------------------------------------------------------------------ what is served

    def locate(self, rel: str) -> Path | None:
        """The path under the root that the decoded URL path ``rel`` names, or None if it names nothing servable.

        Refused: ``.`` and ``..``, hidden names, NULs (and backslashes on Windows), over-long names, and any
        path that, its links resolved, leads out of the root or through a hidden name.
        """
        parts = [p for p in rel.split("/") if p]
        windows = os.sep != "/" or os.altsep is not None
        if len(rel) > PATH_MAX or any(p in (".", "..") or p.startswith(".") or "\x00" in p or windows and "\\" in p
                                      or len(os.fsencode(p)) > NAME_MAX for p in parts):
            return None
        real = Path(os.path.realpath(self.root.joinpath(*parts)))
        if real != self.root and self.root not in real.parents:
            return None  # a symbolic link out of the folder
        if any(p.startswith(".") for p in real.relative_to(self.root).parts):
            return None  # a symbolic link to a hidden file or folder
        try:
            return real if real.exists() else None
        except (OSError, ValueError):
            return None

    def rel(self, path: Path) -> str:
        return path.relative_to(self.root).as_posix() if path != self.root else ""

    def runs(self, under: Path | None = None) -> list[dict[str, Any]]:
        return [self.summary(p) for p in find_runs(under or self.root)]

    def summary(self, folder: Path) -> dict[str, Any]:
        """A line of the list for one run folder; whatever goes wrong with one run stays on its line."""
        rel = self.rel(folder)
        try:
            return summary(read_run(folder), rel)
        except Exception as exc:  # read_run raises nothing it knows of: a folder changing under us, or a bug
            say(f"cannot read the run {rel or '.'}: {type(exc).__name__}: {exc}")
            base = run_href(rel)
            return {"path": rel or ".", "href": base, "state": "unreadable", "problem": f"{type(exc).__name__}",
                    "generation": None, "last_generation": None, "best_of_run": None, "updated": "–",
                    "thumbnail": None}

    # ------------------------------------------------------------------ connections

    def process_request(self, request: socket.socket, client_address: Any) -> None:
        with self.clients_lock:
            busy = self.clients >= self.max_clients
            self.clients += not busy
        if busy:
            return self.refuse_busy(request)
        try:
            super().process_request(request, client_address)
        except BaseException:
            self.leave()
            raise

    def process_request_thread(self, request: socket.socket, client_address: Any) -> None:
        try:
            super().process_request_thread(request, client_address)
        finally:
            self.set_deadline(request, None)
            self.leave()

    def leave(self) -> None:
        with self.clients_lock:
            self.clients -= 1

    def refuse_busy(self, request: socket.socket) -> None:
        """A reply to a connection beyond ``max_clients``, sent without a thread; then the connection is closed."""
        try:
            request.settimeout(1.0)
            request.sendall(b"HTTP/1.1 503 Service Unavailable\r\nContent-Type: text/plain; charset=utf-8\r\n"
                            b"Content-Length: 5\r\nRetry-After: 1\r\nConnection: close\r\n\r\nbusy\n")
        except OSError:
            pass
        self.shutdown_request(request)

    def set_deadline(self, connection: socket.socket, seconds: float | None) -> None:
        with self.deadlines_lock:
            if seconds is None:
                self.deadlines.pop(connection, None)
            else:
                self.deadlines[connection] = time.monotonic() + seconds

    def service_actions(self) -> None:
        """Between requests (every half second): cut off the connections past their deadline."""
        now = time.monotonic()
        with self.deadlines_lock:
            late = [c for c, t in self.deadlines.items() if t < now]
            for connection in late:
                del self.deadlines[connection]
        for connection in late:
            with contextlib.suppress(OSError):
                connection.shutdown(socket.SHUT_RDWR)

    def handle_error(self, request: Any, client_address: Any) -> None:
        """A client that went away is no news; anything else is one line in the terminal, not a traceback."""
        exc = sys.exc_info()[1]
        if isinstance(exc, ConnectionError | TimeoutError):
            return
        say(f"error answering a request: {type(exc).__name__}: {exc}")


def say(line: str) -> None:
    """One line in the terminal; its control characters (a name's or a request's) written as escapes."""
    text = "".join(c if c.isprintable() else repr(c)[1:-1] for c in line)
    print(f"luxogp serve: {text}", file=sys.stderr, flush=True)


def allowed_hosts(host: str, bound: str) -> frozenset[str]:
    """The names a request's ``Host`` may give (lower case, no trailing dot); IP literals: :func:`host_allowed`."""
    names = {"localhost", host.lower().rstrip("."), bound.lower()}
    if is_unspecified(bound):
        names |= {socket.gethostname().lower(), socket.getfqdn().lower()}
    return frozenset(names)


def is_unspecified(address: str) -> bool:
    try:
        return ipaddress.ip_address(address).is_unspecified
    except ValueError:
        return False


def host_name(value: str) -> str | None:
    """The host of a ``Host`` header (``name``, ``name:port``, ``[v6]:port``), lower case, no trailing dot.

    None if the header is malformed (a port that is not a number, spaces, slashes, ``@``).
    """
    value = value.strip().lower()
    if value.startswith("["):
        name, bracket, rest = value[1:].partition("]")
        if not bracket or rest and not rest.startswith(":"):
            return None
        port = rest[1:]
    else:
        name, _, port = value.partition(":") if value.count(":") <= 1 else ("", "", "")
    if port and not port.isdigit() or not name or any(c in name for c in " /\\@\x00"):
        return None
    return name[:-1] if name.endswith(".") else name


def host_allowed(value: str, server: RunsServer) -> bool:
    """Whether a request addressed to ``value`` is one for this server rather than a DNS-rebinding page's.

    Allowed: the names of :func:`allowed_hosts`, loopback addresses, the bound address, and (bound
    to every address) any IP address: only a name can be rebound.
    """
    name = host_name(value)
    if name is None:
        return False
    if name in server.allowed_hosts:
        return True
    try:
        address = ipaddress.ip_address(name)
    except ValueError:
        return False
    return address.is_loopback or str(address) == server.server_address[0] or is_unspecified(server.server_address[0])


def run_href(rel: str) -> str:
    """The URL of the folder ``rel`` (relative to the runs folder), with its slash."""
    return f"/{url_path(rel)}/" if rel else "/"


def summary(run: RunFolder, rel: str) -> dict[str, Any]:
    base = run_href(rel)
    return {"path": rel or ".", "href": base, "state": run.state, "problem": run.problem,
            "generation": run.generation, "last_generation": run.last_generation, "best_of_run": run.best_of_run,
            "updated": when(run.updated), "thumbnail": base + PREVIEW if run.file(PREVIEW) else None,
            "state_url": API_STATE + url_path(rel), **run.facts()}


def state(run: RunFolder, rel: str) -> dict[str, Any]:
    line, motion = summary(run, rel), run.motion()
    return {**line, "log": run.log_columns(), "motion": {"url": line["href"] + url_path(motion)} if motion else None}


class Handler(BaseHTTPRequestHandler):
    server: RunsServer
    server_version = "luxogp-serve"
    sys_version = ""
    default_request_version = "HTTP/1.0"  # a reply to a request line that makes no sense still has a status line
    replied = False  # whether this request's reply has begun (an error then can only close the connection)

    def setup(self) -> None:
        self.timeout = self.server.client_timeout
        super().setup()

    def handle_one_request(self) -> None:
        self.server.set_deadline(self.connection, self.server.head_timeout)
        self.replied = False
        super().handle_one_request()

    def parse_request(self) -> bool:
        ok = super().parse_request()
        self.server.set_deadline(self.connection, None)
        if not ok:
            return False
        if not self.path.startswith("/") or self.path.startswith("//"):
            self.send_error(HTTPStatus.BAD_REQUEST)  # absolute-form or authority-form: this is no proxy
            return False
        hosts = self.headers.get_all("Host") or []
        if len(hosts) > 1 or (not hosts and self.request_version != "HTTP/1.0"):
            self.send_error(HTTPStatus.BAD_REQUEST)
            return False
        if hosts and not host_allowed(hosts[0], self.server):
            self.refuse_host(hosts[0])
            return False
        return True

    def refuse_host(self, value: str) -> None:
        if value not in self.server.refused_hosts and len(self.server.refused_hosts) < 100:
            self.server.refused_hosts.add(value)
            say(f"refused a request for the host {value[:100]!r} (another site's page, or a name this server "
                "was not started with: `--host NAME` adds one)")
        self.send_error(HTTPStatus.FORBIDDEN, "this server answers requests for localhost and its own address "
                                              "only (luxogp serve --host NAME adds a name)")

    def do_HEAD(self) -> None:  # noqa: N802 (http.server's names)
        self.do_GET(head=True)

    def do_GET(self, head: bool = False) -> None:  # noqa: N802
        try:
            self.answer(head)
        except (ConnectionError, TimeoutError):
            self.close_connection = True
        except Exception as exc:  # a folder changing under us, or a bug: one line, a generic reply, keep serving
            say(f"cannot answer GET {self.path[:200]}: {type(exc).__name__}: {exc}")
            if self.replied:
                self.close_connection = True
            else:
                self.send_error(HTTPStatus.INTERNAL_SERVER_ERROR)

    def answer(self, head: bool) -> None:
        raw, _, query = self.path.partition("?")
        decoded = unquote_to_bytes(raw.partition("#")[0])
        if b"\x00" in decoded:
            return self.send_error(HTTPStatus.NOT_FOUND)
        path = os.fsdecode(decoded)  # a name that is not UTF-8 keeps its bytes, as the folder has them
        if path == API_RUNS:
            under = parse_qs(query, errors="surrogateescape").get("under", [""])
            if len(under) > 1:  # which one? neither
                return self.send_error(HTTPStatus.BAD_REQUEST)
            folder = self.server.locate(under[0])
            if folder is None or not folder.is_dir():
                return self.send_error(HTTPStatus.NOT_FOUND)
            return self.send_json({"runs": self.server.runs(folder)}, head)
        if path.startswith(API_STATE):
            folder = self.server.locate(path[len(API_STATE):])
            if folder is None or not is_run_folder(folder):
                return self.send_error(HTTPStatus.NOT_FOUND)
            return self.send_json(state(read_run(folder), self.server.rel(folder)), head)
        target = self.server.locate(path)
        if target is None:
            return self.send_error(HTTPStatus.NOT_FOUND)
        if target.is_dir():
            if not path.endswith("/"):
                rel = self.server.rel(target)
                return self.redirect(run_href(rel))
            return self.folder(target, head)
        if inside(target.parent, target.name) is not None:
            return self.send_file(target, head)
        return self.send_error(HTTPStatus.NOT_FOUND)

    def folder(self, target: Path, head: bool) -> None:
        rel = self.server.rel(target)
        if is_run_folder(target):
            run = read_run(target)
            html = run_page(run, live=API_STATE + url_path(rel))
        elif is_sweep_folder(target):
            runs = [read_run(p) for p in find_runs(target) if p != target]
            html = sweep_page(target, runs, lambda r: f"{r.path.relative_to(target).as_posix()}/")  # encoded there
        else:
            html = index_page(target, self.server.runs(target), f"{API_RUNS}?under={url_path(rel)}")
        self.send(html, "text/html", head, page=True)

    # ------------------------------------------------------------------ replies

    def start(self, status: HTTPStatus, ctype: str, length: int, *, page: bool = False) -> None:
        """The status line and the headers every reply has: its type and length, and what it may do."""
        self.replied = True
        self.send_response(status)
        self.send_header("Content-Type", f"{ctype}; charset=utf-8" if ctype.startswith("text/") else ctype)
        self.send_header("Content-Length", str(length))
        self.send_header("Content-Security-Policy", policy(header=True) if page else FILE_POLICY)
        self.send_header("X-Content-Type-Options", "nosniff")
        self.send_header("Referrer-Policy", "no-referrer")
        self.send_header("Cross-Origin-Resource-Policy", "same-origin")
        self.send_header("Cross-Origin-Opener-Policy", "same-origin")

    def send(self, body: str | bytes, ctype: str, head: bool = False, *, page: bool = False) -> None:
        """A page or a state: never kept by the browser, always as the folder is now."""
        data = body.encode("utf-8") if isinstance(body, str) else body
        self.start(HTTPStatus.OK, ctype, len(data), page=page)
        self.send_header("Cache-Control", "no-store")
        self.end_headers()
        if not head:
            self.wfile.write(data)

    def send_file(self, target: Path, head: bool) -> None:
        """A file of a run folder, read in pieces; the browser may keep it while it has not changed (ETag).

        Only the report's own kinds of file are sent as what they are; any other (``.html``,
        ``.svg``, ...) is a download, so nothing in a run folder runs as a page of this origin.
        """
        fd = os.open(target, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
        with os.fdopen(fd, "rb") as fh:
            info = os.fstat(fd)
            if not stat.S_ISREG(info.st_mode):  # replaced by a FIFO or a device since it was checked
                return self.send_error(HTTPStatus.NOT_FOUND)
            tag = f'"{info.st_mtime_ns:x}-{info.st_size:x}"'
            if self.headers.get("If-None-Match") == tag:
                self.replied = True
                self.send_response(HTTPStatus.NOT_MODIFIED)
                self.send_header("ETag", tag)
                self.end_headers()
                return
            ctype = OWN_TYPES.get(target.suffix.lower())
            self.start(HTTPStatus.OK, ctype or "application/octet-stream", info.st_size)
            self.send_header("Cache-Control", "no-cache")  # kept, asked again with its tag
            self.send_header("ETag", tag)
            if ctype is None:
                name = url_path(target.name)
                self.send_header("Content-Disposition", f"attachment; filename*=UTF-8''{name}")
            self.end_headers()
            left = 0 if head else info.st_size
            while left > 0 and (chunk := fh.read(min(CHUNK, left))):
                self.wfile.write(chunk)
                left -= len(chunk)
        if left > 0:  # the file shrank while it was sent: the reply cannot be completed
            self.close_connection = True

    def send_json(self, payload: dict[str, Any], head: bool) -> None:
        self.send(json.dumps(payload, allow_nan=False), "application/json", head)

    def redirect(self, location: str) -> None:
        """A redirect to a path of this server, percent-encoded (never to another origin)."""
        self.replied = True
        self.send_response(HTTPStatus.MOVED_PERMANENTLY)
        self.send_header("Location", location)
        self.send_header("Content-Length", "0")
        self.end_headers()

    def send_error(self, code: int, message: str | None = None, explain: str | None = None) -> None:
        """An error reply that says what went wrong in general terms: never the request, a path or an exception."""
        status = HTTPStatus(code)
        body = f"{status.value} {status.phrase}" + (f": {message}" if message and code == 403 else "") + "\n"
        data = body.encode("utf-8")
        self.close_connection = True
        self.replied = True
        self.send_response(status)
        self.send_header("Content-Type", "text/plain; charset=utf-8")
        self.send_header("Content-Length", str(len(data)))
        self.send_header("Content-Security-Policy", FILE_POLICY)
        self.send_header("X-Content-Type-Options", "nosniff")
        self.send_header("Connection", "close")
        if status == HTTPStatus.NOT_IMPLEMENTED:
            self.send_header("Allow", "GET, HEAD")
        self.end_headers()
        if self.command != "HEAD" and code >= 200 and code not in (204, 304):
            self.wfile.write(data)

    def log_message(self, format: str, *args: Any) -> None:  # noqa: A002 (http.server's signature)
        pass  # quiet: the terminal shows the URL and errors only


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def make_server(root: str | Path, host: str = "127.0.0.1", port: int = 8000) -> RunsServer:
    """A server of the runs under ``root`` (not started: call ``serve_forever``)."""
    root = Path(root)
    if not root.is_dir():
        raise LuxoError("no such folder", root)
    try:
        return RunsServer(root, (host, port), host)
    except OSError as exc:
        raise LuxoError(f"cannot listen on {host}:{port}: {exc.strerror or exc}", root) from None


def serve(root: str | Path, host: str = "127.0.0.1", port: int = 8000) -> None:
    """Serve the runs under ``root`` until Ctrl-C."""
    server = make_server(root, host, port)
    if not is_loopback(host):
        print(f"luxogp: warning: serving {root} to the network on {host}: anyone who can reach this machine "
              "can read these runs", file=sys.stderr)
    print(f"serving the runs in {root} at {server.url} (Ctrl-C stops)", flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()
