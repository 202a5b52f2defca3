"""The run folder: its layout, what in it is finished, its progress, and reading a run back.

Every other module reaches a run's files through here; none spells their names.

    config.json  run.json  metrics.json  log.txt  progress.json  contact.png
    stage1/      textures/*.png, painted.npz, views/view_XX.png, contact.png, done.json
    instances/   <k>_<name>.npz (one per repainted instance, with its contact sheet <k>_<name>.png)
    textures/    *.png, the final texture of every instance; where the PBR step ran, albedo/, roughness/ and
                 metallic/ beside them (one PNG per instance each)
    pbr/         <k>_<name>.npz (one per instance whose PBR maps are done: the step resumes from them)
    reference/   <sha>.png and <sha>.<adapter>.npz (each reference image as the encoder read it; its embeddings)
    textured.glb  textured.obj  textured.mtl  previews/  (an edit's default home: edits/<n>/)

`run.json` is written first and carries the run's fingerprint (what makes two runs the same); every finished
piece (stage 1's done.json, each instance's npz) carries it too, and `metrics.json` is written last with it,
so a run is finished exactly when its metrics.json carries its run.json's fingerprint.
"""
from __future__ import annotations

import fcntl
import hashlib
import json
import os
import re
import shutil
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from .atlas import unwrap_scene
from .config import Config
from .errors import DamagedFileError, InputError, RoomPainterError
from .files import (PARTIAL_SUFFIX, atomic_npz, atomic_write, check_writable, inside, read_json, read_npz, read_png,
                    texture_name, writable_folder)
from .imaging import save_png
from .progress import minutes
from .render.texturing import TextureSet
from .scene import load_scene

CONFIG, RUN, METRICS, LOG, PROGRESS, CONTACT = ("config.json", "run.json", "metrics.json", "log.txt",
                                                "progress.json", "contact.png")
STAGE1 = "stage1"
STAGE1_DONE, STAGE1_PAINTED, STAGE1_TEXTURES, STAGE1_VIEWS = ("stage1/done.json", "stage1/painted.npz",
                                                              "stage1/textures", "stage1/views")
INSTANCES, TEXTURES, PREVIEWS, EDITS = "instances", "textures", "previews", "edits"
GLB, OBJ, MTL, FRONT3D, VERTEX_MAP = "textured.glb", "textured.obj", "textured.mtl", "front3d.json", "vertex_map.npz"
CAMERAS = "previews/cameras.json"
PREVIEW_SHEET, STAGE1_SHEET = f"{PREVIEWS}/{CONTACT}", f"{STAGE1}/{CONTACT}"
PBR = "pbr"
# The run's reference images: reference/<sha>.png (each image as it was read, at most REFERENCE_PX a side, for
# the viewer) and reference/<sha>.<adapter>.npz (its embeddings through one adapter: cond, neg), so a resume or an
# edit never encodes an image again.
REFERENCE = "reference"
REFERENCE_PX = 1024
REFERENCE_KEYS = ("cond", "neg", "adapter")
ALBEDO, ROUGHNESS, METALLIC = "textures/albedo", "textures/roughness", "textures/metallic"
PBR_MAPS = (ALBEDO, ROUGHNESS, METALLIC)
LOCK = ".lock"          # held (flock) by the one process that writes the run; the kernel lets go when it dies
TOOL = "roompainter"    # run.json's "tool": this folder's run.json was written by RoomPainter
# The most often progress.json is rewritten during sampling (seconds): often enough for a panel to move, rarely
# enough that a step of a few milliseconds (the tiny model) is not slowed by the file writes. The variable lets
# a test watch a tiny model's steps, which are over in a blink.
PROGRESS_EVERY_S = float(os.environ.get("ROOMPAINTER_PROGRESS_EVERY_S") or 1.0)

# The files of one instance, (folder, extension) beside its texture name (files.texture_name, `003_double_bed`):
# its final texture, its stage-2 piece and contact sheet, its PBR piece and maps. An edit copies them for the
# instances it keeps, --force removes them, and reading a run back finds them here.
INSTANCE_FILES = ((TEXTURES, ".png"), (INSTANCES, ".npz"), (INSTANCES, ".png"), (PBR, ".npz"),
                  *((m, ".png") for m in PBR_MAPS))
# What a run writes into its folder, relative paths with glob patterns: --force removes these and nothing else.
RUN_OUTPUTS = (CONFIG, RUN, METRICS, LOG, PROGRESS, CONTACT, GLB, OBJ, MTL, FRONT3D, VERTEX_MAP,
               STAGE1_DONE, STAGE1_PAINTED, STAGE1_SHEET, f"{STAGE1_TEXTURES}/*.png", f"{STAGE1_VIEWS}/view*.png",
               f"{PREVIEWS}/preview*.png", PREVIEW_SHEET, CAMERAS, f"{REFERENCE}/*.png", f"{REFERENCE}/*.npz",
               *dict.fromkeys(f"{folder}/*{ext}" for folder, ext in INSTANCE_FILES))
