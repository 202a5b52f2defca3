"""The samplers beyond the paper's DDPM, each written as "x0 from the model, then the step", so that MVIS and MVRS
put the texture-integrated x0 between the model call and the step as they do with DDPM (sampling/mvis.py).

    sampler = make_sampler(cfg.sampler)          # DDPMSchedule for "ddpm" (the paper), else a GridSampler
    sampler.begin()                              # forget a multistep solver's history (one per sampled rig)
    x = sampler.step(x, x0, t, noise)            # x_t -> x_prev on the sampler's grid, from the (integrated) x0

Every sampler shares DDPMSchedule's interface: `timesteps` (S,) descending, `alphas_cumprod` (T,), `prev(t)` the
next timestep of the grid (-1 after the last), `predict_x0`, `step`, `add_noise` (RePaint noises the known latents
to `prev(t)`, the level the step lands on). The timestep grids follow each sampler's recipe:

- ddim, dpmpp-2m: "leading" with offset 1, Stable Diffusion's scheduler config, the grid DDPM samples (981 ... 1);
- euler-trailing (SDXL-Lightning): "trailing", T - 1 down in steps of T / S (999, 749, 499, 249 at 4 steps);
- lcm, tcd: S steps taken from the 50-step grid the model was distilled on (`original_steps`), as diffusers'
  LCMScheduler and TCDScheduler pick them (999, 759, 499, 259 at 4 steps).

Every sampler's last step lands on x0 itself (t = -1, abar = 1), as DDPM's does; diffusers' TCD and LCM stop at
t = 0 (abar 0.99915), a difference below a latent's rounding.

x is in the VP form x_t = sqrt(abar_t) x0 + sqrt(1 - abar_t) eps throughout; eps is read back from x_t and the
x0 the step is given, so an integrated x0 moves the noise estimate with it.
"""
from __future__ import annotations

import math

import numpy as np
import torch

from .ddpm import DDPMSchedule, VPSchedule, alphas_cumprod

KINDS = ("ddpm", "ddim", "dpmpp-2m", "tcd", "lcm", "euler-trailing")


