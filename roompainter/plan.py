"""A run's plan: everything that is decided before a model loads or a file is written.

    p = plan(cfg, RunOptions(out="runs/sample"))                     # a paint
    p = plan(None, EditOptions(source="runs/sample", instances=["double_bed"]))   # an edit
    print(p.nfe, p.views, p.differs_from_paper())

`plan` resolves the model and its profile (the config values the model recommends, applied where the user gave
nothing), the config, the run's fingerprint and folder, the scene, the rigs (views per instance) and the NFE.
The CLI, batch and edit call it once per run; `roompainter paint --dry-run` prints it; the pipeline runs it.
Everything that can be refused is refused here, in one line.
"""
from __future__ import annotations

import copy
import hashlib
import json
import logging
import os
from dataclasses import dataclass, field, replace
from pathlib import Path

import torch

from .cameras import global_rig
from .config import Config, override_text
from .devices import resolve_device
from .diffusion.adapters import ADAPTERS, adapter_for, adapter_identity, adapter_parameters, adapter_profile
from .diffusion.models import MODELS, demo_trained, model_profile, parameter_count, resolve_dtype, weights_identity
from .errors import ConfigError, InputError, ModelError, SceneError
from .imaging import read_image
from .intrinsics.estimators import Resolved, resolve_estimator
from .runs import EDITS, RunFiles, RunFolder, check_finished
from .diffusion.samplers import timesteps_for
from .sampling.mvrs import instance_rig
from .sampling.schedule import evaluations_per_view
from .scene import load_scene
from .scene.load import check_scene_path

log = logging.getLogger("roompainter")


@dataclass
class RunOptions:
    """A paint: the scene, where the run goes and how it runs (the method's settings are the config's)."""

    scene: str | None = None
    room: str | None = None
    future_dir: str | None = None
    out: str = "runs/paint"
    stage1_only: bool = False
    force: bool = False
    quiet: bool = False
    device: str = "auto"


@dataclass
class EditOptions:
    """An edit of a finished run (`roompainter edit`): which instances, with what text, seed and strength."""

    source: str = ""                 # the finished run folder (never modified)
    instances: list[str] = field(default_factory=list)   # names of the instances to repaint
    prompt: str | None = None        # their own text (in place of the category); None: the category
    seed: int | None = None          # default: the source run's seed + 1 (a new sample)
    strength: float = 1.0            # (0, 1]
    out: str | None = None           # default: RUN_DIR/edits/<n>/
    quiet: bool = False
    device: str = "auto"
    force: bool = False
    overrides: list[str] = field(default_factory=list)          # "key=value" on top of the source's config
    instance_prompts: dict[str, str] = field(default_factory=dict)   # more instances' own texts
    reference: str | None = None     # a reference image for the edited instances (their stage-2 rigs)


# Config keys that say what a run is (its text, reference images, seed, model), not how the paper's method runs.
# The PBR step and the export's material choice come after the method's painting and change none of it.
NOT_METHOD = ("prompt", "seed", "instance_prompts", "model", "pbr", "export", "reference")


