"""Which torch device a run uses: below every layer, since rendering, the models and the pipeline all ask."""
from __future__ import annotations

import torch

from .errors import RoomPainterError


def resolve_device(device: str | None) -> torch.device:
    """The torch device for a --device value ("auto": CUDA where there is one, else the CPU).

    Raises:
        RoomPainterError: one line for a name torch does not know, or a GPU this machine does not have.
    """
    if device in (None, "", "auto"):
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    try:
        dev = torch.device(device)
    except (RuntimeError, ValueError, TypeError):
        raise RoomPainterError(f"--device '{device}' is not a torch device (auto, cpu, cuda, cuda:1)") from None
    if dev.type == "cuda":
        if not torch.cuda.is_available():
            build = "" if torch.version.cuda else ", a CPU-only build"
            raise RoomPainterError(f"--device {device}: CUDA is not available here (torch {torch.__version__}"
                                   f"{build}); use --device cpu")
        if dev.index is not None and dev.index >= torch.cuda.device_count():
            raise RoomPainterError(f"--device {device}: this machine has {torch.cuda.device_count()} CUDA "
                                   f"device(s) (cuda:0 .. cuda:{torch.cuda.device_count() - 1})")
    elif dev.type != "cpu":
        raise RoomPainterError(f"--device {device}: RoomPainter runs on cpu or cuda devices")
    return dev
