"""The two stages and the finish, run from a plan into a run folder.

    metrics = paint(cfg, RunOptions(scene=None, out="runs/sample"))
    metrics = run(plan(cfg, options))              # the same, from a plan (what the CLI and batch do)

Stage 1 (MVIS) paints the whole room from the global rig; stage 2 (MVRS, `repaint_instances`) repaints
instances from their own rigs, starting from a base texture; the PBR step (`pbr_maps`, beyond the paper)
estimates albedo, roughness and metallic in the final views and merges them into each atlas; the finish writes
the textures, exports, previews and the metrics. A paint runs them all; an edit (editing.py) copies stage 1 and
the untouched instances of its source and runs the same stage 2, PBR step and finish on the instances it
repaints.

Every finished stage and instance is written atomically into the run folder (runs.py), with its own random
stream (seeded from the seed, the stage and the instance), so a rerun skips finished work and ends with
exactly the textures of an uninterrupted run.
"""
from __future__ import annotations

import hashlib
import logging
import sys
import time
from dataclasses import dataclass, field

import torch

from . import runs
from .atlas import unwrap_scene
from .cameras import global_rig
from .config import Config
from .plan import Plan, RunOptions, plan
from .render import make_rasterizer
from .render.texturing import TextureSet
from .runs import RunFolder
from .sampling.schedule import boundaries_record, stage_phases
from .scene.model import Scene
from .timing import CLOCK, breakdown

log = logging.getLogger("roompainter")


def random_stream(device: torch.device, seed: int, *salt: int) -> torch.Generator:
    """The random stream of one part of a run (stage 1: salt (1,); instance k in stage 2: (2, k)), so that
    the parts' results do not depend on their order or on what a resumed run skips."""
    g = torch.Generator(device=device)
    g.manual_seed(int(hashlib.sha256(repr((seed, *salt)).encode()).hexdigest()[:15], 16))
    return g


def texture_pngs(folder, scene: Scene, tex: TextureSet, ks=None) -> None:
    """One PNG per instance in `ks` (default all; row 0 = top of the texture = v 1, as glTF expects with
    v' = 1 - v): RGB for 3 channels, grey for 1."""
    from .imaging import save_png

    for k, inst in enumerate(scene.instances):
        if tex.sizes[k] and (ks is None or k in ks):
            img = tex.view(k).cpu().numpy()
            save_png(folder / f"{runs.texture_name(k, inst.name)}.png", img[..., 0] if img.shape[-1] == 1 else img)


def pbr_pngs(root, scene: Scene, maps: TextureSet, ks=None) -> None:
    """textures/albedo/, roughness/ and metallic/: one PNG per instance in `ks` (default all) from 5-channel maps."""
    from pathlib import Path

    for rel, chans in zip(runs.PBR_MAPS, (slice(0, 3), slice(3, 4), slice(4, 5))):
        texture_pngs(Path(root) / rel, scene, TextureSet(maps.sizes, maps.data[:, chans]), ks)


@dataclass
class SamplingContext:
    """What both stages (and an edit) sample with: view size, rasterizer, texel maps, atlas sizes, valid
    texels, the step schedule and the denoiser."""

    res: int
    rast: object
    maps: list
    sizes: list[int]
    valid: torch.Tensor
    schedule: object
    denoiser: object
    phases: dict                 # "mvis"/"mvrs" -> PhaseConfig at this view size (schedule.stage_phases)


def sampling_context(scene: Scene, cfg: Config, models) -> SamplingContext:
    """The sampling context of an unwrapped scene on the models' device."""
    from .diffusion.ddpm import DDPMSchedule
    from .diffusion.denoiser import Denoiser
    from .texture.projector import valid_texels

    dev = models.device
    res = cfg.render.res or models.native_res
    rast = make_rasterizer(scene, cfg.render.backend, dev)
    maps = rast.texel_maps()
    sizes = [int(i.texture_size or 0) for i in scene.instances]
    valid = valid_texels(maps, sizes, dev)
    s = cfg.sampler
    schedule = DDPMSchedule.make(s.steps, s.train_timesteps)
    denoiser = Denoiser(models, s.controlnet_scale, s.chunk, s.attention,
                        attention_in_controlnet=s.attention_in_controlnet, alpha_bars=schedule.alphas_cumprod)
    return SamplingContext(res, rast, maps, sizes, valid, schedule, denoiser,
                           stage_phases(s, res, schedule.alphas_cumprod))