@dataclass
class Plan:
    """A resolved run. `cfg` is the config that runs (the profile applied); `meta` is what the run folder records
    about its input."""

    kind: str                        # "paint" or "edit"
    cfg: Config
    options: RunOptions | EditOptions
    device: torch.device
    model: str                       # as configured ("auto", "demo", a folder)
    resolved_model: str              # what it loads here
    profile_source: str | None       # the roompainter.json whose recommendations apply; None: none
    applied: dict                    # {dotted key: value} that the profile set
    out: Path
    fingerprint: str
    meta: dict                       # scene, room, future_dir (absolute paths), weights (weights_identity)
    scene: object                    # the loaded Scene (not yet unwrapped)
    res: int                         # view size, pixels
    views: dict                      # "stage 1" and each repainted instance -> its number of views
    nfe: int                         # UNet evaluations of the run (views x steps x guidance halves)
    guidance_from: str = "config"    # "model" where the profile gave the guidance pair
    source_metrics: dict | None = None   # an edit: the edited run's metrics
    edited: list[int] = field(default_factory=list)   # an edit: the instances it repaints
    pbr: object = None               # the PBR estimator it runs (intrinsics.estimators.Resolved)
    # The reference images (reference_inputs: instance or None for the room's, image, sha256), and the adapter
    # that reads them (diffusion/adapters.py; None without any).
    references: list[dict] = field(default_factory=list)
    adapter: str | None = None

    @property
    def skips_stage2(self) -> bool:
        """A paint without stage 2: --stage1-only (which also makes no PBR maps and no exports), or --no-mvrs
        (exported like a full run)."""
        return self.kind == "paint" and (self.options.stage1_only or not self.cfg.sampler.use_mvrs)

    def differs_from_paper(self) -> dict:
        """{dotted key: {value, paper, source}} for every method parameter that differs from the paper's
        value (the config's default); the documented fixes (FIXES) are defaults and so never listed."""
        out = {}
        for k, (v, paper) in self.cfg.differs_from(Config(), skip=NOT_METHOD).items():
            out[k] = {"value": v, "paper": paper, "source": self.cfg.source(k)}
        return out

    def to_dict(self) -> dict:
        """What `roompainter paint --dry-run --json` prints."""
        ref = self.reference_record()
        est = estimate(self.resolved_model, self.device, self.cfg, self.res, self.nfe, max(self.views.values()),
                       (ref or {}).get("parameters") or 0)
        return {"kind": self.kind, "model": self.resolved_model, "model_as_given": self.model,
                "profile": {"source": self.profile_source, "applied": self.applied},
                "device": str(self.device), "out": str(self.out), "fingerprint": self.fingerprint,
                "weights": self.meta.get("weights"),
                "res": self.res, "config": self.cfg.to_dict(), "differs_from_paper": self.differs_from_paper(),
                "fixes": FIXES, "views": self.views, "nfe": self.nfe, "estimate": est,
                "pbr": {"estimator": self.pbr.name, "why": self.pbr.why, "shaded_input": not self.pbr.unlit},
                "reference": ref}

    def reference_record(self) -> dict | None:
        """The dry run's "reference": the images, their scale, where instance images act in stage 1, and the
        adapter with its parameters and memory in the run's dtype (None without a reference)."""
        if self.adapter is None:
            return None
        try:
            n = adapter_parameters(self.adapter)
        except ModelError:
            n = None
        item = torch.empty(0, dtype=resolve_dtype(self.cfg.model.dtype, self.device)).element_size()
        return {"adapter": self.adapter, "parameters": n,
                "memory_gib": None if n is None else round(n * item / 2**30, 2), "scale": self.cfg.reference.scale,
                "instance_stage1": self.cfg.reference.instance_stage1, "images": self.references}


# The departures from the paper that fix or settle it, for every model (README "Where RoomPainter differs from
# the paper" gives the reasons): {name: the switch, or "" where there is none}.
FIXES = {
    "merge normalised by sum W^exp + gamma (the printed formula divides by sum W + gamma)": "",
    "back-projection weighted by the valid bilinear taps": "",
    "composite mask M = the painted coverage": "",
    "RePaint keeps a latent only where its whole 8x8 block is painted": "sampler.repaint_threshold",
    "global cameras kept out of the furniture's boxes": "",
    "seam padding of every texture": "texture.pad_radius=0",
}


# -- fingerprint --------------------------------------------------------------------------------------------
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


