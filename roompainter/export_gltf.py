"""The user's own glTF back, painted: the run's GLB written from the input file's tree, not rebuilt.

    export_like_source(Path("runs/x") / runs.GLB, scene, export.materials(scene, textures))  # False: no glTF

Everything of the input is kept: node names, hierarchy and transforms (meshes stay in their local
coordinates), cameras, lights, extras, and every material property but the base colour (normal, occlusion
and emissive textures, roughness and metallic factors, alpha mode). Per painted instance, each of its
primitives gets a copy of its material whose base colour texture is the instance's painted texture (one texture
per instance: a multi-material mesh keeps its primitives, which share the instance's atlas).

Where the atlas is the mesh's own UVs (atlas.uvs), vertices and indices stay the input's, and the base colour
reads TEXCOORD_0 (or a shifted copy, where the UVs lay in another unit tile). Where xatlas unwrapped the mesh,
the primitive's vertices are rewritten through the instance's `vertex_map` (every attribute of vertex i is the
input's vertex vertex_map[i]) with a new TEXCOORD set for the atlas; its other texture coordinates still serve
its other maps. External buffers and images are embedded, so the GLB stands alone.

The GLB is written from the bytes the loader read and checked (`Scene.gltf`), never from a second read of the
source, and holds only what its scene uses: the bufferViews its accessors and kept images read (bytes outside
them are dropped), and the images and textures its materials use. An unused image or buffer, which may name
any file beside the scene, never travels into the output.
"""
from __future__ import annotations

import copy
import io
import json
import struct
from pathlib import Path

import numpy as np
from PIL import Image

from .files import atomic_write, slug
from .scene.gltf import (ARRAY_BUFFER, COMPONENT_TYPES, ELEMENT_ARRAY_BUFFER, TYPES, GltfFile, accessor, flip_v,
                         texture_infos, used_images)
from .scene.model import Scene
# Linear filtering with mipmaps, clamped at the edges (an atlas must not wrap into its opposite border).
_SAMPLER = {"magFilter": 9729, "minFilter": 9987, "wrapS": 33071, "wrapT": 33071}


def has_gltf_source(scene: Scene) -> bool:
    """Whether the scene came from a glTF file (read and checked: Scene.gltf) whose every textured instance
    knows its primitives."""
    return isinstance(scene.gltf, GltfFile) and all(i.sources is not None for i in scene.instances)


