"""What happens at each sampling step: the phase (plain, texture integration, RePaint), guidance scale and
merge exponent, all from the config (the paper's supplement A.3, A.4 and A.6)."""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
import torch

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


def phases_at(phases: PhaseConfig, res: int, reference_res: int, alphas_cumprod: torch.Tensor) -> PhaseConfig:
    """The phase boundaries for views of `res` px, given boundaries that hold at `reference_res` px.

    The paper states its boundaries as fractions of T for SDXL at 1024 px. At the same t, a smaller view keeps
    less of its structure: over a region of k pixels the noise averages down by sqrt(k), and a region of the
    room covers (res / reference_res)^2 as many pixels at `res` (the resolution argument of simple diffusion,
    Hoogeboom et al. 2023). So each boundary moves to the timestep whose signal-to-noise ratio
    abar / (1 - abar) is (reference_res / res)^2 times that at the paper's boundary, where the room's layout
    and colours are as far formed as they are at the paper's boundary in a 1024 px view. res == reference_res,
    or reference_res 0, keeps the boundaries as they are.

    alphas_cumprod: (T,) of the noise schedule. Returns a new PhaseConfig (fractions of T).
    """
    if reference_res <= 0 or res <= 0 or res == reference_res:
        return phases
    ac = alphas_cumprod.double().cpu().numpy()
    t = np.arange(len(ac), dtype=np.float64)
    log_snr = np.log(ac / (1 - ac))                         # (T,), falling with t
    gain = 2.0 * math.log(reference_res / res)

    def move(f: float) -> float:
        target = np.interp(f * len(ac), t, log_snr) + gain
        # np.interp wants rising x: read the falling log-SNR curve backwards.
        return float(np.interp(target, log_snr[::-1], t[::-1])) / len(ac)

    return dataclasses.replace(phases, first_end=move(phases.first_end), integrate_end=move(phases.integrate_end),
                               alternate_end=move(phases.alternate_end))


def stage_phases(cfg: SamplerConfig, res: int, alphas_cumprod: torch.Tensor) -> dict[str, PhaseConfig]:
    """{"mvis": PhaseConfig, "mvrs": PhaseConfig}: the boundaries each stage runs with at view size `res` px
    (`phases_at`). Made once per run (the sampling context); the sampler and the run's metrics both read it."""
    return {stage: phases_at(getattr(cfg, stage), res, cfg.phase_reference_res, alphas_cumprod)
            for stage in ("mvis", "mvrs")}


def boundaries_record(phases: dict[str, PhaseConfig]) -> dict:
    """{"mvis": {...}, "mvrs": {...}}: stage_phases' first_end, integrate_end and alternate_end (fractions of T),
    as a run's metrics record them."""
    return {stage: {k: round(getattr(ph, k), 4) for k in ("first_end", "integrate_end", "alternate_end")}
            for stage, ph in phases.items()}


def guidance_at(cfg: SamplerConfig, i: int, n: int) -> float:
    """The guidance scale of step i of n: linear from guidance_start to guidance_end (the paper's 10 -> 7). At
    most 1 the step runs the conditional half alone (denoiser.Denoiser.eps)."""
    return cfg.guidance_start + (cfg.guidance_end - cfg.guidance_start) * (i / max(n - 1, 1))


def evaluations_per_view(cfg: SamplerConfig, timesteps, strength: float = 1.0) -> int:
    """UNet evaluations one view makes over a stage on the grid `timesteps`: 2 a step with guidance, 1 without;
    with `strength` S < 1 (an edit) only the steps at or below S x T run (at least the last)."""
    ts = [int(t) for t in timesteps]
    n = len(ts)
    run = [i for i, t in enumerate(ts) if strength >= 1.0 or t <= strength * cfg.train_timesteps] or [n - 1]
    return sum(2 if guidance_at(cfg, i, n) > 1 else 1 for i in run)


def step_plan(timesteps, cfg: SamplerConfig, tex: TextureConfig, stage: str, use_integration: bool = True,
         res: int = 0, alphas_cumprod: torch.Tensor | None = None, phases: PhaseConfig | None = None) -> list[Step]:
    """The per-step plan of a stage ("mvis" or "mvrs") over the given descending timesteps.

    In MVIS the first phase is plain sampling; in MVRS it is RePaint without texture projection, and RePaint
    continues (with projection) through the integration phase, as in the paper's Algorithm 2. A sampler other
    than the paper's DDPM on a grid of at most `cfg.few_steps` steps integrates at every step after the first
    (the phases' fractions of T fall between its few timesteps: at 4 trailing steps they would integrate at two
    of the four), RePaint still following the phases in the first half of the steps, and never in the second.
    With the view size `res` (px) and the schedule's alphas_cumprod (T,), the boundaries move to that size
    (`phases_at`, `cfg.phase_reference_res`); without them they are the config's fractions as they stand.
    `phases`: the boundaries to use, already resolved (stage_phases).
    """
    if phases is None:
        phases = cfg.mvis if stage == "mvis" else cfg.mvrs
        if res and alphas_cumprod is not None:
            phases = phases_at(phases, res, cfg.phase_reference_res, alphas_cumprod)
    T = cfg.train_timesteps
    n = len(timesteps)
    few = cfg.kind != "ddpm" and 0 < n <= cfg.few_steps
    out, alt = [], 0
    for i, t in enumerate(int(x) for x in timesteps):
        p = phase_of(t, T, phases, alt)
        if phases.alternate_end < t / T <= phases.integrate_end:
            alt += 1
        g = guidance_at(cfg, i, n)
        integrate = use_integration and (i > 0 if few else p == INTEGRATE)
        # On few steps the second half never RePaints: the paper's MVRS ends with steps free of it (at 1024 px
        # those of t < 0.5 T: the second half of a 4-step trailing grid), and at a small view size (phases_at)
        # its boundary can fall below every timestep of the grid (256 px: 0.13 T), which would keep stage 1's
        # colours wherever it painted: the fast demo painted 6 of the fixture kitchen's 12 parts in the wrong
        # style so (style accuracy 0.42), 0.92 with the second half free (RESULTS.md "fast"; CHANGELOG 0.4.0).
        repaint = stage == "mvrs" and t / T > phases.integrate_end and not (few and i >= n // 2)
        out.append(Step(i, t, g, merge_exponent(i, n, tex.exp_start, tex.exp_end), integrate, repaint))
    return out