# -- one run's life: open, models, context ---------------------------------------------------------------------
@dataclass
class Session:
    """A run while it runs: its plan, folder, models, unwrapped scene and sampling context."""

    plan: Plan
    run: RunFolder
    models: object
    scene: Scene
    sc: SamplingContext
    note: str                    # what a picture's title says of the model ("" for real weights)
    t_start: float
    times: dict = field(default_factory=dict)
    breakdown: dict = field(default_factory=dict)     # stage -> timing.breakdown
    integrated: dict = field(default_factory=dict)    # "mvis"/"mvrs" -> the timesteps that integrated
    estimator: object = None     # the PBR estimator, loaded when the PBR step first needs it

    @property
    def cfg(self) -> Config:
        return self.plan.cfg


def open_session(p: Plan, models=None, scene: Scene | None = None) -> Session:
    """Open the plan's run folder, load the models (unless given), unwrap the scene (unless an unwrapped one is
    given) and build the sampling context."""
    from .diffusion.models import banner, load_models, weights_note
    from .metrics import reset_peak_memory

    t_start = time.perf_counter()
    cfg = p.cfg
    reset_peak_memory()
    if models is None:
        # The model the plan resolved ("auto" is "demo" where SDXL cannot load, with the demo's profile),
        # loaded before the run folder is touched: a model that cannot load leaves nothing behind.
        models = load_models(p.resolved_model, p.device, cfg.model.dtype, cfg.model.fp16_fix_vae)
    run = RunFolder(p.out, p.fingerprint, p.meta, cfg, force=p.options.force)
    run.open()
    try:
        if banner(models) and not (p.options.quiet and p.kind == "edit"):
            print(banner(models), file=sys.stderr)
        scene = unwrap_scene(p.scene, cfg.atlas) if scene is None else scene
        sc = sampling_context(scene, cfg, models)
    except BaseException:
        run.close()
        raise
    return Session(p, run, models, scene, sc, weights_note(models), t_start)


