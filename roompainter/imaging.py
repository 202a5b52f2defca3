"""Pictures for people: buffer visualisations, PNG writing, labelled contact sheets, and reading the pictures
people give (reference images)."""
from __future__ import annotations

import colorsys
import io
import re
import textwrap
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from .errors import InputError
from .files import atomic_write

# The largest picture read as a reference image: its pixels are only averaged down to the encoder's few hundred,
# so a larger one is a mistake (or a decompression bomb), told rather than decoded.
MAX_IMAGE_PIXELS = 64_000_000
# zlib level of the PNGs a run writes: 1 encodes about 3x faster than Pillow's default 6 for files 10-20% larger;
# a run writes some 70 pictures (views, sheets, textures), and at 6 their encoding took a tenth of a fast run.
PNG_LEVEL = 1


def to_uint8(img: np.ndarray) -> np.ndarray:
    """Float image in [0, 1] (H, W[, C]) -> uint8."""
    return (np.clip(np.nan_to_num(np.asarray(img, dtype=np.float32)), 0, 1) * 255 + 0.5).astype(np.uint8)


def save_png(path: str | Path, img: np.ndarray) -> None:
    """Write (H, W), (H, W, 3) or (H, W, 4), float in [0, 1] or uint8, atomically."""
    a = np.asarray(img)
    if a.dtype != np.uint8:
        a = to_uint8(a)
    buf = io.BytesIO()
    Image.fromarray(a).save(buf, format="PNG", compress_level=PNG_LEVEL)
    atomic_write(Path(path), buf.getvalue())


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


