"""Exports of a painted room: GLB (one material and one embedded texture per instance), OBJ + MTL + PNGs, and
preview renders from novel viewpoints inside the room.

UVs: RoomPainter keeps OpenGL's v (0 at the bottom of the texture) and stores textures with row 0 at the
top. OBJ's vt uses the same v; glTF's v runs downward, and trimesh's glTF writer flips v for us (and its
reader flips it back), so the same arrays serve both files.
"""
from __future__ import annotations

import io
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
import trimesh
from PIL import Image

from . import runs
from .cameras import Camera
from .config import Config
from .export_gltf import export_like_source
from .files import atomic_write, slug, text_safe, texture_name
from .imaging import contact_sheet, save_png, to_uint8
from .render.texturing import TextureSet, render
from .scene.gltf import ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER
from .scene.model import Scene


@dataclass
class Material:
    """What the GLB's material of one instance holds: the base colour image (T, T, 3) uint8 and, where the PBR
    step ran, the metallic-roughness image (T, T, 3) uint8 in glTF's packing (roughness in G, metallic in B,
    R unused at 255)."""

    base: np.ndarray
    metallic_roughness: np.ndarray | None = None


def materials(scene: Scene, tex: TextureSet, pbr: TextureSet | None = None, base_color: str = "albedo"
              ) -> list[Material | None]:
    """Per instance (None without an atlas): the painted texture as the base colour, or with `pbr` (5 channels)
    the albedo where `base_color` is "albedo", and the packed metallic-roughness image."""
    out: list[Material | None] = []
    for k in range(len(scene)):
        if not tex.sizes[k]:
            out.append(None)
            continue
        if pbr is None:
            out.append(Material(to_uint8(tex.view(k).cpu().numpy())))
            continue
        m = to_uint8(pbr.view(k).cpu().numpy())
        base = m[..., :3] if base_color == "albedo" else to_uint8(tex.view(k).cpu().numpy())
        mr = np.stack([np.full_like(m[..., 3], 255), m[..., 3], m[..., 4]], -1)
        out.append(Material(np.ascontiguousarray(base), mr))
    return out


def _shading_arrays(inst) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(vertices, faces, normals, uv) to export: the instance's own shading normals, or, where it has none,
    each face with its own three vertices and its face normal (as the rasterizers shade it), so that no
    viewer averages a box's normals across its edges."""
    if inst.normals is not None:
        return inst.vertices, inst.faces, inst.normals, inst.uv
    f = inst.faces
    return (inst.vertices[f].reshape(-1, 3), np.arange(3 * len(f), dtype=np.int64).reshape(-1, 3),
            np.repeat(inst.face_normals, 3, axis=0), inst.uv[f].reshape(-1, 2))


def _set_buffer_targets(tree: dict) -> None:
    """Give every bufferView that holds vertex attributes or indices its `target` (the validator's hint)."""
    views = tree.get("bufferViews", [])
    accessors = tree.get("accessors", [])
    for mesh in tree.get("meshes", []):
        for prim in mesh.get("primitives", []):
            uses = [(a, ARRAY_BUFFER) for a in prim.get("attributes", {}).values()]
            if "indices" in prim:
                uses.append((prim["indices"], ELEMENT_ARRAY_BUFFER))
            for acc, target in uses:
                bv = accessors[acc].get("bufferView")
                if bv is not None:
                    views[bv]["target"] = target


