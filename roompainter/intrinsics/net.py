"""The demo estimator's network: a small U-Net from one sRGB view to its albedo, roughness and metallic.

    net = IntrinsicsNet()
    out = net(images, lit, geo)    # (N, 3, H, W) sRGB in [0, 1], (N,) 1 shaded / 0 unlit, (N, 5, H, W) geometry
                                   # planes (geometry_planes) -> (N, 5, H, W): albedo RGB, roughness, metallic

Four levels (full, 1/2, 1/4, 1/8 resolution), two 3x3 convolutions each: a receptive field of about 90 px, enough
to see a material's pattern and the part it lies on. Any H and W: the view is padded to a multiple of 8 and the
outputs cropped back. The network predicts the shading, not the albedo: albedo = image x exp(-s) with s its
log-shading per colour channel, so an unlit view (s = 0) keeps its own colours and detail, and only the lighting
has to be learnt. Roughness and metallic come through a sigmoid (`raw` gives all five before that: the training
loss takes metallic as a logit).

`lit`, a fourth input plane, says whether the view has lighting in it (1: shaded, as SDXL paints; 0: unlit, as
the demo model paints its albedo). Without it the network cannot tell a dark material from a dimly lit one, and
trained on both kinds it learns to take out about a tenth of the shading (benchmarks/notes/pbr_training.md). A
network made with `lit_input=False` (weights trained before the plane existed) takes three planes and ignores `lit`.

`geo`, five more planes (`geometry_planes`), is what the renderer knows of each pixel: its normal in camera
space, its normal's world-up component and its height in the room. Lighting follows the surface's orientation
and the lights hang under the ceiling, so with them the network can tell a face turned from the light from a
darker material, within a view as well as across views (benchmarks/notes/pbr_training.md). A network made with
`geometry_input=False` (weights trained before) ignores `geo`.
"""
from __future__ import annotations

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

WIDTHS = (16, 32, 64, 128)
CHANNELS = ("albedo_r", "albedo_g", "albedo_b", "roughness", "metallic")


GEOMETRY = ("normal_right", "normal_up", "normal_toward", "normal_world_up", "height")


def geometry_planes(pos: torch.Tensor, normal: torch.Tensor, mask: torch.Tensor, cameras, room) -> torch.Tensor:
    """The geometry planes of N views, the demo estimator's `geo` input, from the views' rendered geometry.

    pos: (N, H, W, 3) world positions, metres (Y up); normal: (N, H, W, 3) world normals (any length, either
    side); mask: (N, H, W) bool foreground; cameras: N cameras (cameras.Camera); room: (2, 3) the room's
    bounds (Scene.room_bounds), metres. Returns (N, H, W, 5) in [0, 1], 0 on the background: the unit normal
    turned to face the camera, in the camera's right/up/toward axes, then its world-up component (each mapped
    from [-1, 1]), then the height between floor (0) and ceiling (1).
    """
    dev = pos.device
    n = F.normalize(normal.float(), dim=-1)
    eyes = torch.as_tensor(np.stack([c.eye for c in cameras]), dtype=torch.float32, device=dev)
    axes = torch.as_tensor(np.stack([np.stack(c.basis()) for c in cameras]), dtype=torch.float32, device=dev)
    axes[:, 2] *= -1                                               # forward -> toward the camera
    v = eyes[:, None, None, :] - pos.float()
    n = torch.where((n * v).sum(-1, keepdim=True) < 0, -n, n)
    cam = torch.einsum("nhwc,nac->nhwa", n, axes)
    lo, hi = float(room[0][1]), float(room[1][1])
    height = ((pos[..., 1:2].float() - lo) / max(hi - lo, 1e-6)).clamp(0, 1)
    planes = torch.cat([(cam + 1) / 2, (n[..., 1:2] + 1) / 2, height], -1)
    return torch.where(mask[..., None], planes, torch.zeros_like(planes))


def _block(cin: int, cout: int) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(cin, cout, 3, padding=1), nn.GroupNorm(4, cout), nn.SiLU(),
                         nn.Conv2d(cout, cout, 3, padding=1), nn.GroupNorm(4, cout), nn.SiLU())


class IntrinsicsNet(nn.Module):
    def __init__(self, widths: tuple[int, ...] = WIDTHS, lit_input: bool = True, geometry_input: bool = True):
        super().__init__()
        self.widths, self.lit_input, self.geometry_input = tuple(widths), lit_input, geometry_input
        self.down = nn.ModuleList()
        cin = 3 + int(lit_input) + (len(GEOMETRY) if geometry_input else 0)
        for w in widths:
            self.down.append(_block(cin, w))
            cin = w
        self.up = nn.ModuleList(_block(widths[i + 1] + widths[i], widths[i]) for i in reversed(range(len(widths) - 1)))
        self.head = nn.Conv2d(widths[0], len(CHANNELS), 1)

    def raw(self, images: torch.Tensor, lit: torch.Tensor | float = 1.0, geo: torch.Tensor | None = None
            ) -> torch.Tensor:
        """(N, 3, H, W) sRGB in [0, 1], `lit` (N,) or a number (1 shaded, 0 unlit), `geo` (N, 5, H, W) geometry
        planes in [0, 1] (required where the network takes them) -> (N, 5, H, W): log-shading RGB, roughness
        and metallic logits."""
        h, w = images.shape[-2:]
        m = 2 ** (len(self.widths) - 1)
        x = images * 2 - 1
        if self.lit_input:
            plane = torch.as_tensor(lit, dtype=x.dtype, device=x.device).reshape(-1, 1, 1, 1)
            x = torch.cat([x, plane.expand(len(x), 1, h, w)], 1)
        if self.geometry_input:
            if geo is None or geo.shape[-3:] != (len(GEOMETRY), h, w):
                got = None if geo is None else tuple(geo.shape)
                raise ValueError(f"this estimator takes the views' geometry planes, (N, {len(GEOMETRY)}, {h}, {w}) "
                                 f"(intrinsics/net.py geometry_planes); got {got}")
            x = torch.cat([x, geo.to(x) * 2 - 1], 1)
        x = F.pad(x, (0, -w % m, 0, -h % m), mode="replicate")
        skips = []
        for i, blk in enumerate(self.down):
            x = blk(x if i == 0 else F.avg_pool2d(x, 2))
            skips.append(x)
        for blk, skip in zip(self.up, reversed(skips[:-1])):
            x = blk(torch.cat([F.interpolate(x, scale_factor=2, mode="nearest"), skip], 1))
        return self.head(x)[..., :h, :w]

    @staticmethod
    def decode(raw: torch.Tensor, images: torch.Tensor) -> torch.Tensor:
        """`raw` outputs of `images` -> (N, 5, H, W) in [0, 1]: albedo (sRGB), roughness, metallic."""
        albedo = (images * torch.exp(-raw[:, :3])).clamp(0, 1)
        return torch.cat([albedo, torch.sigmoid(raw[:, 3:])], 1)

    def forward(self, images: torch.Tensor, lit: torch.Tensor | float = 1.0, geo: torch.Tensor | None = None
                ) -> torch.Tensor:
        """(N, 3, H, W) sRGB in [0, 1], `lit` and `geo` as in `raw` -> (N, 5, H, W) in [0, 1]: albedo (sRGB),
        roughness, metallic."""
        return self.decode(self.raw(images, lit, geo), images)
