"""Exports of a painted room: GLB (one material and one embedded texture per instance), OBJ + MTL + PNGs, and
preview renders from novel viewpoints inside the room.

UVs: RoomPainter keeps OpenGL's v (0 at the bottom of the texture) and stores textures with row 0 at the
top. OBJ's vt uses the same v; glTF's v runs downward, and trimesh's glTF writer flips v for us (and its
reader flips it back), so the same arrays serve both files.
"""
from __future__ import annotations

import io
import json
from pathlib import Path

import numpy as np
import torch

from .cameras import Camera
from .config import Config
from .errors import DamagedFileError
from .files import atomic_write, read_png, slug, text_safe
from .imaging import contact_sheet, save_png, to_uint8
from .render.texturing import TextureSet, render
from .scene.model import Scene


def texture_images(scene: Scene, tex: TextureSet) -> list[np.ndarray | None]:
    return [to_uint8(tex.view(k).cpu().numpy()) if tex.sizes[k] else None for k in range(len(scene))]


def _shading_arrays(inst) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(vertices, faces, normals, uv) to export: the instance's own shading normals, or, where it has none,
    each face with its own three vertices and its face normal (as the rasterizers shade it), so that no
    viewer averages a box's normals across its edges."""
    if inst.normals is not None:
        return inst.vertices, inst.faces, inst.normals, inst.uv
    f = inst.faces
    return (inst.vertices[f].reshape(-1, 3), np.arange(3 * len(f), dtype=np.int64).reshape(-1, 3),
            np.repeat(inst.face_normals, 3, axis=0), inst.uv[f].reshape(-1, 2))


# glTF bufferView targets: vertex attributes and indices (images have none).
_ARRAY_BUFFER, _ELEMENT_ARRAY_BUFFER = 34962, 34963


def _set_buffer_targets(tree: dict) -> None:
    """Give every bufferView that holds vertex attributes or indices its `target` (the validator's hint)."""
    views = tree.get("bufferViews", [])
    accessors = tree.get("accessors", [])
    for mesh in tree.get("meshes", []):
        for prim in mesh.get("primitives", []):
            uses = [(a, _ARRAY_BUFFER) for a in prim.get("attributes", {}).values()]
            if "indices" in prim:
                uses.append((prim["indices"], _ELEMENT_ARRAY_BUFFER))
            for acc, target in uses:
                bv = accessors[acc].get("bufferView")
                if bv is not None:
                    views[bv]["target"] = target


def export_glb(path: Path, scene: Scene, tex: TextureSet) -> None:
    """textured.glb: one node, mesh, material and embedded PNG texture per instance, with NORMAL. The node
    keeps the instance's original name (glTF names are JSON strings, so any text is safe there)."""
    import trimesh
    from PIL import Image

    out = trimesh.Scene()
    for k, (inst, img) in enumerate(zip(scene.instances, texture_images(scene, tex))):
        if img is None:
            continue
        mat = trimesh.visual.material.PBRMaterial(name=f"{slug(inst.name)}_material",
                                                  baseColorTexture=Image.fromarray(img), metallicFactor=0.0,
                                                  roughnessFactor=1.0)
        v, f, n, uv = _shading_arrays(inst)
        vis = trimesh.visual.TextureVisuals(uv=uv.astype(np.float64), material=mat)
        mesh = trimesh.Trimesh(v, f, vertex_normals=n, visual=vis, process=False)
        out.add_geometry(mesh, node_name=inst.name, geom_name=f"{k:03d}_{slug(inst.name)}")
    data = out.export(file_type="glb", include_normals=True, tree_postprocessor=_set_buffer_targets)
    atomic_write(path, data)


def export_obj(path: Path, scene: Scene, tex: TextureSet) -> None:
    """textured.obj + textured.mtl; textures go to textures/ beside them (written by the pipeline)."""

    obj, mtl = io.StringIO(), io.StringIO()
    obj.write(f"# RoomPainter export: {len(scene)} instances\nmtllib {path.with_suffix('.mtl').name}\n")
    off = 1
    for k, inst in enumerate(scene.instances):
        if not tex.sizes[k]:
            continue
        name = f"{k:03d}_{slug(inst.name)}"
        mtl.write(f"newmtl {name}\nKa 1 1 1\nKd 1 1 1\nKs 0 0 0\nd 1\nillum 1\nmap_Kd textures/{name}.png\n\n")
        # The name goes on one line of its own: control characters and line breaks could start directives.
        obj.write(f"o {text_safe(inst.name)}\nusemtl {name}\n")
        np.savetxt(obj, inst.vertices, fmt="v %.6f %.6f %.6f")
        np.savetxt(obj, inst.uv, fmt="vt %.6f %.6f")
        f = inst.faces.astype(np.int64) + off
        np.savetxt(obj, np.repeat(f, 2, axis=1), fmt="f %d/%d %d/%d %d/%d")
        off += len(inst.vertices)
    atomic_write(path, obj.getvalue())
    atomic_write(path.with_suffix(".mtl"), mtl.getvalue())


