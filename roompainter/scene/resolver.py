"""The reader of the files a scene file names (an OBJ's .mtl and textures), for trimesh: inside the scene's
folder, regular files only, up to a size limit."""
from __future__ import annotations

import os

import trimesh

from ..files import read_regular
from .gltf import MAX_FILE_BYTES


class FolderResolver(trimesh.resolvers.FilePathResolver):
    """trimesh's reader of the files a scene names (an OBJ's .mtl and textures), inside the scene's folder as
    trimesh's own, but reading only regular files up to MAX_FILE_BYTES (a FIFO would block the read
    forever). What it refuses is kept in `refused`, since trimesh may swallow the error."""

    def __init__(self, source: str):
        super().__init__(source)
        self.refused: list[str] = []

    def get(self, name: str) -> bytes:
        for candidate in (name.strip(), name.strip().lstrip("/"), os.path.split(name)[-1]):
            try:
                path = self.absolute(candidate)
            except ValueError:
                continue
            if path.exists():
                try:
                    return read_regular(path, MAX_FILE_BYTES)
                except OSError as e:
                    self.refused.append(f"'{name[:120]}' {e.strerror}")
                    raise
        self.absolute(name)
        raise FileNotFoundError(name)
