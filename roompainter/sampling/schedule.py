"""What happens at each sampling step: the phase (plain, texture integration, RePaint), guidance scale and
merge exponent, all from the config (the paper's supplement A.3, A.4 and A.6)."""
from __future__ import annotations

from dataclasses import dataclass

from ..config import PhaseConfig, SamplerConfig, TextureConfig
from ..texture.merge import merge_exponent

PLAIN, INTEGRATE = "plain", "integrate"


@dataclass
class Step:
    index: int
    t: int
    guidance: float
    exponent: float
    integrate: bool        # decode, merge in texture space, re-encode: x0 is replaced
    repaint: bool          # MVRS only: keep painted latents (noised to this step) under the painted mask


def phase_of(t: int, T: int, phases: PhaseConfig, index_in_alternate: int) -> str:
    """Phase at timestep t: T..first_end*T `first`; ..integrate_end*T integrate; ..alternate_end*T every other
    step integrates; then plain to the end."""
    f = t / T
    if f > phases.first_end:
        return "first"
    if f > phases.integrate_end:
        return INTEGRATE
    if f > phases.alternate_end:
        return INTEGRATE if index_in_alternate % 2 == 0 else PLAIN
    return PLAIN


def plan(timesteps, cfg: SamplerConfig, tex: TextureConfig, stage: str, use_integration: bool = True) -> list[Step]:
    """The per-step plan of a stage ("mvis" or "mvrs") over the given descending timesteps.

    In MVIS the first phase is plain sampling; in MVRS it is RePaint without texture projection, and RePaint
    continues (with projection) through the integration phase, as in the paper's Algorithm 2.
    """
    phases = cfg.mvis if stage == "mvis" else cfg.mvrs
    T = cfg.train_timesteps
    n = len(timesteps)
    out, alt = [], 0
    for i, t in enumerate(int(x) for x in timesteps):
        p = phase_of(t, T, phases, alt)
        if phases.alternate_end < t / T <= phases.integrate_end:
            alt += 1
        g = cfg.guidance_start + (cfg.guidance_end - cfg.guidance_start) * (i / max(n - 1, 1))
        integrate = use_integration and p == INTEGRATE
        repaint = stage == "mvrs" and t / T > phases.integrate_end
        out.append(Step(i, t, g, merge_exponent(i, n, tex.exp_start, tex.exp_end), integrate, repaint))
    return out
