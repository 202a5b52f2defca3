"""The full two-stage run with the full-size graphs: `sdxl-random` (the real SDXL + depth ControlNet + both text
encoders, random weights, nothing to download) or `sd15-random`, built directly in bf16.

    python benchmarks/full_room.py                                   # one GPU, the paper's settings (section gpu_room)
    python benchmarks/full_room.py --device cpu --res 64 --steps 2 --views 2              # this CPU (full_size_cpu)
    python benchmarks/full_room.py --device cpu --res 64 --steps 2 --views 2 --model sd15-random

Reports minutes per room, UNet evaluations, peak memory (the GPU allocator's peak, or the process's peak
resident set on a CPU, model building included), the timesteps that integrated (so the run passed through
MVIS integration and RePaint) and where the time went (metrics.json `time_breakdown`; the GPU is synchronised
around each timed part). GPU targets: at most 6 minutes on one H100 and 24 GB (the paper: 46 minutes on an RTX
A6000); CPU targets (2 cores, 64 px, 2 steps, 2 views per rig): at most 30 minutes and 14 GB.
"""
from __future__ import annotations

import argparse
import json
import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report import describe, write_section  # noqa: E402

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
    ap.add_argument("--views", type=int, default=0, help="views of every rig (default: the paper's 6, 12, 9)")
    ap.add_argument("--out", default=None, help="default: runs/full_room_<model>_<device>")
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args()
    cfg = Config()
    sets = [f"model.name={a.model}", f"model.dtype={a.dtype}", f"render.res={a.res}", f"sampler.steps={a.steps}"]
    if a.views:
        sets += [f"rigs.{r}.views={a.views}" for r in ("global_", "room", "furniture")]
    cfg.override(sets)
    out = a.out or str(ROOT / "runs" / f"full_room_{a.model}_{a.device}")
    shutil.rmtree(out, ignore_errors=True)      # a timing wants a cold run, not a resumed one
    m = paint(cfg, RunOptions(scene=a.scene, out=out, quiet=True, device=a.device))
    t, tb = m["time_s"], m["time_breakdown"]
    nets = sum(tb[s].get(p, 0.0) for s in tb for p in ("unet", "controlnet"))
    res = {"machine": describe(), "model": m["model"], "dtype": a.dtype, "res": a.res, "steps": a.steps,
           "minutes": t["total"] / 60, "stage1_min": t["stage1"] / 60, "stage2_min": t["stage2"] / 60,
           "nfe": m["nfe"], "peak_mem_gb": m["peak_mem_bytes"] / 1e9, "networks_s": nets,
           "outside_networks_fraction": 1 - nets / t["total"], "integrated_t": m["integrated_t"],
           "views": {"stage1": cfg.rigs.global_.views, **{i["name"]: i["views"] for i in m["instances"]}},
           "time_breakdown": tb}
    print(json.dumps(res))
    if a.no_write:
        return
    cpu = a.device == "cpu"
    section = "full_size_cpu" if cpu else "gpu_room"
    rows = write_rows(section, res)
    write_section(section, "\n".join([
        f"### Full-size graphs, the whole sample room on {'this CPU' if cpu else 'one GPU'} "
        f"(`benchmarks/full_room.py`)", "",
        "| machine | model | res | steps | views per rig | min / room | NFE | peak GB | outside UNet+ControlNet | "
        "integrated at t (MVIS / MVRS) |", "|---|---|---|---|---|---|---|---|---|---|", *rows, "",
        "Command: `python benchmarks/full_room.py " + " ".join(sys.argv[1:]) + "`. " +
        ("Targets on 2 cores: at most 30 min and 14 GB peak RSS (building included)." if cpu else
         "Targets: <= 6 min on one H100, <= 24 GB; paper: 46 min on an RTX A6000.")]))


def write_rows(section: str, res: dict) -> list[str]:
    """The section's table rows: this result's, replacing an earlier row of the same model."""
    store = ROOT / "runs" / f"{section}.json"
    rows = json.loads(store.read_text()) if store.exists() else {}
    v = res["views"]
    rows[res["model"]] = (
        f"| {res['machine']} | {res['model']} {res['dtype']} | {res['res']} | {res['steps']} | "
        f"{v['stage1']} / {max(n for k, n in v.items() if k != 'stage1')} | {res['minutes']:.1f} | {res['nfe']} | "
        f"{res['peak_mem_gb']:.1f} | {100 * res['outside_networks_fraction']:.1f}% | "
        f"{res['integrated_t'].get('mvis')} / {res['integrated_t'].get('mvrs')} |")
    store.parent.mkdir(parents=True, exist_ok=True)
    store.write_text(json.dumps(rows))
    return list(rows.values())


if __name__ == "__main__":
    main()
