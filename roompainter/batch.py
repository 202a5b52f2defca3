"""Batch texturing: many rooms (or one room in many styles), one job per room, on Ray.

    jobs = read_manifest("rooms.jsonl")                  # or shorthand_jobs(scenes, template, styles)
    rows = run_batch(jobs, "runs/batch", Config(), BatchOptions(address="auto"))

Each job is a normal run (`recipes.run` of its plan) into `<out>/<job id>/`. With Ray, every job is a Ray task
(`gpus_per_job` GPUs where the cluster has them, else `cpus_per_job` CPUs); without it the jobs run one after
another, in one worker process where a job has a time limit (killed at the limit), else in this process. A
worker loads each model once. A failed job is retried `retries` times and reported without stopping the others;
a rerun skips finished jobs and resumes the others, and does not rerun a job that failed on unchanged bad input
unless `retry_failed`.

Manifest: JSONL (one object per line) or CSV with a header; paths are relative to the manifest's folder.

    {"scene": "rooms/bedroom1.glb", "prompt": "A Chinese style bedroom", "seed": 3}
    {"scene": "house.json", "room": "Bedroom-1234", "prompt": "A Japanese style bedroom", "sampler.steps": 30}
    {"edit": "runs/batch/000_bedroom1", "instances": "double_bed", "prompt": "red leather double bed"}

Keys: `scene` ("sample" or empty: the built-in room) or `edit` (a finished run, with `instances` and
`strength`), `room`, `prompt`, `seed`, `model`, `future_dir`, `id` (the run folder's name), `instance_prompts`,
`reference` (an image: the room's, or an edit row's instances'), `reference_scale`, `instance_references`
("name=image;name=image", or an object), `overrides` ("key=value;key=value") and any dotted config key
(`sampler.steps`).
"""
from __future__ import annotations

import copy
import csv
import glob
import hashlib
import io
import json
import logging
import multiprocessing
import os
import signal
import sys
import time
import traceback
from dataclasses import asdict, dataclass, field
from pathlib import Path

import trimesh
from tqdm import tqdm

from .config import Config, flatten, override_text
from .devices import resolve_device
from .diffusion.models import MODELS, load_models
from .errors import InputError, RoomPainterError, SceneError
from .files import atomic_write, bounded_slug, slug, writable_folder
from .plan import EditOptions, RunOptions, plan
from .progress import eta
from .recipes import run
from .runs import GLB, METRICS, FolderLock, RunFiles, is_run_folder, run_status
from .scene.front3d import room_ids

log = logging.getLogger("roompainter")

SCENE_SUFFIXES = (".glb", ".gltf", ".obj", ".ply", ".json")
_KEYS = ("id", "scene", "room", "prompt", "seed", "model", "future_dir", "overrides", "instance_prompts", "edit",
         "instances", "strength", "reference", "reference_scale", "instance_references")
# The metrics values the summary shows, in this order.
SUMMARY_METRICS = ("model", "device", "novel_view_unpainted", "coverage_stage1", "coverage_final",
                   "consistency_rmse", "nfe", "peak_mem_bytes")
# Seconds between two status lines of the running jobs (read from their progress files) in a log.
STATUS_EVERY_S = 30.0


@dataclass
class PaintJob:
    """One paint row of a batch: a scene, a prompt and their settings. Paths are absolute."""

    id: str
    scene: str | None                 # None = the built-in sample room
    prompt: str | None = None
    room: str | None = None
    seed: int | None = None
    model: str | None = None
    future_dir: str | None = None
    overrides: list[str] = field(default_factory=list)
    source: str = ""                  # where the row came from, for error messages
    instance_prompts: dict[str, str] = field(default_factory=dict)   # instance name -> own text
    instance_references: dict[str, str] = field(default_factory=dict)   # instance name -> its image (absolute)


@dataclass
class EditJob:
    """One edit row of a batch: a finished run folder and the instances to repaint in it."""

    id: str
    edit: str                         # the finished run folder to edit (absolute)
    instances: list[str] = field(default_factory=list)
    prompt: str | None = None
    seed: int | None = None
    strength: float = 1.0
    overrides: list[str] = field(default_factory=list)    # config keys on top of the edited run's config
    source: str = ""
    instance_prompts: dict[str, str] = field(default_factory=dict)
    model: str | None = None          # edits always use the model of the run they edit: a row's is refused
    reference: str | None = None      # the edited instances' reference image (absolute)


Job = PaintJob | EditJob


