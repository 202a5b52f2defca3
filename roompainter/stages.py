"""The toolbox of a run: its session, stage 1, stage 2 for a set of instances, the PBR step and the finish.

    s = open_session(plan)                      # the run folder, the models, the unwrapped scene
    r1 = stage1(s, bars, lines)                 # Stage1: textures, painted, consistency, timings
    r2 = repaint_instances(s, ks, base, final, r1.painted)       # Stage2: per-instance rows
    pbr = pbr_maps(s, r2.textures, ks)          # PbrMaps, or None without an estimator
    done = finish(s, r2.textures, r2.painted, pbr=pbr)          # Finish: exports, previews, their metrics

Each stage resumes from the run folder (runs.py) and returns a result object; none writes the metrics file, which
the recipes (pipeline.py: a paint, editing.py: an edit) make from these results with runs.RunRecord. Every
finished stage and instance is written atomically, with its own random stream (seeded from the seed, the stage
and the instance), so a rerun skips finished work and ends with exactly the textures of an uninterrupted run.
"""
from __future__ import annotations

import hashlib
import logging
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from .atlas import unwrap_scene
from .cameras import global_rig
from .config import Config
from .diffusion.adapters import load_adapter
from .diffusion.denoiser import Denoiser
from .diffusion.models import banner, load_models, weights_note
from .diffusion.prompts import view_prompt
from .diffusion.samplers import sampler_from
from .export import export_all
from .intrinsics import estimators
from .intrinsics.bake import CHANNELS, bake, surface_set
from .intrinsics.consensus import part_consensus
from .files import read_png
from .imaging import read_image, views_sheet
from .metrics import coverage, mean_colour_distance, peak_memory, reset_peak_memory, stage_seam
from .plan import Plan
from .progress import Progress, eta_s
from .render import make_rasterizer
from .render.texturing import TextureSet
from .runs import STAGE1_TEXTURES, RunFolder, reference_file
from .sampling.mvis import mvis
from .sampling.mvrs import instance_views, mvrs
from .sampling.reference import ReferenceSet
from .sampling.schedule import boundaries_record, stage_phases
from .sampling.views import prepare
from .scene.model import Scene
from .texture.projector import valid_texels
from .timing import CLOCK, breakdown

log = logging.getLogger("roompainter")


# The most view pixels (views x H x W, over all kept rigs) a session keeps for the PBR step: about 1 GB of
# G-buffers and projector taps; larger rigs (SDXL's 1024 px) are made again, as they were.
VIEW_CACHE_PIXELS = 1 << 23


def _keep_views(s: "Session", k: int, views) -> None:
    """Keep instance k's stage-2 views for the PBR step where the session's budget allows."""
    def pixels(v) -> int:
        n, h, w = v.gb.shape
        return n * h * w
    if s.plan.pbr is not None and s.plan.pbr.name != "none" and \
            sum(pixels(v) for v in s.views.values()) + pixels(views) <= VIEW_CACHE_PIXELS:
        s.views[k] = views


def random_stream(device: torch.device, seed: int, *salt: int) -> torch.Generator:
    """The random stream of one part of a run (stage 1: salt (1,); instance k in stage 2: (2, k)), so that
    the parts' results do not depend on their order or on what a resumed run skips."""
    g = torch.Generator(device=device)
    g.manual_seed(int(hashlib.sha256(repr((seed, *salt)).encode()).hexdigest()[:15], 16))
    return g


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


