"""File helpers every layer shares: slugs for file names, safe names for text formats, atomic writes.

They sit below the whole data flow (scene loading, export, sampling, the pipeline and batch all use them),
so that no layer reaches up into the orchestrator for them.
"""
from __future__ import annotations

import errno
import hashlib
import json
import os
import re
import stat
import tempfile
import zipfile
from pathlib import Path

import numpy as np
from PIL import Image, UnidentifiedImageError

from .errors import DamagedFileError, InputError

# What a run writes while a file is on its way: `atomic_*` name their temporary files `.<random><suffix>`.
PARTIAL_SUFFIX = ".partial"


def slug(name: str) -> str:
    """A file-name-safe form of an instance name: runs of anything but letters, digits, '.', '_' and '-'
    become one '_' (never empty)."""
    return re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("_") or "instance"


def texture_name(k: int, name: str) -> str:
    """The file stem of instance k's texture, stage-2 and PBR files, GLB mesh and vertex map: 003_double_bed."""
    return f"{k:03d}_{slug(name)}"


def text_safe(name: str) -> str:
    """A name as it may appear on one line of a text format (OBJ `o`, MTL `newmtl`): control characters and
    line breaks become spaces, so a name can never start a directive of its own."""
    return re.sub(r"[\x00-\x1f\x7f\u0085\u2028\u2029]+", " ", name).strip() or "instance"


def printable(text: str) -> str:
    """`text` with control characters written as escapes (ESC as \\x1b), so a name read from a file cannot
    drive the terminal it is printed to."""
    return re.sub(r"[\x00-\x1f\x7f-\x9f\u2028\u2029]",
                  lambda m: f"\\x{ord(m.group()):02x}" if ord(m.group()) < 256 else f"\\u{ord(m.group()):04x}", text)


def bounded_slug(name: str, limit: int = 48) -> str:
    """A folder name for any text: its slug cut to `limit` characters, without leading dots, plus 8 hex of
    the text's hash, so two names never share a folder and none is too long or hidden ("Bedroom-1" ->
    "Bedroom-1-0be6d2bc")."""
    head = slug(name)[:limit].lstrip(".").strip("_-") or "room"
    return f"{head}-{hashlib.sha256(name.encode('utf-8', 'surrogatepass')).hexdigest()[:8]}"


def inside(root: Path, rel: str) -> Path | None:
    """The regular file `rel` ('/'-separated, relative) inside folder `root`, by its real path (symlinks
    resolved), or None when it is missing, not a plain file, or would lie outside `root` ("..", an absolute
    path, a backslash, a NUL, a link that leaves the folder)."""
    if not rel or "\\" in rel or "\x00" in rel or rel.startswith("/"):
        return None
    if any(p in ("", ".", "..") for p in rel.split("/")):
        return None
    try:
        base = Path(root).resolve()
        real = (base / rel).resolve(strict=True)
    except (OSError, RuntimeError, ValueError):
        return None
    return real if real.is_relative_to(base) and real.is_file() else None


def read_regular(path: Path, limit: int) -> bytes:
    """The bytes of `path` if it is a regular file of at most `limit` bytes, else OSError with a reason.

    Opened without blocking and without following a final symlink, and checked on the open descriptor, so a
    FIFO or device never hangs the read and a file swapped for a link after its path was checked is refused.
    """
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_NOFOLLOW | getattr(os, "O_CLOEXEC", 0))
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise OSError(errno.EINVAL, "not a regular file (a pipe, socket or device)")
        if st.st_size > limit:
            raise OSError(errno.EFBIG, f"{st.st_size} bytes, over the limit of {limit}")
        with os.fdopen(fd, "rb", closefd=False) as f:
            data = f.read(limit + 1)
        if len(data) > limit:
            raise OSError(errno.EFBIG, f"over the limit of {limit} bytes")
        return data
    finally:
        os.close(fd)


def writable_folder(path: str | Path, what: str = "--out") -> Path:
    """`path` as a folder this process can write into (created if missing), or a one-line InputError: it is
    a file, cannot be created, or cannot be written into."""
    root = Path(path)
    if root.exists() and not root.is_dir():
        raise InputError(f"{what} {root}: is a file, not a folder")
    try:
        root.mkdir(parents=True, exist_ok=True)
        probe = root / f".write-test-{os.getpid()}{PARTIAL_SUFFIX}"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as e:
        raise InputError(f"{what} {root}: cannot write into the folder ({e.strerror or e})") from None
    return root


