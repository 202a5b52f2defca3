"""Fast sampling on this machine: the demo model at 50 DDPM steps (the paper's sampler), at multistep settings, and
the fast student (`--model demo-fast`), on the sample bedroom and the fixture kitchen.

    python benchmarks/fast.py [--settings demo-50,demo-dpmpp-20,demo-fast] [--samplers] [--noise] [--profile]
                              [--reuse-no-mvis SETTING,...@DIR] [--out runs/fast-bench] [--no-write]

Each paint is the CLI command a user runs (`roompainter paint ...` in a child process, so the wall time is the
whole command's: start, model load, painting, PBR maps, exports), one after another with the machine to itself.
For each setting and room: wall time, NFE, consistency_rmse, novel_view_unpainted, the largest stage_seam, style
accuracy (training.style.style_report: the share of parts whose colour is nearest the prompt's style), and
"w/o MVIS / full" (the consistency RMSE of the same setting with sampler.use_mvis=false over the full one's).
`--samplers` adds the demo model at ddim and dpmpp-2m with 10 and 20 steps on the sample room (full runs only);
`--noise` the other noise (texture at 50 DDPM steps, view for demo-fast) on the sample room.
A contact sheet per room stacks the settings' preview sheets, novel views of the painted room (fast_<room>.png
here). The table
goes into RESULTS.md between the "fast" markers. Rerunning reuses finished run folders (their recorded wall time).
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report import describe, timed_paint, write_section  # noqa: E402

from PIL import Image, ImageDraw  # noqa: E402

from roompainter.evaluate import load_run  # noqa: E402
from roompainter.scene.compose import fixture_room, save_glb  # noqa: E402
from roompainter.training.style import style_report  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
# name -> (label, the command's flags)
SETTINGS = {
    "demo-50": ("demo, 50 DDPM steps (the paper's sampler)", ["--model", "demo"]),
    "demo-dpmpp-20": ("demo, dpmpp-2m 20 steps", ["--model", "demo", "--sampler", "dpmpp-2m", "--steps", "20"]),
    "demo-dpmpp-10": ("demo, dpmpp-2m 10 steps", ["--model", "demo", "--sampler", "dpmpp-2m", "--steps", "10"]),
    "demo-ddim-20": ("demo, ddim 20 steps", ["--model", "demo", "--sampler", "ddim", "--steps", "20"]),
    "demo-ddim-10": ("demo, ddim 10 steps", ["--model", "demo", "--sampler", "ddim", "--steps", "10"]),
    "demo-fast": ("demo-fast (its profile: tcd, 4 steps, no guidance pass, one-band merge, views from below)",
                  ["--model", "demo-fast"]),
    # the student's profile as it was before the one-band merge and the views from below (RESULTS.md "fast")
    "demo-fast-two-band": ("demo-fast, the demo's two-band merge, the paper's rigs",
                           ["--model", "demo-fast", "--set", "texture.detail_exponent=32", "--set",
                            "rigs.furniture.underside_views=0"]),
    "demo-fast-view": ("demo-fast, view noise", ["--model", "demo-fast", "--noise", "view"]),
    "demo-50-texture": ("demo, 50 DDPM steps, texture noise", ["--model", "demo", "--noise", "texture"]),
}
ROOMS = {"sample": (None, "A Chinese style bedroom"), "kitchen": ("kitchen", "A Chinese style kitchen")}


def paint(out: Path, scene: str | None, prompt: str, flags: list[str], extra: list[str]) -> dict:
    """Run `roompainter paint` (or reuse its finished folder); returns its metrics with "wall_s"."""
    done = out / "metrics.json"
    wall_file = out / "wall_s.txt"
    if done.exists() and wall_file.exists():
        m = json.loads(done.read_text())
        m["wall_s"] = float(wall_file.read_text())
        return m
    cmd = [sys.executable, "-m", "roompainter.cli.main", "paint", "--out", str(out), "--prompt", prompt, "--quiet",
           "--force", *([scene] if scene else []), *flags, *extra]
    wall = timed_paint(cmd, str(out))
    wall_file.write_text(f"{wall:.1f}\n")
    m = json.loads(done.read_text())
    m["wall_s"] = wall
    return m


def row(run: Path, m: dict, ablation: dict | None) -> dict:
    rep = style_report(load_run(run), "Chinese")
    seams = [r["stage_seam"] for r in m.get("instances", []) if r.get("stage_seam") is not None]
    return {"wall_s": m["wall_s"], "nfe": m["nfe"], "rmse": m["consistency_rmse"],
            "unpainted": m["novel_view_unpainted"], "seam": max(seams) if seams else None,
            "style": rep["style_accuracy"],
            "no_mvis_ratio": None if ablation is None else
            ablation["consistency_rmse"] / max(m["consistency_rmse"], 1e-9)}


def sheet(runs: list[tuple[str, Path]], dest: Path, width: int = 900) -> None:
    """The runs' preview contact sheets (novel views of the painted room) one above the other, each scaled to
    `width` px and titled with its setting."""
    tiles = []
    for label, run in runs:
        im = Image.open(run / "previews" / "contact.png").convert("RGB")
        im = im.resize((width, int(im.height * width / im.width)))
        canvas = Image.new("RGB", (width, im.height + 24), "white")
        canvas.paste(im, (0, 24))
        ImageDraw.Draw(canvas).text((6, 6), label, fill="black")
        tiles.append(canvas)
    out = Image.new("RGB", (width, sum(t.height for t in tiles)), "white")
    y = 0
    for t in tiles:
        out.paste(t, (0, y))
        y += t.height
    out.save(dest, optimize=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--settings", default="demo-50,demo-dpmpp-20,demo-fast")
    ap.add_argument("--samplers", action="store_true", help="also ddim / dpmpp-2m at 10 and 20 steps (sample room)")
    ap.add_argument("--noise", action="store_true",
                    help="also the other noise of demo-50 and demo-fast (sample room, full runs only)")
    ap.add_argument("--rooms", default="sample,kitchen")
    ap.add_argument("--profile", action="store_true",
                    help="also demo-fast with its earlier profile (two-band merge, no views from below), full runs")
    ap.add_argument("--reuse-no-mvis", default="", metavar="SETTING,...@DIR",
                    help="take the w/o MVIS runs of these settings from an earlier benchmark folder "
                         "(SETTING,...@DIR), where they would come out the same: only their RMSE is reported")
    ap.add_argument("--out", default=str(ROOT / "runs" / "fast-bench"))
    ap.add_argument("--fixtures", default=os.environ.get("ROOMPAINTER_FIXTURES", str(ROOT / "tests" / "data")))
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    kitchen = out / "fixture_kitchen.glb"
    if not kitchen.exists():
        save_glb(fixture_room(a.fixtures), str(kitchen))
    settings = [s for s in a.settings.split(",") if s]
    reuse = {}
    if a.reuse_no_mvis:
        names, _, folder = a.reuse_no_mvis.partition("@")
        reuse = {n: Path(folder) for n in names.split(",") if n}
    rooms = [r for r in a.rooms.split(",") if r]
    results: dict = {}
    for room in rooms:
        scene = str(kitchen) if ROOMS[room][0] else None
        for s in settings:
            full = out / f"{room}_{s}"
            m = paint(full, scene, ROOMS[room][1], SETTINGS[s][1], [])
            if s in reuse and not (out / f"{room}_{s}_no_mvis").exists():
                shutil.copytree(reuse[s] / f"{room}_{s}_no_mvis", out / f"{room}_{s}_no_mvis", symlinks=True)
            abl = paint(out / f"{room}_{s}_no_mvis", scene, ROOMS[room][1], SETTINGS[s][1], ["--no-mvis"])
            results[(room, s)] = row(full, m, abl)
        sheet([(SETTINGS[s][0], out / f"{room}_{s}") for s in settings], Path(__file__).parent / f"fast_{room}.png")
    extra = []
    if a.samplers:
        for s in ("demo-ddim-10", "demo-ddim-20", "demo-dpmpp-10", "demo-dpmpp-20"):
            if s in settings:
                continue
            full = out / f"sample_{s}"
            extra.append((s, row(full, paint(full, None, ROOMS["sample"][1], SETTINGS[s][1], []), None), "sample"))
    if a.profile:
        for room in rooms:
            full = out / f"{room}_demo-fast-two-band"
            extra.append(("demo-fast-two-band", row(full, paint(full, str(kitchen) if ROOMS[room][0] else None,
                                                                ROOMS[room][1], SETTINGS["demo-fast-two-band"][1],
                                                                []), None), room))
    noise = []
    if a.noise:
        # At 50 steps stage 1 alone (its consistency RMSE against the full demo-50 run's stage-1 figure); at 4 steps
        # the whole run.
        st1 = paint(out / "sample_demo-50-texture_stage1", None, ROOMS["sample"][1], SETTINGS["demo-50-texture"][1],
                    ["--stage1-only"])
        base = json.loads((out / "sample_demo-50" / "metrics.json").read_text())
        noise.append(f"- 50 DDPM steps, stage 1 (MVIS) consistency RMSE: view noise "
                     f"{base['consistency_rmse_stage1']:.4f}, texture noise {st1['consistency_rmse_stage1']:.4f}")
        full = out / "sample_demo-fast-view"
        extra.append(("demo-fast-view", row(full, paint(full, None, ROOMS["sample"][1],
                                                        SETTINGS["demo-fast-view"][1], []), None), "sample"))

    def cells(r):
        seam = "-" if r["seam"] is None else f"{r['seam']:.2f}"
        ratio = "-" if r["no_mvis_ratio"] is None else f"{r['no_mvis_ratio']:.2f}"
        return (f"{r['wall_s']:.0f} | {r['nfe']} | {r['rmse']:.4f} | {r['unpainted']:.4f} | {seam} | "
                f"{r['style']:.2f} | {ratio}")

    text = [f"Machine: {describe()}. Command: `python benchmarks/fast.py {' '.join(sys.argv[1:])}`.", "",
            "| room | setting | wall s | NFE | consistency RMSE | novel-view unpainted | largest stage seam | "
            "style acc. | w/o MVIS / full |", "|---|---|---|---|---|---|---|---|---|"]
    for (room, s), r in results.items():
        text.append(f"| {room} | {SETTINGS[s][0]} | {cells(r)} |")
    for s, r, room in extra:
        text.append(f"| {room} | {SETTINGS[s][0]} | {cells(r)} |")
    if "demo-50" in settings and "demo-fast" in settings:
        text += ["", "demo-fast against demo at 50 DDPM steps, same run (acceptance: style >= 0.9, RMSE <= 1.1x, "
                 "unpainted <= 0.001, largest seam no higher, w/o MVIS / full >= 1.5, wall <= 0.2x):", ""]
        for room in rooms:
            f, b = results[(room, "demo-fast")], results[(room, "demo-50")]
            text.append(f"- {room}: wall {f['wall_s'] / b['wall_s']:.2f}x, RMSE {f['rmse'] / b['rmse']:.2f}x, "
                        f"style {f['style']:.2f} (demo {b['style']:.2f}), unpainted {f['unpainted']:.4f}, "
                        f"largest seam {f['seam']:.2f} vs {b['seam']:.2f}, w/o MVIS / full {f['no_mvis_ratio']:.2f} "
                        f"(demo {b['no_mvis_ratio']:.2f})")
    if noise:
        text += ["", "The shared noise texture against view noise, sample room:", ""] + noise + [
            f"- demo-fast, whole run: view noise {next(r for n, r, _ in extra if n == 'demo-fast-view')['rmse']:.4f}, "
            f"texture noise "
            f"{results[('sample', 'demo-fast')]['rmse']:.4f}" if ("sample", "demo-fast") in results else ""]
    if reuse:
        text += ["", f"The w/o MVIS runs of {', '.join(sorted(reuse))} were taken from "
                 f"{a.reuse_no_mvis.partition('@')[2]}, an earlier run of this benchmark whose code paints them the "
                 "same (only their RMSE is reported)."]
    block = "\n".join(text)
    print(block)
    (out / "fast.json").write_text(json.dumps({f"{k[0]}/{k[1]}": v for k, v in results.items()}, indent=1))
    if not a.no_write:
        write_section("fast", block)


if __name__ == "__main__":
    main()