def sampling_context(scene: Scene, cfg: Config, models, adapter=None) -> SamplingContext:
    """The sampling context of an unwrapped scene on the models' device; `adapter` (adapters.ImageAdapter): the
    IP-Adapter that reads the run's reference images, or None."""
    dev = models.device
    res = cfg.render.res or models.native_res
    rast = make_rasterizer(scene, cfg.render.backend, dev)
    maps = rast.texel_maps()
    sizes = [int(i.texture_size or 0) for i in scene.instances]
    valid = valid_texels(maps, sizes, dev)
    s = cfg.sampler
    schedule = sampler_from(s)
    denoiser = Denoiser(models, s.controlnet_scale, s.chunk, s.attention,
                        attention_in_controlnet=s.attention_in_controlnet, alpha_bars=schedule.alphas_cumprod,
                        adapter=adapter)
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
    estimator: object = None     # the PBR estimator, loaded when the PBR step first needs it
    # Stage 2's rig views of each instance, kept for the PBR step, which renders the final texture into the same
    # rig (instance_views is deterministic, so reusing them changes nothing), within VIEW_CACHE_PIXELS.
    views: dict = field(default_factory=dict)
    refs: ReferenceSet | None = None     # the reference images' embeddings (None: a run without any)
    reference_images: dict = field(default_factory=dict)   # sha256 -> (H, W, 3) float image, as the run keeps it

    @property
    def cfg(self) -> Config:
        return self.plan.cfg

    def elapsed(self) -> float:
        return time.perf_counter() - self.t_start


def open_session(p: Plan, models=None, scene: Scene | None = None) -> Session:
    """Open the plan's run folder, load the models (unless given), unwrap the scene (unless an unwrapped one is
    given) and build the sampling context."""
    t_start = time.perf_counter()
    cfg = p.cfg
    reset_peak_memory()
    if models is None:
        # The model the plan resolved ("auto" is "demo" where SDXL cannot load, with the demo's profile),
        # loaded before the run folder is touched: a model that cannot load leaves nothing behind.
        models = load_models(p.resolved_model, p.device, cfg.model.dtype, cfg.model.fp16_fix_vae, cfg.model.lora,
                             cfg.model.lora_scale)
    # the reference adapter too: one that cannot load (not in the cache) leaves nothing behind either
    adapter = load_adapter(p.adapter, models) if p.adapter else None
    run = RunFolder(p.out, p.fingerprint, p.meta, cfg, force=p.options.force)
    run.open()
    try:
        if banner(models) and not (p.options.quiet and p.kind == "edit"):
            print(banner(models), file=sys.stderr)
        scene = unwrap_scene(p.scene, cfg.atlas) if scene is None else scene
        sc = sampling_context(scene, cfg, models, adapter)
        s = Session(p, run, models, scene, sc, weights_note(models), t_start)
        if adapter is not None:
            s.refs = reference_set(s, adapter)
            adapter.release()          # embedded and attached: the encoder is not needed again this run
    except BaseException:
        run.close()
        raise
    return s


def reference_set(s: Session, adapter) -> ReferenceSet:
    """The plan's reference images as embeddings through `adapter`: each image kept in the run folder (a copy at
    most runs.REFERENCE_PX a side, which is what the encoder reads, so a resume encodes the same picture), its
    embeddings saved beside it and read back on a resume or an edit (from its source) instead of encoding again."""
    run, p = s.run, s.plan
    source = Path(p.options.source) if p.kind == "edit" else None
    if source is not None:
        run.copy_references(source)
    names = {inst.name: k for k, inst in enumerate(s.scene.instances)}
    dev = s.sc.denoiser.device
    refs = ReferenceSet(scale=s.cfg.reference.scale, masked=s.cfg.reference.instance_stage1 == "masked")
    for r in p.references:
        sha = r["sha256"]
        copy = run.path(reference_file(sha))
        if not copy.is_file():
            # The flag that named it, for the error should the file have gone since the plan read it.
            flag = "--reference" if r["instance"] is None else f"--instance-reference {r['instance']}"
            run.save_reference(sha, read_image(r["image"], flag))
        img = read_png(copy)
        s.reference_images[sha] = torch.from_numpy(np.array(img)).float() / 255
        z = run.load_reference_embeds(sha, adapter.identity)
        if z is None:
            with CLOCK.section("reference", dev):
                cond, neg = adapter.embed([img])
            run.save_reference_embeds(sha, adapter.identity, cond.cpu().numpy(), neg.cpu().numpy())
            run.log(f"reference {Path(r['image']).name}: encoded by {adapter.name}")
        else:
            cond, neg = torch.from_numpy(z["cond"]), torch.from_numpy(z["neg"])
        pair = (cond.to(dev), neg.to(dev))
        if r["instance"] is None:
            refs.room = pair
        else:
            refs.instances[names[r["instance"]]] = pair
    return refs


