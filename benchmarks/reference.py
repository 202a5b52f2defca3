"""Reference images on this machine (issue #54): the demo model with its image adapter, and sdxl-random with the
random IP-Adapter.

    python benchmarks/reference.py [--parts held-out,instance,sdxl] [--seeds 5] [--setting fast|paper]
                                   [--out runs/reference-bench] [--no-write]

- held-out: held-out procedural bedrooms (seeds neither the demo model nor its adapter saw) painted with the prompt
  "A bedroom", from a reference of each style X (a global view of another held-out room in style X), and without
  one. Style accuracy for X (training.style.style_report: the share of parts whose mean colour is nearest X's
  palette) with the reference, and the same prompt's accuracy for X without it.
- instance: the sample room with `--instance-reference double_bed=IMG`, IMG a rendered industrial room, against
  the same seed without it, over --seeds seeds: the bed's colour distance to IMG (metrics "reference": mean CIELAB
  delta E of the painted texels' mean colour to the image's) with and without; and every other instance's
  distance to its own texture of the run without the reference, against the seed-to-seed distance of the runs
  without it (seed s against seed s + 1). Both ways of `reference.instance_stage1`: masked (the image acts in
  stage 1 inside the bed's pixels, the issue's design) and none (in the bed's stage-2 rig alone).
- sdxl: sdxl-random in bf16 with the random IP-Adapter (ip-adapter_sdxl's shapes, ViT-bigG encoder) paints the
  sample room at 64 px, 2 views per rig: wall time and peak RSS of the command.

Paints are `roompainter paint` child processes, one after another. --setting fast (default) samples with
dpmpp-2m at 10 steps, the multistep setting RESULTS "fast" measured as consistent as the fast demo with style
1.00, so its 21 paints take about 40 minutes here; paper: 50 DDPM steps. The reference scale is the demo adapter's
profile's (2; RESULTS "adapter_training"). No PBR maps (--pbr none: they read the painted
colours and change none of the figures). A contact sheet (reference image, without, with: each run's first novel
view) goes to benchmarks/reference_<part>.png. Finished run folders are reused. The tables go into RESULTS.md
between the "reference" markers.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report import describe, timed_paint_rss, write_section  # noqa: E402

import numpy as np  # noqa: E402
import torch  # noqa: E402
from PIL import Image, ImageDraw  # noqa: E402

from roompainter.evaluate import load_run  # noqa: E402
from roompainter.metrics import delta_e, mean_colour_distance  # noqa: E402
from roompainter.scene.compose import save_glb  # noqa: E402
from roompainter.training.data import reference_view  # noqa: E402
from roompainter.training.materials import STYLES  # noqa: E402
from roompainter.training.rooms import random_room  # noqa: E402
from roompainter.training.style import style_report  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
# Painted: random-room seeds no training used (the demo model's: 0-23, its adapter's: 0-5) and no tuning either
# (the adapter's profile was chosen on room 920_001 from references of room 920_101).
HELD_OUT = (920_003, 920_004)
REFERENCE_ROOM = 920_102           # the references: views of another held-out room
SETTINGS = {"fast": ["--model", "demo", "--sampler", "dpmpp-2m", "--steps", "10"], "paper": ["--model", "demo"]}
SDXL = ["--model", "sdxl-random", "--dtype", "bf16", "--res", "64", "--steps", "2", "--sampler", "ddim",
        "--set", "rigs.global_.views=2", "--set", "rigs.room.views=2", "--set", "rigs.furniture.views=2",
        "--set", "rigs.furniture.top_views=0"]


def paint(out: Path, flags: list[str]) -> tuple[dict, float]:
    """`roompainter paint` into `out` (or its finished folder); (metrics, wall seconds). The paint's own peak RSS
    is kept beside its wall time, in out/rss_gb.txt."""
    wall_file, rss_file = out / "wall_s.txt", out / "rss_gb.txt"
    if (out / "metrics.json").exists() and wall_file.exists():
        return json.loads((out / "metrics.json").read_text()), float(wall_file.read_text())
    cmd = [sys.executable, "-m", "roompainter.cli.main", "paint", "--out", str(out), "--quiet", "--force",
           "--pbr", "none", *flags]
    wall, rss = timed_paint_rss(cmd, str(out))
    wall_file.write_text(f"{wall:.1f}\n")
    rss_file.write_text(f"{rss:.2f}\n")
    return json.loads((out / "metrics.json").read_text()), wall


def save(img: np.ndarray, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    if not path.exists():
        Image.fromarray(img).save(path)
    return path


def first_view(run: Path) -> np.ndarray:
    return np.asarray(Image.open(run / "previews" / "preview00.png").convert("RGB"))


def sheet(rows: list[tuple[str, list[np.ndarray]]], cols: list[str], dest: Path, tile: int = 256) -> None:
    """A grid: one row per (label, images), the columns titled."""
    w, h = 160 + tile * len(cols), 24 + tile * len(rows)
    out = Image.new("RGB", (w, h), (24, 24, 24))
    d = ImageDraw.Draw(out)
    for j, c in enumerate(cols):
        d.text((160 + j * tile + 4, 6), c, fill=(230, 230, 230))
    for i, (label, imgs) in enumerate(rows):
        d.text((6, 24 + i * tile + tile // 2), label, fill=(230, 230, 230))
        for j, im in enumerate(imgs):
            out.paste(Image.fromarray(im).resize((tile, tile)), (160 + j * tile, 24 + i * tile))
    out.save(dest)


def held_out(root: Path, setting: list[str]) -> dict:
    refs = {x: save(reference_view(REFERENCE_ROOM, x), root / "refs" / f"{x}.png") for x in STYLES}
    res = {"with": {x: [] for x in STYLES}, "without": {x: [] for x in STYLES}, "walls": []}
    rows = []
    for seed in HELD_OUT:
        glb = root / "scenes" / f"room_{seed}.glb"
        if not glb.exists():
            glb.parent.mkdir(parents=True, exist_ok=True)
            save_glb(random_room(seed), glb)
        base = root / f"room_{seed}"
        _, wall = paint(base / "none", [str(glb), "--prompt", "A bedroom", *setting])
        res["walls"].append(wall)
        none = load_run(base / "none")
        for x in STYLES:
            res["without"][x].append(style_report(none, x)["style_accuracy"])
            run = base / x
            _, wall = paint(run, [str(glb), "--prompt", "A bedroom", "--reference", str(refs[x]), *setting])
            res["walls"].append(wall)
            res["with"][x].append(style_report(load_run(run), x)["style_accuracy"])
            rows.append((f"room {seed}, {x}", [np.asarray(Image.open(refs[x])), first_view(base / "none"),
                                               first_view(run)]))
    sheet(rows, ["reference image", "without (\"A bedroom\")", "with the reference"],
          ROOT / "benchmarks" / "reference_held_out.png")
    return res


# reference.instance_stage1 -> the folder suffix of its runs (masked: the design, and the default)
MODES = {"masked": "bed", "none": "bed_stage2"}


def instance(root: Path, setting: list[str], seeds: int) -> dict:
    img_path = save(reference_view(REFERENCE_ROOM, "industrial"), root / "refs" / "industrial.png")
    img = torch.from_numpy(np.asarray(Image.open(img_path).convert("RGB"))).float() / 255
    runs = {}
    rows, walls = [], []
    for s in range(seeds + 1):            # seed `seeds` only for the last seed-to-seed pair
        m, wall = paint(root / f"sample_s{s}_none", ["--seed", str(s), *setting])
        walls.append(wall)
        runs[("without", s)] = load_run(root / f"sample_s{s}_none")
        if s < seeds:
            for mode, suffix in MODES.items():
                m, wall = paint(root / f"sample_s{s}_{suffix}", [
                    "--seed", str(s), "--instance-reference", f"double_bed={img_path}",
                    "--set", f"reference.instance_stage1={mode}", *setting])
                walls.append(wall)
                runs[(mode, s)] = load_run(root / f"sample_s{s}_{suffix}")
            rows.append((f"seed {s}", [np.asarray(Image.open(img_path)), first_view(root / f"sample_s{s}_none")]
                         + [first_view(root / f"sample_s{s}_{suffix}") for suffix in MODES.values()]))
    sheet(rows, ["reference (the bed's)", "without"] + [f"with, instance_stage1 {m}" for m in MODES],
          ROOT / "benchmarks" / "reference_instance.png")

    def texels(run, name):
        k = next(i for i, inst in enumerate(run.scene.instances) if inst.name == name)
        sl = slice(run.textures.offsets[k], run.textures.offsets[k + 1])
        return run.textures.data[sl][run.painted[sl]].float()

    def mean(run, name):
        return texels(run, name).mean(0)

    names = [i.name for i in runs[("without", 0)].scene.instances]
    bed = [[mean_colour_distance(texels(runs[(key, s)], "double_bed"), img) for key in (*MODES, "without")]
           for s in range(seeds)]
    others = {}
    for n in names:
        if n == "double_bed":
            continue
        change = [float(np.mean([delta_e(mean(runs[(mode, s)], n), mean(runs[("without", s)], n))
                                 for s in range(seeds)])) for mode in MODES]
        seed_to_seed = [delta_e(mean(runs[("without", s)], n), mean(runs[("without", s + 1)], n))
                        for s in range(seeds)]
        others[n] = (change, float(np.mean(seed_to_seed)))
    return {"bed": bed, "others": others, "walls": walls}


def sdxl(root: Path) -> dict:
    img = save(reference_view(REFERENCE_ROOM, "Japanese"), root / "refs" / "Japanese.png")
    out = root / "sdxl_random"
    m, wall = paint(out, [*SDXL, "--reference", str(img)])
    rss = float((out / "rss_gb.txt").read_text())
    return {"wall": wall, "rss": rss, "nfe": m["nfe"], "adapter": m.get("reference", {})}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--parts", default="held-out,instance", help="held-out, instance, sdxl (comma-separated)")
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--setting", choices=list(SETTINGS), default="fast")
    ap.add_argument("--out", default="runs/reference-bench")
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args()
    root = Path(a.out)
    setting = SETTINGS[a.setting]
    parts = a.parts.split(",")
    text = [f"Machine: {describe()}. Command: `python benchmarks/reference.py --parts {a.parts} --seeds {a.seeds} "
            f"--setting {a.setting}`; paints with `{' '.join(setting)} --pbr none`.", ""]
    if "held-out" in parts:
        r = held_out(root / "held_out", setting)
        text += ["Held-out procedural bedrooms " + ", ".join(map(str, HELD_OUT)) + ", prompt \"A bedroom\", the "
                 f"reference a global view of room {REFERENCE_ROOM} in style X (contact sheet "
                 "`benchmarks/reference_held_out.png`):", "",
                 "| style X | accuracy with the reference | without | difference |", "|---|---|---|---|"]
        w_all, n_all = [], []
        for x in STYLES:
            w, n = float(np.mean(r["with"][x])), float(np.mean(r["without"][x]))
            w_all.append(w)
            n_all.append(n)
            text.append(f"| {x} | {w:.2f} | {n:.2f} | {w - n:+.2f} |")
        w, n = float(np.mean(w_all)), float(np.mean(n_all))
        text += [f"| **mean over the four** | **{w:.2f}** | **{n:.2f}** | **{w - n:+.2f}** |", "",
                 f"Acceptance: with >= 0.8 ({'met' if w >= 0.8 else 'missed'}); at least 0.3 above without "
                 f"({'met' if w - n >= 0.3 else 'missed'}). Wall time per paint {np.mean(r['walls']):.0f} s.", ""]
    if "instance" in parts:
        r = instance(root / "instance", setting, a.seeds)
        text += [f"The sample room, `--instance-reference double_bed=IMG` (IMG: room {REFERENCE_ROOM}, industrial), "
                 f"against the same seed without it, seeds 0-{a.seeds - 1}, with each `reference.instance_stage1` "
                 "(masked: the image acts in stage 1 inside the bed's pixels, the issue's design and the default; "
                 "none: in the bed's stage-2 rig alone; contact sheet `benchmarks/reference_instance.png`):", "",
                 "| seed | bed's delta E to IMG, masked | none | without the reference |", "|---|---|---|---|"]
        text += [f"| {s} | " + " | ".join(f"{v:.1f}" for v in row) + " |" for s, row in enumerate(r["bed"])]
        closer = [sum(row[i] < row[-1] for row in r["bed"]) for i in range(len(MODES))]
        text += ["", "Closer with the reference: " + "; ".join(f"{m} in {c} of {a.seeds} seeds"
                                                              for m, c in zip(MODES, closer))
                 + " (acceptance: at least 4).", "",
                 "| other instance | delta E with vs without (seed mean), masked | none | seed to seed, without |",
                 "|---|---|---|---|"]
        within = [0] * len(MODES)
        for n, (change, v) in r["others"].items():
            within = [w + (c <= v) for w, c in zip(within, change)]
            text.append(f"| {n} | " + " | ".join(f"{c:.2f}" for c in change) + f" | {v:.2f} |")
        text += ["", "Other instances within the seed-to-seed variation: " + "; ".join(
            f"{m} {w} of {len(r['others'])}" for m, w in zip(MODES, within)) + ".", ""]
    if "sdxl" in parts:
        r = sdxl(root)
        text += [f"sdxl-random in bf16 with the random IP-Adapter (ip-adapter_sdxl's shapes, ViT-bigG encoder), the "
                 f"sample room at 64 px, 2 views per rig (`{' '.join(SDXL)} --reference IMG`): wall {r['wall']:.0f} s, "
                 f"NFE {r['nfe']}, peak RSS {r['rss']:.1f} GB (acceptance: at most 16).", ""]
    body = "\n".join(text)
    print(body)
    if not a.no_write:
        write_section("reference", "### Reference images (`benchmarks/reference.py`)\n" + body)
    return 0


if __name__ == "__main__":
    sys.exit(main())
