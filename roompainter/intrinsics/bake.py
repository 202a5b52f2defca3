"""The PBR maps of a rig's instances: the final texture rendered into the rig's views, each view through the
estimator, the per-view maps merged into the atlases as the colour was, and seam-padded.

    maps = bake(views, textures, estimator, cfg, valid)         # TextureSet of 5 channels

The merge is the projector's (`Projector.merge`: the paper's dynamic merge, or the two-band merge where the
config sets it) with the stage's final exponent exp_end, so the maps agree across views where the colour does.
Texels no view of the rig sees take their values from the instance's seen texels (push-pull fill), so every
valid texel has a roughness and a metallic value.
"""
from __future__ import annotations

import torch

from ..config import Config
from ..render.texturing import TextureSet
from ..sampling.views import RigViews
from ..texture.padding import pad_textures

CHANNELS = 5            # albedo RGB (sRGB), roughness, metallic; all in [0, 1]


def estimate_views(views: RigViews, textures: TextureSet, estimator) -> torch.Tensor:
    """(N, H, W, 5) per-view maps of the textures rendered into the rig's views (black background)."""
    images = views.projector.render(textures, background=(0.0, 0.0, 0.0))
    return estimator(images).float()


def bake(views: RigViews, textures: TextureSet, estimator, cfg: Config, valid: torch.Tensor
         ) -> TextureSet:
    """The PBR maps of the atlases the rig's projector paints (its paint_instances), from the colour `textures`.

    Args:
        views: the rig's views (sampling/views.prepare).
        textures: the final colour textures (3 channels, all instances).
        estimator: (N, H, W, 3) sRGB -> (N, H, W, 5) on the same device (estimators.py).
        valid: (sum T^2,) bool texels on a chart.
    Returns:
        TextureSet of 5 channels (albedo RGB, roughness, metallic) over all instances, 0 outside the rig's
        instances.
    """
    per_view = estimate_views(views, textures, estimator)
    maps, seen = views.projector.merge(per_view, cfg.texture.exp_end)
    return pad_textures(maps, valid, seen, None, views.projector.paint_instances)
