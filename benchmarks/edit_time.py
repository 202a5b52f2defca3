"""How long `roompainter edit` takes for one instance against that instance's stage-2 time in the run it edits
(issue #15: at most about that time plus the exports; no stage 1, no other instance).

    python benchmarks/edit_time.py RUN_DIR [--instance wardrobe] [--no-write]

RUN_DIR is a finished run (e.g. the sample room painted with the tiny model and the defaults). The edit goes
to RUN_DIR/edits/<n>/ (a rerun finds it finished and measures nothing new, so remove it to measure again).
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import describe, write_section  # noqa: E402

from roompainter.editing import EditOptions, edit  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("--instance", default="wardrobe")
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args()
    src = json.loads((Path(a.run_dir) / "metrics.json").read_text())
    row = next(r for r in src["instances"] if r["name"] == a.instance)
    opts = EditOptions(instances=[a.instance], quiet=True, device="cpu")
    t0 = time.perf_counter()
    m = edit(a.run_dir, opts)
    wall = time.perf_counter() - t0
    inst = m["time_s"]["instances"][a.instance]
    text = "\n".join([
        "### Editing one instance (benchmarks/edit_time.py)", "",
        f"Machine: {describe()}. Run edited: `{a.run_dir}` (model `{src['model']}`, {src['steps']} steps, "
        f"{src['res']} px); command `python benchmarks/edit_time.py {a.run_dir} --instance {a.instance}`.", "",
        "| what | seconds |", "|---|---|",
        f"| {a.instance}: stage 2 in the original run | {row['time_s']:.1f} |",
        f"| {a.instance}: repainted by the edit | {inst:.1f} |",
        f"| the whole edit (loading the run, the repaint, exports and previews) | {wall:.1f} |",
        f"| the original run, whole | {src['time_s']['total']:.1f} |", "",
        f"The edit's overhead beyond the repaint (loading the run and models, copying, exports): {wall - inst:.1f} s."])
    print(text)
    if not a.no_write:
        write_section("edit_time", text)


if __name__ == "__main__":
    main()