# -- stage 1 -----------------------------------------------------------------------------------------------
def stage1(s: Session, progress: bool, lines: bool) -> tuple[TextureSet, torch.Tensor, float]:
    """Stage 1 (MVIS) over the global rig, or its saved result. Returns (textures, painted, consistency RMSE)."""
    from .diffusion.prompts import view_prompt
    from .imaging import save_png, views_sheet
    from .sampling.mvis import mvis
    from .sampling.views import prepare

    run, cfg, sc, scene = s.run, s.cfg, s.sc, s.scene
    dev, denoiser = sc.denoiser.device, sc.denoiser
    done = run.load_stage1()
    if done is not None:
        s.integrated["mvis"] = done.get("integrated_t")
        s.times["stage1"] = done["time_s"]
        s.breakdown["stage1"] = done.get("time_breakdown", {})
        denoiser.nfe += done["nfe"]
        run.log("stage 1 already done: skipped")
        return (TextureSet(sc.sizes, torch.from_numpy(done["texels"]).to(dev)),
                torch.from_numpy(done["painted"]).to(dev), done["consistency_rmse"])
    run.progress("stage 1", elapsed=time.perf_counter() - s.t_start, latest="painting the whole room")
    t0, clock0 = time.perf_counter(), CLOCK.snapshot()
    rig = global_rig(scene, cfg.rigs, sc.res)
    views = prepare(rig, sc.rast, sc.maps, sc.sizes, cfg.texture, prompts=[])
    # The view prompts name what each view's G-buffer shows.
    prompts = [view_prompt(cfg.prompt, scene, views.gb.instance[k], cfg.sampler.sigma) for k in range(len(rig))]
    views.prompts = prompts
    nfe0 = denoiser.nfe
    if lines:
        log.info("stage 1 (MVIS): %d views, %d steps", len(rig), cfg.sampler.steps)
    r1 = mvis(denoiser, sc.schedule, views, cfg, sc.valid, random_stream(dev, cfg.seed, 1), progress,
              phases=sc.phases["mvis"])
    s.times["stage1"] = time.perf_counter() - t0
    s.breakdown["stage1"] = breakdown(clock0, CLOCK.snapshot(), s.times["stage1"])
    s.integrated["mvis"] = integrated_t(r1.steps)
    texture_pngs(run.path(runs.STAGE1_TEXTURES), scene, r1.textures)
    imgs = r1.images.cpu().numpy()
    for k, img in enumerate(imgs):
        save_png(run.path(runs.STAGE1_VIEWS) / f"view{k:02d}.png", img)
    sheet = views_sheet(views.control.cpu().numpy(), imgs, r1.rendered.cpu().numpy(),
                        f"stage 1 (MVIS): {prompts[0] if prompts else ''}{s.note}")
    save_png(run.path(runs.STAGE1) / runs.CONTACT, sheet)
    # A stage-1-only run is complete with these; the full run's previews/contact.png comes with the exports.
    save_png(run.path(runs.CONTACT), sheet)
    run.save_stage1(r1.textures.data.cpu().numpy(), r1.painted.cpu().numpy(), consistency_rmse=r1.consistency_rmse,
                    time_s=s.times["stage1"], nfe=denoiser.nfe - nfe0, prompts=prompts,
                    time_breakdown=s.breakdown["stage1"], integrated_t=integrated_t(r1.steps))
    run.log(f"stage 1 done in {s.times['stage1']:.1f} s, consistency RMSE {r1.consistency_rmse:.4f}")
    if lines:
        log.info("stage 1 done in %.1f s (consistency RMSE %.4f); elapsed %.1f s", s.times["stage1"],
                 r1.consistency_rmse, time.perf_counter() - s.t_start)
    return r1.textures, r1.painted, r1.consistency_rmse


# -- stage 2 -----------------------------------------------------------------------------------------------
@dataclass
class Stage2:
    textures: TextureSet         # the final textures: `final`'s, with the repainted instances' atlases replaced
    painted: torch.Tensor        # (sum T^2,) bool
    rows: list[dict]             # one per repainted instance: name, category, kind, coverages, views, time, RMSE
    time_s: float                # the stage's time, the instances finished by an earlier process included