RUN_FOLDERS = ("", STAGE1, STAGE1_TEXTURES, STAGE1_VIEWS, INSTANCES, TEXTURES, PREVIEWS, PBR, REFERENCE, *PBR_MAPS)
# The arrays of an instance's stage-2 file (instances/<k>_<name>.npz).
INSTANCE_KEYS = ("texels", "painted", "time_s", "consistency_rmse", "nfe", "views", "fingerprint")
# The arrays of an instance's PBR file (pbr/<k>_<name>.npz): maps (T * T, 5) uint8 (albedo RGB, roughness,
# metallic, x 255), the seconds it took and the views it came from.
PBR_KEYS = ("maps", "time_s", "views", "fingerprint", "estimator")


def instance_file(k: int, name: str, folder: str = INSTANCES, ext: str = ".npz") -> str:
    """The relative path of one of instance k's files (INSTANCE_FILES): by default its stage-2 piece;
    `instance_file(k, name, TEXTURES, ".png")` is its final texture, as the OBJ's material names it."""
    return f"{folder}/{texture_name(k, name)}{ext}"


# An instance's file name (files.texture_name and an extension): (its index, its slug).
_TEXTURE_NAME = re.compile(r"^(\d{3})_(.+)\.png$")


def view_file(k: int) -> str:
    """Stage 1's final image of global view k."""
    return f"{STAGE1_VIEWS}/view{k:02d}.png"


def preview_file(i: int) -> str:
    """Novel view i of the exports."""
    return f"{PREVIEWS}/preview{i:02d}.png"


def reference_file(sha: str, adapter: str | None = None) -> str:
    """A reference image's copy (adapter None) or its embeddings through adapter `adapter` (its identity)."""
    if adapter is None:
        return f"{REFERENCE}/{sha}.png"
    return f"{REFERENCE}/{sha}.{hashlib.sha256(adapter.encode()).hexdigest()[:12]}.npz"


class RunFiles:
    """A run folder as it is read (never written): its bookkeeping files, each None or [] when missing or
    damaged.

    `contained`: read only files whose real path lies inside the folder (symlinks out of it count as
    missing), as `roompainter serve` does for every file it shows.
    """

    def __init__(self, root: str | Path, contained: bool = False):
        self.root, self.contained = Path(root), contained

    def file(self, rel: str) -> Path | None:
        """root/rel; when contained, only where its real path lies inside the folder."""
        return inside(self.root, rel) if self.contained else self.root / rel

    def _json(self, rel: str, kind: type = dict):
        """rel's JSON when it is a `kind` (dict or list), else None (missing, damaged or of another shape)."""
        path = self.file(rel)
        try:
            d = json.loads(path.read_text()) if path is not None else None
        except (OSError, UnicodeDecodeError, ValueError):
            return None
        return d if isinstance(d, kind) else None

    def meta(self) -> dict | None:
        """run.json."""
        return self._json(RUN)

    def metrics(self) -> dict | None:
        """metrics.json."""
        return self._json(METRICS)

    def progress(self) -> dict | None:
        """progress.json."""
        return self._json(PROGRESS)

    def config(self) -> Config:
        """The config the run was made with (keys a later version removed are passed over)."""
        path = self.file(CONFIG)
        if path is None:
            raise InputError(f"{self.root}: no readable {CONFIG}")
        return Config.load(path, saved=True)

    def cameras(self) -> list:
        """previews/cameras.json (export.camera_dict per preview), or []."""
        return [c for c in self._json(CAMERAS, list) or [] if isinstance(c, dict)]

    def finished(self, kind: str = "run", fingerprint: str | None = None) -> bool:
        """Whether the run finished.

        kind "run": its metrics.json carries its run.json's fingerprint (or `fingerprint`, when given: finished
        with those settings). "full": also its exports and stage 1's texels are there (a run that can be edited
        or viewed; a stage-1-only run is finished but not full).
        """
        meta, metrics = self.meta(), self.metrics()
        if meta is None or metrics is None:
            return False
        want = fingerprint or meta.get("fingerprint")
        if want is None or metrics.get("fingerprint") != want or meta.get("fingerprint") != want:
            return False
        if kind == "full":
            return self.file(GLB) is not None and self.file(STAGE1_PAINTED) is not None \
                and (self.root / TEXTURES).is_dir()
        return True

    def textures(self, folder: str = TEXTURES) -> list[tuple[int, str, str]]:
        """(k, slug, relative path) of the instances' PNGs in `folder` (TEXTURES, STAGE1_TEXTURES or one of
        PBR_MAPS), by instance index."""
        out = []
        for rel in self._listing(folder, "*.png"):
            m = _TEXTURE_NAME.match(Path(rel).name)
            if m:
                out.append((int(m.group(1)), m.group(2), rel))
        return out

    def previews(self) -> list[str]:
        """The relative paths of the novel views the exports rendered, in order."""
        return self._listing(PREVIEWS, "preview*.png")

    def references(self) -> list[dict]:
        """The run's reference images that its folder holds: [{"instance": None (the room's) or a name, "image":
        the file it was read from, "file": its copy's relative path}] in run.json's order."""
        out = []
        for r in (self.meta() or {}).get("references") or []:
            if isinstance(r, dict) and isinstance(r.get("sha256"), str) and self.file(reference_file(r["sha256"])):
                out.append({"instance": r.get("instance"), "image": str(r.get("image", "")),
                            "file": reference_file(r["sha256"])})
        return out

    def finished_instances(self) -> list[str]:
        """The relative paths of the instances' stage-2 files in the run (instances/<k>_<name>.npz)."""
        return self._listing(INSTANCES, "*.npz")

    def _listing(self, folder: str, pattern: str) -> list[str]:
        """The relative paths of the files in `folder` that match `pattern`, sorted (when contained, only those
        that really lie in the run)."""
        d = self.root / folder
        names = sorted(f"{folder}/{p.name}" for p in d.glob(pattern)) if d.is_dir() else []
        return [n for n in names if self.file(n) is not None]

    def result_stamp(self) -> float:
        """A number that changes whenever the run writes a result (a viewer reloads on it)."""
        files = [self.file(rel) for rel in (METRICS, GLB, *self.finished_instances())]
        return max([p.stat().st_mtime for p in files if p is not None and p.exists()] or [0.0])


