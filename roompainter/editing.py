"""`roompainter edit`: repaint chosen instances of a finished run with MVRS, keeping every other instance exactly.

    metrics = edit("runs/sample", EditOptions(instances=["double_bed"], prompt="red leather double bed"))

The edit is a complete run folder of its own (by default RUN_DIR/edits/<n>/): stage 1 and the untouched
instances are copied from the source run byte for byte, the named instances are repainted by the pipeline's
stage 2 (`pipeline.repaint_instances`), and its finish makes the exports, previews and metrics again. The
source folder's files are only read.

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
import time
from pathlib import Path

from . import runs
from .files import PARTIAL_SUFFIX, atomic_write, read_json
from .plan import EditOptions, Plan, plan
from .runs import RunFolder


def _copy(src: Path, dst: Path) -> None:
    dst.parent.mkdir(parents=True, exist_ok=True)
    tmp = dst.with_name(f".{dst.name}{PARTIAL_SUFFIX}")
    shutil.copyfile(src, tmp)
    tmp.replace(dst)


def _copy_stage1(src: Path, run: RunFolder) -> dict:
    """Stage 1 of the source, copied (its done marker with this run's fingerprint)."""
    st_src, st = src / runs.STAGE1, run.path(runs.STAGE1)
    done_name = Path(runs.STAGE1_DONE).name
    for p in sorted(st_src.rglob("*")):
        if p.is_file() and p.name != done_name and not p.name.endswith(PARTIAL_SUFFIX):
            d = st / p.relative_to(st_src)
            if not d.exists():
                _copy(p, d)
    done_src = src / runs.STAGE1_DONE
    done = read_json(done_src) if done_src.exists() else {}
    done = done if isinstance(done, dict) else {}
    atomic_write(run.path(runs.STAGE1_DONE), json.dumps({**done, "fingerprint": run.fp,
                                                         "copied_from": str(src.resolve())}))
    if (src / runs.CONTACT).exists() and not run.path(runs.CONTACT).exists():
        _copy(src / runs.CONTACT, run.path(runs.CONTACT))
    return done


def edit(run_dir: str | Path, opts: EditOptions, models=None) -> dict:
    """Repaint `opts.instances` of the finished run in `run_dir` into a new run folder; returns its metrics.
    `opts.out` is set to the folder the edit went to."""
    opts.source = str(run_dir)
    p = plan(None, opts, models)
    metrics = run_edit(p, models)
    opts.out = str(p.out)                  # the caller learns where the edit went
    return metrics


def run_edit(p: Plan, models=None) -> dict:
    """Run an edit's plan (see the module docstring); returns its metrics."""
    from .pipeline import open_session
    from .plan import claim_edit_out
    from .runs import load_run

    src = Path(p.options.source)
    src_run = load_run(src, "cpu", scene=p.scene)
    claim_edit_out(p)
    s = open_session(p, models, scene=src_run.scene)
    try:
        return _edit(s, p, src, src_run)
    finally:
        s.run.close()


def _edit(s, p: Plan, src: Path, src_run) -> dict:
    from .pipeline import finish, pbr_maps, repaint_instances, run_header

    o: EditOptions = p.options
    src_metrics = p.source_metrics
    run = s.run
    run.log(f"edit of {src.resolve()}: {', '.join(o.instances)} (strength {o.strength}, seed {p.cfg.seed})")
    done1 = _copy_stage1(src, run)
    dev = s.sc.denoiser.device

    final = src_run.textures.to(dev)
    final_painted = src_run.painted.to(dev).clone()
    offs = final.offsets
    base_painted = final_painted.clone()
    for k in p.edited:                   # nothing of an edited instance's old texture is known
        base_painted[offs[k]:offs[k + 1]] = False
    r2 = repaint_instances(s, p.edited, (final.clone(), base_painted), (final, final_painted),
                           src_run.painted1.to(dev), strength=o.strength,
                           label=f"edit (MVRS, strength {o.strength:g})", desc="edit")
    s.times.update(stage1=0.0, instances={r["name"]: r["time_s"] for r in r2.rows})

    # Untouched instances: their texture PNGs and stage-2 files are the source's own bytes.
    src_rows = {r.get("name"): r for r in src_metrics.get("instances", []) if isinstance(r, dict)}
    edited_rows = {r["name"]: {**src_rows.get(r["name"], {}), **r, "edited": True} for r in r2.rows}
    all_rows = []
    for k, inst in enumerate(s.scene.instances):
        if k in p.edited:
            all_rows.append(edited_rows[inst.name])
            continue
        name = runs.texture_name(k, inst.name)
        for sub, ext in ((runs.TEXTURES, ".png"), (runs.INSTANCES, ".npz"), (runs.INSTANCES, ".png"),
                         (runs.PBR, ".npz"), *((m, ".png") for m in runs.PBR_MAPS)):
            f = src / sub / (name + ext)
            if f.exists():
                _copy(f, run.path(sub) / (name + ext))
        all_rows.append({**src_rows.get(inst.name, {"name": inst.name, "category": inst.category,
                                                     "kind": inst.kind}), "edited": False})
    metrics = {key: src_metrics[key] for key in ("consistency_rmse", "consistency_rmse_stage1", "coverage_stage1")
               if key in src_metrics}
    metrics.update(run_header(s))
    history = list(src_metrics.get("edits", []))
    history.append({"source": str(src.resolve()), "instances": list(o.instances), "prompt": o.prompt or "",
                    "seed": p.cfg.seed, "strength": o.strength})
    rmses = [r["consistency_rmse"] for r in all_rows if isinstance(r.get("consistency_rmse"), (int, float))]
    metrics.update({"instances": all_rows, "consistency_rmse_stage2": float(sum(rmses) / max(len(rmses), 1)),
                    "edited": list(o.instances), "edit_source": str(src.resolve()), "edits": history,
                    "stage1_nfe_source": done1.get("nfe")})
    s.times["stage2"] = time.perf_counter() - s.t_start
    # The PBR maps of the repainted instances (and of any the source has none for) are made again; the others
    # are the source's.
    redo = [k for k in range(len(s.scene)) if k in p.edited or k not in src_run.pbr_instances]
    maps = pbr_maps(s, r2.textures, redo, base=src_run.pbr)
    metrics = finish(s, metrics, r2.textures, r2.painted, ks=set(p.edited), pbr=maps, pbr_ks=set(redo))
    run.log(f"edit finished in {metrics['time_s']['total']:.1f} s")
    return metrics


__all__ = ["EditOptions", "edit", "run_edit"]