def _wrap(text: str, width_px: int, char_px: int = 6) -> list[str]:
    return textwrap.wrap(text, max(8, width_px // char_px)) or [""]


def contact_sheet(rows: list[list[np.ndarray]], row_labels: list[str], col_labels: list[str],
                  title: str = "", cell: int = 192, cell_labels: list[list[str]] | None = None) -> np.ndarray:
    """A labelled grid: rows[r][c] is an image (any size, float [0,1] or uint8, grey or RGB).

    Returns (H, W, 3) uint8: the title (wrapped to the sheet's width), column labels across the top, row
    labels on the left and, with `cell_labels[r][c]`, a label above every cell (for sheets whose rows are
    not alike, e.g. views 0-4 and 5-9).
    """
    font = ImageFont.load_default()
    lw = max([len(s) for s in row_labels] + [4]) * 7 + 12
    nr, nc = len(rows), max(len(r) for r in rows)
    width = lw + nc * (cell + 4) + 4
    title_lines = _wrap(title, width - 12) if title else []
    th = 14 * len(title_lines) + 8 if title else 0
    ch = 18 if any(col_labels[:nc]) else 2
    lh = 14 if cell_labels else 0                   # label strip above each cell
    sheet = Image.new("RGB", (width, th + ch + nr * (cell + lh + 4) + 4), (32, 32, 32))
    d = ImageDraw.Draw(sheet)
    for i, line in enumerate(title_lines):
        d.text((6, 5 + 14 * i), line, fill=(240, 240, 240), font=font)
    for c, lab in enumerate(col_labels[:nc]):
        d.text((lw + c * (cell + 4) + 4, th + 3), lab, fill=(220, 220, 220), font=font)
    for r, row in enumerate(rows):
        y = th + ch + r * (cell + lh + 4) + 2
        d.text((6, y + lh + cell // 2 - 6), row_labels[r] if r < len(row_labels) else "", fill=(220, 220, 220),
               font=font)
        for c, img in enumerate(row):
            x = lw + c * (cell + 4) + 2
            if cell_labels and r < len(cell_labels) and c < len(cell_labels[r]):
                d.text((x + 2, y), cell_labels[r][c], fill=(230, 230, 120), font=font)
            a = np.asarray(img)
            if a.dtype != np.uint8:
                a = to_uint8(a)
            if a.ndim == 2:
                a = np.repeat(a[..., None], 3, -1)
            im = Image.fromarray(a[..., :3]).resize((cell, cell), Image.NEAREST)
            sheet.paste(im, (x, y + lh))
    return np.asarray(sheet)


def views_sheet(control: np.ndarray, images: np.ndarray, rendered: np.ndarray, title: str,
                known: np.ndarray | None = None, cell: int = 160) -> np.ndarray:
    """One row per view of a sampling stage: its depth control image, the painted mask P it started from
    (stage 2), its final image, and the merged texture rendered back into it (the pair whose difference is
    the consistency RMSE).

    Args:
        control: (N, 3, H, W) or (N, H, W) depth conditioning in [0, 1]; images, rendered: (N, H, W, 3) in
            [0, 1]; known: (N, H, W) painted coverage in [0, 1], or None (stage 1).
    """
    ctl = control[:, 0] if control.ndim == 4 else control
    rows = []
    for n in range(len(images)):
        row = [ctl[n]] + ([known[n]] if known is not None else []) + [images[n], rendered[n]]
        rows.append(row)
    cols = ["depth control"] + (["painted mask P"] if known is not None else []) + ["final image",
                                                                                    "texture rendered back"]
    return contact_sheet(rows, [f"view {n}" for n in range(len(images))], cols, title=title, cell=cell)


def read_image(path: str | Path, what: str = "--reference") -> np.ndarray:
    """A picture file as (H, W, 3) uint8 sRGB, row 0 at the top, or InputError in one line naming `what` and
    the file. Any format Pillow reads; an animated image gives its first frame; 16-bit images are scaled to 8
    bits (not clipped); alpha is composited over white; more than MAX_IMAGE_PIXELS is refused before decoding."""
    p = Path(path)
    if not p.is_file():
        raise InputError(f"{what} {p}: no such file" if not p.exists() else f"{what} {p}: not a file")
    try:
        with Image.open(p) as im:
            w, h = im.size
            if w * h > MAX_IMAGE_PIXELS:
                raise InputError(f"{what} {p}: {w} x {h} pixels is more than a reference image needs (at most "
                                 f"{MAX_IMAGE_PIXELS // 1_000_000} megapixels); scale it down")
            if getattr(im, "n_frames", 1) > 1:
                im.seek(0)
            im.load()
            return _rgb8(im)
    except InputError:
        raise
    except Image.DecompressionBombError as e:     # Pillow's own guard, past twice its limit: the same refusal
        n = re.search(r"\((\d+) pixels\)", str(e))
        raise InputError(f"{what} {p}: {int(n.group(1)) / 1e6 if n else 'too many '}"
                         f"{' megapixels' if n else 'pixels'} is more than a reference image needs (at most "
                         f"{MAX_IMAGE_PIXELS // 1_000_000} megapixels); scale it down") from None
    except (OSError, ValueError, SyntaxError) as e:
        raise InputError(f"{what} {p}: not an image RoomPainter can read ({str(e).splitlines()[0][:120]})") from None


def _rgb8(im: Image.Image) -> np.ndarray:
    """A loaded Pillow image of any mode as (H, W, 3) uint8."""
    if im.mode in ("I;16", "I;16B", "I;16L", "I;16N", "I"):
        a = np.asarray(im, dtype=np.float64)
        top = 65535.0 if im.mode.startswith("I;16") or a.max() > 255 else 255.0
        g = np.clip(a / top * 255 + 0.5, 0, 255).astype(np.uint8)
        return np.repeat(g[..., None], 3, -1)
    if im.mode == "F":
        g = np.clip(np.asarray(im, dtype=np.float64) * 255 + 0.5, 0, 255).astype(np.uint8)
        return np.repeat(g[..., None], 3, -1)
    if im.mode in ("RGBA", "LA", "PA") or (im.mode == "P" and "transparency" in im.info):
        rgba = np.asarray(im.convert("RGBA"), dtype=np.float32) / 255
        rgb = rgba[..., :3] * rgba[..., 3:] + (1 - rgba[..., 3:])
        return (rgb * 255 + 0.5).astype(np.uint8)
    return np.ascontiguousarray(np.asarray(im.convert("RGB"), dtype=np.uint8))
