"""Read GLB/glTF/OBJ/PLY files (and 3D-FRONT house JSON, via `front3d`) into a `Scene`: each reader gives raw
parts, and every path ends in `build.build_scene`.
"""
from __future__ import annotations

import logging
import warnings
from pathlib import Path

import numpy as np
import trimesh

from ..config import SceneConfig
from ..errors import SceneError
from .build import Part, build_scene
from .categories import parse_name
from .front3d import load_front3d
from .gltf import gltf_parts, read_gltf
from .model import Scene
from .resolver import FolderResolver
from .sample import sample_room

log = logging.getLogger("roompainter")

MESH_FORMATS = {".glb": "glb", ".gltf": "gltf", ".obj": "obj", ".ply": "ply"}
FORMATS = sorted(MESH_FORMATS) + [".json"]


def load_scene(path: str | Path | None = None, cfg: SceneConfig | None = None, *, room: str | None = None,
               future_dir: str | Path | None = None) -> Scene:
    """Load a scene file, or the built-in sample room when `path` is None.

    Args:
        path: .glb/.gltf/.obj/.ply, or a 3D-FRONT house .json.
        cfg: up axis, scale, component splitting, extra room-frame names.
        room: 3D-FRONT room instance id (required for .json).
        future_dir: 3D-FUTURE models folder for 3D-FRONT furniture.
    Raises:
        SceneError: with a one-line message naming the file/node and what is wrong.
    """
    cfg = cfg or SceneConfig()
    if path is None:
        for opt, val in (("--room", room), ("--future-dir", future_dir)):
            if val is not None:
                raise SceneError(f"{opt} is for 3D-FRONT house files; the built-in sample room has no rooms or "
                                 f"models folder")
        return sample_room()
    path = check_scene_path(path)
    ext = path.suffix.lower()
    if ext == ".json":
        return load_front3d(path, room=room, future_dir=future_dir, cfg=cfg)
    if ext not in MESH_FORMATS:
        raise SceneError(f"{path}: unknown format '{ext or path.name}' (expected one of {', '.join(FORMATS)})")
    for opt, val in (("--room", room), ("--future-dir", future_dir)):
        if val is not None:
            raise SceneError(f"{path}: {opt} is for 3D-FRONT house files (.json), not {ext} scenes")
    origins = gltf = None
    if ext in (".gltf", ".glb"):
        gltf = read_gltf(path)
        parts, origins = gltf_parts(gltf, str(path))
    else:
        parts = _read_trimesh(path, MESH_FORMATS[ext], cfg)
    scene = build_scene(parts, cfg, source=str(path), default_up="y", origins=origins)
    scene.gltf = gltf          # the checked bytes the export writes from (never a second read of the file)
    # Names that say nothing ("mesh20-geometry") get the file's name instead ("chair_model.obj" -> "chair").
    stem_cat, _ = parse_name(path.stem)
    for inst in scene.furniture:
        if inst.category == "object" and stem_cat != "object":
            inst.category = stem_cat
    return scene


def check_scene_path(path: str | Path) -> Path:
    """The scene file as a Path, or SceneError: missing, a folder, or not a regular file (a FIFO or device
    would block every reader)."""
    path = Path(path)
    if not path.exists():
        raise SceneError(f"{path}: no such file")
    if path.is_dir():
        raise SceneError(f"{path}: is a folder, not a scene file")
    if not path.is_file():
        raise SceneError(f"{path}: not a regular file (a pipe, socket or device); give a scene file")
    return path


def _read_trimesh(path: Path, file_type: str, cfg: SceneConfig) -> list[Part]:
    resolver = FolderResolver(str(path))
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            logging.getLogger("trimesh").setLevel(logging.ERROR)
            # An OBJ's `o` objects and `g` groups are its pieces; `usemtl` inside one stays in that piece.
            kw = {"split_objects": True, "split_groups": True, "group_material": False} if file_type == "obj" \
                else {}
            loaded = trimesh.load(str(path), file_type=file_type, force="scene", process=False, resolver=resolver,
                                  **kw)
    except Exception as e:  # noqa: BLE001 - trimesh raises many types for malformed files
        if resolver.refused:
            raise SceneError(f"{path}: names {resolver.refused[0]}") from None
        msg = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise SceneError(f"{path}: cannot read {file_type.upper()} file ({msg[:200]})") from None
    if resolver.refused:
        raise SceneError(f"{path}: names {resolver.refused[0]}")

    parts: list[Part] = []
    for node in loaded.graph.nodes_geometry:
        transform, geom_name = loaded.graph[node]
        geom = loaded.geometry.get(geom_name)
        if geom is None:
            continue
        if not isinstance(geom, trimesh.Trimesh):
            if len(getattr(geom, "vertices", [])) and file_type == "ply":
                raise SceneError(f"{path}: node '{node}' is a point cloud with no faces")
            continue
        v = np.asarray(geom.vertices, dtype=np.float64)
        f = np.asarray(geom.faces, dtype=np.int64).reshape(-1, 3)
        uv = None
        vis = geom.visual
        if getattr(vis, "kind", None) == "texture" and getattr(vis, "uv", None) is not None \
                and len(vis.uv) == len(v):
            uv = np.asarray(vis.uv, dtype=np.float32)
        # Normals only when the file had them (trimesh would otherwise invent smooth ones across hard edges).
        normals = geom._cache.cache.get("vertex_normals")
        normals = None if normals is None or len(normals) != len(v) else np.asarray(normals, dtype=np.float64)
        # Apply the node transform (positions affine, normals by the inverse transpose).
        v = v @ transform[:3, :3].T + transform[:3, 3]
        if normals is not None:
            nm = np.linalg.inv(transform[:3, :3]).T
            normals = normals @ nm.T
        parts.append(Part(str(node), v, f, normals, uv))
    if not parts:
        if loaded.geometry:
            raise SceneError(f"{path}: the file holds no triangle meshes (only points or lines)")
        raise SceneError(f"{path}: empty scene (no meshes)")
    return parts


