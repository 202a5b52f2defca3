"""Model-free measures of a painting: painted coverage of the surface and peak memory.

(The share of unpainted pixels in novel views is measured where the previews are rendered, in export.py.)
"""
from __future__ import annotations

import resource
import sys

import numpy as np
import torch

from .render.buffers import TexelMap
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


def reset_peak_memory() -> None:
    if torch.cuda.is_available():
        torch.cuda.reset_peak_memory_stats()


def peak_memory(device: torch.device) -> int:
    """Peak bytes: CUDA's allocator peak on a GPU, the process's peak resident set on the CPU."""
    if device.type == "cuda":
        return int(torch.cuda.max_memory_allocated(device))
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return int(rss if sys.platform == "darwin" else rss * 1024)
