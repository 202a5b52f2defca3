"""The paint recipe: stage 1, stage 2 for every instance, the PBR step and the finish, from a plan into a run
folder.

    metrics = paint(cfg, RunOptions(scene=None, out="runs/sample"))
    metrics = run(plan(cfg, options))              # the same, from a plan (recipes.run chooses paint or edit)

The steps are stages.py's; each resumes from the run folder, so rerunning a plan continues where it stopped.
"""
from __future__ import annotations

import logging
import sys

from .config import Config
from .diffusion.models import banner
from .plan import Plan, RunOptions, plan
from .runs import RunRecord
from .stages import finish, open_session, pbr_maps, repaint_instances, run_header, stage1, stage2_base

log = logging.getLogger("roompainter")


def paint(cfg: Config, opts: RunOptions, models=None) -> dict:
    """Plan and run (or resume) a painting into opts.out. Returns the run's metrics.

    `models`: already loaded models to use (a batch worker loads them once for all its jobs); by default they
    are loaded from cfg.model.
    """
    return run(plan(cfg, opts, models), models)


def run(p: Plan, models=None) -> dict:
    """Run a paint's plan; returns the run's metrics (what its metrics file holds)."""
    o = p.options
    bars = not o.quiet and sys.stderr.isatty()
    lines = not o.quiet and not bars         # no terminal for the bars: one log line per stage/instance
    # 1. The run folder, the models, the unwrapped scene and the sampling context.
    s = open_session(p, models)
    try:
        s.run.log(f"scene {p.scene.source}: {len(p.scene)} instances, {p.scene.triangles} triangles")
        if p.pbr.why:
            s.run.log(f"PBR: {p.pbr.why}")
        if p.applied:
            s.run.log("the model's profile: " + ", ".join(f"{k}={v}" for k, v in p.applied.items())
                      + " (--set them to choose others)")
        everything = list(range(len(s.scene)))
        # 2. Stage 1 (MVIS): the whole room from the global rig.
        r1 = stage1(s, bars, lines)
        tex, painted = r1.textures, r1.painted
        # 3. Stage 2 (MVRS): every instance repainted alone from its own rig, over stage 1's textures.
        r2 = None
        if not p.skips_stage2:
            r2 = repaint_instances(s, everything, stage2_base(s, tex, painted), (tex, painted), r1.painted)
            tex, painted = r2.textures, r2.painted
        # 4. The PBR step (beyond the paper): albedo, roughness and metallic from the final views.
        pbr = None
        if not o.stage1_only:
            if lines and p.pbr.name != "none":
                log.info("PBR maps (%s)", p.pbr.name)
            pbr = pbr_maps(s, tex, everything)
        # 5. The finish: textures, PBR maps, exports and previews.
        done = finish(s, tex, painted, exports=not o.stage1_only, lines=lines, pbr=pbr)
        # 6. The metrics file, from the stages' results: it marks the run finished.
        metrics = s.run.write_record(RunRecord(run_header(s), done, r1, r2, pbr, s.elapsed()))
        s.run.log(f"finished in {metrics['time_s']['total']:.1f} s")
    finally:
        s.run.close()
    if banner(s.models):
        print(banner(s.models), file=sys.stderr)
    return metrics



__all__ = ["RunOptions", "paint", "plan", "run"]
