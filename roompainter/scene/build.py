"""Raw parts to a `Scene`: every reader (glTF, OBJ/PLY through trimesh, 3D-FRONT) ends here.

`build_scene` cleans meshes (drops degenerate faces, rejects NaN/inf), merges the room-frame parts into one
instance, converts the source's up axis to Y, applies the scale and names categories.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass, replace

import numpy as np
import trimesh

from ..config import SceneConfig
from ..errors import SceneError
from .categories import parse_name
from .model import Instance, Scene

log = logging.getLogger("roompainter")


@dataclass
class Part:
    """One raw mesh of a scene file before cleaning: a node's triangles in world space (metres once scaled).

    Attributes:
        name: the node's name.
        vertices: (V, 3) float64.
        faces: (F, 3) int64 indices into `vertices`.
        normals: (V, 3) or None where the file has none.
        uv: (V, 2) in RoomPainter's convention (v = 0 at the bottom of the texture), or None.
    """

    name: str
    vertices: np.ndarray
    faces: np.ndarray
    normals: np.ndarray | None = None
    uv: np.ndarray | None = None


def quat_matrix(x: float, y: float, z: float, w: float) -> np.ndarray:
    """(3, 3) the rotation of the unit quaternion (x, y, z, w), glTF's and 3D-FRONT's order."""
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


# A room is metres across: what lies outside these extents is a unit or --scale mistake (and coordinates of
# 1e20 m make xatlas loop on an assertion).
MAX_EXTENT_M = 1e4
MIN_EXTENT_M = 1e-2


def check_extent(lo: np.ndarray, hi: np.ndarray, source: str) -> None:
    """SceneError for a scene (corners lo, hi (3,), metres) whose size is absurd for a room, or that is flat
    (nothing to stand around and look at)."""
    with np.errstate(over="ignore", invalid="ignore"):
        ext = np.asarray(hi, np.float64) - np.asarray(lo, np.float64)
    big = float(np.max(ext)) if np.isfinite(ext).all() else float("inf")
    if big > MAX_EXTENT_M:
        raise SceneError(f"{source}: the scene is {big:.3g} m across, too large for a room (at most "
                         f"{MAX_EXTENT_M:g} m); check --scale (e.g. 0.01 for centimetres)")
    if big < MIN_EXTENT_M:
        raise SceneError(f"{source}: the scene is {big:.3g} m across, too small for a room (at least "
                         f"{MIN_EXTENT_M:g} m); check --scale")
    if float(np.min(ext)) < 1e-3 * big:
        raise SceneError(f"{source}: the scene is flat ({float(np.min(ext)):.3g} m thick, {big:.3g} m across): "
                         f"a room or object needs volume to be seen and painted")


def detect_up(parts: list[Part], default: str = "y") -> str:
    """Guess the source up axis ("y" or "z") from geometry.

    Rooms are wider than tall: when the scene is room-sized (its largest extent over 2.5 m) the up axis is
    the one of Y and Z with the smaller extent. For a single object there is no such cue, and the format's
    convention (`default`) holds; pass --up to say otherwise.
    """
    finite = [p.vertices[np.isfinite(p.vertices).all(1)] for p in parts if len(p.vertices)]
    if not finite:
        return default
    allv = np.concatenate(finite)
    ext = allv.max(0) - allv.min(0)
    if ext.max() > 2.5 and abs(ext[1] - ext[2]) > 0.1 * ext.max():
        return "y" if ext[1] < ext[2] else "z"
    return default


def _z_to_y(a: np.ndarray) -> np.ndarray:
    """Rotate -90 degrees about X: (x, y, z) -> (x, z, -y); Z-up becomes Y-up, handedness kept."""
    return np.stack([a[:, 0], a[:, 2], -a[:, 1]], axis=1)


def clean_part(name: str, v: np.ndarray, f: np.ndarray, source: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Reject NaN/inf vertices; drop degenerate and out-of-range faces. Returns (vertices, faces, (F,) bool
    which of the input faces were kept)."""
    if len(v) and not np.isfinite(v).all():
        raise SceneError(f"{source}: node '{name}' has NaN or infinite vertex coordinates")
    f = np.asarray(f, dtype=np.int64).reshape(-1, 3)
    keep = np.ones(len(f), bool)
    if len(f):
        bad_idx = (f < 0) | (f >= len(v))
        if bad_idx.any():
            raise SceneError(f"{source}: node '{name}' has face indices outside its {len(v)} vertices")
        repeated = (f[:, 0] == f[:, 1]) | (f[:, 1] == f[:, 2]) | (f[:, 0] == f[:, 2])
        tri = v[f]
        area2 = np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
        scale = max(float(np.abs(v).max()), 1e-9)
        keep = ~repeated & (area2 > 1e-12 * scale * scale)
        f = f[keep]
    return v, f, keep


