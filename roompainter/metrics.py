"""Model-free measures of a painting: painted coverage of the surface, the seam score and peak memory.

(The share of unpainted pixels in novel views is measured where the previews are rendered, in export.py.)
"""
from __future__ import annotations

import resource
import sys

import torch

from .render.buffers import TexelMap
from .render.texturing import texel_offsets
from .scene.model import Scene


def coverage(scene: Scene, texel_maps: list[TexelMap], painted: torch.Tensor, instances=None) -> float:
    """Area-weighted fraction of the surface whose texels are painted.

    Each atlas's painted share of its valid texels, weighted by the instance's surface area (xatlas packs
    charts at a near-uniform texel density, so texel counts stand for area within one atlas).
    """
    sizes = [int(i.texture_size or 0) for i in scene.instances]
    offs = texel_offsets(sizes)
    num = den = 0.0
    for m in texel_maps:
        k = m.instance
        if instances is not None and k not in instances:
            continue
        v = m.valid.reshape(-1).to(painted.device)
        nv = int(v.sum())
        if nv == 0:
            continue
        p = painted[offs[k]:offs[k + 1]][v]
        a = scene.instances[k].area
        num += a * float(p.float().mean())
        den += a
    return num / den if den else 0.0


def seam_score(images: torch.Tensor, gb, sizes: list[int], border_texels: float = 8.0,
               inside_texels: float = 2.0, depth_tolerance: float = 0.02) -> dict:
    """How much more colour jumps across chart borders than inside charts, in rendered views.

    Neighbouring pixels (right and down) on one continuous piece of surface (same instance, depths within
    `depth_tolerance` relative) are sorted by how far apart their UVs are, in texels of their atlas: more than
    `border_texels` means the pair straddles a chart border (the surface goes on, the atlas jumps), at most
    `inside_texels` means it lies inside a chart. A seamless texture jumps about as much across borders as
    inside (score near 1); seams push the score up.

    Args:
        images: (N, H, W, 3) renders of the textures, [0, 1]; gb: their G-buffers; sizes: texture side per
            instance.
    Returns:
        {"seam_score": border / inside mean jump, "seam_jump": mean border jump, "inside_jump": mean inside
        jump (mean absolute RGB difference), "seam_pairs": border pairs counted}.
    """
    dev = images.device
    inst = gb.instance.to(dev).long()
    depth = gb.depth.to(dev)
    uv = gb.uv.to(dev)
    size = torch.tensor([max(s, 1) for s in sizes], device=dev, dtype=torch.float32)
    border, inside = [], []
    for sl_a, sl_b in (((slice(None), slice(None), slice(0, -1)), (slice(None), slice(None), slice(1, None))),
                       ((slice(None), slice(0, -1), slice(None)), (slice(None), slice(1, None), slice(None)))):
        ia, ib = inst[sl_a], inst[sl_b]
        da, db = depth[sl_a], depth[sl_b]
        same = (ia >= 0) & (ia == ib) & ((da - db).abs() <= depth_tolerance * torch.minimum(da, db))
        jump_uv = (uv[sl_a] - uv[sl_b]).abs().amax(-1) * size[ia.clamp_min(0)]
        colour = (images[sl_a] - images[sl_b]).abs().mean(-1)
        border.append(colour[same & (jump_uv > border_texels)])
        inside.append(colour[same & (jump_uv <= inside_texels)])
    b, i = torch.cat(border), torch.cat(inside)
    bj = float(b.mean()) if len(b) else 0.0
    ij = float(i.mean()) if len(i) else 0.0
    return {"seam_score": bj / max(ij, 1e-6) if len(b) else 1.0, "seam_jump": bj, "inside_jump": ij,
            "seam_pairs": int(len(b))}


def stage_seam(texture: torch.Tensor, stage1: torch.Tensor, final: torch.Tensor, valid: torch.Tensor) -> float | None:
    """How well stage 2's new paint meets what stage 1 left, in one atlas.

    Neighbouring texels (right and down) of the atlas where one lies in the region stage 1 painted and the
    other in the region first painted in stage 2: their mean colour difference, divided by the mean difference
    of neighbours inside either region. 1: the repaint continues stage 1's colours; above 1: a visible step
    (a wardrobe's unseen sides painted redder than its front). None where the regions do not meet.

    Args:
        texture: (T, T, 3) the final texture, [0, 1]; stage1, final, valid: (T, T) bool painted after stage 1,
            painted at the end, on a chart.
    """
    a = stage1 & valid
    b = final & ~stage1 & valid
    across, inside = [], []
    for sa, sb in (((slice(None), slice(0, -1)), (slice(None), slice(1, None))),
                   ((slice(0, -1), slice(None)), (slice(1, None), slice(None)))):
        d = (texture[sa] - texture[sb]).abs().mean(-1)
        across.append(d[(a[sa] & b[sb]) | (b[sa] & a[sb])])
        inside.append(d[(a[sa] & a[sb]) | (b[sa] & b[sb])])
    x, i = torch.cat(across), torch.cat(inside)
    if len(x) == 0 or len(i) == 0:
        return None
    return float(x.mean()) / max(float(i.mean()), 1e-6)


def reset_peak_memory() -> None:
    if torch.cuda.is_available():
        torch.cuda.reset_peak_memory_stats()


def peak_memory(device: torch.device) -> int:
    """Peak bytes: CUDA's allocator peak on a GPU, the process's peak resident set on the CPU."""
    if device.type == "cuda":
        return int(torch.cuda.max_memory_allocated(device))
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return int(rss if sys.platform == "darwin" else rss * 1024)


def srgb_to_lab(rgb: torch.Tensor) -> torch.Tensor:
    """(..., 3) sRGB in [0, 1] -> (..., 3) CIELAB (L in [0, 100]), D65 white."""
    rgb = rgb.float().clamp(0, 1)
    lin = torch.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
    m = torch.tensor([[0.4124564, 0.3575761, 0.1804375], [0.2126729, 0.7151522, 0.0721750],
                      [0.0193339, 0.1191920, 0.9503041]], device=rgb.device)
    xyz = lin @ m.T / torch.tensor([0.95047, 1.0, 1.08883], device=rgb.device)
    eps, kappa = 216 / 24389, 24389 / 27
    f = torch.where(xyz > eps, xyz.clamp_min(1e-12) ** (1 / 3), (kappa * xyz + 16) / 116)
    return torch.stack([116 * f[..., 1] - 16, 500 * (f[..., 0] - f[..., 1]), 200 * (f[..., 1] - f[..., 2])], -1)


def delta_e(a: torch.Tensor, b: torch.Tensor) -> float:
    """CIE76 colour distance between two sRGB colours (3,) in [0, 1]: the Euclidean distance in CIELAB."""
    return float((srgb_to_lab(a) - srgb_to_lab(b)).norm())


def mean_colour_distance(texels: torch.Tensor, image: torch.Tensor) -> float:
    """The reference metric: ΔE (delta_e) between the mean sRGB colour of `texels` (K, 3) and that of `image`
    (H, W, 3), both in [0, 1]."""
    return delta_e(texels.float().mean(0), image.reshape(-1, 3).float().mean(0))