def reference_record(s: Session, tex: TextureSet, painted: torch.Tensor) -> dict:
    """The run metrics' "reference": per instance that a reference image concerns (its own, else the room's),
    the image, the scale and the colour distance: mean CIELAB ΔE between its painted texels' mean colour and the
    image's (metrics.mean_colour_distance)."""
    room = next((r for r in s.plan.references if r["instance"] is None), None)
    own = {r["instance"]: r for r in s.plan.references if r["instance"] is not None}
    out = {}
    for k, inst in enumerate(s.scene.instances):
        r = own.get(inst.name, room)
        sl = slice(tex.offsets[k], tex.offsets[k + 1])
        sel = painted[sl] & s.sc.valid[sl]
        if r is None or not tex.sizes[k] or not sel.any():
            continue
        out[inst.name] = {"image": r["image"], "sha256": r["sha256"], "own": r["instance"] is not None,
                          "scale": s.cfg.reference.scale,
                          "delta_e": mean_colour_distance(tex.data[sl][sel], s.reference_images[r["sha256"]])}
    return out


def run_header(s: Session) -> dict:
    """The metrics keys every finished run starts with: what ran, with which model and settings."""
    p, sampler, dn = s.plan, s.cfg.sampler, s.sc.denoiser
    return {"fingerprint": p.fingerprint, "model": s.models.name, "real_weights": s.models.real_weights,
            "device": str(dn.device), "seed": s.cfg.seed, "res": s.sc.res, "steps": sampler.steps,
            "guidance": {"start": sampler.guidance_start, "end": sampler.guidance_end, "from": p.guidance_from},
            "phase_boundaries": boundaries_record(s.sc.phases)}


def integrated_t(steps) -> list[int]:
    """The timesteps of a stage's step plan at which the views were integrated."""
    return [int(st.t) for st in steps or [] if st.integrate]


# -- stage 1 -----------------------------------------------------------------------------------------------
@dataclass
class Stage1:
    """Stage 1's result: the room's textures from the global rig, and what the run's metrics say of it."""

    textures: TextureSet
    painted: torch.Tensor        # (sum T^2,) bool
    consistency_rmse: float
    coverage: float              # coverage_stage1
    time_s: float
    breakdown: dict              # timing.breakdown of the stage (this process's, or the saved one)
    integrated_t: list | None    # the timesteps that integrated

    def metrics(self) -> dict:
        return {"consistency_rmse": self.consistency_rmse, "consistency_rmse_stage1": self.consistency_rmse,
                "coverage_stage1": self.coverage}


