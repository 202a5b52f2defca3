"""Model-free measures of a painting: coverage, unpainted pixels in novel views, seams, memory.

CLIP and aesthetic scores (which need their own weights) live in `roompainter.eval`.
"""
from __future__ import annotations

import resource
import sys

import numpy as np
import torch

from .render.buffers import GBuffers, TexelMap
from .render.texturing import TextureSet
from .scene.model import Scene


def coverage(scene: Scene, texel_maps: list[TexelMap], painted: torch.Tensor, instances=None) -> float:
    """Area-weighted fraction of the surface whose texels are painted.

    Each atlas's painted share of its valid texels, weighted by the instance's surface area (xatlas packs
    charts at a near-uniform texel density, so texel counts stand for area within one atlas).
    """
    sizes = [int(i.texture_size or 0) for i in scene.instances]
    offs = np.concatenate([[0], np.cumsum([s * s for s in sizes])])
    num = den = 0.0
    for m in texel_maps:
        k = m.instance
        if instances is not None and k not in instances:
            continue
        v = m.valid.reshape(-1).to(painted.device)
        nv = int(v.sum())
        if nv == 0:
            continue
        p = painted[offs[k]:offs[k + 1]][v]
        a = scene.instances[k].area
        num += a * float(p.float().mean())
        den += a
    return num / den if den else 0.0


def unpainted_fraction(gb: GBuffers, painted_tex: TextureSet, render_fn) -> float:
    """Share of foreground pixels whose surface shows unpainted texels (coverage below one half)."""
    cov = render_fn(painted_tex)[..., 0]
    m = gb.mask.to(cov.device)
    if not m.any():
        return 0.0
    return float((cov[m] < 0.5).float().mean())


def seam_score(images: torch.Tensor, gb: GBuffers, sizes: list[int]) -> dict:
    """Colour jump across chart borders against the jump inside charts, in rendered images.

    A chart border is where two horizontally or vertically neighbouring pixels of the same instance map to UVs
    more than two texels apart (the surface is continuous there, its texture layout is not). The score is the
    mean absolute RGB step across such pairs divided by the mean step between neighbours inside a chart:
    1.0 means seams are invisible.
    """
    img = images.float()
    inst = gb.instance.to(img.device)
    uv = gb.uv.to(img.device)
    size = torch.tensor([max(s, 1) for s in sizes], device=img.device, dtype=torch.float32)
    seam_steps, inner_steps = [], []
    for dim in (1, 2):
        a = slice(None, -1)
        b = slice(1, None)
        if dim == 1:
            ia, ib, ua, ub, ca, cb = inst[:, a], inst[:, b], uv[:, a], uv[:, b], img[:, a], img[:, b]
        else:
            ia, ib, ua, ub, ca, cb = inst[:, :, a], inst[:, :, b], uv[:, :, a], uv[:, :, b], img[:, :, a], img[:, :, b]
        same = (ia == ib) & (ia >= 0)
        t = size[ia.clamp_min(0).long()]
        jump = ((ua - ub).abs().max(-1).values * t) > 2.0
        step = (ca - cb).abs().mean(-1)
        seam_steps.append(step[same & jump])
        inner_steps.append(step[same & ~jump])
    seam = torch.cat(seam_steps)
    inner = torch.cat(inner_steps)
    s = float(seam.mean()) if len(seam) else 0.0
    i = float(inner.mean()) if len(inner) else 0.0
    return {"seam_step": s, "inner_step": i, "seam_ratio": s / i if i > 0 else 0.0, "seam_pixels": int(len(seam))}


def reset_peak_memory() -> None:
    if torch.cuda.is_available():
        torch.cuda.reset_peak_memory_stats()


def peak_memory(device: torch.device) -> int:
    """Peak bytes: CUDA's allocator peak on a GPU, the process's peak resident set on the CPU."""
    if device.type == "cuda":
        return int(torch.cuda.max_memory_allocated(device))
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return int(rss if sys.platform == "darwin" else rss * 1024)
