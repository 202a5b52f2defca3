"""UV atlases: one per instance, unwrapped with xatlas, packed into a square texture, cached on disk.

`unwrap_scene` returns a new Scene whose instances carry `uv` (V', 2) and `texture_size`. Unwrapping splits
vertices along chart seams, so V' >= V; faces keep their order and count, so face ids stay valid.

UV convention (everywhere inside RoomPainter): OpenGL's, u to the right, v = 0 at the bottom row of the
texture. Textures are stored as (H, W, C) arrays with row 0 at the top, so texel (row r, column c) has its
centre at u = (c + 0.5) / W, v = 1 - (r + 0.5) / H. glTF's v runs the other way; export converts.
"""
from __future__ import annotations

import hashlib
import logging
import os
import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np

from .config import AtlasConfig
from .scene.model import Instance, Scene

log = logging.getLogger("roompainter")
_CACHE_VERSION = "1"


def texture_size_for(area: float, cfg: AtlasConfig) -> int:
    """Texture side (texels) for a surface of `area` square metres at the texel-density target.

    Charts fill roughly 70% of an xatlas atlas, so the side is sqrt(area / 0.7) x texels_per_metre,
    rounded up to `size_multiple` and clamped to [min_size, max_size].
    """
    side = np.sqrt(max(area, 0.0) / 0.7) * cfg.texels_per_metre
    m = max(1, cfg.size_multiple)
    side = int(np.ceil(side / m) * m)
    return int(min(max(side, cfg.min_size), cfg.max_size))


def cache_dir(cfg: AtlasConfig) -> Path:
    if cfg.cache_dir:
        return Path(cfg.cache_dir)
    root = os.environ.get("ROOMPAINTER_CACHE") or os.path.join(os.path.expanduser("~"), ".cache", "roompainter")
    return Path(root) / "atlas"


def _key(inst: Instance, size: int, cfg: AtlasConfig) -> str:
    h = hashlib.sha256()
    h.update(_CACHE_VERSION.encode())
    h.update(np.ascontiguousarray(inst.vertices, dtype=np.float32).tobytes())
    h.update(np.ascontiguousarray(inst.faces, dtype=np.int32).tobytes())
    h.update(f"{size}:{cfg.padding}".encode())
    return h.hexdigest()[:32]


def _valid_uv(inst: Instance) -> bool:
    """Existing UVs are usable when inside [0, 1] and no face collapses to zero UV area."""
    uv = inst.uv
    if uv is None or not np.isfinite(uv).all() or uv.min() < -1e-4 or uv.max() > 1 + 1e-4:
        return False
    t = uv[inst.faces]
    a = np.abs((t[:, 1, 0] - t[:, 0, 0]) * (t[:, 2, 1] - t[:, 0, 1])
               - (t[:, 2, 0] - t[:, 0, 0]) * (t[:, 1, 1] - t[:, 0, 1]))
    return bool((a > 1e-12).all())


def unwrap(inst: Instance, cfg: AtlasConfig) -> Instance:
    """Return a copy of `inst` with an atlas (uv, texture_size); vertices split along seams.

    Results are cached in `cache_dir(cfg)` keyed by mesh content, texture size and padding.
    """
    size = texture_size_for(inst.area, cfg)
    if cfg.keep_existing_uvs and _valid_uv(inst):
        return replace(inst, texture_size=size)
    key = _key(inst, size, cfg)
    path = cache_dir(cfg) / f"{key}.npz"
    if cfg.cache and path.exists():
        try:
            with np.load(path) as z:
                vmap, faces, uv = z["vmapping"], z["faces"], z["uv"]
            return _apply(inst, vmap, faces, uv, size)
        except (OSError, KeyError, ValueError):
            log.warning("atlas cache entry %s unreadable; unwrapping again", path)
    vmap, faces, uv = _xatlas(inst, size, cfg)
    if cfg.cache:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp.npz")
        os.close(fd)
        np.savez(tmp, vmapping=vmap, faces=faces, uv=uv)
        os.replace(tmp, path)  # atomic: a concurrent or killed run never sees half a file
    return _apply(inst, vmap, faces, uv, size)


def _xatlas(inst: Instance, size: int, cfg: AtlasConfig) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    import xatlas

    atlas = xatlas.Atlas()
    normals = None if inst.normals is None else np.ascontiguousarray(inst.normals, dtype=np.float32)
    atlas.add_mesh(np.ascontiguousarray(inst.vertices, dtype=np.float32),
                   np.ascontiguousarray(inst.faces, dtype=np.uint32), normals)
    pack = xatlas.PackOptions()
    pack.resolution = size
    pack.padding = cfg.padding
    pack.bilinear = True
    pack.texels_per_unit = 0.0  # let xatlas scale charts to fill the requested resolution
    pack.blockAlign = True
    atlas.generate(xatlas.ChartOptions(), pack)
    if atlas.atlas_count > 1:
        # Charts spilled into a second page: retry at a lower density so one texture holds them all.
        pack.texels_per_unit = 0.0
        pack.resolution = size
        pack.max_chart_size = size - 2 * cfg.padding
        atlas = xatlas.Atlas()
        atlas.add_mesh(np.ascontiguousarray(inst.vertices, dtype=np.float32),
                       np.ascontiguousarray(inst.faces, dtype=np.uint32), normals)
        atlas.generate(xatlas.ChartOptions(), pack)
    vmap, faces, uv = atlas[0]
    # xatlas normalises by its own atlas width and height, which may differ: map into a square texture
    # without distorting texels.
    w, h = atlas.width, atlas.height
    uv = uv.astype(np.float64) * np.array([w, h]) / float(max(w, h))
    return vmap.astype(np.int64), faces.astype(np.int32), uv.astype(np.float32)


def _apply(inst: Instance, vmap: np.ndarray, faces: np.ndarray, uv: np.ndarray, size: int) -> Instance:
    # Faces come back in input order, so face ids and per-face data stay valid.
    return replace(inst, vertices=inst.vertices[vmap], faces=faces,
                   normals=None if inst.normals is None else inst.normals[vmap],
                   uv=uv, texture_size=size)


def unwrap_scene(scene: Scene, cfg: AtlasConfig | None = None, progress: bool = False) -> Scene:
    """Unwrap every instance; returns a new Scene (the input is not modified)."""
    cfg = cfg or AtlasConfig()
    insts = scene.instances
    if progress:
        from tqdm import tqdm
        insts = tqdm(insts, desc="unwrap", unit="inst", leave=False)
    return replace(scene, instances=[unwrap(i, cfg) for i in insts])