class _Writer:
    """The output tree and its one binary buffer, grown as views, accessors, images and materials are added."""

    def __init__(self, g: GltfFile):
        self.tree = t = copy.deepcopy(g.tree)
        self.blob = bytearray()
        # Textures the materials use, and the images those read: the others are dropped, the rest renumbered.
        tex = sorted({info["index"] for m in t.get("materials", []) for _, info in texture_infos(m)})
        tex_new = {old: new for new, old in enumerate(tex)}
        for m in t.get("materials", []):
            for _, info in texture_infos(m):
                info["index"] = tex_new[info["index"]]
        t["textures"] = [t["textures"][i] for i in tex]         # (emptied keys go at the end: glTF has no [])
        imgs = used_images(g.tree)
        img_new = {old: new for new, old in enumerate(imgs)}
        for tx in t["textures"]:
            if "source" in tx:
                tx["source"] = img_new[tx["source"]]
            for ext in (tx.get("extensions") or {}).values():
                if isinstance(ext, dict) and "source" in ext:
                    ext["source"] = img_new[ext["source"]]
        t["images"] = [t.get("images", [])[i] for i in imgs]
        # bufferViews that accessors and kept images read, copied alone (the bytes between them stay behind).
        refs = [(a, "bufferView") for a in t.get("accessors", [])]
        refs += [(a["sparse"][k], "bufferView") for a in t.get("accessors", []) if a.get("sparse")
                 for k in ("indices", "values")]
        refs += [(im, "bufferView") for im in t["images"]]
        views = sorted({d[k] for d, k in refs if k in d})
        view_new = {old: new for new, old in enumerate(views)}
        for d, k in refs:
            if k in d:
                d[k] = view_new[d[k]]
        out = []
        for i in views:
            bv = dict(t["bufferViews"][i])
            start = bv.get("byteOffset", 0)
            self.blob += b"\0" * ((start - len(self.blob)) % 4)    # keeps each accessor's alignment
            buf = g.buffers[bv.get("buffer", 0)]
            bv["byteOffset"], bv["buffer"] = len(self.blob), 0
            self.blob += buf[start:start + bv["byteLength"]]
            out.append(bv)
        t["bufferViews"] = out
        for new, old in enumerate(imgs):
            im = t["images"][new]
            if im.pop("uri", None) is not None:
                data, mime = g.images[old]
                im["mimeType"], im["bufferView"] = mime, self.view(data)

    def _align(self) -> None:
        self.blob += b"\0" * (-len(self.blob) % 4)

    def _append(self, key: str, item: dict) -> int:
        self.tree.setdefault(key, []).append(item)
        return len(self.tree[key]) - 1

    def view(self, data: bytes, target: int | None = None) -> int:
        self._align()
        bv = {"buffer": 0, "byteOffset": len(self.blob), "byteLength": len(data)}
        if target:
            bv["target"] = target
        self.blob += data
        return self._append("bufferViews", bv)

    def accessor(self, arr: np.ndarray, target: int, normalized: bool = False, bounds: bool = False) -> int:
        arr = np.ascontiguousarray(arr)
        comps = 1 if arr.ndim == 1 else arr.shape[1]
        acc = {"bufferView": self.view(arr.tobytes(), target), "componentType": COMPONENT_TYPES[arr.dtype],
               "count": int(len(arr)), "type": TYPES[comps]}
        if normalized:
            acc["normalized"] = True
        if bounds:
            a = arr.reshape(len(arr), -1)
            acc["min"], acc["max"] = [float(x) for x in a.min(0)], [float(x) for x in a.max(0)]
        return self._append("accessors", acc)

    def texture(self, png: bytes) -> int:
        img = self._append("images", {"bufferView": self.view(png), "mimeType": "image/png"})
        return self._append("textures", {"source": img, "sampler": self._append("samplers", dict(_SAMPLER))})

    def glb(self) -> bytes:
        self._align()
        for key in ("textures", "images", "bufferViews", "samplers", "accessors"):
            if key in self.tree and not self.tree[key]:
                del self.tree[key]
        self.tree["buffers"] = [{"byteLength": len(self.blob)}]
        self.tree.setdefault("asset", {"version": "2.0"})["generator"] = "RoomPainter"
        js = json.dumps(self.tree, separators=(",", ":")).encode()
        js += b" " * (-len(js) % 4)
        body = struct.pack("<I4s", len(js), b"JSON") + js + struct.pack("<I4s", len(self.blob), b"BIN\0")
        return struct.pack("<4sII", b"glTF", 2, 12 + len(body) + len(self.blob)) + body + bytes(self.blob)


def _png(img: np.ndarray) -> bytes:
    buf = io.BytesIO()
    Image.fromarray(img).save(buf, format="PNG")
    return buf.getvalue()


def export_like_source(path: Path, scene: Scene, mats: list) -> bool:
    """Write `path` (GLB) as the scene's source file with the painted materials (export.materials: per instance
    its base colour image and, where the PBR step ran, its metallic-roughness image; see the module docstring).
    Returns False, writing nothing, where the scene did not come from a glTF file (has_gltf_source)."""
    if not has_gltf_source(scene):
        return False
    g = scene.gltf
    w = _Writer(g)
    meshes = w.tree.get("meshes", [])
    nodes = w.tree["nodes"]
    owner: dict[int, int] = {}          # mesh index -> the node whose copy it is
    materials: dict[tuple, int] = {}
    for k, (inst, m) in enumerate(zip(scene.instances, mats)):
        if m is None or not inst.sources:
            continue
        tex_index = w.texture(_png(m.base))
        mr_index = None if m.metallic_roughness is None else w.texture(_png(m.metallic_roughness))
        for r in inst.sources:
            mi = nodes[r.node]["mesh"]
            if owner.setdefault(mi, r.node) != r.node:        # a mesh two nodes share: each gets its own
                mi = len(meshes)
                meshes.append(copy.deepcopy(g.tree["meshes"][r.mesh]))
                nodes[r.node]["mesh"] = mi
                owner[mi] = r.node
            prim = meshes[mi]["primitives"][r.primitive]
            uv = inst.uv[r.vertex_start:r.vertex_start + r.vertex_count] if inst.vertex_map is None else None
            if uv is not None:                  # the mesh's own UVs: its vertices and indices stay
                gl_uv = flip_v(uv).astype(np.float32)
                own = prim["attributes"].get("TEXCOORD_0")
                same = own is not None and np.allclose(accessor(g, own)[:, :2], gl_uv, atol=1e-6)
                uv_set = 0 if same else _add_uv(w, prim, gl_uv)
            else:
                uv_set = _rewrite(w, g, prim, inst, r)
            key = (k, prim.get("material"), uv_set)
            if key not in materials:
                materials[key] = _material(w, g, prim.get("material"), k, inst.name, tex_index, uv_set, mr_index)
            prim["material"] = materials[key]
    atomic_write(path, w.glb())
    return True


