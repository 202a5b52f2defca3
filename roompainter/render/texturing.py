"""Textures and the paper's R: rendering per-instance textures into views through the G-buffers' UVs.

All atlases of a scene live in one flat tensor (`TextureSet.data`, (sum T_k^2, C)), so one gather serves
every instance. Texel (r, c) of atlas k is row offsets[k] + r * T_k + c; row 0 is the top of the texture
and v = 1 - (r + 0.5) / T_k at its centre (OpenGL's v up).
"""
from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F

from .buffers import GBuffers


def texel_offsets(sizes: list[int]) -> list[int]:
    """(K + 1,) row offsets of the atlases in the flat texel order: atlas k owns rows [o[k], o[k + 1])."""
    out = [0]
    for s in sizes:
        out.append(out[-1] + s * s)
    return out


@dataclass
class TextureSet:
    """One square texture per instance, stored flat.

    Attributes:
        sizes: (K,) texture side per instance (0 for an instance without an atlas).
        data: (sum sizes^2, C) float32 texel values.
    """

    sizes: list[int]
    data: torch.Tensor

    @classmethod
    def zeros(cls, sizes: list[int], channels: int = 3, device="cpu") -> "TextureSet":
        return cls(list(sizes), torch.zeros((sum(s * s for s in sizes), channels), device=device))

    @property
    def offsets(self) -> list[int]:
        """(K + 1,) see `texel_offsets`."""
        return texel_offsets(self.sizes)

    @property
    def channels(self) -> int:
        return int(self.data.shape[1])

    def view(self, k: int) -> torch.Tensor:
        """(T, T, C) view of instance k's texture (row 0 at the top)."""
        o, s = self.offsets[k], self.sizes[k]
        return self.data[o:o + s * s].view(s, s, self.channels)

    def clone(self) -> "TextureSet":
        return TextureSet(list(self.sizes), self.data.clone())

    def to(self, device) -> "TextureSet":
        return TextureSet(list(self.sizes), self.data.to(device))

    def with_coverage(self, painted: torch.Tensor) -> "TextureSet":
        """These texels plus `painted` ((sum T^2,) bool) as one more channel: rendered, that channel is the
        painted coverage of each pixel, in [0, 1]."""
        return TextureSet(list(self.sizes), torch.cat([self.data, painted[:, None].to(self.data.dtype)], 1))


def bilinear_taps(uv: torch.Tensor, instance: torch.Tensor, sizes: list[int],
                  offsets: list[int]) -> tuple[torch.Tensor, torch.Tensor]:
    """The four texels and weights that bilinear sampling at `uv` reads (edge texels clamp).

    Args:
        uv: (P, 2) atlas coordinates, OpenGL v up.
        instance: (P,) int64 atlas of each point (must have size > 0).
    Returns:
        idx: (P, 4) int64 rows into TextureSet.data; w: (P, 4) float32 weights summing to 1.
    """
    dev = uv.device
    size_t = torch.tensor(sizes, device=dev, dtype=torch.float32)[instance]
    off_t = torch.tensor(offsets, device=dev, dtype=torch.int64)[instance]
    x = uv[:, 0] * size_t - 0.5                    # texel-centre coordinates: column c has its centre at c
    y = (1 - uv[:, 1]) * size_t - 0.5              # row r has its centre at r (row 0 at the top)
    x0 = torch.floor(x)
    y0 = torch.floor(y)
    fx, fy = x - x0, y - y0
    hi = size_t - 1
    cx = [x0.clamp(min=0).minimum(hi), (x0 + 1).clamp(min=0).minimum(hi)]
    cy = [y0.clamp(min=0).minimum(hi), (y0 + 1).clamp(min=0).minimum(hi)]
    T = size_t.long()
    idx = torch.stack([off_t + cy[j].long() * T + cx[i].long() for j in (0, 1) for i in (0, 1)], 1)
    w = torch.stack([(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy], 1)
    return idx, w


def gather_bilinear(table: torch.Tensor, idx: torch.Tensor, w: torch.Tensor) -> torch.Tensor:
    """sum_k w[:, k] * table[idx[:, k]]: (P, C) from table (R, C), idx/w (P, 4). One fused kernel."""
    return F.embedding_bag(idx, table, per_sample_weights=w.to(table.dtype), mode="sum")


def render(textures: TextureSet, gb: GBuffers, background=(0.0, 0.0, 0.0)) -> torch.Tensor:
    """The paper's R: images of the textures seen through the G-buffers.

    Args:
        textures: one texture per instance (instances without an atlas render as background).
        gb: G-buffers of N views.
        background: colour of background pixels (C values).
    Returns:
        (N, H, W, C) float32 on the textures' device.
    """
    dev = textures.data.device
    n, h, w = gb.shape
    inst = gb.instance.to(dev).reshape(-1).long()
    sizes = torch.tensor(textures.sizes, device=dev)
    fg = (inst >= 0)
    fg &= sizes[inst.clamp_min(0)] > 0
    pix = torch.nonzero(fg).squeeze(1)
    out = torch.empty((n * h * w, textures.channels), device=dev)
    out[:] = torch.tensor(background, device=dev, dtype=out.dtype)[:textures.channels]
    if len(pix):
        idx, wt = bilinear_taps(gb.uv.to(dev).reshape(-1, 2)[pix], inst[pix], textures.sizes, textures.offsets)
        out[pix] = gather_bilinear(textures.data, idx, wt)
    return out.view(n, h, w, textures.channels)