def is_run_folder(path: str | Path) -> bool:
    """A folder some run of this tool opened (it has a run.json)."""
    return (Path(path) / RUN).is_file()


def run_status(root: Path) -> dict:
    """Where a run stands, from its folder (its progress file, which the stages write, and the finished files):
    {"complete", "stage", "instances_done", "instances", "step", "steps", "eta_s", "elapsed_s", "message",
    "latest", "stamp"}. `step` of `steps`: the sampling step of stage 1 or of the instance being repainted
    (None between them); `eta_s`: seconds left in the stage, from the steps done. `stamp` changes whenever the
    run writes a result (the page reloads on it)."""
    files = RunFiles(root, contained=True)
    complete = files.finished("full")
    prog = files.progress() or {}
    live = prog.get("stage") in ("stage 1", "stage 2", "pbr", "exports") and not complete
    total = prog.get("instances") if isinstance(prog.get("instances"), int) else None
    if live and isinstance(prog.get("instances_done"), int):
        n = prog["instances_done"]
    else:       # no progress, or it says done while the run's files say otherwise: count the finished instances
        n = len(files.finished_instances())
    if complete:
        stage, msg = "done", "finished"
    elif live:
        stage = prog["stage"]
    else:
        stage = "stage 2" if files.file(STAGE1_DONE) is not None else "stage 1"

    def number(key, kind=(int, float)):
        v = prog.get(key)
        return v if live and isinstance(v, kind) and not isinstance(v, bool) else None
    step, steps = number("step", int), number("steps", int)
    eta = number("eta_s") if stage in ("stage 1", "stage 2") else None
    if not complete:
        msg = {"stage 1": "stage 1 (MVIS): painting the whole room",
               "stage 2": f"stage 2 (MVRS): {n}/{total if total else '?'} instances repainted",
               "pbr": "PBR maps: albedo, roughness and metallic of the final views",
               "exports": "writing the exports and previews"}[stage]
        if step is not None and steps:
            msg += f", step {step}/{steps}"
        if eta is not None:
            msg += f", ETA {minutes(eta)}"
    latest = str(prog.get("latest", "")) if live else ""
    return {"complete": bool(complete), "stage": stage, "instances_done": n, "instances": total, "step": step,
            "steps": steps, "eta_s": eta, "elapsed_s": number("elapsed_s"),
            "message": msg + (f" (latest: {latest})" if latest and not complete else ""), "latest": latest,
            "stamp": files.result_stamp()}


def _ours(meta: dict | None) -> bool:
    """Whether a run.json was written by RoomPainter ("tool"; before 0.4: its fingerprint and creation time)."""
    if meta is None:
        return False
    return meta.get("tool") == TOOL or (isinstance(meta.get("fingerprint"), str)
                                        and isinstance(meta.get("created"), (int, float)))


