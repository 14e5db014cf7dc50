"""The studio of ``luxogp run --interactive``: the run's folder served as ``luxogp serve`` serves it, with a
gallery page and the first endpoint of luxogp's server that writes.

``/studio/`` is the gallery of the round that waits (every candidate playable in 3-D on the same goals,
with its figures); ``/api/round`` is that round as JSON; ``POST /api/picks`` sends the animator's picks.
Everything :mod:`luxogp.report.serve` promises holds (loopback by default, the ``Host`` allow-list, nothing
outside the folder read), and a request that writes must also:

* carry the run's token (``X-Luxogp-Token``), made when the studio starts, kept in memory only and given
  only in the studio page, which no other site can read: a cross-site page can neither read it nor send a
  custom header without a preflight this server never grants;
* come from this server's own origin when the browser says where it comes from (``Origin``,
  ``Sec-Fetch-Site``);
* be ``application/json`` of at most :data:`MAX_BODY` bytes, naming the round that waits; a round already
  answered, or another, is refused (409), as is anything malformed (400), with a one-line reason.

What a pick writes goes to the run folder only, under names the run makes (the journal, the kept skills):
nothing of a request names a file.
"""

from __future__ import annotations

import hmac
import json
import secrets
import threading
import time
from collections.abc import Callable
from http import HTTPStatus
from pathlib import Path
from typing import Any

from luxogp.errors import Interrupted
from luxogp.report.page import page
from luxogp.report.serve import Handler, RunsServer, say
from luxogp.search.steer import Picks

STUDIO = "/studio/"
API_ROUND = "/api/round"
API_PICKS = "/api/picks"
TOKEN_HEADER = "X-Luxogp-Token"
MAX_BODY = 16 * 1024