@dataclass
class BatchOptions:
    address: str | None = None        # an existing Ray cluster ("auto", "ray://host:10001"); None = local
    gpus_per_job: float = 1.0
    cpus_per_job: float = 1.0
    local_cpus: int | None = None     # CPUs of a local Ray instance (default: all of this machine's)
    retries: int = 2
    retry_failed: bool = False
    # Seconds a job may run before it is stopped and reported as timed out (never retried). None: the
    # default, its model's in the model table (an hour for the tiny and demo models, else no limit); 0: no limit.
    job_timeout: float | None = None
    use_ray: bool = True
    device: str = "auto"
    quiet: bool = False


# -- jobs ---------------------------------------------------------------------------------------------------
def _scene_path(value, base: Path) -> str | None:
    if value is None or str(value).strip().lower() in ("", "sample"):
        return None
    p = Path(str(value)).expanduser()
    return str((p if p.is_absolute() else base / p).resolve())


def _file_path(value, base: Path) -> str:
    """A path of a row (an image), absolute: relative ones from the manifest's folder."""
    p = Path(str(value).strip()).expanduser()
    return str((p if p.is_absolute() else base / p).resolve())


def _pairs(v, where: str, key: str = "instance_prompts", what: str = "TEXT") -> dict[str, str]:
    """instance_prompts (or `key`) from a JSON object or a CSV cell "name=text;name=text"."""
    if v is None or (isinstance(v, str) and not v.strip()):
        return {}
    if isinstance(v, dict):
        if not all(isinstance(a, str) and isinstance(b, str) for a, b in v.items()):
            raise RoomPainterError(f"{where}: {key} must map instance names to strings")
        return dict(v)
    out = {}
    for item in str(v).split(";"):
        if item.strip():
            if "=" not in item:
                raise RoomPainterError(f"{where}: {key} item '{item.strip()}' is not NAME={what}")
            a, b = item.split("=", 1)
            out[a.strip()] = b.strip()
    return out


def _row_job(row: dict, base: Path, where: str, index: int) -> Job:
    if row.get(None):         # csv.DictReader puts the fields past the header's under None
        raise RoomPainterError(f"{where}: {len(row[None])} more field(s) than the header has columns "
                               f"({row[None][0]!r}...); quote values that hold commas")
    row = {k.strip(): v for k, v in row.items() if k is not None}
    prompts = _pairs(row.pop("instance_prompts", None), where)
    # image paths are relative to the manifest's folder, as scenes are
    refs = {n: _file_path(p, base) for n, p in
            _pairs(row.pop("instance_references", None), where, "instance_references", "IMAGE").items()}
    row = flatten(row, keep=())
    unknown = [k for k in row if k not in _KEYS and "." not in k]
    if unknown:
        raise RoomPainterError(f"{where}: unknown column '{unknown[0]}' (expected {', '.join(_KEYS)} or a config "
                               f"key such as sampler.steps)")
    is_edit = row.get("edit") not in (None, "")
    if "scene" not in row and not is_edit:
        raise RoomPainterError(f"{where}: no 'scene' (or 'edit': a finished run folder)")

    def opt(k):
        v = row.get(k)
        return None if v is None or (isinstance(v, str) and not v.strip()) else v

    overrides = []
    ov = opt("overrides")
    if ov is not None:
        items = ov if isinstance(ov, list) else str(ov).split(";")
        overrides += [str(i).strip() for i in items if str(i).strip()]
    overrides += [f"{k}={override_text(v)}" for k, v in row.items() if "." in k and opt(k) is not None]
    reference = _file_path(opt("reference"), base) if opt("reference") is not None else None
    if opt("reference_scale") is not None:
        overrides.append(f"reference.scale={override_text(opt('reference_scale'))}")
    seed = opt("seed")
    if seed is not None:
        try:
            seed = int(seed)
        except (TypeError, ValueError):
            raise RoomPainterError(f"{where}: seed '{seed}' is not an integer") from None
    if is_edit:
        src = Path(str(row["edit"])).expanduser()
        src = (src if src.is_absolute() else base / src).resolve()
        inst = opt("instances")
        names = inst if isinstance(inst, list) else [x.strip() for x in str(inst or "").split(";") if x.strip()]
        if not names:
            raise RoomPainterError(f"{where}: an edit row needs 'instances' (the instances to repaint)")
        try:
            strength = float(opt("strength") if opt("strength") is not None else 1.0)
        except (TypeError, ValueError):
            raise RoomPainterError(f"{where}: strength '{opt('strength')}' is not a number") from None
        if opt("model") is not None:
            raise RoomPainterError(f"{where}: an edit row takes no 'model' (an edit paints with the model of the "
                                   f"run it edits)")
        return EditJob(id=str(opt("id") or f"{index:03d}_edit_{slug(src.name)}"), edit=str(src),
                       instances=[str(n) for n in names], prompt=opt("prompt"), seed=seed, strength=strength,
                       overrides=overrides, source=where, instance_prompts=prompts, reference=reference)
    if reference is not None:
        overrides.append(f"reference.image={override_text(reference)}")
    scene = _scene_path(row.get("scene"), base)
    name = Path(scene).stem if scene else "sample"
    fd = opt("future_dir")
    return PaintJob(id=str(opt("id") or f"{index:03d}_{slug(name)}"), scene=scene, prompt=opt("prompt"),
               room=opt("room"), seed=seed, model=opt("model"),
               future_dir=str((base / fd).resolve()) if fd else None, overrides=overrides, source=where,
               instance_prompts=prompts, instance_references=refs)


