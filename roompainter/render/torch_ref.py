"""The pure-PyTorch reference rasterizer: the same buffers as the GL path, vectorised over triangles and pixels.

Two small functions do the work, in the manner of nvdiffrast:

- `rasterize(clip, faces, H, W)` clips triangles against the near plane, enumerates (triangle, pixel) pairs
  inside each triangle's screen bounding box, runs the z-test with `scatter_reduce`, and returns per pixel the
  winning face and its perspective-correct barycentrics;
- `interpolate(attr, faces, face_id, bary)` gathers and blends per-vertex attributes.

It is the check on the GL path, the fallback where EGL is unavailable (`--backend torch`), and the baseline
of the render benchmark. Pixel (i, j) is sampled at its centre (j + 0.5, i + 0.5), row 0 at the top, as GL
does with the y-flipped projection.
"""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import torch

from ..cameras import Camera
from ..scene.model import Scene
from .buffers import BACKFACE_BIAS, GBuffers, PackedGeometry, TexelMap

# (triangle, pixel) candidate pairs per chunk: bounds peak memory at about 40 bytes x this.
PAIRS_PER_CHUNK = 8_000_000


def clip_near(clip_tris: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Clip triangles against the near plane (z_clip >= -w_clip).

    Args:
        clip_tris: (F, 3, 4) clip-space vertices.
    Returns:
        src: (S,) int64 index of the input triangle each output triangle comes from.
        bary: (S, 3, 3) each output vertex as barycentric weights over its source triangle's vertices.
    """
    dev = clip_tris.device
    d = clip_tris[..., 2] + clip_tris[..., 3]                      # (F, 3) signed distance to the near plane
    out = d < 0
    n_out = out.sum(1)
    eye = torch.eye(3, device=dev)
    src, bary = [], []

    keep = torch.nonzero(n_out == 0).squeeze(1)
    src.append(keep)
    bary.append(eye.expand(len(keep), 3, 3))

    def rotated(idx: torch.Tensor, first: torch.Tensor):
        """Vertex order (a, b, c) starting at `first`, with the distances and unit weights of each."""
        k = torch.stack([first, (first + 1) % 3, (first + 2) % 3], 1)   # (M, 3)
        dd = torch.gather(d[idx], 1, k)
        return k, dd

    def cut(k, dd, i, j):
        """Barycentric weights of the point where edge (i -> j) crosses the plane."""
        t = (dd[:, i] / (dd[:, i] - dd[:, j])).unsqueeze(1)
        return (1 - t) * eye[k[:, i]] + t * eye[k[:, j]]

    one = torch.nonzero(n_out == 1).squeeze(1)
    if len(one):
        k, dd = rotated(one, out[one].float().argmax(1))              # a outside, b and c inside
        pab, pac = cut(k, dd, 0, 1), cut(k, dd, 0, 2)
        b, c = eye[k[:, 1]], eye[k[:, 2]]
        src += [one, one]
        bary += [torch.stack([pab, b, c], 1), torch.stack([pab, c, pac], 1)]
    two = torch.nonzero(n_out == 2).squeeze(1)
    if len(two):
        k, dd = rotated(two, (~out[two]).float().argmax(1))          # a inside, b and c outside
        src.append(two)
        bary.append(torch.stack([eye[k[:, 0]], cut(k, dd, 0, 1), cut(k, dd, 0, 2)], 1))
    return torch.cat(src), torch.cat(bary)


def _edge(ax, ay, bx, by, px, py):
    return (bx - ax) * (py - ay) - (by - ay) * (px - ax)


def rasterize(clip: torch.Tensor, faces: torch.Tensor, height: int, width: int, *, depth_test: bool = True,
              conservative: bool = False) -> tuple[torch.Tensor, torch.Tensor]:
    """Rasterize triangles.

    Args:
        clip: (V, 4) clip-space vertex positions (OpenGL: NDC y up; row 0 of the output is NDC y = +1).
        faces: (F, 3) int64 vertex indices.
        height, width: output size in pixels.
        depth_test: keep the nearest triangle per pixel (else the lowest face id wins, as GL's draw order).
        conservative: also cover pixels whose square the triangle touches but whose centre it misses.
    Returns:
        face_id: (H, W) int64 index into `faces`; -1 where nothing covers the pixel.
        bary: (H, W, 3) float32 perspective-correct barycentrics of the pixel centre over the face's vertices.
    """
    dev = clip.device
    ctri = clip[faces]                                              # (F, 3, 4)
    src, sb = clip_near(ctri)
    sub = torch.einsum("sij,sjk->sik", sb, ctri[src])               # (S, 3, 4) clipped clip-space vertices
    w = sub[..., 3].clamp_min(1e-12)
    sx = (sub[..., 0] / w + 1) * 0.5 * width                        # pixel units, x right
    sy = (1 - sub[..., 1] / w) * 0.5 * height                       # pixel units, y down (row 0 at the top)
    sz = sub[..., 2] / w
    area = _edge(sx[:, 0], sy[:, 0], sx[:, 1], sy[:, 1], sx[:, 2], sy[:, 2])
    pad = 0.5 if conservative else 0.0
    x0 = torch.ceil(sx.min(1).values - 0.5 - pad).clamp(0, width - 1).long()
    x1 = torch.floor(sx.max(1).values - 0.5 + pad).clamp(-1, width - 1).long()
    y0 = torch.ceil(sy.min(1).values - 0.5 - pad).clamp(0, height - 1).long()
    y1 = torch.floor(sy.max(1).values - 0.5 + pad).clamp(-1, height - 1).long()
    # Off-screen boxes have x1 < x0 after clamping; degenerate triangles have no area.
    nx = (x1 - x0 + 1).clamp_min(0)
    ny = (y1 - y0 + 1).clamp_min(0)
    live = (nx > 0) & (ny > 0) & (area.abs() > 1e-12)
    sel = torch.nonzero(live).squeeze(1)
    counts = (nx * ny)[sel]

    npix = height * width
    # One int64 key per candidate: the depth's float bits (z + 1 >= 0, whose bits sort like the floats) in
    # the high word and the triangle index in the low word. The per-pixel minimum is then the nearest
    # triangle, ties going to the lowest index, as GL's draw order does with GL_LESS.
    none = torch.iinfo(torch.int64).max
    win = torch.full((npix,), none, device=dev, dtype=torch.int64)
    sign = torch.sign(area)
    # Chunks of whole triangles, each with at most PAIRS_PER_CHUNK candidate pairs.
    csum = torch.cumsum(counts, 0)
    start = 0
    while start < len(sel):
        base = int(csum[start - 1]) if start > 0 else 0
        end = max(int(torch.searchsorted(csum, base + PAIRS_PER_CHUNK, right=True)), start + 1)
        tri = sel[start:end]
        cnt = counts[start:end]
        t = torch.repeat_interleave(torch.arange(len(tri), device=dev), cnt)
        first = torch.cumsum(cnt, 0) - cnt
        local = torch.arange(len(t), device=dev) - first[t]
        g = tri[t]
        nxg = nx[g]
        px = x0[g] + local % nxg
        py = y0[g] + local // nxg
        fx = px.float() + 0.5
        fy = py.float() + 0.5
        X, Y, s = sx[g], sy[g], sign[g]
        e0 = _edge(X[:, 1], Y[:, 1], X[:, 2], Y[:, 2], fx, fy) * s
        e1 = _edge(X[:, 2], Y[:, 2], X[:, 0], Y[:, 0], fx, fy) * s
        e2 = _edge(X[:, 0], Y[:, 0], X[:, 1], Y[:, 1], fx, fy) * s
        if conservative:
            # Grow each edge's half-plane by half a pixel's extent along its normal, (|A| + |B|) / 2.
            def slack(i, j):
                return 0.5 * ((X[:, j] - X[:, i]).abs() + (Y[:, j] - Y[:, i]).abs())
            e0, e1, e2 = e0 + slack(1, 2), e1 + slack(2, 0), e2 + slack(0, 1)
        inside = (e0 >= 0) & (e1 >= 0) & (e2 >= 0)
        pix = (py * width + px)[inside]
        g = g[inside]
        if depth_test:
            a = area.abs()[g]
            z = (e0[inside] * sz[g, 0] + e1[inside] * sz[g, 1] + e2[inside] * sz[g, 2]) / a
            keep = z <= 1                                           # far plane (near is clipped already)
            pix, g, z = pix[keep], g[keep], z[keep]
            key = ((z + 1).clamp_min(0).view(torch.int32).long() << 32) | g
        else:
            key = g
        win.scatter_reduce_(0, pix, key, reduce="amin")
        start = end
    covered = win != none
    win = win & 0xFFFFFFFF if depth_test else win
    s_idx = torch.where(covered, win, torch.zeros_like(win))
    face_id = torch.where(covered, src[s_idx], torch.full_like(win, -1)).view(height, width)

    # Barycentrics of the winner at each covered pixel.
    cp = torch.nonzero(covered).squeeze(1)
    s_w = s_idx[cp]
    fx = (cp % width).float() + 0.5
    fy = (cp // width).float() + 0.5
    X, Y = sx[s_w], sy[s_w]
    a = area[s_w]
    l0 = _edge(X[:, 1], Y[:, 1], X[:, 2], Y[:, 2], fx, fy) / a
    l1 = _edge(X[:, 2], Y[:, 2], X[:, 0], Y[:, 0], fx, fy) / a
    l2 = 1 - l0 - l1
    lam = torch.stack([l0, l1, l2], 1)
    if conservative:
        lam = lam.clamp(0, 1)
        lam = lam / lam.sum(1, keepdim=True).clamp_min(1e-12)
    # Perspective correction: screen-space weights over 1/w, renormalised.
    pc = lam / w[s_w]
    pc = pc / pc.sum(1, keepdim=True)
    b = torch.einsum("pi,pij->pj", pc, sb[s_w])                    # back to the source triangle's vertices
    bary = torch.zeros((height * width, 3), device=dev)
    bary[cp] = b
    return face_id, bary.view(height, width, 3)


def interpolate(attr: torch.Tensor, faces: torch.Tensor, face_id: torch.Tensor, bary: torch.Tensor) -> torch.Tensor:
    """Blend per-vertex attributes at each pixel.

    Args:
        attr: (V, C) per-vertex values.
        faces: (F, 3) int64.
        face_id: (...) int64, -1 for background.
        bary: (..., 3) weights.
    Returns:
        (..., C), zeros for background.
    """
    fid = face_id.clamp_min(0)
    corners = attr[faces[fid]]                                      # (..., 3, C)
    out = (bary.unsqueeze(-1) * corners).sum(-2)
    return torch.where((face_id >= 0).unsqueeze(-1), out, torch.zeros_like(out))


class TorchRasterizer:
    """The same interface as `GLRasterizer`, in plain torch.

    Args:
        scene: the (unwrapped) scene.
        device: torch device of the computation and of the returned buffers.
    """

    backend = "torch"

    def __init__(self, scene: Scene, device: str | torch.device = "cpu"):
        self.scene = scene
        self.device = torch.device(device)
        g = PackedGeometry.from_scene(scene)
        dev = self.device
        self.positions = torch.from_numpy(g.positions).to(dev)
        self.normals = torch.from_numpy(g.normals).to(dev)
        self.uv = torch.from_numpy(g.uv).to(dev)
        self.faces = torch.from_numpy(g.faces.astype(np.int64)).to(dev)
        self.face_instance = torch.from_numpy(g.face_instance.astype(np.int32)).to(dev)
        self.geom = g

    def gbuffers(self, cameras: list[Camera], instances: Sequence[int] | None = None) -> GBuffers:
        """Render every camera (all of one size). Returns GBuffers of shape (N, H, W) on `self.device`.

        `instances`: draw only these instance ids (as `GLRasterizer.gbuffers`); default the whole scene.
        """
        ids = None
        if instances is not None:
            keep = torch.zeros(len(self.scene.instances), dtype=torch.bool, device=self.device)
            keep[torch.as_tensor(sorted(set(int(k) for k in instances)), dtype=torch.long, device=self.device)] = True
            ids = torch.nonzero(keep[self.face_instance.long()]).squeeze(1)
        return GBuffers.cat([self._view(c, ids) for c in cameras])

    def _view(self, cam: Camera, ids: torch.Tensor | None) -> GBuffers:
        """One view; `ids` (F',) the global face ids to draw (None: all)."""
        dev = self.device
        h, w = cam.height, cam.width
        view = torch.as_tensor(cam.view_matrix(), dtype=torch.float32, device=dev)
        proj = torch.as_tensor(cam.projection_matrix(), dtype=torch.float32, device=dev)
        ph = torch.cat([self.positions, torch.ones_like(self.positions[:, :1])], 1)
        pv = ph @ view.T
        clip = pv @ proj.T
        eye = torch.as_tensor(cam.eye, dtype=torch.float32, device=dev)
        back = ((self.normals * (eye - self.positions)).sum(1) < 0).float()
        clip = torch.cat([clip[:, :2], clip[:, 2:3] + BACKFACE_BIAS * back[:, None] * clip[:, 3:4], clip[:, 3:]], 1)
        fid, bary = rasterize(clip, self.faces if ids is None else self.faces[ids], h, w)
        if ids is not None:   # back to the scene's face ids
            fid = torch.where(fid >= 0, ids[fid.clamp_min(0)], fid)
        mask = fid >= 0
        depth = interpolate(-pv[:, 2:3], self.faces, fid, bary)[..., 0]
        pos = interpolate(self.positions, self.faces, fid, bary)
        nrm = torch.nn.functional.normalize(interpolate(self.normals, self.faces, fid, bary), dim=-1)
        uv = interpolate(self.uv, self.faces, fid, bary)
        to_eye = torch.nn.functional.normalize(eye - pos, dim=-1)
        sim = (nrm * to_eye).sum(-1).clamp(0, 1) * mask
        inst = torch.where(mask, self.face_instance[fid.clamp_min(0)], torch.full_like(fid, -1, dtype=torch.int32))
        return GBuffers(depth=depth[None], normal=nrm[None], similarity=sim[None], instance=inst[None].int(),
                        face=fid[None].int(), uv=uv[None], mask=mask[None])

    def texel_maps(self) -> list[TexelMap]:
        """One TexelMap per instance with an atlas: triangles rasterized conservatively at their UVs."""
        offsets = self.scene.face_offsets
        out = []
        for k, inst in enumerate(self.scene.instances):
            if not inst.texture_size:
                continue
            T = int(inst.texture_size)
            f = self.faces[offsets[k]:offsets[k + 1]]
            clip = torch.cat([self.uv * 2 - 1, torch.zeros_like(self.uv[:, :1]), torch.ones_like(self.uv[:, :1])], 1)
            fid, bary = rasterize(clip, f, T, T, depth_test=False, conservative=True)
            valid = fid >= 0
            pos = interpolate(self.positions, f, fid, bary)
            nrm = torch.nn.functional.normalize(interpolate(self.normals, f, fid, bary), dim=-1)
            gfid = torch.where(valid, fid + int(offsets[k]), fid).int()
            out.append(TexelMap(k, pos, nrm, gfid, valid))
        return out
