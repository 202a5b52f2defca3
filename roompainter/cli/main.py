"""`roompainter`: paint a room (paint), describe a scene (scene-info), evaluate runs (eval), batch (batch)."""
from __future__ import annotations

import argparse
import json
import sys

from .common import add_config_args, add_scene_args, build_config, load_scene_from_args, run_cli, setup_logging


def _scene_info(args: argparse.Namespace) -> int:
    from ..atlas import texture_size_for

    setup_logging()  # warnings go to stderr; --json output on stdout stays one object
    cfg = build_config(args)
    scene = load_scene_from_args(args, cfg)
    insts = [{"name": i.name, "category": i.category, "kind": i.kind, "triangles": i.triangles,
              "bbox": [[round(float(x), 4) for x in row] for row in i.bbox],
              "texture_size": texture_size_for(i.area, cfg.atlas)} for i in scene.instances]
    bounds = [[round(float(x), 4) for x in row] for row in scene.bounds]
    if args.json:
        print(json.dumps({"instances": insts, "bounds": bounds, "up": scene.up, "source": scene.source,
                          "triangles": scene.triangles}))
        return 0
    print(f"{scene.source}: {len(insts)} instances, {scene.triangles} triangles, source up axis {scene.up}")
    lo, hi = scene.bounds
    print(f"bounds (m, Y up): [{lo[0]:.2f}, {lo[1]:.2f}, {lo[2]:.2f}] .. [{hi[0]:.2f}, {hi[1]:.2f}, {hi[2]:.2f}]"
          f"  size {hi[0]-lo[0]:.2f} x {hi[1]-lo[1]:.2f} x {hi[2]-lo[2]:.2f}")
    w = max(len(i["name"]) for i in insts)
    wc = max(len(i["category"]) for i in insts)
    print(f"{'name':<{w}}  {'category':<{wc}}  {'kind':<10}  {'tris':>7}  {'atlas':>5}  size (m)")
    for i in insts:
        (a, b) = i["bbox"]
        size = " x ".join(f"{hi - lo:.2f}" for lo, hi in zip(a, b))
        print(f"{i['name']:<{w}}  {i['category']:<{wc}}  {i['kind']:<10}  {i['triangles']:>7}  "
              f"{i['texture_size']:>5}  {size}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="roompainter", description="Paint consistent textures onto an indoor scene.")
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("scene-info", help="list the instances, categories, bounds and atlas sizes of a scene")
    add_scene_args(p)
    add_config_args(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=_scene_info)
    return ap


def main(argv: list[str] | None = None) -> int:
    ap = build_parser()
    args = ap.parse_args(argv)
    return run_cli(lambda: args.func(args))


if __name__ == "__main__":
    sys.exit(main())
