"""A job's upload: the multipart body read as it streams in, under a size limit, and the scene placed in the job's
folder (a GLB, a glTF with its data embedded, or a zip of OBJ + MTL + textures, unpacked inside the folder only).

    form = await receive(request.stream(), content_type, spool_folder, limit_bytes)   # Form, or UploadRefused
    scene = place(form.scene, job_folder / "scene", max_unpacked_bytes)                # the scene file to paint

Nothing of a refused upload stays on disk: the part being received is removed, and an archive is checked whole
(names, links, sizes) before its first file is written.
"""
from __future__ import annotations

import json
import os
import shutil
import stat
import zipfile
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from python_multipart.multipart import MultipartParser, parse_options_header

from ..files import PARTIAL_SUFFIX

# The most bytes the `options` field (a JSON object) may have, and the most files an archive may hold.
MAX_OPTIONS_BYTES = 64 * 1024
MAX_ARCHIVE_FILES = 10_000
# Scene files an archive may hold (exactly one of them is the scene).
ARCHIVE_SCENES = (".obj", ".glb", ".gltf", ".ply")


class UploadRefused(Exception):
    """An upload the server refuses: `status` is the HTTP status (400, 413), the message one line."""

    def __init__(self, status: int, message: str):
        super().__init__(message)
        self.status = status


@dataclass
class Form:
    scene: Path                  # the scene part's bytes, in the spool folder
    options: dict                # the options part's JSON object ({} when absent)


def _field_name(headers: dict) -> str | None:
    disp = headers.get(b"content-disposition")
    if disp is None:
        return None
    _, params = parse_options_header(disp)
    name = params.get(b"name")
    return name.decode("utf-8", "replace") if name is not None else None


async def receive(stream, content_type: str, spool: Path, limit: int) -> Form:
    """Read a multipart/form-data body with the fields `scene` (a file) and `options` (JSON) from `stream` (an
    async iterator of byte chunks), counting its bytes as they come: past `limit` bytes in all, or past
    MAX_OPTIONS_BYTES of options, it stops reading and raises UploadRefused(413) with the spooled part removed.
    Raises UploadRefused(400) for a body that is not such a form."""
    ctype, params = parse_options_header(content_type or "")
    if ctype != b"multipart/form-data" or not params.get(b"boundary"):
        raise UploadRefused(400, "the body must be multipart/form-data with the fields 'scene' and 'options'")
    spool.mkdir(parents=True, exist_ok=True)
    target = spool / f".{os.urandom(8).hex()}{PARTIAL_SUFFIX}"
    state = {"name": None, "headers": {}, "field": b"", "value": b"", "file": None, "scene": False,
             "options": bytearray(), "too_big": False}

    def on_header_field(data, start, end):
        state["field"] += data[start:end]

    def on_header_value(data, start, end):
        state["value"] += data[start:end]

    def on_header_end():
        state["headers"][state["field"].lower()] = state["value"]
        state["field"] = state["value"] = b""

    def on_headers_finished():
        state["name"] = _field_name(state["headers"])
        state["headers"] = {}
        if state["name"] == "scene":
            if state["scene"]:
                raise UploadRefused(400, "the form has more than one 'scene' field")
            state["scene"] = True
            state["file"] = open(target, "wb")

    def on_part_data(data, start, end):
        if state["name"] == "scene":
            state["file"].write(data[start:end])
        elif state["name"] == "options":
            state["options"] += data[start:end]
            if len(state["options"]) > MAX_OPTIONS_BYTES:
                state["too_big"] = True

    def on_part_end():
        if state["file"] is not None:
            state["file"].close()
            state["file"] = None
        state["name"] = None

    parser = MultipartParser(params[b"boundary"], {
        "on_header_field": on_header_field, "on_header_value": on_header_value, "on_header_end": on_header_end,
        "on_headers_finished": on_headers_finished, "on_part_data": on_part_data, "on_part_end": on_part_end})
    received = 0
    try:
        async for chunk in stream:
            received += len(chunk)
            if received > limit:
                raise UploadRefused(413, f"the upload is larger than the server's limit of {limit / 2**20:g} MB "
                                         f"(--max-upload-mb)")
            parser.write(chunk)
            if state["too_big"]:
                raise UploadRefused(413, f"the options field is larger than {MAX_OPTIONS_BYTES} bytes")
        parser.finalize()
        if not state["scene"]:
            raise UploadRefused(400, "the form has no 'scene' field (the scene file)")
        try:
            options = json.loads(bytes(state["options"]).decode("utf-8")) if state["options"].strip() else {}
        except (UnicodeDecodeError, ValueError) as e:
            raise UploadRefused(400, f"options: not a JSON object ({e})") from None
        if not isinstance(options, dict):
            raise UploadRefused(400, "options: must be a JSON object")
        return Form(target, options)
    except UploadRefused:
        _drop(state, target)
        raise
    except Exception as e:  # noqa: BLE001 - a malformed body (the parser's errors) is the client's: a 400
        _drop(state, target)
        raise UploadRefused(400, f"the body is not a well-formed multipart form ({type(e).__name__})") from None


