"""Procedural materials per style and material class: the colours and patterns the demo model learns.

A material is a function of surface points (world positions in metres and unit normals), so the same call
paints texels of an atlas (from its texel map) or anything else with positions. Patterns are laid out in a
plane picked by the normal's dominant axis: floors and ceilings in (x, z), walls along the wall and up.

Each style gives every material class a base colour and a pattern, and a roughness and a metallic value
(STYLE_SURFACES, what the PBR estimator learns); `category_class` maps an instance's category to a class (beds
and seats are fabric, lamps metal, everything else wood), and the room frame's texels take floor, ceiling or wall
by their normal.
"""
from __future__ import annotations

import math

import torch

from ..intrinsics.consensus import frame_parts

STYLES = ("Chinese", "Japanese", "industrial", "Scandinavian")
CLASSES = ("floor", "wall", "ceiling", "wood", "fabric", "metal")
FRAME_CLASSES = ("floor", "wall", "ceiling")

# style -> class -> (base colour in sRGB [0, 1], pattern name)
STYLE_MATERIALS: dict[str, dict[str, tuple[tuple[float, float, float], str]]] = {
    "Chinese": {"floor": ((0.42, 0.20, 0.11), "planks"), "wall": ((0.82, 0.62, 0.38), "plaster"),
                "ceiling": ((0.92, 0.86, 0.72), "plaster"), "wood": ((0.62, 0.10, 0.08), "lacquer"),
                "fabric": ((0.88, 0.66, 0.12), "brocade"), "metal": ((0.20, 0.38, 0.30), "brushed")},
    "Japanese": {"floor": ((0.60, 0.66, 0.38), "tatami"), "wall": ((0.94, 0.91, 0.83), "shoji"),
                 "ceiling": ((0.42, 0.29, 0.18), "planks"), "wood": ((0.80, 0.64, 0.44), "grain"),
                 "fabric": ((0.18, 0.24, 0.46), "stripes"), "metal": ((0.72, 0.42, 0.25), "brushed")},
    "industrial": {"floor": ((0.50, 0.50, 0.49), "concrete"), "wall": ((0.62, 0.30, 0.21), "brick"),
                   "ceiling": ((0.36, 0.37, 0.40), "concrete"), "wood": ((0.33, 0.22, 0.14), "planks"),
                   "fabric": ((0.40, 0.42, 0.22), "leather"), "metal": ((0.14, 0.14, 0.15), "brushed")},
    "Scandinavian": {"floor": ((0.86, 0.73, 0.55), "planks"), "wall": ((0.70, 0.79, 0.88), "plaster"),
                     "ceiling": ((0.97, 0.97, 0.96), "plaster"), "wood": ((0.93, 0.86, 0.73), "grain"),
                     "fabric": ((0.60, 0.70, 0.60), "weave"), "metal": ((0.80, 0.64, 0.30), "smooth")},
}

# style -> class -> (roughness, metallic), both in [0, 1] as glTF's metallic-roughness model has them: lacquer
# and polished brass are glossy, paper, plaster and brick matte; the metal class is metal in every style.
STYLE_SURFACES: dict[str, dict[str, tuple[float, float]]] = {
    "Chinese": {"floor": (0.45, 0.0), "wall": (0.9, 0.0), "ceiling": (0.85, 0.0), "wood": (0.2, 0.0),
                "fabric": (0.7, 0.0), "metal": (0.35, 1.0)},
    "Japanese": {"floor": (0.9, 0.0), "wall": (0.95, 0.0), "ceiling": (0.6, 0.0), "wood": (0.55, 0.0),
                 "fabric": (0.85, 0.0), "metal": (0.4, 1.0)},
    "industrial": {"floor": (0.8, 0.0), "wall": (0.95, 0.0), "ceiling": (0.85, 0.0), "wood": (0.65, 0.0),
                   "fabric": (0.45, 0.0), "metal": (0.3, 1.0)},
    "Scandinavian": {"floor": (0.5, 0.0), "wall": (0.9, 0.0), "ceiling": (0.95, 0.0), "wood": (0.6, 0.0),
                     "fabric": (0.9, 0.0), "metal": (0.2, 1.0)},
}

