"""A colourful procedural pattern painted from each texel's world position, for round-trip checks.

The pattern is smooth over centimetres (periods of 0.7 to 1.2 m), so bilinear resampling in render and
back-projection changes it by far less than 1/255 where geometry is resolved; any larger error is a real
misregistration (wrong UV convention, wrong row order, a texel landing on the wrong pixel).
"""
from __future__ import annotations

import math

import torch

from ..render.buffers import TexelMap
from ..render.texturing import TextureSet

_DIRS = torch.tensor([[0.8, 0.3, 0.5], [-0.2, 0.9, 0.4], [0.5, -0.4, 0.77]])
_PERIODS = torch.tensor([0.9, 1.2, 0.7])


def pattern_colour(position: torch.Tensor, instance: int) -> torch.Tensor:
    """(P, 3) world points -> (P, 3) RGB in [0.1, 0.9]; the phase differs per instance."""
    d = _DIRS.to(position.device)
    ph = (position @ d.T) * (2 * math.pi / _PERIODS.to(position.device)) + instance * 1.7
    return 0.5 + 0.4 * torch.sin(ph)


def pattern_textures(texel_maps: list[TexelMap], sizes: list[int], device=None) -> tuple[TextureSet, torch.Tensor]:
    """Paint every valid texel with the pattern. Returns (textures, valid (sum T^2,) bool)."""
    dev = device or (texel_maps[0].position.device if texel_maps else "cpu")
    tex = TextureSet.zeros(sizes, 3, dev)
    valid = torch.zeros(tex.data.shape[0], dtype=torch.bool, device=dev)
    offs = tex.offsets
    for m in texel_maps:
        s = sizes[m.instance]
        v = m.valid.to(dev).reshape(-1)
        view = tex.data[offs[m.instance]:offs[m.instance] + s * s]
        view[v] = pattern_colour(m.position.to(dev).reshape(-1, 3)[v], m.instance)
        valid[offs[m.instance]:offs[m.instance] + s * s] = v
    return tex, valid
