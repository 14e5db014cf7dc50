"""Imported only by the multiprocessing fork server that :mod:`luxogp.search.pool` starts.

A SIGTERM sent to the whole process group (``kill -- -PGID``, a batch
scheduler's ``scancel``) would otherwise kill the fork server, and
multiprocessing then reports every worker as dead (its status pipe closes).
The server and the workers it forks ignore SIGTERM; the parent stops the run,
and the server exits when the parent does.
"""

import signal

signal.signal(signal.SIGTERM, signal.SIG_IGN)