def _drop(state: dict, target: Path) -> None:
    if state["file"] is not None:
        state["file"].close()
    target.unlink(missing_ok=True)


def sniff(path: Path) -> str:
    """The kind of an uploaded scene from its first bytes: "glb", "gltf" (a JSON object with an "asset") or
    "zip"; UploadRefused(400) for anything else."""
    with open(path, "rb") as f:
        head = f.read(4)
    if head == b"glTF":
        return "glb"
    if head == b"PK\x03\x04":
        return "zip"
    try:
        tree = json.loads(path.read_bytes().decode("utf-8-sig"))
    except (UnicodeDecodeError, ValueError):
        tree = None
    if isinstance(tree, dict) and isinstance(tree.get("asset"), dict):
        return "gltf"
    raise UploadRefused(400, "scene: not a GLB, a glTF (JSON) or a zip archive (judged from its bytes)")


def place(upload: Path, folder: Path, max_unpacked: int) -> Path:
    """Move (or, for a zip, unpack) the uploaded scene into `folder` and return the scene file to paint."""
    kind = sniff(upload)
    folder.mkdir(parents=True, exist_ok=True)
    if kind != "zip":
        dest = folder / f"scene.{kind}"
        shutil.move(str(upload), dest)
        return dest
    try:
        return unpack(upload, folder, max_unpacked)
    finally:
        upload.unlink(missing_ok=True)


def _member_path(name: str) -> PurePosixPath | None:
    """An archive member's relative path, or None where it could leave the folder ("..", absolute, a drive,
    a backslash, a NUL)."""
    if not name or "\\" in name or "\x00" in name or name.startswith("/") or (len(name) > 1 and name[1] == ":"):
        return None
    p = PurePosixPath(name)
    if any(part in ("..", "") for part in p.parts):
        return None
    return p


def unpack(archive: Path, folder: Path, max_unpacked: int) -> Path:
    """Unpack a zip of a scene into `folder` after checking every member: no path that leaves the folder, no
    links or special files, at most MAX_ARCHIVE_FILES files and `max_unpacked` bytes (counted as they are
    written too, whatever the archive says); exactly one scene file (ARCHIVE_SCENES), which is returned."""
    try:
        zf = zipfile.ZipFile(archive)
    except (zipfile.BadZipFile, OSError) as e:
        raise UploadRefused(400, f"scene: not a readable zip archive ({e})") from None
    with zf:
        infos = [i for i in zf.infolist() if not i.is_dir()]
        if len(infos) > MAX_ARCHIVE_FILES:
            raise UploadRefused(400, f"scene: the archive holds more than {MAX_ARCHIVE_FILES} files")
        total = 0
        for i in infos:
            if _member_path(i.filename) is None:
                raise UploadRefused(400, f"scene: the archive's member '{i.filename}' would land outside the job's "
                                         f"folder")
            mode = i.external_attr >> 16
            if mode and not (stat.S_ISREG(mode) or stat.S_IFMT(mode) == 0):
                raise UploadRefused(400, f"scene: the archive's member '{i.filename}' is a link or special file")
            total += i.file_size
        if total > max_unpacked:
            raise UploadRefused(413, f"scene: the archive unpacks to {total / 2**20:.0f} MB, more than the limit of "
                                     f"{max_unpacked / 2**20:g} MB")
        scenes = [i for i in infos if PurePosixPath(i.filename).suffix.lower() in ARCHIVE_SCENES
                  and not i.filename.startswith("__MACOSX/")]
        if len(scenes) != 1:
            raise UploadRefused(400, f"scene: the archive must hold exactly one scene file "
                                     f"({', '.join(ARCHIVE_SCENES)}); it holds {len(scenes)}")
        written = 0
        base = folder.resolve()
        for i in infos:
            dest = base.joinpath(*_member_path(i.filename).parts)
            dest.parent.mkdir(parents=True, exist_ok=True)
            with zf.open(i) as src, open(dest, "wb") as out:
                while chunk := src.read(1 << 20):
                    written += len(chunk)
                    if written > max_unpacked:
                        raise UploadRefused(413, f"scene: the archive unpacks to more than "
                                                 f"{max_unpacked / 2**20:g} MB")
                    out.write(chunk)
        return base.joinpath(*_member_path(scenes[0].filename).parts)