class FolderLock:
    """An exclusive lock on a folder for as long as one process writes it: flock on FOLDER/.lock, which holds
    the owner's pid. A second process is refused in one line; a lock left by a killed process is free again
    (the kernel releases a dead process's flocks), so the next run takes it over."""

    def __init__(self, folder: Path, what: str = "run folder"):
        self.folder, self.what, self.fd = Path(folder), what, None

    def acquire(self) -> "FolderLock":
        path = self.folder / LOCK
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            owner = os.pread(fd, 32, 0).decode(errors="replace").strip() or "?"
            os.close(fd)
            raise RoomPainterError(f"{self.folder}: this {self.what} is in use by another RoomPainter process "
                                   f"(pid {owner}); wait for it to finish, or use another --out") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, str(os.getpid()).encode(), 0)
        self.fd = fd
        return self

    def release(self) -> None:
        if self.fd is not None:
            fcntl.flock(self.fd, fcntl.LOCK_UN)
            os.close(self.fd)
            self.fd = None


def check_finished(src: Path) -> dict:
    """The metrics of `src` when it is a finished full run (one that can be edited); else a one-line
    RoomPainterError that says what is missing."""
    if not src.is_dir():
        raise InputError(f"{src}: no such run folder")
    for f in (CONFIG, RUN, METRICS, GLB, STAGE1_PAINTED, TEXTURES):
        if not (src / f).exists():
            what = "a stage-1-only run (nothing to edit)" if f == GLB and (src / METRICS).exists() \
                else "not a finished RoomPainter run"
            raise InputError(f"{src}: {what} (no {f})")
    files = RunFiles(src)
    if not files.finished():
        raise InputError(f"{src}: not a finished RoomPainter run ({METRICS} is not from its {RUN})")
    return files.metrics()