def check_writable(path: str | Path, what: str = "--out") -> None:
    """Refuse, without writing anything, what `writable_folder` would refuse and can be told in advance: a
    file, a path below a file, a folder whose nearest existing parent this process may not write into
    (os.access). writable_folder's own write test stays the final word."""
    root = Path(path)
    if root.exists() and not root.is_dir():
        raise InputError(f"{what} {root}: is a file, not a folder")
    up = root.absolute()
    while not up.exists() and up.parent != up:
        up = up.parent
    if not up.is_dir():
        raise InputError(f"{what} {root}: cannot write into the folder ({os.strerror(errno.ENOTDIR)})")
    if not os.access(up, os.W_OK | os.X_OK):
        raise InputError(f"{what} {root}: cannot write into the folder ({os.strerror(errno.EACCES)})")


def _temp(path: Path):
    path.parent.mkdir(parents=True, exist_ok=True)
    return tempfile.mkstemp(dir=path.parent, prefix=".", suffix=PARTIAL_SUFFIX)


def atomic_write(path: Path, data: bytes | str) -> None:
    """Write `data` to `path` through a temporary file in the same folder and a rename: a reader (or a
    resumed run) sees the old file or the whole new one, never a part."""
    path = Path(path)
    fd, tmp = _temp(path)
    with os.fdopen(fd, "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)


def atomic_npz(path: Path, **arrays) -> None:
    """An .npz (np.load reads it), atomically (see `atomic_write`): float arrays stored as they are, the others
    deflated. Why: a texture's float32 texels deflate to about half at some 30 MB/s (3 s for a room frame's
    atlas), while masks, indices and text shrink many times at little cost."""
    path = Path(path)
    fd, tmp = _temp(path)
    with os.fdopen(fd, "wb") as f, zipfile.ZipFile(f, "w") as z:
        for name, value in arrays.items():
            a = np.asanyarray(value)
            info = zipfile.ZipInfo(name + ".npy")
            info.compress_type = zipfile.ZIP_STORED if a.dtype.kind in "fc" else zipfile.ZIP_DEFLATED
            with z.open(info, "w", force_zip64=True) as member:
                np.lib.format.write_array(member, a, allow_pickle=False)
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)


def read_json(path: Path) -> object:
    """A JSON file RoomPainter wrote; DamagedFileError naming it when it is missing, unreadable or garbage."""
    try:
        return json.loads(Path(path).read_text())
    except FileNotFoundError:
        raise DamagedFileError(f"{path}: missing") from None
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise DamagedFileError(f"{path}: unreadable or damaged JSON ({type(e).__name__})") from None


def read_npz(path: Path, keys: tuple[str, ...]) -> dict[str, np.ndarray]:
    """The named arrays of an .npz RoomPainter wrote, read whole; DamagedFileError naming the file when it is
    missing, truncated or lacks one of them."""
    try:
        with np.load(path, allow_pickle=False) as z:
            return {k: z[k] for k in keys}
    except FileNotFoundError:
        raise DamagedFileError(f"{path}: missing") from None
    except KeyError as e:
        raise DamagedFileError(f"{path}: damaged (no array {e})") from None
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as e:
        raise DamagedFileError(f"{path}: truncated or damaged ({type(e).__name__})") from None


def read_png(path: Path) -> np.ndarray:
    """(H, W, 3) uint8 of a PNG RoomPainter wrote; DamagedFileError naming it when missing or truncated."""
    try:
        with Image.open(path) as im:
            return np.asarray(im.convert("RGB"))
    except FileNotFoundError:
        raise DamagedFileError(f"{path}: missing") from None
    except (OSError, ValueError, UnidentifiedImageError, SyntaxError) as e:
        raise DamagedFileError(f"{path}: truncated or damaged image ({type(e).__name__})") from None


def folder_digest(folder: Path, pattern: str = "*", whole_below: int = 256 << 20, skip: tuple[str, ...] = ()) -> str:
    """16 hex digits that change when the files of `folder` matching `pattern` (recursively; but the relative
    paths in `skip`) change: their names, sizes and bytes where they hold less than `whole_below` bytes in all
    (a demo model's weights), else their names, sizes and modification times (reading gigabytes of SDXL-sized
    weights at every plan would take minutes). The identity of a model's weights in a run's fingerprint."""
    files = sorted(f for f in folder.rglob(pattern)
                   if f.is_file() and f.relative_to(folder).as_posix() not in skip)
    stats = tuple((f.relative_to(folder).as_posix(), f.stat().st_size, f.stat().st_mtime_ns) for f in files)
    key = (str(folder.resolve()), stats)
    if key not in _DIGESTS:           # a batch plans many runs of one model: its files are read once
        h = hashlib.sha256()
        whole = sum(size for _, size, _ in stats) < whole_below
        for f, (rel, size, mtime) in zip(files, stats):
            h.update(f"{rel}:{size}".encode())
            h.update(f.read_bytes() if whole else str(mtime).encode())
        _DIGESTS[key] = h.hexdigest()[:16]
    return _DIGESTS[key]


_DIGESTS: dict[tuple, str] = {}
