"""Stage 2's two contexts side by side (issue: the paper's decoupled stage 2 against rendering in the room).

    python benchmarks/stage2_context.py [--rooms sample,fixture,simple] [--res 0] [--steps 50] [--model tiny]
                                        [--out runs/stage2] [--no-write]

Variants: "instance" (the default: each instance rendered alone, the paper's rigs), "instance + fill views" (up
to 4 hole-filling views per rig where they see unseen surface, rigs.fill.contexts=instance,scene) and "scene" (0.1:
rendered in the furnished room, cameras kept out of furniture, fill views). Rooms: the built-in sample bedroom,
the test meshes assembled into a kitchen (`fixture`) and habitat-sim's simple_room.glb as it is (`simple`,
seven real boxes: walls, floor and blocks). Every run is a normal run folder (rerunning resumes); the table
goes into RESULTS.md between markers named after the rooms and settings.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import describe, paint_variant, write_section  # noqa: E402

from roompainter.scene.compose import fixture_room, save_glb  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "data"
VARIANTS = [("instance", "instance, the paper's rigs (default)", []),
            ("instance_fill", "instance + fill views", ["rigs.fill.contexts=instance,scene"]),
            ("scene", "scene (0.1)", ["stage2.context=scene"])]
ROOMS = {"sample": ("sample bedroom", "A Chinese style bedroom"),
         "fixture": ("fixture kitchen", "A Japanese style kitchen"),
         "simple": ("simple_room.glb", "A Scandinavian style living room")}


def scene_path(which: str, out: Path) -> str | None:
    if which == "sample":
        return None
    if which == "simple":
        return str(DATA / "simple_room.glb")
    path = out / "fixture_kitchen.glb"
    if not path.exists():
        save_glb(fixture_room(DATA), path)
    return str(path)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rooms", default="sample,fixture,simple")
    ap.add_argument("--res", type=int, default=0, help="view resolution (0: the model's native size)")
    ap.add_argument("--steps", type=int, default=50)
    ap.add_argument("--model", default="tiny")
    ap.add_argument("--device", default="auto")
    ap.add_argument("--out", default=str(ROOT / "runs" / "stage2"))
    ap.add_argument("--no-write", action="store_true", help="print the table, do not touch RESULTS.md")
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    rooms = [r for r in a.rooms.split(",") if r]
    lines = []
    for which in rooms:
        label_room, prompt = ROOMS[which]
        scene = scene_path(which, out)
        for key, label, sets in VARIANTS:
            run_dir = out / f"{which}_{key}_r{a.res}_s{a.steps}"
            m = paint_variant(prompt, a.model, a.res, a.steps, sets, scene, run_dir, a.device,
                              f"{label_room}: {label}")
            views = [r["views"] for r in m["instances"]]
            frame = [r for r in m["instances"] if r["kind"] == "room_frame"]
            lines.append(f"| {label_room} | {label} | {m['novel_view_unpainted']:.4f} | {m['coverage_stage1']:.3f} | "
                         f"{m['coverage_final']:.3f} | {frame[0]['coverage'] if frame else float('nan'):.3f} | "
                         f"{m['nfe']} | {m['time_s']['stage2']:.0f} s | {'/'.join(map(str, views))} |")
    head = ["| room | stage 2 | novel_view_unpainted ↓ | coverage stage 1 | coverage final ↑ | room frame coverage | "
            "NFE | stage-2 time | views per instance |",
            "|---|---|---|---|---|---|---|---|---|"]
    res = "the model's native size" if a.res == 0 else f"{a.res}²"
    notes = [f"Machine: {describe()}. Model `{a.model}`, views {res}, {a.steps} steps, seed 0; command "
             f"`python benchmarks/stage2_context.py --rooms {a.rooms} --res {a.res} --steps {a.steps}`. Views per "
             f"instance in scene order (room frame first where there is one)."]
    name = f"stage2-{'-'.join(rooms)}-r{a.res}-s{a.steps}"
    text = "\n".join([f"### Stage 2 contexts: {', '.join(ROOMS[r][0] for r in rooms)} "
                      f"(benchmarks/stage2_context.py)", "", *head, *lines, "", *notes])
    print(text)
    if not a.no_write:
        write_section(name, text)


if __name__ == "__main__":
    main()
