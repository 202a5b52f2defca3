"""Put a RoomPainter result on the user's own objects: one new material per painted object, matched by node name.

    painted = read_result(Path("painted.glb"))           # node name -> Painted (triangles, UVs, images)
    report = apply_result(painted, objects, workdir)      # {object name: "kept UVMap" | "new UV layer ..."}

The result GLB is RoomPainter's own export of the uploaded scene: node names and local coordinates are the
scene's, and each painted primitive's material names its instance (extras `roompainter_name`). Where
RoomPainter kept the object's UVs, the material reads that UV layer; where it unwrapped the mesh, a new UV layer
(UV_LAYER) is added from the result, and the object's own layers stay. Objects, meshes' geometry, modifiers,
transforms and collections are never touched: only material slots and, where needed, one UV layer. The
previous materials are kept (with a fake user) and named in the object's `roompainter_previous_materials`, so
`restore` puts them back (and Blender's undo does too).
"""
from __future__ import annotations

import json
import struct
from dataclasses import dataclass, field
from pathlib import Path

import bpy

UV_LAYER = "RoomPainter"
PREVIOUS = "roompainter_previous_materials"
# Accessor component types and widths (glTF 2.0).
_COMPONENTS = {5120: "b", 5121: "B", 5122: "h", 5123: "H", 5125: "I", 5126: "f"}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}
# Positions are matched to the object's vertices at this many decimals (metres): the GLB carries the float32
# coordinates Blender exported, so equal points agree far below it.
DECIMALS = 5


@dataclass
class Painted:
    """One painted node of the result: its triangles' corners (Blender's axes, Z up) and UVs (Blender's v, up),
    and its images (PNG bytes)."""

    name: str
    corners: list = field(default_factory=list)       # per triangle: ((x, y, z) x 3)
    uvs: list = field(default_factory=list)           # per triangle: ((u, v) x 3)
    base_color: bytes = b""
    metallic_roughness: bytes | None = None


def _glb(path: Path) -> tuple[dict, bytes]:
    data = Path(path).read_bytes()
    if data[:4] != b"glTF" or len(data) < 20:
        raise ValueError(f"{path}: not a GLB")
    n = struct.unpack_from("<I", data, 12)[0]
    tree = json.loads(data[20:20 + n].decode("utf-8"))
    off = 20 + n
    blob = b""
    if off + 8 <= len(data):
        m = struct.unpack_from("<I", data, off)[0]
        blob = data[off + 8:off + 8 + m]
    return tree, blob


def _view(tree: dict, blob: bytes, index: int) -> bytes:
    v = tree["bufferViews"][index]
    start = v.get("byteOffset", 0)
    return blob[start:start + v["byteLength"]]


def _accessor(tree: dict, blob: bytes, index: int) -> list:
    a = tree["accessors"][index]
    fmt, width, count = _COMPONENTS[a["componentType"]], _WIDTH[a["type"]], a["count"]
    view = tree["bufferViews"][a["bufferView"]]
    size = struct.calcsize("<" + fmt)
    stride = view.get("byteStride") or size * width
    base = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    out = []
    for i in range(count):
        vals = struct.unpack_from(f"<{width}{fmt}", blob, base + i * stride)
        out.append(vals if width > 1 else vals[0])
    return out


def _image(tree: dict, blob: bytes, info: dict | None) -> bytes | None:
    if not info:
        return None
    src = tree["textures"][info["index"]].get("source")
    img = tree["images"][src] if src is not None else None
    return _view(tree, blob, img["bufferView"]) if img and "bufferView" in img else None


def read_result(path: Path) -> dict[str, Painted]:
    """The painted nodes of a RoomPainter GLB, by node name."""
    tree, blob = _glb(path)
    out: dict[str, Painted] = {}
    for node in tree.get("nodes", []):
        if "mesh" not in node or not node.get("name"):
            continue
        for prim in tree["meshes"][node["mesh"]]["primitives"]:
            mat = tree.get("materials", [])[prim["material"]] if "material" in prim else {}
            if "roompainter_name" not in (mat.get("extras") or {}) or prim.get("mode", 4) != 4:
                continue
            pbr = mat.get("pbrMetallicRoughness", {})
            info = pbr.get("baseColorTexture")
            p = out.setdefault(node["name"], Painted(node["name"]))
            p.base_color = _image(tree, blob, info) or p.base_color
            p.metallic_roughness = _image(tree, blob, pbr.get("metallicRoughnessTexture")) or p.metallic_roughness
            pos = _accessor(tree, blob, prim["attributes"]["POSITION"])
            uv = _accessor(tree, blob, prim["attributes"][f"TEXCOORD_{info.get('texCoord', 0)}"])
            idx = _accessor(tree, blob, prim["indices"]) if "indices" in prim else list(range(len(pos)))
            for t in range(0, len(idx) - 2, 3):
                tri = idx[t:t + 3]
                # glTF is Y up: Blender's (x, y, z) is glTF's (x, -z, y); glTF's v runs down the image.
                p.corners.append(tuple((pos[i][0], -pos[i][2], pos[i][1]) for i in tri))
                p.uvs.append(tuple((uv[i][0], 1.0 - uv[i][1]) for i in tri))
    return out


def _key(co) -> tuple:
    return tuple(round(float(c), DECIMALS) for c in co)