def fingerprint(cfg: Config, scene: str | None, room: str | None, future_dir: str | None,
                edit: dict | None = None, weights: str = "", references: list[dict] | None = None) -> str:
    """What makes two runs the same: every parameter (but pbr.consensus and pbr.estimator), the scene's bytes,
    the room, the painting model's weights (`weights`: diffusion/models.py weights_identity), the reference
    images' bytes and their adapter's weights (`references`: reference_inputs, the adapter's identity in
    `weights`), and for an edit what it repaints and how."""
    conf = cfg.to_dict()
    # the reference images count by their bytes (references), not by where they lie; without any, the section
    # is left out (a run without one keeps the fingerprint it had before references existed)
    ref = conf.pop("reference")
    # pbr.consensus and pbr.estimator change only the PBR pieces, which carry both in their identity (the
    # estimator's weights: stages.pbr_maps): a rerun that changes them makes those again and keeps the rest
    del conf["pbr"]["consensus"], conf["pbr"]["estimator"]
    # the room rig's neighbours: stage 2 relates all of a rig's views, so the key changes nothing there
    del conf["rigs"]["room"]["neighbours"]
    key = {"config": conf, "scene": _file_digest(scene), "room": room, "future_dir": future_dir,
           "weights": weights}
    if references:
        key["references"] = [[r["instance"], r["sha256"]] for r in references]
        key["reference"] = {"scale": ref["scale"], "adapter": ref["adapter"]}
    if edit is not None:
        key["edit"] = edit
    return hashlib.sha256(json.dumps(key, sort_keys=True).encode()).hexdigest()[:16]


def _absolute(p: str | None) -> str | None:
    # Absolute paths, so that `roompainter eval` finds the scene from any working directory.
    return str(Path(p).resolve()) if p else None


# -- memory ---------------------------------------------------------------------------------------------------
# Host/GPU bytes per pixel of one view that a sampling stage holds at once: G-buffers (40), depth control,
# images and renders (about 60), the projector's taps (about 100) and the networks' activations at the
# smallest widths (the rest); a lower bound, used only to refuse sizes that cannot fit.
BYTES_PER_VIEW_PIXEL = 400


def memory_here(device: torch.device) -> tuple[int, str]:
    """(bytes, what) of the memory a run on `device` has: the GPU's, or this machine's."""
    if device.type == "cuda":
        return torch.cuda.mem_get_info(device)[1], "GPU memory"
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"), "memory"


def check_memory(cfg: Config, device: torch.device) -> None:
    """RoomPainterError with the estimate when `render.res` cannot fit in this machine's memory (a view
    resolution of 100000 would ask for terabytes)."""
    res = cfg.render.res
    if not res:
        return
    views = max(cfg.rigs.global_.views, cfg.rigs.room.views,
                cfg.rigs.furniture.views + cfg.rigs.furniture.underside_views)
    need = BYTES_PER_VIEW_PIXEL * res * res * views
    have, what = memory_here(device)
    if need > have:
        raise InputError(f"--res {res} needs at least {need / 2**30:.0f} GiB for {views} views "
                               f"({what} here: {have / 2**30:.0f} GiB); lower --res")


def estimate(model: str, device: torch.device, cfg: Config, res: int, nfe: int, views: int,
             extra_parameters: int = 0) -> dict:
    """A rough estimate of a run's peak memory (weights in the run's dtype, a reference adapter's
    `extra_parameters` included, plus the views' buffers) and time (NFE x seconds per NFE, scaled by the view area
    from the model table's figure for the device, models.MODELS); None where nothing was measured."""
    try:
        dtype = resolve_dtype(cfg.model.dtype, device)
        params = parameter_count(model)
    except ModelError:
        dtype, params = torch.float32, None
    itemsize = torch.empty(0, dtype=dtype).element_size()
    buffers = BYTES_PER_VIEW_PIXEL * res * res * views
    mem = None if params is None else (params + extra_parameters) * itemsize + buffers
    fig = MODELS[model].speed.get(device.type) if model in MODELS else None
    t = None if fig is None else nfe * fig[0] * (res / fig[1]) ** 2
    have, what = memory_here(device)
    return {"parameters": params, "peak_memory_gib": None if mem is None else round(mem / 2**30, 2),
            "memory_here_gib": round(have / 2**30, 1), "time_s": None if t is None else round(t, 1),
            "time_basis": fig[2] if fig else f"nothing measured for {model} on {device.type}",
            "dtype": str(dtype).replace("torch.", "")}


def check_instance_names(scene, names, what: str) -> None:
    """A one-line error for a name that is no instance of the scene, listing the instances."""
    known = [i.name for i in scene.instances]
    for n in names:
        if n not in known:
            raise InputError(f"{what} {n}: no such instance (instances: {', '.join(known)})")