def preview_cameras(scene: Scene, cfg: Config, res: int, n: int = 10, seed: int = 1234) -> list[Camera]:
    """Novel viewpoints inside the room (none of the rigs' placements): positions spread over the inner part
    of the floor plan at eye height, each looking across the room with a slight downward tilt."""
    rng = np.random.default_rng(seed)
    b = scene.room_bounds
    lo, hi = b[0], b[1]
    mid = (lo + hi) / 2
    ext = hi - lo
    cams = []
    for i in range(n):
        p = mid + (rng.uniform(-0.3, 0.3, 3) * ext)
        p[1] = lo[1] + ext[1] * rng.uniform(0.45, 0.65)
        yaw = 2 * np.pi * (i + rng.uniform(0, 0.5)) / n
        look = np.array([np.sin(yaw), -0.25, np.cos(yaw)])
        cams.append(Camera(p, p + look, np.radians(70), res, res, near=cfg.rigs.near, far=cfg.rigs.far))
    return cams


def camera_dict(c: Camera) -> dict:
    """A camera as JSON: eye, target and up (metres, world Y up), vertical FOV in degrees, size in pixels."""
    return {"eye": [float(x) for x in c.eye], "target": [float(x) for x in c.target], "up": [float(x) for x in c.up],
            "fov_deg": float(np.degrees(c.fov_y)), "width": int(c.width), "height": int(c.height),
            "near": float(c.near), "far": float(c.far)}


def render_previews(scene: Scene, tex: TextureSet, painted: torch.Tensor, cfg: Config, rast):
    """The novel views (`preview_cameras`) of a painting.

    Returns:
        gb: their G-buffers; images: (N, H, W, 3) renders, black background; unpainted: the share of their
        foreground pixels that show unpainted texels (painted coverage below one half): novel_view_unpainted.
    """
    cams = preview_cameras(scene, cfg, cfg.render.preview_res, cfg.render.previews)
    gb = rast.gbuffers(cams)
    out = render(tex.with_coverage(painted), gb, background=(0.0, 0.0, 0.0, 0.0))
    mask = gb.mask.to(out.device)
    unpainted = float((out[..., 3][mask] < 0.5).float().mean()) if mask.any() else 0.0
    return gb, out[..., :3], unpainted


def export_all(root: Path, scene: Scene, tex: TextureSet, painted: torch.Tensor, cfg: Config, rast,
               title_note: str = "") -> dict:
    """Write textured.glb, textured.obj/.mtl and previews/; returns the preview metrics. `title_note` ends the
    contact sheet's title (what model made it, where it has no real weights)."""
    export_glb(root / "textured.glb", scene, tex)
    export_obj(root / "textured.obj", scene, tex)
    _, imgs, unpainted = render_previews(scene, tex, painted, cfg, rast)
    arr = imgs.cpu().numpy()
    # The preview cameras, for viewers that show the same views (roompainter serve).
    cams = preview_cameras(scene, cfg, cfg.render.preview_res, cfg.render.previews)
    atomic_write(root / "previews" / "cameras.json", json.dumps([camera_dict(c) for c in cams], indent=1))
    for i, im in enumerate(arr):
        save_png(root / "previews" / f"preview{i:02d}.png", im)
    rows = [list(arr[i:i + 5]) for i in range(0, len(arr), 5)]
    labels = [[f"novel view {i + j}" for j in range(len(r))] for i, r in zip(range(0, len(arr), 5), rows)]
    save_png(root / "previews" / "contact.png",
             contact_sheet(rows, [""] * len(rows), [], title=f"{cfg.prompt}: {len(arr)} novel views{title_note}",
                           cell=256, cell_labels=labels))
    return {"novel_view_unpainted": unpainted, "previews": len(arr)}


def load_textures(folder: Path, scene: Scene) -> TextureSet:
    """Read a run's textures/ back into a TextureSet for `scene` (unwrapped with the run's config).

    Raises:
        DamagedFileError: naming the folder or PNG that is missing, truncated or of the wrong size.
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise DamagedFileError(f"{folder}: missing (the run's final textures)")
    sizes = [int(i.texture_size or 0) for i in scene.instances]
    tex = TextureSet.zeros(sizes, 3)
    for k, inst in enumerate(scene.instances):
        if not sizes[k]:
            continue
        p = folder / f"{k:03d}_{slug(inst.name)}.png"
        img = read_png(p)
        if img.shape[:2] != (sizes[k], sizes[k]):
            raise DamagedFileError(f"{p}: {img.shape[1]}x{img.shape[0]} texels, but the run's atlas is "
                                   f"{sizes[k]}x{sizes[k]}")
        tex.view(k)[:] = torch.from_numpy(img.astype(np.float32) / 255.0)
    return tex
