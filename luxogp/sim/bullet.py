"""The pybullet module, imported without its build-time banner.

pybullet's C extension writes "pybullet build time: ..." to file descriptor 2
when it is first imported, which would put a second line in front of every
one-line error message and into every worker's output.  Importing it through
here sends that one write to the null device; errors raised by the import
itself still propagate as exceptions.  :func:`quiet` does the same for a call that
writes warnings (``loadURDF`` prints "No inertial data for link" per massless frame,
which luxogp handles itself: a frame of no mass).
"""

from __future__ import annotations

import contextlib
import os
import sys


@contextlib.contextmanager
def quiet():
    """Send what pybullet's C code writes to file descriptors 1 and 2 to the null device for the block."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    try:
        null = os.open(os.devnull, os.O_WRONLY)
        try:
            os.dup2(null, 1)
            os.dup2(null, 2)
        finally:
            os.close(null)
        yield
    finally:
        for fd, copy in zip((1, 2), saved, strict=True):
            os.dup2(copy, fd)
            os.close(copy)


def _import_quietly():
    if "pybullet" in sys.modules:
        return sys.modules["pybullet"]
    with quiet():
        import pybullet
    return pybullet


pb = _import_quietly()
