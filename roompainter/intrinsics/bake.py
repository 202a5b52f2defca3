"""The PBR maps of a rig's instances: the final texture rendered into the rig's views, each view through the
estimator, the per-view maps merged into the atlases as the colour was, and seam-padded.

    maps = bake(views, textures, estimator, cfg, valid, surface, room)   # TextureSet of 5 channels

The merge is the projector's (`Projector.merge`: the paper's dynamic merge, or the two-band merge where the
config sets it) with the stage's final exponent exp_end, so the maps agree across views where the colour does.
Texels no view of the rig sees take their values from the instance's seen texels (push-pull fill), so every
valid texel has a roughness and a metallic value.
"""
from __future__ import annotations

import torch

from ..config import Config
from ..render.buffers import TexelMap
from ..render.texturing import TextureSet
from ..sampling.views import RigViews
from ..texture.padding import DILATE_RINGS, pad_textures
from .net import geometry_planes

CHANNELS = 5            # albedo RGB (sRGB), roughness, metallic; all in [0, 1]


def surface_set(texel_maps: list[TexelMap], sizes: list[int], valid: torch.Tensor, device,
                reach: int | None = DILATE_RINGS) -> TextureSet:
    """The atlases' geometry as a 6-channel TextureSet: each texel's world position (metres) and normal, for
    rendering the views' geometry (estimate_views). Seam-padded from the `valid` (sum T^2,) texels, so that
    bilinear taps at a chart's border read the chart's own geometry, as the estimator's training views did
    (`reach`: pad_textures'). It is only ever rendered, and a render's taps lie within a texel of a chart, so the
    default fills the dilation's rings alone: the same values there as a full padding (whose push-pull keeps
    them), at a fraction of its cost; None pads it all."""
    geo = TextureSet(sizes, torch.cat([torch.cat([m.position.reshape(-1, 3), m.normal.reshape(-1, 3)], 1)
                                       for m in texel_maps]).float().to(device))
    return pad_textures(geo, valid.to(device), valid.to(device), radius=0, reach=reach)


def estimate_views(views: RigViews, textures: TextureSet, estimator, surface: TextureSet | None = None,
                   room=None) -> torch.Tensor:
    """(N, H, W, 5) per-view maps of the textures rendered into the rig's views (black background). An
    estimator that takes geometry (`takes_geometry`) is given the views' geometry planes (net.py), rendered from
    `surface` (surface_set) with the room's (2, 3) bounds `room`, metres."""
    images = views.projector.render(textures, background=(0.0, 0.0, 0.0))
    if not getattr(estimator, "takes_geometry", False):
        return estimator(images).float()
    if surface is None or room is None:
        raise ValueError("this PBR estimator takes the views' geometry: give bake the surface set and room bounds")
    g = views.projector.render(surface, background=(0.0,) * surface.channels)
    geometry = geometry_planes(g[..., :3], g[..., 3:6], views.mask, views.rig.cameras, room)
    return estimator(images, geometry).float()


def bake(views: RigViews, textures: TextureSet, estimator, cfg: Config, valid: torch.Tensor,
         surface: TextureSet | None = None, room=None) -> TextureSet:
    """The PBR maps of the atlases the rig's projector paints (its paint_instances), from the colour `textures`.

    Args:
        views: the rig's views (sampling/views.prepare).
        textures: the final colour textures (3 channels, all instances).
        estimator: (N, H, W, 3) sRGB -> (N, H, W, 5) on the same device (estimators.py).
        valid: (sum T^2,) bool texels on a chart.
        surface, room: the atlases' geometry (surface_set) and the room's (2, 3) bounds, metres, for an
            estimator that takes the views' geometry (the demo estimator).
    Returns:
        TextureSet of 5 channels (albedo RGB, roughness, metallic) over all instances, 0 outside the rig's
        instances.
    """
    per_view = estimate_views(views, textures, estimator, surface, room)
    maps, seen = views.projector.merge(per_view, cfg.texture.exp_end)
    return pad_textures(maps, valid, seen, None, views.projector.paint_instances)
