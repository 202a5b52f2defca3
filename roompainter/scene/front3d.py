"""3D-FRONT house JSON -> Scene, with furniture from a 3D-FUTURE models folder (or boxes where it is missing).

The house JSON has ``furniture`` (uid, jid, title, size/bbox), ``mesh`` (uid, type, xyz, faces, normal, uv)
and ``scene.room[]`` whose ``children`` place them with ``pos``, ``rot`` (quaternion x, y, z, w) and
``scale``. 3D-FRONT is Y up, in metres.
"""
from __future__ import annotations

import json
import logging
from pathlib import Path

import numpy as np
import trimesh

from ..config import SceneConfig
from ..errors import SceneError
from .build import Part, build_scene, quat_matrix
from .categories import parse_name
from .model import Scene

log = logging.getLogger("roompainter")


class RoomListError(SceneError):
    """No --room was given: the message lists the rooms."""


def _quat_to_matrix(q) -> np.ndarray:
    """(3, 3) the rotation of a 3D-FRONT `rot` (x, y, z, w), normalised first (the files' are not always unit)."""
    x, y, z, w = (float(c) for c in q)
    n = np.sqrt(x * x + y * y + z * z + w * w) or 1.0
    return quat_matrix(x / n, y / n, z / n, w / n)


def _box(size) -> tuple[np.ndarray, np.ndarray]:
    """An axis-aligned box of `size` (x, y, z metres) standing on y = 0, centred in x and z, outward faces."""
    sx, sy, sz = (max(float(s), 1e-3) for s in size)
    b = trimesh.creation.box(extents=(sx, sy, sz))
    v = np.asarray(b.vertices) + [0.0, sy / 2, 0.0]
    return v, np.asarray(b.faces)


def _safe_model_path(future_dir: Path, jid: str, house: Path) -> Path:
    if not jid or Path(jid).is_absolute() or ".." in Path(jid).parts or "\\" in jid:
        raise SceneError(f"{house}: furniture jid '{jid}' would escape the models folder {future_dir}")
    p = (future_dir / jid / "raw_model.obj").resolve()
    root = future_dir.resolve()
    if root not in p.parents:
        raise SceneError(f"{house}: furniture jid '{jid}' would escape the models folder {future_dir}")
    return p


def _model_categories(future_dir: Path | None) -> dict[str, str]:
    """jid -> category from 3D-FUTURE's model_info.json (in the folder or its parent), if present."""
    if future_dir is None:
        return {}
    for cand in (future_dir / "model_info.json", future_dir.parent / "model_info.json"):
        if cand.exists():
            try:
                info = json.loads(cand.read_text())
                return {m["model_id"]: str(m.get("category") or m.get("super-category") or "").lower()
                        for m in info if "model_id" in m}
            except (ValueError, KeyError, TypeError):
                log.warning("%s: unreadable model_info.json, categories come from the house file", cand)
    return {}


def _read_obj(path: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """(vertices, faces, UVs or None) of a 3D-FUTURE raw_model.obj; its UVs are an atlas of its own, which
    atlas.uvs = "auto" keeps where usable."""
    try:
        m = trimesh.load(str(path), file_type="obj", force="mesh", process=False)
        v, f = np.asarray(m.vertices, dtype=np.float64), np.asarray(m.faces, dtype=np.int64).reshape(-1, 3)
        uv = getattr(m.visual, "uv", None)
    except Exception as e:  # noqa: BLE001 - trimesh raises many types for malformed files
        msg = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise SceneError(f"{path}: cannot read the furniture model ({msg[:160]})") from None
    if len(f) == 0:
        raise SceneError(f"{path}: the furniture model holds no triangles (damaged or not an OBJ file)")
    uv = np.asarray(uv, np.float64)[:, :2] if uv is not None and len(uv) == len(v) else None
    return v, f, uv


def _numbers(value, count: int | None, what: str) -> np.ndarray:
    """`value` as float64 numbers (exactly `count` of them, or a multiple of 3 for count=None)."""
    if isinstance(value, (str, bytes)) or not isinstance(value, (list, tuple)):
        raise ValueError(f"{what} must be a list of numbers (got {type(value).__name__})")
    if not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in value):
        raise ValueError(f"{what} must hold numbers only")
    a = np.asarray(value, dtype=np.float64)
    if count is not None and a.size != count:
        raise ValueError(f"{what} must have {count} numbers (got {a.size})")
    if count is None and a.size % 3:
        raise ValueError(f"{what} must have a multiple of 3 numbers (got {a.size})")
    if not np.isfinite(a).all():
        raise ValueError(f"{what} holds NaN or infinity")
    return a


def room_ids(path: Path) -> list[str]:
    """The instance ids of a house's rooms that hold anything to paint (`--room all` paints each of them)."""
    return [str(r.get("instanceid")) for r in _read_house(Path(path))["scene"]["room"] if r.get("children")]


def _read_house(path: Path) -> dict:
    try:
        house = json.loads(Path(path).read_text())
    except (OSError, ValueError) as e:
        raise SceneError(f"{path}: not a readable JSON file ({e})") from None
    if not isinstance(house, dict) or not isinstance(house.get("scene"), dict) \
            or not isinstance(house["scene"].get("room"), list) \
            or not all(isinstance(r, dict) for r in house["scene"]["room"]):
        raise SceneError(f"{path}: not a 3D-FRONT house (scene.room must be a list of rooms)")
    for key in ("mesh", "furniture"):
        if not isinstance(house.get(key, []), list) or not all(isinstance(m, dict) for m in house.get(key, [])):
            raise SceneError(f"{path}: '{key}' must be a list of objects")
    rooms = house["scene"]["room"]
    for r in rooms:
        if not isinstance(r.get("children", []), list) or not all(isinstance(c, dict) for c in r.get("children", [])):
            raise SceneError(f"{path}: room '{r.get('instanceid', '?')}': children must be a list of objects")
    return house