def stage1(s: Session, progress: bool, lines: bool) -> Stage1:
    """Stage 1 (MVIS) over the global rig, or its saved result."""
    run, cfg, sc, scene = s.run, s.cfg, s.sc, s.scene
    dev, denoiser = sc.denoiser.device, sc.denoiser
    done = run.load_stage1()
    if done is not None:
        denoiser.nfe += done["nfe"]
        run.log("stage 1 already done: skipped")
        painted = torch.from_numpy(done["painted"]).to(dev)
        return Stage1(TextureSet(sc.sizes, torch.from_numpy(done["texels"]).to(dev)), painted,
                      done["consistency_rmse"], coverage(scene, sc.maps, painted), done["time_s"],
                      done.get("time_breakdown", {}), done.get("integrated_t"))
    run.progress("stage 1", elapsed=s.elapsed(), latest="painting the whole room")
    t0, clock0 = time.perf_counter(), CLOCK.snapshot()
    rig = global_rig(scene, cfg.rigs, sc.res)
    views = prepare(rig, sc.rast, sc.maps, sc.sizes, cfg.texture, prompts=[])
    # The view prompts name what each view's G-buffer shows.
    prompts = [view_prompt(cfg.prompt, scene, views.gb.instance[k], cfg.sampler.sigma) for k in range(len(rig))]
    views.prompts = prompts
    if s.refs:
        views.reference = s.refs.stage1(views.gb.instance.to(dev))
    nfe0 = denoiser.nfe
    if lines:
        log.info("stage 1 (MVIS): %d views, %d steps", len(rig), cfg.sampler.steps)
    t_sample = time.perf_counter()

    def on_step(done: int, total: int) -> None:
        run.step_progress("stage 1", done, total, s.elapsed(), eta_s(time.perf_counter() - t_sample, done,
                                                                     total - done), "painting the whole room")
    r1 = mvis(denoiser, sc.schedule, views, cfg, sc.valid, random_stream(dev, cfg.seed, 1), progress,
              phases=sc.phases["mvis"], on_step=on_step)
    t = time.perf_counter() - t0
    spent = breakdown(clock0, CLOCK.snapshot(), t)
    run.save_textures(scene, r1.textures, folder=STAGE1_TEXTURES)
    imgs = r1.images.cpu().numpy()
    run.save_views(imgs)
    sheet = views_sheet(views.control.cpu().numpy(), imgs, r1.rendered.cpu().numpy(),
                        f"stage 1 (MVIS): {prompts[0] if prompts else ''}{s.note}")
    run.save_stage1_sheet(sheet)
    run.save_stage1(r1.textures.data.cpu().numpy(), r1.painted.cpu().numpy(), consistency_rmse=r1.consistency_rmse,
                    time_s=t, nfe=denoiser.nfe - nfe0, prompts=prompts, time_breakdown=spent,
                    integrated_t=integrated_t(r1.steps))
    run.log(f"stage 1 done in {t:.1f} s, consistency RMSE {r1.consistency_rmse:.4f}")
    if lines:
        log.info("stage 1 done in %.1f s (consistency RMSE %.4f); elapsed %.1f s", t, r1.consistency_rmse,
                 s.elapsed())
    return Stage1(r1.textures, r1.painted, r1.consistency_rmse, coverage(scene, sc.maps, r1.painted), t, spent,
                  integrated_t(r1.steps))


# -- stage 2 -----------------------------------------------------------------------------------------------
@dataclass
class Stage2:
    """Stage 2's result for the instances it was given."""

    textures: TextureSet         # the final textures: `final`'s, with the repainted instances' atlases replaced
    painted: torch.Tensor        # (sum T^2,) bool
    rows: list[dict]             # one per repainted instance: name, category, kind, coverages, views, time, RMSE
    time_s: float                # the stage's time, the instances finished by an earlier process included
    breakdown: dict              # timing.breakdown of this process's work
    integrated_t: list | None = None   # the timesteps that integrated, in the first instance this process painted

    @property
    def instance_times(self) -> dict:
        return {r["name"]: r["time_s"] for r in self.rows}

    def metrics(self) -> dict:
        return {"instances": self.rows, "consistency_rmse_stage2": float(
            sum(r["consistency_rmse"] for r in self.rows) / max(len(self.rows), 1))}