def read_manifest(path: str | Path) -> list[Job]:
    """Jobs from a JSONL or CSV manifest (see the module docstring)."""
    path = Path(path)
    try:
        text = path.read_bytes().decode("utf-8-sig")      # -sig: Excel's CSVs start with a byte-order mark
    except OSError as e:
        raise RoomPainterError(f"{path}: cannot read manifest ({e.strerror})") from None
    except UnicodeDecodeError as e:
        raise RoomPainterError(f"{path}: not UTF-8 text (byte {e.start}); save the manifest as UTF-8") from None
    base = path.resolve().parent
    jobs = []
    if path.suffix.lower() == ".csv":
        for i, row in enumerate(csv.DictReader(io.StringIO(text)), start=1):
            jobs.append(_row_job(row, base, f"{path}: row {i + 1}", i))
    else:
        for i, line in enumerate(text.splitlines(), start=1):
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            try:
                row = json.loads(line)
            except ValueError as e:
                raise RoomPainterError(f"{path}: line {i} is not JSON ({e.msg})") from None
            if not isinstance(row, dict):
                raise RoomPainterError(f"{path}: line {i} is not a JSON object")
            jobs.append(_row_job(row, base, f"{path}: line {i}", len(jobs) + 1))
    if not jobs:
        raise RoomPainterError(f"{path}: no jobs")
    _check_ids(jobs)
    return jobs


def shorthand_jobs(scenes: str, template: str, styles: list[str], overrides: list[str] | None = None) -> list[Job]:
    """One job per scene and style: `scenes` is a folder (its scene files) or a glob; the prompt is
    `template` with {style} replaced."""
    p = Path(scenes).expanduser()
    files = sorted(str(f) for f in p.iterdir() if f.suffix.lower() in SCENE_SUFFIXES) if p.is_dir() else \
        sorted(glob.glob(scenes))
    if not files:
        raise RoomPainterError(f"{scenes}: no scene files ({', '.join(SCENE_SUFFIXES)})")
    styles = [s.strip() for s in styles if s.strip()] or [""]
    if "{style}" not in template and styles != [""]:
        raise RoomPainterError(f"--prompt-template '{template}' has no {{style}} to put the styles into")
    jobs = []
    for f in files:
        for s in styles:
            jid = slug(Path(f).stem) + (f"-{slug(s)}" if s else "")
            jobs.append(PaintJob(id=jid, scene=str(Path(f).resolve()), prompt=template.replace("{style}", s),
                                 overrides=list(overrides or []), source=f"{f} ({s or 'no style'})"))
    _check_ids(jobs)
    return jobs


def house_jobs(house: str, future_dir: str | None = None, left_out: list[str] | None = None) -> list[PaintJob]:
    """One job per room of a 3D-FRONT house that holds anything (`roompainter paint house.json --room all`);
    a job's id, its folder, is the room's name (front3d.room_keys) as a bounded slug with a hash
    (files.bounded_slug), and its 3D-FRONT record (runs.FRONT3D) keeps the room's id as the house has it.
    Rooms with nothing to paint are left out, a line each in `left_out` (front3d.room_ids)."""
    path = Path(house).resolve()
    ids = room_ids(path, left_out)
    if not ids:
        raise SceneError(f"{house}: no room holds any meshes or furniture")
    fd = str(Path(future_dir).resolve()) if future_dir else None
    jobs = [PaintJob(id=bounded_slug(r), scene=str(path), room=r, future_dir=fd, source=f"{house}: room {r}")
            for r in ids]
    _check_ids(jobs)
    return jobs