def load_front3d(path: Path, room: str | None, future_dir: str | Path | None, cfg: SceneConfig) -> Scene:
    house = _read_house(path)
    rooms = house["scene"]["room"]
    ids = [str(r.get("instanceid", "?")) for r in rooms]
    if room is None:
        listing = ", ".join(f"{r.get('instanceid', '?')} ({len(r.get('children', []))} parts)" for r in rooms)
        raise RoomListError(f"{path}: choose a room with --room ID (or --room all); rooms: {listing}")
    match = [r for r in rooms if r.get("instanceid") == room]
    if not match:
        raise SceneError(f"{path}: no room '{room}' (rooms: {', '.join(ids)})")
    rm = match[0]
    fdir = Path(future_dir) if future_dir else None
    if fdir is not None and not fdir.is_dir():
        raise SceneError(f"--future-dir {fdir}: no such folder (leave it out to stand boxes in for the furniture)")
    try:
        return _build(path, room, rm, house, fdir, cfg)
    except (TypeError, ValueError, KeyError, AttributeError) as e:
        raise SceneError(f"{path}: room '{room}': {e}") from None


def _build(path: Path, room: str, rm: dict, house: dict, fdir: Path | None, cfg: SceneConfig) -> Scene:
    meshes = {m["uid"]: m for m in house.get("mesh", []) if "uid" in m}
    furn = {f["uid"]: f for f in house.get("furniture", []) if "uid" in f}
    cats_by_jid = _model_categories(fdir)

    parts, categories, frame_flags, fronts, replaced, records = [], {}, {}, {}, [], {}
    seen: dict[str, int] = {}
    for k, child in enumerate(rm.get("children", [])):
        ref = child.get("ref")
        where = f"child {k} (ref {str(ref)[:40]})"
        rot = _quat_to_matrix(_numbers(child.get("rot", [0, 0, 0, 1]), 4, f"{where}: rot"))
        scale = _numbers(child.get("scale", [1, 1, 1]), 3, f"{where}: scale")
        pos = _numbers(child.get("pos", [0, 0, 0]), 3, f"{where}: pos")
        if not isinstance(ref, (str, int)):
            raise ValueError(f"{where}: ref must be a string")
        if ref in meshes:
            m = meshes[ref]
            v = _numbers(m.get("xyz", []), None, f"mesh {ref}: xyz").reshape(-1, 3)
            faces = _numbers(m.get("faces", []), None, f"mesh {ref}: faces")
            if (faces != np.round(faces)).any():
                raise ValueError(f"mesh {ref}: faces must be whole numbers")
            f = faces.astype(np.int64).reshape(-1, 3)
            mtype = str(m.get("type", "Mesh"))
            name = f"{mtype}_{ref}/{k}"
            v = (v * scale) @ rot.T + pos
            parts.append(Part(name, v, f))
            records[name] = {"uid": str(ref), "type": mtype}
            cat, is_frame = parse_name(mtype)
            frame_flags[name] = is_frame
            categories[name] = cat
        elif ref in furn:
            item = furn[ref]
            jid = str(item.get("jid", ""))
            title = str(item.get("title") or item.get("category") or "object")
            cat = cats_by_jid.get(jid) or parse_name(title)[0]
            seen[cat] = seen.get(cat, 0) + 1
            name = cat if seen[cat] == 1 else f"{cat}#{seen[cat]}"
            v = f = uv = None
            if fdir is not None:
                mp = _safe_model_path(fdir, jid, path)
                if mp.exists():
                    v, f, uv = _read_obj(mp)
            boxed = v is None
            if boxed:
                size = _numbers(item.get("bbox") or item.get("size") or [0.5, 0.5, 0.5], 3, f"furniture {ref}: size")
                v, f = _box(size)
                replaced.append(cat)
            v = (v * scale) @ rot.T + pos
            parts.append(Part(name, v, f, None, uv))
            # What rebuilds the house with the painted model (the exports' 3D-FRONT record, runs.FRONT3D).
            records[name] = {"uid": str(ref), "jid": jid, "instanceid": child.get("instanceid"),
                             "pos": pos.tolist(), "rot": [float(x) for x in child.get("rot", [0, 0, 0, 1])],
                             "scale": scale.tolist(),
                             "model": "box" if boxed else "3D-FUTURE"}
            categories[name] = cat
            frame_flags[name] = False
            # 3D-FUTURE models face +Z in their own frame.
            fr = rot @ np.array([0.0, 0.0, 1.0])
            fr[1] = 0.0
            if np.linalg.norm(fr) > 1e-6:
                fronts[name] = (fr / np.linalg.norm(fr)).astype(np.float32)
    if not parts:
        raise SceneError(f"{path}: room '{room}' has no meshes or furniture")
    # 3D-FRONT is Y up by definition: no detection.
    cfg2 = SceneConfig(**{**cfg.__dict__, "up": "y" if cfg.up == "auto" else cfg.up})
    scene = build_scene(parts, cfg2, source=str(path), categories=categories, frame_flags=frame_flags,
                        fronts=fronts, records=records)
    scene.room = room
    if replaced:
        where = "no --future-dir given" if fdir is None else f"missing in {fdir}"
        scene.warnings.append(f"{path}: {len(replaced)} furniture model(s) {where}, replaced by boxes: "
                              f"{', '.join(sorted(set(replaced)))}")
    return scene
