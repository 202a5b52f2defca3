"""The two-stage pipeline and its run folder.

    metrics = paint(cfg, RunOptions(scene=None, out="runs/sample"))

Stage 1 (MVIS) paints the whole room from the global rig; stage 2 (MVRS) repaints each instance from its own
rig, starting from the stage-1 texture; the final texture of an instance is its stage-2 result. Every finished
stage and instance is written atomically into the run folder, with its own random stream (seeded from the
seed, the stage and the instance), so a rerun skips finished work and ends with exactly the textures of an
uninterrupted run.

Run folder:
    config.json  run.json  metrics.json  log.txt
    stage1/      textures/*.png, painted.npz, views/view_XX.png, contact.png, done.json
    instances/   <k>_<name>.npz (one per repainted instance), done
    textures/    *.png, the final texture of every instance
    textured.glb  textured.obj  textured.mtl  previews/
"""
from __future__ import annotations

import hashlib
import json
import logging
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import torch

from .atlas import unwrap_scene
from .cameras import global_rig
from .config import Config
from .devices import resolve_device
from .errors import ConfigError, DamagedFileError, ModelError, RoomPainterError, SceneError
from .files import PARTIAL_SUFFIX, atomic_npz, atomic_write, read_json, read_npz, slug
from .render import make_rasterizer
from .render.texturing import TextureSet
from .sampling.schedule import boundaries_record
from .scene import load_scene
from .scene.load import check_scene_path
from .scene.model import Scene

log = logging.getLogger("roompainter")

@dataclass
class RunOptions:
    scene: str | None = None
    room: str | None = None
    future_dir: str | None = None
    out: str = "runs/paint"
    stage1_only: bool = False
    force: bool = False
    quiet: bool = False
    device: str = "auto"
    profile: bool = False      # time the networks (synchronising the GPU) into metrics["profile_s"]


def check_instance_names(scene: Scene, names, what: str) -> None:
    """A one-line error for a name that is no instance of the scene, listing the instances."""
    known = [i.name for i in scene.instances]
    for n in names:
        if n not in known:
            raise RoomPainterError(f"{what} {n}: no such instance (instances: {', '.join(known)})")


def _file_digest(path: str | None) -> str:
    if path is None:
        return "sample"
    h = hashlib.sha256()
    try:
        with open(path, "rb") as f:
            for chunk in iter(lambda: f.read(1 << 20), b""):
                h.update(chunk)
    except FileNotFoundError:
        raise SceneError(f"{path}: no such file") from None
    except OSError as e:
        raise SceneError(f"{path}: cannot read scene ({e.strerror})") from None
    return h.hexdigest()[:16]


def fingerprint(cfg: Config, opts: RunOptions) -> str:
    """What makes two runs the same: every parameter, the scene's bytes and the room."""
    d = cfg.to_dict()
    key = json.dumps({"config": d, "scene": _file_digest(opts.scene), "room": opts.room,
                      "future_dir": opts.future_dir}, sort_keys=True)
    return hashlib.sha256(key.encode()).hexdigest()[:16]


# What a run writes into its folder, relative paths with glob patterns: --force removes these and nothing else.
RUN_OUTPUTS = ("config.json", "run.json", "metrics.json", "log.txt", "contact.png", "textured.glb", "textured.obj",
               "textured.mtl", "stage1/done.json", "stage1/painted.npz", "stage1/contact.png", "stage1/textures/*.png",
               "stage1/views/view*.png", "instances/*.npz", "instances/*.png", "textures/*.png",
               "previews/preview*.png", "previews/contact.png", "previews/cameras.json")
RUN_FOLDERS = ("", "stage1", "stage1/textures", "stage1/views", "instances", "textures", "previews")