def write_house_glb(path: Path, out: Path, jobs: list[PaintJob], rows: list[dict]) -> int:
    """house.glb: every painted room's GLB (runs.GLB) under a node named for its room (the rooms share the
    house's frame, so they stand where the house has them). Returns how many rooms it holds."""
    house = trimesh.Scene()
    done = {r["job"] for r in rows if r["status"] == "done"}
    n = 0
    for job in jobs:
        glb = out / job.id / GLB
        if job.id not in done or not glb.is_file():
            continue
        room = trimesh.load(str(glb), file_type="glb", force="scene", process=False)
        house.graph.update(frame_from=house.graph.base_frame, frame_to=job.room)
        for node in room.graph.nodes_geometry:
            transform, geom = room.graph[node]
            house.add_geometry(room.geometry[geom], node_name=f"{job.room}/{node}", geom_name=f"{job.id}/{geom}",
                               parent_node_name=job.room, transform=transform)
        n += 1
    if n:
        atomic_write(path, house.export(file_type="glb"))
    return n


def _check_ids(jobs: list[Job]) -> None:
    seen = {}
    for j in jobs:
        if j.id in seen:
            raise RoomPainterError(f"{j.source}: job id '{j.id}' repeats {seen[j.id]}")
        if slug(j.id) != j.id or j.id.startswith("."):
            raise RoomPainterError(f"{j.source}: job id '{j.id}' is not a plain folder name")
        seen[j.id] = j.source


def job_plan(base: Config, job: Job, out: Path, device: str = "auto", models=None):
    """The job's plan (plan.plan): a paint job's config is the batch's with the row's keys; an edit job's is
    the edited run's, with the edit."""
    if isinstance(job, EditJob):
        # The batch's own config keys (its file, --set) and the row's go on top of the edited run's config.
        flat = flatten(base.to_dict())
        given = [f"{k}={override_text(v)}" for k, v in flat.items() if base.given(k)
                 and k not in ("instance_prompts", "prompt", "seed", "model.name")]
        return plan(None, EditOptions(source=job.edit, instances=list(job.instances), prompt=job.prompt,
                                      seed=job.seed, strength=job.strength, out=str(out / job.id), quiet=True,
                                      device=device, overrides=given + list(job.overrides),
                                      instance_prompts={**base.instance_prompts, **job.instance_prompts},
                                      reference=job.reference), models)
    # A deep copy keeps which keys the batch's config file gave (Config.given), which the model's profile respects.
    cfg = copy.deepcopy(base).override(job.overrides, source="manifest")
    cfg.override([f"{k}={v}" for k, v in (("prompt", job.prompt), ("seed", job.seed), ("model.name", job.model))
                  if v is not None], source="manifest")
    cfg.instance_prompts.update(job.instance_prompts)
    cfg.reference.instances.update(job.instance_references)
    return plan(cfg, RunOptions(scene=job.scene, room=job.room, future_dir=job.future_dir, out=str(out / job.id),
                                quiet=True, device=device), models)


def _input_key(job: Job, base: Config) -> str:
    """What a failure on bad input depends on: the job's row, the batch's config and the state of the job's
    input file (the scene, or the edited run's metrics file), so that fixing any of them reruns the job."""
    path = job.scene if isinstance(job, PaintJob) else str(Path(job.edit) / METRICS)
    st = None
    if path:
        try:
            s = os.stat(path)
            st = (s.st_size, s.st_mtime_ns)
        except OSError:
            st = "missing"
    key = json.dumps({"job": asdict(job), "config": base.to_dict(), "input": st}, sort_keys=True, default=str)
    return hashlib.sha256(key.encode()).hexdigest()[:16]


def _failure_path(out: Path, job: Job) -> Path:
    return out / ".batch" / f"{job.id}.failed.json"


def job_state(job: Job, out: Path, base: Config, device: str = "auto"):
    """('done', metrics, plan) | ('failed', failure record: bad input, unchanged since, plan or None) |
    ('pending', None, plan or None)."""
    try:
        p = job_plan(base, job, out, device)
    except RoomPainterError:
        p = None
    if p is not None and RunFiles(p.out).finished(fingerprint=p.fingerprint):
        return "done", RunFiles(p.out).metrics(), p
    f = _failure_path(out, job)
    if f.exists():
        try:
            rec = json.loads(f.read_text())
        except (OSError, UnicodeDecodeError, ValueError):
            rec = None
        if isinstance(rec, dict) and rec.get("kind") == "input" and rec.get("key") == _input_key(job, base):
            return "failed", rec, p
    return "pending", None, p