class RunFolder:
    """One run's folder while the run writes it: settings check, atomic writes, what is already done.

    Every finished piece carries the fingerprint of the settings it was made with, so a resumed run trusts
    only pieces that are whole and made with its own settings, and recomputes the others, saying why in log.txt.

    Args:
        root: the folder.
        fp: the run's fingerprint (plan.fingerprint).
        meta: what run.json records besides the fingerprint (scene, room, future_dir: absolute paths).
        cfg: saved as config.json.
        force: discard a run with other settings found in `root`.
    """

    def __init__(self, root: str | Path, fp: str, meta: dict, cfg: Config, force: bool = False):
        self.root = Path(root)
        self.fp = fp
        self.meta = meta
        self.cfg = cfg
        self.force = force
        self._notes: list[str] = []     # said in log.txt once the folder is open
        self._done = self._total = 0    # progress.json's instance counts
        self._written = float("-inf")   # when progress.json was last written (time.monotonic)
        self._lock = FolderLock(self.root)

    @property
    def complete(self) -> bool:
        """A finished run with these settings."""
        return self.files.finished(fingerprint=self.fp)

    @property
    def files(self) -> RunFiles:
        return RunFiles(self.root)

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

    def check(self) -> None:
        """Refuse, without writing anything, what `open` refuses: a path that cannot be a folder here, a folder
        of other files, one whose run.json another tool wrote, or a run of other settings with finished work
        (unless forced). The plan calls it, so that a bad --out is told before a model loads; `open` calls it
        again once it holds the lock."""
        check_writable(self.root)
        meta = self.root / RUN
        if not meta.exists():
            if self.root.is_dir() and any(p.name != LOCK for p in self.root.iterdir()):
                raise RoomPainterError(f"{self.root}: folder exists, is not empty and holds no RoomPainter run "
                                       f"(no {RUN}); --force only replaces run folders; use another --out")
            return
        old = self.files.meta()
        if old is not None and not _ours(old):
            raise RoomPainterError(f"{self.root}: its {RUN} was not written by RoomPainter; nothing in this "
                                   f"folder is touched (not even with --force); use another --out")
        old_fp = old.get("fingerprint") if old is not None else None
        has_work = (self.root / STAGE1_DONE).exists() or any((self.root / INSTANCES).glob("*.npz"))
        if old_fp is not None and old_fp != self.fp and has_work and not self.force:
            raise RoomPainterError(f"{self.root}: holds a run made with different settings, scene or model "
                                   f"weights; use another "
                                   f"--out, or --force to discard it")

    def open(self) -> None:
        """Take the folder for this run: `check` it, take its lock (one writer at a time) and check it again,
        then write run.json and config.json. The lock is held until `close`."""
        self.check()
        writable_folder(self.root)
        self._lock.acquire()
        try:
            self._open(self.root / RUN)
        except BaseException:
            self.close()
            raise

    def close(self) -> None:
        """Let go of the folder's lock (the run is over, finished or not)."""
        self._lock.release()

    def _open(self, meta: Path) -> None:
        self.check()                  # again: another process may have written the folder since the plan
        if meta.exists():
            old = self.files.meta()
            old_fp = old.get("fingerprint") if old is not None else None
            if old is None:
                self._notes.append(f"{RUN} was unreadable: rewritten; finished pieces are checked one by one")
            if old_fp is not None and old_fp != self.fp:
                self._clear()
                self._notes.append("the folder held a run with other settings: "
                                   + ("discarded (--force)" if self.force else "it had no finished work"))
        for sub in RUN_FOLDERS:   # temporary files of a run killed mid-write
            d = self.root / sub
            for stale in d.glob(f".*{PARTIAL_SUFFIX}") if d.is_dir() else []:
                stale.unlink()
        atomic_write(meta, json.dumps({"tool": TOOL, "fingerprint": self.fp, **self.meta, "created": time.time()},
                                      indent=2))
        self.cfg.save(self.root / CONFIG)
        for note in self._notes:
            self.log(note)

    def path(self, rel: str) -> Path:
        """A file or folder of the run, by its name in this module (runs.GLB, runs.PREVIEWS, ...)."""
        return self.root / rel

    def log(self, msg: str) -> None:
        with open(self.root / LOG, "a") as f:
            f.write(f"{time.strftime('%Y-%m-%d %H:%M:%S')} {msg}\n")

    def progress(self, stage: str, done: int | None = None, total: int | None = None, elapsed: float = 0.0,
                 eta: float | None = None, latest: str = "", step: int | None = None,
                 steps: int | None = None) -> None:
        """Write progress.json: {stage, instances_done, instances, step, steps, elapsed_s, eta_s, latest, updated}.
        `stage`: "stage 1", "stage 2", "pbr", "exports" or "done"; `done` and `total` (instances of stage 2) keep
        their last values where not given; `step` of `steps`: the sampling step of stage 1 or of the instance
        being repainted (None between them)."""
        self._done = self._done if done is None else done
        self._total = self._total if total is None else total
        atomic_write(self.root / PROGRESS, json.dumps({
            "stage": stage, "instances_done": self._done, "instances": self._total, "step": step, "steps": steps,
            "elapsed_s": round(elapsed, 2), "eta_s": None if eta is None else round(eta, 2), "latest": latest,
            "updated": time.time()}))
        self._written = time.monotonic()

    def step_progress(self, stage: str, step: int, steps: int, elapsed: float, eta: float | None = None,
                      latest: str = "") -> bool:
        """progress.json at a sampling step, at most once every PROGRESS_EVERY_S since its last write (of any
        kind). Returns whether it was written."""
        if time.monotonic() - self._written < PROGRESS_EVERY_S:
            return False
        self.progress(stage, elapsed=elapsed, eta=eta, latest=latest, step=step, steps=steps)
        return True

    # -- stage 1 -------------------------------------------------------------------------------------------
    def load_stage1(self) -> dict | None:
        """Stage 1's saved result ({done.json's keys, texels, painted}) when whole and made with these
        settings; None (with the reason in log.txt) when it must be computed."""
        done_path = self.root / STAGE1_DONE
        if not done_path.exists():
            return None
        try:
            done = read_json(done_path)
            if not isinstance(done, dict) or done.get("fingerprint") != self.fp:
                raise DamagedFileError(f"{done_path}: made with other settings or damaged")
            arrays = read_npz(self.root / STAGE1_PAINTED, ("texels", "painted"))
        except DamagedFileError as e:
            self.log(f"stage 1: recomputed: {e}")
            return None
        return {**done, **arrays}

    def save_stage1(self, texels: np.ndarray, painted: np.ndarray, **done) -> None:
        """Stage 1's texels and painted mask, then done.json (`done`'s keys and the fingerprint), which marks it
        finished."""
        atomic_npz(self.root / STAGE1_PAINTED, texels=texels, painted=painted)
        atomic_write(self.root / STAGE1_DONE, json.dumps({**done, "fingerprint": self.fp}))

    def save_views(self, images: np.ndarray) -> None:
        """Stage 1's final images, (N, H, W, 3) in [0, 1], one PNG per global view."""
        for k, img in enumerate(images):
            save_png(self.root / view_file(k), img)

    def save_stage1_sheet(self, sheet: np.ndarray) -> None:
        """Stage 1's contact sheet, in stage1/ and, until the exports replace it, as the run's contact.png (a
        stage-1-only run is complete with it)."""
        save_png(self.root / STAGE1 / CONTACT, sheet)
        save_png(self.root / CONTACT, sheet)

    # -- the pieces: one per repainted instance (stage 2) and per instance's PBR maps -------------------------
    def _piece(self, kind: str, k: int, name: str) -> Path:
        return self.root / instance_file(k, name, PIECES[kind][0])

    def load_piece(self, kind: str, k: int, name: str, texels: int | None = None,
                   estimator: str | None = None) -> dict | None:
        """A finished piece's arrays (kind "instance": INSTANCE_KEYS; "pbr": PBR_KEYS) when whole and made with
        these settings (and, with `texels`, its "maps" of that many texels; with `estimator`, by those weights,
        Resolved.weights), else None with the reason in log.txt."""
        folder, keys, what = PIECES[kind]
        path = self._piece(kind, k, name)
        if not path.exists():
            return None
        try:
            z = read_npz(path, keys)
            if str(z["fingerprint"]) != self.fp or (texels is not None and z["maps"].shape != (texels, 5)):
                raise DamagedFileError(f"{path}: made with other settings")
            if estimator is not None and str(z["estimator"]) != estimator:
                raise DamagedFileError(f"{path}: made by other estimator weights ({z['estimator']})")
        except DamagedFileError as e:
            self.log(f"instance {name}{what}: recomputed: {e}")
            return None
        return z

    def save_piece(self, kind: str, k: int, name: str, **arrays) -> None:
        """A finished piece, with the run's fingerprint."""
        atomic_npz(self._piece(kind, k, name), **arrays, fingerprint=np.array(self.fp))

    def save_instance_sheet(self, k: int, name: str, sheet: np.ndarray) -> None:
        """Instance k's stage-2 contact sheet, beside its piece."""
        save_png(self.root / instance_file(k, name, INSTANCES, ".png"), sheet)

    # -- the final textures ----------------------------------------------------------------------------------
    def save_textures(self, scene, tex, ks=None, folder: str = TEXTURES) -> None:
        """One PNG per instance in `ks` (default all) into `folder` (TEXTURES, STAGE1_TEXTURES or one of
        PBR_MAPS); row 0 = top of the texture = v 1, as glTF expects with v' = 1 - v: RGB for 3 channels, grey
        for 1."""
        for k, inst in enumerate(scene.instances):
            if tex.sizes[k] and (ks is None or k in ks):
                img = tex.view(k).cpu().numpy()
                save_png(self.root / instance_file(k, inst.name, folder, ".png"),
                         img[..., 0] if img.shape[-1] == 1 else img)

    def save_pbr_maps(self, scene, maps, ks=None) -> None:
        """textures/albedo/, roughness/ and metallic/ of the instances in `ks` (default all), from 5-channel maps."""
        for folder, chans in zip(PBR_MAPS, (slice(0, 3), slice(3, 4), slice(4, 5))):
            self.save_textures(scene, TextureSet(maps.sizes, maps.data[:, chans]), ks, folder)

    # -- reference images -----------------------------------------------------------------------------------
    def save_reference(self, sha: str, image: np.ndarray) -> None:
        """A reference image (H, W, 3) uint8, shrunk to at most REFERENCE_PX a side, as reference/<sha>.png."""
        if (self.root / reference_file(sha)).exists():
            return
        h, w = image.shape[:2]
        f = min(1.0, REFERENCE_PX / max(h, w))
        if f < 1.0:
            # optional here: Pillow's filter, only for an image larger than the viewer shows
            from PIL import Image

            image = np.asarray(Image.fromarray(image).resize((max(1, round(w * f)), max(1, round(h * f))),
                                                             Image.Resampling.LANCZOS))
        save_png(self.root / reference_file(sha), image)

    def load_reference_embeds(self, sha: str, adapter: str, also: Path | None = None) -> dict | None:
        """The embeddings of image `sha` through adapter `adapter` saved by this run (or by the run in `also`: an
        edit's source), as numpy arrays {cond, neg}; None where neither has them."""
        for root in (self.root, also):
            f = None if root is None else Path(root) / reference_file(sha, adapter)
            if f is None or not f.is_file():
                continue
            try:
                z = read_npz(f, REFERENCE_KEYS)
            except DamagedFileError:
                continue            # a damaged copy is encoded again
            if str(z["adapter"]) == adapter:
                return {"cond": z["cond"], "neg": z["neg"]}
        return None

    def save_reference_embeds(self, sha: str, adapter: str, cond: np.ndarray, neg: np.ndarray) -> None:
        atomic_npz(self.root / reference_file(sha, adapter), cond=cond, neg=neg, adapter=np.array(adapter))

    def copy_references(self, src: Path) -> None:
        """The source run's reference images and embeddings (an edit's), where this run has none of its own."""
        for p in sorted((Path(src) / REFERENCE).glob("*")):
            if p.is_file() and not p.name.endswith(PARTIAL_SUFFIX) and not (self.root / REFERENCE / p.name).exists():
                _copy(p, self.root / REFERENCE / p.name)

    # -- an edit's copies ------------------------------------------------------------------------------------
    def copy_stage1(self, src: Path) -> dict:
        """Stage 1 of the run in `src`, copied byte for byte (its done marker with this run's fingerprint, and the
        source's contact sheet where this run has none yet). Returns the source's done.json."""
        st_src, done_name = src / STAGE1, Path(STAGE1_DONE).name
        for p in sorted(st_src.rglob("*")):
            if p.is_file() and p.name != done_name and not p.name.endswith(PARTIAL_SUFFIX):
                d = self.root / STAGE1 / p.relative_to(st_src)
                if not d.exists():
                    _copy(p, d)
        done = read_json(src / STAGE1_DONE) if (src / STAGE1_DONE).exists() else {}
        done = done if isinstance(done, dict) else {}
        atomic_write(self.root / STAGE1_DONE, json.dumps({**done, "fingerprint": self.fp,
                                                          "copied_from": str(src.resolve())}))
        if (src / CONTACT).exists() and not (self.root / CONTACT).exists():
            _copy(src / CONTACT, self.root / CONTACT)
        return done

    def copy_instance(self, src: Path, k: int, name: str) -> None:
        """Instance k's files (INSTANCE_FILES) from the run in `src`, byte for byte, where it has them."""
        for folder, ext in INSTANCE_FILES:
            rel = instance_file(k, name, folder, ext)
            if (src / rel).exists():
                _copy(src / rel, self.root / rel)

    def write_record(self, record: "RunRecord") -> dict:
        """metrics.json from `record`, the run's last file: it marks the run finished. Returns the metrics."""
        metrics = record.metrics()
        atomic_write(self.root / METRICS, json.dumps(metrics, indent=2))
        self.progress("done", elapsed=record.total_s, latest="finished")
        return metrics


