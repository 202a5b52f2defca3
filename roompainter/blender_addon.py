"""The Blender add-on (roompainter/blender/, a Blender 4.2+ extension) as the zip a user installs:
`roompainter blender-addon --out roompainter-blender.zip`, then Blender's Preferences > Get Extensions >
Install from Disk.

    write_addon_zip(Path("roompainter-blender.zip"))

The zip holds the add-on's files at its top (blender_manifest.toml beside __init__.py), as Blender's own
`blender --command extension build` lays them out.
"""
from __future__ import annotations

import io
import zipfile
from pathlib import Path

from .files import atomic_write

ADDON = Path(__file__).resolve().parent / "blender"
FILES = ("blender_manifest.toml", "__init__.py", "apply.py", "client.py")


def addon_bytes() -> bytes:
    """The add-on's zip, byte for byte the same for the same files (fixed timestamps)."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        for name in FILES:
            info = zipfile.ZipInfo(name, date_time=(2025, 1, 1, 0, 0, 0))
            info.external_attr = 0o644 << 16
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, (ADDON / name).read_bytes())
    return buf.getvalue()


def write_addon_zip(out: Path) -> Path:
    out = Path(out)
    if out.suffix.lower() != ".zip":
        out = out.with_suffix(".zip") if not out.is_dir() else out / "roompainter-blender.zip"
    out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write(out, addon_bytes())
    return out