# -- running one job (in a worker) -------------------------------------------------------------------------
_MODELS: dict[tuple, object] = {}


def worker_models(cfg: Config, device: str):
    """The worker's models for this config, loaded on first use and kept (a worker serves many jobs)."""
    key = (cfg.model.name, device, cfg.model.dtype, cfg.model.fp16_fix_vae, cfg.model.lora, cfg.model.lora_scale)
    if key in _MODELS:
        return _MODELS[key], False
    m = load_models(cfg.model.name, device, cfg.model.dtype, cfg.model.fp16_fix_vae, cfg.model.lora,
                    cfg.model.lora_scale)
    _MODELS[key] = m
    return m, True


def run_job(job: Job, out: str | Path, base: Config, device: str = "auto", planned=None) -> dict:
    """Run one job (resuming its folder). Never raises but BaseExceptions (KeyboardInterrupt): returns
    {"status": "done" | "failed", ...}. `base` travels to a worker whole (pickled), so it keeps which keys its
    file gave.
    `planned`: the job's plan made by the batch, used where it was made for this worker's device."""
    out = Path(out)
    t0 = time.perf_counter()
    res = {"id": job.id, "pid": os.getpid(), "models_loaded": False}
    try:
        p = planned
        if p is None or p.device != resolve_device(device):
            p = job_plan(base, job, out, device)
        models, loaded = worker_models(p.cfg, device)
        res["models_loaded"] = loaded
        res.update(status="done", metrics=run(p, models))
    except InputError as e:    # bad input (a scene, a value, a run to edit): rerunning cannot help until it changes
        res.update(status="failed", kind="input", error=str(e))
    except RoomPainterError as e:
        res.update(status="failed", kind="error", error=str(e))
    except Exception as e:  # noqa: BLE001 - a job's failure must not stop the batch
        res.update(status="failed", kind="error", error=f"{type(e).__name__}: {e}", traceback=traceback.format_exc())
    res["time_s"] = time.perf_counter() - t0
    return res


# -- the batch ----------------------------------------------------------------------------------------------
def job_timeout(job: Job, base: Config, opts: BatchOptions) -> float | None:
    """The time limit of `job` in seconds, or None for none (see BatchOptions.job_timeout)."""
    if opts.job_timeout is not None:
        return opts.job_timeout or None
    model = job.model or base.model.name
    return MODELS[model].timeout_s if model in MODELS else None


def _timed_out(job: Job, limit: float, t: float) -> dict:
    return {"id": job.id, "status": "failed", "kind": "timeout", "time_s": t,
            "error": f"timed out after {limit:g} s (--job-timeout); stopped"}


