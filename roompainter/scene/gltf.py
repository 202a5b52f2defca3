"""glTF 2.0 (.glb / .gltf) read directly: the node tree, its transforms and every primitive's arrays, with a
record of where each part of the scene came from, so that the export can give the user's file back
(export_gltf.export_like_source).

    g = read_gltf(Path("room.glb"))
    parts, origins = gltf_parts(g, "room.glb")

A part is one node with a mesh: its primitives' triangles, in world space (node transforms applied), as
build.build_scene takes them. `origins[i]` lists, per primitive of part i, a `SourceRef` with its node, mesh
and primitive indices and its ranges in the part's arrays. UVs are returned in RoomPainter's convention
(v = 0 at the bottom of the texture): glTF's v runs down, so v' = 1 - v.
"""
from __future__ import annotations

import base64
import io
import json
import logging
import struct
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import unquote, urlparse

import numpy as np
from PIL import Image

from ..errors import SceneError
from ..files import read_regular
from .build import Part, quat_matrix

log = logging.getLogger("roompainter")

COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
DTYPES = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
# The inverse maps, for writing: numpy dtype -> componentType, components -> accessor type.
COMPONENT_TYPES = {np.dtype(t): code for code, t in DTYPES.items()}
TYPES = {1: "SCALAR", 2: "VEC2", 3: "VEC3", 4: "VEC4", 16: "MAT4"}
# bufferView targets: vertex attributes and indices (images have none).
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
# Extensions that change how mesh data is stored: without a decoder the arrays cannot be read.
COMPRESSED = ("KHR_draco_mesh_compression", "EXT_meshopt_compression", "KHR_mesh_quantization")
# Extensions a file may require: they describe materials, textures' placement or lights, which the output keeps
# as they are (the base colour is replaced, the rest passed through). Any other required one is refused.
PASSED_THROUGH = ("KHR_materials_", "KHR_lights_punctual", "KHR_texture_transform", "KHR_materials_variants")
# Limits that keep a small hostile file from costing memory or time (a real room is far below each).
MAX_FILE_BYTES = 2 << 30            # the glTF itself, and each buffer or image file beside it
MAX_UNBACKED_VALUES = 1 << 22       # values of all accessors without a bufferView (zeros by the spec) in a file
MAX_DEPTH = 64                      # nesting of the JSON tree, extras included
# The image types an output may carry, by media type (PIL's name for each, to check the bytes), and the media
# type of a file name's suffix where the file names none.
IMAGE_TYPES = {"image/png": "PNG", "image/jpeg": "JPEG", "image/webp": "WEBP"}
SUFFIX_TYPES = {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg", ".webp": "image/webp"}


@dataclass
class GltfFile:
    """A glTF file as read and checked: its JSON tree, its buffers' bytes (buffer i is `buffers[i]`, a GLB's
    BIN chunk 0; b"" for one no bufferView uses, never read) and the bytes and media type of each image a
    material uses that lies in a file or data: URI (`images[i]`). The export writes from these bytes only."""

    path: Path
    tree: dict
    buffers: list[bytes]
    images: dict[int, tuple[bytes, str]] = field(default_factory=dict)


@dataclass
class SourceRef:
    """One primitive of the input file inside an instance's arrays (before unwrapping).

    Attributes:
        node, mesh, primitive: indices in the input's glTF tree.
        vertex_start, vertex_count: the primitive's vertices in the instance's vertex array.
        face_start: where its triangles start in the instance's faces; `faces` (F_kept,) int64 are the
            indices of the primitive's own triangles (in its index order) that the instance keeps there
            (degenerate ones are dropped by cleaning).
        flipped: the node's transform mirrors (negative determinant), so the winding was reversed.
    """

    node: int
    mesh: int
    primitive: int
    vertex_start: int
    vertex_count: int
    face_start: int
    faces: np.ndarray
    flipped: bool = False


def _cannot(path: Path, e: Exception) -> SceneError:
    why = str(e).splitlines()[0][:200] if str(e) else repr(e)
    return SceneError(f"{path}: cannot read {path.suffix[1:].upper()} file ({why})")


def gltf_json(path: Path) -> tuple[dict, bytes]:
    """(the JSON tree, the GLB's BIN chunk or b"") of a .glb or .gltf; one-line SceneError when malformed."""
    try:
        data = read_regular(path, MAX_FILE_BYTES)
        tree, bin_chunk = (json.loads(data), b"") if path.suffix.lower() != ".glb" else (None, b"")
        if tree is None:
            if len(data) < 20 or data[:4] != b"glTF":
                raise ValueError("no glTF header")
            (n,) = struct.unpack_from("<I", data, 12)
            if data[16:20] != b"JSON":
                raise ValueError("first chunk is not JSON")
            tree = json.loads(data[20:20 + n])
            off = 20 + n
            if off + 8 <= len(data) and data[off + 4:off + 8] == b"BIN\x00":
                (m,) = struct.unpack_from("<I", data, off)
                bin_chunk = data[off + 8:off + 8 + m]
    except RecursionError:
        raise SceneError(f"{path}: its JSON is nested more than {MAX_DEPTH} levels deep") from None
    except (OSError, ValueError, struct.error, UnicodeDecodeError) as e:
        raise _cannot(path, e) from None
    if not isinstance(tree, dict):
        raise SceneError(f"{path}: cannot read {path.suffix[1:].upper()} file (its JSON is not an object)")
    stack = [(tree, 1)]
    while stack:                                   # depth, without recursion (a deep tree would overflow it)
        node, depth = stack.pop()
        if depth > MAX_DEPTH:
            raise SceneError(f"{path}: its JSON is nested more than {MAX_DEPTH} levels deep")
        items = node.values() if isinstance(node, dict) else node
        stack += [(c, depth + 1) for c in items if isinstance(c, (dict, list))]
    return tree, bin_chunk


def flip_v(uv: np.ndarray) -> np.ndarray:
    """(N, 2) UVs between glTF's convention (v runs down the image) and RoomPainter's (v = 0 at the bottom):
    v' = 1 - v, either way."""
    return np.stack([uv[:, 0], 1.0 - uv[:, 1]], 1)


def uri_file(folder: Path, uri: str) -> Path | None:
    """The file a relative, percent-encoded URI names inside `folder` (symlinks resolved), or None where it
    would lie outside (`../`, an absolute path, a URL scheme, a link out) or is no valid file name."""
    rel = unquote(uri)
    scheme = urlparse(uri).scheme
    if (scheme and len(scheme) > 1) or "\x00" in rel or Path(rel).is_absolute():
        return None
    root = folder.resolve()
    try:
        target = (root / rel).resolve()
    except (OSError, RuntimeError, ValueError):
        return None
    return target if target.is_relative_to(root) and target != root else None


def check_uris(tree: dict, path: Path) -> None:
    """Refuse a glTF whose buffers or images point outside the scene's folder (`../`, absolute paths, a
    symlink out, URLs), used or not. `data:` URIs are embedded."""
    for kind in ("buffers", "images"):
        for i, item in enumerate(tree.get(kind, [])):
            uri = item.get("uri")
            if not uri or uri.startswith("data:"):        # an empty one is told where it is read (uri_bytes)
                continue
            if uri_file(path.parent, uri) is None:
                raise SceneError(f"{path}: {kind}[{i}] refers to '{uri[:120]}', outside the scene's folder; "
                                 f"only files beside the scene (or embedded data) are read")


def uri_bytes(folder: Path, uri: str) -> tuple[bytes, str | None]:
    """(the bytes, the media type a data: URI names, else None) of a buffer's or image's URI: a data: URI
    decoded, else the regular file beside the glTF (uri_file; read_regular). ValueError or OSError when it
    cannot be read."""
    if uri.startswith("data:"):
        head, sep, data = uri.partition(",")
        if not sep:
            raise ValueError("its data: URI has no ',' before the data")
        raw = base64.b64decode(data, validate=True) if head.endswith(";base64") else unquote(data).encode()
        return raw, head[5:].split(";")[0] or None
    if not uri:
        raise ValueError("its URI is empty")
    target = uri_file(folder, uri)
    if target is None:
        raise ValueError("its URI leaves the scene's folder")
    return read_regular(target, MAX_FILE_BYTES), None


class _Checker:
    """The structural checks of a glTF tree, each failure one SceneError naming the item: what every reader
    and the exporter index or read must be there, of the right type and in range."""

    def __init__(self, tree: dict, path: Path):
        self.tree, self.path = tree, path

    def fail(self, what: str, why: str):
        raise SceneError(f"{self.path}: {what} {why}")

    def items(self, key: str) -> list[dict]:
        v = self.tree.get(key, [])
        if not isinstance(v, list) or not all(isinstance(x, dict) for x in v):
            self.fail(f"'{key}'", "is not a list of objects")
        return v

    def index(self, v, key: str, what: str) -> int:
        n = len(self.tree.get(key, []))
        if isinstance(v, bool) or not isinstance(v, int) or not 0 <= v < n:
            self.fail(what, f"refers to {key}[{str(v)[:40]}], but the file has {n}")
        return v

    def integer(self, v, what: str, lo: int = 0, hi: float = float("inf")) -> int:
        if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
            self.fail(what, f"must be an integer from {lo}{'' if hi == float('inf') else f' to {hi:g}'}")
        return v

    def numbers(self, v, n: int, what: str) -> None:
        if not isinstance(v, list) or len(v) != n or not all(
                isinstance(x, (int, float)) and not isinstance(x, bool) and np.isfinite(x) for x in v):
            self.fail(what, f"must be a list of {n} numbers")

    def strings(self, key: str) -> list[str]:
        v = self.tree.get(key, [])
        if not isinstance(v, list) or not all(isinstance(x, str) for x in v):
            self.fail(f"'{key}'", "must be a list of extension names")
        return v

    def check(self) -> None:
        for key in ("extensionsUsed", "extensionsRequired"):
            self.strings(key)
        for ext in COMPRESSED:
            if ext in self.strings("extensionsRequired") + self.strings("extensionsUsed"):
                raise SceneError(f"{self.path}: its meshes are compressed ({ext}), which RoomPainter cannot read; "
                                 f"decompress them first (e.g. `gltf-transform copy in.glb out.glb`)")
        for ext in self.strings("extensionsRequired"):
            if not ext.startswith(PASSED_THROUGH):
                self.fail(f"requires the extension {ext[:80]},", "which RoomPainter does not implement")
        for i, b in enumerate(self.items("buffers")):
            if "uri" in b and not isinstance(b["uri"], str):
                self.fail(f"buffers[{i}].uri", "is not a string")
        for i, bv in enumerate(self.items("bufferViews")):
            self.index(bv.get("buffer"), "buffers", f"bufferViews[{i}]")
            self.integer(bv.get("byteOffset", 0), f"bufferViews[{i}].byteOffset")
            self.integer(bv.get("byteLength"), f"bufferViews[{i}].byteLength", 1)
            if "byteStride" in bv:
                s = self.integer(bv["byteStride"], f"bufferViews[{i}].byteStride", 4, 252)
                if s % 4:
                    self.fail(f"bufferViews[{i}].byteStride", "must be a multiple of 4")
        for i, a in enumerate(self.items("accessors")):
            self.accessor(i, a)
        for i, im in enumerate(self.items("images")):
            if ("uri" in im) == ("bufferView" in im):
                self.fail(f"images[{i}]", "must have either a uri or a bufferView")
            if "uri" in im and not isinstance(im["uri"], str):
                self.fail(f"images[{i}].uri", "is not a string")
            if "bufferView" in im:
                self.index(im["bufferView"], "bufferViews", f"images[{i}]")
        self.items("samplers")
        for i, tx in enumerate(self.items("textures")):
            for where, src in texture_sources(tx):
                self.index(src, "images", f"textures[{i}]{where}")
            if "sampler" in tx:
                self.index(tx["sampler"], "samplers", f"textures[{i}].sampler")
        for i, m in enumerate(self.items("materials")):
            pbr = m.get("pbrMetallicRoughness", {})
            if not isinstance(pbr, dict):
                self.fail(f"materials[{i}].pbrMetallicRoughness", "is not an object")
            if "baseColorFactor" in pbr:
                self.numbers(pbr["baseColorFactor"], 4, f"materials[{i}].baseColorFactor")
            for key in ("metallicFactor", "roughnessFactor"):
                if key in pbr:
                    self.numbers([pbr[key]], 1, f"materials[{i}].{key}")
            for where, info in texture_infos(m):
                if not isinstance(info, dict):
                    self.fail(f"materials[{i}]{where}", "is not an object")
                self.index(info.get("index"), "textures", f"materials[{i}]{where}")
                self.integer(info.get("texCoord", 0), f"materials[{i}]{where}.texCoord", 0, 7)
        for i, mesh in enumerate(self.items("meshes")):
            prims = mesh.get("primitives")
            if not isinstance(prims, list) or not prims or not all(isinstance(p, dict) for p in prims):
                self.fail(f"meshes[{i}].primitives", "must be a list of objects")
            for j, prim in enumerate(prims):
                self.primitive(f"meshes[{i}].primitives[{j}]", prim)
        self.nodes()

    def accessor(self, i: int, a: dict) -> None:
        what = f"accessors[{i}]"
        if a.get("componentType") not in DTYPES or a.get("type") not in COMPONENTS:
            self.fail(what, "has an unknown componentType or type")
        self.integer(a.get("count"), f"{what}.count", 1)
        self.integer(a.get("byteOffset", 0), f"{what}.byteOffset")
        if "bufferView" in a:
            self.index(a["bufferView"], "bufferViews", what)
        sp = a.get("sparse")
        if sp is not None:
            if not isinstance(sp, dict) or not isinstance(sp.get("indices"), dict) or \
                    not isinstance(sp.get("values"), dict):
                self.fail(f"{what}.sparse", "must hold count, indices and values")
            self.integer(sp.get("count"), f"{what}.sparse.count", 1, a["count"])
            if sp["indices"].get("componentType") not in (5121, 5123, 5125):
                self.fail(f"{what}.sparse.indices.componentType", "must be an unsigned integer type")
            for part in ("indices", "values"):
                self.index(sp[part].get("bufferView"), "bufferViews", f"{what}.sparse.{part}")
                self.integer(sp[part].get("byteOffset", 0), f"{what}.sparse.{part}.byteOffset")

    def primitive(self, what: str, prim: dict) -> None:
        attrs = prim.get("attributes")
        if not isinstance(attrs, dict) or "POSITION" not in attrs:
            self.fail(f"{what}.attributes", "must be an object with POSITION")
        # points, lines, line loop, line strip (left out), triangles, strip, fan
        self.integer(prim.get("mode", 4), f"{what}.mode", 0, 6)
        if "material" in prim:
            self.index(prim["material"], "materials", f"{what}.material")
        accs = self.tree.get("accessors", [])
        n = accs[self.index(attrs["POSITION"], "accessors", f"{what}.POSITION")]["count"]
        targets = prim.get("targets", [])
        if not isinstance(targets, list) or not all(isinstance(t, dict) for t in targets):
            self.fail(f"{what}.targets", "must be a list of objects")
        for k, group in enumerate([attrs, *targets]):
            for name, ai in group.items():
                where = f"{what}.{'' if k == 0 else f'targets[{k - 1}].'}{name}"
                if accs[self.index(ai, "accessors", where)]["count"] != n:
                    self.fail(where, f"has {accs[ai]['count']} values for {n} vertices")
        if "indices" in prim:
            self.index(prim["indices"], "accessors", f"{what}.indices")

    def nodes(self) -> None:
        nodes = self.items("nodes")
        parent: dict[int, int] = {}
        for i, nd in enumerate(nodes):
            what = f"node {i} '{str(nd.get('name', ''))[:60]}'"
            if "mesh" in nd:
                self.index(nd["mesh"], "meshes", what)
            kids = nd.get("children", [])
            if not isinstance(kids, list):
                self.fail(what, "has children that are not a list")
            for c in kids:
                self.index(c, "nodes", f"{what} child")
                if c in parent or c == i:
                    self.fail(what, f"has child {c}, which already has a parent (the node tree must be a tree)")
                parent[c] = i
            if "matrix" in nd:
                self.numbers(nd["matrix"], 16, f"{what}.matrix")
            for key, n in (("translation", 3), ("rotation", 4), ("scale", 3)):
                if key in nd:
                    self.numbers(nd[key], n, f"{what}.{key}")
        for i in range(len(nodes)):                 # a cycle: walking up from a node comes back to it
            seen, j = {i}, i
            while j in parent:
                j = parent[j]
                if j in seen:
                    names = ", ".join(f"{k} '{str(nodes[k].get('name', ''))[:40]}'" for k in sorted(seen)[:6])
                    self.fail("has a cycle in its node tree", f"(nodes {names})")
                seen.add(j)
        scenes = self.items("scenes")
        for s, sc in enumerate(scenes):
            for r in sc.get("nodes", []) if isinstance(sc.get("nodes", []), list) else [None]:
                self.index(r, "nodes", f"scenes[{s}].nodes")
        if scenes and "scene" in self.tree:
            self.index(self.tree["scene"], "scenes", "'scene'")


def texture_infos(material: dict):
    """(where, textureInfo) of every texture a material uses: its own *Texture keys, those of its
    pbrMetallicRoughness and those of its extensions (clearcoat, sheen, ...)."""
    groups = [("", material), (".pbrMetallicRoughness", material.get("pbrMetallicRoughness"))]
    exts = material.get("extensions")
    if isinstance(exts, dict):
        groups += [(f".extensions.{k}", v) for k, v in exts.items()]
    for where, group in groups:
        if isinstance(group, dict):
            for k, v in group.items():
                if k.endswith("Texture"):
                    yield f"{where}.{k}", v


def texture_sources(texture: dict):
    """(where, image index) of each image a texture reads: `source`, and those of its extensions (a WebP or
    KTX2 source)."""
    if "source" in texture:
        yield ".source", texture["source"]
    exts = texture.get("extensions")
    if isinstance(exts, dict):
        for k, v in exts.items():
            if isinstance(v, dict) and "source" in v:
                yield f".extensions.{k}.source", v["source"]


def used_images(tree: dict) -> list[int]:
    """The images that the file's materials use, through their textures, in index order."""
    tex = {info["index"] for m in tree.get("materials", []) for _, info in texture_infos(m)}
    return sorted({src for t in sorted(tex) for _, src in texture_sources(tree["textures"][t])})


def _check_image(path: Path, what: str, data: bytes, mime: str | None) -> None:
    """One-line SceneError unless `data` is an image of the type it claims (a type the output may carry)."""
    if mime not in IMAGE_TYPES:
        raise SceneError(f"{path}: {what} is of type '{str(mime)[:40]}'; RoomPainter carries only "
                         f"{', '.join(IMAGE_TYPES)}")
    try:
        with Image.open(io.BytesIO(data)) as im:
            fmt = im.format
            im.verify()
    except (OSError, ValueError, SyntaxError, Image.DecompressionBombError) as e:
        raise SceneError(f"{path}: {what} is not a readable {mime} image ({str(e)[:100]})") from None
    if fmt != IMAGE_TYPES[mime]:
        raise SceneError(f"{path}: {what} claims {mime} but holds {fmt or 'no image'}")


def read_gltf(path: Path) -> GltfFile:
    """Read and check a .glb or .gltf (buffers embedded, in data: URIs or beside the file): the tree's
    structure, every URI (none may leave the folder; only regular files are read, up to MAX_FILE_BYTES),
    every accessor's range and the images the materials use. One-line SceneError for anything malformed."""
    tree, bin_chunk = gltf_json(path)
    _Checker(tree, path).check()
    check_uris(tree, path)
    used = {bv["buffer"] for bv in tree.get("bufferViews", [])}
    buffers = []
    for i, b in enumerate(tree.get("buffers", [])):
        try:
            data = b""
            if i in used:
                data = uri_bytes(path.parent, b["uri"])[0] if "uri" in b else bin_chunk
            buffers.append(data)
        except (OSError, ValueError) as e:
            raise SceneError(f"{path}: buffers[{i}] cannot be read ({getattr(e, 'strerror', None) or e})") from None
    g = GltfFile(path, tree, buffers)
    unbacked = 0
    try:
        for i, a in enumerate(tree.get("accessors", [])):
            _span(g, i)
            if "bufferView" not in a:
                unbacked += a["count"] * COMPONENTS[a["type"]]
    except ValueError as e:
        raise SceneError(f"{path}: {e}") from None
    if unbacked > MAX_UNBACKED_VALUES:
        raise SceneError(f"{path}: its accessors without a bufferView declare {unbacked} values, over the limit "
                         f"of {MAX_UNBACKED_VALUES}")
    for i in used_images(tree):
        im, what = tree["images"][i], f"images[{i}]"
        try:
            if "uri" in im:
                data, mime = uri_bytes(path.parent, im["uri"])
                mime = im.get("mimeType") or mime or SUFFIX_TYPES.get(Path(unquote(im["uri"])).suffix.lower())
                g.images[i] = (data, mime)
            else:
                data, mime = _view_bytes(g, im["bufferView"]), im.get("mimeType")
        except (OSError, ValueError) as e:
            raise SceneError(f"{path}: {what} cannot be read ({getattr(e, 'strerror', None) or e})") from None
        _check_image(path, what, data, mime)
    return g


def _view_bytes(g: GltfFile, view: int) -> bytes:
    """The bytes of bufferView `view`; ValueError where it runs past its buffer."""
    bv = g.tree["bufferViews"][view]
    buf, start = g.buffers[bv["buffer"]], bv.get("byteOffset", 0)
    if start + bv["byteLength"] > len(buf):
        raise ValueError(f"bufferView {view} runs past the end of its buffer")
    return buf[start:start + bv["byteLength"]]


def _span(g: GltfFile, index: int) -> None:
    """ValueError unless accessor `index` (and its sparse parts) lies inside its bufferViews, with a stride
    that holds an element, and its sparse indices are in range."""
    acc = g.tree["accessors"][index]
    dt, comps = np.dtype(DTYPES[acc["componentType"]]), COMPONENTS[acc["type"]]
    parts = [(acc.get("bufferView"), acc.get("byteOffset", 0), dt, comps, acc["count"])]
    sp = acc.get("sparse")
    if sp:
        ix, vals = sp["indices"], sp["values"]
        parts += [(ix["bufferView"], ix.get("byteOffset", 0), np.dtype(DTYPES[ix["componentType"]]), 1, sp["count"]),
                  (vals["bufferView"], vals.get("byteOffset", 0), dt, comps, sp["count"])]
    for view, offset, d, c, n in parts:
        if view is None:
            continue
        bv = g.tree["bufferViews"][view]
        stride = bv.get("byteStride") or d.itemsize * c
        if stride < d.itemsize * c:
            raise ValueError(f"accessor {index}: bufferView {view}'s byteStride {stride} is smaller than one "
                             f"element ({d.itemsize * c} bytes)")
        if offset + stride * (n - 1) + d.itemsize * c > bv["byteLength"]:
            raise ValueError(f"accessor {index} runs past the end of bufferView {view}")
        if bv.get("byteOffset", 0) + bv["byteLength"] > len(g.buffers[bv["buffer"]]):
            raise ValueError(f"bufferView {view} runs past the end of its buffer")
    if sp:
        idx = _read(g, *parts[1][:4], parts[1][4])
        if len(idx) and int(idx.max()) >= acc["count"]:
            raise ValueError(f"accessor {index}: a sparse index ({int(idx.max())}) is past its {acc['count']} values")


def _read(g: GltfFile, view: int, offset: int, dt: np.dtype, comps: int, n: int) -> np.ndarray:
    bv = g.tree["bufferViews"][view]
    buf = g.buffers[bv.get("buffer", 0)]
    start = int(bv.get("byteOffset", 0)) + int(offset)
    stride = int(bv.get("byteStride") or dt.itemsize * comps)
    if n and start + stride * (n - 1) + dt.itemsize * comps > len(buf):
        raise ValueError(f"bufferView {view} runs past the end of its buffer")
    return np.ndarray((n, comps), dt, buffer=buf, offset=start, strides=(stride, dt.itemsize)).copy()


def accessor(g: GltfFile, index: int, as_float: bool = True) -> np.ndarray:
    """Accessor `index` as a (count, components) array (sparse values applied). `as_float`: normalised
    integers scaled to [0, 1] / [-1, 1] and everything as float64; else the stored dtype."""
    acc = g.tree["accessors"][index]
    n, comps = int(acc["count"]), COMPONENTS[acc["type"]]
    dt = np.dtype(DTYPES[acc["componentType"]])
    out = _read(g, acc["bufferView"], acc.get("byteOffset", 0), dt, comps, n) if "bufferView" in acc \
        else np.zeros((n, comps), dt)
    sp = acc.get("sparse")
    if sp:
        k, ix, vals = int(sp["count"]), sp["indices"], sp["values"]
        idx = _read(g, ix["bufferView"], ix.get("byteOffset", 0), np.dtype(DTYPES[ix["componentType"]]), 1, k)
        out[idx[:, 0].astype(np.int64)] = _read(g, vals["bufferView"], vals.get("byteOffset", 0), dt, comps, k)
    if not as_float:
        return out
    if acc.get("normalized") and dt.kind in "iu":
        return np.maximum(out.astype(np.float64) / np.iinfo(dt).max, -1.0)
    return out.astype(np.float64)


def local_matrix(node: dict) -> np.ndarray:
    """(4, 4) a node's local transform: `matrix` (column-major), or translation x rotation x scale."""
    if "matrix" in node:
        return np.asarray(node["matrix"], np.float64).reshape(4, 4).T
    r = quat_matrix(*node.get("rotation", (0.0, 0.0, 0.0, 1.0)))
    m = np.eye(4)
    m[:3, :3] = r * np.asarray(node.get("scale", (1.0, 1.0, 1.0)), np.float64)[None, :]
    m[:3, 3] = node.get("translation", (0.0, 0.0, 0.0))
    return m


def world_matrices(tree: dict) -> dict[int, np.ndarray]:
    """{node index: (4, 4) node -> world} for the nodes of the default scene (all root nodes without one)."""
    nodes = tree.get("nodes", [])
    scenes = tree.get("scenes", [])
    if scenes:
        roots = scenes[tree.get("scene", 0)].get("nodes", [])
    else:
        children = {c for n in nodes for c in n.get("children", [])}
        roots = [i for i in range(len(nodes)) if i not in children]
    out: dict[int, np.ndarray] = {}
    stack = [(int(i), np.eye(4)) for i in roots]
    while stack:
        i, parent = stack.pop()
        if i in out:
            raise ValueError(f"node {i} appears twice in the node tree")
        out[i] = parent @ local_matrix(nodes[i])
        stack += [(int(c), out[i]) for c in nodes[i].get("children", [])]
    return out


def _triangles(mode: int, idx: np.ndarray) -> np.ndarray:
    """(F, 3) triangles of a primitive's index list in `mode` (4 list, 5 strip, 6 fan)."""
    if mode == 4:
        return idx[: len(idx) // 3 * 3].reshape(-1, 3)
    k = np.arange(max(len(idx) - 2, 0))
    if mode == 5:       # strips alternate their winding
        t = np.stack([idx[k], idx[k + 1], idx[k + 2]], 1)
        t[1::2] = t[1::2][:, [1, 0, 2]]
        return t
    return np.stack([np.full(len(k), idx[0]), idx[k + 1], idx[k + 2]], 1)


def gltf_parts(g: GltfFile, source: str) -> tuple[list[Part], list[list[SourceRef]]]:
    """(parts, origins): one Part per node with a triangle mesh (world space) and, per part, a SourceRef per
    primitive."""
    tree = g.tree
    try:
        mats = world_matrices(tree)
        parts, origins, points, hidden = [], [], False, []
        for ni in sorted(mats):
            node = tree["nodes"][ni]
            if "mesh" not in node:
                continue
            mi = int(node["mesh"])
            mesh = tree["meshes"][mi]
            m = mats[ni]
            det = float(np.linalg.det(m[:3, :3]))
            if abs(det) < 1e-18:             # scale 0 hides a node (valid glTF): nothing of it can be seen
                hidden.append(str(node.get("name") or f"node{ni}"))
                continue
            flipped = det < 0
            vs, fs, ns, uvs, refs, nv, nf = [], [], [], [], [], 0, 0
            for pi, prim in enumerate(mesh["primitives"]):
                mode = int(prim.get("mode", 4))
                attrs = prim["attributes"]
                if mode not in (4, 5, 6):
                    points = True
                    continue
                v = accessor(g, attrs["POSITION"])[:, :3]
                idx = accessor(g, prim["indices"], False)[:, 0].astype(np.int64) if "indices" in prim \
                    else np.arange(len(v))
                if len(idx) and (idx.min() < 0 or idx.max() >= len(v)):
                    raise ValueError(f"mesh {mi} primitive {pi}: an index ({int(idx.max())}) is past its "
                                     f"{len(v)} vertices")
                f = _triangles(mode, idx)
                if flipped:
                    f = f[:, [0, 2, 1]]
                vs.append(v @ m[:3, :3].T + m[:3, 3])
                n = accessor(g, attrs["NORMAL"])[:, :3] if "NORMAL" in attrs else None
                ns.append(None if n is None else n @ np.linalg.inv(m[:3, :3]))
                uv = accessor(g, attrs["TEXCOORD_0"])[:, :2] if "TEXCOORD_0" in attrs else None
                uvs.append(None if uv is None else flip_v(uv))
                fs.append(f + nv)
                refs.append(SourceRef(ni, mi, pi, nv, len(v), nf, np.arange(len(f)), flipped))
                nv, nf = nv + len(v), nf + len(f)
            if not vs:
                continue
            name = node.get("name") or mesh.get("name") or f"node{ni}"
            parts.append(Part(str(name), np.concatenate(vs), np.concatenate(fs),
                              None if any(n is None for n in ns) else np.concatenate(ns),
                              None if any(u is None for u in uvs) else np.concatenate(uvs)))
            origins.append(refs)
    except (KeyError, IndexError, TypeError, ValueError, AttributeError, np.linalg.LinAlgError) as e:
        raise SceneError(f"{source}: cannot read {Path(source).suffix[1:].upper()} file "
                         f"({str(e).splitlines()[0][:200] if str(e) else type(e).__name__})") from None
    if hidden:
        log.warning("%s: %d node(s) with a zero scale (hidden) left out: %s", source, len(hidden),
                    ", ".join(hidden[:5]) + (", ..." if len(hidden) > 5 else ""))
    if not parts:
        if points:
            raise SceneError(f"{source}: the file holds no triangle meshes (only points or lines)")
        raise SceneError(f"{source}: empty scene (no meshes)")
    return parts, origins