class RunFolder:
    """The run folder: settings check, atomic writes, and what is already done.

    Every finished piece (stage 1's done.json, each instance's npz) carries the fingerprint of the settings
    it was made with, so a resumed run trusts only pieces that are whole and made with its own settings, and
    recomputes the others, saying why in log.txt.
    """

    def __init__(self, root: str | Path, cfg: Config, opts: RunOptions):
        self.root = Path(root)
        self.cfg = cfg
        self.opts = opts
        self.fp = fingerprint(cfg, opts)
        self._notes: list[str] = []     # said in log.txt once the folder is open

    @property
    def complete(self) -> bool:
        """A finished run with these settings (metrics.json is written last and carries the fingerprint)."""
        p = self.root / "metrics.json"
        try:
            return json.loads(p.read_text()).get("fingerprint") == self.fp
        except (OSError, ValueError, AttributeError):
            return False

    def _has_work(self) -> bool:
        return (self.root / "stage1" / "done.json").exists() or any((self.root / "instances").glob("*.npz"))

    def _clear(self) -> None:
        """Remove what a run writes (RUN_OUTPUTS), never anything else, then the run's folders left empty."""
        for pattern in RUN_OUTPUTS:
            for p in self.root.glob(pattern):
                if p.is_file() or p.is_symlink():
                    p.unlink()
        for sub in sorted(RUN_FOLDERS, key=len, reverse=True):
            d = self.root / sub
            if sub and d.is_dir() and not any(d.iterdir()):
                d.rmdir()

    def _check_writable(self) -> None:
        root = self.root
        if root.exists() and not root.is_dir():
            raise RoomPainterError(f"--out {root}: is a file, not a folder")
        try:
            root.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise RoomPainterError(f"--out {root}: cannot create the run folder ({e.strerror or e})") from None
        try:
            probe = root / f".write-test-{os.getpid()}.partial"
            probe.write_bytes(b"")
            probe.unlink()
        except OSError as e:
            raise RoomPainterError(f"--out {root}: cannot write into the folder ({e.strerror or e})") from None

    def open(self) -> None:
        meta = self.root / "run.json"
        if self.root.is_dir() and any(self.root.iterdir()) and not meta.exists():
            raise RoomPainterError(f"{self.root}: folder exists, is not empty and holds no RoomPainter run "
                                   f"(no run.json); --force only replaces run folders; use another --out")
        if meta.exists():
            try:
                old = json.loads(meta.read_text())
                old_fp = old.get("fingerprint") if isinstance(old, dict) else None
            except (OSError, ValueError):
                old_fp = None
                self._notes.append("run.json was unreadable: rewritten; finished pieces are checked one by one")
            if old_fp is not None and old_fp != self.fp:
                if self._has_work() and not self.opts.force:
                    raise RoomPainterError(
                        f"{self.root}: holds a run made with different settings or scene; use another --out, or "
                        f"--force to discard it")
                self._clear()
                self._notes.append("the folder held a run with other settings: "
                                   + ("discarded (--force)" if self.opts.force else "it had no finished work"))
        self._check_writable()
        for sub in RUN_FOLDERS:   # temporary files of a run killed mid-write
            d = self.root / sub
            for stale in d.glob(f".*{PARTIAL_SUFFIX}") if d.is_dir() else []:
                stale.unlink()
        # Absolute paths, so that `roompainter eval` finds the scene from any working directory.
        absolute = lambda p: str(Path(p).resolve()) if p else None  # noqa: E731
        atomic_write(meta, json.dumps({"fingerprint": self.fp, "scene": absolute(self.opts.scene),
                                       "room": self.opts.room, "future_dir": absolute(self.opts.future_dir),
                                       "created": time.time()}, indent=2))
        self.cfg.save(self.root / "config.json")
        for note in self._notes:
            self.log(note)

    def log(self, msg: str) -> None:
        with open(self.root / "log.txt", "a") as f:
            f.write(f"{time.strftime('%Y-%m-%d %H:%M:%S')} {msg}\n")

    def load_stage1(self) -> dict | None:
        """Stage 1's saved result ({done.json's keys, texels, painted}) when whole and made with these
        settings; None (with the reason in log.txt) when it must be computed."""
        st1 = self.root / "stage1"
        if not (st1 / "done.json").exists():
            return None
        try:
            done = read_json(st1 / "done.json")
            if not isinstance(done, dict) or done.get("fingerprint") != self.fp:
                raise DamagedFileError(f"{st1 / 'done.json'}: made with other settings or damaged")
            arrays = read_npz(st1 / "painted.npz", ("texels", "painted"))
        except DamagedFileError as e:
            self.log(f"stage 1: recomputed: {e}")
            return None
        return {**done, **arrays}

    def load_instance(self, k: int, name: str) -> dict | None:
        """Instance k's saved stage-2 result when whole and made with these settings, else None (logged)."""
        path = self.instance_path(k, name)
        if not path.exists():
            return None
        try:
            z = read_npz(path, ("texels", "painted", "time_s", "consistency_rmse", "nfe", "views", "fingerprint"))
            if str(z["fingerprint"]) != self.fp:
                raise DamagedFileError(f"{path}: made with other settings")
        except DamagedFileError as e:
            self.log(f"instance {name}: recomputed: {e}")
            return None
        return z

    def instance_path(self, k: int, name: str) -> Path:
        return instance_file(self.root, k, name)


