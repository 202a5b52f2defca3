"""Everything a sampling stage needs about its rig, made once before the loop: G-buffers, the projector, the
depth conditioning, the foreground mask and the prompts. Only latents, images and textures change inside.
"""
from __future__ import annotations

from dataclasses import dataclass

import torch

from ..cameras import Rig
from ..config import TextureConfig
from ..render.buffers import GBuffers, TexelMap
from ..render.texturing import TextureSet
from ..texture.projector import Projector
from ..timing import CLOCK


def depth_control(gb: GBuffers) -> torch.Tensor:
    """ControlNet depth conditioning: (N, 3, H, W) in [0, 1], inverse depth normalised per view over the
    foreground (near = white), background black."""
    inv = torch.where(gb.mask, 1.0 / gb.depth.clamp_min(1e-6), torch.zeros_like(gb.depth))
    n = inv.shape[0]
    flat = inv.reshape(n, -1)
    big = torch.finfo(inv.dtype).max
    lo = torch.where(gb.mask.reshape(n, -1), flat, torch.full_like(flat, big)).min(1).values
    hi = flat.max(1).values
    d = (inv - lo[:, None, None]) / (hi - lo).clamp_min(1e-9)[:, None, None]
    d = torch.where(gb.mask, d.clamp(0, 1), torch.zeros_like(d))
    return d.unsqueeze(1).expand(-1, 3, -1, -1).contiguous()


@dataclass
class RigViews:
    rig: Rig
    gb: GBuffers
    projector: Projector
    control: torch.Tensor          # (N, 3, H, W)
    prompts: list[str]
    reference: object = None       # the views' reference images (denoiser.ImageCondition), or None

    @property
    def mask(self) -> torch.Tensor:
        """(N, H, W) bool: pixels of textured instances."""
        return self.projector.fg_mask

    def composite(self, tex: TextureSet, painted: torch.Tensor, images: torch.Tensor) -> torch.Tensor:
        """M * R(T) + (1 - M) * I: the merged texture rendered into the views over the views' own images.

        M is the rendered painted coverage: unpainted texels are 0 in the merge, so R of the texture is
        already premultiplied by M and the composite is R(T) + (1 - M) I. Pixels whose texels no view
        painted keep the view's image, and chart borders need no padding.
        """
        out = self.projector.render(tex.with_coverage(painted), background=(0.0, 0.0, 0.0, 0.0))
        cov = out[..., 3:4].clamp(0, 1)
        return out[..., :3] + (1 - cov) * images


def prepare(rig: Rig, rast, texel_maps: list[TexelMap], sizes: list[int], cfg: TextureConfig,
            prompts: list[str], paint_instances: set[int] | None = None, draw: set[int] | None = None) -> RigViews:
    """The rig's views: G-buffers of the instances in `draw` (default the whole scene), the projector that
    paints `paint_instances` (default all), the depth control images and the prompts."""
    with CLOCK.section("rasterize"):
        gb = rast.gbuffers(rig.cameras, None if draw is None else sorted(draw))
        proj = Projector(gb, rig.cameras, texel_maps, sizes, cfg, paint_instances)
    return RigViews(rig, gb, proj, depth_control(gb), prompts)
