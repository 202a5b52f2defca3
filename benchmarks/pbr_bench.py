"""The PBR step's evidence (issue #31): the demo estimator on rooms it never saw, and what the step costs.

    python benchmarks/pbr_bench.py [--parts views,merged,paint,time] [--steps 10] [--out runs/pbr-bench] [--no-write]
                                   [--set KEY=VALUE]

- views: held-out procedural rooms (seeds no training used) rendered shaded and unlit, as the estimator's
  training data are (training/pbr.py `room_views`), the estimator told which (its `lit` plane). Per pixel of
  the foreground: roughness MAE, metallic accuracy (estimate > 0.5 against the truth), and the albedo's error
  against that of the shaded image itself.
  For the shaded views, how much lighting the estimate takes out: each view's mean log-shading in linear light
  (log shaded - log albedo), true and estimated, their spread across views and correlation, and the error left
  by an oracle that divides out each view's true mean shading (what a perfect per-view gain would reach).
  And the shaded views by style: the errors and the mean sRGB levels of the truth, the view and the estimate.
- paint: a held-out procedural room and the fixture kitchen painted by the demo model in each of the four
  styles (every stage, the PBR step with the demo estimator). Per part (the room frame's floor, walls and ceiling
  by texel normal, and each piece; training/style.py `parts`), against the part's true material (its class in
  the prompt's style, training/materials.py STYLE_SURFACES): the roughness MAE over its painted texels (those
  the PBR step's views saw: elsewhere the maps are the seam padding's fill) and the share of them whose metallic
  is right; beside them the baseline that predicts the training mean everywhere. Parts no view saw (the
  kitchen's floor slab has sides and an underside) are listed apart; the misses counted over all texels too.
- merged: the held-out rooms' stage-2 views (the demo model's profile) rendered shaded from their true materials
  and put through the PBR step's estimate and merge, per texel: the merged albedo's error against that of the
  merged shaded views themselves (what the colour texture of a shaded painting would be), with each view lit by
  its own lights (as a model paints each view) and with one set of lights for the whole room.
- time: the sample room painted by the demo model with the defaults; the PBR step's share of the paint.
- marigold: Marigold's full-size architecture with random weights (`--pbr marigold-random`) on --marigold-views
  views of 1024 px at its processing resolution (default 768) and 4 steps: seconds per view, peak memory
  (`--marigold-size tiny` runs the test-size build, to check the script on a CPU).
- marigold-paint: the whole path on the full-size random-weights build: the sample room painted by the tiny
  model (3 views a rig, 3 steps) with `--pbr marigold-random` at processing resolution --marigold-res (default
  here 128) and 1 step; the PBR step's time and the maps it exported.

Runs are normal run folders (rerunning resumes). Tables go into RESULTS.md between the pbr markers.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report import describe, paint_variant, write_section  # noqa: E402

import numpy as np  # noqa: E402
import torch  # noqa: E402

from roompainter.evaluate import load_run  # noqa: E402
from roompainter.files import slug  # noqa: E402
from roompainter.intrinsics.estimators import DEMO_FOLDER, load_estimator  # noqa: E402
from roompainter.scene.compose import fixture_room, save_glb  # noqa: E402
from roompainter.training.materials import STYLES, surface  # noqa: E402
from roompainter.training.pbr import linear_to_srgb, room_views, srgb_to_linear  # noqa: E402
from roompainter.training.rooms import random_room  # noqa: E402
from roompainter.training.style import palettes, parts  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
HELD_OUT = (910_001, 910_002, 910_003)      # random-room seeds no training of the demo model or estimator used


# The estimator measured: "demo" (the shipped one) or the folder of another (`--estimator`, a training run's
# OUT/model), so that new weights are measured before they replace the shipped ones.
ESTIMATOR = "demo"


def train_mean() -> dict:
    folder = DEMO_FOLDER if ESTIMATOR == "demo" else Path(ESTIMATOR)
    return json.loads((folder / "roompainter.json").read_text())["train_mean"]


def views_part() -> list[str]:
    est = load_estimator(ESTIMATOR)
    mean = train_mean()
    rows, by_style = [], {s: torch.zeros(7, dtype=torch.float64) for s in STYLES}
    for seed in HELD_OUT:
        d = room_views(seed, 256, 3)
        mask = torch.from_numpy(d["mask"])
        alb = torch.from_numpy(d["albedo"]).float() / 255
        rough_t = torch.from_numpy(d["roughness"]).float()[mask] / 255
        metal_t = torch.from_numpy(d["metallic"] > 127)[mask]
        for key in ("shaded", "albedo"):
            img = torch.from_numpy(d[key]).float() / 255
            est.shaded = key == "shaded"                   # what pbr.shaded_input tells it in a paint
            out = est(img, torch.from_numpy(d["geometry"]).float() / 255 if est.takes_geometry else None)
            r = {"room": seed, "input": "shaded" if key == "shaded" else "unlit", "views": int(len(mask)),
                 "rough_mae": float((out[..., 3][mask] - rough_t).abs().mean()),
                 "rough_base": float((mean["roughness"] - rough_t).abs().mean()),
                 "metal_acc": float(((out[..., 4][mask] > 0.5) == metal_t).float().mean()),
                 "metal_base": float(((mean["metallic"] > 0.5) == metal_t).float().mean()),
                 "metal_acc_metal": float((out[..., 4][mask][metal_t] > 0.5).float().mean()) if metal_t.any()
                 else None,
                 "albedo_err": float((out[..., :3] - alb).abs()[mask].mean()),
                 "input_err": float((img - alb).abs()[mask].mean())}
            if key == "shaded":
                shading = _shading(img, out[..., :3], alb, mask)
                levelled = shading.pop("levelled")
                r.update(shading)
                for si, style in enumerate(STYLES):       # foreground pixels' errors and mean sRGB levels
                    m = mask & torch.from_numpy(d["style"] == si)[:, None, None]
                    by_style[style] += torch.tensor([float((out[..., :3] - alb).abs()[m].sum() / 3),
                                                     float((img - alb).abs()[m].sum() / 3), float(alb[m].sum() / 3),
                                                     float(img[m].sum() / 3), float(out[..., :3][m].sum() / 3),
                                                     float(m.sum()), float((levelled - alb).abs()[m].sum() / 3)],
                                                    dtype=torch.float64)
            rows.append(r)
    lines = ["| room seed | input | views | roughness MAE | baseline | metallic acc. | baseline | metal pixels "
             "found | albedo error | input's error | ratio |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        mm = "-" if r["metal_acc_metal"] is None else f"{r['metal_acc_metal']:.3f}"
        lines.append(f"| {r['room']} | {r['input']} | {r['views']} | {r['rough_mae']:.3f} | {r['rough_base']:.3f} | "
                     f"{r['metal_acc']:.3f} | {r['metal_base']:.3f} | {mm} | {r['albedo_err']:.3f} | "
                     f"{r['input_err']:.3f} | " + (f"{r['albedo_err'] / r['input_err']:.2f} |" if r["input"] == "shaded"
                                                   else "- |"))
    sh = [r for r in rows if r["input"] == "shaded"]
    lines += ["", "How much lighting the estimate takes out of the shaded views (per view: the mean log-shading in "
              "linear light over the foreground):", "",
              "| room seed | views | true: spread across views | estimated: spread | correlation | true spread "
              "within a view | oracle per-view gain: error | its ratio | estimate at each view's true level: error "
              "| its ratio |", "|---|---|---|---|---|---|---|---|---|---|"]
    lines += [f"| {r['room']} | {r['views']} | {r['shade_sd']:.3f} | {r['shade_sd_est']:.3f} | {r['shade_corr']:.2f} "
              f"| {r['shade_within']:.3f} | {r['oracle_err']:.3f} | {r['oracle_err'] / r['input_err']:.2f} | "
              f"{r['level_err']:.3f} | {r['level_err'] / r['input_err']:.2f} |" for r in sh]
    lines += ["", "The shaded views by style (all three rooms; mean sRGB level over the foreground):", "",
              "| style | albedo error | input's error | ratio | true albedo | shaded view | estimate "
              "| estimate at each view's true level: ratio |", "|---|---|---|---|---|---|---|---|"]
    for style, sums in by_style.items():
        err, err_in, true, view, estimate, _, level = (sums / sums[5]).tolist()
        lines.append(f"| {style} | {err:.3f} | {err_in:.3f} | {err / err_in:.2f} | {true:.3f} | {view:.3f} | "
                     f"{estimate:.3f} | {level / err_in:.2f} |")
    worst = max(r["albedo_err"] / r["input_err"] for r in sh)
    lines.append(f"\nShaded views: albedo error at most {worst:.2f} of the shaded image's own (target at most 0.5); "
                 f"roughness MAE at most {max(r['rough_mae'] for r in rows):.3f}; metallic accuracy at least "
                 f"{min(r['metal_acc'] for r in rows):.3f}.")
    return lines


def _shading(img: torch.Tensor, est: torch.Tensor, alb: torch.Tensor, mask: torch.Tensor) -> dict:
    """Shaded views (N, H, W, 3) sRGB, their estimated and true albedo, foreground (N, H, W): the per-view mean
    log-shading, true and estimated (linear light), the error an oracle per-view gain leaves, and the estimate's
    error where each view's estimate is brought to the truth's mean level by one gain (linear light): what is
    left once the view's overall brightness, which a view alone cannot tell from its albedo, is right
    ("levelled", (N, H, W, 3), all views)."""
    def log_lin(x):
        return torch.log(srgb_to_linear(x).clamp_min(1e-3))

    keep = mask.flatten(1).any(1)
    all_est = est
    img, est, alb, mask = img[keep], est[keep], alb[keep], mask[keep]
    true_s, est_s = log_lin(img) - log_lin(alb), log_lin(img) - log_lin(est)
    t = torch.stack([true_s[i][mask[i]].mean() for i in range(len(mask))])
    e = torch.stack([est_s[i][mask[i]].mean() for i in range(len(mask))])
    within = torch.stack([true_s[i][mask[i]].std() for i in range(len(mask))]).mean()
    gained = linear_to_srgb(srgb_to_linear(img) * torch.exp(-t)[:, None, None, None])
    levelled = all_est.clone()
    levelled[keep] = linear_to_srgb(srgb_to_linear(est) * torch.exp(e - t)[:, None, None, None])
    return {"shade_sd": float(t.std()), "shade_sd_est": float(e.std()),
            "shade_corr": float(torch.corrcoef(torch.stack([t, e]))[0, 1]), "shade_within": float(within),
            "oracle_err": float((gained - alb).abs()[mask].mean()),
            "level_err": float((levelled[keep] - alb).abs()[mask].mean()), "levelled": levelled}


def merged_part() -> list[str]:
    """Shaded paintings of the held-out rooms through the PBR step's merge: the albedo error of the merged maps
    against that of the merged shaded views (what the colour texture of a shaded painting would be), and that of
    the same views' true albedo merged (the floor the views' resolution leaves any estimate)."""
    from roompainter.atlas import unwrap_scene
    from roompainter.config import Config
    from roompainter.diffusion.models import model_profile
    from roompainter.intrinsics.bake import surface_set
    from roompainter.intrinsics.net import geometry_planes
    from roompainter.render import make_rasterizer
    from roompainter.sampling.mvrs import instance_views
    from roompainter.training.materials import room_params
    from roompainter.training.pbr import shade_views, true_surfaces

    cfg = Config()
    cfg.model.name = "demo"
    prof = model_profile("demo", "cpu")
    cfg.apply_profile(prof.recommends)
    res = cfg.render.res or prof.native_res
    est = load_estimator(ESTIMATOR)
    est.shaded = True
    rows = []
    for seed in HELD_OUT:
        scene = unwrap_scene(random_room(seed), cfg.atlas)
        rast = make_rasterizer(scene, "gl", "cpu")
        try:
            maps = rast.texel_maps()
            sizes = [int(i.texture_size or 0) for i in scene.instances]
            valid = torch.cat([m.valid.reshape(-1) for m in maps])
            geo = surface_set(maps, sizes, valid, "cpu")
            rigs = [(k, instance_views(scene, k, cfg, res, rast, maps, sizes)) for k in range(len(scene)) if sizes[k]]
        finally:
            rast.release()
        for style in STYLES:
            truth = true_surfaces(scene, maps, sizes, valid, style, room_params(seed), geo)
            for lights in ("per view", "one set"):
                gen = torch.Generator().manual_seed(seed)
                # merged est., merged input, texels, views' est., views' input, merged true albedo
                acc = torch.zeros(6, dtype=torch.float64)
                npx = 0
                for k, v in rigs:
                    img = v.projector.render(truth, background=(0.0,) * truth.channels)
                    eyes = torch.tensor(np.array([c.eye for c in v.rig.cameras]), dtype=torch.float32)
                    args = (img[..., :3], img[..., 3], img[..., 4], img[..., 5:8], img[..., 8:11] /
                            img[..., 8:11].norm(dim=-1, keepdim=True).clamp_min(1e-6), eyes, scene.room_bounds)
                    shaded = shade_views(*args, gen) if lights == "per view" else torch.cat([
                        shade_views(*(t[i:i + 1] for t in args[:6]), args[6], torch.Generator().manual_seed(seed))
                        for i in range(len(img))])
                    mask = v.mask
                    shaded = torch.where(mask[..., None], shaded, torch.zeros_like(shaded))
                    out = est(shaded, geometry_planes(img[..., 5:8], img[..., 8:11], mask, v.rig.cameras,
                                                      scene.room_bounds))
                    m_est, seen = v.projector.merge(out[..., :3], cfg.texture.exp_end)
                    m_in, _ = v.projector.merge(shaded, cfg.texture.exp_end)
                    m_true, _ = v.projector.merge(img[..., :3], cfg.texture.exp_end)
                    o = m_est.offsets
                    sel = torch.zeros_like(seen)
                    sel[o[k]:o[k + 1]] = True
                    sel &= seen & valid
                    t = truth.data[sel][:, :3]
                    acc[0] += float((m_est.data[sel] - t).abs().mean(1).sum())
                    acc[1] += float((m_in.data[sel] - t).abs().mean(1).sum())
                    acc[2] += int(sel.sum())
                    acc[3] += float((out[..., :3] - img[..., :3]).abs()[mask].mean(1).sum())
                    acc[4] += float((shaded - img[..., :3]).abs()[mask].mean(1).sum())
                    acc[5] += float((m_true.data[sel] - t).abs().mean(1).sum())
                    npx += int(mask.sum())
                rows.append({"room": seed, "style": style, "lights": lights, "texels": int(acc[2]),
                             "merged_err": float(acc[0] / acc[2]), "merged_in": float(acc[1] / acc[2]),
                             "view_err": float(acc[3] / npx), "view_in": float(acc[4] / npx),
                             "merged_true": float(acc[5] / acc[2])})
                r = rows[-1]
                print(f"{seed} {style} {lights}: merged {r['merged_err']:.3f}/{r['merged_in']:.3f}, views "
                      f"{r['view_err']:.3f}/{r['view_in']:.3f}", file=sys.stderr, flush=True)
    lines = ["| room seed | style | lights | texels | merged maps: albedo error | merged shaded views: error | ratio "
             "| per view: ratio | merged true albedo views: error (the floor) |",
             "|---|---|---|---|---|---|---|---|---|"]
    lines += [f"| {r['room']} | {r['style']} | {r['lights']} | {r['texels']} | {r['merged_err']:.3f} | "
              f"{r['merged_in']:.3f} | {r['merged_err'] / r['merged_in']:.2f} | {r['view_err'] / r['view_in']:.2f} | "
              f"{r['merged_true']:.3f} |" for r in rows]
    for lights in ("per view", "one set"):
        sel = [r for r in rows if r["lights"] == lights]
        lines.append(f"\nLights {lights}: merged-map ratio {min(r['merged_err'] / r['merged_in'] for r in sel):.2f} "
                     f"to {max(r['merged_err'] / r['merged_in'] for r in sel):.2f} (target at most 0.5); per view "
                     f"{min(r['view_err'] / r['view_in'] for r in sel):.2f} to "
                     f"{max(r['view_err'] / r['view_in'] for r in sel):.2f}.")
    return lines


def _paint_rows(run_dir: Path, style: str) -> list[dict]:
    """Per part of a finished run: its PBR maps against the part's true material over the texels the run painted
    (the PBR step's views saw them; the rest of the maps are the seam padding's fill), and over all its texels.
    A part with no painted texel gets None for the painted-texel figures."""
    from roompainter.render import make_rasterizer

    run = load_run(run_dir)
    mean = train_mean()
    rast = make_rasterizer(run.scene, run.cfg.render.backend, "cpu")
    try:
        maps = rast.texel_maps()
    finally:
        rast.release()
    offs = run.pbr.offsets
    pal = palettes()[style]
    rows = []
    for k, label, cls, sel in parts(run.scene, maps):
        s = run.pbr.sizes[k]
        if int(sel.sum()) < 16:
            continue
        seen = sel & run.painted[offs[k]:offs[k + 1]].view(s, s).cpu()
        rough, metal = surface(style, cls)
        r = {"part": label, "class": cls, "texels": int(sel.sum()), "painted": int(seen.sum()),
             "rough_true": rough, "metal_true": metal, "rough_base": abs(mean["roughness"] - rough),
             "metal_base": float((mean["metallic"] > 0.5) == (metal > 0.5))}
        for key, m in (("", seen), ("_all", sel)):
            ok = int(m.sum()) >= 16
            tex = run.pbr.data[offs[k]:offs[k + 1]].view(s, s, 5)[m]
            # What the painting model made of the part: the style's class nearest its painted mean colour.
            colour = run.textures.view(k).float()[m].mean(0).cpu()
            near = {c: float((colour - torch.tensor(v)).norm()) for c, v in pal.items()}
            r.update({"painted_as" + key: min(near, key=near.get) if ok else None,
                      "rough_mean" + key: float(tex[:, 3].mean()) if ok else None,
                      "rough_mae" + key: float((tex[:, 3] - rough).abs().mean()) if ok else None,
                      "metal_acc" + key: float(((tex[:, 4] > 0.5) == (metal > 0.5)).float().mean()) if ok else None})
        rows.append(r)
    return rows


def _misses(rows: list[dict], key: str = "") -> list[dict]:
    return [r for r in rows if r["rough_mae" + key] is not None
            and (r["rough_mae" + key] > 0.1 or r["metal_acc" + key] < 0.9)]


ROOMS = {"held-out": ("held-out room", "bedroom", "held_out.glb"),       # room: label, prompt word, its GLB
         "kitchen": ("fixture kitchen", "kitchen", "fixture_kitchen.glb")}


def paint_part(a, out: Path, room: str) -> list[str]:
    """One room (ROOMS) painted in the four styles; its per-part table (and paint_parts_<room>.json)."""
    name, word, glb = ROOMS[room]
    scene = out / glb
    save_glb(random_room(HELD_OUT[0]) if room == "held-out" else fixture_room(ROOT / "tests" / "data"), scene)
    lines = ["| room | style | parts seen | roughness MAE, mean (max) | baseline, mean | metallic acc., mean (min) | "
             "baseline, mean | parts over 0.1 MAE or under 0.9 acc. | parts no view saw | all texels: parts missed |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    detail = []
    for style in STYLES:
        run_dir = out / f"{slug(name)}_{slug(style)}"
        paint_variant(f"A {style} style {word}", "demo", 0, a.steps, [f"pbr.estimator={ESTIMATOR}", *a.set], str(scene),
                      run_dir, a.device, f"{name}: {style}")
        rows = _paint_rows(run_dir, style)
        seen = [r for r in rows if r["rough_mae"] is not None]
        n = len(seen)
        bad = [f"{r['part']} ({r['rough_mae']:.2f}, {r['metal_acc']:.2f}"
               + ("" if r["painted_as"] == r["class"] else f"; {r['class']} painted as {r['painted_as']}") + ")"
               for r in _misses(seen)]
        unseen = [r["part"] for r in rows if r["rough_mae"] is None]
        lines.append(f"| {name} | {style} | {n} of {len(rows)} | {sum(r['rough_mae'] for r in seen) / n:.3f} "
                     f"({max(r['rough_mae'] for r in seen):.3f}) | {sum(r['rough_base'] for r in seen) / n:.3f} | "
                     f"{sum(r['metal_acc'] for r in seen) / n:.3f} ({min(r['metal_acc'] for r in seen):.3f}) | "
                     f"{sum(r['metal_base'] for r in seen) / n:.3f} | {', '.join(bad) or 'none'} | "
                     f"{', '.join(unseen) or 'none'} | {len(_misses(rows, '_all'))} of {len(rows)} |")
        detail += [{"room": name, "style": style, **r} for r in rows]
    (out / f"paint_parts_{slug(room)}.json").write_text(json.dumps(detail, indent=1))
    return lines


def time_part(a, out: Path) -> list[str]:
    m = paint_variant("A Chinese style bedroom", "demo", 0, a.time_steps, [f"pbr.estimator={ESTIMATOR}"], None,
                      out / f"time_sample_{a.time_steps}", a.device, "sample room, timed")
    t, pbr = m["time_s"]["total"], m["time_s"].get("pbr", 0.0)
    return [f"Sample room, demo model, {a.time_steps} steps, demo estimator: paint {t:.1f} s in all, of which the "
            f"PBR step {pbr:.1f} s: it adds {pbr / (t - pbr):.1%} to the paint without it (target at most 15%). "
            f"Where that time goes (metrics.json time_breakdown.pbr, s): "
            + ", ".join(f"{k} {v:.1f}" for k, v in m["time_breakdown"].get("pbr", {}).items() if v >= 0.05) + "."]


def marigold_part(a) -> list[str]:
    import time

    from roompainter.intrinsics.estimators import MarigoldEstimator, build_marigold

    dev = torch.device(a.device)
    dtype = torch.bfloat16 if dev.type == "cuda" else torch.float32
    t0 = time.perf_counter()
    pipe = build_marigold(a.marigold_size, dev, dtype)
    build = time.perf_counter() - t0
    est = MarigoldEstimator(pipe, "marigold-random", 4, 1, a.marigold_res, 4, 0)
    views = torch.rand(a.marigold_views, 1024 if a.marigold_size == "full" else 64, 1024 if a.marigold_size ==
                       "full" else 64, 3)
    est(views[:1])                                   # warm-up
    if dev.type == "cuda":
        torch.cuda.synchronize()
        torch.cuda.reset_peak_memory_stats()
    t0 = time.perf_counter()
    out = est(views)
    if dev.type == "cuda":
        torch.cuda.synchronize()
    dt = time.perf_counter() - t0
    mem = torch.cuda.max_memory_allocated() / 2**30 if dev.type == "cuda" else None
    return [f"Marigold ({a.marigold_size} architecture, random weights, {str(dtype).replace('torch.', '')}) on "
            f"{describe()}: {len(views)} views of {views.shape[1]} px at processing resolution "
            f"{a.marigold_res or pipe.default_processing_resolution}, 4 steps: {dt / len(views):.2f} s per view"
            + (f", peak {mem:.1f} GiB" if mem is not None else "") + f" (built in {build:.1f} s); output "
            f"{tuple(out.shape)}."]


def marigold_paint_part(a, out: Path) -> list[str]:
    from PIL import Image

    res = a.marigold_res or 128
    run_dir = out / f"marigold_random_{res}"
    sets = ["pbr.estimator=marigold-random", f"pbr.processing_res={res}", "pbr.steps=1", "rigs.global_.views=3",
            "rigs.room.views=3", "rigs.furniture.views=3"]
    m = paint_variant("A Chinese style bedroom", "tiny", 0, 3, sets, None, run_dir, a.device, "marigold-random")
    maps = sorted((run_dir / "textures" / "roughness").glob("*.png"))
    sizes = sorted({Image.open(f).size[0] for f in maps})
    return [f"The sample room painted by the tiny model (3 steps, 3 views a rig) with `--pbr marigold-random` "
            f"(Marigold's full-size architecture, random weights) at processing resolution {res}, 1 step, on "
            f"{describe()}: the PBR step {m['time_s']['pbr']:.1f} s of {m['time_s']['total']:.1f} s; "
            f"{len(m['pbr']['instances'])} instances with maps, {len(maps)} roughness PNGs of "
            f"{'/'.join(map(str, sizes))} px; estimator `{m['pbr']['weights']}`."]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--parts", default="views,paint,time")
    ap.add_argument("--steps", type=int, default=10, help="sampling steps of the paint part's runs")
    ap.add_argument("--rooms", default="held-out,kitchen", help="the paint part's rooms: held-out, kitchen")
    ap.add_argument("--time-steps", type=int, default=50, help="sampling steps of the time part's run")
    ap.add_argument("--out", default=str(ROOT / "runs" / "pbr-bench"))
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--marigold-views", type=int, default=12)
    ap.add_argument("--marigold-res", type=int, default=0, help="processing resolution (0: the model's, 768)")
    ap.add_argument("--marigold-size", choices=("full", "tiny"), default="full")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a config override for the paint part's runs (it enters their fingerprint, pbr.* keys "
                         "too but pbr.consensus: give another --out)")
    ap.add_argument("--no-write", action="store_true")
    ap.add_argument("--estimator", default="demo",
                    help="the estimator of the views, merged and paint parts: demo (shipped) or a folder of one")
    a = ap.parse_args()
    global ESTIMATOR
    ESTIMATOR = a.estimator if a.estimator == "demo" else str(Path(a.estimator).resolve())
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    torch.set_num_threads(2)
    titles = {"views": "PBR maps: the demo estimator on held-out procedural views (per pixel)",
              "merged": "PBR maps: shaded paintings of held-out rooms through the PBR step's merge (per texel)",
              "paint": f"PBR maps: rooms painted by the demo model ({a.steps} steps), per part of the merged maps",
              "time": "PBR maps: what the step costs",
              "marigold": "PBR maps: Marigold's architecture timed",
              "marigold-paint": "PBR maps: the Marigold path end to end on its full-size random-weights build"}
    jobs = [(p, r) for p in a.parts.split(",") for r in (a.rooms.split(",") if p == "paint" else [None])]
    for part, room in jobs:
        lines = {"views": views_part, "merged": merged_part, "paint": lambda: paint_part(a, out, room),
                 "time": lambda: time_part(a, out),
                 "marigold": lambda: marigold_part(a), "marigold-paint": lambda: marigold_paint_part(a, out)}[part]()
        print("\n".join(lines), flush=True)
        if not a.no_write:
            mean = train_mean()
            write_section(f"pbr_{part}" + (f"_{slug(room)}" if room else ""), "\n".join([
                f"### {titles[part]}" + (f": {ROOMS[room][0]}" if room else "") + " (benchmarks/pbr_bench.py)\n",
                f"Machine: {describe()}. Command `python benchmarks/pbr_bench.py --parts {part}"
                + (f" --steps {a.steps} --rooms {room}" if part == "paint" else "")
                + (f" --time-steps {a.time_steps}" if part == "time" else "")
                + (f" --estimator {a.estimator}" if a.estimator != "demo" else "")
                + (f" --marigold-res {a.marigold_res}" if part.startswith("marigold") and a.marigold_res else "")
                + "`." + (f" Baseline: the training mean everywhere (roughness {mean['roughness']:.3f}, metallic "
                          f"{mean['metallic']:.3f}: never metal)." if part in ("views", "paint") else "") + "\n",
                *lines]))


if __name__ == "__main__":
    main()
