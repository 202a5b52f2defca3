"""What both CLIs share: scene arguments, config overrides, logging and the one-line error contract."""
from __future__ import annotations

import argparse
import logging
import math
import os
import sys
from collections.abc import Callable

from ..config import Config
from ..errors import RoomPainterError
from ..files import printable
from ..paint_options import apply_flags
from ..scene import load_scene

log = logging.getLogger("roompainter")


class Parser(argparse.ArgumentParser):
    """argparse with the CLIs' error contract: a bad option is one line on stderr (no usage block) and
    exit code 2."""

    def error(self, message: str):
        self.exit(2, f"error: {self.prog}: {message} (see {self.prog} --help)\n")


def add_scene_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("scene", nargs="?", default=None,
                   help="scene file (.glb .gltf .obj .ply, or a 3D-FRONT house .json); default: the sample room")
    p.add_argument("--up", choices=["auto", "y", "z"], default=None, help="the file's up axis (default: detect)")
    p.add_argument("--scale", type=positive_float, default=None,
                   help="multiply coordinates (e.g. 0.01 for centimetres)")
    p.add_argument("--split-components", action="store_true",
                   help="split a single mesh into connected components")
    p.add_argument("--room", default=None,
                   help="3D-FRONT room instance id (paint: 'all' paints every room, each as its own run)")
    p.add_argument("--future-dir", default=None, help="3D-FUTURE models folder (<jid>/raw_model.obj)")


def positive_int(text: str) -> int:
    """argparse type: a whole number of at least 1."""
    return _int_at_least(text, 1)


def nonnegative_int(text: str) -> int:
    """argparse type: a whole number of at least 0."""
    return _int_at_least(text, 0)


def positive_float(text: str) -> float:
    """argparse type: a finite number above 0."""
    return _float(text, lambda v: v > 0, "above 0")


def nonnegative_float(text: str) -> float:
    """argparse type: a finite number of at least 0."""
    return _float(text, lambda v: v >= 0, "of at least 0")


def _float(text: str, ok, what: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number") from None
    if not (ok(v) and math.isfinite(v)):
        raise argparse.ArgumentTypeError(f"must be a finite number {what} (got {text})")
    return v


# The largest image or texture side the CLIs accept: GL's limit on llvmpipe and most GPUs is 16384, and a
# 8192^2 view already holds 2.7 GB of G-buffers.
MAX_SIDE = 8192


def image_side(text: str) -> int:
    """argparse type: an image or texture side in pixels, 8 .. MAX_SIDE."""
    v = _int_at_least(text, 8)
    if v > MAX_SIDE:
        raise argparse.ArgumentTypeError(f"must be at most {MAX_SIDE} (got {v})")
    return v


def _int_at_least(text: str, lo: int) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
    if v < lo:
        raise argparse.ArgumentTypeError(f"must be at least {lo} (got {v})")
    return v


def add_config_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--config", default=None, help="config file (.json or .toml), any subset of keys")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a config value, e.g. --set rigs.global_.views=8 (repeatable)")


def build_config(args: argparse.Namespace) -> Config:
    cfg = Config.load(args.config) if getattr(args, "config", None) else Config()
    cfg.override(getattr(args, "overrides", []) or [])
    apply_flags(cfg, [("scene.up", getattr(args, "up", None), "--up"),
                      ("scene.scale", getattr(args, "scale", None), "--scale"),
                      ("scene.split_components", True if getattr(args, "split_components", False) else None,
                       "--split-components")])
    return cfg.validate()


def load_scene_from_args(args: argparse.Namespace, cfg: Config):
    scene = load_scene(args.scene, cfg.scene, room=getattr(args, "room", None),
                       future_dir=getattr(args, "future_dir", None))
    for w in scene.warnings:
        log.warning("%s", w)
    return scene


def setup_logging(quiet: bool = False) -> None:
    logging.basicConfig(format="roompainter: %(message)s", level=logging.ERROR if quiet else logging.INFO,
                        stream=sys.stderr)


def run_cli(fn: Callable[[], int]) -> int:
    """Run a CLI body: RoomPainterError and bad input become one stderr line and a non-zero exit."""
    try:
        return fn() or 0
    except RoomPainterError as e:
        print(f"error: {printable(str(e))}", file=sys.stderr)   # a name from a file cannot drive the terminal
        return e.exit_code
    except KeyboardInterrupt:
        print("interrupted; finished work is kept in the run folder", file=sys.stderr)
        return 130
    except BrokenPipeError:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    except MemoryError:
        print("error: out of memory; lower --res or atlas.max_size", file=sys.stderr)
        return 3


def cli_main(build_parser: Callable[[], argparse.ArgumentParser], argv: list[str] | None) -> int:
    args = build_parser().parse_args(argv)
    return run_cli(lambda: args.func(args))
