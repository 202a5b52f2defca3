"""The projector: R^-1 (views -> per-view textures) and R (textures -> views) for one rig.

Geometry does not change while sampling, so everything that depends only on geometry is gathered once, when
the projector is built: for each view, the texels it sees and the four image pixels each one samples, and
for each foreground pixel the four texels it samples. Each sampling step then costs two fused gathers
(`embedding_bag`) and one scatter-add.

Back-projection is texel-centric. A texel of an atlas is kept for view n when
  - it projects inside the image, in front of the near plane;
  - its surface faces the camera (normal . direction-to-camera > 0);
  - the pixel it falls on shows the texel's own face, or the same instance at the same depth:
    |z_texel - z_pixel| <= tol x z_pixel, with tol = TextureConfig.depth_tolerance (1% by default; a texel
    between pixel centres differs from the nearest pixel's depth by the surface slope over half a pixel; the
    face test covers grazing angles, where that slope is steep).
Its value is a bilinear sample of the image over those of its four neighbouring pixels that pass the same
instance-and-depth test (weights renormalised), so neither the background nor an occluder bleeds into it.
"""
from __future__ import annotations

from dataclasses import dataclass

import torch

from ..cameras import Camera
from ..config import TextureConfig
from ..render.buffers import GBuffers, TexelMap
from ..render.texturing import TextureSet, bilinear_taps, gather_bilinear, texel_offsets
from ..timing import CLOCK
from .merge import band_merge, dynamic_merge, split_bands, surface_interior


@dataclass
class ViewTexels:
    """Texels seen by the rig's views, concatenated over views (M entries in all).

    Attributes:
        texel: (M,) int64 row in TextureSet.data.
        view: (M,) int64 view index.
        taps: (M, 4) int64 rows in the flattened (N * H * W) images.
        tap_weights: (M, 4) float32, renormalised over valid taps.
        weight: (M,) float32 W_n = R^-1(S_n): the back-projected normal-cosine similarity, in [0, 1], scaled
            down where only some of the texel's pixels show its surface (see below).
    """

    texel: torch.Tensor
    view: torch.Tensor
    taps: torch.Tensor
    tap_weights: torch.Tensor
    weight: torch.Tensor


