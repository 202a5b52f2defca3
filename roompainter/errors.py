"""Errors that reach a user as one line on stderr (the CLI prints ``str(err)`` and exits non-zero)."""


class RoomPainterError(Exception):
    """Base class: the message names the file or object and what is wrong with it."""

    exit_code = 2


class ConfigError(RoomPainterError):
    pass


class SceneError(RoomPainterError):
    pass


class RenderError(RoomPainterError):
    pass


class ModelError(RoomPainterError):
    pass


class DamagedFileError(RoomPainterError):
    """A file RoomPainter wrote earlier is truncated or garbage (a run killed mid-write on another tool, a
    full disk): the message names it."""