def repaint_instances(s: Session, ks: list[int], base: tuple[TextureSet, torch.Tensor],
                      final: tuple[TextureSet, torch.Tensor], painted1: torch.Tensor, strength: float = 1.0,
                      label: str = "stage 2 (MVRS)", desc: str = "stage 2") -> Stage2:
    """Stage 2 (MVRS) of the instances `ks`, each from its own rig, resuming from the run folder.

    Each instance starts from `base` (textures, painted): the paint's stage-1 result, or an edit's source with
    the edited instances' painted texels cleared. With `strength` S < 1 the base texture, noised to S x T,
    starts the sampling (SDEdit). Results land in a copy of `final` (textures, painted), instance by instance,
    so the order of the instances, and which of them an earlier process finished, changes no result.
    `painted1`: stage 1's painted texels, for the rows' coverage_stage1.
    """
    import numpy as np

    from .imaging import save_png, views_sheet
    from .metrics import coverage
    from .progress import Progress, eta_s
    from .sampling.mvrs import instance_views, mvrs

    run, cfg, sc, scene = s.run, s.cfg, s.sc, s.scene
    denoiser, dev = sc.denoiser, sc.denoiser.device
    tex, painted = final[0].clone(), final[1].clone()
    offs = tex.offsets
    rows = []
    t_stage, clock0 = time.perf_counter(), CLOCK.snapshot()
    done_before = 0.0
    prog = Progress(len(ks), desc, "inst", s.plan.options.quiet)
    for i, k in enumerate(ks):
        inst = scene.instances[k]
        sl = slice(offs[k], offs[k + 1])
        z = run.load_instance(k, inst.name)
        if z is not None:
            tex.data[sl] = torch.from_numpy(z["texels"]).to(dev)
            painted[sl] = torch.from_numpy(z["painted"]).to(dev)
            t_inst, rmse, n_views = float(z["time_s"]), float(z["consistency_rmse"]), int(z["views"])
            denoiser.nfe += int(z["nfe"])
            done_before += t_inst
            run.log(f"instance {inst.name}: already done, skipped")
            what = f"{inst.name} done before (skipped)"
        else:
            run.progress("stage 2", i, len(ks), time.perf_counter() - s.t_start,
                         eta_s(time.perf_counter() - t_stage, prog.worked, len(ks) - i), f"repainting {inst.name}")
            t0, nfe0 = time.perf_counter(), denoiser.nfe
            views = instance_views(scene, k, cfg, sc.res, sc.rast, sc.maps, sc.sizes)
            n_views = len(views.rig)
            prog.set_postfix(inst.name)
            r = mvrs(denoiser, sc.schedule, views, cfg, sc.valid, base, random_stream(dev, cfg.seed, 2, k),
                     prog.bar_on, desc=inst.name, init=base[0] if strength < 1.0 else None, strength=strength,
                     phases=sc.phases["mvrs"])
            s.integrated.setdefault("mvrs", integrated_t(r.steps))
            t_inst, rmse = time.perf_counter() - t0, r.consistency_rmse
            tex.data[sl] = r.textures.data[sl]
            painted[sl] = r.painted[sl]
            seam = _seam(tex, painted, painted1, sc.valid, k, sl)
            path = run.instance_path(k, inst.name)
            seam_text = f", stage seam {seam:.2f}" if seam is not None else ""
            save_png(path.with_suffix(".png"), views_sheet(
                views.control.cpu().numpy(), r.images.cpu().numpy(), r.rendered.cpu().numpy(),
                f"{label}, {inst.name}: {n_views} views{seam_text}, {views.prompts[0]}{s.note}",
                r.known.cpu().numpy()))
            run.save_instance(k, inst.name, texels=r.textures.data[sl].cpu().numpy(),
                              painted=r.painted[sl].cpu().numpy(), time_s=t_inst, consistency_rmse=rmse,
                              nfe=denoiser.nfe - nfe0, prompts=np.array(views.prompts), views=n_views)
            run.log(f"instance {inst.name}: repainted in {t_inst:.1f} s ({n_views} views)")
            what = f"{inst.name} repainted in {t_inst:.1f} s ({n_views} views)"
        run.progress("stage 2", i + 1, len(ks), time.perf_counter() - s.t_start,
                     eta_s(time.perf_counter() - t_stage, prog.worked + (z is None), len(ks) - i - 1), what)
        seam = _seam(tex, painted, painted1, sc.valid, k, sl) if z is not None else seam
        rows.append({"name": inst.name, "category": inst.category, "kind": inst.kind,
                     "coverage_stage1": coverage(scene, sc.maps, painted1, {k}),
                     "coverage": coverage(scene, sc.maps, painted, {k}), "views": n_views, "time_s": t_inst,
                     "consistency_rmse": rmse, "stage_seam": seam})
        prog.update(what, skipped=z is not None)
    prog.close()
    s.breakdown["stage2"] = breakdown(clock0, CLOCK.snapshot(), time.perf_counter() - t_stage)
    return Stage2(tex, painted, rows, time.perf_counter() - t_stage + done_before)


