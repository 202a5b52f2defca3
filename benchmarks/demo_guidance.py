"""Classifier-free guidance for the demo model: the paper's 10 -> 7 (tuned for SDXL) against lower pairs, on
the sample bedroom in every style (style and material accuracy, texture detail; benchmarks/demo_model.py's
measures).

    python benchmarks/demo_guidance.py [--pairs 10:7,5:3.5,3:2] [--steps 20] [--out runs/demo-guidance] [--no-write]

Every pair is given with --set, so it overrides the model's recommendation (roompainter.json "sampler"). Runs are
normal run folders (a rerun resumes). The table goes into RESULTS.md section "demo_guidance".
"""
from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import describe, write_section  # noqa: E402
from demo_model import styles_table  # noqa: E402

from roompainter.training.materials import STYLES  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pairs", default="10:7,5:3.5,3:2", help="guidance start:end pairs")
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--model", default="demo")
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--out", default=str(ROOT / "runs" / "demo-guidance"))
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args()
    rows = ["| guidance start -> end | style acc. | material acc. | min gradient ratio, instances | "
            "min gradient ratio, parts | mean gradient ratio, parts | instances under 0.5 |", "|---|---|---|---|---|---|---|"]
    per_style = []
    for pair in a.pairs.split(","):
        g0, g1 = (float(v) for v in pair.split(":"))
        sets = [f"sampler.guidance_start={g0:g}", f"sampler.guidance_end={g1:g}"]
        lines, tot = styles_table(Path(a.out) / f"g{g0:g}_{g1:g}", "sample", None, a.steps, a.device, "bedroom",
                                  a.model, sets)
        n = tot["parts"]
        rows.append(f"| {g0:g} -> {g1:g} | {tot['style'] / n:.2f} | {tot['material'] / n:.2f} | "
                    f"{min(tot['instance_ratios']):.2f} | {min(tot['ratios']):.2f} | "
                    f"{statistics.mean(tot['ratios']):.2f} | {', '.join(tot['low_instances']) or 'none'} |")
        per_style += [line.replace("| sample |", f"| {g0:g} -> {g1:g} |", 1) for line in lines]
        print(rows[-1], flush=True)
    text = ["### Guidance for the demo model (benchmarks/demo_guidance.py)", "",
            f"Machine: {describe()}. Command `python benchmarks/demo_guidance.py --pairs {a.pairs} --steps {a.steps}`. "
            f"The sample bedroom in each of the {len(STYLES)} styles, seed 0, native resolution 256; the measures of "
            "the \"demo\" section (style_report).", "", *rows, "",
            "Per style:", "",
            "| guidance | style | parts | style acc. | material acc. | min gradient ratio, instances | "
            "min gradient ratio, parts | mean gradient ratio, parts | parts in another style |",
            "|---|---|---|---|---|---|---|---|---|", *per_style]
    block = "\n".join(text)
    print(block)
    if not a.no_write:
        write_section("demo_guidance", block)


if __name__ == "__main__":
    main()
