"""Progress of long work: a tqdm bar on a terminal, else one status line per finished part.

`roompainter paint ... > log 2>&1` has no terminal to draw a bar on; a log file then gets a line per stage and
per instance, with the elapsed time and an ETA at the rate the parts have finished so far. The lines go
through the "roompainter" logger (the CLIs print INFO lines to stderr; --quiet silences them).
"""
from __future__ import annotations

import logging
import sys
import time

from tqdm import tqdm

log = logging.getLogger("roompainter")


def minutes(seconds: float) -> str:
    return f"{seconds:.0f} s" if seconds < 90 else f"{seconds / 60:.1f} min"


def eta_s(elapsed: float, done: int, left: int) -> float | None:
    """Seconds left for `left` parts at the rate `done` parts took `elapsed` seconds; None when nothing is left
    or nothing was measured."""
    return elapsed / done * left if done > 0 and left > 0 else None


def eta(elapsed: float, done: int, left: int) -> str:
    """`eta_s` as text: '-' when nothing is left, 'unknown' when nothing was measured."""
    s = eta_s(elapsed, done, left)
    return "-" if left <= 0 else "unknown" if s is None else minutes(s)


class Progress:
    """Counts finished parts of a job of `total` parts.

    Args:
        total: parts in all (instances of stage 2, jobs of a batch).
        desc: what the parts belong to ("stage 2").
        quiet: neither bar nor lines.
        tty: draw a bar (default: when stderr is a terminal); otherwise write lines.
    """

    def __init__(self, total: int, desc: str, unit: str, quiet: bool = False, tty: bool | None = None):
        self.total, self.desc = total, desc
        self.bar_on = not quiet and (sys.stderr.isatty() if tty is None else tty)
        self.lines_on = not quiet and not self.bar_on
        self.bar = tqdm(total=total, desc=desc, unit=unit, disable=not self.bar_on)
        self.t0 = time.perf_counter()
        self.done = 0          # parts finished so far, skipped ones included
        self.worked = 0        # parts finished by this process (what the rate is measured on)

    def set_postfix(self, text: str) -> None:
        self.bar.set_postfix_str(text)

    def update(self, what: str, skipped: bool = False) -> None:
        """One more part finished (`what` says which and how); `skipped`: it was done before (resume)."""
        self.done += 1
        if not skipped:
            self.worked += 1
        self.bar.update(1)
        if self.lines_on:
            elapsed = time.perf_counter() - self.t0
            log.info("%s: %d/%d %s; elapsed %s, ETA %s", self.desc, self.done, self.total, what, minutes(elapsed),
                     eta(elapsed, self.worked, self.total - self.done))

    def close(self) -> None:
        self.bar.close()