def _seam(tex: TextureSet, painted: torch.Tensor, painted1: torch.Tensor, valid: torch.Tensor, k: int,
          sl: slice) -> float | None:
    """Instance k's stage_seam (metrics.py): where the texels stage 2 painted first meet stage 1's."""
    from .metrics import stage_seam

    side = tex.sizes[k]
    return stage_seam(tex.view(k), painted1[sl].view(side, side), painted[sl].view(side, side),
                      valid[sl].view(side, side)) if side else None


def integrated_t(steps) -> list[int]:
    return [int(st.t) for st in steps or [] if st.integrate]


# -- the PBR step ------------------------------------------------------------------------------------------
def pbr_maps(s: Session, tex: TextureSet, ks: list[int], base: TextureSet | None = None) -> TextureSet | None:
    """The PBR step of the instances `ks`: each instance's final views through the estimator, merged into its
    atlas (intrinsics/bake.py), resuming from the run folder (pbr/<k>_<name>.npz per finished instance).

    The final views are the final texture rendered into the instance's stage-2 rig (the instance alone, as
    stage 2 painted it); a run without stage 2 (--no-mvrs) takes the stage-1 (global) rig for all of them.
    `base` (5 channels): the maps of the other instances (an edit's source); default zeros. Returns the maps of
    every instance, or None where the plan's estimator is none.
    """
    from .intrinsics.bake import CHANNELS, bake, surface_set
    from .intrinsics.consensus import part_consensus
    from .intrinsics.estimators import load_estimator
    from .progress import Progress
    from .sampling.mvrs import instance_views
    from .sampling.views import prepare

    resolved = s.plan.pbr
    if resolved is None or resolved.name == "none":
        return None
    run, cfg, sc, scene = s.run, s.cfg, s.sc, s.scene
    dev = sc.denoiser.device
    maps = base.clone().to(dev) if base is not None else TextureSet.zeros(sc.sizes, CHANNELS, dev)
    offs = maps.offsets
    t0, clock0, done_before = time.perf_counter(), CLOCK.snapshot(), 0.0
    # the pieces are the maps as the run exports them, so one merged per part is another piece (pbr.consensus)
    weights = resolved.weights() + ("+part" if cfg.pbr.consensus == "part" else "")
    todo = []
    for k in ks:
        if not sc.sizes[k]:
            continue
        z = run.load_pbr(k, scene.instances[k].name, offs[k + 1] - offs[k], weights)
        if z is None:
            todo.append(k)
            continue
        maps.data[offs[k]:offs[k + 1]] = torch.from_numpy(z["maps"]).to(dev).float() / 255
        done_before += float(z["time_s"])
    if todo and s.estimator is None:
        p = cfg.pbr
        s.estimator = load_estimator(resolved.name, dev, s.models.dtype, p.steps, p.ensemble, p.processing_res,
                                     p.batch, cfg.seed, shaded=not resolved.unlit)
        run.log(f"PBR estimator {resolved.name}" + (f" ({resolved.why})" if resolved.why else ""))
    surface = surface_set(sc.maps, sc.sizes, sc.valid, dev) if getattr(s.estimator, "takes_geometry", False) \
        else None
    if todo and not cfg.sampler.use_mvrs:             # no stage-2 rigs: the stage-1 views, all at once
        from .cameras import global_rig

        groups = [(todo, prepare(global_rig(scene, cfg.rigs, sc.res), sc.rast, sc.maps, sc.sizes, cfg.texture,
                                 [], paint_instances=set(todo)))]
    else:
        groups = [([k], None) for k in todo]
    prog = Progress(len(todo), "PBR maps", "inst", s.plan.options.quiet)
    for group, views in groups:
        ti = time.perf_counter()
        if views is None:
            views = instance_views(scene, group[0], cfg, sc.res, sc.rast, sc.maps, sc.sizes)
        run.progress("pbr", elapsed=time.perf_counter() - s.t_start,
                     latest=f"PBR maps of {scene.instances[group[0]].name}")
        baked = bake(views, tex, s.estimator, cfg, sc.valid, surface, scene.room_bounds)
        if cfg.pbr.consensus == "part":
            part_consensus(baked, sc.maps, scene, group)
        dt = (time.perf_counter() - ti) / len(group)
        for k in group:
            sl = slice(offs[k], offs[k + 1])
            u8 = (baked.data[sl].clamp(0, 1) * 255 + 0.5).to(torch.uint8)
            run.save_pbr(k, scene.instances[k].name, weights, maps=u8.cpu().numpy(), time_s=dt, views=len(views.rig))
            maps.data[sl] = u8.float() / 255          # as saved, so a resumed run exports the same maps
            prog.update(f"{scene.instances[k].name} PBR maps in {dt:.1f} s")
    prog.close()
    s.times["pbr"] = time.perf_counter() - t0 + done_before
    s.breakdown["pbr"] = breakdown(clock0, CLOCK.snapshot(), time.perf_counter() - t0)
    return maps