# What each kind of piece is: its folder, its arrays, and what log.txt calls it after the instance's name.
PIECES = {"instance": (INSTANCES, INSTANCE_KEYS, ""), "pbr": (PBR, PBR_KEYS, ": PBR maps")}


def _copy(src: Path, dst: Path) -> None:
    dst.parent.mkdir(parents=True, exist_ok=True)
    tmp = dst.with_name(f".{dst.name}{PARTIAL_SUFFIX}")
    shutil.copyfile(src, tmp)
    tmp.replace(dst)


@dataclass
class RunRecord:
    """metrics.json of a finished run, derived from what its stages returned (stages.py's Stage1, Stage2, PbrMaps
    and Finish), so that no stage edits a shared dict.

    Attributes:
        header: stages.run_header (what ran, with which model and settings).
        finish: the finish's result (its `metrics`: NFE, coverage, PBR, previews, memory).
        stage1, stage2, pbr: the stages' results, None where the run had none (an edit has no stage 1).
        total_s: the run's seconds so far.
        parts: the run's own keys in place of the stages' (an edit's: the source's stage-1 figures, every
            instance's row, the chain of edits); None: Stage1.metrics and Stage2.metrics.
    """

    header: dict
    finish: object
    stage1: object = None
    stage2: object = None
    pbr: object = None
    total_s: float = 0.0
    parts: list[dict] | None = None

    def metrics(self) -> dict:
        out = dict(self.header)
        for part in self.parts if self.parts is not None else [r.metrics() for r in (self.stage1, self.stage2) if r]:
            out.update(part)
        out.update(self.finish.metrics)
        stages = {"stage1": self.stage1, "stage2": self.stage2, "pbr": self.pbr, "finish": self.finish}
        # Seconds per part and stage of this process's work (a resumed run's earlier instances are not in it).
        out["time_breakdown"] = {k: r.breakdown for k, r in stages.items() if r is not None}
        # The timesteps at which the sampler integrated the views (stage 1, and the first instance this process
        # repainted): they lie inside phase_boundaries, which the sampler was given.
        out["integrated_t"] = {**({"mvis": self.stage1.integrated_t} if self.stage1 else {}),
                               **({"mvrs": self.stage2.integrated_t} if self.stage2 and self.stage2.integrated_t
                                  is not None else {})}
        out["time_s"] = {"total": self.total_s, "stage1": self.stage1.time_s if self.stage1 else 0.0,
                         "stage2": self.stage2.time_s if self.stage2 else 0.0,
                         "instances": self.stage2.instance_times if self.stage2 else {},
                         **({"pbr": self.pbr.time_s} if self.pbr else {})}
        return out


