"""3D-FRONT house JSON -> Scene, with furniture from a 3D-FUTURE models folder (or boxes where it is missing).

The house JSON has ``furniture`` (uid, jid, title, size/bbox), ``mesh`` (uid, type, xyz, faces, normal, uv)
and ``scene.room[]`` whose ``children`` place them with ``pos``, ``rot`` (quaternion x, y, z, w) and
``scale``. 3D-FRONT is Y up, in metres.
"""
from __future__ import annotations

import io
import json
import logging
import os
from pathlib import Path

import numpy as np
import trimesh

from ..config import SceneConfig
from ..errors import SceneError
from ..files import printable, read_regular
from .build import Part, build_scene, quat_matrix
from .categories import parse_name
from .gltf import MAX_FILE_BYTES
from .model import Scene
from .resolver import FolderResolver

log = logging.getLogger("roompainter")


MAX_HOUSE_BYTES = 2 << 30       # a house JSON (the largest of the dataset are some tens of MB)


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
    resolver = FolderResolver(str(path))
    try:
        data = read_regular(path, MAX_FILE_BYTES)      # a pipe or device would block trimesh's read
        m = trimesh.load(io.BytesIO(data), file_type="obj", force="mesh", process=False, resolver=resolver)
        v, f = np.asarray(m.vertices, dtype=np.float64), np.asarray(m.faces, dtype=np.int64).reshape(-1, 3)
        uv = getattr(m.visual, "uv", None)
    except Exception as e:  # noqa: BLE001 - trimesh raises many types for malformed files
        msg = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise SceneError(f"{path}: cannot read the furniture model ({msg[:160]})") from None
    if resolver.refused:
        raise SceneError(f"{path}: names {resolver.refused[0]}")
    if len(f) == 0:
        raise SceneError(f"{path}: the furniture model holds no triangles (damaged or not an OBJ file)")
    uv = np.asarray(uv, np.float64)[:, :2] if uv is not None and len(uv) == len(v) else None
    return v, f, uv