def stage2_base(s: Session, tex: TextureSet, painted: torch.Tensor) -> tuple[TextureSet, torch.Tensor]:
    """What stage 2 repaints each instance over: stage 1's (textures, painted), less the painted texels of the
    instances whose own reference image acts in stage 2 alone (reference.instance_stage1 = "none"), so that
    their rigs paint them from their images instead of RePainting stage 1's colours."""
    if s.cfg.reference.instance_stage1 == "masked":
        return tex, painted
    names = {r["instance"] for r in s.plan.references if r["instance"] is not None}
    if not names:
        return tex, painted
    painted = painted.clone()
    for k, inst in enumerate(s.scene.instances):
        if inst.name in names:
            painted[tex.offsets[k]:tex.offsets[k + 1]] = False
    return tex, painted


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
    run, sc, scene = s.run, s.sc, s.scene
    tex, painted = final[0].clone(), final[1].clone()
    rows, first_t = [], None
    t_stage, clock0 = time.perf_counter(), CLOCK.snapshot()
    done_before = 0.0
    prog = Progress(len(ks), desc, "inst", s.plan.options.quiet)
    steps_done = 0          # sampling steps this process has run in this stage (the step ETA's rate)
    for i, k in enumerate(ks):
        inst = scene.instances[k]
        sl = slice(tex.offsets[k], tex.offsets[k + 1])
        z = run.load_piece("instance", k, inst.name)
        if z is not None:
            tex.data[sl] = torch.from_numpy(z["texels"]).to(tex.data.device)
            painted[sl] = torch.from_numpy(z["painted"]).to(tex.data.device)
            t_inst, rmse, n_views = float(z["time_s"]), float(z["consistency_rmse"]), int(z["views"])
            sc.denoiser.nfe += int(z["nfe"])
            done_before += t_inst
            run.log(f"instance {inst.name}: already done, skipped")
            what = f"{inst.name} done before (skipped)"
            seam = _seam(tex, painted, painted1, sc.valid, k)
        else:
            run.progress("stage 2", i, len(ks), s.elapsed(),
                         eta_s(time.perf_counter() - t_stage, prog.worked, len(ks) - i), f"repainting {inst.name}")

            def on_step(done: int, total: int, i=i, name=inst.name) -> None:
                # The steps left: this instance's and, at its step count, those of the instances after it.
                left = total - done + (len(ks) - i - 1) * total
                run.step_progress("stage 2", done, total, s.elapsed(),
                                  eta_s(time.perf_counter() - t_stage, steps_done + done, left), f"repainting {name}")
            t_inst, rmse, n_views, seam, steps = _repaint(s, k, tex, painted, painted1, base, strength, label, prog,
                                                          on_step)
            steps_done += len(steps)
            first_t = integrated_t(steps) if first_t is None else first_t
            what = f"{inst.name} repainted in {t_inst:.1f} s ({n_views} views)"
        run.progress("stage 2", i + 1, len(ks), s.elapsed(),
                     eta_s(time.perf_counter() - t_stage, prog.worked + (z is None), len(ks) - i - 1), what)
        rows.append({"name": inst.name, "category": inst.category, "kind": inst.kind,
                     "coverage_stage1": coverage(scene, sc.maps, painted1, {k}),
                     "coverage": coverage(scene, sc.maps, painted, {k}), "views": n_views, "time_s": t_inst,
                     "consistency_rmse": rmse, "stage_seam": seam})
        prog.update(what, skipped=z is not None)
    prog.close()
    spent = breakdown(clock0, CLOCK.snapshot(), time.perf_counter() - t_stage)
    return Stage2(tex, painted, rows, time.perf_counter() - t_stage + done_before, spent, first_t)


def _repaint(s: Session, k: int, tex: TextureSet, painted: torch.Tensor, painted1: torch.Tensor, base, strength,
             label: str, prog: Progress, on_step=None) -> tuple[float, float, int, float | None, list]:
    """Repaint instance k into `tex` and `painted` (in place) and save its piece and contact sheet. Returns
    (seconds, consistency RMSE, views, stage seam, the step plan). `on_step(done, total)`: after every step."""
    run, cfg, sc, inst = s.run, s.cfg, s.sc, s.scene.instances[k]
    denoiser = sc.denoiser
    sl = slice(tex.offsets[k], tex.offsets[k + 1])
    t0, nfe0 = time.perf_counter(), denoiser.nfe
    views = instance_views(s.scene, k, cfg, sc.res, sc.rast, sc.maps, sc.sizes)
    if s.refs:
        views.reference = s.refs.stage2(k)
    _keep_views(s, k, views)
    n_views = len(views.rig)
    prog.set_postfix(inst.name)
    r = mvrs(denoiser, sc.schedule, views, cfg, sc.valid, base, random_stream(denoiser.device, cfg.seed, 2, k),
             prog.bar_on, desc=inst.name, init=base[0] if strength < 1.0 else None, strength=strength,
             phases=sc.phases["mvrs"], on_step=on_step)
    t_inst, rmse = time.perf_counter() - t0, r.consistency_rmse
    tex.data[sl] = r.textures.data[sl]
    painted[sl] = r.painted[sl]
    seam = _seam(tex, painted, painted1, sc.valid, k)
    seam_text = f", stage seam {seam:.2f}" if seam is not None else ""
    run.save_instance_sheet(k, inst.name, views_sheet(
        views.control.cpu().numpy(), r.images.cpu().numpy(), r.rendered.cpu().numpy(),
        f"{label}, {inst.name}: {n_views} views{seam_text}, {views.prompts[0]}{s.note}", r.known.cpu().numpy()))
    run.save_piece("instance", k, inst.name, texels=r.textures.data[sl].cpu().numpy(),
                   painted=r.painted[sl].cpu().numpy(), time_s=t_inst, consistency_rmse=rmse, nfe=denoiser.nfe - nfe0,
                   prompts=np.array(views.prompts), views=n_views)
    run.log(f"instance {inst.name}: repainted in {t_inst:.1f} s ({n_views} views)")
    return t_inst, rmse, n_views, seam, r.steps


