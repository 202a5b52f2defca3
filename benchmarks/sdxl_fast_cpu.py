"""The full-size SDXL architecture in bf16 (random weights) with a random LoRA of the TCD layout fused, painting the
sample room end to end on this CPU at toy size: 64 px views, 2 views per rig, sdxl-fast's sampler (tcd, 4 steps,
no guidance pass, the shared noise texture). Reports wall time, NFE, the command's peak RSS and the share of the
time outside UNet + ControlNet (metrics.json time_breakdown); `--settings fast,paper` adds the paper's sampler
at 2 guided DDPM steps (the same 4 evaluations a view) for comparison.

    python benchmarks/sdxl_fast_cpu.py [--settings fast] [--out runs/sdxl-fast-cpu] [--rank 64] [--no-write]
"""
from __future__ import annotations

import argparse
import json
import resource
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report import describe, timed_paint, write_section  # noqa: E402

from safetensors.torch import save_file  # noqa: E402

from roompainter.diffusion.lora import random_lora  # noqa: E402
from roompainter.diffusion.models import build_random  # noqa: E402
from roompainter.timing import PARTS  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
SMALL = ["--res", "64", "--set", "rigs.global_.views=2", "--set", "rigs.room.views=2", "--set",
         "rigs.furniture.views=2", "--set", "rigs.furniture.top_views=0", "--dtype", "bf16", "--quiet", "--force"]
SETTINGS = {"fast": ["--sampler", "tcd", "--steps", "4", "--set", "sampler.guidance_start=0", "--set",
                     "sampler.guidance_end=0", "--noise", "texture"],
            "paper": ["--steps", "2"]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--settings", default="fast")
    ap.add_argument("--out", default=str(ROOT / "runs" / "sdxl-fast-cpu"))
    ap.add_argument("--rank", type=int, default=64)
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    lora = out / f"tcd_layout_rank{a.rank}_fp16.safetensors"
    if not lora.exists():        # in fp16, as the published LoRA files are
        save_file({k: v.half() for k, v in random_lora(build_random("sdxl", "meta").unet, rank=a.rank, seed=3,
                                                       std=0.01).items()}, str(lora))
    lines = [f"Machine: {describe()}. Command: `python benchmarks/sdxl_fast_cpu.py {' '.join(sys.argv[1:])}` "
             f"(each paint a child process; RSS is its peak).", "",
             "| setting | wall s | NFE | peak RSS GB | outside UNet + ControlNet | " + " | ".join(PARTS) + " |",
             "|---|---|---|---|---|" + "---|" * len(PARTS)]
    for s in a.settings.split(","):
        run = out / s
        cmd = [sys.executable, "-m", "roompainter.cli.main", "paint", "--model", "sdxl-random", "--out", str(run),
               *SMALL, *SETTINGS[s], *(["--lora", str(lora)] if s == "fast" else [])]
        # RUSAGE_CHILDREN: the largest peak of the paints so far (run one setting per call for its own)
        wall = timed_paint(cmd, s)
        rss = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1e6      # kB -> GB
        m = json.loads((run / "metrics.json").read_text())
        tot = {p: 0.0 for p in (*PARTS, "total")}
        for b in m["time_breakdown"].values():
            for p in tot:
                tot[p] += b.get(p, 0.0) if b else 0.0
        nets = tot["unet"] + tot["controlnet"]
        lines.append(f"| {s} | {wall:.0f} | {m['nfe']} | {rss:.1f} | {100 * (1 - nets / max(tot['total'], 1e-9)):.0f}% "
                     "| " + " | ".join(f"{tot[p]:.0f}" for p in PARTS) + " |")
    block = "\n".join(lines)
    print(block)
    if not a.no_write:
        write_section("sdxl_fast_cpu", block)


if __name__ == "__main__":
    main()
