"""Dynamic merge (the paper's Eq. 5): per-view textures blended by their view weights raised to exp(t); and the
two-band merge beyond the paper (`surface_interior`, `split_bands`, `band_merge`), which takes fine pattern from
the best view."""
from __future__ import annotations

import math

import torch
import torch.nn.functional as F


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


def _radius(sigma_px: float) -> int:
    return max(1, int(math.ceil(2 * sigma_px)))


def surface_interior(surface: torch.Tensor, sigma_px: float) -> torch.Tensor:
    """(N, H, W) int surface ids (the instance-id buffer; < 0 is background) -> (N, H, W) bool: pixels whose
    whole blur window of `split_bands` (2 sigma each way) shows their own surface and lies inside the image.
    It depends on the G-buffer only, so a rig computes it once."""
    r = _radius(sigma_px)
    k = 2 * r + 1
    sid = F.pad(surface[:, None].float(), (r, r, r, r), value=-2.0)     # the image border counts as an edge
    hi = F.max_pool2d(F.max_pool2d(sid, (1, k), stride=1), (k, 1), stride=1)
    lo = -F.max_pool2d(F.max_pool2d(-sid, (1, k), stride=1), (k, 1), stride=1)
    return (hi == lo)[:, 0]


def split_bands(images: torch.Tensor, interior: torch.Tensor, sigma_px: float) -> torch.Tensor:
    """Split view images into a low band (a Gaussian blur) and a high band (the rest: low + high = images),
    returned side by side as channels, the layout `band_merge` takes after back-projection.

    Off the `interior` (`surface_interior`), i.e. within 2 sigma of a change of surface (an instance's
    silhouette, the edge between two instances, the image border), the low band is the image itself and the
    high band is empty: a blur there would mix in the other surface, and the step would come back in the high
    band as a halo. So the fine band only ever holds a surface's own pattern, and those edge pixels merge as
    the paper merges them.

    Args:
        images: (N, H, W, C), values in [0, 1].
        interior: (N, H, W) bool, from `surface_interior` with the same sigma_px.
        sigma_px: the blur's standard deviation, pixels (rows and columns alike).
    Returns:
        (N, H, W, 2C): the low band's C channels, then the high band's.
    """
    r = _radius(sigma_px)
    g = [math.exp(-d * d / (2 * sigma_px * sigma_px)) for d in range(-r, r + 1)]
    total = sum(g)
    g = [v / total for v in g]

    def blur_along(t: torch.Tensor, dim: int) -> torch.Tensor:
        """(N, C, H, W) blurred along dim 3 (along rows) or 2 (along columns), by shifted adds: far faster on a
        CPU than a one-channel convolution. The zero padding reaches only pixels within r of the border, and
        those are not interior."""
        tp = F.pad(t, (r, r, 0, 0) if dim == 3 else (0, 0, r, r))
        out = torch.zeros_like(t)
        size = t.shape[dim]
        for i, wgt in enumerate(g):
            out.add_(tp.narrow(dim, i, size), alpha=wgt)
        return out

    n, h, w, c = images.shape
    blur = blur_along(blur_along(images.permute(0, 3, 1, 2).contiguous(), 3), 2).permute(0, 2, 3, 1)
    both = torch.empty((n, h, w, 2 * c), device=images.device, dtype=images.dtype)
    both[..., :c] = torch.where(interior[..., None], blur, images)
    torch.sub(images, both[..., :c], out=both[..., c:])
    return both


def band_merge(values: torch.Tensor, texel: torch.Tensor, weight: torch.Tensor, exponent: float,
               detail_exponent: float, num_texels: int, gamma: float = 1e-6) -> tuple[torch.Tensor, torch.Tensor]:
    """Two-band dynamic merge: the low band as the paper's `dynamic_merge` with `exponent`, the high band with
    the sharper `max(exponent, detail_exponent)`, then summed and clipped to [0, 1].

    Why: fine pattern that each view draws on its own (a small model's decoder adds it below its latents'
    8 x 8 blocks) does not line up between views, so averaging views cancels it and the merged texture comes
    out flatter than every view. With a sharp exponent the best-facing view alone gives a texel its fine
    pattern, while colour and shading, which MVIS has made to agree, are still blended as the paper does.

    Args:
        values: (M, 2C) back-projected values per (view, texel) pair: the low band's C channels, then the high's.
        texel, weight, num_texels, gamma: as `dynamic_merge`.
    Returns:
        data: (num_texels, C); painted: (num_texels,) bool.
    """
    # The two bands' `dynamic_merge`s, sharing the per-texel maximum and the weight ratios.
    c = values.shape[1] // 2
    wmax = torch.zeros(num_texels, device=values.device).scatter_reduce_(0, texel, weight, "amax")
    ratio = weight / wmax[texel].clamp_min(1e-12)
    seen = weight > 0

    def merged(band: int, e: float) -> tuple[torch.Tensor, torch.Tensor]:
        wn = ratio.pow(e) * seen
        den = torch.zeros(num_texels, device=values.device).index_add_(0, texel, wn)
        num = torch.zeros((num_texels, c), device=values.device).index_add_(
            0, texel, values[:, band * c:(band + 1) * c] * wn[:, None])
        return num / (den + gamma)[:, None], den > 0

    low, painted = merged(0, exponent)
    high, _ = merged(1, max(exponent, detail_exponent))
    return (low + high).clamp_(0, 1) * painted[:, None], painted
