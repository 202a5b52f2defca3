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
        P, N, U, I, F, FI = [], [], [], [], [], []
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
            P.append(v); N.append(n); U.append(u)
            I.append(np.full(len(v), k, np.int32))
            F.append(f + off)
            FI.append(np.full(len(f), k, np.int32))
            off += len(v)
        return cls(np.concatenate(P).astype(np.float32), np.concatenate(N).astype(np.float32),
                   np.concatenate(U).astype(np.float32), np.concatenate(I), np.concatenate(F).astype(np.int32),
                   np.concatenate(FI))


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