def load_textures(root: Path, scene) -> TextureSet:
    """Read a run's final textures (textures/) back into a TextureSet for `scene` (unwrapped with the run's
    config).

    Raises:
        DamagedFileError: naming the folder or PNG that is missing, truncated or of the wrong size.
    """
    folder = Path(root) / TEXTURES
    if not folder.is_dir():
        raise DamagedFileError(f"{folder}: missing (the run's final textures)")
    sizes = [int(i.texture_size or 0) for i in scene.instances]
    tex = TextureSet.zeros(sizes, 3)
    for k, inst in enumerate(scene.instances):
        if not sizes[k]:
            continue
        p = Path(root) / instance_file(k, inst.name, TEXTURES, ".png")
        img = read_png(p)
        if img.shape[:2] != (sizes[k], sizes[k]):
            raise DamagedFileError(f"{p}: {img.shape[1]}x{img.shape[0]} texels, but the run's atlas is "
                                   f"{sizes[k]}x{sizes[k]}")
        tex.view(k)[:] = torch.from_numpy(img.astype(np.float32) / 255.0)
    return tex


# -- reading a run back ------------------------------------------------------------------------------------
@dataclass
class Run:
    root: Path
    cfg: Config
    metrics: dict
    meta: dict
    scene: object            # unwrapped Scene
    textures: object         # final TextureSet (from textures/*.png)
    painted: torch.Tensor    # (sum T^2,) bool final painted texels
    painted1: torch.Tensor   # stage 1's
    textures1: object        # stage 1's TextureSet (seam-padded, float)
    pbr: object = None       # the PBR maps (5 channels) where the run made them, else None
    pbr_instances: frozenset = frozenset()   # the instances whose maps it holds