def pbr_summary(s: Session, maps: TextureSet) -> dict:
    """The run metrics' "pbr": the estimator, the step's time and each instance's mean roughness and metallic over
    its valid texels."""
    valid, offs = s.sc.valid, maps.offsets
    per = {}
    for k, inst in enumerate(s.scene.instances):
        sel = valid[offs[k]:offs[k + 1]]
        if maps.sizes[k] and sel.any():
            part = maps.data[offs[k]:offs[k + 1]][sel]
            per[inst.name] = {"roughness": float(part[:, 3].mean()), "metallic": float(part[:, 4].mean())}
    return {"estimator": s.plan.pbr.name, "weights": s.plan.pbr.weights(), "why": s.plan.pbr.why,
            "base_color": s.cfg.export.base_color, "consensus": s.cfg.pbr.consensus,
            "time_s": s.times.get("pbr", 0.0), "instances": per}


# -- the finish --------------------------------------------------------------------------------------------
def run_header(s: Session) -> dict:
    """The metrics keys every finished run starts with: what ran, with which model and settings."""
    p, sampler, dn = s.plan, s.cfg.sampler, s.sc.denoiser
    return {"fingerprint": p.fingerprint, "model": s.models.name, "real_weights": s.models.real_weights,
            "device": str(dn.device), "seed": s.cfg.seed, "res": s.sc.res, "steps": sampler.steps,
            "guidance": {"start": sampler.guidance_start, "end": sampler.guidance_end, "from": p.guidance_from},
            "phase_boundaries": boundaries_record(s.sc.phases)}


def finish(s: Session, metrics: dict, tex: TextureSet, painted: torch.Tensor, ks=None, exports: bool = True,
           lines: bool = False, pbr: TextureSet | None = None, pbr_ks=None) -> dict:
    """Write the final textures of `ks` (default all) and their PBR maps (where `pbr` is given), the exports and
    previews (unless `exports` is off), and the metrics file (`metrics` plus NFE, coverage, memory and times),
    which marks the run finished. `pbr_ks`: the instances whose map PNGs to write (default `ks`)."""
    from .export import export_all
    from .metrics import coverage, peak_memory

    run, sc = s.run, s.sc
    t0, clock0 = time.perf_counter(), CLOCK.snapshot()
    metrics["nfe"] = sc.denoiser.nfe
    metrics["coverage_final"] = coverage(s.scene, sc.maps, painted)
    # Per instance, whether the atlas is the mesh's own UVs or xatlas's, and why (atlas.check_uvs).
    metrics["uvs"] = {i.name: i.uvs for i in s.scene.instances if i.uvs is not None}
    texture_pngs(run.path(runs.TEXTURES), s.scene, tex, ks)
    if pbr is not None:
        pbr_pngs(run.root, s.scene, pbr, ks if pbr_ks is None else pbr_ks)
        metrics["pbr"] = pbr_summary(s, pbr)
    if exports:
        if lines:
            log.info("exports and previews")
        run.progress("exports", elapsed=time.perf_counter() - s.t_start, latest="writing the exports and previews")
        metrics.update(export_all(run.root, s.scene, tex, painted, s.cfg, sc.rast, s.note, pbr))
    metrics["peak_mem_bytes"] = peak_memory(sc.denoiser.device)
    s.breakdown["finish"] = breakdown(clock0, CLOCK.snapshot(), time.perf_counter() - t0)
    # Seconds per part and stage (this process's work: a resumed run's earlier instances are not in stage2).
    metrics["time_breakdown"] = dict(s.breakdown)
    # The timesteps at which the sampler integrated the views (stage 1, and the first instance this process
    # repainted): they lie inside phase_boundaries, which the sampler was given.
    metrics["integrated_t"] = dict(s.integrated)
    total = time.perf_counter() - s.t_start
    metrics["time_s"] = {"total": total, "stage1": s.times.get("stage1", 0.0), "stage2": s.times.get("stage2", 0.0),
                         "instances": s.times.get("instances", {})}
    if "pbr" in s.times:
        metrics["time_s"]["pbr"] = s.times["pbr"]
    run.write_metrics(metrics)
    run.progress("done", elapsed=total, latest="finished")
    return metrics


