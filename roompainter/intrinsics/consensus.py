"""One roughness and one metallic value per part of an instance (config pbr.consensus "part"; beyond the paper).

    maps = part_consensus(maps, texel_maps, scene, ks)      # 5-channel TextureSet, in place; returns it

A part is a furniture instance whole, or one of the room frame's floor, walls and ceiling (its texels split by
their normal, `frame_parts`). Over each part's valid texels, its roughness becomes their mean and its metallic
their median; the albedo stays per texel. Why: an estimator reads a part's material view by view and pixel by
pixel, so where a painting is ambiguous a piece comes out partly metal or patchy in roughness, though most
objects and room surfaces are one material (the demo world's always are). For a part of one true roughness the
mean is never further from it than the texels are on average (|E x - t| <= E|x - t|), where a median of a skewed
spread can be; metallic is nearly 0 or 1, and its median is what most of the part was read as.
It is an option, off by default: a real object of several materials (a lamp's metal foot and fabric shade)
would be made one. The demo model's profile turns it on (RESULTS "pbr_paint_*" measures both).
"""
from __future__ import annotations

import torch

from ..render.buffers import TexelMap
from ..render.texturing import TextureSet

FACING = 0.7          # |normal . up| above which a room-frame texel is floor (faces up) or ceiling (faces down)
ROUGHNESS, METALLIC = 3, 4          # the maps' channels (bake.py: albedo RGB, roughness, metallic)


def frame_parts(normal: torch.Tensor) -> torch.Tensor:
    """(..., 3) unit normals, Y up -> (...) long: 0 floor (faces up), 1 wall, 2 ceiling (faces down)."""
    ny = normal[..., 1]
    out = torch.ones(ny.shape, dtype=torch.long, device=normal.device)
    out[ny > FACING] = 0
    out[ny < -FACING] = 2
    return out


def part_consensus(maps: TextureSet, texel_maps: list[TexelMap], scene, ks: list[int]) -> TextureSet:
    """Set the roughness and metallic of instances `ks` to one value per part (the mean roughness and the
    median metallic over the part's valid texels). `maps`: 5 channels over all instances; `texel_maps[k]`:
    instance k's (T, T) texel map (valid, normal); `scene`: its instances' `is_room_frame`. Changes `maps` in
    place and returns it."""
    offs = maps.offsets
    for k in ks:
        s = maps.sizes[k]
        if not s:
            continue
        m = texel_maps[k]
        valid = m.valid.reshape(-1).to(maps.data.device)
        labels = frame_parts(m.normal.reshape(-1, 3)).to(valid.device) if scene.instances[k].is_room_frame \
            else torch.zeros_like(valid, dtype=torch.long)
        data = maps.data[offs[k]:offs[k + 1]]
        for part in labels[valid].unique().tolist():
            sel = valid & (labels == part)
            data[sel, ROUGHNESS] = data[sel, ROUGHNESS].mean()
            data[sel, METALLIC] = data[sel, METALLIC].median()
    return maps