def instance_file(root: Path, k: int, name: str) -> Path:
    """Where a run folder keeps instance k's stage-2 result (texels, painted, timings)."""
    return Path(root) / "instances" / f"{k:03d}_{slug(name)}.npz"


def texture_pngs(folder: Path, scene: Scene, tex: TextureSet) -> None:
    """One PNG per instance (row 0 = top of the texture = v 1, as glTF expects with v' = 1 - v)."""
    from .imaging import save_png

    for k, inst in enumerate(scene.instances):
        if tex.sizes[k]:
            save_png(folder / f"{k:03d}_{slug(inst.name)}.png", tex.view(k).cpu().numpy())


def _generator(device: torch.device, seed: int, *salt: int) -> torch.Generator:
    g = torch.Generator(device=device)
    g.manual_seed(int(hashlib.sha256(repr((seed, *salt)).encode()).hexdigest()[:15], 16))
    return g


# Host/GPU bytes per pixel of one view that a sampling stage holds at once: G-buffers (40), depth control,
# images and renders (about 60), the projector's taps (about 100) and the networks' activations at the
# smallest widths (the rest); a lower bound, used only to refuse sizes that cannot fit.
BYTES_PER_VIEW_PIXEL = 400


def check_memory(cfg: Config, device) -> None:
    """RoomPainterError with the estimate when `render.res` cannot fit in this machine's memory (a view
    resolution of 100000 would ask for terabytes)."""
    res = cfg.render.res
    if not res:
        return
    views = max(cfg.rigs.global_.views, cfg.rigs.room.views, cfg.rigs.furniture.views) + cfg.rigs.fill.max_views
    need = BYTES_PER_VIEW_PIXEL * res * res * views
    if getattr(device, "type", str(device)) == "cuda":
        import torch
        have, what = torch.cuda.mem_get_info(device)[1], "GPU memory"
    else:
        have, what = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"), "memory"
    if need > have:
        raise RoomPainterError(f"--res {res} needs at least {need / 2**30:.0f} GiB for {views} views "
                               f"({what} here: {have / 2**30:.0f} GiB); lower --res")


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


def sampling_context(scene: Scene, cfg: Config, models, timing: bool = False) -> SamplingContext:
    """The sampling context of an unwrapped scene on the models' device."""
    from .diffusion.ddpm import DDPMSchedule
    from .diffusion.denoiser import Denoiser
    from .texture.projector import valid_texels

    dev = models.device
    res = cfg.render.res or models.native_res
    if res % 8:
        raise RoomPainterError(f"view resolution {res} is not a multiple of 8")
    rast = make_rasterizer(scene, cfg.render.backend, dev)
    maps = rast.texel_maps()
    sizes = [int(i.texture_size or 0) for i in scene.instances]
    valid = valid_texels(maps, sizes, dev)
    s = cfg.sampler
    schedule = DDPMSchedule.make(s.steps, s.train_timesteps)
    denoiser = Denoiser(models, s.controlnet_scale, s.chunk, s.attention, timing=timing,
                        attention_in_controlnet=s.attention_in_controlnet, alpha_bars=schedule.alphas_cumprod)
    return SamplingContext(res, rast, maps, sizes, valid, schedule, denoiser)


