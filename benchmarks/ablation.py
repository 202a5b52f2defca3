"""The paper's ablation (Table 1 rows "w/o ..."), measured here: full, w/o attention, w/o MVIS, w/o MVRS on the
sample room and on the test meshes (tests/data) assembled into a kitchen, with the tiny model.

    python benchmarks/ablation.py [--res 128] [--steps 20] [--model tiny] [--out runs/ablation] [--no-write]

Every run is a normal run folder (rerunning resumes and skips finished runs); the metrics are recomputed from
the folders by `roompainter.evaluate` (the same code as `roompainter eval`). CLIP and aesthetic scores appear
only where their weights are on the machine; otherwise the table says they are unavailable. The table goes
into RESULTS.md between the ablation markers.
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report import describe, paint_variant, write_section  # noqa: E402

from roompainter.evaluate import LearnedScores, evaluate  # noqa: E402
from roompainter.scene.compose import fixture_room, save_glb  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
VARIANTS = [("full", "RoomPainter (full)", []), ("no_attn", "w/o attention", ["sampler.attention=false"]),
            ("no_mvis", "w/o MVIS", ["sampler.use_mvis=false"]),
            ("no_mvrs", "w/o MVRS", ["sampler.use_mvrs=false"])]
ROOMS = [("sample bedroom", None, "A Chinese style bedroom"),
         ("fixture kitchen", "fixture", "A Japanese style kitchen")]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--res", type=int, default=128)
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--model", default="tiny")
    ap.add_argument("--device", default="auto")
    ap.add_argument("--out", default=str(ROOT / "runs" / "ablation"))
    ap.add_argument("--fixtures",
                    default=os.environ.get("ROOMPAINTER_FIXTURES", str(ROOT / "tests" / "data")))
    ap.add_argument("--no-write", action="store_true", help="print the table, do not touch RESULTS.md")
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    learned = LearnedScores("cpu")
    lines = []
    for room_name, which, prompt in ROOMS:
        scene = None
        if which == "fixture":
            scene = str(out / "fixture_kitchen.glb")
            if not Path(scene).exists():
                save_glb(fixture_room(a.fixtures), scene)
        runs = []
        for key, label, sets in VARIANTS:
            run_dir = out / f"{which or 'sample'}_{key}"
            paint_variant(prompt, a.model, a.res, a.steps, sets, scene, run_dir, a.device, f"{room_name}: {label}")
            runs.append((label, run_dir))
        res = evaluate([str(d) for _, d in runs], "cpu", learned)
        for (label, _), r in zip(runs, res["runs"]):
            def f(k, fmt):
                v = r.get(k)
                return "n/a" if v is None else format(v, fmt)
            lines.append(f"| {room_name} | {label} | {f('clip_score', '.2f')} | {f('aesthetic_score', '.2f')} | "
                         f"{f('time_min', '.2f')} | {f('consistency_rmse', '.4f')} | {f('seam_score', '.3f')} | "
                         f"{f('novel_view_unpainted', '.4f')} | {f('coverage_final', '.3f')} | {r['nfe']} |")
    head = ["| room | method | CLIP ↑ | AS ↑ | time (min) ↓ | consistency RMSE ↓ | seam ↓ | unpainted ↓ | coverage ↑ "
            "| NFE |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    notes = [f"Machine: {describe()}. Model `{a.model}` (random weights: the image metrics measure the pipeline's "
             f"geometry and consistency, not painting quality), {a.res}² views, {a.steps} steps, seed 0; "
             f"command `python benchmarks/ablation.py --res {a.res} --steps {a.steps}`."]
    for k, why in res["unavailable"].items():
        notes.append(f"{'CLIP' if k == 'clip_score' else 'AS'}: unavailable here: {why}.")
    notes.append("Paper (Table 1, real SDXL, RTX A6000): full 23.47 / 5.03 / 46.0 min; w/o attention 23.32 / 5.01; "
                 "w/o MVIS 23.27 / 5.01; w/o MVRS 22.39 / 4.40.")
    text = "\n".join(["### Ablation (benchmarks/ablation.py)", "", *head, *lines, "", *notes])
    print(text)
    if not a.no_write:
        write_section("ablation", text)


if __name__ == "__main__":
    main()