def _add_uv(w: _Writer, prim: dict, gl_uv: np.ndarray) -> int:
    n = next(i for i in range(8) if f"TEXCOORD_{i}" not in prim["attributes"])
    prim["attributes"][f"TEXCOORD_{n}"] = w.accessor(gl_uv.astype(np.float32), ARRAY_BUFFER)
    return n


def _rewrite(w: _Writer, g: GltfFile, prim: dict, inst, r) -> int:
    """The primitive's vertices through the instance's vertex_map and its faces as the instance keeps them,
    with the atlas as a new TEXCOORD set; returns that set's number."""
    faces = inst.faces[r.face_start:r.face_start + len(r.faces)]
    new, local = np.unique(faces.reshape(-1), return_inverse=True)
    orig = inst.vertex_map[new] - r.vertex_start          # the primitive's own vertex of each new vertex
    if len(orig) and (orig.min() < 0 or orig.max() >= r.vertex_count):
        raise ValueError(f"instance {inst.name}: its vertex map leaves primitive {r.primitive} of mesh {r.mesh}")

    def gathered(acc_index: int, bounds: bool) -> int:
        normalized = bool(g.tree["accessors"][acc_index].get("normalized"))
        return w.accessor(accessor(g, acc_index, as_float=False)[orig], ARRAY_BUFFER, normalized, bounds)

    attrs = prim["attributes"]
    for name in list(attrs):
        attrs[name] = gathered(attrs[name], name == "POSITION")
    for target in prim.get("targets", []):
        for name in list(target):
            target[name] = gathered(target[name], name == "POSITION")
    tri = local.reshape(-1, 3).astype(np.uint32)
    if r.flipped:                               # the instance's winding was reversed for a mirroring node
        tri = tri[:, [0, 2, 1]]
    prim["indices"] = w.accessor(tri.reshape(-1), ELEMENT_ARRAY_BUFFER)
    prim["mode"] = 4
    prim.pop("extensions", None)
    uv = inst.uv[new]
    return _add_uv(w, prim, flip_v(uv))


def _material(w: _Writer, g: GltfFile, index: int | None, k: int, name: str, tex_index: int, uv_set: int,
              mr_index: int | None = None) -> int:
    """A copy of material `index` (a plain one where the primitive had none) whose base colour is instance k's
    painted texture (or its albedo) and, with `mr_index`, whose metallic-roughness is the PBR step's (factors
    1); everything else of it is kept. Its extras name the instance (`roompainter_instance`: k), which is how
    `roompainter serve` tells the instances apart in a file whose node names are the user's."""
    orig = w.tree["materials"][index] if index is not None else {}     # its textures renumbered by _Writer
    mat = copy.deepcopy(orig)
    mat["name"] = f"{orig.get('name') or slug(name)}_painted"
    extras = mat.get("extras") if isinstance(mat.get("extras"), dict) else {}
    mat["extras"] = {**extras, "roompainter_instance": k, "roompainter_name": name}
    pbr = mat.setdefault("pbrMetallicRoughness", {} if orig else {"metallicFactor": 0.0, "roughnessFactor": 1.0})
    pbr["baseColorTexture"] = {"index": tex_index, "texCoord": uv_set}
    if "baseColorFactor" in pbr:     # the painting is the colour: keep only the alpha
        pbr["baseColorFactor"] = [1.0, 1.0, 1.0, float(pbr["baseColorFactor"][3])]
    if mr_index is not None:         # the estimate is the material: its factors would scale it
        pbr.update(metallicRoughnessTexture={"index": mr_index, "texCoord": uv_set}, metallicFactor=1.0,
                   roughnessFactor=1.0)
    mat.get("extensions", {}).pop("KHR_materials_pbrSpecularGlossiness", None)
    return w._append("materials", mat)
