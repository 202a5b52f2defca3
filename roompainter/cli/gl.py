"""`roompainter-gl`: look at what the renderer makes (info, render-buffers, roundtrip, view)."""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import torch

from ..atlas import unwrap_scene
from ..cameras import furniture_rig, global_rig, room_rig
from ..errors import RoomPainterError
from ..files import writable_folder
from ..imaging import contact_sheet, depth_picture, instance_picture, normal_picture, save_png, uv_picture
from ..render import make_rasterizer
from ..texture.roundtrip import roundtrip
from .common import (Parser, add_config_args, add_scene_args, build_config, cli_main, image_side, load_scene_from_args,
                     nonnegative_int, positive_int, setup_logging)


def _info(args) -> int:
    # the GL context is made on first use (EGL or OSMesa)
    from ..render.context import context_info, get_context

    setup_logging()

    dev = "cuda" if torch.cuda.is_available() else "cpu"
    info = context_info(get_context(dev, args.gl))
    info["torch_device"] = dev
    if args.json:
        print(json.dumps(info))
    else:
        for k, v in info.items():
            print(f"{k:>17}: {v}")
    return 0


def _rig(scene, cfg, args):
    res = args.res
    kind = args.rig or ("furniture" if args.instance else "global")
    if args.instance and kind != "furniture":
        raise RoomPainterError(f"--instance {args.instance} goes with --rig furniture, not --rig {kind}")
    draw = None   # the stage-2 rigs draw their instance alone, as stage 2 does
    if kind == "global":
        rig = global_rig(scene, cfg.rigs, res)
    elif kind == "room":
        rig = room_rig(scene, cfg.rigs, res)
        rf = scene.room_frame
        if rf is not None:
            draw = [scene.index(rf.name)]
    else:
        name = args.instance or (scene.furniture[0].name if scene.furniture else None)
        if name is None:
            raise RoomPainterError(f"{scene.source}: no furniture to aim the furniture rig at")
        try:
            inst = scene.instances[scene.index(name)]
        except KeyError:
            raise RoomPainterError(f"{scene.source}: no instance '{name}' (instances: "
                                   f"{', '.join(scene.names)})") from None
        rig = furniture_rig(scene, inst, cfg.rigs, res)
        draw = [scene.index(name)]
    if args.views:
        rig.cameras = rig.cameras[:args.views]
        rig.related = [[j for j in r if j < args.views] for r in rig.related[:args.views]]
    return rig, draw


def _render_buffers(args) -> int:
    setup_logging(args.quiet)
    cfg = build_config(args)
    out = writable_folder(args.out)
    scene = unwrap_scene(load_scene_from_args(args, cfg), cfg.atlas)
    rig, draw = _rig(scene, cfg, args)
    rast = make_rasterizer(scene, args.backend, "cpu")
    gb = rast.gbuffers(rig.cameras, draw).numpy()
    k = len(scene)
    names = np.array(scene.names)
    np.savez_compressed(out / "buffers.npz", depth=gb["depth"], normal=gb["normal"], similarity=gb["similarity"],
                        instance=gb["instance"].astype(np.int32), face=gb["face"].astype(np.int32),
                        uv=gb["uv"], mask=gb["mask"].astype(bool), instance_names=names,
                        eye=np.stack([c.eye for c in rig.cameras]).astype(np.float32),
                        target=np.stack([c.target for c in rig.cameras]).astype(np.float32),
                        fov_y=np.array([c.fov_y for c in rig.cameras], np.float32))
    rows, labels = [], []
    for n in range(len(rig)):
        m = gb["mask"][n]
        pics = {"depth": depth_picture(gb["depth"][n], m), "normal": normal_picture(gb["normal"][n], m),
                "similarity": gb["similarity"][n], "instance": instance_picture(gb["instance"][n], k),
                "uv": uv_picture(gb["uv"][n], m), "mask": m.astype(np.float32)}
        for key, pic in pics.items():
            save_png(out / f"view{n:02d}_{key}.png", pic)
        rows.append(list(pics.values()))
        labels.append(f"view {n}")
    title = (f"{Path(scene.source).name if scene.source != 'sample' else 'sample room'}: {rig.name} rig, "
             f"{len(rig)} views, {args.res}px, backend {args.backend}")
    save_png(out / "contact.png", contact_sheet(rows, labels, ["depth", "normal", "similarity", "instance",
                                                               "uv", "mask"], title=title))
    if not args.quiet:
        print(f"wrote {len(rig)} views to {out} (buffers.npz, contact.png, view*_*.png)")
    return 0