def export_glb(path: Path, scene: Scene, tex: TextureSet, pbr: TextureSet | None = None,
               base_color: str = "albedo") -> None:
    """The run's GLB (runs.GLB): for a glTF input, the user's own file with the painted textures (export_gltf);
    for other inputs, one node, mesh, material and embedded PNG texture per instance, with NORMAL, the node keeping the
    instance's name (glTF names are JSON strings, so any text is safe there). With `pbr` (the PBR step's maps)
    each material is pbrMetallicRoughness with a metallicRoughnessTexture and factors 1 (`materials`); without,
    a matte dielectric (metallic 0, roughness 1) as before."""
    mats = materials(scene, tex, pbr, base_color)
    if export_like_source(path, scene, mats):
        return

    out = trimesh.Scene()
    for k, (inst, m) in enumerate(zip(scene.instances, mats)):
        if m is None:
            continue
        mr = {} if m.metallic_roughness is None else {
            "metallicRoughnessTexture": Image.fromarray(m.metallic_roughness), "metallicFactor": 1.0}
        mat = trimesh.visual.material.PBRMaterial(name=f"{slug(inst.name)}_material",
                                                  baseColorTexture=Image.fromarray(m.base),
                                                  **{"metallicFactor": 0.0, "roughnessFactor": 1.0, **mr})
        v, f, n, uv = _shading_arrays(inst)
        vis = trimesh.visual.TextureVisuals(uv=uv.astype(np.float64), material=mat)
        mesh = trimesh.Trimesh(v, f, vertex_normals=n, visual=vis, process=False)
        out.add_geometry(mesh, node_name=inst.name, geom_name=texture_name(k, inst.name))
    data = out.export(file_type="glb", include_normals=True, tree_postprocessor=_set_buffer_targets)
    atomic_write(path, data)


def to_source_frame(v: np.ndarray, scene: Scene) -> np.ndarray:
    """(V, 3) RoomPainter's coordinates (Y up, metres) back in the input file's frame and units: Z up again
    where it was read as Z up, and divided by scene.scale (a `--scale 0.01` file comes back in centimetres)."""
    if scene.up == "z":
        v = np.stack([v[:, 0], -v[:, 2], v[:, 1]], 1)
    return v / scene.scale if scene.scale != 1.0 else v


def export_obj(path: Path, scene: Scene, tex: TextureSet, pbr: TextureSet | None = None) -> None:
    """The run's OBJ and MTL (runs.OBJ, runs.MTL), in the input's own frame and units (to_source_frame); textures go to
    textures/ beside them (written by the pipeline). With `pbr` each material also gets the PBR extension's
    Pr/Pm (the instance's mean roughness and metallic) and map_Pr/map_Pm (textures/roughness/, metallic/);
    map_Kd stays the painted texture."""
    obj, mtl = io.StringIO(), io.StringIO()
    obj.write(f"# RoomPainter export: {len(scene)} instances\nmtllib {path.with_suffix('.mtl').name}\n")
    off = 1
    for k, inst in enumerate(scene.instances):
        if not tex.sizes[k]:
            continue
        name = texture_name(k, inst.name)
        png = {folder: runs.instance_file(k, inst.name, folder, ".png") for folder in (runs.TEXTURES, *runs.PBR_MAPS)}
        mtl.write(f"newmtl {name}\nKa 1 1 1\nKd 1 1 1\nKs 0 0 0\nd 1\nillum 1\nmap_Kd {png[runs.TEXTURES]}\n")
        if pbr is not None:
            rm = pbr.view(k)[..., 3:5].reshape(-1, 2).mean(0).tolist()
            mtl.write(f"Pr {rm[0]:.4f}\nPm {rm[1]:.4f}\nmap_Pr {png[runs.ROUGHNESS]}\nmap_Pm {png[runs.METALLIC]}\n")
        mtl.write("\n")
        # The name goes on one line of its own: control characters and line breaks could start directives.
        obj.write(f"o {text_safe(inst.name)}\nusemtl {name}\n")
        np.savetxt(obj, to_source_frame(inst.vertices, scene), fmt="v %.6f %.6f %.6f")
        np.savetxt(obj, inst.uv, fmt="vt %.6f %.6f")
        f = inst.faces.astype(np.int64) + off
        np.savetxt(obj, np.repeat(f, 2, axis=1), fmt="f %d/%d %d/%d %d/%d")
        off += len(inst.vertices)
    atomic_write(path, obj.getvalue())
    atomic_write(path.with_suffix(".mtl"), mtl.getvalue())


