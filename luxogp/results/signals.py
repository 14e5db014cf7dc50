"""Stopping a run cleanly on Ctrl-C (SIGINT) or SIGTERM.

The first signal asks the run to stop at the end of the generation under way,
once its checkpoint is written; a second one stops it at once (the last
checkpoint stays as it was).  Exit codes follow the shell's 128 + signal
convention: 130 for SIGINT, 143 for SIGTERM.
"""

from __future__ import annotations

import contextlib
import os
import signal
import threading

SIGNALS = (signal.SIGINT, signal.SIGTERM)


class GracefulStop:
    """A ``stop`` callable for :func:`luxogp.api.run` that turns true on SIGINT / SIGTERM."""

    def __init__(self) -> None:
        self.signum: int | None = None
        self._previous: dict[int, object] = {}

    def __call__(self) -> bool:
        return self.signum is not None

    @property
    def exit_code(self) -> int:
        return 128 + int(self.signum or signal.SIGINT)

    def __enter__(self) -> GracefulStop:
        if threading.current_thread() is threading.main_thread():
            for sig in SIGNALS:
                self._previous[sig] = signal.signal(sig, self._handle)
        return self

    def __exit__(self, *_exc) -> None:
        for sig, handler in self._previous.items():
            with contextlib.suppress(ValueError, TypeError):
                signal.signal(sig, handler)  # type: ignore[arg-type]
        self._previous.clear()

    def _handle(self, signum: int, _frame) -> None:
        again = self.signum is not None
        self.signum = signum
        if again:
            raise KeyboardInterrupt
        name = signal.Signals(signum).name
        # os.write, not print: a handler may run in the middle of another write to stderr.
        os.write(2, f"\nluxogp: {name}: stopping at the end of this generation, after its checkpoint "
                    f"(send it again to stop now)\n".encode())
