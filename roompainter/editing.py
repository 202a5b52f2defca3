"""`roompainter edit`: repaint chosen instances of a finished run with MVRS, keeping every other instance exactly.

    metrics = edit("runs/sample", EditOptions(instances=["double_bed"], prompt="red leather double bed"))

The edit is a complete run folder of its own (by default RUN_DIR/edits/<n>/): stage 1 and the untouched
instances are copied from the source run byte for byte, the named instances are repainted from their stage-2
rigs, and the exports, previews and metrics are made again. The source folder's files are only read.

Strength S = 1 regenerates an instance: nothing of its old texture is kept (its painted mask P is empty, so
the RePaint phase keeps nothing). S < 1 keeps its layout and changes its look (SDEdit): the old texture,
rendered into the views and noised to S x T, starts the sampling there. The style comes from the room's
prompt; `prompt` replaces the category in the instance's stage-2 prompts (or, naming a style, the whole
prompt but the view), as `--instance-prompt` does at paint time.

An edit resumes like a paint run: rerunning the same command finds its folder by its fingerprint, and the
instances it already repainted are kept.
"""
from __future__ import annotations

import json
import shutil
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from .config import Config, EditConfig
from .errors import RoomPainterError
from .files import atomic_npz, atomic_write, read_json, slug
from .pipeline import (RunFolder, RunOptions, _generator, check_instance_names, fingerprint, instance_file,
                       sampling_context)

EDITS = "edits"


@dataclass
class EditOptions:
    instances: list[str] = field(default_factory=list)   # names of the instances to repaint
    prompt: str | None = None        # their own text (in place of the category); None: the category
    seed: int | None = None          # default: the source run's seed + 1 (a new sample)
    strength: float = 1.0            # (0, 1]
    out: str | None = None           # default: RUN_DIR/edits/<n>/ (set to the folder used once edit() runs)
    quiet: bool = False
    device: str = "auto"
    force: bool = False


def check_finished(src: Path) -> dict:
    """The source run's metrics when `src` is a finished full run; else a one-line RoomPainterError."""
    if not src.is_dir():
        raise RoomPainterError(f"{src}: no such run folder")
    for f in ("config.json", "run.json", "metrics.json", "textured.glb", "stage1/painted.npz"):
        if not (src / f).exists():
            what = "a stage-1-only run (nothing to edit)" if f == "textured.glb" and (src / "metrics.json").exists() \
                else "not a finished RoomPainter run"
            raise RoomPainterError(f"{src}: {what} (no {f})")
    meta, metrics = read_json(src / "run.json"), read_json(src / "metrics.json")
    if not isinstance(meta, dict) or not isinstance(metrics, dict) or \
            metrics.get("fingerprint") != meta.get("fingerprint"):
        raise RoomPainterError(f"{src}: not a finished RoomPainter run (metrics.json is not from its run.json)")
    if not (src / "textures").is_dir():
        raise RoomPainterError(f"{src}: not a finished RoomPainter run (no textures/)")
    return metrics


def edit_config(src_cfg: Config, src: Path, src_metrics: dict, opts: EditOptions) -> Config:
    """The edit's config: the source's, with the edit recorded, its seed and the instances' own prompts."""
    cfg = Config.from_dict(src_cfg.to_dict())
    cfg.seed = opts.seed if opts.seed is not None else src_cfg.seed + 1
    if cfg.model.name == "auto" and src_metrics.get("model"):
        cfg.model.name = str(src_metrics["model"])     # the model that painted the rest of the room
    if not cfg.render.res and src_metrics.get("res"):
        cfg.render.res = int(src_metrics["res"])
    cfg.edit = EditConfig(source=str(src.resolve()), instances=list(opts.instances), strength=float(opts.strength),
                          prompt=opts.prompt or "")
    if opts.prompt:
        for n in opts.instances:
            cfg.instance_prompts[n] = opts.prompt
    return cfg.validate()


def default_out(src: Path, cfg: Config, ropts: RunOptions) -> Path:
    """RUN_DIR/edits/<n>: the folder of this same edit when one exists (to resume or reuse), else the next n."""
    root = src / EDITS
    fp = fingerprint(cfg, ropts)
    taken = []
    for d in sorted(root.iterdir()) if root.is_dir() else []:
        if d.is_dir() and d.name.isdigit():
            taken.append(int(d.name))
            try:
                if json.loads((d / "run.json").read_text()).get("fingerprint") == fp:
                    return d
            except (OSError, ValueError, AttributeError):
                pass
    return root / str(max(taken, default=0) + 1)


def _copy(src: Path, dst: Path) -> None:
    dst.parent.mkdir(parents=True, exist_ok=True)
    tmp = dst.with_name(f".{dst.name}.partial")
    shutil.copyfile(src, tmp)
    tmp.replace(dst)


