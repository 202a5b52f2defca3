"""Pictures for people: buffer visualisations, PNG writing and labelled contact sheets."""
from __future__ import annotations

import colorsys
import os
import tempfile
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont


def to_uint8(img: np.ndarray) -> np.ndarray:
    """Float image in [0, 1] (H, W[, C]) -> uint8."""
    return (np.clip(np.nan_to_num(np.asarray(img, dtype=np.float32)), 0, 1) * 255 + 0.5).astype(np.uint8)


def save_png(path: str | Path, img: np.ndarray) -> None:
    """Write (H, W), (H, W, 3) or (H, W, 4), float in [0, 1] or uint8, atomically."""
    a = np.asarray(img)
    if a.dtype != np.uint8:
        a = to_uint8(a)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".png.tmp")
    os.close(fd)
    Image.fromarray(a).save(tmp, format="PNG")
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)


def palette(k: int) -> np.ndarray:
    """(k, 3) uint8 distinct colours (golden-ratio hues), fixed per instance id."""
    return np.array([[int(255 * c) for c in colorsys.hsv_to_rgb((n * 0.61803398875) % 1.0, 0.65, 0.95)]
                     for n in range(k)], dtype=np.uint8).reshape(k, 3)


def depth_picture(depth: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """Near = white, far = dark, background black (the ControlNet convention)."""
    out = np.zeros(depth.shape, np.float32)
    if mask.any():
        inv = 1.0 / np.maximum(depth[mask], 1e-6)
        lo, hi = inv.min(), inv.max()
        out[mask] = 0.15 + 0.85 * (inv - lo) / max(hi - lo, 1e-9)
    return out


def normal_picture(normal: np.ndarray, mask: np.ndarray) -> np.ndarray:
    return np.where(mask[..., None], normal * 0.5 + 0.5, 0.0)


def instance_picture(instance: np.ndarray, k: int) -> np.ndarray:
    pal = np.concatenate([palette(max(k, 1)), [[0, 0, 0]]]).astype(np.uint8)
    return pal[np.where(instance >= 0, instance, len(pal) - 1)]


def uv_picture(uv: np.ndarray, mask: np.ndarray) -> np.ndarray:
    return np.where(mask[..., None], np.concatenate([uv, np.zeros_like(uv[..., :1])], -1), 0.0)


def contact_sheet(rows: list[list[np.ndarray]], row_labels: list[str], col_labels: list[str],
                  title: str = "", cell: int = 192) -> np.ndarray:
    """A labelled grid: rows[r][c] is an image (any size, float [0,1] or uint8, grey or RGB).

    Returns (H, W, 3) uint8 with a title line, column labels across the top and row labels on the left.
    """
    font = ImageFont.load_default()
    lw = max([len(s) for s in row_labels] + [4]) * 7 + 12
    th = 22 if title else 0
    ch = 18
    nr, nc = len(rows), max(len(r) for r in rows)
    sheet = Image.new("RGB", (lw + nc * (cell + 4) + 4, th + ch + nr * (cell + 4) + 4), (32, 32, 32))
    d = ImageDraw.Draw(sheet)
    if title:
        d.text((6, 5), title, fill=(240, 240, 240), font=font)
    for c, lab in enumerate(col_labels[:nc]):
        d.text((lw + c * (cell + 4) + 4, th + 3), lab, fill=(220, 220, 220), font=font)
    for r, row in enumerate(rows):
        y = th + ch + r * (cell + 4) + 2
        d.text((6, y + cell // 2 - 6), row_labels[r] if r < len(row_labels) else "", fill=(220, 220, 220), font=font)
        for c, img in enumerate(row):
            a = np.asarray(img)
            if a.dtype != np.uint8:
                a = to_uint8(a)
            if a.ndim == 2:
                a = np.repeat(a[..., None], 3, -1)
            im = Image.fromarray(a[..., :3]).resize((cell, cell), Image.NEAREST)
            sheet.paste(im, (lw + c * (cell + 4) + 2, y))
    return np.asarray(sheet)