_FABRIC = ("bed", "sofa", "armchair", "couch", "ottoman", "cushion", "pillow", "mattress", "bench")
_METAL = ("lamp", "light", "fridge", "refrigerator", "oven", "stove", "sink", "radiator", "chandelier")


def category_class(category: str) -> str:
    """The material class of a furniture category ("double bed" -> fabric, "table lamp" -> metal)."""
    c = category.lower()
    if any(w in c for w in _FABRIC):
        return "fabric"
    if any(w in c for w in _METAL):
        return "metal"
    return "wood"


# (..., 3) unit normals (Y up) of room-frame texels -> (...) index into FRAME_CLASSES: the PBR step's split of the
# frame into parts (intrinsics/consensus.py), so the training data and the step's parts are one split
frame_class = frame_parts


# -- noise ---------------------------------------------------------------------------------------------------
def _hash(*ints: torch.Tensor, salt: int = 0) -> torch.Tensor:
    """Deterministic pseudo-random values in [0, 1) from integer lattice coordinates."""
    h = torch.full_like(ints[0], salt * 1013 + 7, dtype=torch.int64)
    for k, i in enumerate(ints):
        h = (h * 6364136223846793005 + i.long() * (2654435761 + 97 * k) + 1442695040888963407) & 0xFFFFFFFF
        h = h ^ (h >> 15)
    h = (h * 2246822519) & 0xFFFFFFFF
    h = h ^ (h >> 13)
    return (h & 0xFFFFFF).float() / float(1 << 24)


def value_noise(u: torch.Tensor, v: torch.Tensor, salt: int = 0) -> torch.Tensor:
    """Smooth 2D value noise in [0, 1] with unit lattice spacing."""
    iu, iv = torch.floor(u), torch.floor(v)
    fu, fv = u - iu, v - iv
    su, sv = fu * fu * (3 - 2 * fu), fv * fv * (3 - 2 * fv)
    a, b = _hash(iu, iv, salt=salt), _hash(iu + 1, iv, salt=salt)
    c, d = _hash(iu, iv + 1, salt=salt), _hash(iu + 1, iv + 1, salt=salt)
    return (a * (1 - su) + b * su) * (1 - sv) + (c * (1 - su) + d * su) * sv


def _line(x: torch.Tensor, period: float, width: float) -> torch.Tensor:
    """1 on a line of `width` (metres) every `period` metres along x, 0 elsewhere, softened over 2 mm."""
    f = torch.remainder(x, period)
    dist = torch.minimum(f, period - f)
    return (1 - ((dist - width / 2) / 0.002).clamp(0, 1))