def build_scene(parts: list[Part], cfg: SceneConfig, source: str, default_up: str = "y",
                categories: dict[str, str] | None = None, frame_flags: dict[str, bool] | None = None,
                fronts: dict[str, np.ndarray] | None = None, origins: list | None = None,
                records: dict[str, dict] | None = None) -> Scene:
    """Turn raw parts into a Scene: clean, orient, scale, categorise and merge the room frame.

    `categories` / `frame_flags` / `fronts` override the name rules per part name (3D-FRONT knows them).
    `origins`: per part, its gltf.SourceRefs (where its primitives came from), kept on the instances;
    `records`: per part name, what the source knows of it (3D-FRONT's uid, jid and placement), kept likewise.
    """
    if cfg.up not in ("auto", "y", "z"):
        raise SceneError(f"{source}: up axis must be auto, y or z (got '{cfg.up}')")
    up = detect_up(parts, default_up) if cfg.up == "auto" else cfg.up
    warn: list[str] = []
    cleaned = []
    empty = []
    refs: dict[int, list] = {}       # cleaned part -> its SourceRefs, face ranges after cleaning
    for i, p in enumerate(parts):
        name, f = p.name, p.faces
        v, f2, keep = clean_part(name, p.vertices, f, source)
        if len(f2) == 0:
            empty.append(name)
            continue
        if len(f2) < len(f):
            log.debug("%s: node '%s': dropped %d degenerate faces", source, name, len(f) - len(f2))
        if origins is not None:
            refs[len(cleaned)] = _kept_refs(origins[i], keep)
        cleaned.append(Part(name, v, f2, p.normals, p.uv))
    if not cleaned:
        which = f"node '{empty[0]}'" if len(empty) == 1 else f"{len(empty)} nodes"
        raise SceneError(f"{source}: {which}: mesh has no faces")
    if cfg.split_components and len(cleaned) == 1:
        cleaned, refs = _split_part(cleaned[0]), {}
    if empty:
        warn.append(f"{source}: skipped {len(empty)} node(s) with no faces: {', '.join(empty[:5])}")

    if not (np.isfinite(cfg.scale) and cfg.scale > 0):
        raise SceneError(f"{source}: --scale / scene.scale must be a finite number above 0 (got {cfg.scale})")
    # Checked in float64 before anything is cast to float32 (where 1e300 m would silently become inf).
    with np.errstate(over="ignore", invalid="ignore"):
        check_extent(np.min([p.vertices[p.faces.reshape(-1)].min(0) for p in cleaned], 0) * cfg.scale,
                     np.max([p.vertices[p.faces.reshape(-1)].max(0) for p in cleaned], 0) * cfg.scale, source)
    frame_parts, furniture = [], []
    used: dict[str, int] = {}
    for i, p in enumerate(cleaned):
        name, f, n, uv = p.name, p.faces, p.normals, p.uv
        v = p.vertices * cfg.scale
        if up == "z":
            v = _z_to_y(v)
            n = _z_to_y(n) if n is not None else None
        if n is not None:
            ln = np.linalg.norm(n, axis=1, keepdims=True)
            n = np.where(ln > 1e-12, n / np.maximum(ln, 1e-12), 0.0)
            if not np.isfinite(n).all() or (ln < 1e-12).any():
                n = None  # unusable normals: fall back to computed ones
        cat, is_frame = parse_name(name, cfg.room_frame_names)
        if categories and name in categories:
            cat = categories[name]
        if frame_flags and name in frame_flags:
            is_frame = frame_flags[name]
        inst = Instance(name=name, category=cat, vertices=v.astype(np.float32), faces=f.astype(np.int32),
                        is_room_frame=is_frame,
                        normals=None if n is None else n.astype(np.float32),
                        uv=None if uv is None else uv.astype(np.float32),
                        front=None if not fronts or name not in fronts else fronts[name], sources=refs.get(i),
                        records=[{"part": name, **records[name]}] if records and name in records else None)
        (frame_parts if is_frame else furniture).append(inst)

    if not frame_parts and cfg.frame_footprint_fraction > 0 and len(furniture) > 1:
        frame_parts, furniture = _frame_by_footprint(furniture, cfg.frame_footprint_fraction)
    instances = []
    if frame_parts:
        instances.append(merge_instances(frame_parts, "room_frame", "room", is_room_frame=True))
    else:
        warn.append(f"{source}: no room frame (walls, floor, ceiling) found; painting furniture only")
    for inst in furniture:
        base = inst.name
        if base in used:
            used[base] += 1
            inst.name = f"{base}#{used[base]}"
        else:
            used[base] = 1
        instances.append(inst)
    return Scene(instances=instances, up=up, source=source, warnings=warn, scale=float(cfg.scale))


