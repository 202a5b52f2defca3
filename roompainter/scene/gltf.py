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
import json
import struct
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import unquote

import numpy as np

from ..errors import SceneError
from .build import Part, quat_matrix

COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
DTYPES = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
# The inverse maps, for writing: numpy dtype -> componentType, components -> accessor type.
COMPONENT_TYPES = {np.dtype(t): code for code, t in DTYPES.items()}
TYPES = {1: "SCALAR", 2: "VEC2", 3: "VEC3", 4: "VEC4", 16: "MAT4"}
# bufferView targets: vertex attributes and indices (images have none).
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
# Extensions that change how mesh data is stored: without a decoder the arrays cannot be read.
COMPRESSED = ("KHR_draco_mesh_compression", "EXT_meshopt_compression", "KHR_mesh_quantization")


@dataclass
class GltfFile:
    """A glTF file's JSON tree and its buffers' bytes (buffer i is `buffers[i]`; a GLB's BIN chunk is 0)."""

    path: Path
    tree: dict
    buffers: list[bytes]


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
        data = path.read_bytes()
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
    except (OSError, ValueError, struct.error, UnicodeDecodeError) as e:
        raise _cannot(path, e) from None
    if not isinstance(tree, dict):
        raise SceneError(f"{path}: cannot read {path.suffix[1:].upper()} file (its JSON is not an object)")
    return tree, bin_chunk


def flip_v(uv: np.ndarray) -> np.ndarray:
    """(N, 2) UVs between glTF's convention (v runs down the image) and RoomPainter's (v = 0 at the bottom):
    v' = 1 - v, either way."""
    return np.stack([uv[:, 0], 1.0 - uv[:, 1]], 1)


def uri_bytes(folder: Path, uri: str) -> tuple[bytes, str | None]:
    """(the bytes, the media type a data: URI names, else None) of a buffer's or image's URI: a data: URI
    decoded, else the file beside the glTF (a relative, percent-encoded path; check_gltf_uris has refused
    anything outside the folder)."""
    if uri.startswith("data:"):
        head, data = uri.split(",", 1)
        return base64.b64decode(data), head[5:].split(";")[0]
    return (folder / unquote(uri)).read_bytes(), None


def read_gltf(path: Path) -> GltfFile:
    """Parse a .glb or .gltf (buffers embedded, in data: URIs or beside the file). One-line SceneError for
    anything malformed."""
    tree, bin_chunk = gltf_json(path)
    try:
        buffers = []
        for b in tree.get("buffers", []):
            uri = b.get("uri") if isinstance(b, dict) else None
            if uri is None:
                buffers.append(bin_chunk)
            else:
                buffers.append(uri_bytes(path.parent, uri)[0])
    except (OSError, ValueError, KeyError, IndexError, TypeError, AttributeError) as e:
        raise _cannot(path, e) from None
    used = set(tree.get("extensionsRequired", [])) | set(tree.get("extensionsUsed", []))
    for ext in COMPRESSED:
        if ext in used:
            raise SceneError(f"{path}: its meshes are compressed ({ext}), which RoomPainter cannot read; "
                             f"decompress them first (e.g. `gltf-transform copy in.glb out.glb`)")
    return GltfFile(path, tree, buffers)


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
        parts, origins, points = [], [], False
        for ni in sorted(mats):
            node = tree["nodes"][ni]
            if "mesh" not in node:
                continue
            mi = int(node["mesh"])
            mesh = tree["meshes"][mi]
            m = mats[ni]
            flipped = bool(np.linalg.det(m[:3, :3]) < 0)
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
    if not parts:
        if points:
            raise SceneError(f"{source}: the file holds no triangle meshes (only points or lines)")
        raise SceneError(f"{source}: empty scene (no meshes)")
    return parts, origins