def _seam(tex: TextureSet, painted: torch.Tensor, painted1: torch.Tensor, valid: torch.Tensor, k: int
          ) -> float | None:
    """Instance k's stage_seam (metrics.py): where the texels stage 2 painted first meet stage 1's."""
    side, sl = tex.sizes[k], slice(tex.offsets[k], tex.offsets[k + 1])
    return stage_seam(tex.view(k), painted1[sl].view(side, side), painted[sl].view(side, side),
                      valid[sl].view(side, side)) if side else None


# -- the PBR step ------------------------------------------------------------------------------------------
@dataclass
class PbrMaps:
    """The PBR step's result: every instance's maps and the step's time."""

    maps: TextureSet             # 5 channels: albedo RGB, roughness, metallic; as saved (8 bits)
    time_s: float                # the instances finished by an earlier process included
    breakdown: dict
    redone: set = field(default_factory=set)   # the instances whose maps this run holds for itself


def pbr_maps(s: Session, tex: TextureSet, ks: list[int], base: TextureSet | None = None) -> PbrMaps | None:
    """The PBR step of the instances `ks`: each instance's final views through the estimator, merged into its
    atlas (intrinsics/bake.py), resuming from the run folder (one piece per finished instance).

    The final views are the final texture rendered into the instance's stage-2 rig (the instance alone, as
    stage 2 painted it); a run without stage 2 (--no-mvrs) takes the stage-1 (global) rig for all of them.
    `base` (5 channels): the maps of the other instances (an edit's source); default zeros. Returns the maps of
    every instance, or None where the plan's estimator is none.
    """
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
        z = run.load_piece("pbr", k, scene.instances[k].name, texels=offs[k + 1] - offs[k], estimator=weights)
        if z is None:
            todo.append(k)
            continue
        maps.data[offs[k]:offs[k + 1]] = torch.from_numpy(z["maps"]).to(dev).float() / 255
        done_before += float(z["time_s"])
    if todo and s.estimator is None:
        p = cfg.pbr
        s.estimator = estimators.load_estimator(resolved.name, dev, s.models.dtype, p.steps, p.ensemble,
                                                p.processing_res, p.batch, cfg.seed, shaded=not resolved.unlit)
        run.log(f"PBR estimator {resolved.name}" + (f" ({resolved.why})" if resolved.why else ""))
    surface = surface_set(sc.maps, sc.sizes, sc.valid, dev) \
        if todo and getattr(s.estimator, "takes_geometry", False) else None
    if todo and not cfg.sampler.use_mvrs:             # no stage-2 rigs: the stage-1 views, all at once
        groups = [(todo, prepare(global_rig(scene, cfg.rigs, sc.res), sc.rast, sc.maps, sc.sizes, cfg.texture,
                                 [], paint_instances=set(todo)))]
    else:
        groups = [([k], None) for k in todo]
    prog = Progress(len(todo), "PBR maps", "inst", s.plan.options.quiet)
    for group, views in groups:
        ti = time.perf_counter()
        if views is None:
            views = s.views.pop(group[0], None) or instance_views(scene, group[0], cfg, sc.res, sc.rast, sc.maps,
                                                                  sc.sizes)
        run.progress("pbr", elapsed=s.elapsed(), latest=f"PBR maps of {scene.instances[group[0]].name}")
        baked = bake(views, tex, s.estimator, cfg, sc.valid, surface, scene.room_bounds)
        if cfg.pbr.consensus == "part":
            part_consensus(baked, sc.maps, scene, group)
        dt = (time.perf_counter() - ti) / len(group)
        for k in group:
            sl = slice(offs[k], offs[k + 1])
            u8 = (baked.data[sl].clamp(0, 1) * 255 + 0.5).to(torch.uint8)
            run.save_piece("pbr", k, scene.instances[k].name, maps=u8.cpu().numpy(), time_s=dt, views=len(views.rig),
                           estimator=np.array(weights))
            maps.data[sl] = u8.float() / 255          # as saved, so a resumed run exports the same maps
            prog.update(f"{scene.instances[k].name} PBR maps in {dt:.1f} s")
    prog.close()
    return PbrMaps(maps, time.perf_counter() - t0 + done_before,
                   breakdown(clock0, CLOCK.snapshot(), time.perf_counter() - t0), set(ks))