def _copy_stage1(src: Path, run: RunFolder) -> dict:
    """Stage 1 of the source, copied (done.json with this run's fingerprint)."""
    st_src, st = src / "stage1", run.root / "stage1"
    for p in sorted(st_src.rglob("*")):
        if p.is_file() and p.name != "done.json" and not p.name.endswith(".partial"):
            d = st / p.relative_to(st_src)
            if not d.exists():
                _copy(p, d)
    done = read_json(st_src / "done.json") if (st_src / "done.json").exists() else {}
    done = done if isinstance(done, dict) else {}
    atomic_write(st / "done.json", json.dumps({**done, "fingerprint": run.fp, "copied_from": str(src.resolve())}))
    if (src / "contact.png").exists() and not (run.root / "contact.png").exists():
        _copy(src / "contact.png", run.root / "contact.png")
    return done


def plan_edit(src: Path, opts: EditOptions, device: str | None = None) -> tuple[Config, RunOptions, dict]:
    """The edit's config, run options (with its folder: opts.out or the default) and the source's metrics,
    checked but nothing written; one-line RoomPainterErrors for what cannot be edited."""
    from .devices import resolve_device
    from .scene.load import check_scene_path

    src_metrics = check_finished(src)
    if not opts.instances:
        raise RoomPainterError("edit: name at least one --instance")
    if not 0.0 < opts.strength <= 1.0:
        raise RoomPainterError(f"--strength must be in (0, 1] (got {opts.strength})")
    src_cfg = Config.load(src / "config.json")
    meta = read_json(src / "run.json")
    cfg = edit_config(src_cfg, src, src_metrics, opts)
    if meta.get("scene"):
        check_scene_path(meta["scene"])
    dev = device or str(resolve_device(opts.device))
    ropts = RunOptions(scene=meta.get("scene"), room=meta.get("room"), future_dir=meta.get("future_dir"), out="",
                       force=opts.force, quiet=opts.quiet, device=dev)
    out = Path(opts.out) if opts.out else default_out(src, cfg, ropts)
    if out.resolve() == src.resolve():
        raise RoomPainterError(f"--out {out}: is the run being edited (an edit never modifies its source)")
    ropts.out = str(out)
    return cfg, ropts, src_metrics


