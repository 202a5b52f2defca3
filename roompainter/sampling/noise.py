"""A shared noise texture (Consistency², beyond the paper; `sampler.noise = "texture"`): each step's fresh noise is
one Gaussian texture per instance rendered into every view, so that two views of the same surface get the same
new noise, and their samples drift apart less between the integration steps.

    tn = TextureNoise(views.projector)            # once per rig: which texels each latent averages
    noise = tn.draw(view_noise, generator)        # (N, 4, h, w): texture noise where a latent lies on the scene

The noise lives on cells of `cell` x `cell` atlas texels, with `cell` chosen per rig so that a cell is about
as large as a latent's footprint (the square root of the median number of texels a latent's pixels read): on
the atlas's own texels a latent would average dozens of independent values, and two views' latents, whose
footprints never fall on the same texels exactly, would barely agree (a correlation of about 0.2 between
neighbouring views of the sample room at 64 px, against 0.9 and more on cells).

A latent is the mean of its 8 x 8 pixel block, each pixel the bilinear mix of four texels, so a latent's texture
noise is sum_j a_j n_j over cells j with n_j ~ N(0, 1) and a_j its share of the block. Its variance is
sum_j a_j^2, less than 1 wherever several cells meet in a block; each latent is divided by its own standard
deviation, so every latent keeps unit variance, as the sampler's noise must. Latents whose block is not wholly
on a textured instance (background, silhouettes) keep the view's own noise.
"""
from __future__ import annotations

import torch

from ..texture.projector import Projector


class TextureNoise:
    """The rig's map from texels to latents, made once per rig.

    Args:
        projector: the rig's projector (its pixel taps: `Projector.pixel_taps`, `pixel_weights`).
        factor: pixels per latent side (8 for the VAEs RoomPainter uses).
        channels: latent channels.
    """

    def __init__(self, projector: Projector, factor: int = 8, channels: int = 4, cell: int = 0):
        """`cell`: atlas texels per noise cell side (0: chosen from the rig, see the module docstring)."""
        n, h, w = projector.shape
        self.shape = (n, channels, h // factor, w // factor)
        self.channels = channels
        dev = projector.device
        pix = projector.fg_pixels
        k, rest = pix // (h * w), pix % (h * w)
        hb, wb = h // factor, w // factor
        block = (k * hb + (rest // w) // factor) * wb + (rest % w) // factor          # (P,) latent of each pixel
        nb = n * hb * wb
        taps = projector.pixel_taps
        self.cell = cell or self._cell_side(block, taps, projector.num_texels)
        cells, self.num_cells = _cells(taps, projector.sizes, self.cell, dev)
        m = max(self.num_cells, 1)
        keys = (block[:, None] * m + cells).reshape(-1)
        share = (projector.pixel_weights.float() / factor ** 2).reshape(-1)
        uniq, inv = torch.unique(keys, return_inverse=True)
        self.a = torch.zeros(len(uniq), device=dev).index_add_(0, inv, share)      # a_j per (latent, cell)
        self.block, self.cell_of = uniq // m, uniq % m          # per (latent, cell) pair: its latent and cell
        var = torch.zeros(nb, device=dev).index_add_(0, self.block, self.a * self.a)
        count = torch.zeros(nb, device=dev).index_add_(0, block, torch.ones_like(block, dtype=torch.float32))
        self.std = var.clamp_min(1e-12).sqrt()
        self.on_scene = ((count == factor * factor) & (var > 0)).view(n, 1, hb, wb)

    @staticmethod
    def _cell_side(block: torch.Tensor, taps: torch.Tensor, num_texels: int) -> int:
        """sqrt of the median number of distinct texels the pixels of an on-scene latent read, at least 1."""
        if not len(block):
            return 1
        pairs = torch.unique(block[:, None] * max(num_texels, 1) + taps)
        per = torch.unique(pairs // max(num_texels, 1), return_counts=True)[1]
        return max(1, int(round(float(per.float().median()) ** 0.5)))

    def draw(self, view_noise: torch.Tensor, generator: torch.Generator) -> torch.Tensor:
        """(N, C, h, w) noise: a fresh Gaussian texture rendered into the latents on the scene, `view_noise`
        elsewhere. Draws num_cells x C values from `generator`."""
        tex = torch.randn((self.num_cells, self.channels), generator=generator, device=view_noise.device)
        z = torch.zeros((self.std.numel(), self.channels), device=view_noise.device)
        z.index_add_(0, self.block, self.a[:, None] * tex[self.cell_of])
        z = (z / self.std[:, None]).view(self.shape[0], self.shape[2], self.shape[3], self.channels)
        return torch.where(self.on_scene, z.permute(0, 3, 1, 2).to(view_noise.dtype), view_noise)


def _cells(taps: torch.Tensor, sizes: list[int], cell: int, device) -> tuple[torch.Tensor, int]:
    """(P, 4) texel rows (flat TextureSet order) -> the noise cell of each, and the number of cells: each atlas of
    side T is cut into ceil(T / cell)^2 cells of cell x cell texels, numbered atlas by atlas."""
    size = torch.tensor(sizes, device=device, dtype=torch.int64)
    offs = torch.cumsum(torch.cat([torch.zeros(1, dtype=torch.int64, device=device), size * size]), 0)
    side = (size + cell - 1) // cell
    coffs = torch.cumsum(torch.cat([torch.zeros(1, dtype=torch.int64, device=device), side * side]), 0)
    inst = torch.searchsorted(offs, taps, right=True) - 1               # the atlas of each texel
    local = taps - offs[inst]
    row, col = local // size[inst], local % size[inst]
    return coffs[inst] + (row // cell) * side[inst] + col // cell, int(coffs[-1])