# -- reference images -----------------------------------------------------------------------------------------
def reference_inputs(cfg: Config, known: list[dict] | None = None) -> list[dict]:
    """The run's reference images, each read and checked (imaging.read_image: one line for a missing, unreadable,
    huge or non-image file) and hashed: [{"instance": None (the room's) or a name, "image": absolute path,
    "sha256": the file's digest}]. `known`: an edited run's, whose images need not still be where they were
    (the run folder keeps a copy)."""
    ref = cfg.reference
    wanted = ([(None, ref.image, "--reference")] if ref.image else []) + [
        (name, path, f"--instance-reference {name}=") for name, path in sorted(ref.instances.items())]
    out = []
    for inst, path, what in wanted:
        had = next((r for r in known or [] if r["instance"] == inst and r["image"] == _absolute(path)), None)
        if had is not None and not Path(path).is_file():
            out.append(dict(had))
            continue
        read_image(path, what.rstrip("="))
        out.append({"instance": inst, "image": _absolute(path), "sha256": _file_digest(path)})
    return out


def _adapter(cfg: Config, resolved: str, references: list[dict]) -> tuple[str | None, str]:
    """(the adapter that reads the references, or None without any; its identity for the fingerprint)."""
    if not references:
        return None, ""
    family = MODELS[resolved].family if resolved in MODELS else \
        "sdxl" if (Path(resolved) / "text_encoder_2").is_dir() else "sd15"
    name = adapter_for(cfg.reference.adapter, resolved, demo_trained(resolved),
                       resolved not in ("tiny", "sdxl-random", "sd15-random"), family)
    if family not in (ADAPTERS[name].families if name in ADAPTERS else ("sdxl",)):
        raise ModelError(f"--reference-adapter {name}: it is for {'/'.join(ADAPTERS[name].families)} models, and "
                         f"{resolved} is {family}; leave it auto or pick one of the model's family")
    return name, adapter_identity(name)


# -- rigs and NFE ---------------------------------------------------------------------------------------------
def _instance_views(scene, cfg: Config, res: int, ks) -> dict[str, int]:
    return {scene.instances[k].name: len(instance_rig(scene, k, cfg, res)) for k in ks}


def _evaluations(cfg: Config, strength: float = 1.0) -> int:
    """UNet evaluations of one view over a stage on the sampler's grid (2 a step with guidance, 1 without; an edit
    of strength S < 1 starts at the first step at or below S x T)."""
    s = cfg.sampler
    return evaluations_per_view(s, timesteps_for(s.kind, s.steps, s.train_timesteps, s.original_steps), strength)


def _pbr(cfg: Config, model: str, exports: bool = True):
    """The PBR estimator the run uses (`pbr.estimator` resolved; a run without exports makes no maps)."""
    if not exports:
        return Resolved("none", "stage 1 only: no exports, so no PBR maps")
    return replace(resolve_estimator(cfg.pbr.estimator, model, demo_trained(model)), unlit=not cfg.pbr.shaded_input)


# -- the plan ---------------------------------------------------------------------------------------------
def plan(cfg: Config | None, options: RunOptions | EditOptions, models=None) -> Plan:
    """The plan of a paint (`cfg` and RunOptions) or of an edit (EditOptions; the config is the edited run's,
    `cfg` is not used). `models`: already loaded models the run will use (a batch worker's), whose device
    it takes. One-line RoomPainterErrors for everything that cannot run."""
    if isinstance(options, EditOptions):
        return _plan_edit(options, models)
    return _plan_paint(copy.deepcopy(cfg), options, models)


def _device(options, models) -> torch.device:
    return models.device if models is not None else resolve_device(options.device)


def _profile(cfg: Config, device: torch.device):
    """(the model's profile, what it set in cfg). `cfg` is valid before it, so a config the profile leaves
    invalid is the profile's fault, told as such."""
    prof = model_profile(cfg.model.name, device, cfg.model.lora)
    try:
        applied = cfg.apply_profile(prof.recommends)
        cfg.validate()
        return prof, applied
    except ConfigError as e:
        raise ModelError(f"model {cfg.model.name}: its profile ({prof.source}) is not usable ({e})") from None