def model_defaults(cfg: Config, device, models=None) -> tuple[dict, dict]:
    """Apply the sampler settings the model recommends (its roompainter.json "sampler", e.g. the demo model's
    guidance) to `cfg` where the user left them (Config.apply_model_defaults). Done before a run's fingerprint,
    since they are part of what makes the run. Returns (the recommendation, what was set)."""
    from .diffusion.models import sampler_defaults

    recommended = sampler_defaults(cfg.model.name, device) if models is None else models.extra.get("sampler", {})
    try:
        return recommended, cfg.apply_model_defaults(recommended)
    except ConfigError as e:
        raise ModelError(f"model {cfg.model.name}: its roompainter.json 'sampler' is not usable ({e})") from None


def paint(cfg: Config, opts: RunOptions, models=None) -> dict:
    """Run (or resume) a painting into opts.out. Returns metrics.json's content.

    `models`: already loaded models to use (a batch worker loads them once for all its jobs); by default they
    are loaded from cfg.model.
    """
    from .diffusion.models import banner, load_models, weights_note
    from .diffusion.prompts import view_prompt
    from .metrics import coverage, peak_memory, reset_peak_memory
    from .sampling.mvis import mvis
    from .sampling.views import prepare

    t_start = time.perf_counter()
    cfg.validate()
    progress = not opts.quiet and sys.stderr.isatty()
    lines = not opts.quiet and not progress     # no terminal for the bars: one log line per stage/instance
    # Everything that can be refused is refused before any file is written or any model loads.
    if opts.scene is not None:
        check_scene_path(opts.scene)
    device = resolve_device(opts.device) if models is None else models.device
    check_memory(cfg, device)
    recommended, from_model = model_defaults(cfg, device, models)
    run = RunFolder(opts.out, cfg, opts)
    scene = load_scene(opts.scene, cfg.scene, room=opts.room, future_dir=opts.future_dir)
    for w in scene.warnings:
        log.warning("%s", w)
    check_instance_names(scene, cfg.instance_prompts, "--instance-prompt")
    run.open()
    run.log(f"scene {scene.source}: {len(scene)} instances, {scene.triangles} triangles")
    reset_peak_memory()
    if from_model:
        run.log("the model's recommended sampler settings: "
                + ", ".join(f"{k}={v}" for k, v in from_model.items()) + " (--set them to choose others)")
    if models is None:
        models = load_models(cfg.model.name, device, cfg.model.dtype, cfg.model.fp16_fix_vae)
        if models.extra.get("sampler", {}) and not from_model and models.extra["sampler"] != recommended:
            log.warning("model %s recommends %s, but --model %s was planned as another model: this run keeps the "
                        "config's sampler settings (--model %s uses them)", models.name, models.extra["sampler"],
                        cfg.model.name, models.name)
    dev = models.device
    if banner(models):
        print(banner(models), file=sys.stderr)
    note = weights_note(models)
    scene = unwrap_scene(scene, cfg.atlas)
    sc = sampling_context(scene, cfg, models, timing=opts.profile)
    res, rast, maps, sizes, valid, schedule, denoiser = (sc.res, sc.rast, sc.maps, sc.sizes, sc.valid, sc.schedule,
                                                         sc.denoiser)
    s = cfg.sampler
    times = {"stage1": 0.0, "stage2": 0.0, "instances": {}}

    # -- stage 1 ---------------------------------------------------------------------------------------------
    st1 = run.root / "stage1"
    done = run.load_stage1()
    if done is not None:
        tex1 = TextureSet(sizes, torch.from_numpy(done["texels"]).to(dev))
        painted1 = torch.from_numpy(done["painted"]).to(dev)
        rmse1 = done["consistency_rmse"]
        times["stage1"] = done["time_s"]
        denoiser.nfe += done["nfe"]
        run.log("stage 1 already done: skipped")
    else:
        t0 = time.perf_counter()
        rig = global_rig(scene, cfg.rigs, res)
        views = prepare(rig, rast, maps, sizes, cfg.texture, prompts=[])
        # The view prompts name what each view's G-buffer shows.
        prompts = [view_prompt(cfg.prompt, scene, views.gb.instance[k], s.sigma) for k in range(len(rig))]
        views.prompts = prompts
        nfe0 = denoiser.nfe
        if lines:
            log.info("stage 1 (MVIS): %d views, %d steps", len(rig), s.steps)
        r1 = mvis(denoiser, schedule, views, cfg, valid, _generator(dev, cfg.seed, 1), progress)
        tex1, painted1, rmse1 = r1.textures, r1.painted, r1.consistency_rmse
        times["stage1"] = time.perf_counter() - t0
        _write_stage1(run, scene, r1, views, prompts, note)
        atomic_write(st1 / "done.json", json.dumps({"consistency_rmse": rmse1, "time_s": times["stage1"],
                                                    "nfe": denoiser.nfe - nfe0, "prompts": prompts,
                                                    "fingerprint": run.fp}))
        run.log(f"stage 1 done in {times['stage1']:.1f} s, consistency RMSE {rmse1:.4f}")
        if lines:
            log.info("stage 1 done in %.1f s (consistency RMSE %.4f); elapsed %.1f s", times["stage1"], rmse1,
                     time.perf_counter() - t_start)
    cov1 = coverage(scene, maps, painted1)

    metrics = {"fingerprint": run.fp, "model": models.name, "real_weights": models.real_weights,
               "device": str(dev), "seed": cfg.seed, "res": res, "steps": s.steps,
               "guidance": {"start": s.guidance_start, "end": s.guidance_end,
                            "from": "model" if "sampler.guidance_start" in from_model else "config"},
               "consistency_rmse": rmse1,
               "consistency_rmse_stage1": rmse1, "coverage_stage1": cov1,
               "phase_boundaries": boundaries_record(s, res, schedule.alphas_cumprod)}
    final_tex, final_painted = tex1, painted1
    if not opts.stage1_only and s.use_mvrs:
        from .sampling.mvrs import repaint_scene
        final_tex, final_painted, inst_rows, rmse2 = repaint_scene(
            run, scene, cfg, rast, maps, sizes, valid, tex1, painted1, denoiser, schedule, res, times, opts.quiet,
            lambda *salt: _generator(dev, cfg.seed, *salt), note)
        metrics["instances"] = inst_rows
        metrics["consistency_rmse_stage2"] = rmse2
    metrics["nfe"] = denoiser.nfe
    metrics["coverage_final"] = coverage(scene, maps, final_painted)
    texture_pngs(run.root / "textures", scene, final_tex)

    if not opts.stage1_only:
        from .export import export_all
        if lines:
            log.info("exports and previews")
        metrics.update(export_all(run.root, scene, final_tex, final_painted, cfg, rast, note))
    metrics["peak_mem_bytes"] = peak_memory(dev)
    times["total"] = time.perf_counter() - t_start
    if opts.profile:
        metrics["profile_s"] = dict(denoiser.times)
    metrics["time_s"] = {"total": times["total"], "stage1": times["stage1"], "stage2": times["stage2"],
                         "instances": times["instances"]}
    atomic_write(run.root / "metrics.json", json.dumps(metrics, indent=2))
    run.log(f"finished in {times['total']:.1f} s")
    if banner(models):
        print(banner(models), file=sys.stderr)
    return metrics


def _write_stage1(run: RunFolder, scene: Scene, r1, views, prompts: list[str], note: str) -> None:
    from .imaging import save_png, views_sheet

    st1 = run.root / "stage1"
    texture_pngs(st1 / "textures", scene, r1.textures)
    imgs = r1.images.cpu().numpy()
    for k, img in enumerate(imgs):
        save_png(st1 / "views" / f"view{k:02d}.png", img)
    sheet = views_sheet(views.control.cpu().numpy(), imgs, r1.rendered.cpu().numpy(),
                        f"stage 1 (MVIS): {prompts[0] if prompts else ''}{note}")
    save_png(st1 / "contact.png", sheet)
    # A stage-1-only run is complete with these; the full run's previews/contact.png comes with the exports.
    save_png(run.root / "contact.png", sheet)
    atomic_npz(st1 / "painted.npz", texels=r1.textures.data.cpu().numpy(), painted=r1.painted.cpu().numpy())
