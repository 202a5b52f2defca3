"""Hole-filling views for stage 2 (an addition to the paper).

The paper's rigs stand on a circle around the room centre (room frame) or around each piece (furniture), and
some surface is seen by none of their views: floor behind and between furniture, the reveals of doors and
windows, the sides of a piece that face a wall closely. Those texels stay black, the paper's "holes".

`add_fill_views` appends up to `FillViewsConfig.max_views` cameras to an instance's rig. Candidates look at
clusters of the instance's unseen texels from a few directions around the clusters' normals (kept inside the
room and out of furniture like every other camera); the choice is greedy, each time the candidate that sees
the most still-unseen texels, and stops when the best one adds less than `min_gain_m2` of unseen surface.
Everything is computed from the geometry alone, so a resumed run picks the same views.
"""
from __future__ import annotations

import numpy as np
import torch

from ..cameras import Camera, Rig, _all_related, _inside_distance, _Occluder
from ..config import Config
from ..render.buffers import TexelMap
from ..texture.projector import Projector


def _seen(rast, cams: list[Camera], maps: list[TexelMap], sizes: list[int], cfg: Config, k: int,
          ) -> tuple[Projector, torch.Tensor]:
    """The projector of `cams` (painting instance k only) and, per (view, texel) pair, whether it counts."""
    gb = rast.gbuffers(cams)
    proj = Projector(gb, cams, maps, sizes, cfg.texture, {k})
    return proj, proj.texels.weight > 0


def _resized(c: Camera, res: int) -> Camera:
    return Camera(c.eye, c.target, c.fov_y, res, res, c.up, c.near, c.far)


def _tangents(n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors orthogonal to n, the first horizontal where n is not vertical."""
    h = np.cross(np.array([0.0, 1.0, 0.0]), n)
    if np.linalg.norm(h) < 1e-3:
        h = np.array([1.0, 0.0, 0.0])
    h /= np.linalg.norm(h)
    v = np.cross(n, h)
    return h, v / np.linalg.norm(v)


def hole_targets(position: torch.Tensor, normal: torch.Tensor, cell: float, count: int,
                 ) -> list[tuple[np.ndarray, np.ndarray, int]]:
    """Group unseen texels into cubes of side `cell` (metres) split by dominant normal axis.

    Args:
        position, normal: (U, 3) world positions (metres) and unit normals of the unseen texels.
    Returns:
        up to `count` (centroid (3,), mean unit normal (3,), texels) of the largest groups, largest first.
    """
    if len(position) == 0:
        return []
    cellidx = torch.floor(position / cell).long()
    ax = normal.abs().argmax(1)
    sign = torch.gather(normal, 1, ax[:, None]).squeeze(1) > 0
    key = torch.cat([cellidx, (ax * 2 + sign.long())[:, None]], 1)
    uniq, inv, cnt = torch.unique(key, dim=0, return_inverse=True, return_counts=True)
    order = torch.argsort(cnt, descending=True)[:count]
    out = []
    for g in order.tolist():
        sel = inv == g
        c = position[sel].mean(0).double().numpy()
        n = normal[sel].mean(0).double().numpy()
        nn = np.linalg.norm(n)
        n = n / nn if nn > 1e-6 else np.array([0.0, 1.0, 0.0])
        out.append((c, n, int(cnt[g])))
    return out


def candidate_cameras(scene, k: int, targets, cfg: Config, fov_y: float, res: int) -> list[Camera]:
    """Cameras looking at each hole cluster along its normal and tilted four ways from it, by 40 degrees and,
    to see under and between furniture, by 70 degrees."""
    fc = cfg.rigs.fill
    inst = scene.instances[k]
    occ = _Occluder(scene, exclude=None if inst.is_room_frame else inst.name)
    bounds = scene.room_bounds if scene.room_frame is not None else None
    cams = []
    for c, n, _ in targets:
        h, v = _tangents(n)
        start = c + 0.01 * n   # off the surface, so the casts do not hit the hole's own triangle
        dirs = [n] + [n + np.tan(np.radians(a)) * s * t for a in (40.0, 70.0) for t in (h, v) for s in (1, -1)]
        for d in dirs:
            d = d / np.linalg.norm(d)
            t = fc.distance_m
            if bounds is not None:
                t = _inside_distance(start, d, t, bounds, cfg.rigs.wall_margin)
            t = occ.free_distance(start, d, t, cfg.rigs.wall_margin)
            if t < fc.min_distance_m:
                continue
            cams.append(Camera(start + t * d, c, fov_y, res, res, near=cfg.rigs.near, far=cfg.rigs.far))
    return cams


def add_fill_views(rig: Rig, scene, k: int, rast, maps: list[TexelMap], sizes: list[int], cfg: Config) -> Rig:
    """`rig` plus the hole-filling views for instance k (all views related, as in every stage-2 rig)."""
    fc = cfg.rigs.fill
    m = next((m for m in maps if m.instance == k), None)
    if fc.max_views <= 0 or m is None or not len(rig):
        return rig
    res = rig.cameras[0].width
    sres = min(fc.select_res, res)
    valid = m.valid.reshape(-1).cpu()
    total = int(valid.sum())
    if total == 0:
        return rig
    off = sum(s * s for s in sizes[:k])

    proj, ok = _seen(rast, [_resized(c, sres) for c in rig.cameras], maps, sizes, cfg, k)
    seen = torch.zeros(len(valid), dtype=torch.bool)
    seen[(proj.texels.texel[ok] - off).cpu()] = True
    unseen = valid & ~seen
    # Texel density varies between atlases (sizes are clamped), so the threshold is an area.
    texel_m2 = scene.instances[k].area / total
    need = max(1, int(np.ceil(fc.min_gain_m2 / max(texel_m2, 1e-12))))
    if int(unseen.sum()) < need:
        return rig
    idx = torch.nonzero(unseen).squeeze(1)
    targets = hole_targets(m.position.reshape(-1, 3)[idx].float().cpu(), m.normal.reshape(-1, 3)[idx].float().cpu(),
                           fc.cluster_m, fc.targets)
    cands = candidate_cameras(scene, k, targets, cfg, rig.cameras[0].fov_y, sres)
    if not cands:
        return rig
    proj, ok = _seen(rast, cands, maps, sizes, cfg, k)
    # (V, U) which candidate sees which unseen texel.
    lookup = torch.full((len(valid),), -1, dtype=torch.int64)
    lookup[idx] = torch.arange(len(idx))
    tx = proj.texels
    u = lookup[(tx.texel - off).cpu()]
    good = ok.cpu() & (u >= 0)
    sees = torch.zeros((len(cands), len(idx)), dtype=torch.bool)
    sees[tx.view.cpu()[good], u[good]] = True
    covered = torch.zeros(len(idx), dtype=torch.bool)
    chosen = []
    for _ in range(fc.max_views):
        gain = (sees & ~covered).sum(1)
        best = int(gain.argmax())
        if int(gain[best]) < need:
            break
        chosen.append(best)
        covered |= sees[best]
    cams = list(rig.cameras) + [_resized(cands[i], res) for i in chosen]
    return Rig(rig.name, cams, _all_related(len(cams)), instance=rig.instance)
