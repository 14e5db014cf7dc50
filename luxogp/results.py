"""The run folder: resolved config, per-generation log, best controller, plots.

Every file is written atomically (temporary file, fsync, rename, fsync of the
folder), so an interrupted run never leaves a half-written file behind, and a
failed write (disk full, folder gone) leaves the previous version in place.
"""

from __future__ import annotations

import contextlib
import os
import shlex
import shutil
import socket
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
    """Create the run folder; an existing non-empty one is refused unless ``force``."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise LuxoError("exists and is not a folder", path)
    if path.is_dir() and any(path.iterdir()):
        holder = claim_holder(path / RUNNING)
        if holder is not None:
            raise LuxoError(f"is being run by another process ({holder}); stop it before replacing the folder", path)
        if not force:
            raise LuxoError("run folder already exists and is not empty (use --force to replace it)", path)
        shutil.rmtree(path)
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


@contextlib.contextmanager
def claim(path: Path) -> Iterator[str | None]:
    """Hold the claim file ``path`` for the block; yield None, or the holder when another process has it.

    The file says ``host pid``.  A claim left by a process of this host that is no
    longer alive (killed, machine restarted) is stale and taken over; one from
    another host is respected, since its process cannot be checked from here.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    me = f"{socket.gethostname()} {os.getpid()}"
    for _attempt in range(2):
        try:
            fd = os.open(path, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
        except FileExistsError:
            holder = _read_claim(path)
            if holder is None or alive(holder):
                yield holder or "another process"
                return
            path.unlink(missing_ok=True)  # stale: its process is gone
            continue
        with os.fdopen(fd, "w") as f:
            f.write(me + "\n")
        try:
            yield None
        finally:
            if _read_claim(path) == me:
                path.unlink(missing_ok=True)
        return
    yield "another process"  # lost the race for a stale claim twice


def _read_claim(path: Path) -> str | None:
    try:
        return path.read_text().strip() or None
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
    """The process (``host pid``) that holds the claim file ``path`` now, or None."""
    holder = _read_claim(path)
    return holder if holder is not None and alive(holder) else None