class _Worker:
    """One spawned worker process that runs jobs one after another for the sequential runner, so that a job
    past its time limit is stopped by killing the process, whatever it is doing (a native call, a lock held,
    a pool of its own), as Ray stops a task. It keeps its models between jobs. It runs in a process group of
    its own so that the kill reaches any process it started; a Ctrl-C here is passed on to it, and it gets
    STOP_GRACE_S to save its run's state before it is killed."""

    STOP_GRACE_S = 60.0
    START_S = 600.0         # the most a new worker may take to start (import torch and RoomPainter)

    def __init__(self, target=run_job):
        self.target = target            # what runs a job there: run_job, or a module-level stand-in in tests
        self.proc = self.conn = None

    def run(self, job: Job, out: Path, base: Config, device: str, limit: float, planned=None,
            on_wait=None) -> dict:
        """Run `job` in the worker; `on_wait()` is called every STATUS_EVERY_S while it runs."""
        t0 = time.perf_counter()
        try:
            if self.proc is None:
                ctx = multiprocessing.get_context("spawn")      # not fork: this process may hold torch's threads
                self.conn, child = ctx.Pipe()
                self.proc = ctx.Process(target=_worker_loop, args=(child, self.target),
                                        name="roompainter-batch-worker")
                self.proc.start()
                child.close()
                # The limit is the job's: it counts once the worker has started, as it would in this process.
                if not self.conn.poll(self.START_S):
                    self._kill()
                    return {"id": job.id, "status": "failed", "kind": "crash", "time_s": time.perf_counter() - t0,
                            "error": f"the worker process did not start in {self.START_S:g} s"}
                self.conn.recv()
                t0 = time.perf_counter()
            self.conn.send((job, str(out), base, device, planned))
            while True:
                left = max(limit - (time.perf_counter() - t0), 0.0)
                if self.conn.poll(min(left, STATUS_EVERY_S)):
                    return self.conn.recv()
                if left <= STATUS_EVERY_S:
                    break
                if on_wait is not None:
                    on_wait()
        except (EOFError, OSError) as e:      # the worker died (out of memory, a crash)
            self.proc.join(5.0)
            code = self.proc.exitcode
            self._kill()
            return {"id": job.id, "status": "failed", "kind": "crash", "time_s": time.perf_counter() - t0,
                    "error": f"the worker process died (exit code {code}): {type(e).__name__}"}
        except BaseException:
            self.stop()
            raise
        self._kill()
        return _timed_out(job, limit, time.perf_counter() - t0)

    def _signal_group(self, sig) -> None:
        try:
            os.killpg(self.proc.pid, sig)
        except (ProcessLookupError, PermissionError):     # not yet in its own group (just started), or gone
            try:
                os.kill(self.proc.pid, sig)
            except ProcessLookupError:
                pass

    def _kill(self) -> None:
        if self.proc is not None:
            self._signal_group(signal.SIGKILL)
            self.proc.join()
            self.conn.close()
        self.proc = self.conn = None

    def stop(self) -> None:
        """End the worker: between jobs it is told to leave; in a job (an interrupt here) it gets SIGINT and
        STOP_GRACE_S to save its state, then it is killed."""
        if self.proc is None:
            return
        try:
            self.conn.send(None)
        except OSError:
            pass
        try:
            self.proc.join(1.0)
            if self.proc.is_alive():
                self._signal_group(signal.SIGINT)
                self.proc.join(self.STOP_GRACE_S)
        finally:                      # a second Ctrl-C while it saves: stop it now
            self._kill()


def _worker_loop(conn, target) -> None:
    """The worker process: run the jobs it is sent (run_job's arguments, run by `target`) until it is sent
    None."""
    os.setpgrp()
    try:
        # What every job imports (torch, diffusers), imported before the worker says it is ready: a job's limit
        # counts its own work, as it would in the batch's process.
        conn.send("ready")
        while True:
            msg = conn.recv()
            if msg is None:
                return
            job, out, base, device, planned = msg
            conn.send(target(job, out, base, device, planned=planned))
    except (KeyboardInterrupt, EOFError, BrokenPipeError):
        return        # stopped by the batch (its state saved by the run), or the batch is gone