def export_front3d(path: Path, scene: Scene) -> bool:
    """The 3D-FRONT record (runs.FRONT3D) beside the exports of a 3D-FRONT room: per painted part, its uid (and
    jid, placement pos/rot/scale in the house frame, where it is a furniture model), the instance it became and that
    instance's texture, so the house can be rebuilt with the painted models. False (nothing written) for
    other inputs."""
    models = [{**r, "instance": inst.name, "texture": runs.instance_file(k, inst.name, runs.TEXTURES, ".png")}
              for k, inst in enumerate(scene.instances) for r in inst.records or []]
    if not models:
        return False
    atomic_write(path, json.dumps({"house": scene.source, "room": scene.room, **(scene.room_record or {}),
                                   "models": models}, indent=1))
    return True


# Candidate viewpoints drawn per preview kept (preview_cameras), the size they are judged at, and the share of a
# candidate's pixels an instance must cover to count as seen in it.
PREVIEW_CANDIDATES = 6
PREVIEW_JUDGE_RES = 64
PREVIEW_SEEN_SHARE = 0.004


def _candidates(scene: Scene, cfg: Config, res: int, n: int, seed: int) -> list[Camera]:
    """Viewpoints inside the room (none of the rigs' placements): positions spread over the inner part of the
    floor plan at eye height, each looking across the room with a slight downward tilt."""
    rng = np.random.default_rng(seed)
    lo, hi = scene.room_bounds
    mid, ext = (lo + hi) / 2, hi - lo
    cams = []
    for i in range(n):
        p = mid + (rng.uniform(-0.3, 0.3, 3) * ext)
        p[1] = lo[1] + ext[1] * rng.uniform(0.45, 0.65)
        yaw = 2 * np.pi * (i + rng.uniform(0, 0.5)) / n
        look = np.array([np.sin(yaw), -0.25, np.cos(yaw)])
        cams.append(Camera(p, p + look, np.radians(70), res, res, near=cfg.rigs.near, far=cfg.rigs.far))
    return cams


def export_vertex_maps(path: Path, scene: Scene) -> bool:
    """The vertex maps (runs.VERTEX_MAP): per instance that xatlas unwrapped (key: its texture name,
    `003_double_bed`), the (V',) int64 index of the loaded vertex each exported vertex is a copy of (the OBJ's
    vertices, in order, map back to the input's through it; a room frame's index runs over its parts in the order
    of scene-info). False (nothing written) where every atlas is the meshes' own UVs."""
    maps = {texture_name(k, i.name): i.vertex_map for k, i in enumerate(scene.instances) if i.vertex_map is not None}
    if not maps:
        return False
    buf = io.BytesIO()
    np.savez_compressed(buf, **maps)
    atomic_write(path, buf.getvalue())
    return True


def preview_cameras(scene: Scene, cfg: Config, res: int, n: int, rast, seed: int = 1234
                    ) -> tuple[list[Camera], list[int]]:
    """`n` novel viewpoints that show the room, and how many instances each sees.

    PREVIEW_CANDIDATES x n candidates (`_candidates`) are rendered at PREVIEW_JUDGE_RES px (instance ids);
    an instance counts as seen where it covers PREVIEW_SEEN_SHARE of a candidate's pixels. Chosen greedily:
    first the candidates that add the most instances not yet seen (so that together they see every instance any
    candidate sees), then the ones that see the most; each must see at least `render.preview_min_share` of the
    instances where any candidate does. Ordered by instances seen, most first: preview 0 shows the most.
    """
    cands = _candidates(scene, cfg, res, PREVIEW_CANDIDATES * n, seed)
    small = [Camera(c.eye, c.target, c.fov_y, PREVIEW_JUDGE_RES, PREVIEW_JUDGE_RES, c.up, c.near, c.far)
             for c in cands]
    ids = rast.gbuffers(small).instance.cpu().numpy().reshape(len(small), -1)
    k = len(scene)
    counts = np.stack([np.bincount(np.clip(v, -1, k - 1) + 1, minlength=k + 1)[1:] for v in ids])
    seen = counts >= PREVIEW_SEEN_SHARE * ids.shape[1]
    need = int(np.ceil(cfg.render.preview_min_share * min(k, int(seen.sum(1).max(initial=0)))))
    ok = [i for i in range(len(cands)) if seen[i].sum() >= need] or list(range(len(cands)))
    chosen: list[int] = []
    covered = np.zeros(k, bool)
    while len(chosen) < min(n, len(ok)):
        best = max((i for i in ok if i not in chosen),
                   key=lambda i: (int((seen[i] & ~covered).sum()), int(seen[i].sum()), -i))
        chosen.append(best)
        covered |= seen[best]
    chosen.sort(key=lambda i: (-int(seen[i].sum()), i))
    return [cands[i] for i in chosen], [int(seen[i].sum()) for i in chosen]