def loop_uvs(mesh, painted: Painted) -> tuple[list, float]:
    """Per loop of `mesh`, the result's UV at that corner (None where no result triangle matches), and the share
    of loops matched. A loop is matched through a triangle of its polygon whose three corners are the result
    triangle's (positions rounded to DECIMALS)."""
    tris = {}
    for corners, uvs in zip(painted.corners, painted.uvs):
        keys = tuple(_key(c) for c in corners)
        tris.setdefault(tuple(sorted(keys)), dict(zip(keys, uvs)))
    mesh.calc_loop_triangles()
    out = [None] * len(mesh.loops)
    for lt in mesh.loop_triangles:
        keys = [_key(mesh.vertices[v].co) for v in lt.vertices]
        hit = tris.get(tuple(sorted(keys)))
        if hit is None:
            continue
        for loop, k in zip(lt.loops, keys):
            if out[loop] is None:
                out[loop] = hit[k]
    matched = sum(u is not None for u in out)
    return out, matched / max(len(out), 1)


def uv_layer_for(mesh, uvs: list, tolerance: float = 1e-4) -> str:
    """The UV layer that holds `uvs` (per loop; None: unmatched, left as 0): an existing layer that already
    does (RoomPainter kept the object's UVs), else UV_LAYER, added (or rewritten) beside the object's own."""
    for layer in mesh.uv_layers:
        if layer.name == UV_LAYER:
            continue
        if all(u is None or (abs(layer.data[i].uv[0] - u[0]) < tolerance and abs(layer.data[i].uv[1] - u[1])
                             < tolerance) for i, u in enumerate(uvs)):
            return layer.name
    active = mesh.uv_layers.active_index if len(mesh.uv_layers) else -1
    render = [layer.name for layer in mesh.uv_layers if layer.active_render]
    layer = mesh.uv_layers.get(UV_LAYER) or mesh.uv_layers.new(name=UV_LAYER, do_init=False)
    if layer is None:
        raise ValueError(f"{mesh.name}: no room for another UV layer (Blender allows 8)")
    flat = [c for u in uvs for c in (u if u is not None else (0.0, 0.0))]
    layer.data.foreach_set("uv", flat)
    # The object's own layers keep their roles: the new one is read by name by the material only.
    if active >= 0:
        mesh.uv_layers.active_index = active
    for other in mesh.uv_layers:
        if other.name in render:
            other.active_render = True
    return UV_LAYER


def _load_image(data: bytes, name: str, workdir: Path, colorspace: str):
    path = Path(workdir) / f"{abs(hash(name)):x}.png"
    path.write_bytes(data)
    img = bpy.data.images.load(str(path))
    img.name = name
    img.colorspace_settings.name = colorspace
    img.pack()
    img.filepath = ""
    return img


def make_material(name: str, uv_map: str, base, mr=None):
    """A Principled BSDF material reading `base` (base colour) and, where given, `mr` (roughness in green,
    metallic in blue, as glTF packs them) through the UV layer `uv_map`."""
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    nt = mat.node_tree
    bsdf = next(n for n in nt.nodes if n.type == "BSDF_PRINCIPLED")
    uv = nt.nodes.new("ShaderNodeUVMap")
    uv.uv_map, uv.location = uv_map, (-900, 200)
    tex = nt.nodes.new("ShaderNodeTexImage")
    tex.image, tex.location, tex.extension = base, (-600, 300), "EXTEND"
    nt.links.new(uv.outputs["UV"], tex.inputs["Vector"])
    nt.links.new(tex.outputs["Color"], bsdf.inputs["Base Color"])
    if mr is not None:
        tmr = nt.nodes.new("ShaderNodeTexImage")
        tmr.image, tmr.location, tmr.extension = mr, (-600, -50), "EXTEND"
        sep = nt.nodes.new("ShaderNodeSeparateColor")
        sep.location = (-300, -50)
        nt.links.new(uv.outputs["UV"], tmr.inputs["Vector"])
        nt.links.new(tmr.outputs["Color"], sep.inputs["Color"])
        nt.links.new(sep.outputs["Green"], bsdf.inputs["Roughness"])
        nt.links.new(sep.outputs["Blue"], bsdf.inputs["Metallic"])
    mat["roompainter"] = True
    return mat


def apply_result(painted: dict[str, Painted], objects, workdir: Path) -> dict[str, str]:
    """Give each of `objects` that the result painted (by name) its new material; returns, per painted object,
    which UV layer the material reads and the share of its loops matched."""
    report = {}
    for obj in objects:
        p = painted.get(obj.name)
        if p is None or obj.type != "MESH" or not p.base_color:
            continue
        mesh = obj.data
        uvs, share = loop_uvs(mesh, p)
        layer = uv_layer_for(mesh, uvs)
        base = _load_image(p.base_color, f"RoomPainter {obj.name} base colour", workdir, "sRGB")
        mr = _load_image(p.metallic_roughness, f"RoomPainter {obj.name} roughness-metallic", workdir, "Non-Color") \
            if p.metallic_roughness else None
        mat = make_material(f"RoomPainter {obj.name}", layer, base, mr)
        if PREVIOUS not in obj:           # a second paint keeps the first paint's record of the user's own
            obj[PREVIOUS] = json.dumps([s.material.name if s.material else None for s in obj.material_slots])
        for slot in obj.material_slots:
            if slot.material is not None and not slot.material.get("roompainter"):
                slot.material.use_fake_user = True
        if not obj.material_slots:
            obj.data.materials.append(mat)
        for slot in obj.material_slots:
            slot.material = mat
        report[obj.name] = f"{layer} ({share:.1%} of its corners matched)"
    return report


def restore(objects) -> int:
    """Put back the materials an object had before it was painted; returns how many objects were restored."""
    n = 0
    for obj in objects:
        if PREVIOUS not in obj:
            continue
        names = json.loads(obj[PREVIOUS])
        for slot, name in zip(obj.material_slots, names):
            slot.material = bpy.data.materials.get(name) if name else None
        if not names:
            obj.data.materials.clear()
        del obj[PREVIOUS]
        n += 1
    return n