class StudioHandler(Handler):
    server: StudioServer
    server_version = "luxogp-studio"

    def answer(self, head: bool) -> None:
        path = self.path.partition("?")[0]
        if path in (STUDIO, STUDIO.rstrip("/")):
            if path != STUDIO:
                return self.redirect(STUDIO)
            return self.send(studio_page(self.server), "text/html", head, page=True)
        if path == API_ROUND:
            return self.send_json(self.server.state(), head)
        return super().answer(head)

    def do_POST(self) -> None:  # noqa: N802 (http.server's names)
        try:
            self.post()
        except (ConnectionError, TimeoutError):
            self.close_connection = True
        except Exception as exc:  # a bug: one line, a generic reply, keep serving
            say(f"cannot answer POST {self.path[:200]}: {type(exc).__name__}: {exc}")
            if not self.replied:
                self.reply(HTTPStatus.INTERNAL_SERVER_ERROR, "the studio could not take the picks")

    def post(self) -> None:
        if self.path.partition("?")[0] != API_PICKS:
            return self.reply(HTTPStatus.NOT_FOUND, "nothing to send here")
        refused = self.refusal()
        if refused is not None:
            return self.reply(*refused)
        length = self.headers.get("Content-Length", "")
        if not length.isdigit():
            return self.reply(HTTPStatus.LENGTH_REQUIRED, "the request must say its length")
        if int(length) > MAX_BODY:
            return self.reply(HTTPStatus.REQUEST_ENTITY_TOO_LARGE, f"picks are at most {MAX_BODY} bytes")
        body = self.rfile.read(int(length))
        try:
            data = json.loads(body.decode("utf-8"), parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
        except (ValueError, UnicodeDecodeError, RecursionError):
            return self.reply(HTTPStatus.BAD_REQUEST, "the body is not JSON")
        status, reason = self.server.take(data)
        self.reply(status, reason)

    def refusal(self) -> tuple[HTTPStatus, str] | None:
        """Why a writing request is refused (its origin, its token, its type), or None."""
        origin = self.headers.get("Origin")
        if origin is not None and origin not in self.server.origins():
            return HTTPStatus.FORBIDDEN, "picks are taken from this server's own pages only"
        site = self.headers.get("Sec-Fetch-Site")
        if site is not None and site not in ("same-origin", "none"):
            return HTTPStatus.FORBIDDEN, "picks are taken from this server's own pages only"
        token = self.headers.get(TOKEN_HEADER, "")
        if not hmac.compare_digest(token.encode("utf-8", "replace"), self.server.token.encode()):
            return HTTPStatus.FORBIDDEN, "the request has not the run's token (reload the studio page)"
        if self.headers.get_content_type() != "application/json":
            return HTTPStatus.UNSUPPORTED_MEDIA_TYPE, "picks are sent as application/json"
        return None

    def reply(self, status: HTTPStatus, reason: str) -> None:
        """A JSON reply of a POST: ``{"ok": ..., "reason": ...}``; the connection closed after an error."""
        data = json.dumps({"ok": status == HTTPStatus.OK, "reason": reason}).encode()
        self.start(status, "application/json", len(data))
        self.send_header("Cache-Control", "no-store")
        if status != HTTPStatus.OK:
            self.send_header("Connection", "close")
            self.close_connection = True
        self.end_headers()
        self.wfile.write(data)


class StudioServer(RunsServer):
    """A run folder's server with the gallery of its rounds; :meth:`ask` opens a round and waits for its picks."""

    handler = StudioHandler

    def __init__(self, run_dir: Path, address: tuple[str, int], host: str | None = None) -> None:
        super().__init__(run_dir, address, host)
        self.token = secrets.token_urlsafe(24)
        self.round: dict[str, Any] | None = None  # the round shown: what /api/round says (without the token)
        self.status = "starting"  # starting, waiting (a round is open), evolving, done
        self.answer: Picks | None = None
        self.size = 0  # the candidates of the round shown
        self.deadline: float | None = None  # time.monotonic() when the round that waits goes on without picks
        self.answered: set[int] = set()
        self.lock = threading.Condition()

    @property
    def studio_url(self) -> str:
        return self.url.rstrip("/") + STUDIO

    def origins(self) -> set[str]:
        """The origins a page of this server has (``http://NAME:PORT`` for each name it answers to)."""
        port = self.server_address[1]
        names = set(self.allowed_hosts) | {"127.0.0.1", "::1", self.server_address[0]}
        return {f"http://{f'[{n}]' if ':' in n else n}:{port}" for n in names}

    def ask(self, info: dict[str, Any], size: int, timeout: float | None,
            stop: Callable[[], bool] | None = None) -> Picks | None:
        """Show a round (``info``: what the gallery draws) and wait up to ``timeout`` s for its picks (None if
        none came); :class:`~luxogp.errors.Interrupted` as soon as ``stop()`` is true (Ctrl-C)."""
        with self.lock:
            self.round, self.size, self.answer, self.status = info, size, None, "waiting"
            self.deadline = None if timeout is None else time.monotonic() + timeout
            self.lock.notify_all()
            end = self.deadline
            while self.answer is None:
                left = None if end is None else end - time.monotonic()
                if left is not None and left <= 0:
                    break
                if stop is not None and stop():
                    self.status = "evolving"
                    raise Interrupted(info["generation"])
                self.lock.wait(timeout=min(left, 0.25) if left is not None else 0.25)
            picks, self.status = self.answer, "evolving"
            self.answered.add(info["round"])
            return picks

    def finish(self) -> None:
        with self.lock:
            self.status = "done"

    def state(self) -> dict[str, Any]:
        with self.lock:
            left = None
            if self.status == "waiting" and self.deadline is not None:
                left = max(0.0, self.deadline - time.monotonic())
            return {"status": self.status, "round": self.round if self.status == "waiting" else None,
                    "last_round": self.round["round"] if self.round else None, "seconds_left": left}

    def take(self, data: Any) -> tuple[HTTPStatus, str]:
        """A request's picks: accepted for the round that waits, or refused with a status and a reason."""
        if not isinstance(data, dict) or type(data.get("round")) is not int:
            return HTTPStatus.BAD_REQUEST, "the picks must name their round"
        with self.lock:
            if self.status != "waiting" or self.round is None or data["round"] != self.round["round"] \
                    or self.answer is not None:
                return HTTPStatus.CONFLICT, ("that round has been answered" if data["round"] in self.answered
                                             or self.answer is not None else "no such round waits for picks")
            try:
                picks = Picks.of({k: v for k, v in data.items() if k != "round"}, self.size, "browser")
            except ValueError as exc:
                return HTTPStatus.BAD_REQUEST, str(exc)
            self.answer = picks
            self.lock.notify_all()
        return HTTPStatus.OK, "taken"



def studio_page(server: StudioServer) -> str:
    """The gallery page: its script draws the round that waits, from ``/api/round``."""
    data = {"kind": "studio", "round_url": API_ROUND, "picks_url": API_PICKS, "token": server.token,
            "token_header": TOKEN_HEADER, "interval": 1000}
    body = "\n".join([
        '<header><h1>luxogp studio</h1><p class="facts" id="studio-status">waiting for the run</p>'
        '<p class="facts"><a href="/">the run\'s report</a></p></header>',
        "<main>",
        '<p id="page-error" class="problem" hidden></p>',
        '<section id="studio"><p class="lead">Pick the motions you like: <b>★ favourite</b> (more like it), '
        '<b>✕ reject</b> (out of the population), <b>keep</b> (exported as a skill). Then send; the run goes on '
        'and the next round shows what came of it.</p>',
        '<div id="gallery" class="gallery"></div>',
        '<p class="controls"><button type="button" id="send-picks" disabled>Send picks</button> '
        '<button type="button" id="skip-round" disabled>Go on without picks</button> '
        '<span id="picks-note"></span></p></section>',
        "</main>",
    ])
    return page("luxogp studio", body, data)


def make_studio(run_dir: str | Path, host: str = "127.0.0.1", port: int = 0) -> StudioServer:
    """A studio on a run folder (not started: :func:`start_studio`)."""
    from luxogp.errors import LuxoError

    try:
        server = StudioServer(Path(run_dir), (host, port), host)
    except OSError as exc:
        raise LuxoError(f"cannot listen on {host}:{port}: {exc.strerror or exc}", Path(run_dir)) from None
    return server


def start_studio(run_dir: str | Path, host: str = "127.0.0.1", port: int = 0) -> StudioServer:
    """A studio serving in a thread of its own (``server.shutdown()`` stops it)."""
    server = make_studio(run_dir, host, port)
    threading.Thread(target=server.serve_forever, kwargs={"poll_interval": 0.5}, name="luxogp-studio",
                     daemon=True).start()
    return server


__all__ = ["API_PICKS", "API_ROUND", "MAX_BODY", "STUDIO", "StudioServer", "TOKEN_HEADER", "make_studio",
           "start_studio", "studio_page"]
