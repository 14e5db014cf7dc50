"""The run folder: resolved config, per-generation log, best controller, plots.

Every file is written atomically (temporary file, fsync, rename, fsync of the
folder), so an interrupted run never leaves a half-written file behind, and a
failed write (disk full, folder gone) leaves the previous version in place.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import shlex
import shutil
import socket
import stat
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pandas as pd

from luxogp.errors import LuxoError, OutputError

CONFIG = "config.yaml"
LOG = "log.csv"
BEST = "best_controller.sexp"
BEST_CASES = "best_cases.csv"
PLOT = "fitness.png"
CHECKPOINT = "checkpoint.json"
CACHE_JOURNAL = "cache.jsonl"
RUNNING = ".running"  # held (``host pid``) while a process runs the folder
PREVIEW = "preview.gif"
FILMSTRIP = "filmstrip.png"
REPORT = "report.html"
GENERATIONS = "generations"  # each generation's best controller, when it changed (luxogp.export.generations)
GENERATIONS_GLB = "generations.glb"  # their motions on one case, for the report's generation slider


def atomic_write(path: Path, data: bytes | str, before_rename: Callable[[], None] | None = None) -> Path:
    """Write ``data`` to ``path`` via a temporary file, fsync, rename and fsync of the folder.

    An ``OSError`` (disk full, unwritable folder) becomes an :class:`OutputError`
    naming the file; the previous version of the file is left as it was.
    """
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        with open(tmp, "wb") as fh:
            fh.write(data.encode("utf-8") if isinstance(data, str) else data)
            fh.flush()
            os.fsync(fh.fileno())
        if before_rename is not None:
            before_rename()
        os.replace(tmp, path)
        fsync_folder(path.parent)
    except BaseException as exc:
        with contextlib.suppress(OSError):
            tmp.unlink(missing_ok=True)
        if isinstance(exc, OSError):
            raise output_error(exc, path) from None
        raise
    return path


def fsync_folder(folder: Path) -> None:
    """Make a rename in ``folder`` durable (a no-op where folders cannot be opened)."""
    try:
        fd = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def output_error(exc: OSError, path: Path) -> OutputError:
    """A one-line error for a failed write, saying whether the run can be resumed."""
    reason = exc.strerror or str(exc)
    message = f"cannot write: {reason}"
    if (path.parent / CHECKPOINT).is_file():
        message += f"; the last checkpoint is intact (luxogp run --resume {shlex.quote(str(path.parent))})"
    return OutputError(message, path)


def remove_temporaries(folder: Path) -> None:
    """Delete the temporary files a killed process left behind (``.NAME.tmpPID``)."""
    for tmp in Path(folder).glob(".*.tmp*"):
        if tmp.is_file():
            tmp.unlink(missing_ok=True)


def prepare_run_dir(path: Path, force: bool = False) -> Path:
    """Create the run folder; an existing non-empty one is refused unless ``force``.

    The caller holds the folder's ``.running`` mark (see :func:`claim`), which clearing the
    folder keeps, so that no other process can take the folder meanwhile.
    """
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise LuxoError("exists and is not a folder", path)
    contents = [p for p in path.iterdir() if p.name != RUNNING] if path.is_dir() else []
    if contents:
        if not force:
            raise LuxoError("run folder already exists and is not empty (use --force to replace it)", path)
        for entry in contents:
            if entry.is_dir() and not entry.is_symlink():
                shutil.rmtree(entry)
            else:
                entry.unlink()
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise LuxoError(f"cannot create run folder: {exc.strerror}", path) from None
    return path


def write_table(frame: pd.DataFrame, path: Path) -> Path:
    return atomic_write(path, frame.to_csv(index=False))  # shortest repr: floats read back exactly


def plot_log(log: pd.DataFrame, path: Path, title: str = "") -> Path:
    """Best/mean fitness and best main goal against individuals examined."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    x = log["individuals"]
    ax.plot(x, log["best_fitness"], label="best of generation (phased)")
    ax.plot(x, log["best_final_fitness"], label="best at full phase (phi = 1)")
    ax.plot(x, log["median_fitness"], label="median", alpha=0.6)
    ax.axhline(0.5, color="grey", lw=0.8, ls="--", label="0.5: good-looking motion (GP-97)")
    ax.set_xlabel("individuals examined (M x g)")
    ax.set_ylabel("fitness (lower is better)")
    ax.set_yscale("log")
    ax.legend(fontsize=8)
    ax.set_title(title or "fitness")
    ax2.plot(x, log["best_hits"], color="tab:green", marker="o", ms=3)
    ax2.set_xlabel("individuals examined (M x g)")
    ax2.set_ylabel("hits of the best of generation")
    ax2.set_title("hits (within tolerance of the goal)")
    tmp = path.with_name(f".{path.stem}.tmp{os.getpid()}{path.suffix}")
    try:
        fig.savefig(tmp, dpi=110)
        os.replace(tmp, path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise output_error(exc, path) from None
    finally:
        plt.close(fig)
    return path


# --------------------------------------------------------------------------- claims
#
# A claim is a file held with an exclusive flock(2) on a descriptor kept open for the claim's
# life: the kernel drops the lock when its holder ends, however it ends, so taking over a dead
# claim is one atomic step (whoever gets the lock), not read-check-delete-create.  The file
# says ``host pid`` for display, and ``flock`` on a second line: a claim so marked whose lock
# is free is dead.  Claims without the mark (written by earlier versions) are judged by their
# pid as before.  On NFS, Linux emulates flock with POSIX locks kept by the server (NLM for
# NFSv3, NFSv4's own), so a lock held on another machine is seen here; but since a mount with
# ``local_lock=flock`` or ``nolock`` keeps locks to one machine, a free claim of another host is
# still left to it (its process cannot be checked from here): delete it to take it over.

CLAIMED = "flock"  # the claim file's second line: its holder keeps it locked
PATIENCE = 2.0  # s a claim locked but naming no live holder is waited for (a winner about to write, a reader)


@contextlib.contextmanager
def claim(path: Path) -> Iterator[str | None]:
    """Hold the claim file ``path`` for the block; yield None, or the holder when another process has it.

    Among any number of processes that ask for one claim at once, dead or free, exactly one
    gets it.  A claim of this host whose process is gone (killed, machine restarted) is taken
    over; one of another host is respected, since its process cannot be checked from here.
    """
    fd, holder = _take(path)
    if fd is None:
        yield holder
        return
    try:
        if holder is not None:  # locked by nobody, but named by a process that did not lock it
            yield holder
            return
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{_me()}\n{CLAIMED}\n".encode(), 0)
        try:
            yield None
        finally:
            _release(path, fd)
            fd = None
    finally:
        if fd is not None:
            os.close(fd)


@contextlib.contextmanager
def exclusive(path: Path) -> Iterator[None]:
    """Hold the lock file ``path`` for the block, waiting for it as long as another process has it."""
    while True:
        fd = _open(path)
        _lock(fd, path, fcntl.LOCK_EX)
        if _is_file_at(fd, path):
            break
        os.close(fd)  # released and removed while we waited: lock the one there now
    try:
        yield
    finally:
        _release(path, fd)


def _take(path: Path) -> tuple[int | None, str | None]:
    """Lock the claim file at ``path``: (descriptor, None) when it is ours to write; else who holds it.

    (descriptor, holder) when the lock is ours but the file names a live process that holds it
    without locking (another host's, or an earlier version's): the caller leaves it alone.
    """
    deadline = time.monotonic() + PATIENCE
    while True:
        fd = _open(path)
        try:
            _lock(fd, path, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            holder = _read_claim(path)
            if holder is not None and alive(holder):
                return None, holder
            if time.monotonic() > deadline:
                return None, holder or "another process"
            time.sleep(0.01)  # a winner that has not written its name yet, or a reader's brief lock
            continue
        if not _is_file_at(fd, path):
            os.close(fd)  # its holder released it (removed the file) after we opened it: try again
            continue
        holder, locked = _parse_claim(os.pread(fd, 4096, 0))
        if holder is None or (locked and _on_this_host(holder)) or not alive(holder):
            return fd, None  # free, or dead: ours
        return fd, holder


def _release(path: Path, fd: int) -> None:
    """Remove the claim file we hold locked (unless something replaced it), then unlock it."""
    try:
        if _is_file_at(fd, path):
            path.unlink(missing_ok=True)
    finally:
        os.close(fd)


def _is_file_at(fd: int, path: Path) -> bool:
    """Whether the open file ``fd`` is the one at ``path`` now."""
    try:
        here = os.stat(path)
    except FileNotFoundError:
        return False
    there = os.fstat(fd)
    return (here.st_dev, here.st_ino) == (there.st_dev, there.st_ino)


def _open(path: Path) -> int:
    """Open (or create) the claim or lock file ``path``; a folder that cannot take it is an :class:`OutputError`."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        return os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as exc:
        raise output_error(exc, path) from None


def _on_this_host(holder: str) -> bool:
    return holder.rpartition(" ")[0] == socket.gethostname()


def _lock(fd: int, path: Path, how: int) -> None:
    """flock(2) ``fd``; a file system that cannot lock is a one-line error naming the file."""
    try:
        fcntl.flock(fd, how)
    except BlockingIOError:
        raise
    except OSError as exc:
        os.close(fd)
        raise LuxoError(f"cannot lock: {exc.strerror} (claims need a file system with flock locks)", path) from None
    except BaseException:
        os.close(fd)
        raise


def _me() -> str:
    return f"{socket.gethostname()} {os.getpid()}"


def _parse_claim(data: bytes) -> tuple[str | None, bool]:
    """(holder, whether it locks its claim) from a claim file's bytes."""
    lines = data.decode("utf-8", "replace").splitlines()
    holder = lines[0].strip() if lines else ""
    return holder or None, len(lines) > 1 and lines[1].strip() == CLAIMED


def _read_claim(path: Path) -> str | None:
    try:
        return _parse_claim(path.read_bytes())[0]
    except OSError:
        return None


def alive(holder: str) -> bool:
    """Whether the process a claim names (``host pid``) may still be at work."""
    host, _, pid = holder.rpartition(" ")
    if host != socket.gethostname() or not pid.isdigit():
        return True  # another machine's process: assume it is at work
    try:
        os.kill(int(pid), 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass  # alive, another user's
    return True


def claim_holder(path: Path) -> str | None:
    """The process (``host pid``) that holds the claim file ``path`` now, or None.

    Reads only: the file is not created, and the lock is tried shared and let go at once.
    """
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)  # a FIFO in its place must not block the reader
    except OSError:
        return None
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            return None
        holder, locked = _parse_claim(os.pread(fd, 4096, 0))
        try:
            fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
        except BlockingIOError:  # held: by the process it names, or by one about to write its name
            return holder if holder is not None and alive(holder) else "another process"
        except OSError:
            pass  # a file system without locks: judge by the name alone
        if holder is None or (locked and _on_this_host(holder)):
            return None  # free, or its holder died
        return holder if alive(holder) else None
    finally:
        os.close(fd)
