"""The demo model's evidence (issue #14): style and material accuracy, texture detail, the ablation over seeds,
and its time against `tiny`, on the sample bedroom and on the test meshes assembled into a kitchen (a room the
demo model never saw in training).

    python benchmarks/demo_model.py [--steps 20] [--seeds 0,1,2] [--parts time,styles,fixture,ablation]
                                    [--out runs/demo-bench] [--no-write]

Every run is a normal run folder (rerunning resumes and skips finished runs). Style, material and detail come
from `roompainter.training.style.style_report` (per part: the room frame's floor, walls and ceiling, and each
piece): the share of parts whose mean colour is nearest to the prompt's style's palette for their material
class (chance: 1 / number of styles), the share nearest to their own class's palette within the style, and the
mean gradient of the painted texture over that of the procedural training texture on the same atlas. The time
part paints the sample room with the defaults (50 steps, native resolution) once with `demo` and once with
`tiny`. Tables go into RESULTS.md between the demo markers.
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report import describe, paint_variant, write_section  # noqa: E402

from roompainter.timing import PARTS  # noqa: E402

from roompainter.evaluate import LearnedScores, evaluate, load_run  # noqa: E402
from roompainter.files import slug  # noqa: E402
from roompainter.scene.compose import fixture_room, save_glb  # noqa: E402
from roompainter.training.materials import STYLES  # noqa: E402
from roompainter.training.style import style_report  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
VARIANTS = [("full", "RoomPainter (full)", []), ("no_attn", "w/o attention", ["sampler.attention=false"]),
            ("no_mvis", "w/o MVIS", ["sampler.use_mvis=false"]), ("no_mvrs", "w/o MVRS", ["sampler.use_mvrs=false"]),
            # The phase boundaries as the paper writes them (fractions of T for 1024 px views), not moved to the
            # view size (sampler.phase_reference_res, the default).
            ("paper_phases", "full, the paper's t fractions unmoved", ["sampler.phase_reference_res=0"]),
            # The paper's dynamic merge (Eq. 5): one band, the similarity masks as the only weights; not the
            # two-band merge (texture.detail_exponent) with weights feathered to the view borders.
            ("paper_merge", "full, the paper's merge", ["texture.detail_exponent=0", "texture.border_feather_px=0"]),
            ("one_band", "full, one-band merge (border feather kept)", ["texture.detail_exponent=0"]),
            # The paper's guidance, 10 -> 7 (for SDXL), in place of the demo model's recommended 5 -> 3.5.
            ("paper_guidance", "full, the paper's guidance 10 -> 7",
             ["sampler.guidance_start=10", "sampler.guidance_end=7"])]


def styles_table(out: Path, room: str, scene: str | None, steps: int, device: str, word: str,
                 model: str = "demo", sets: list[str] | None = None) -> tuple[list, dict]:
    """Paint (or resume) `room` in every style (config overrides `sets`); its table rows and totals."""
    lines, tot = [], {"parts": 0, "style": 0, "material": 0, "ratios": [], "instance_ratios": [], "low": [],
                      "low_instances": []}
    for style in STYLES:
        run_dir = out / f"{room}_{slug(style)}"
        paint_variant(f"A {style} style {word}", model, 0, steps, list(sets or []), scene, run_dir, device,
                      f"{room}: {style}")
        rep = style_report(load_run(run_dir), style)
        n = len(rep["parts"])
        tot["parts"] += n
        tot["style"] += sum(p["style"] == style for p in rep["parts"])
        tot["material"] += sum(p["material"] == p["class"] for p in rep["parts"])
        ratios = [p["gradient_ratio"] for p in rep["parts"] if p["gradient_ratio"] is not None]
        tot["ratios"] += ratios
        tot["instance_ratios"] += [p["gradient_ratio"] for p in rep["instances"] if p["gradient_ratio"] is not None]
        tot["low"] += [f"{style} {p['part']} {p['gradient_ratio']:.2f}" for p in rep["parts"]
                       if p["gradient_ratio"] is not None and p["gradient_ratio"] < 0.5]
        tot["low_instances"] += [f"{style} {p['instance']} {p['gradient_ratio']:.2f}" for p in rep["instances"]
                                 if p["gradient_ratio"] is not None and p["gradient_ratio"] < 0.5]
        wrong = ", ".join(f"{p['part']} ({p['style']})" for p in rep["parts"] if p["style"] != style) or "none"
        lines.append(f"| {room} | {style} | {n} | {rep['style_accuracy']:.2f} | {rep['material_accuracy']:.2f} | "
                     f"{rep['min_instance_gradient_ratio']:.2f} | {min(ratios):.2f} | {statistics.mean(ratios):.2f} | "
                     f"{wrong} |")
    return lines, tot


def seams_part(a, out: Path) -> list[str]:
    """Stage seam per instance and where the time went, on the sample room (the `time` part's run: 50 steps) and
    the fixture kitchen (--steps), Chinese, the model's defaults (its profile)."""
    kitchen = out / "fixture_kitchen.glb"
    if not kitchen.exists():
        save_glb(fixture_room(a.fixtures), str(kitchen))
    runs = {"sample bedroom": paint_variant("A Chinese style bedroom", a.model, 0, 50, [], None,
                                            out / f"time_{slug(a.model)}", a.device, "seams: sample"),
            "fixture kitchen": paint_variant("A Chinese style kitchen", a.model, 0, a.steps, [], str(kitchen),
                                             out / "seams_fixture", a.device, "seams: fixture")}
    text = ["", "Stage seam per instance (`metrics.json` `stage_seam`: the mean colour step between the texels "
            "stage 1 painted and those stage 2 painted first, where they meet, over the step inside either region; "
            "1 = the repaint continues stage 1), Chinese; the sample room at 50 steps, the kitchen at "
            f"{a.steps}:", "",
            "| room | instance | views | coverage stage 1 -> final | stage seam |", "|---|---|---|---|---|"]
    for room, m in runs.items():
        for r in m["instances"]:
            seam = "-" if r.get("stage_seam") is None else f"{r['stage_seam']:.2f}"
            text.append(f"| {room} | {r['name']} | {r['views']} | {r['coverage_stage1']:.2f} -> {r['coverage']:.2f} "
                        f"| {seam} |")
    text += ["", "Where the time went (`metrics.json` `time_breakdown`, seconds; rasterize = G-buffers and the "
             "projector's taps, once per rig; render = textures into views; projection_merge = back-projection, "
             "merge and padding):", "", "| room | stage | " + " | ".join(PARTS) + " | other | total | outside "
             "UNet + ControlNet |", "|---|---|" + "---|" * (len(PARTS) + 3)]
    for room, m in runs.items():
        for stage, b in m["time_breakdown"].items():
            if not b:
                continue
            nets = b["unet"] + b["controlnet"]
            text.append(f"| {room} | {stage} | " + " | ".join(f"{b[p]:.1f}" for p in PARTS) +
                        f" | {b['other']:.1f} | {b['total']:.1f} | {100 * (1 - nets / max(b['total'], 1e-9)):.0f}% |")
    return text


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--seeds", default="0,1,2")
    ap.add_argument("--ablation-res", type=int, default=128, help="view size of the ablation runs (0: native)")
    ap.add_argument("--parts", default="time,styles,fixture,ablation")
    ap.add_argument("--variants", default=",".join(k for k, _, _ in VARIANTS),
                    help="ablation variants to run (full is always run)")
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--out", default=str(ROOT / "runs" / "demo-bench"))
    ap.add_argument("--fixtures", default=os.environ.get("ROOMPAINTER_FIXTURES", str(ROOT / "tests" / "data")))
    ap.add_argument("--no-write", action="store_true")
    ap.add_argument("--section", default="demo", help="RESULTS.md section to write")
    ap.add_argument("--model", default="demo",
                    help="the model measured (a name or a folder; default the packaged demo)")
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    parts = a.parts.split(",")
    text = ["### The demo model (benchmarks/demo_model.py)", "",
            f"Machine: {describe()}. Command `python benchmarks/demo_model.py --steps {a.steps} --seeds {a.seeds} "
            f"--ablation-res {a.ablation_res}" + (f" --parts {a.parts} --variants {a.variants}"
                                                  if a.variants != ",".join(k for k, _, _ in VARIANTS) else "")
            + (f" --model {a.model}" if a.model != "demo" else "") + "`."]

    if "time" in parts:
        rows = []
        for model in (a.model, "tiny"):
            run_dir = out / f"time_{slug(model)}"
            t0 = time.perf_counter()
            m = paint_variant("A Chinese style bedroom", model, 0, 50, [], None, run_dir, a.device, f"time: {model}")
            rows.append((model, m["time_s"]["total"], m["nfe"], m["res"], time.perf_counter() - t0))
        ratio = rows[0][1] / rows[1][1]
        text += ["", "Sample room with the defaults (50 steps, the model's native resolution), one after the other on "
                 "this machine:", "", "| model | paint time (s) | NFE | res |", "|---|---|---|---|"]
        text += [f"| {m} | {t:.1f} | {n} | {r} |" for m, t, n, r, _ in rows]
        text += ["", f"demo / tiny time: {ratio:.2f} (target at most 1.5)."]

    tot_lines = []
    if "styles" in parts or "fixture" in parts:
        text += ["", f"Style, material and detail per style ({a.steps} steps, native resolution 256, seed 0). "
                 "Parts: the room frame's floor, walls and ceiling and every piece; style = share of parts whose "
                 "mean colour is nearest to the prompt's style's palette of their class (chance 0.25); material = "
                 "share nearest to their own class's palette within the style; gradient = painted texture's mean "
                 "gradient / the training texture's on the same atlas, per instance texture (the room frame's "
                 "texture as a whole, as the issue states the target) and per part (its floor, walls and ceiling "
                 "apart: stricter).", "",
                 "| room | style | parts | style acc. | material acc. | min gradient ratio, instances | "
                 "min gradient ratio, parts | mean gradient ratio, parts | parts in another style |",
                 "|---|---|---|---|---|---|---|---|---|"]
        for room, which, word in (("sample bedroom", None, "bedroom"), ("fixture kitchen", "fixture", "kitchen")):
            if (which is None and "styles" not in parts) or (which == "fixture" and "fixture" not in parts):
                continue
            scene = None
            if which == "fixture":
                scene = str(out / "fixture_kitchen.glb")
                if not Path(scene).exists():
                    save_glb(fixture_room(a.fixtures), scene)
            lines, tot = styles_table(out, "sample" if which is None else "fixture", scene, a.steps, a.device, word,
                                      a.model)
            text += lines
            tot_lines.append(f"{room}: style accuracy {tot['style'] / tot['parts']:.2f} over {tot['parts']} parts "
                             f"and {len(STYLES)} styles, material accuracy {tot['material'] / tot['parts']:.2f}, "
                             f"gradient ratio min {min(tot['instance_ratios']):.2f} over instances, "
                             f"{min(tot['ratios']):.2f} over parts (mean {statistics.mean(tot['ratios']):.2f}); "
                             f"instances under 0.5: {', '.join(tot['low_instances']) or 'none'}; "
                             f"parts under 0.5: {', '.join(tot['low']) or 'none'}.")
        text += [""] + tot_lines

    if "seams" in parts:
        text += seams_part(a, out)

    if "ablation" in parts:
        chosen = {"full", *a.variants.split(",")}
        variants = [v for v in VARIANTS if v[0] in chosen]
        seeds = [int(s) for s in a.seeds.split(",") if s.strip()]
        learned = LearnedScores("cpu")
        per = {k: [] for k, _, _ in variants}
        for key, label, sets in variants:
            for seed in seeds:
                # 128 px runs keep their old folder names; other sizes get their own.
                run_dir = out / (f"abl_{key}_s{seed}" + (f"_r{a.ablation_res}" if a.ablation_res != 128 else ""))
                paint_variant("A Chinese style bedroom", a.model, a.ablation_res, a.steps, sets + [f"seed={seed}"],
                              None,
                              run_dir, a.device, f"ablation {label} seed {seed}")
                r = evaluate([str(run_dir)], "cpu", learned)["runs"][0]
                rep = style_report(load_run(run_dir), "Chinese")
                per[key].append({"rmse": r["consistency_rmse"], "seam": r["seam_score"],
                                 "unpainted": r["novel_view_unpainted"], "style": rep["style_accuracy"],
                                 "detail": rep["min_instance_gradient_ratio"]})
        text += ["", f"Ablation on the sample bedroom, \"A Chinese style bedroom\", {a.steps} steps, "
                 f"{a.ablation_res or 'native'} px views, seeds {a.seeds}: mean ± standard deviation over the seeds; "
                 "detail = the smallest gradient ratio over the instance textures (style_report).",
                 "",
                 "| method | consistency RMSE ↓ | seam ↓ | unpainted ↓ | style acc. ↑ | detail ↑ |",
                 "|---|---|---|---|---|---|"]

        def ms(key, m):
            v = [x[m] for x in per[key]]
            return statistics.mean(v), (statistics.stdev(v) if len(v) > 1 else 0.0)
        for key, label, _ in variants:
            cells = [f"{ms(key, m)[0]:.4f} ± {ms(key, m)[1]:.4f}"
                     for m in ("rmse", "seam", "unpainted", "style", "detail")]
            text.append(f"| {label} | " + " | ".join(cells) + " |")
        notes = []
        for key, label, _ in variants[1:]:
            for m, name in (("rmse", "consistency RMSE"), ("seam", "seam"), ("unpainted", "unpainted"),
                            ("style", "style accuracy"), ("detail", "detail")):
                (a0, s0), (a1, s1) = ms("full", m), ms(key, m)
                if abs(a1 - a0) > 2 * max(s0, s1, 1e-9):
                    notes.append(f"{label}: {name} {a1:.4f} vs full {a0:.4f}")
        text += ["", "Differences larger than twice the larger seed-to-seed standard deviation: "
                 + ("; ".join(notes) if notes else "none") + "."]
        if "no_mvis" in per:
            ratio = ms("no_mvis", "rmse")[0] / max(ms("full", "rmse")[0], 1e-9)
            each = [x["rmse"] / max(y["rmse"], 1e-9) for x, y in zip(per["no_mvis"], per["full"])]
            text.append(f"w/o MVIS / full consistency RMSE: {ratio:.2f} on the means; per seed "
                        + ", ".join(f"{x:.2f}" for x in each) + " (target at least 1.5).")
            if "paper_phases" in per:
                ratio = ms("no_mvis", "rmse")[0] / max(ms("paper_phases", "rmse")[0], 1e-9)
                each = [x["rmse"] / max(y["rmse"], 1e-9) for x, y in zip(per["no_mvis"], per["paper_phases"])]
                text.append(f"w/o MVIS / full with the paper's t fractions unmoved: {ratio:.2f} on the means; per "
                            "seed " + ", ".join(f"{x:.2f}" for x in each) + ".")
    block = "\n".join(text)
    print(block)
    if not a.no_write:
        write_section(a.section, block)


if __name__ == "__main__":
    main()