def camera_dict(c: Camera) -> dict:
    """A camera as JSON: eye, target and up (metres, world Y up), vertical FOV in degrees, size in pixels."""
    return {"eye": [float(x) for x in c.eye], "target": [float(x) for x in c.target], "up": [float(x) for x in c.up],
            "fov_deg": float(np.degrees(c.fov_y)), "width": int(c.width), "height": int(c.height),
            "near": float(c.near), "far": float(c.far)}


def render_previews(scene: Scene, tex: TextureSet, painted: torch.Tensor, cfg: Config, rast, cams=None):
    """The novel views (`preview_cameras`, unless `cams` are given) of a painting.

    Returns:
        gb: their G-buffers; images: (N, H, W, 3) renders, black background; unpainted: the share of their
        foreground pixels that show unpainted texels (painted coverage below one half): novel_view_unpainted.
    """
    if cams is None:
        cams, _ = preview_cameras(scene, cfg, cfg.render.preview_res, cfg.render.previews, rast=rast)
    gb = rast.gbuffers(cams)
    out = render(tex.with_coverage(painted), gb, background=(0.0, 0.0, 0.0, 0.0))
    mask = gb.mask.to(out.device)
    unpainted = float((out[..., 3][mask] < 0.5).float().mean()) if mask.any() else 0.0
    return gb, out[..., :3], unpainted


def export_all(root: Path, scene: Scene, tex: TextureSet, painted: torch.Tensor, cfg: Config, rast,
               title_note: str = "", pbr: TextureSet | None = None) -> dict:
    """Write the GLB, the OBJ and MTL (and the 3D-FRONT record for a 3D-FRONT room) and previews/; returns the
    preview metrics. `title_note` ends the contact sheet's title (what model made it, where it has no real
    weights); `pbr`: the PBR step's maps (5 channels), for the materials."""
    export_glb(root / runs.GLB, scene, tex, pbr, cfg.export.base_color)
    export_obj(root / runs.OBJ, scene, tex, pbr)
    export_front3d(root / runs.FRONT3D, scene)
    export_vertex_maps(root / runs.VERTEX_MAP, scene)
    cams, seen = preview_cameras(scene, cfg, cfg.render.preview_res, cfg.render.previews, rast=rast)
    _, imgs, unpainted = render_previews(scene, tex, painted, cfg, rast, cams)
    arr = imgs.cpu().numpy()
    # The preview cameras, for viewers that show the same views (roompainter serve), with what each sees.
    atomic_write(root / runs.CAMERAS,
                 json.dumps([{**camera_dict(c), "instances_seen": n} for c, n in zip(cams, seen)], indent=1))
    for i, im in enumerate(arr):
        save_png(root / runs.preview_file(i), im)
    rows = [list(arr[i:i + 5]) for i in range(0, len(arr), 5)]
    labels = [[f"novel view {i + j} ({seen[i + j]} instances)" for j in range(len(r))]
              for i, r in zip(range(0, len(arr), 5), rows)]
    save_png(root / runs.PREVIEWS / runs.CONTACT,
             contact_sheet(rows, [""] * len(rows), [], title=f"{cfg.prompt}: {len(arr)} novel views{title_note}",
                           cell=256, cell_labels=labels))
    return {"novel_view_unpainted": unpainted, "previews": len(arr), "preview_instances_seen": seen}
