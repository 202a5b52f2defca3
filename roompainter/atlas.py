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
import multiprocessing
import os
import tempfile
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace
from pathlib import Path

import numpy as np
import xatlas
from tqdm import tqdm

from .config import AtlasConfig
from .errors import SceneError
from .files import atomic_write
from .scene.model import Instance, Scene

log = logging.getLogger("roompainter")
_CACHE_VERSION = "1"


def texture_size_for(area: float, cfg: AtlasConfig) -> int:
    """Texture side (texels) for a surface of `area` square metres at the texel-density target.

    Charts fill roughly 70% of an xatlas atlas, so the side is sqrt(area / 0.7) x texels_per_metre,
    rounded up to `size_multiple` and clamped to [min_size, max_size].
    """
    return _round_size(np.sqrt(max(area, 0.0) / 0.7) * cfg.texels_per_metre, cfg)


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


def _uv_areas(uv: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(F,) signed UV areas (positive counter-clockwise), in units of the unit square."""
    t = uv[faces].astype(np.float64)
    return 0.5 * ((t[:, 1, 0] - t[:, 0, 0]) * (t[:, 2, 1] - t[:, 0, 1])
                  - (t[:, 2, 0] - t[:, 0, 0]) * (t[:, 1, 1] - t[:, 0, 1]))


def uv_coverage(uv: np.ndarray, faces: np.ndarray, size: int) -> np.ndarray:
    """(size * size,) int32: how many UV triangles cover each texel centre of a size x size texture (the
    tiles of uv_coverage_tiles joined; for a whole texture at once, at sizes that fit in memory)."""
    return np.concatenate([c.reshape(-1) for _, c in uv_coverage_tiles(uv, faces, size)])


def uv_coverage_tiles(uv: np.ndarray, faces: np.ndarray, size: int, rows: int = 256, chunk: int = 1 << 20):
    """Yields (y0, counts): counts (rows', size) int32 is how many UV triangles cover each texel centre of rows
    y0 .. y0 + rows' of a size x size texture, a band of `rows` rows at a time, so that memory stays
    O(rows * size + chunk) at any size (an 8192 texture is 64 M texels).

    `uv` (V, 2) in [0, 1]. A centre on an edge shared by two triangles counts once (the edge belongs to the
    triangle on its left or below, whichever way each is wound), so only true overlap counts twice.
    """
    p = uv[faces].astype(np.float64) * size                       # (F, 3, 2) in texels
    area = _uv_areas(uv, faces)
    p = np.where((area < 0)[:, None, None], p[:, ::-1], p)[np.abs(area) * size * size > 1e-12]   # all CCW
    lo_all = np.clip(np.ceil(p.min(1) - 0.5), 0, size - 1).astype(np.int64)
    hi_all = np.clip(np.floor(p.max(1) - 0.5), 0, size - 1).astype(np.int64)
    for y0 in range(0, size, rows):
        y1 = min(size, y0 + rows)
        band = np.nonzero((lo_all[:, 1] < y1) & (hi_all[:, 1] >= y0))[0]
        pb, lo, hi = p[band], lo_all[band].copy(), hi_all[band].copy()
        lo[:, 1], hi[:, 1] = np.maximum(lo[:, 1], y0), np.minimum(hi[:, 1], y1 - 1)
        nx, ny = np.maximum(hi[:, 0] - lo[:, 0] + 1, 0), np.maximum(hi[:, 1] - lo[:, 1] + 1, 0)
        n = nx * ny
        counts = np.zeros((y1 - y0) * size, np.int64)
        start = 0
        while start < len(pb):
            # Triangles whose candidate texels together stay under `chunk` (at least one triangle).
            end = max(start + 1, int(np.searchsorted(np.cumsum(n[start:]), chunk)) + start)
            sl = slice(start, end)
            tri = np.repeat(np.arange(start, end), n[sl])
            local = np.arange(int(n[sl].sum())) - np.repeat(np.cumsum(n[sl]) - n[sl], n[sl])
            cx = lo[tri, 0] + local % nx[tri]
            cy = lo[tri, 1] + local // nx[tri]
            q = np.stack([cx + 0.5, cy + 0.5], 1)
            inside = np.ones(len(tri), bool)
            for e in range(3):
                a, b = pb[tri, e], pb[tri, (e + 1) % 3]
                d = b - a
                ef = d[:, 0] * (q[:, 1] - a[:, 1]) - d[:, 1] * (q[:, 0] - a[:, 0])
                on = np.abs(ef) <= 1e-9 * (np.abs(d).sum(1) + 1.0)
                owns = (d[:, 1] < 0) | ((d[:, 1] == 0) & (d[:, 0] > 0))   # antisymmetric: one side owns the edge
                inside &= (ef > 0) & ~on | on & owns
            counts += np.bincount((cy[inside] - y0) * size + cx[inside], minlength=len(counts))
            start = end
        yield y0, counts.astype(np.int32).reshape(y1 - y0, size)


def _overlap(uv: np.ndarray, faces: np.ndarray, size: int, cfg: AtlasConfig) -> float:
    """The share of the covered texels that two or more UV triangles cover (uv_coverage), cached beside the
    atlases (keyed by the UVs, faces and size) so that a warm load does not rasterise again."""
    h = hashlib.sha256(f"overlap{_CACHE_VERSION}:{size}".encode())
    h.update(np.ascontiguousarray(uv, np.float32).tobytes())
    h.update(np.ascontiguousarray(faces, np.int32).tobytes())
    path = cache_dir(cfg) / f"overlap-{h.hexdigest()[:32]}.txt"
    if cfg.cache and path.exists():
        try:
            return float(path.read_text())
        except (OSError, ValueError):
            pass
    covered = twice = 0
    for _, cov in uv_coverage_tiles(uv, faces, size):
        covered, twice = covered + int((cov >= 1).sum()), twice + int((cov >= 2).sum())
    overlap = float(twice / max(covered, 1))
    if cfg.cache:
        atomic_write(path, repr(overlap))
    return overlap


def _round_size(side: float, cfg: AtlasConfig) -> int:
    """A texture side: `side` texels rounded up to atlas.size_multiple and clamped to [min_size, max_size]."""
    m = max(1, cfg.size_multiple)
    return int(min(max(int(np.ceil(side / m) * m), cfg.min_size), cfg.max_size))


def check_uvs(inst: Instance, cfg: AtlasConfig) -> dict:
    """Whether `inst`'s own UVs can serve as its atlas, and why: {"usable", "why", "uv" (shifted into the unit
    tile), "size" (texels, from the UVs' density), "overlap", "degenerate", "density"}.

    Usable (atlas.uvs "auto") when: the UVs lie inside [0, 1] or wholly inside one unit tile (then shifted
    into it); at most atlas.max_overlap of the covered UV area is covered twice (mirrored or stacked charts),
    rasterised at the texture size; at most atlas.max_degenerate of the faces have zero UV area (those stay
    unpainted); and the texel density, at the size the UVs' own scale asks for, is within
    atlas.max_density_ratio of atlas.texels_per_metre. "keep" asks only for the one tile.
    """
    out = {"usable": False, "uv": None, "size": None, "overlap": None, "degenerate": None, "density": None}
    uv = inst.uv
    if uv is None or len(uv) != len(inst.vertices):
        return {**out, "why": "the mesh has no UVs"}
    uv = uv.astype(np.float64)
    if not np.isfinite(uv).all():
        return {**out, "why": "its UVs are not finite"}
    tile = np.floor(uv.min(0) + 1e-4)
    uv = uv - tile
    if uv.min() < -1e-4 or uv.max() > 1 + 1e-4:
        return {**out, "why": "its UVs span several unit tiles (tiling UVs)"}
    uv = np.clip(uv, 0.0, 1.0).astype(np.float32)
    uva = np.abs(_uv_areas(uv, inst.faces))
    degenerate = float((uva <= 1e-12).mean()) if len(uva) else 1.0
    total = float(uva.sum())
    if total <= 0:
        return {**out, "degenerate": degenerate, "why": "its UVs have no area"}
    size = _round_size(np.sqrt(inst.area / total) * cfg.texels_per_metre, cfg)
    density = size * np.sqrt(total / max(inst.area, 1e-12))
    out.update(uv=uv, size=size, degenerate=round(degenerate, 6), density=round(float(density), 2))
    if cfg.uvs == "keep":
        return {**out, "usable": True, "why": "atlas.uvs = keep"}
    overlap = _overlap(uv, inst.faces, size, cfg)
    out["overlap"] = round(overlap, 6)
    r = cfg.max_density_ratio
    if overlap > cfg.max_overlap:
        why = f"{overlap:.1%} of its UV area overlaps (mirrored or stacked charts; at most {cfg.max_overlap:.0%})"
    elif degenerate > cfg.max_degenerate:
        why = f"{degenerate:.1%} of its faces have zero UV area (at most {cfg.max_degenerate:.0%})"
    elif not cfg.texels_per_metre / r <= density <= cfg.texels_per_metre * r:
        why = (f"its texel density would be {density:.0f} texels/m at {size} px (target {cfg.texels_per_metre:g}, "
               f"within {r:g}x)")
    else:
        return {**out, "usable": True, "why": "its own UVs form a usable atlas" + (
            f" ({int(degenerate * len(uva))} faces of zero UV area stay unpainted)" if degenerate else "")}
    return {**out, "why": why}


def _choose(inst: Instance, cfg: AtlasConfig) -> tuple[Instance | None, dict]:
    """(the instance with its own UVs as its atlas, or None where xatlas must unwrap it; the `uvs` record)."""
    if cfg.uvs == "unwrap" or inst.uv is None:
        return None, {"used": "unwrapped", "why": "the mesh has no UVs" if inst.uv is None else "atlas.uvs = unwrap"}
    chk = check_uvs(inst, cfg)
    record = {k: chk[k] for k in ("why", "overlap", "degenerate", "density")}
    if chk["usable"]:
        return replace(inst, uv=chk["uv"], texture_size=chk["size"], uvs={"used": "kept", **record}), {}
    return None, {"used": "unwrapped", **record}


def uv_choice(inst: Instance, cfg: AtlasConfig) -> tuple[dict, int]:
    """(the `uvs` record, texture size) that unwrapping `inst` will give, without running xatlas."""
    kept, why = _choose(inst, cfg)
    return (kept.uvs, kept.texture_size) if kept is not None else (why, texture_size_for(inst.area, cfg))


def _cached(inst: Instance, cfg: AtlasConfig) -> tuple[Path, int, tuple | None]:
    """(cache file, texture size, its (vmapping, faces, uv) when cached and readable)."""
    size = texture_size_for(inst.area, cfg)
    path = cache_dir(cfg) / f"{_key(inst, size, cfg)}.npz"
    if cfg.cache and path.exists():
        try:
            with np.load(path) as z:
                return path, size, (z["vmapping"], z["faces"], z["uv"])
        except (OSError, KeyError, ValueError):
            log.warning("atlas cache entry %s unreadable; unwrapping again", path)
    return path, size, None


def _store(path: Path, result: tuple, cfg: AtlasConfig) -> None:
    if cfg.cache:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp.npz")
        os.close(fd)
        np.savez(tmp, vmapping=result[0], faces=result[1], uv=result[2])
        os.replace(tmp, path)  # atomic: a concurrent or killed run never sees half a file


def unwrap(inst: Instance, cfg: AtlasConfig) -> Instance:
    """A copy of `inst` with an atlas (uv, texture_size, uvs; vertex_map where xatlas split vertices along
    seams). Its own UVs where `atlas.uvs` keeps them (check_uvs), else xatlas, cached in `cache_dir(cfg)`
    keyed by mesh content, texture size and padding."""
    return unwrap_scene(Scene([inst]), replace(cfg, workers=1)).instances[0]


# Below this many triangles to unwrap, a process pool costs more than it saves.
POOL_MIN_TRIANGLES = 50_000


def unwrap_scene(scene: Scene, cfg: AtlasConfig | None = None, progress: bool = False) -> Scene:
    """Unwrap every instance (see unwrap); returns a new Scene (the input is not modified). Instances that
    xatlas must unwrap and that are not cached run in a pool of `atlas.workers` processes (0: one per core)."""
    cfg = cfg or AtlasConfig()
    out: list[Instance | None] = []
    todo: list[tuple[int, Path, int, dict]] = []
    for k, inst in enumerate(scene.instances):
        kept, why = _choose(inst, cfg)
        if kept is None and inst.triangles > cfg.max_unwrap_triangles:
            raise SceneError(f"{scene.source or 'scene'}: mesh '{inst.name}' has {inst.triangles} triangles, too "
                             f"many to unwrap (atlas.max_unwrap_triangles = {cfg.max_unwrap_triangles}); give it "
                             f"UVs of its own ({why['why']})")
        if kept is None:
            path, size, hit = _cached(inst, cfg)
            kept = None if hit is None else _apply(inst, *hit, size, why)
            if hit is None:
                todo.append((k, path, size, why))
        out.append(kept)
    workers = min(cfg.workers or os.cpu_count() or 1, len(todo))
    tris = sum(scene.instances[k].triangles for k, *_ in todo)
    jobs = [(scene.instances[k], size, cfg) for k, _, size, _ in todo]
    bar = None
    if progress and todo:
        bar = tqdm(total=len(todo), desc="unwrap", unit="inst", leave=False)
    if workers > 1 and tris >= POOL_MIN_TRIANGLES:
        # spawn: the parent may hold torch's threads, which a forked child would inherit locked.
        with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as pool:
            results = list(_counted(pool.map(_xatlas_job, jobs), bar))
    else:
        results = list(_counted(map(_xatlas_job, jobs), bar))
    if bar is not None:
        bar.close()
    for (k, path, size, why), res in zip(todo, results):
        _store(path, res, cfg)
        out[k] = _apply(scene.instances[k], *res, size, why)
    return replace(scene, instances=out)


def _counted(results, bar):
    for r in results:
        if bar is not None:
            bar.update(1)
        yield r


def _xatlas_job(job: tuple) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    return _xatlas(*job)


def _xatlas(inst: Instance, size: int, cfg: AtlasConfig) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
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


def _apply(inst: Instance, vmap: np.ndarray, faces: np.ndarray, uv: np.ndarray, size: int, why: dict) -> Instance:
    # Faces come back in input order, so face ids and per-face data stay valid.
    return replace(inst, vertices=inst.vertices[vmap], faces=faces,
                   normals=None if inst.normals is None else inst.normals[vmap],
                   uv=uv, texture_size=size, uvs=why, vertex_map=np.asarray(vmap, np.int64))
