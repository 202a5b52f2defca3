"""RoomPainter: view-integrated diffusion for consistent indoor scene texturing (CVPR 2025).

Data flow: scene -> atlas -> cameras -> G-buffers (render) -> texture space -> sampler (MVIS, MVRS) -> export.
"""
__version__ = "0.4.0"

from .config import Config  # noqa: E402
from .errors import RoomPainterError  # noqa: E402

__all__ = ["Config", "RoomPainterError", "__version__"]