def _roundtrip(args) -> int:
    setup_logging(args.quiet or args.json)
    cfg = build_config(args)
    scene = load_scene_from_args(args, cfg)
    res = roundtrip(scene, cfg, res=args.res, texture_size=args.texture_size, backend=args.backend)
    if args.json:
        print(json.dumps(res))
    else:
        print(f"round trip on {res['views']} views at {res['res']} px, textures {res['texture_size']}^2 "
              f"({res['backend']}):")
        print(f"  mean abs error over painted texels: {res['mae']:.5f} (1/255 = {1 / 255:.5f})")
        print(f"  painted: {100 * res['painted_fraction']:.1f}% of valid texels")
        print(f"  painted but hidden from every view: {res['hidden_painted']} (must be 0)")
    return 0 if res["hidden_painted"] == 0 else 1


def _view(args) -> int:
    # the window viewer loads glfw (the viewer extra, a display)
    from ..viewer import run_viewer

    setup_logging()
    return run_viewer(args)


def build_parser() -> argparse.ArgumentParser:
    ap = Parser(prog="roompainter-gl", description="Debug the GL renderer and its buffers.")
    sub = ap.add_subparsers(dest="command", required=True)

    p = sub.add_parser("info", help="GL platform, vendor, renderer, version, device and max texture size")
    p.add_argument("--json", action="store_true")
    p.add_argument("--gl", choices=["auto", "egl", "osmesa"], default=None,
                   help="OpenGL platform (default: $ROOMPAINTER_GL, else auto: EGL, then OSMesa)")
    p.set_defaults(func=_info)

    p = sub.add_parser("render-buffers", help="render G-buffers of a rig to PNGs, contact.png and buffers.npz")
    add_scene_args(p)
    add_config_args(p)
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--rig", choices=["global", "room", "furniture"], default=None,
                   help="which cameras (default: global, or furniture when --instance is given)")
    p.add_argument("--instance", default=None, help="furniture rig: the instance to look at (default: first)")
    p.add_argument("--views", type=positive_int, default=None, help="only the first N views")
    p.add_argument("--res", type=image_side, default=512, help="view resolution, pixels (8 .. 8192)")
    p.add_argument("--backend", choices=["gl", "torch"], default="gl")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=_render_buffers)

    p = sub.add_parser("roundtrip", help="paint a pattern, render, back-project, merge and compare")
    add_scene_args(p)
    add_config_args(p)
    p.add_argument("--res", type=image_side, default=512, help="view resolution, pixels (8 .. 8192)")
    p.add_argument("--texture-size", type=image_side, default=1024, help="side of every atlas, texels (8 .. 8192)")
    p.add_argument("--backend", choices=["gl", "torch"], default="gl")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=_roundtrip)

    p = sub.add_parser("view", help="interactive window: orbit/walk, switch buffers (needs a display)")
    p.add_argument("target", nargs="?", default=None, help="scene file or run folder (default: sample room)")
    p.add_argument("--res", type=positive_int, default=768, help="window size, pixels")
    p.add_argument("--frames", type=nonnegative_int, default=0, help="quit after N frames (0 = run until closed)")
    p.add_argument("--screenshot", default=None, help="save the last frame to this PNG")
    p.set_defaults(func=_view)
    return ap


def main(argv: list[str] | None = None) -> int:
    return cli_main(build_parser, argv)


if __name__ == "__main__":
    sys.exit(main())
