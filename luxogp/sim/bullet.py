"""The pybullet module, imported without its build-time banner.

pybullet's C extension writes "pybullet build time: ..." to file descriptor 2
when it is first imported, which would put a second line in front of every
one-line error message and into every worker's output.  Importing it through
here sends that one write to the null device; errors raised by the import
itself still propagate as exceptions.
"""

from __future__ import annotations

import os
import sys


def _import_quietly():
    if "pybullet" in sys.modules:
        return sys.modules["pybullet"]
    sys.stderr.flush()
    saved = os.dup(2)
    try:
        null = os.open(os.devnull, os.O_WRONLY)
        try:
            os.dup2(null, 2)
        finally:
            os.close(null)
        import pybullet
    finally:
        os.dup2(saved, 2)
        os.close(saved)
    return pybullet


pb = _import_quietly()
