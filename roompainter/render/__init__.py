"""Rasterizers (GL and the torch reference, one interface), their buffers, and texture rendering (R).

    rast = make_rasterizer(scene, backend="gl", device="cpu")
    gb = rast.gbuffers(cameras)          # GBuffers, (N, H, W[, C]) tensors, row 0 at the top
    maps = rast.texel_maps()             # one TexelMap per atlas
    images = render(textures, gb)        # (N, H, W, C)
"""
from __future__ import annotations

import torch

from ..devices import resolve_device
from ..errors import RenderError
from ..scene.model import Scene
from .buffers import GBuffers, PackedGeometry, TexelMap
from .texturing import TextureSet, render
from .torch_ref import TorchRasterizer

BACKENDS = ("gl", "torch")


def make_rasterizer(scene: Scene, backend: str = "gl", device: str | torch.device | None = "cpu"):
    """A GLRasterizer or TorchRasterizer for `scene`, returning buffers on `device`."""
    dev = resolve_device(device if not isinstance(device, torch.device) else str(device))
    if backend == "gl":
        # the GL rasterizer loads moderngl, whose context is made on first use
        from .gl import GLRasterizer
        return GLRasterizer(scene, dev)
    if backend == "torch":
        return TorchRasterizer(scene, dev)
    raise RenderError(f"unknown render backend '{backend}' (expected gl or torch)")


__all__ = ["GBuffers", "TexelMap", "PackedGeometry", "TextureSet", "render", "make_rasterizer", "BACKENDS",
           "resolve_device"]
