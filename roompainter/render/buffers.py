"""The buffers the rasterizers produce, and the packed geometry they read.

Image buffers are (N, H, W[, C]) with row 0 at the top of the image; pixel (i, j) has its centre at
normalised image coordinates ((j + 0.5) / W, (i + 0.5) / H). Texel maps are (T, T[, C]) with row 0 at the
top of the texture, so texel (r, c) sits at u = (c + 0.5) / T, v = 1 - (r + 0.5) / T (OpenGL's v up).
"""
from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
import torch

from ..scene.model import Scene

# NDC-z offset for back-facing vertices (see shaders/gbuffer.vert): about 1.6 mm at 4 m with the default
# clip planes, so it only decides between surfaces that coincide.
BACKFACE_BIAS = 4e-6


@dataclass
class PackedGeometry:
    """All instances in one vertex/index buffer, as both rasterizers draw them.

    Instances without shading normals are flattened (each face gets its own three vertices carrying the face
    normal), so both rasterizers shade flat faces the same way. Face order is the scene's: global face id f
    belongs to instance `face_instance[f]`, local face f - scene.face_offsets[instance].

    Attributes:
        positions: (V, 3) float32 world metres.
        normals: (V, 3) float32 unit world normals.
        uv: (V, 2) float32 atlas coordinates (zeros where an instance has no atlas).
        vertex_instance: (V,) int32.
        faces: (F, 3) int32 into the vertex arrays; F = scene.triangles.
        face_instance: (F,) int32.
    """

    positions: np.ndarray
    normals: np.ndarray
    uv: np.ndarray
    vertex_instance: np.ndarray
    faces: np.ndarray
    face_instance: np.ndarray

    @classmethod
    def from_scene(cls, scene: Scene) -> "PackedGeometry":
        P, N, U, ids, F, FI = [], [], [], [], [], []
        off = 0
        for k, inst in enumerate(scene.instances):
            uv = inst.uv if inst.uv is not None else np.zeros((len(inst.vertices), 2), np.float32)
            if inst.normals is not None:
                v, n, u, f = inst.vertices, inst.normals, uv, inst.faces
            else:
                f0 = inst.faces
                v = inst.vertices[f0].reshape(-1, 3)
                n = np.repeat(inst.face_normals, 3, axis=0)
                u = uv[f0].reshape(-1, 2)
                f = np.arange(3 * len(f0), dtype=np.int32).reshape(-1, 3)
            P.append(v)
            N.append(n)
            U.append(u)
            ids.append(np.full(len(v), k, np.int32))
            F.append(f + off)
            FI.append(np.full(len(f), k, np.int32))
            off += len(v)
        return cls(np.concatenate(P).astype(np.float32), np.concatenate(N).astype(np.float32),
                   np.concatenate(U).astype(np.float32), np.concatenate(ids), np.concatenate(F).astype(np.int32),
                   np.concatenate(FI))

    def with_face_per_last_vertex(self) -> tuple["PackedGeometry", np.ndarray]:
        """The same triangles laid out so that every face's last vertex belongs to that face alone.

        GL hands a `flat` vertex output to the fragment stage from the triangle's last vertex (the default
        provoking vertex), so a per-vertex face id on that vertex gives each fragment its exact face id
        without gl_PrimitiveID, which costs llvmpipe more (about 6 ms a view on the 280k-triangle benchmark
        room at 1024^2, benchmarks/RESULTS.md). Faces keep their order and winding: each is rotated
        (a, b, c) -> (b, c, a) until a vertex no earlier face has claimed comes last; where all three are
        claimed, the last one is duplicated. Flattened instances already own their vertices; a closed smooth
        mesh (F ~ 2V) grows to about F vertices.

        Returns:
            (geometry, vertex_face): vertex_face (V',) int32 is the face whose last vertex each vertex is,
            -1 for vertices that are last of none.
        """
        faces = self.faces.astype(np.int64)
        nf, nv = len(faces), len(self.positions)
        corner = np.full(nf, -1, np.int64)  # which corner becomes last
        claimed = np.zeros(nv, bool)
        for _ in range(2):  # a second round picks up faces whose candidate lost a tie in the first
            for c in range(3):
                todo = np.nonzero(corner < 0)[0]
                v = faces[todo, c]
                free = ~claimed[v]
                todo, v = todo[free], v[free]
                won_v, first = np.unique(v, return_index=True)
                corner[todo[first]] = c
                claimed[won_v] = True
        rest = np.nonzero(corner < 0)[0]
        src = np.concatenate([np.arange(nv), faces[rest, 2]])
        faces[rest, 2] = np.arange(nv, nv + len(rest))
        corner[rest] = 2
        shift = (np.arange(3)[None, :] + corner[:, None] + 1) % 3  # rotation that puts `corner` last
        faces = np.take_along_axis(faces, shift, 1)
        vertex_face = np.full(len(src), -1, np.int32)
        vertex_face[faces[:, 2]] = np.arange(nf, dtype=np.int32)
        geom = PackedGeometry(self.positions[src], self.normals[src], self.uv[src], self.vertex_instance[src],
                              faces.astype(np.int32), self.face_instance)
        return geom, vertex_face


