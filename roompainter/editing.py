"""`roompainter edit`: repaint chosen instances of a finished run with MVRS, keeping every other instance exactly.

    metrics = edit("runs/sample", EditOptions(instances=["double_bed"], prompt="red leather double bed"))

The edit is a complete run folder of its own (by default RUN_DIR/edits/<n>/): stage 1 and the untouched
instances are copied from the source run byte for byte, the named instances are repainted by the pipeline's
stage 2 (`stages.repaint_instances`), and its finish makes the exports, previews and metrics again. The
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

from pathlib import Path

from .plan import EditOptions, Plan, claim_edit_out, plan
from .runs import RunRecord, load_run
from .stages import finish, open_session, pbr_maps, repaint_instances, run_header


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
    o: EditOptions = p.options
    src = Path(o.source)
    # 1. The source run read back, the edit's folder claimed and opened.
    src_run = load_run(src, "cpu", scene=p.scene)
    claim_edit_out(p)
    s = open_session(p, models, scene=src_run.scene)
    try:
        run = s.run
        run.log(f"edit of {src.resolve()}: {', '.join(o.instances)} (strength {o.strength}, seed {p.cfg.seed})")
        # 2. Stage 1 copied from the source.
        done1 = run.copy_stage1(src)
        dev = s.sc.denoiser.device
        final, final_painted = src_run.textures.to(dev), src_run.painted.to(dev).clone()
        offs = final.offsets
        base_painted = final_painted.clone()
        for k in p.edited:                   # nothing of an edited instance's old texture is known
            base_painted[offs[k]:offs[k + 1]] = False
        # 3. Stage 2 of the edited instances, over the source's textures.
        r2 = repaint_instances(s, p.edited, (final.clone(), base_painted), (final, final_painted),
                               src_run.painted1.to(dev), strength=o.strength,
                               label=f"edit (MVRS, strength {o.strength:g})", desc="edit")
        # 4. The untouched instances: their texture PNGs and stage-2 files are the source's own bytes.
        src_metrics = p.source_metrics
        src_rows = {r.get("name"): r for r in src_metrics.get("instances", []) if isinstance(r, dict)}
        edited_rows = {r["name"]: {**src_rows.get(r["name"], {}), **r, "edited": True} for r in r2.rows}
        rows = []
        for k, inst in enumerate(s.scene.instances):
            if k in p.edited:
                rows.append(edited_rows[inst.name])
                continue
            run.copy_instance(src, k, inst.name)
            rows.append({**src_rows.get(inst.name, {"name": inst.name, "category": inst.category,
                                                    "kind": inst.kind}), "edited": False})
        # 5. The PBR maps of the repainted instances (and of any the source has none for) made again; the
        #    others are the source's.
        redo = [k for k in range(len(s.scene)) if k in p.edited or k not in src_run.pbr_instances]
        pbr = pbr_maps(s, r2.textures, redo, base=src_run.pbr)
        # 6. The finish, for the repainted instances' textures.
        done = finish(s, r2.textures, r2.painted, ks=set(p.edited), pbr=pbr)
        # 7. The run's metrics: the source's stage-1 figures, this edit's rows and the chain of edits.
        history = [*src_metrics.get("edits", []), {"source": str(src.resolve()), "instances": list(o.instances),
                                                    "prompt": o.prompt or "", "seed": p.cfg.seed,
                                                    "strength": o.strength}]
        rmses = [r["consistency_rmse"] for r in rows if isinstance(r.get("consistency_rmse"), (int, float))]
        kept = {key: src_metrics[key] for key in ("consistency_rmse", "consistency_rmse_stage1", "coverage_stage1")
                if key in src_metrics}
        edit_keys = {"instances": rows, "consistency_rmse_stage2": float(sum(rmses) / max(len(rmses), 1)),
                     "edited": list(o.instances), "edit_source": str(src.resolve()), "edits": history,
                     "stage1_nfe_source": done1.get("nfe")}
        metrics = run.write_record(RunRecord(run_header(s), done, stage2=r2, pbr=pbr, total_s=s.elapsed(),
                                             parts=[kept, edit_keys]))
        run.log(f"edit finished in {metrics['time_s']['total']:.1f} s")
        return metrics
    finally:
        s.run.close()


__all__ = ["EditOptions", "edit", "run_edit"]
