"""Where a run's time goes: one clock that the networks, the rasterizer and the texture step add their wall
time to, read per stage into a run's metrics (`time_breakdown`).

It sits below every layer (the diffusion side, rendering and texture space all report to it). On a GPU each
timed section synchronises the device before and after, so the seconds are the work's own, not the launch's.
"""
from __future__ import annotations

import contextlib
import time
from collections import defaultdict

import torch

# The parts a run's metrics name, in order; what the clock does not see is "other".
PARTS = ("unet", "controlnet", "vae", "text", "rasterize", "render", "projection_merge")


class Clock:
    """Seconds per part, summed over the sections timed since the clock was made."""

    def __init__(self):
        self.seconds: dict[str, float] = defaultdict(float)
        self._depth = 0          # nested sections count once, in the outermost part

    @contextlib.contextmanager
    def section(self, part: str, device: torch.device | str | None = None):
        if self._depth:
            yield
            return
        cuda = device is not None and torch.device(device).type == "cuda"
        if cuda:
            torch.cuda.synchronize(device)
        self._depth += 1
        t0 = time.perf_counter()
        try:
            yield
        finally:
            if cuda:
                torch.cuda.synchronize(device)
            self.seconds[part] += time.perf_counter() - t0
            self._depth -= 1

    def snapshot(self) -> dict[str, float]:
        return dict(self.seconds)


CLOCK = Clock()


def breakdown(before: dict[str, float], after: dict[str, float], total: float) -> dict[str, float]:
    """{part: seconds} between two snapshots, and "other": the rest of `total` seconds."""
    out = {p: round(after.get(p, 0.0) - before.get(p, 0.0), 4) for p in PARTS}
    out["other"] = round(max(total - sum(out.values()), 0.0), 4)
    out["total"] = round(total, 4)
    return out
