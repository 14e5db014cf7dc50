"""``luxogp serve``: the runs under a folder, in the browser, as they run.

A small HTTP server on loopback (by default) that only reads: ``/`` lists the runs with their
state, generation, best fitness and a thumbnail; ``/<run>/`` is the run's report, made from the
folder as it is now, which polls ``/api/state/<run>`` and redraws as generations finish;
``/<run>/<file>`` is a file of the folder.  Nothing outside the folder is served: no ``..``,
no hidden files, no symbolic link that leads out of it.
"""

from __future__ import annotations

import ipaddress
import json
import mimetypes
import os
import sys
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any
from urllib.parse import parse_qs, quote, unquote, urlsplit

from luxogp.errors import LuxoError
from luxogp.report.folder import RunFolder, find_runs, is_run_folder, is_sweep_folder, read_run, when
from luxogp.report.page import index_page, run_page, sweep_page
from luxogp.results import PREVIEW

mimetypes.add_type("model/gltf-binary", ".glb")
mimetypes.add_type("model/gltf+json", ".gltf")
mimetypes.add_type("text/plain", ".usda")
mimetypes.add_type("text/plain", ".sexp")
mimetypes.add_type("text/plain", ".yaml")
mimetypes.add_type("text/csv", ".csv")
API_RUNS = "/api/runs"
API_STATE = "/api/state/"


class RunsServer(ThreadingHTTPServer):
    daemon_threads = True

    def __init__(self, root: Path, address: tuple[str, int]) -> None:
        self.root = root.resolve()
        super().__init__(address, Handler)

    @property
    def url(self) -> str:
        host, port = self.server_address[:2]
        host = f"[{host}]" if ":" in host else host
        return f"http://{host}:{port}/"

    # ------------------------------------------------------------------ what is served

    def locate(self, rel: str) -> Path | None:
        """The path under the root that the URL path ``rel`` names, or None if it names nothing servable."""
        parts = [p for p in rel.split("/") if p]
        if any(p in (".", "..") or p.startswith(".") or "\\" in p or "\x00" in p for p in parts):
            return None
        target = self.root.joinpath(*parts)
        real = Path(os.path.realpath(target))
        if real != self.root and self.root not in real.parents:
            return None  # a symbolic link out of the folder
        return real if real.exists() else None

    def rel(self, path: Path) -> str:
        return path.relative_to(self.root).as_posix() if path != self.root else ""

    def runs(self, under: Path | None = None) -> list[dict[str, Any]]:
        return [summary(read_run(p), self.rel(p)) for p in find_runs(under or self.root)]


def summary(run: RunFolder, rel: str) -> dict[str, Any]:
    base = f"/{rel}/" if rel else "/"
    return {"path": rel or ".", "href": base, "state": run.state, "generation": run.generation,
            "last_generation": run.last_generation, "best_of_run": run.best_of_run, "updated": when(run.updated),
            "thumbnail": base + PREVIEW if run.file(PREVIEW) else None,
            "state_url": API_STATE + quote(rel), **run.facts()}


def state(run: RunFolder, rel: str) -> dict[str, Any]:
    motion = run.motion()
    return {**summary(run, rel), "log": run.log_columns(),
            "motion": {"url": f"/{rel}/{motion}" if rel else f"/{motion}"} if motion else None}


class Handler(BaseHTTPRequestHandler):
    server: RunsServer
    server_version = "luxogp-serve"

    def do_HEAD(self) -> None:  # noqa: N802 (http.server's names)
        self.do_GET(head=True)

    def do_GET(self, head: bool = False) -> None:  # noqa: N802
        path = unquote(urlsplit(self.path).path)
        try:
            if path == API_RUNS:
                under = self.server.locate(parse_qs(urlsplit(self.path).query).get("under", [""])[0])
                if under is None or not under.is_dir():
                    return self.send_error(HTTPStatus.NOT_FOUND, "no such folder")
                return self.send_json({"runs": self.server.runs(under)}, head)
            if path.startswith(API_STATE):
                folder = self.server.locate(path[len(API_STATE):])
                if folder is None or not is_run_folder(folder):
                    return self.send_error(HTTPStatus.NOT_FOUND, "no such run")
                return self.send_json(state(read_run(folder), self.server.rel(folder)), head)
            target = self.server.locate(path)
            if target is None:
                return self.send_error(HTTPStatus.NOT_FOUND)
            if target.is_dir():
                if not path.endswith("/"):
                    return self.redirect(path + "/")
                return self.folder(target, head)
            if target.is_file():
                return self.send_file(target, head)
            return self.send_error(HTTPStatus.NOT_FOUND)
        except (OSError, LuxoError) as exc:  # a folder changing under us: say so, keep serving
            return self.send_error(HTTPStatus.SERVICE_UNAVAILABLE, f"cannot read: {exc}")

    def folder(self, target: Path, head: bool) -> None:
        rel = self.server.rel(target)
        if is_run_folder(target):
            run = read_run(target)
            html = run_page(run, live=API_STATE + rel)
        elif is_sweep_folder(target):
            runs = [read_run(p) for p in find_runs(target) if p != target]
            html = sweep_page(target, runs, lambda r: f"{r.path.relative_to(target).as_posix()}/")
        else:
            html = index_page(target, self.server.runs(target), f"{API_RUNS}?under={quote(rel)}")
        self.send(html, "text/html", head)

    # ------------------------------------------------------------------ replies

    def send(self, body: str | bytes, ctype: str, head: bool = False, etag: str | None = None) -> None:
        data = body.encode("utf-8") if isinstance(body, str) else body
        self.send_response(HTTPStatus.OK)
        self.send_header("Content-Type", f"{ctype}; charset=utf-8" if ctype.startswith("text/") else ctype)
        self.send_header("Content-Length", str(len(data)))
        if etag is None:
            self.send_header("Cache-Control", "no-store")  # pages and states: always as the folder is now
        else:
            self.send_header("Cache-Control", "no-cache")  # files: kept, asked again with their tag
            self.send_header("ETag", etag)
        self.send_header("X-Content-Type-Options", "nosniff")
        self.end_headers()
        if not head:
            self.wfile.write(data)

    def send_file(self, target: Path, head: bool) -> None:
        """A file of a run folder; the browser may keep it while it has not changed (ETag)."""
        stat = target.stat()
        tag = f'"{stat.st_mtime_ns:x}-{stat.st_size:x}"'
        if self.headers.get("If-None-Match") == tag:
            self.send_response(HTTPStatus.NOT_MODIFIED)
            self.send_header("ETag", tag)
            self.end_headers()
            return
        ctype = mimetypes.guess_type(target.name)[0] or "application/octet-stream"
        self.send(target.read_bytes(), ctype, head, etag=tag)

    def send_json(self, payload: dict[str, Any], head: bool) -> None:
        self.send(json.dumps(payload, allow_nan=False), "application/json", head)

    def redirect(self, location: str) -> None:
        self.send_response(HTTPStatus.MOVED_PERMANENTLY)
        self.send_header("Location", location)
        self.send_header("Content-Length", "0")
        self.end_headers()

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
        return RunsServer(root, (host, port))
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
