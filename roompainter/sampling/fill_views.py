"""Hole-filling views for stage 2 (an addition to the paper).

The paper's rigs stand on a circle around the room centre (room frame) or around each piece (furniture), and
some surface is seen by none of their views: floor behind and between furniture, the reveals of doors and
windows, the sides of a piece that face a wall closely. Those texels stay black, the paper's "holes".

`add_fill_views` appends up to `FillViewsConfig.max_views` cameras to an instance's rig. Candidates look at
clusters of the instance's unseen texels from a few directions around the clusters' normals
(`cameras.hole_cameras`: kept inside the room and, in the "scene" context, out of furniture like every other
camera). The choice is
greedy, each time the candidate that sees the most still-unseen texels, and stops when the best one adds less
than `min_gain_m2` of unseen surface.
Everything is computed from the geometry alone, so a resumed run picks the same views.
"""
from __future__ import annotations

import numpy as np
import torch

from ..cameras import Camera, Rig, hole_cameras
from ..config import Config
from ..render.buffers import TexelMap
from ..render.texturing import texel_offsets
from ..texture.projector import Projector


def _seen_pairs(rast, cams: list[Camera], maps: list[TexelMap], sizes: list[int], cfg: Config, k: int,
                decoupled: bool) -> tuple[torch.Tensor, torch.Tensor]:
    """(view, flat texel) of every pair through which `cams` would paint instance k (drawn alone when
    `decoupled`, else inside the whole scene)."""
    proj = Projector(rast.gbuffers(cams, [k] if decoupled else None), cams, maps, sizes, cfg.texture, {k})
    ok = proj.texels.weight > 0
    return proj.texels.view[ok].cpu(), proj.texels.texel[ok].cpu()


def hole_targets(position: torch.Tensor, normal: torch.Tensor, cell: float, count: int,
                 ) -> list[tuple[np.ndarray, np.ndarray]]:
    """Group unseen texels into cubes of side `cell` (metres) split by dominant normal axis.

    Args:
        position, normal: (U, 3) world positions (metres) and unit normals of the unseen texels.
    Returns:
        up to `count` (centroid (3,), mean unit normal (3,)) of the largest groups, largest first.
    """
    if len(position) == 0:
        return []
    cellidx = torch.floor(position / cell).long()
    ax = normal.abs().argmax(1)
    sign = torch.gather(normal, 1, ax[:, None]).squeeze(1) > 0
    key = torch.cat([cellidx, (ax * 2 + sign.long())[:, None]], 1)
    _, inv, cnt = torch.unique(key, dim=0, return_inverse=True, return_counts=True)
    order = torch.argsort(cnt, descending=True)[:count]
    out = []
    for g in order.tolist():
        sel = inv == g
        c = position[sel].mean(0).double().numpy()
        n = normal[sel].mean(0).double().numpy()
        nn = np.linalg.norm(n)
        n = n / nn if nn > 1e-6 else np.array([0.0, 1.0, 0.0])
        out.append((c, n))
    return out


def add_fill_views(rig: Rig, scene, k: int, rast, maps: list[TexelMap], sizes: list[int], cfg: Config) -> Rig:
    """`rig` plus the hole-filling views for instance k (all views related, as in every stage-2 rig), where
    `rigs.fill.contexts` holds the run's stage2.context. They see the instance as the rig does: alone in
    "instance", inside the scene in "scene"."""
    fc = cfg.rigs.fill
    m = next((m for m in maps if m.instance == k), None)
    if fc.max_views <= 0 or m is None or not len(rig) or cfg.stage2.context not in fc.contexts:
        return rig
    decoupled = cfg.stage2.context == "instance"
    res = rig.cameras[0].width
    sres = min(fc.select_res, res)
    valid = m.valid.reshape(-1).cpu()
    total = int(valid.sum())
    if total == 0:
        return rig
    off = texel_offsets(sizes)[k]
    # Texel density varies between atlases (sizes are clamped), so the threshold is an area.
    need = max(1, int(np.ceil(fc.min_gain_m2 / max(scene.instances[k].area / total, 1e-12))))

    _, seen_texels = _seen_pairs(rast, [c.with_size(sres) for c in rig.cameras], maps, sizes, cfg, k, decoupled)
    unseen = valid.clone()
    unseen[seen_texels - off] = False
    if int(unseen.sum()) < need:
        return rig
    idx = torch.nonzero(unseen).squeeze(1)
    targets = hole_targets(m.position.reshape(-1, 3)[idx].float().cpu(), m.normal.reshape(-1, 3)[idx].float().cpu(),
                           fc.cluster_m, fc.targets)
    cands = hole_cameras(scene, scene.instances[k], targets, cfg.rigs, rig.cameras[0].fov_y, sres, decoupled)
    if not cands:
        return rig
    # (V, U): which candidate sees which unseen texel.
    lookup = torch.full((len(valid),), -1, dtype=torch.int64)
    lookup[idx] = torch.arange(len(idx))
    view, texel = _seen_pairs(rast, cands, maps, sizes, cfg, k, decoupled)
    u = lookup[texel - off]
    sees = torch.zeros((len(cands), len(idx)), dtype=torch.bool)
    sees[view[u >= 0], u[u >= 0]] = True
    covered = torch.zeros(len(idx), dtype=torch.bool)
    chosen = []
    for _ in range(fc.max_views):
        gain = (sees & ~covered).sum(1)
        best = int(gain.argmax())
        if int(gain[best]) < need:
            break
        chosen.append(best)
        covered |= sees[best]
    return rig.with_views([cands[i].with_size(res) for i in chosen]) if chosen else rig