class _Runner:
    """Submits jobs and yields their results as they finish: Ray tasks, or one after another here."""

    def __init__(self, out: Path, base: Config, opts: BatchOptions):
        self.out, self.base, self.opts = out, base, opts
        self.ray = None
        self.pending: dict = {}
        self.started: dict = {}           # Ray ref -> when it was submitted (its time limit counts from there)
        self.queue: list[Job] = []
        self.plans: dict = {}             # job id -> its plan, made once by the batch
        self.worker = _Worker()           # sequential jobs with a time limit run in it
        self.status_lines = False         # log where the running jobs stand every STATUS_EVERY_S
        self._said = time.perf_counter()
        if opts.use_ray:
            try:
                # optional (the batch extra): only where a batch runs on Ray
                import ray
                self.ray = ray
            except ImportError:
                log.warning("Ray is not installed (pip install 'roompainter[batch]'): running the jobs one after "
                            "another in this process")

    def start(self) -> str:
        if self.ray is None:
            return "sequential"
        ray, o = self.ray, self.opts
        kw = {"address": o.address} if o.address else {"num_cpus": o.local_cpus}
        ray.init(include_dashboard=False, log_to_driver=False, ignore_reinit_error=True,
                 logging_level=logging.ERROR, **kw)
        gpus = ray.cluster_resources().get("GPU", 0)
        res = {"num_gpus": o.gpus_per_job, "num_cpus": 1} if gpus > 0 else {"num_cpus": o.cpus_per_job}
        self.task = ray.remote(max_retries=0)(run_job).options(**res)
        where = o.address or "a local Ray instance"
        return f"Ray ({where}: {int(ray.cluster_resources().get('CPU', 0))} CPUs, {int(gpus)} GPUs)"

    def submit(self, job: Job) -> None:
        if self.ray is None:
            self.queue.append(job)
        else:
            ref = self.task.remote(job, str(self.out), self.base, self.opts.device, planned=self.plans.get(job.id))
            self.pending[ref] = job
            self.started[ref] = time.perf_counter()

    @property
    def running(self) -> int:
        return len(self.pending) if self.ray is not None else min(1, len(self.queue))

    def results(self):
        """Yield (job, result) until nothing is pending (new submissions join in)."""
        while self.queue or self.pending:
            if self.ray is None:
                job = self.queue.pop(0)
                limit = job_timeout(job, self.base, self.opts)
                if limit:
                    yield job, self.worker.run(job, self.out, self.base, self.opts.device, limit,
                                               self.plans.get(job.id), lambda job=job: self._status([job]))
                else:
                    yield job, run_job(job, self.out, self.base, self.opts.device, planned=self.plans.get(job.id))
                continue
            ready, _ = self.ray.wait(list(self.pending), num_returns=1, timeout=1.0)
            now = time.perf_counter()
            if now - self._said >= STATUS_EVERY_S:
                self._status(list(self.pending.values()))
            for ref in [r for r in self.pending if r not in ready]:
                limit = job_timeout(self.pending[ref], self.base, self.opts)
                if limit and now - self.started[ref] > limit:
                    self.ray.cancel(ref, force=True)     # kills the worker process, whatever it is doing
                    job = self.pending.pop(ref)
                    yield job, _timed_out(job, limit, now - self.started.pop(ref))
            if not ready:
                continue
            ref = ready[0]
            job = self.pending.pop(ref)
            self.started.pop(ref, None)
            try:
                res = self.ray.get(ref)
            except Exception as e:  # noqa: BLE001 - the worker died (out of memory, a crash): retry it
                res = {"id": job.id, "status": "failed", "kind": "crash", "error": f"{type(e).__name__}: "
                       f"{str(e).splitlines()[0] if str(e) else ''}"}
            yield job, res

    def _status(self, jobs: list[Job]) -> None:
        """One log line per running job: where its run stands, from its folder's progress file (step, ETA)."""
        self._said = time.perf_counter()
        if not self.status_lines:
            return
        for job in jobs:
            root = self.out / job.id
            if is_run_folder(root):
                log.info("job %s: %s", job.id, run_status(root)["message"])

    def stop(self) -> None:
        self.worker.stop()
        if self.ray is not None and self.ray.is_initialized():
            self.ray.shutdown()


def run_batch(jobs: list[Job], out: str | Path, base: Config, opts: BatchOptions | None = None) -> list[dict]:
    """Run every job not yet finished; returns one summary row per job (also written to summary.csv/.md)."""
    opts = opts or BatchOptions()
    out = writable_folder(Path(out).resolve())
    lock = FolderLock(out, "batch folder").acquire()      # one batch per folder (each job locks its own run)
    try:
        return _run_batch(jobs, out, base, opts)
    finally:
        lock.release()