# -- a paint -----------------------------------------------------------------------------------------------
def paint(cfg: Config, opts: RunOptions, models=None) -> dict:
    """Plan and run (or resume) a painting into opts.out. Returns the run's metrics.

    `models`: already loaded models to use (a batch worker loads them once for all its jobs); by default they
    are loaded from cfg.model.
    """
    return run(plan(cfg, opts, models), models)


def run(p: Plan, models=None) -> dict:
    """Run a plan: a paint here, an edit through editing.run_edit."""
    if p.kind == "edit":
        from .editing import run_edit
        return run_edit(p, models)
    o = p.options
    progress = not o.quiet and sys.stderr.isatty()
    lines = not o.quiet and not progress     # no terminal for the bars: one log line per stage/instance
    s = open_session(p, models)
    try:
        return _paint(s, p, progress, lines)
    finally:
        s.run.close()


def _paint(s: Session, p: Plan, progress: bool, lines: bool) -> dict:
    from .diffusion.models import banner
    from .metrics import coverage

    o = p.options
    run_folder = s.run
    run_folder.log(f"scene {p.scene.source}: {len(p.scene)} instances, {p.scene.triangles} triangles")
    if p.pbr.why:
        run_folder.log(f"PBR: {p.pbr.why}")
    if p.applied:
        run_folder.log("the model's profile: " + ", ".join(f"{k}={v}" for k, v in p.applied.items())
                       + " (--set them to choose others)")
    tex1, painted1, rmse1 = stage1(s, progress, lines)
    metrics = run_header(s)
    metrics.update({"consistency_rmse": rmse1, "consistency_rmse_stage1": rmse1,
                    "coverage_stage1": coverage(s.scene, s.sc.maps, painted1)})
    final_tex, final_painted = tex1, painted1
    if not p.stage1_only:
        r2 = repaint_instances(s, list(range(len(s.scene))), (tex1, painted1), (tex1, painted1), painted1)
        final_tex, final_painted = r2.textures, r2.painted
        s.times["stage2"] = r2.time_s
        s.times["instances"] = {r["name"]: r["time_s"] for r in r2.rows}
        metrics["instances"] = r2.rows
        metrics["consistency_rmse_stage2"] = float(sum(r["consistency_rmse"] for r in r2.rows)
                                                   / max(len(r2.rows), 1))
    maps = None
    if not o.stage1_only:
        if lines and p.pbr.name != "none":
            log.info("PBR maps (%s)", p.pbr.name)
        maps = pbr_maps(s, final_tex, list(range(len(s.scene))))
    metrics = finish(s, metrics, final_tex, final_painted, exports=not o.stage1_only, lines=lines, pbr=maps)
    run_folder.log(f"finished in {metrics['time_s']['total']:.1f} s")
    if banner(s.models):
        print(banner(s.models), file=sys.stderr)
    return metrics


__all__ = ["RunOptions", "paint", "run", "plan", "repaint_instances", "pbr_maps", "finish", "random_stream",
           "sampling_context"]
