"""One sampling step in texture space: back-project 6 views, dynamic merge, render back into the 6 views.

    python benchmarks/texture_bench.py [--json] [--device cuda] [--res 1024] [--texels 4194304]
                                       [--set texture.detail_exponent=0]

The sample room's atlases are sized (by texel density) to total about --texels texels (2048^2 by default).
The projector is built once (geometry is fixed while sampling); the step is what every MVIS step pays.
Targets: <= 0.5 s on 2 CPU cores, <= 5 ms on a GPU.
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report import describe  # noqa: E402

from roompainter.atlas import texture_size_for, unwrap_scene  # noqa: E402
from roompainter.cameras import global_rig  # noqa: E402
from roompainter.config import AtlasConfig, Config  # noqa: E402
from roompainter.render import make_rasterizer  # noqa: E402
from roompainter.scene import sample_room  # noqa: E402
from roompainter.texture import Projector, merge_exponent, pattern_textures  # noqa: E402


def atlas_for_total(scene, total: int) -> AtlasConfig:
    lo, hi = 1.0, 4096.0
    for _ in range(40):
        mid = (lo + hi) / 2
        cfg = AtlasConfig(texels_per_metre=mid, max_size=4096, size_multiple=16)
        n = sum(texture_size_for(i.area, cfg) ** 2 for i in scene)
        lo, hi = (mid, hi) if n < total else (lo, mid)
    return AtlasConfig(texels_per_metre=lo, max_size=4096, size_multiple=16)


def sync(dev):
    if dev.type == "cuda":
        torch.cuda.synchronize()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--res", type=int, default=1024)
    ap.add_argument("--texels", type=int, default=2048 * 2048)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--set", dest="sets", action="append", default=[], metavar="texture.KEY=VALUE",
                    help="texture config override (texture.detail_exponent=0: the paper's one-band merge)")
    a = ap.parse_args()
    tcfg = Config().override(a.sets).texture
    dev = torch.device(a.device)
    base = sample_room()
    scene = unwrap_scene(base, atlas_for_total(base, a.texels))
    rast = make_rasterizer(scene, "gl", dev)
    rig = global_rig(scene, res=a.res)
    gb = rast.gbuffers(rig.cameras)
    maps = rast.texel_maps()
    sizes = [i.texture_size for i in scene]
    t0 = time.perf_counter()
    proj = Projector(gb, rig.cameras, maps, sizes, tcfg)
    sync(dev)
    build = time.perf_counter() - t0
    tex, _ = pattern_textures(maps, sizes, dev)
    images = proj.render(tex)
    parts = {"back_project+merge": [], "render": [], "step": []}
    for i in range(a.repeats + 1):
        e = merge_exponent(i, a.repeats + 1)
        sync(dev)
        t0 = time.perf_counter()
        merged, painted = proj.merge(images, e)
        sync(dev)
        t1 = time.perf_counter()
        images = proj.render(merged)
        sync(dev)
        t2 = time.perf_counter()
        if i:  # the first run warms caches and allocators
            parts["back_project+merge"].append(t1 - t0)
            parts["render"].append(t2 - t1)
            parts["step"].append(t2 - t0)
    row = {"views": len(rig), "res": a.res, "texels": sum(s * s for s in sizes),
           "visible_pairs": len(proj.texels.texel),
           "build_s": round(build, 3), **{k + "_ms": round(1000 * statistics.median(v), 2) for k, v in parts.items()},
           "device": str(dev), "machine": describe(), "sets": a.sets}
    if a.json:
        print(json.dumps(row))
    else:
        print(f"{row['views']} views at {a.res}^2, {row['texels']} texels ({row['visible_pairs']} view-texel pairs), "
              f"projector built once in {row['build_s']} s")
        print(f"step: back-project+merge {row['back_project+merge_ms']} ms, render {row['render_ms']} ms, "
              f"total {row['step_ms']} ms   [{row['machine']}, {dev}]")


if __name__ == "__main__":
    main()