def _run_batch(jobs: list[Job], out: Path, base: Config, opts: BatchOptions) -> list[dict]:
    rows: dict[str, dict] = {}
    plans: dict = {}
    todo = []
    for job in jobs:
        state, info, plans[job.id] = job_state(job, out, base, opts.device)
        if state == "done":
            rows[job.id] = _row(job, "done", info, ran=False)
        elif state == "failed" and not opts.retry_failed:
            rows[job.id] = _row(job, "failed", None, ran=False, error=info.get("error", ""),
                                attempts=info.get("attempts", 0))
        else:
            todo.append(job)
    skipped = len(jobs) - len(todo)
    if skipped:
        log.info("%d of %d jobs already finished or failed on unchanged input: skipped", skipped, len(jobs))
    if not todo:
        _write_summary(out, jobs, rows)
        return [rows[j.id] for j in jobs]

    runner = _Runner(out, base, opts)
    runner.plans = plans
    progress = not opts.quiet and sys.stderr.isatty()
    runner.status_lines = not progress and not opts.quiet
    attempts = {j.id: 0 for j in todo}
    failed = finished = 0
    t0 = time.perf_counter()
    bar = tqdm(total=len(jobs), initial=skipped, desc="batch", unit="job", disable=not progress)
    try:
        how = runner.start()
        if not opts.quiet:
            log.info("running %d jobs on %s; run folders in %s", len(todo), how, out)
        for job in todo:
            attempts[job.id] += 1
            runner.submit(job)
        bar.set_postfix(running=runner.running, failed=failed)
        for job, res in runner.results():
            if res["status"] != "done" and res.get("kind") not in ("timeout", "input") \
                    and attempts[job.id] <= opts.retries:
                log.warning("job %s failed (attempt %d of %d): %s; retrying", job.id, attempts[job.id],
                            opts.retries + 1, res.get("error", ""))
                attempts[job.id] += 1
                runner.submit(job)
                continue
            if res["status"] == "done":
                try:
                    _failure_path(out, job).unlink(missing_ok=True)
                except OSError:       # not a file (damaged by hand): the fresh record below replaces it
                    pass
                rows[job.id] = _row(job, "done", res["metrics"], ran=True, time_s=res.get("time_s"),
                                    attempts=attempts[job.id], res=res)
                log.info("job %s done in %.1f s", job.id, res.get("time_s", 0.0))
            else:
                failed += 1
                rec = {"error": res.get("error", ""), "kind": res.get("kind", "error"),
                       "attempts": attempts[job.id], "traceback": res.get("traceback", "")}
                rec["key"] = _input_key(job, base)
                atomic_write(_failure_path(out, job), json.dumps(rec, indent=2))
                rows[job.id] = _row(job, "failed", None, ran=True, error=rec["error"], attempts=attempts[job.id],
                                    time_s=res.get("time_s"), res=res)
                log.error("job %s failed after %d attempts: %s", job.id, attempts[job.id], rec["error"])
            bar.update(1)
            bar.set_postfix(running=runner.running, failed=failed)
            finished += 1
            if not progress and not opts.quiet:
                # Without a terminal for the bar, one status line per finished job.
                left = len(todo) - finished
                log.info("jobs: %d done, %d running, %d failed, %d waiting; ETA %s",
                         sum(r["status"] == "done" for r in rows.values()), runner.running, failed,
                         max(left - runner.running, 0), eta(time.perf_counter() - t0, finished, left))
            _write_summary(out, jobs, rows)
    finally:
        bar.close()
        runner.stop()
    if not opts.quiet:
        done = sum(r["status"] == "done" for r in rows.values())
        log.info("batch finished in %.1f s: %d done, %d failed; summary in %s", time.perf_counter() - t0, done,
                 len(jobs) - done, out / "summary.md")
    _write_summary(out, jobs, rows)
    return [rows[j.id] for j in jobs]


def _row(job: Job, status: str, metrics: dict | None, ran: bool, error: str = "", attempts: int = 0,
         time_s: float | None = None, res: dict | None = None) -> dict:
    m = metrics or {}
    t = m.get("time_s", {}).get("total") if isinstance(m.get("time_s"), dict) else None
    edit = isinstance(job, EditJob)
    row = {"job": job.id, "scene": f"edit of {job.edit}" if edit else job.scene or "sample",
           "room": "" if edit else job.room or "", "prompt": job.prompt or "",
           "seed": job.seed if job.seed is not None else m.get("seed", ""), "status": status,
           "ran": "yes" if ran else "no", "attempts": attempts,
           "time_s": round(float(time_s if time_s is not None else (t or 0.0)), 2), "error": error}
    for k in SUMMARY_METRICS:
        v = m.get(k, "")
        row[k] = round(v, 6) if isinstance(v, float) else v
    row["run_time_s"] = round(float(t), 2) if t is not None else ""
    row["edited"] = ";".join(m.get("edited", []))
    # Which worker process ran the job and whether it had to load the models for it (once per worker).
    row["worker"] = (res or {}).get("pid", "")
    row["models_loaded"] = {True: "yes", False: "no"}.get((res or {}).get("models_loaded"), "")
    return row


def _write_summary(out: Path, jobs: list[Job], rows: dict[str, dict]) -> None:

    order = [rows[j.id] for j in jobs if j.id in rows]
    if not order:
        return
    cols = list(order[0])
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=cols, lineterminator="\n")
    w.writeheader()
    w.writerows(order)
    atomic_write(out / "summary.csv", buf.getvalue())

    def cell(v):
        return str(v).replace("|", "\\|").replace("\n", " ")

    md = [f"# Batch summary: {sum(r['status'] == 'done' for r in order)} of {len(jobs)} jobs done", "",
          "| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    md += ["| " + " | ".join(cell(r[c]) for c in cols) + " |" for r in order]
    atomic_write(out / "summary.md", "\n".join(md) + "\n")
