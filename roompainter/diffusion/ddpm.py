"""The DDPM sampler of the paper (Eqs. 2-4), written out so that x0 can be replaced between the model call and
the posterior step (MVIS puts the texture-integrated x0 there).

Stable Diffusion's schedule: scaled-linear betas from 0.00085 to 0.012 over T = 1000; "leading" timestep
spacing with offset 1, so 50 steps visit t = 981, 961, ..., 21, 1.
"""
from __future__ import annotations

from dataclasses import dataclass

import torch


def alphas_cumprod(train_timesteps: int = 1000, beta_start: float = 0.00085, beta_end: float = 0.012
                   ) -> torch.Tensor:
    """(T,) float64 cumulative products of 1 - beta for the scaled-linear betas (training and sampling share it)."""
    betas = torch.linspace(beta_start ** 0.5, beta_end ** 0.5, train_timesteps, dtype=torch.float64) ** 2
    return torch.cumprod(1.0 - betas, 0)


def eps_from_v(v: torch.Tensor, x_t: torch.Tensor, alpha_bar: float) -> torch.Tensor:
    """A v-prediction model's output as the noise it implies: eps = sqrt(abar) v + sqrt(1 - abar) x_t
    (v = sqrt(abar) eps - sqrt(1 - abar) x0). The map is affine in v, so guidance may be applied before it."""
    return alpha_bar ** 0.5 * v + (1 - alpha_bar) ** 0.5 * x_t


class VPSchedule:
    """What every sampler shares over `alphas_cumprod` (T,) float64, in the VP form
    x_t = sqrt(abar_t) x0 + sqrt(1 - abar_t) eps; t = -1 is the clean end (abar 1)."""

    alphas_cumprod: torch.Tensor

    def alpha_bar(self, t: int) -> float:
        return float(self.alphas_cumprod[t]) if t >= 0 else 1.0

    def predict_x0(self, x_t: torch.Tensor, eps: torch.Tensor, t: int) -> torch.Tensor:
        """x0 = (x_t - sqrt(1 - abar_t) eps) / sqrt(abar_t) (the paper's Eq. 4, with abar in the denominator)."""
        a = self.alpha_bar(t)
        return (x_t - (1 - a) ** 0.5 * eps) / a ** 0.5

    def add_noise(self, x0: torch.Tensor, noise: torch.Tensor, t: int) -> torch.Tensor:
        """q(x_t | x0) (Eq. 1): the RePaint side of MVRS noises painted latents to a step."""
        if t < 0:
            return x0
        a = self.alpha_bar(t)
        return a ** 0.5 * x0 + (1 - a) ** 0.5 * noise


@dataclass
class DDPMSchedule(VPSchedule):
    """alphas_cumprod (T,) float64 and the sampling timesteps (S,) int64, descending."""

    alphas_cumprod: torch.Tensor
    timesteps: torch.Tensor
    train_timesteps: int
    kind = "ddpm"               # the sampler's name (diffusion/samplers.py has the others)

    @classmethod
    def make(cls, steps: int = 50, train_timesteps: int = 1000, beta_start: float = 0.00085,
             beta_end: float = 0.012, steps_offset: int = 1) -> "DDPMSchedule":
        ac = alphas_cumprod(train_timesteps, beta_start, beta_end)
        ratio = train_timesteps // steps
        ts = (torch.arange(steps, dtype=torch.int64) * ratio).flip(0) + steps_offset
        return cls(ac, ts, train_timesteps)

    def begin(self) -> None:
        """Start a trajectory (DDPM keeps no history; samplers.GridSampler's multistep solver does)."""

    def prev(self, t: int) -> int:
        return int(t) - self.train_timesteps // len(self.timesteps)

    def step(self, x_t: torch.Tensor, x0: torch.Tensor, t: int, noise: torch.Tensor | None) -> torch.Tensor:
        """One posterior step x_t -> x_{t-1} given x0 (Eqs. 2-3): mean + sigma_t * noise (no noise at the end)."""
        prev = self.prev(t)
        a_t, a_prev = self.alpha_bar(t), self.alpha_bar(prev)
        alpha_t = a_t / a_prev
        beta_t = 1 - alpha_t
        mean = (a_prev ** 0.5 * beta_t / (1 - a_t)) * x0 + (alpha_t ** 0.5 * (1 - a_prev) / (1 - a_t)) * x_t
        if prev < 0 or noise is None:
            return mean
        var = max((1 - a_prev) / (1 - a_t) * beta_t, 1e-20)
        return mean + var ** 0.5 * noise