def edit(run_dir: str | Path, opts: EditOptions, models=None) -> dict:
    """Repaint `opts.instances` of the finished run in `run_dir` into a new run folder; returns its metrics."""
    from .diffusion.models import banner, load_models, weights_note
    from .evaluate import load_run
    from .export import export_all
    from .imaging import save_png, views_sheet
    from .metrics import coverage, peak_memory, reset_peak_memory
    from .progress import Progress
    from .sampling.mvrs import instance_views, mvrs
    from .sampling.schedule import boundaries_record

    t_start = time.perf_counter()
    src = Path(run_dir)
    cfg, ropts, src_metrics = plan_edit(src, opts, None if models is None else str(models.device))
    out = Path(ropts.out)
    opts.out = str(out)                  # the caller learns where the edit went
    src_run = load_run(src, "cpu")
    scene = src_run.scene
    check_instance_names(scene, opts.instances, "--instance")
    edited = [k for k, i in enumerate(scene.instances) if i.name in set(opts.instances)]

    device = torch.device(ropts.device)
    run = RunFolder(out, cfg, ropts)
    run.open()
    run.log(f"edit of {src.resolve()}: {', '.join(opts.instances)} (strength {opts.strength}, seed {cfg.seed})")
    done1 = _copy_stage1(src, run)
    reset_peak_memory()
    if models is None:
        models = load_models(cfg.model.name, device, cfg.model.dtype, cfg.model.fp16_fix_vae)
    dev = models.device
    if banner(models) and not opts.quiet:
        print(banner(models), file=sys.stderr)
    note = weights_note(models)
    sc = sampling_context(scene, cfg, models)
    res, rast, maps, sizes, valid, schedule, denoiser = (sc.res, sc.rast, sc.maps, sc.sizes, sc.valid, sc.schedule,
                                                         sc.denoiser)
    s = cfg.sampler

    final = src_run.textures.to(dev)
    final_painted = src_run.painted.to(dev).clone()
    offs = final.offsets
    base_painted = final_painted.clone()
    for k in edited:                     # nothing of an edited instance's old texture is known
        base_painted[offs[k]:offs[k + 1]] = False
    base = (final.clone(), base_painted)
    old = final.clone()
    src_rows = {r.get("name"): r for r in src_metrics.get("instances", []) if isinstance(r, dict)}
    rows, times = [], {}
    prog = Progress(len(edited), "edit", "inst", opts.quiet)
    for k in edited:
        inst = scene.instances[k]
        sl = slice(offs[k], offs[k + 1])
        z = run.load_instance(k, inst.name)
        if z is not None:
            final.data[sl] = torch.from_numpy(z["texels"]).to(dev)
            final_painted[sl] = torch.from_numpy(z["painted"]).to(dev)
            t_inst, rmse, n_views = float(z["time_s"]), float(z["consistency_rmse"]), int(z["views"])
            denoiser.nfe += int(z["nfe"])
            run.log(f"instance {inst.name}: already edited, skipped")
        else:
            t0, nfe0 = time.perf_counter(), denoiser.nfe
            views = instance_views(scene, k, cfg, res, rast, maps, sizes)
            n_views = len(views.rig)
            r = mvrs(denoiser, schedule, views, cfg, valid, base, _generator(dev, cfg.seed, 2, k), prog.bar_on,
                     desc=inst.name, init=old if opts.strength < 1.0 else None, strength=opts.strength)
            t_inst, rmse = time.perf_counter() - t0, r.consistency_rmse
            final.data[sl] = r.textures.data[sl]
            final_painted[sl] = r.painted[sl]
            path = run.instance_path(k, inst.name)
            save_png(path.with_suffix(".png"), views_sheet(
                views.control.cpu().numpy(), r.images.cpu().numpy(), r.rendered.cpu().numpy(),
                f"edit (MVRS, strength {opts.strength:g}), {inst.name}: {n_views} views, {views.prompts[0]}{note}",
                r.known.cpu().numpy()))
            atomic_npz(path, texels=r.textures.data[sl].cpu().numpy(), painted=r.painted[sl].cpu().numpy(),
                       time_s=t_inst, consistency_rmse=rmse, nfe=denoiser.nfe - nfe0,
                       prompts=np.array(views.prompts), views=n_views, fingerprint=np.array(run.fp))
            run.log(f"instance {inst.name}: repainted in {t_inst:.1f} s ({n_views} views)")
        times[inst.name] = t_inst
        row = {**src_rows.get(inst.name, {"name": inst.name, "category": inst.category, "kind": inst.kind}),
               "coverage": coverage(scene, maps, final_painted, {k}), "views": n_views, "time_s": t_inst,
               "consistency_rmse": rmse, "edited": True}
        rows.append(row)
        prog.update(f"{inst.name} repainted in {t_inst:.1f} s ({n_views} views)", skipped=z is not None)
    prog.close()
    t_edit = time.perf_counter() - t_start

    # Untouched instances: their texture PNGs and stage-2 files are the source's own bytes.
    edited_rows = {r["name"]: r for r in rows}
    all_rows = []
    for k, inst in enumerate(scene.instances):
        name = f"{k:03d}_{slug(inst.name)}"
        if k in edited:
            all_rows.append(edited_rows[inst.name])
            continue
        for sub, ext in (("textures", ".png"), ("instances", ".npz"), ("instances", ".png")):
            p = src / sub / (name + ext)
            if p.exists():
                _copy(p, run.root / sub / (name + ext))
        all_rows.append({**src_rows.get(inst.name, {"name": inst.name, "category": inst.category,
                                                     "kind": inst.kind}), "edited": False})
    for k in edited:
        save_png(run.root / "textures" / f"{k:03d}_{slug(scene.instances[k].name)}.png",
              final.view(k).cpu().numpy())
    metrics = {key: src_metrics[key] for key in ("consistency_rmse", "consistency_rmse_stage1", "coverage_stage1")
               if key in src_metrics}
    history = list(src_metrics.get("edits", []))
    history.append({"source": str(src.resolve()), "instances": list(opts.instances), "prompt": opts.prompt or "",
                    "seed": cfg.seed, "strength": opts.strength})
    rmses = [r["consistency_rmse"] for r in all_rows if isinstance(r.get("consistency_rmse"), (int, float))]
    metrics.update({"fingerprint": run.fp, "model": models.name, "real_weights": models.real_weights,
                    "device": str(dev), "seed": cfg.seed, "res": res, "steps": s.steps, "instances": all_rows,
                    "consistency_rmse_stage2": float(sum(rmses) / max(len(rmses), 1)), "nfe": denoiser.nfe,
                    "edited": list(opts.instances), "edit_source": str(src.resolve()), "edits": history,
                    "stage1_nfe_source": done1.get("nfe"),
                    "phase_boundaries": boundaries_record(s, res, schedule.alphas_cumprod),
                    # The edited run's config, so its guidance, and where that pair came from.
                    "guidance": {"start": s.guidance_start, "end": s.guidance_end,
                                 "from": src_metrics.get("guidance", {}).get("from", "config")}})
    metrics["coverage_final"] = coverage(scene, maps, final_painted)
    metrics.update(export_all(run.root, scene, final, final_painted, cfg, rast, note))
    metrics["peak_mem_bytes"] = peak_memory(dev)
    total = time.perf_counter() - t_start
    metrics["time_s"] = {"total": total, "stage1": 0.0, "stage2": t_edit, "instances": times}
    atomic_write(run.root / "metrics.json", json.dumps(metrics, indent=2))
    run.log(f"edit finished in {total:.1f} s")
    return metrics


__all__ = ["EditOptions", "edit", "check_finished", "instance_file"]