def _plan_paint(cfg: Config, o: RunOptions, models) -> Plan:
    cfg.validate()
    if o.scene is not None:
        check_scene_path(o.scene)
    device = _device(o, models)
    check_memory(cfg, device)
    prof, applied = _profile(cfg, device)
    references = reference_inputs(cfg)       # the instance names are checked once the scene is read
    adapter, adapter_id = _adapter(cfg, prof.resolved, references)
    if adapter is not None:
        # the adapter's own recommendations (the demo adapter's scale, tuned on the demo model), where the user
        # gave nothing; recorded with the model's as the profile's
        applied = {**applied, **cfg.apply_profile(adapter_profile(adapter))}
    weights = weights_identity(prof.resolved, cfg.model.lora) + (f";{adapter_id}" if adapter_id else "")
    fp = fingerprint(cfg, o.scene, o.room, o.future_dir, weights=weights, references=references)
    meta = {"scene": _absolute(o.scene), "room": o.room, "future_dir": _absolute(o.future_dir), "weights": weights,
            **({"references": references} if references else {})}
    RunFolder(o.out, fp, meta, cfg, force=o.force).check()     # a bad --out is told before anything loads
    scene = load_scene(o.scene, cfg.scene, room=o.room, future_dir=o.future_dir)
    for w in scene.warnings:
        log.warning("%s", w)
    check_instance_names(scene, cfg.instance_prompts, "--instance-prompt")
    check_instance_names(scene, cfg.reference.instances, "--instance-reference")
    res = cfg.render.res or prof.native_res       # both multiples of 8 (Config.validate, models.read_meta)
    views = {"stage 1": len(global_rig(scene, cfg.rigs, res))}
    stage1_only = o.stage1_only or not cfg.sampler.use_mvrs
    if not stage1_only:
        views.update(_instance_views(scene, cfg, res, range(len(scene.instances))))
    nfe = _evaluations(cfg) * sum(views.values())
    return Plan("paint", cfg, o, device, cfg.model.name, prof.resolved, prof.source, applied, Path(o.out), fp, meta,
                scene, res, views, nfe, "model" if "sampler.guidance_start" in applied else "config",
                pbr=_pbr(cfg, prof.resolved, exports=not o.stage1_only), references=references, adapter=adapter)


def edit_fingerprint_key(src: Path, o: EditOptions) -> dict:
    return {"source": str(src.resolve()), "instances": list(o.instances), "strength": float(o.strength),
            "prompt": o.prompt or ""}


