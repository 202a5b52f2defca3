"""`python -m roompainter.cli.child paint ...`: the `roompainter` CLI as a job server's child process.

It asks the kernel to kill it when the server that started it dies (Linux: PR_SET_PDEATHSIG), so a server killed
alone leaves no paint running that would hold the job's run folder when the next server resumes the job. Then it
is `roompainter` itself: the same flags, checks, one-line errors and exit codes.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import os
import signal
import sys

from .main import main

PR_SET_PDEATHSIG = 1
# The server's process id, which it passes in this variable: a child whose parent is already gone stops.
PARENT_ENV = "ROOMPAINTER_SERVER_PID"


def die_with_parent() -> None:
    """SIGKILL this process when its parent dies (Linux; elsewhere nothing)."""
    if not sys.platform.startswith("linux"):
        return
    parent = int(os.environ.get(PARENT_ENV) or os.getppid())
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
        libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):
        return
    if os.getppid() != parent:      # the parent died before the request took hold
        os._exit(1)


if __name__ == "__main__":
    die_with_parent()
    sys.exit(main())
