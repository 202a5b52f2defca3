"""The full two-stage run at the paper's settings on one GPU: `sdxl-random` (the real SDXL + depth ControlNet
architecture, random weights, nothing to download) in bf16, 1024² views, 50 steps, 6 + 12 + 9 views per piece.

    python benchmarks/gpu_room.py [--device cuda] [--dtype bf16] [--res 1024] [--steps 50] [--fill] [--no-write]
    python benchmarks/gpu_room.py --model tiny --device cpu --res 64 --steps 2 --no-write   # a dry run on a CPU

Reports minutes per room, UNet evaluations, peak GPU memory and the share of the time spent outside UNet and
ControlNet (the networks are timed with the GPU synchronised around each call). Targets: at most 6 minutes on
one H100 and at most 24 GB peak (the paper: 46 minutes on an RTX A6000). The hole-filling views are off unless
--fill, to match the paper's view counts. The result goes into RESULTS.md between the gpu_room markers.
"""
from __future__ import annotations

import argparse
import json
import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import describe, write_section  # noqa: E402

from roompainter.config import Config  # noqa: E402
from roompainter.pipeline import RunOptions, paint  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default="sdxl-random")
    ap.add_argument("--device", default="cuda")
    ap.add_argument("--dtype", default="bf16")
    ap.add_argument("--res", type=int, default=1024)
    ap.add_argument("--steps", type=int, default=50)
    ap.add_argument("--scene", default=None, help="default: the sample room")
    ap.add_argument("--fill", action="store_true", help="keep the hole-filling views (not in the paper)")
    ap.add_argument("--out", default=str(ROOT / "runs" / "gpu_room"))
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args()
    cfg = Config()
    cfg.model.name, cfg.model.dtype = a.model, a.dtype
    cfg.render.res, cfg.sampler.steps = a.res, a.steps
    if not a.fill:
        cfg.rigs.fill.max_views = 0
    shutil.rmtree(a.out, ignore_errors=True)      # a timing wants a cold run, not a resumed one
    m = paint(cfg, RunOptions(scene=a.scene, out=a.out, quiet=True, device=a.device, profile=True))
    t = m["time_s"]
    nets = m["profile_s"]["unet_controlnet"]
    views = {"stage1": 6, "stage2": {i["name"]: i["views"] for i in m["instances"]}}
    res = {"machine": describe(), "model": m["model"], "dtype": a.dtype, "res": a.res, "steps": a.steps,
           "minutes": t["total"] / 60, "stage1_min": t["stage1"] / 60, "stage2_min": t["stage2"] / 60,
           "nfe": m["nfe"], "peak_mem_gb": m["peak_mem_bytes"] / 1e9, "unet_controlnet_s": nets,
           "vae_s": m["profile_s"]["vae"], "outside_networks_fraction": 1 - nets / t["total"], "views": views}
    print(json.dumps(res))
    if not a.no_write:
        write_section("gpu_room", "\n".join([
            "### Full room on one GPU (benchmarks/gpu_room.py)", "",
            "| machine | model | res | steps | min / room | NFE | peak GB | outside UNet+ControlNet |",
            "|---|---|---|---|---|---|---|---|",
            f"| {res['machine']} | {res['model']} {a.dtype} | {a.res} | {a.steps} | {res['minutes']:.2f} | "
            f"{res['nfe']} | {res['peak_mem_gb']:.1f} | {100 * res['outside_networks_fraction']:.1f}% |", "",
            f"Views: stage 1: 6; stage 2: {views['stage2']}. Targets: <= 6 min on one H100, <= 24 GB; paper: "
            f"46 min on an RTX A6000."]))


if __name__ == "__main__":
    main()