def _plan_edit(o: EditOptions, models) -> Plan:
    src = Path(o.source)
    src_metrics = check_finished(src)
    if not o.instances:
        raise InputError("edit: name at least one --instance")
    if not 0.0 < o.strength <= 1.0:
        raise InputError(f"--strength must be in (0, 1] (got {o.strength})")
    src_cfg = RunFiles(src).config()
    meta = RunFiles(src).meta() or {}
    # The source's config, whole (every key counts as given, so no profile applies again).
    cfg = Config.from_dict(src_cfg.to_dict())
    cfg.seed = o.seed if o.seed is not None else src_cfg.seed + 1
    if cfg.model.name == "auto" and src_metrics.get("model"):
        cfg.model.name = str(src_metrics["model"])     # the model that painted the rest of the room
    if not cfg.render.res and src_metrics.get("res"):
        cfg.render.res = int(src_metrics["res"])
    for key in ("model", "model.name"):
        if any(a.split("=", 1)[0].strip() == key for a in o.overrides):
            raise InputError(f"edit of {src}: '{key}' cannot be set: an edit paints with the model of the run it "
                             f"edits ({cfg.model.name})")
    cfg.override(o.overrides, source="--set")
    cfg.instance_prompts.update(o.instance_prompts)
    if o.prompt:
        for n in o.instances:
            cfg.instance_prompts[n] = o.prompt
    if o.reference:
        for n in o.instances:
            cfg.reference.instances[n] = o.reference
    cfg.validate()
    if meta.get("scene"):
        check_scene_path(meta["scene"])
    device = _device(o, models)
    prof = model_profile(cfg.model.name, device, cfg.model.lora)
    # the source's images need not be where they were: its folder keeps each image and its embeddings
    references = reference_inputs(cfg, meta.get("references"))
    adapter, adapter_id = _adapter(cfg, prof.resolved, references)
    if adapter is not None and not meta.get("references") and not any(
            a.split("=", 1)[0].strip().startswith("reference.") for a in o.overrides):
        # the source read no image, so its config holds no choice of these: the adapter's recommendations apply
        for key, v in adapter_profile(adapter).items():
            cfg.override([f"{key}={override_text(v)}"], source="profile")
    weights = weights_identity(prof.resolved, cfg.model.lora) + (f";{adapter_id}" if adapter_id else "")
    fp = fingerprint(cfg, meta.get("scene"), meta.get("room"), meta.get("future_dir"), edit_fingerprint_key(src, o),
                     weights=weights, references=references)
    out = Path(o.out) if o.out else _default_edit_out(src / EDITS, fp)
    inside = out.resolve().is_relative_to(src.resolve())
    if inside and out.resolve().parent != (src / EDITS).resolve():
        raise InputError(f"--out {out}: lies inside the run being edited (an edit never modifies its source; "
                               f"edits of it go to {src / EDITS}/<name>/ or outside it)")
    run_meta = {"scene": meta.get("scene"), "room": meta.get("room"), "future_dir": meta.get("future_dir"),
                "weights": weights, **({"references": references} if references else {})}
    RunFolder(out, fp, run_meta, cfg, force=o.force).check()
    scene = load_scene(meta.get("scene"), cfg.scene, room=meta.get("room"), future_dir=meta.get("future_dir"))
    check_instance_names(scene, o.instances, "--instance")
    check_instance_names(scene, o.instance_prompts, "instance_prompts:")
    check_instance_names(scene, cfg.reference.instances, "--instance-reference")
    edited = [k for k, i in enumerate(scene.instances) if i.name in set(o.instances)]
    res = cfg.render.res or prof.native_res
    views = _instance_views(scene, cfg, res, edited)
    nfe = _evaluations(cfg, o.strength) * sum(views.values())
    guidance_from = src_metrics.get("guidance", {}).get("from", "config") \
        if isinstance(src_metrics.get("guidance"), dict) else "config"
    return Plan("edit", cfg, o, device, cfg.model.name, prof.resolved, None, {}, out, fp, run_meta, scene, res,
                views, nfe, guidance_from, src_metrics, edited, _pbr(cfg, prof.resolved), references, adapter)


def _default_edit_out(root: Path, fp: str) -> Path:
    """RUN_DIR/edits/<n>: the folder of this same edit when one exists (to resume or reuse), else the next n
    (claimed when the edit runs: claim_edit_out)."""
    taken = []
    for d in sorted(root.iterdir()) if root.is_dir() else []:
        if d.is_dir() and d.name.isdigit() and len(d.name) < 12:
            taken.append(int(d.name))
            if (RunFiles(d).meta() or {}).get("fingerprint") == fp:
                return d
    return root / str(max(taken, default=0) + 1)


def claim_edit_out(p: Plan) -> None:
    """An edit going to a new RUN_DIR/edits/<n>: take the first n from the planned one whose folder this process
    creates itself (mkdir is atomic), so that edits started together never share a folder. A folder of the same
    edit (to resume) is kept."""
    if p.options.out or (RunFiles(p.out).meta() or {}).get("fingerprint") == p.fingerprint:
        return
    p.out.parent.mkdir(parents=True, exist_ok=True)
    n = int(p.out.name)
    while True:
        try:
            (p.out.parent / str(n)).mkdir()
            p.out = p.out.parent / str(n)
            return
        except FileExistsError:
            n += 1
