"""Errors that reach a user as one line on stderr (the CLI prints ``str(err)`` and exits non-zero)."""


class RoomPainterError(Exception):
    """Base class: the message names the file or object and what is wrong with it."""

    exit_code = 2


class InputError(RoomPainterError):
    """What the user gave is wrong (a file, a value, a run folder to edit): rerunning cannot help until it
    changes, so a batch records it as bad input and does not retry it."""


class ConfigError(InputError):
    pass


class SceneError(InputError):
    pass


class RenderError(RoomPainterError):
    pass


class ModelError(RoomPainterError):
    pass


class DamagedFileError(RoomPainterError):
    """A file RoomPainter wrote earlier is truncated or garbage (a run killed mid-write on another tool, a
    full disk): the message names it."""