@dataclass
class GBuffers:
    """Per-view buffers for N views of H x W pixels (row 0 at the top).

    Attributes:
        depth: (N, H, W) float32 linear view-space depth, metres; 0 for background.
        normal: (N, H, W, 3) float32 world-space unit normal; 0 for background.
        similarity: (N, H, W) float32 cosine between normal and direction to the camera, in [0, 1].
        instance: (N, H, W) int32 instance id (= atlas id); -1 for background.
        face: (N, H, W) int32 global face id (index into the scene's faces in instance order); -1 background.
        uv: (N, H, W, 2) float32 atlas coordinates of the pixel's surface point (OpenGL v up).
        mask: (N, H, W) bool foreground.
    """

    depth: torch.Tensor
    normal: torch.Tensor
    similarity: torch.Tensor
    instance: torch.Tensor
    face: torch.Tensor
    uv: torch.Tensor
    mask: torch.Tensor

    @property
    def shape(self) -> tuple[int, int, int]:
        return tuple(self.depth.shape)

    @property
    def device(self) -> torch.device:
        return self.depth.device

    def to(self, device) -> "GBuffers":
        return GBuffers(**{f.name: getattr(self, f.name).to(device) for f in fields(self)})

    def __getitem__(self, idx) -> "GBuffers":
        """Select views: gb[2:4], gb[[0, 3]]."""
        if isinstance(idx, int):
            idx = [idx]
        return GBuffers(**{f.name: getattr(self, f.name)[idx] for f in fields(self)})

    def numpy(self) -> dict[str, np.ndarray]:
        return {f.name: getattr(self, f.name).cpu().numpy() for f in fields(self)}

    @staticmethod
    def cat(parts: list["GBuffers"]) -> "GBuffers":
        return GBuffers(**{f.name: torch.cat([getattr(p, f.name) for p in parts]) for f in fields(GBuffers)})


@dataclass
class TexelMap:
    """The UV-space map of one atlas (T x T texels, row 0 at the top of the texture).

    Attributes:
        instance: the instance (= atlas) id.
        position: (T, T, 3) float32 world position of each texel's surface point, metres.
        normal: (T, T, 3) float32 world unit normal.
        face: (T, T) int32 global face id; -1 outside every triangle.
        valid: (T, T) bool texels that lie on a triangle (coverage is conservative: texels a triangle's
            edge crosses count too; their position is the nearest edge point, which GL's line rasterizer
            may place up to half a texel past the edge's end).
    """

    instance: int
    position: torch.Tensor
    normal: torch.Tensor
    face: torch.Tensor
    valid: torch.Tensor

    @property
    def size(self) -> int:
        return int(self.valid.shape[0])

    def to(self, device) -> "TexelMap":
        return TexelMap(self.instance, self.position.to(device), self.normal.to(device), self.face.to(device),
                        self.valid.to(device))
