"""Seam padding: fill texels outside charts (and unpainted texels next to painted ones) from painted
neighbours, so that bilinear sampling at chart borders never pulls in black.

Per atlas, in torch: first a few rings of dilation (each empty texel next to painted ones takes their mean),
so the texels just outside a chart continue that chart's own colours; then push-pull for everything else:
the known texels are averaged down a pyramid (push) and every level fills its holes from the coarser one
(pull). The whole atlas is covered in O(T^2) work with no per-texel loop.
"""
from __future__ import annotations

import torch
import torch.nn.functional as F

from ..render.texturing import TextureSet

DILATE_RINGS = 4   # texels past a chart's edge that continue the chart's own colours


def push_pull(color: torch.Tensor, alpha: torch.Tensor) -> torch.Tensor:
    """Fill a texture's holes from its known texels.

    Args:
        color: (T, T, C) values; alpha: (T, T) float weights in [0, 1] (1 = known).
    Returns:
        (T, T, C) with every texel filled (unchanged where alpha is 1); zeros if nothing is known.
    """
    t = color.shape[0]
    size = 1 << max(0, (t - 1).bit_length())
    c = color.permute(2, 0, 1).unsqueeze(0)                        # (1, C, T, T)
    a = alpha[None, None].to(c.dtype)
    if size != t:
        c = F.pad(c, (0, size - t, 0, size - t))
        a = F.pad(a, (0, size - t, 0, size - t))
    levels = [(c * a, a)]
    while levels[-1][1].shape[-1] > 1:
        pc, pa = levels[-1]
        levels.append((F.avg_pool2d(pc, 2), F.avg_pool2d(pa, 2)))
    pc, pa = levels[-1]
    filled = pc / pa.clamp_min(1e-12)
    for pc, pa in reversed(levels[:-1]):
        up = F.interpolate(filled, scale_factor=2, mode="bilinear", align_corners=False)
        known = pc / pa.clamp_min(1e-12)
        # Fully known texels keep their value; partly known ones (coarse averages) blend with the coarser fill.
        w = (pa * 1.0).clamp(0, 1)
        filled = known * w + up * (1 - w)
    return filled[0, :, :t, :t].permute(1, 2, 0).contiguous()


_SHIFTS = [(dy, dx) for dy in range(3) for dx in range(3)]     # a 3x3 window, in avg_pool2d's order


def _box_mean_at(x: torch.Tensor, r: torch.Tensor, q: torch.Tensor) -> torch.Tensor:
    """(C, Q): the 3x3 box means of (C, H + 2, W + 2) `x` (zero-padded by one) at texels (r, q) of the unpadded
    image, summed in avg_pool2d's order and divided by 9 as it does, so they are its values bit for bit."""
    out = x[:, r, q].clone()
    for dy, dx in _SHIFTS[1:]:
        out.add_(x[:, r + dy, q + dx])
    return out / 9


def dilate(color: torch.Tensor, alpha: torch.Tensor, rings: int) -> tuple[torch.Tensor, torch.Tensor]:
    """Grow the known region by `rings` texels: (T, T, C), (T, T) -> the same, alpha 1 on the new ring.

    Each new texel takes the mean of its known 3x3 neighbours (the ratio of the box means of colour x alpha and of
    alpha). Only the ring's texels are computed (the neighbours of the last ring that are still unknown), not a
    pooling of the whole atlas per ring: the same values, several times faster on an atlas of charts.
    """
    h, w, _ = color.shape
    c = color.permute(2, 0, 1).contiguous()
    known = alpha > 0
    ap = F.pad(known.to(c.dtype)[None], (1, 1, 1, 1))            # (1, T + 2, T + 2) alpha, zero border
    cp = F.pad(c * known.to(c.dtype), (1, 1, 1, 1))               # (C, T + 2, T + 2) colour x alpha
    if rings > 0:
        near = F.max_pool2d(ap[None], 3, stride=1, padding=1)[0, 0, 1:-1, 1:-1] > 0
        r, q = (near & ~known).nonzero(as_tuple=True)
    for ring in range(max(rings, 0)):
        if r.numel() == 0:
            break
        val = _box_mean_at(cp, r, q) / _box_mean_at(ap, r, q)[0].clamp_min(1e-12)
        c[:, r, q] = val
        ap[0, r + 1, q + 1] = 1.0
        cp[:, r + 1, q + 1] = val                                  # x alpha = 1, as a pooling would read it
        if ring + 1 < rings:
            rr = torch.cat([r + dy - 1 for dy, _ in _SHIFTS])
            qq = torch.cat([q + dx - 1 for _, dx in _SHIFTS])
            inside = (rr >= 0) & (rr < h) & (qq >= 0) & (qq < w)
            flat = torch.unique(rr[inside] * w + qq[inside])
            r, q = flat // w, flat % w
            still = ap[0, r + 1, q + 1] == 0
            r, q = r[still], q[still]
    return c.permute(1, 2, 0), ap[0, 1:-1, 1:-1].clone()


def pad_textures(textures: TextureSet, valid: torch.Tensor, painted: torch.Tensor, radius: int | None,
                 instances: set[int] | None = None, reach: int | None = None) -> TextureSet:
    """Seam-pad every atlas.

    Texels outside charts (not `valid`) are all filled; valid texels that are not `painted` are filled only
    within `radius` texels of a painted one (holes further in stay unpainted: stage 2 repaints them); radius
    None fills them all.

    Args:
        textures: the textures; valid, painted: (sum T^2,) bool.
        instances: pad only these atlases (default all); the others are copied as they are.
        reach: fill only the texels within `reach` rings of painted ones (dilation alone, no push-pull) and leave
            the rest as they are: what bilinear lookups at points on the charts read, at about half the cost,
            for data that is only ever rendered (training/pbr.py). None: fill as above.
    Returns:
        a new TextureSet; painted texels unchanged.
    """
    out = textures.clone()
    offs = textures.offsets
    for k, s in enumerate(textures.sizes):
        if s == 0 or (instances is not None and k not in instances):
            continue
        sl = slice(offs[k], offs[k + 1])
        p = painted[sl].view(s, s)
        if not p.any():
            continue
        v = valid[sl].view(s, s)
        if reach is None:
            filled = push_pull(*dilate(textures.view(k), p.float(), DILATE_RINGS))
        else:
            filled = dilate(textures.view(k), p.float(), reach)[0]
        if radius is None:
            near = torch.ones_like(p)
        else:
            near = F.max_pool2d(p[None, None].float(), 2 * radius + 1, stride=1, padding=radius)[0, 0] > 0 \
                if radius > 0 else torch.zeros_like(p)
        fill = ~p & (~v | near)
        view = out.view(k)
        view[fill] = filled[fill]
    return out