def pbr_summary(s: Session, pbr: PbrMaps) -> dict:
    """The run metrics' "pbr": the estimator, the step's time and each instance's mean roughness and metallic over
    its valid texels."""
    maps, valid = pbr.maps, s.sc.valid
    offs, per = maps.offsets, {}
    for k, inst in enumerate(s.scene.instances):
        sel = valid[offs[k]:offs[k + 1]]
        if maps.sizes[k] and sel.any():
            part = maps.data[offs[k]:offs[k + 1]][sel]
            per[inst.name] = {"roughness": float(part[:, 3].mean()), "metallic": float(part[:, 4].mean())}
    return {"estimator": s.plan.pbr.name, "weights": s.plan.pbr.weights(), "why": s.plan.pbr.why,
            "base_color": s.cfg.export.base_color, "consensus": s.cfg.pbr.consensus, "time_s": pbr.time_s,
            "instances": per}


# -- the finish --------------------------------------------------------------------------------------------
@dataclass
class Finish:
    """The finish's result: what the run's metrics say of the final textures and the exports."""

    metrics: dict                # nfe, coverage_final, uvs, pbr, the previews' metrics, peak_mem_bytes
    breakdown: dict


def finish(s: Session, tex: TextureSet, painted: torch.Tensor, ks=None, exports: bool = True, lines: bool = False,
           pbr: PbrMaps | None = None) -> Finish:
    """Write the final textures of `ks` (default all) and the PBR maps of `pbr.redone` (where `pbr` is given),
    the exports and previews (unless `exports` is off)."""
    run, sc = s.run, s.sc
    t0, clock0 = time.perf_counter(), CLOCK.snapshot()
    out = {"nfe": sc.denoiser.nfe, "coverage_final": coverage(s.scene, sc.maps, painted),
           # Per instance, whether the atlas is the mesh's own UVs or xatlas's, and why (atlas.check_uvs).
           "uvs": {i.name: i.uvs for i in s.scene.instances if i.uvs is not None}}
    run.save_textures(s.scene, tex, ks)
    if pbr is not None:
        run.save_pbr_maps(s.scene, pbr.maps, pbr.redone)
        out["pbr"] = pbr_summary(s, pbr)
    if exports:
        if lines:
            log.info("exports and previews")
        run.progress("exports", elapsed=s.elapsed(), latest="writing the exports and previews")
        out.update(export_all(run.root, s.scene, tex, painted, s.cfg, sc.rast, s.note,
                              None if pbr is None else pbr.maps))
    if s.plan.references:
        out["reference"] = reference_record(s, tex, painted)
    out["peak_mem_bytes"] = peak_memory(sc.denoiser.device)
    return Finish(out, breakdown(clock0, CLOCK.snapshot(), time.perf_counter() - t0))