def project_points(cam: Camera, pos: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """World points (Q, 3) -> pixel coordinates x, y (pixel units, row 0 at the top) and view depth z (m)."""
    dev = pos.device
    view = torch.as_tensor(cam.view_matrix(), dtype=torch.float32, device=dev)
    pv = pos @ view[:3, :3].T + view[:3, 3]
    z = -pv[:, 2]
    f = 1.0 / torch.tan(torch.tensor(cam.fov_y / 2, dtype=torch.float32))
    zc = z.clamp_min(1e-9)
    ndc_x = pv[:, 0] * (f / (cam.width / cam.height)) / zc
    ndc_y = pv[:, 1] * f / zc
    x = (ndc_x + 1) * 0.5 * cam.width
    y = (1 - ndc_y) * 0.5 * cam.height
    return x, y, z


class Projector:
    """Back-projection, dynamic merge and rendering for one rig.

    Args:
        gb: the rig's G-buffers (N views of H x W).
        cameras: the rig's cameras, in the same order.
        texel_maps: the atlases' texel maps.
        sizes: (K,) texture side per instance (TextureSet.sizes).
        cfg: depth tolerance and merge parameters.
        paint_instances: instance ids that may receive paint (default all). Stage 2 paints one instance;
            the others still occlude it through the depth test.
    """

    def __init__(self, gb: GBuffers, cameras: list[Camera], texel_maps: list[TexelMap], sizes: list[int],
                 cfg: TextureConfig | None = None, paint_instances: set[int] | None = None):
        self.cfg = cfg or TextureConfig()
        self.gb = gb
        self.sizes = list(sizes)
        self.offsets = offsets = texel_offsets(self.sizes)
        self.num_texels = offsets[-1]
        dev = gb.device
        self.device = dev
        n, h, w = gb.shape
        self.shape = (n, h, w)
        self.paint_instances = None if paint_instances is None else set(paint_instances)
        self._interior: torch.Tensor | None = None     # (N, H, W) bool, for the two-band merge
        self._seen: tuple[torch.Tensor, torch.Tensor] | None = None    # (texels seen, each pair's row among them)
        maps = [m for m in texel_maps if paint_instances is None or m.instance in paint_instances]

        # All candidate texels of the paintable atlases.
        tex_idx, pos, nrm, inst, face = [], [], [], [], []
        for m in maps:
            v = m.valid.to(dev).reshape(-1)
            sel = torch.nonzero(v).squeeze(1)
            tex_idx.append(sel + offsets[m.instance])
            pos.append(m.position.to(dev).reshape(-1, 3)[sel])
            nrm.append(m.normal.to(dev).reshape(-1, 3)[sel])
            inst.append(torch.full((len(sel),), m.instance, device=dev, dtype=torch.int32))
            face.append(m.face.to(dev).reshape(-1)[sel])
        empty = not tex_idx
        tex_idx = torch.cat(tex_idx) if not empty else torch.zeros(0, dtype=torch.int64, device=dev)
        pos = torch.cat(pos) if not empty else torch.zeros((0, 3), device=dev)
        nrm = torch.cat(nrm) if not empty else torch.zeros((0, 3), device=dev)
        inst = torch.cat(inst) if not empty else torch.zeros(0, dtype=torch.int32, device=dev)
        face = torch.cat(face) if not empty else torch.zeros(0, dtype=torch.int32, device=dev)

        depth = gb.depth.reshape(n, -1)
        pinst = gb.instance.reshape(n, -1)
        pface = gb.face.reshape(n, -1)
        sim = gb.similarity.reshape(n, -1)
        tol = self.cfg.depth_tolerance
        parts = []
        for k, cam in enumerate(cameras):
            x, y, z = project_points(cam, pos)
            eye = torch.as_tensor(cam.eye, dtype=torch.float32, device=dev)
            facing = (nrm * (eye - pos)).sum(1) > 0
            ok = (z > cam.near) & (x >= 0) & (x < w) & (y >= 0) & (y < h) & facing
            sel = torch.nonzero(ok).squeeze(1)
            xs, ys, zs, it, fc = x[sel], y[sel], z[sel], inst[sel], face[sel]

            def same_surface(px, py):
                """(Q,) bool: pixel (px, py) shows this texel's face, or its instance at this texel's depth.

                The face test is exact at any angle; the depth test covers the neighbouring faces.
                """
                inb = (px >= 0) & (px < w) & (py >= 0) & (py < h)
                flat = (py.clamp(0, h - 1) * w + px.clamp(0, w - 1))
                dz = depth[k][flat]
                same_face = pface[k][flat] == fc
                return inb & (pinst[k][flat] == it) & (same_face | ((zs - dz).abs() <= tol * dz)), flat

            near_ok, _ = same_surface(xs.long(), ys.long())
            sel, xs, ys, zs, it, fc = sel[near_ok], xs[near_ok], ys[near_ok], zs[near_ok], it[near_ok], fc[near_ok]
            # Bilinear taps over pixel centres (pixel j has its centre at x = j + 0.5).
            gx, gy = xs - 0.5, ys - 0.5
            x0, y0 = torch.floor(gx).long(), torch.floor(gy).long()
            fx, fy = gx - x0, gy - y0
            taps, wts = [], []
            for dy, dx, wt in ((0, 0, (1 - fx) * (1 - fy)), (0, 1, fx * (1 - fy)),
                               (1, 0, (1 - fx) * fy), (1, 1, fx * fy)):
                good, flat = same_surface(x0 + dx, y0 + dy)
                taps.append(flat)
                wts.append(torch.where(good, wt, torch.zeros_like(wt)))
            taps = torch.stack(taps, 1)
            wts = torch.stack(wts, 1)
            tot = wts.sum(1, keepdim=True)
            # The nearest pixel passed, so at least one tap is valid unless it carries zero weight (texel
            # exactly on a pixel centre line): fall back to the nearest pixel alone then.
            nearest = (ys.long().clamp(0, h - 1) * w + xs.long().clamp(0, w - 1))
            zero = tot.squeeze(1) <= 1e-12
            if zero.any():
                taps[zero] = nearest[zero].unsqueeze(1).expand(-1, 4)
                wts[zero] = 0.25
                tot = wts.sum(1, keepdim=True)
            # A texel next to a silhouette or crease reads only some of its pixels: its sample is really an
            # extrapolation by up to a pixel, which at grazing angles spans centimetres of surface. Its merge
            # weight is scaled by the share of bilinear weight that stayed valid, so that views seeing the
            # texel cleanly dominate it.
            coverage = tot.squeeze(1).clamp(0, 1)
            wts = wts / tot
            taps = taps + k * h * w
            weight = gather_bilinear(sim.reshape(-1, 1), taps, wts).squeeze(1).clamp(0, 1) * coverage
            if self.cfg.border_feather_px > 0:
                # A decoder's convolutions see zero padding past the image border, so its last few pixels
                # drift in colour; merged at full weight they draw the views' frustum edges onto the floor
                # as thin lines. The weight falls linearly to the border (never to 0: a texel only a
                # border pixel sees keeps its paint).
                edge = torch.minimum(torch.minimum(xs, w - xs), torch.minimum(ys, h - ys))
                weight = weight * (edge.clamp_min(0.5) / self.cfg.border_feather_px).clamp(max=1.0)
            parts.append((tex_idx[sel], torch.full((len(sel),), k, device=dev, dtype=torch.int64), taps, wts,
                          weight))
        self.texels = ViewTexels(*(torch.cat([p[i] for p in parts]) for i in range(5)))

        # Pixels -> texels, for rendering (every instance with an atlas, not only the paintable ones).
        pi = gb.instance.reshape(-1).long()
        size_t = torch.tensor(self.sizes, device=dev)
        fg = (pi >= 0)
        fg &= size_t[pi.clamp_min(0)] > 0
        self.fg_pixels = torch.nonzero(fg).squeeze(1)
        self.fg_mask = fg.view(n, h, w)
        self.pixel_taps, self.pixel_weights = bilinear_taps(gb.uv.reshape(-1, 2)[self.fg_pixels],
                                                            pi[self.fg_pixels], self.sizes, self.offsets)

    # -- the per-step operations ---------------------------------------------------------------------------
    def back_project(self, images: torch.Tensor) -> torch.Tensor:
        """R^-1 for every view at once: (N, H, W, C) images -> (M, C) values of the seen texels."""
        c = images.shape[-1]
        return gather_bilinear(images.reshape(-1, c).float(), self.texels.taps, self.texels.tap_weights)

    def merge(self, images: torch.Tensor, exponent: float) -> tuple[TextureSet, torch.Tensor]:
        """R^-1 of every view, then the dynamic merge (see `merge.dynamic_merge`); with
        `cfg.detail_exponent` > 0, the two-band merge (`merge.split_bands`, `merge.band_merge`; the rig's
        `merge.surface_interior` is computed on the first call and kept).

        Args:
            images: (N, H, W, C) view images, values in [0, 1].
            exponent: e = exp(t).
        Returns:
            textures (unpainted texels 0) and painted: (sum T^2,) bool.
        """
        with CLOCK.section("projection_merge", self.device):
            return self._merge(images, exponent)

    def _merge(self, images: torch.Tensor, exponent: float) -> tuple[TextureSet, torch.Tensor]:
        tx = self.texels
        if self._seen is None:
            # The merge runs over the texels the rig sees, numbered 0.. (a stage-2 rig sees one instance of an
            # atlas set of millions), then lands in the full set. Each texel sums its pairs in the same order
            # either way, so the result is the full-size merge's, bit for bit; unseen texels are 0 in both.
            self._seen = torch.unique(tx.texel, sorted=True, return_inverse=True)
        seen, row = self._seen
        if self.cfg.detail_exponent > 0:
            if self._interior is None:
                self._interior = surface_interior(self.gb.instance, self.cfg.detail_sigma_px)
            bands = split_bands(images, self._interior, self.cfg.detail_sigma_px)
            part, painted_part = band_merge(self.back_project(bands), row, tx.weight, exponent,
                                            self.cfg.detail_exponent, len(seen), self.cfg.gamma)
        else:
            part, painted_part = dynamic_merge(self.back_project(images), row, tx.weight, exponent, len(seen),
                                               self.cfg.gamma)
        data = torch.zeros((self.num_texels, part.shape[1]), device=part.device, dtype=part.dtype)
        data[seen] = part
        painted = torch.zeros(self.num_texels, dtype=torch.bool, device=part.device)
        painted[seen] = painted_part
        return TextureSet(list(self.sizes), data), painted

    def render(self, textures: TextureSet, background=None) -> torch.Tensor:
        """R: (N, H, W, C) images of `textures` in this rig's views; background where nothing is textured."""
        n, h, w = self.shape
        c = textures.channels
        bg = self.cfg.background if background is None else background
        with CLOCK.section("render", self.device):
            out = torch.empty((n * h * w, c), device=self.device)
            out[:] = torch.as_tensor(bg, dtype=out.dtype, device=self.device)[:c]
            if len(self.fg_pixels):
                out[self.fg_pixels] = gather_bilinear(textures.data, self.pixel_taps, self.pixel_weights)
            return out.view(n, h, w, c)


def valid_texels(texel_maps: list[TexelMap], sizes: list[int], device) -> torch.Tensor:
    """(sum T^2,) bool: texels that lie on a chart, over all atlases (flat TextureSet order)."""
    offs = texel_offsets(sizes)
    valid = torch.zeros(offs[-1], dtype=torch.bool, device=device)
    for m in texel_maps:
        valid[offs[m.instance]:offs[m.instance + 1]] = m.valid.to(device).reshape(-1)
    return valid
