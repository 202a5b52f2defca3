"""The round trip: paint a known pattern, render it into the global rig, back-project, merge, compare.

It checks a new scene (and the texture-space code) end to end without any model: a correct pipeline gives
the pattern back on every texel some view sees, and paints nothing that no view sees.
"""
from __future__ import annotations

from dataclasses import replace

import torch

from ..atlas import unwrap_scene
from ..cameras import Camera, global_rig
from ..config import Config
from ..render import make_rasterizer
from ..render.buffers import GBuffers, TexelMap
from ..render.texturing import texel_offsets
from ..scene.model import Scene
from .padding import pad_textures
from .pattern import pattern_textures
from .projector import Projector, project_points


GRAZING = 0.25   # best-view weight (about the cosine) below which a texel counts as seen only at a grazing angle


def hidden_texels(texel_maps: list[TexelMap], sizes: list[int], gb: GBuffers, cameras: list[Camera],
                  tol: float) -> torch.Tensor:
    """(sum T^2,) bool: valid texels that no view sees, by a plain nearest-pixel depth test.

    Written apart from the projector on purpose (nearest pixel, no taps): a texel is seen by a view when it
    is in the image, faces the camera and either is the face drawn at its pixel or is not behind the depth
    buffer there by more than `tol` relative.
    """
    dev = gb.device
    n, h, w = gb.shape
    offs = texel_offsets(sizes)
    o = offs[-1]
    seen = torch.zeros(o, dtype=torch.bool, device=dev)
    valid = torch.zeros(o, dtype=torch.bool, device=dev)
    for m in texel_maps:
        s = sizes[m.instance]
        v = m.valid.to(dev).reshape(-1)
        sl = slice(offs[m.instance], offs[m.instance] + s * s)
        valid[sl] = v
        pos = m.position.to(dev).reshape(-1, 3)
        nrm = m.normal.to(dev).reshape(-1, 3)
        fid = m.face.to(dev).reshape(-1)
        any_seen = torch.zeros_like(v)
        for k, cam in enumerate(cameras):
            x, y, z = project_points(cam, pos)
            eye = torch.as_tensor(cam.eye, dtype=torch.float32, device=dev)
            inside = (z > cam.near) & (x >= 0) & (x < w) & (y >= 0) & (y < h)
            xi, yi = x.long().clamp(0, w - 1), y.long().clamp(0, h - 1)
            dz = gb.depth[k][yi, xi]
            front = (z <= dz * (1 + tol)) | (gb.face[k][yi, xi] == fid)
            vis = inside & ((nrm * (eye - pos)).sum(1) > 0) & gb.mask[k][yi, xi] & front
            any_seen |= vis
        seen[sl] = any_seen & v
    return valid & ~seen


def roundtrip(scene: Scene, cfg: Config, res: int = 512, texture_size: int | None = 1024,
              backend: str = "gl", device: str = "cpu") -> dict:
    """Run the round trip on `scene` (unwrapped here). Returns the metrics dict of `roompainter-gl roundtrip`.

    mae: mean absolute RGB error over painted texels ([0, 1] scale); mae_facing: the same over the texels
    some view sees at better than a grazing angle (best weight >= GRAZING; their share is facing_fraction);
    painted_fraction: painted / valid texels; hidden_painted: texels that no view sees (by `hidden_texels`)
    but were painted - must be 0.
    """
    atlas_cfg = cfg.atlas
    if texture_size:
        atlas_cfg = replace(atlas_cfg, min_size=texture_size, max_size=texture_size)
    scene = unwrap_scene(scene, atlas_cfg)
    rast = make_rasterizer(scene, backend, device)
    maps = rast.texel_maps()
    sizes = [int(i.texture_size or 0) for i in scene.instances]
    rig = global_rig(scene, cfg.rigs, res)
    gb = rast.gbuffers(rig.cameras)
    truth, valid = pattern_textures(maps, sizes, gb.device)
    # Pad outside the charts so that rendering at chart borders reads pattern, not black.
    shown = pad_textures(truth, valid, valid, radius=0)
    proj = Projector(gb, rig.cameras, maps, sizes, cfg.texture)
    images = proj.render(shown)
    merged, painted = proj.merge(images, exponent=cfg.texture.exp_end)
    hidden = hidden_texels(maps, sizes, gb, rig.cameras, cfg.texture.depth_tolerance)
    err = (merged.data - truth.data).abs()[painted]
    # The best view's weight per texel: texels seen only at grazing angles (a pixel there spans many texels,
    # so no resampling can give them back exactly) are reported apart.
    best = torch.zeros(proj.num_texels, device=gb.device).scatter_reduce_(0, proj.texels.texel, proj.texels.weight,
                                                                          "amax")
    facing = (best >= GRAZING)[painted]
    return {
        "mae": float(err.mean()) if len(err) else 0.0,
        "mae_facing": float(err[facing].mean()) if facing.any() else 0.0,
        "facing_fraction": float(facing.float().mean()) if len(facing) else 0.0,
        "max_error": float(err.max()) if len(err) else 0.0,
        "p99_error": float(err.max(1).values.quantile(0.99)) if len(err) else 0.0,
        "painted_fraction": float(painted.sum()) / max(int(valid.sum()), 1),
        "hidden_painted": int((painted & hidden).sum()),
        "hidden": int(hidden.sum()),
        "views": len(rig),
        "res": res,
        "texture_size": texture_size or max(sizes),
        "backend": backend,
        "triangles": scene.triangles,
    }