def load_run(root: str | Path, device: str = "cpu", scene=None) -> Run:
    """Read a finished run folder back: its config, scene (unwrapped as in the run), final textures and painted
    masks. `scene`: the run's scene, already loaded (not unwrapped). One-line RoomPainterError for a folder
    that is no finished run; DamagedFileError for a damaged one."""
    root = Path(root)
    for f in (CONFIG, RUN, METRICS):
        if not (root / f).exists():
            raise RoomPainterError(f"{root}: not a finished RoomPainter run (no {f})")
    cfg = RunFiles(root).config()
    meta, metrics = read_json(root / RUN), read_json(root / METRICS)
    for name, d in ((RUN, meta), (METRICS, metrics)):
        if not isinstance(d, dict):
            raise DamagedFileError(f"{root / name}: damaged (not a JSON object)")
    if scene is None:
        scene = load_scene(meta.get("scene"), cfg.scene, room=meta.get("room"), future_dir=meta.get("future_dir"))
    scene = unwrap_scene(scene, cfg.atlas)
    tex = load_textures(root, scene)
    z = read_npz(root / STAGE1_PAINTED, ("painted", "texels"))
    if len(z["painted"]) != tex.data.shape[0] or z["texels"].shape != tuple(tex.data.shape):
        raise DamagedFileError(f"{root / STAGE1_PAINTED}: its texels do not match the run's atlases")
    painted1 = torch.from_numpy(z["painted"])
    tex1 = TextureSet(tex.sizes, torch.from_numpy(z["texels"]))
    painted = painted1.clone()
    offs = tex.offsets
    for k, inst in enumerate(scene.instances):
        p = root / instance_file(k, inst.name)
        if p.exists():
            part = read_npz(p, ("painted",))["painted"]
            if len(part) != offs[k + 1] - offs[k]:
                raise DamagedFileError(f"{p}: its texels do not match the run's atlas")
            painted[offs[k]:offs[k + 1]] = torch.from_numpy(part)
    dev = torch.device(device)
    pbr, have = read_pbr(root, scene, tex.sizes)
    return Run(root, cfg, metrics, meta, scene, tex.to(dev), painted.to(dev), painted1.to(dev), tex1.to(dev),
               None if pbr is None else pbr.to(dev), frozenset(have))


def read_pbr(root: str | Path, scene, sizes: list[int]):
    """A finished run's PBR maps (pbr/*.npz) as one 5-channel TextureSet (zeros where an instance has none) and
    the set of instances it has them for; (None, set()) where it has none."""
    maps = TextureSet.zeros(sizes, 5)
    offs, have = maps.offsets, set()
    for k, inst in enumerate(scene.instances):
        p = Path(root) / instance_file(k, inst.name, PBR)
        if sizes[k] and p.exists():
            z = read_npz(p, ("maps",))["maps"]
            if z.shape != (offs[k + 1] - offs[k], 5):
                raise DamagedFileError(f"{p}: its maps do not match the run's atlas")
            maps.data[offs[k]:offs[k + 1]] = torch.from_numpy(z).float() / 255
            have.add(k)
    return (maps, have) if have else (None, have)