def timesteps_for(kind: str, steps: int, train_timesteps: int = 1000, original_steps: int = 50) -> torch.Tensor:
    """(S,) int64 descending timesteps of sampler `kind` at `steps` steps (see the module docstring)."""
    T = train_timesteps
    if kind in ("ddpm", "ddim", "dpmpp-2m"):
        return DDPMSchedule.make(steps, T).timesteps
    if kind == "euler-trailing":
        ts = np.round(np.arange(T, 0, -T / steps)).astype(np.int64) - 1
        return torch.from_numpy(ts[:steps].copy())
    if kind in ("lcm", "tcd"):
        origin = np.arange(1, min(original_steps, T) + 1) * (T // min(original_steps, T)) - 1
        rev = origin[::-1]
        if steps > len(rev):
            raise ValueError(f"{kind}: {steps} steps is more than the {len(rev)} of its original grid")
        ts = rev[np.floor(np.arange(steps) * (len(rev) / steps)).astype(np.int64)]
        return torch.from_numpy(ts.astype(np.int64).copy())
    raise ValueError(f"unknown sampler '{kind}' (expected {', '.join(KINDS)})")


class GridSampler(VPSchedule):
    """A sampler over an explicit timestep grid: DDIM (with eta), DPM-Solver++ 2M (data prediction), Euler with
    trailing timesteps (the deterministic Euler step of the probability-flow ODE, which in VP form is DDIM with
    eta 0), LCM's multistep sampling, and TCD's strategic stochastic sampling (gamma).

    Args:
        kind: one of KINDS but "ddpm".
        steps: sampling steps S.
        train_timesteps: T; the noise schedule is Stable Diffusion's scaled-linear one (ddpm.alphas_cumprod).
        eta: DDIM's eta (0: deterministic; 1: DDPM's variance).
        gamma: TCD's gamma (its scheduler's `eta`): the share of each step re-noised (0: deterministic).
        original_steps: LCM's and TCD's distillation grid.
    """

    def __init__(self, kind: str, steps: int, train_timesteps: int = 1000, eta: float = 0.0, gamma: float = 0.3,
                 original_steps: int = 50):
        self.kind, self.eta, self.gamma = kind, float(eta), float(gamma)
        self.train_timesteps = train_timesteps
        self.alphas_cumprod = alphas_cumprod(train_timesteps)
        self.timesteps = timesteps_for(kind, steps, train_timesteps, original_steps)
        ts = [int(t) for t in self.timesteps]
        self._next = dict(zip(ts, ts[1:] + [-1]))
        self._history: list[tuple[float, torch.Tensor]] = []    # dpmpp-2m: (lambda_t, x0) of the last step

    def begin(self) -> None:
        """Start a new trajectory (a multistep solver's history is per sampled rig)."""
        self._history = []

    def prev(self, t: int) -> int:
        return self._next[int(t)]

    def _eps(self, x_t: torch.Tensor, x0: torch.Tensor, a_t: float) -> torch.Tensor:
        return (x_t - a_t ** 0.5 * x0) / max(1 - a_t, 1e-12) ** 0.5

    def step(self, x_t: torch.Tensor, x0: torch.Tensor, t: int, noise: torch.Tensor | None) -> torch.Tensor:
        """x_t -> x_prev (prev = self.prev(t); x0 itself after the last step) from the given x0 (N, 4, h, w)."""
        prev = self.prev(t)
        a_t, a_prev = self.alpha_bar(t), self.alpha_bar(prev)
        if prev < 0:
            self._history = []
            return x0
        if self.kind in ("ddim", "euler-trailing"):
            eta = self.eta if self.kind == "ddim" else 0.0
            sigma = eta * ((1 - a_prev) / (1 - a_t) * (1 - a_t / a_prev)) ** 0.5
            out = a_prev ** 0.5 * x0 + max(1 - a_prev - sigma ** 2, 0.0) ** 0.5 * self._eps(x_t, x0, a_t)
            return out + sigma * noise if sigma > 0 and noise is not None else out
        if self.kind == "dpmpp-2m":
            return self._dpmpp_2m(x_t, x0, a_t, a_prev)
        if self.kind == "lcm":
            # LCM's multistep sampling: the consistency function's x0, noised afresh to the next timestep.
            return self.add_noise(x0, noise, prev) if noise is not None else x0
        if self.kind == "tcd":
            # TCD: the trajectory's point at s = (1 - gamma) prev (DDIM from t to s with the model's x0 and eps),
            # then forward noise from s back up to prev.
            s = int(math.floor((1 - self.gamma) * prev))
            a_s = self.alpha_bar(s)
            x_s = a_s ** 0.5 * x0 + (1 - a_s) ** 0.5 * self._eps(x_t, x0, a_t)
            if self.gamma <= 0 or noise is None or s == prev:
                return x_s
            r = a_prev / a_s
            return r ** 0.5 * x_s + (1 - r) ** 0.5 * noise
        raise ValueError(f"unknown sampler '{self.kind}'")

    def _dpmpp_2m(self, x_t, x0, a_t, a_prev):
        """DPM-Solver++ 2M (Lu et al. 2022, Algorithm 2), data prediction: the second-order step uses the last
        step's x0, which is the integrated one where that step integrated."""
        def lam(a):
            return 0.5 * math.log(a / (1 - a))
        l_t, l_prev = lam(a_t), lam(a_prev)
        h = l_prev - l_t
        d = x0
        if self._history:
            l_last, x0_last = self._history[-1]
            r = (l_t - l_last) / h
            d = (1 + 1 / (2 * r)) * x0 - (1 / (2 * r)) * x0_last
        self._history = [(l_t, x0)]
        sig_t, sig_prev = (1 - a_t) ** 0.5, (1 - a_prev) ** 0.5
        return (sig_prev / sig_t) * x_t - a_prev ** 0.5 * math.expm1(-h) * d


def make_sampler(kind: str = "ddpm", steps: int = 50, train_timesteps: int = 1000, eta: float = 0.0,
                 gamma: float = 0.3, original_steps: int = 50):
    """The sampler of `kind`: the paper's DDPMSchedule for "ddpm" (bit for bit as before), else a GridSampler."""
    if kind == "ddpm":
        return DDPMSchedule.make(steps, train_timesteps)
    if kind not in KINDS:
        raise ValueError(f"unknown sampler '{kind}' (expected {', '.join(KINDS)})")
    return GridSampler(kind, steps, train_timesteps, eta, gamma, original_steps)


def sampler_from(cfg) -> object:
    """make_sampler from a SamplerConfig."""
    return make_sampler(cfg.kind, cfg.steps, cfg.train_timesteps, cfg.eta, cfg.tcd_gamma, cfg.original_steps)
