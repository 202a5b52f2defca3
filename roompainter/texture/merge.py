"""Dynamic merge (the paper's Eq. 5): per-view textures blended by their view weights raised to exp(t)."""
from __future__ import annotations

import torch


def merge_exponent(step: int, steps: int, start: float = 1.0, end: float = 6.0) -> float:
    """exp(t): rises linearly from `start` at the first sampling step to `end` at the last."""
    if steps <= 1:
        return float(end)
    return float(start + (end - start) * step / (steps - 1))


def dynamic_merge(values: torch.Tensor, texel: torch.Tensor, weight: torch.Tensor, exponent: float,
                  num_texels: int, gamma: float = 1e-6) -> tuple[torch.Tensor, torch.Tensor]:
    """T = sum_n W_n^e T_n / (sum_n W_n^e + gamma), texel by texel.

    The paper prints sum_n W_n (no exponent) in the denominator; that darkens every texel whenever e > 1
    (all views agreeing on a colour would not give that colour back), so the weights are normalised by the
    sum of the same powers. They are first divided by their per-texel maximum, which cancels in the ratio,
    so W^e cannot underflow at large e and gamma never darkens a texel that some view sees.

    Args:
        values: (M, C) back-projected values, one per (view, texel) pair.
        texel: (M,) int64 texel of each pair.
        weight: (M,) W_n of each pair, in [0, 1].
        exponent: e.
        num_texels: length of the output.
    Returns:
        data: (num_texels, C), 0 where unpainted; painted: (num_texels,) bool.
    """
    dev = values.device
    wmax = torch.zeros(num_texels, device=dev).scatter_reduce_(0, texel, weight, "amax")
    wn = (weight / wmax[texel].clamp_min(1e-12)).pow(exponent) * (weight > 0)
    num = torch.zeros((num_texels, values.shape[1]), device=dev).index_add_(0, texel, values * wn[:, None])
    den = torch.zeros(num_texels, device=dev).index_add_(0, texel, wn)
    return num / (den + gamma)[:, None], den > 0