def _size(item: dict) -> np.ndarray | None:
    """(3,) a piece's size in metres from its `bbox` or `size`: 3 numbers, the nested [[x, y, z]] that
    3D-FRONT writes for some models, or two corners [[min], [max]]; 0.5 m a side where it has neither; None
    where what it has cannot be read."""
    value = item.get("bbox") or item.get("size")
    if value is None:
        return np.full(3, 0.5)
    try:
        a = np.asarray(value, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        return None
    if a.size == 6:
        a = np.abs(a[3:] - a[:3])
    return a if a.size == 3 and np.isfinite(a).all() else None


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


def room_keys(rooms: list[dict]) -> list[str]:
    """Each room's name, which `--room` takes and the run records: its instanceid as text (control characters
    escaped, files.printable; a number as written), `room<i>` for a room without one, and `<id>-2`, `<id>-3`
    after an id that repeats, so that every room has a name of its own (the run's 3D-FRONT record keeps the id
    as the house has it)."""
    out, taken = [], set()
    for i, r in enumerate(rooms):
        v = r.get("instanceid")
        base = printable(str(v)) if isinstance(v, (str, int, float)) and not isinstance(v, bool) and str(v).strip() \
            else f"room{i}"
        name, n = base, 1
        while name in taken:
            n += 1
            name = f"{base}-{n}"
        taken.add(name)
        out.append(name)
    return out


def room_ids(path: Path, left_out: list[str] | None = None) -> list[str]:
    """The names (room_keys) of a house's rooms that hold anything to paint: a child that refers to a mesh or
    a piece of furniture the house has (`--room all` paints each of them). A room whose children all refer
    to nothing is left out, with a line saying so appended to `left_out` (else logged as a warning)."""
    house = _read_house(Path(path))
    keys, meshes, furn = house_index(house)
    out = []
    for key, r in zip(keys, house["scene"]["room"]):
        kids = r.get("children", [])
        if any(_hashable(c.get("ref")) and (c["ref"] in meshes or c["ref"] in furn) for c in kids):
            out.append(key)
        elif kids:
            line = f"room {key}: left out: none of its {len(kids)} children refers to a mesh or furniture of the house"
            if left_out is None:
                log.warning("%s", line)
            else:
                left_out.append(line)
    return out


def _hashable(v) -> bool:
    return isinstance(v, (str, int)) and not isinstance(v, bool)


# The last house read, by (path, size, mtime), with its lookups (HouseIndex): `--room all` plans every room of
# one house, and re-reading and re-indexing a large house per room made planning quadratic in the rooms.
_HOUSE_CACHE: dict[tuple, dict] = {}
_INDEX_CACHE: dict[int, tuple] = {}


def house_index(house: dict) -> tuple[list[str], dict, dict]:
    """(room_keys of its rooms, mesh uid -> mesh, furniture uid -> piece) of a house read by _read_house,
    made once per house."""
    hit = _INDEX_CACHE.get(id(house))
    if hit is None or hit[0] is not house:
        _INDEX_CACHE.clear()
        hit = _INDEX_CACHE[id(house)] = (house, room_keys(house["scene"]["room"]),
                                         {m["uid"]: m for m in house.get("mesh", []) if _hashable(m.get("uid"))},
                                         {f["uid"]: f for f in house.get("furniture", []) if _hashable(f.get("uid"))})
    return hit[1:]


def _read_house(path: Path) -> dict:
    try:
        st = os.stat(path)
        key = (str(Path(path).resolve()), st.st_size, st.st_mtime_ns)
        if key in _HOUSE_CACHE:
            return _HOUSE_CACHE[key]
        house = json.loads(read_regular(Path(path), MAX_HOUSE_BYTES))
    except RecursionError:
        raise SceneError(f"{path}: its JSON is nested too deep") from None
    except (OSError, ValueError) as e:
        raise SceneError(f"{path}: not a readable JSON file ({getattr(e, 'strerror', None) or e})") from None
    if not isinstance(house, dict) or not isinstance(house.get("scene"), dict) \
            or not isinstance(house["scene"].get("room"), list) \
            or not all(isinstance(r, dict) for r in house["scene"]["room"]):
        raise SceneError(f"{path}: not a 3D-FRONT house (scene.room must be a list of rooms)")
    for part in ("mesh", "furniture"):
        if not isinstance(house.get(part, []), list) or not all(isinstance(m, dict) for m in house.get(part, [])):
            raise SceneError(f"{path}: '{part}' must be a list of objects")
    rooms = house["scene"]["room"]
    for r in rooms:
        if not isinstance(r.get("children", []), list) or not all(isinstance(c, dict) for c in r.get("children", [])):
            raise SceneError(f"{path}: room '{printable(str(r.get('instanceid', '?')))}': children must be a list "
                             f"of objects")
    _HOUSE_CACHE.clear()
    _HOUSE_CACHE[key] = house
    return house


def load_front3d(path: Path, room: str | None, future_dir: str | Path | None, cfg: SceneConfig) -> Scene:
    house = _read_house(path)
    rooms = house["scene"]["room"]
    ids = house_index(house)[0]
    if room is None:
        listing = ", ".join(f"{k} ({len(r.get('children', []))} parts)" for k, r in zip(ids, rooms))
        raise RoomListError(f"{path}: choose a room with --room ID (or --room all); rooms: {listing[:2000]}")
    index = ids.index(room) if room in ids else next(
        (i for i, r in enumerate(rooms) if str(r.get("instanceid")) == room), None)
    if index is None:
        shown = ", ".join(ids[:50]) + (f", ... ({len(ids)} rooms)" if len(ids) > 50 else "")
        raise SceneError(f"{path}: no room '{printable(room)}' (rooms: {shown})")
    rm, room = rooms[index], ids[index]
    fdir = Path(future_dir) if future_dir else None
    if fdir is not None and not fdir.is_dir():
        raise SceneError(f"--future-dir {fdir}: no such folder (leave it out to stand boxes in for the furniture)")
    try:
        scene = _build(path, room, rm, house, fdir, cfg)
    except (TypeError, ValueError, KeyError, AttributeError) as e:
        raise SceneError(f"{path}: room '{room}': {e}") from None
    scene.room_record = {"instanceid": rm.get("instanceid"), "index": index}
    return scene


def _build(path: Path, room: str, rm: dict, house: dict, fdir: Path | None, cfg: SceneConfig) -> Scene:
    _, meshes, furn = house_index(house)
    cats_by_jid = _model_categories(fdir)

    parts, categories, frame_flags, fronts, replaced, records = [], {}, {}, {}, [], {}
    unreadable, left_out = [], []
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
            model = _safe_model_path(fdir, jid, path) if fdir is not None else None   # an escape is refused
            v = f = uv = None
            if model is not None and model.exists():
                try:
                    v, f, uv = _read_obj(model)
                except SceneError as e:          # one unreadable model never refuses the room: a box stands in
                    unreadable.append(f"{printable(cat)} ({str(e).split(': ', 1)[-1][:120]})")
            boxed = v is None
            if boxed:
                size = _size(item)
                if size is None:
                    left_out.append(f"{printable(cat)} (furniture {printable(str(ref))[:40]}: its size is "
                                    f"unreadable)")
                    continue
                v, f = _box(size)
                replaced.append(cat)
            seen[cat] = seen.get(cat, 0) + 1
            name = cat if seen[cat] == 1 else f"{cat}#{seen[cat]}"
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
    for what, items in (("unreadable furniture model(s), replaced by boxes", unreadable),
                        ("piece(s) of furniture left out", left_out)):
        if items:
            scene.warnings.append(f"{path}: room '{room}': {len(items)} {what}: {'; '.join(items[:5])}"
                                  + ("; ..." if len(items) > 5 else ""))
    if replaced:
        where = "no --future-dir given" if fdir is None else f"missing in {fdir}"
        scene.warnings.append(f"{path}: {len(replaced)} furniture model(s) {where}, replaced by boxes: "
                              f"{', '.join(sorted(set(replaced)))}")
    return scene