def _kept_refs(refs: list, keep: np.ndarray) -> list:
    """The SourceRefs of a part after cleaning kept the faces `keep` (F,) bool of its faces."""
    out, start = [], 0
    for r in refs:
        k = keep[r.face_start:r.face_start + len(r.faces)]
        out.append(replace(r, face_start=start, faces=r.faces[k]))
        start += int(k.sum())
    return out


def _frame_by_footprint(insts: list[Instance], fraction: float) -> tuple[list[Instance], list[Instance]]:
    """Floor/ceiling slabs cover (almost) the whole footprint of a room: take those as room frame."""
    lo = np.min([i.bbox[0] for i in insts], 0)
    hi = np.max([i.bbox[1] for i in insts], 0)
    total = (hi[0] - lo[0]) * (hi[2] - lo[2])
    if total <= 0:
        return [], insts
    frame, rest = [], []
    for i in insts:
        b = i.bbox
        ex = b[1] - b[0]
        cover = ex[0] * ex[2] / total
        slab = ex[1] <= 0.1 * min(ex[0], ex[2])  # thin and flat: a floor or ceiling, not a counter top
        (frame if cover >= fraction and slab else rest).append(i)
    if not rest:  # everything is that big: no cue at all
        return [], insts
    for i in frame:
        i.is_room_frame = True
        i.category = "room"
    return frame, rest


def merge_instances(parts: list[Instance], name: str, category: str, is_room_frame: bool) -> Instance:
    """Concatenate several instances into one (normals and UVs kept only if every part has them)."""
    offs = np.cumsum([0] + [len(p.vertices) for p in parts[:-1]])
    v = np.concatenate([p.vertices for p in parts])
    f = np.concatenate([p.faces + o for p, o in zip(parts, offs)]).astype(np.int32)
    n = np.concatenate([p.normals for p in parts]) if all(p.normals is not None for p in parts) else None
    uv = np.concatenate([p.uv for p in parts]) if all(p.uv is not None for p in parts) else None
    sources = None
    if all(p.sources is not None for p in parts):
        foffs = np.cumsum([0] + [len(p.faces) for p in parts[:-1]])
        sources = [replace(r, vertex_start=r.vertex_start + int(o), face_start=r.face_start + int(fo))
                   for p, o, fo in zip(parts, offs, foffs) for r in p.sources]
    recs = [r for p in parts for r in p.records or []] or None
    return Instance(name=name, category=category, vertices=v, faces=f, is_room_frame=is_room_frame,
                    normals=n, uv=uv, sources=sources, records=recs)


def _split_part(part: Part) -> list[Part]:
    """Split one raw part into its connected components (faces sharing vertices)."""
    name, v, f, n, uv = part.name, part.vertices, part.faces, part.normals, part.uv
    mesh = trimesh.Trimesh(v, f, process=False)
    labels = trimesh.graph.connected_component_labels(mesh.face_adjacency, node_count=len(f))
    out = []
    for k in np.unique(labels):
        fsel = f[labels == k]
        used, inv = np.unique(fsel, return_inverse=True)
        out.append(Part(f"{name}_{k:03d}", v[used], inv.reshape(-1, 3), None if n is None else n[used],
                        None if uv is None else uv[used]))
    return out