def plane_coords(pos: torch.Tensor, normal: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(u, v) metres in the plane of the dominant normal axis: (x, z) for floors/ceilings, (along wall, y)
    for walls (x for walls facing z, z for walls facing x)."""
    ax = normal.abs().argmax(-1)
    x, y, z = pos.unbind(-1)
    u = torch.where(ax == 1, x, torch.where(ax == 0, z, x))
    v = torch.where(ax == 1, z, y)
    return u, v


# -- patterns: each returns a brightness factor around 1 (and may tint) ----------------------------------------
def _pattern(name: str, u: torch.Tensor, v: torch.Tensor, p: dict) -> torch.Tensor:
    """(N,) brightness factors for pattern `name` at plane coordinates (u, v) metres; p: per-room parameters."""
    if name == "planks":
        w = p["plank_w"]
        uu, vv = (u, v) if p["plank_dir"] == 0 else (v, u)
        row = torch.floor(vv / w)
        off = _hash(row, salt=3) * p["plank_l"]
        col = torch.floor((uu + off) / p["plank_l"])
        jitter = (_hash(row, col, salt=5) - 0.5) * 0.25
        grain = 0.06 * torch.sin(2 * math.pi * (vv / w * 3 + 0.6 * value_noise(uu * 2, vv * 8, 11)))
        seam = torch.maximum(_line(vv, w, 0.006), _line(uu + off, p["plank_l"], 0.006))
        return (1 + jitter + grain) * (1 - 0.55 * seam)
    if name == "tatami":
        m = torch.maximum(_line(u, 0.9, 0.03), _line(v, 1.8, 0.03))
        weave = 0.08 * torch.sin(2 * math.pi * v / 0.02)
        return (1 + weave) * (1 - 0.5 * m)
    if name == "shoji":
        grid = torch.maximum(_line(u, p["shoji"], 0.025), _line(v, p["shoji"] * 1.4, 0.025))
        return 1 - 0.72 * grid
    if name == "brick":
        bh, bl = 0.075, 0.25
        row = torch.floor(v / bh)
        shift = torch.remainder(row, 2) * bl / 2
        mortar = torch.maximum(_line(v, bh, 0.012), _line(u + shift, bl, 0.012))
        col = torch.floor((u + shift) / bl)
        jitter = (_hash(row, col, salt=7) - 0.5) * 0.3
        return (1 + jitter) * (1 - mortar) + mortar * 1.45
    if name == "concrete":
        n = 0.6 * value_noise(u * 2, v * 2, 13) + 0.4 * value_noise(u * 9, v * 9, 17)
        joints = torch.maximum(_line(u, 1.2, 0.01), _line(v, 1.2, 0.01))
        return (0.82 + 0.36 * n) * (1 - 0.35 * joints)
    if name == "plaster":
        return 0.94 + 0.12 * value_noise(u * 6, v * 6, 19)
    if name == "lacquer":
        panel = torch.maximum(_line(u, 0.35, 0.012), _line(v, 0.35, 0.012))
        return (0.95 + 0.1 * value_noise(u * 3, v * 3, 23)) * (1 - 0.45 * panel)
    if name == "grain":
        g = torch.sin(2 * math.pi * (u / 0.035 + 2.0 * value_noise(u * 3, v * 1.5, 29)))
        return 1 + 0.1 * g - 0.25 * _line(v, 0.4, 0.008)
    if name == "brocade":
        cu, cv = torch.remainder(u, 0.12) - 0.06, torch.remainder(v, 0.12) - 0.06
        dot = ((cu * cu + cv * cv).sqrt() < 0.03).float()
        return 1 - 0.35 * dot
    if name == "stripes":
        return 1 + 0.9 * _line(v, 0.12, 0.04) + 0.9 * _line(u, 0.12, 0.01) * 0.3
    if name == "leather":
        n = value_noise(u * 40, v * 40, 31)
        seam = torch.maximum(_line(u, 0.3, 0.006), _line(v, 0.3, 0.006))
        return (0.9 + 0.2 * n) * (1 - 0.45 * seam)
    if name == "weave":
        check = torch.maximum(_line(u, 0.16, 0.05), _line(v, 0.16, 0.05))
        return 1 - 0.28 * check
    if name == "brushed":
        return 0.9 + 0.2 * value_noise(u * 80, v * 2, 37) - 0.4 * _line(v, 0.15, 0.008)
    if name == "smooth":
        return 0.96 + 0.06 * value_noise(u * 4, v * 4, 41)
    raise ValueError(f"unknown pattern {name}")


def room_params(seed: int) -> dict:
    """Per-room pattern parameters (plank width and direction, shoji grid, skirting height)."""
    g = torch.Generator().manual_seed(seed)
    r = torch.rand(4, generator=g).tolist()
    return {"plank_w": 0.11 + 0.08 * r[0], "plank_l": 1.2 + 0.8 * r[1], "plank_dir": int(r[2] < 0.5),
            "shoji": 0.25 + 0.1 * r[3]}


def shade(style: str, cls: str, pos: torch.Tensor, normal: torch.Tensor, params: dict) -> torch.Tensor:
    """(N, 3) sRGB colours in [0, 1] of material class `cls` of `style` at N surface points.

    pos: (N, 3) world metres; normal: (N, 3) unit normals; params: `room_params`.
    """
    base, pattern = STYLE_MATERIALS[style][cls]
    u, v = plane_coords(pos, normal)
    f = _pattern(pattern, u, v, params)
    col = torch.tensor(base, dtype=pos.dtype, device=pos.device)[None] * f[:, None]
    return col.clamp(0, 1)


def surface(style: str, cls: str) -> tuple[float, float]:
    """A class's (roughness, metallic) in a style."""
    return STYLE_SURFACES[style][cls]


def palette(style: str, cls: str) -> tuple[float, float, float]:
    """A class's base colour in a style (sRGB [0, 1])."""
    return STYLE_MATERIALS[style][cls][0]
