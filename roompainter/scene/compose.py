"""Assemble a room from separate files: place furniture scenes inside a room scene.

    room = load_scene("simple_room.glb")
    chair = load_scene("chair.glb")
    scene = compose(room, [(chair, (1.0, 0.0, -2.0), 90.0)])

Each placed piece is rotated about the vertical axis (yaw, degrees, counter-clockwise seen from above),
set down so its lowest point rests at the given height, and centred at the given x and z.
"""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import trimesh

from ..config import SceneConfig
from .load import load_scene
from .model import Scene


def _yaw(deg: float) -> np.ndarray:
    a = np.radians(deg)
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def compose(room: Scene, pieces: list[tuple[Scene, tuple[float, float, float], float]]) -> Scene:
    """A new Scene: `room`'s instances, then each piece's furniture placed at (x, floor_y, z) with a yaw.

    The placed instances keep their names (made unique) and categories; their `front` turns with them.
    """
    insts = list(room.instances)
    names = {i.name for i in insts}
    for scene, (x, y, z), yaw in pieces:
        R = _yaw(yaw)
        allv = np.concatenate([i.vertices for i in scene.instances])
        lo, hi = allv.min(0), allv.max(0)
        pivot = np.array([(lo[0] + hi[0]) / 2, lo[1], (lo[2] + hi[2]) / 2])
        for inst in scene.instances:
            v = (inst.vertices - pivot) @ R.T + np.array([x, y, z])
            n = None if inst.normals is None else inst.normals @ R.T
            front = inst.front if inst.front is not None else np.array([0.0, 0.0, 1.0])
            name = inst.name
            k = 2
            while name in names:
                name = f"{inst.name}#{k}"
                k += 1
            names.add(name)
            insts.append(replace(inst, name=name, vertices=v.astype(np.float32),
                                 normals=None if n is None else n.astype(np.float32),
                                 front=(R @ front).astype(np.float32), is_room_frame=False, uv=inst.uv))
    return Scene(instances=insts, up=room.up, source=room.source, warnings=list(room.warnings))


def save_glb(scene: Scene, path) -> None:
    """Write the scene's geometry and UVs (no textures) as a GLB with one node per instance, named as the
    instances. Y up, metres: reading it back gives the same instances (the room frame as one node "room_frame").
    """
    out = trimesh.Scene()
    for inst in scene.instances:
        vis = None if inst.uv is None else trimesh.visual.TextureVisuals(uv=inst.uv.astype(np.float64))
        mesh = trimesh.Trimesh(inst.vertices, inst.faces, vertex_normals=inst.normals, visual=vis, process=False)
        out.add_geometry(mesh, node_name=inst.name, geom_name=inst.name)
    with open(path, "wb") as f:
        f.write(out.export(file_type="glb"))


def fixture_room(fixtures: str | Path) -> Scene:
    """The shared test meshes assembled into a kitchen: simple_room.glb with chair.glb, kitchen_counter.glb
    and fridge_body.glb (Z up) standing on its floor. Used by the tests and the benchmarks."""
    d = Path(fixtures)
    room = load_scene(d / "simple_room.glb")
    floor = float(room.room_frame.bbox[1, 1])
    chair = load_scene(d / "chair.glb")
    counter = load_scene(d / "kitchen_counter.glb")
    fridge = load_scene(d / "fridge_body.glb", SceneConfig(up="z"))
    return compose(room, [(chair, (-2.0, floor, 1.5), 30.0), (counter, (-4.6, floor, -2.0), 0.0),
                          (fridge, (-4.5, floor, 1.0), 90.0)])
