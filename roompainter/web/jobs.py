"""The job server's queue: each job a folder under the work folder, run in order, one at a time, in a child
process (`roompainter paint` into the job's run folder; with a Ray address, `roompainter batch` of one row); with
several GPUs, one worker per GPU.

    jobs = Jobs(JobSettings(workdir=Path("runs/jobs")))
    jobs.start()                               # lists the old jobs, requeues the unfinished ones, starts the worker
    jid = jobs.create(upload, {"prompt": "A Japanese style kitchen", "model": "tiny"})
    jobs.status(jid)                           # {"id", "state", "stage", "step", "steps", "eta_s", "error", ...}
    jobs.cancel(jid)                           # the run folder stays resumable (jobs.resume)

Layout of the work folder:

    jobs/<id>/job.json   id, state, created, options, scene and run (relative), error, the child's exit code
    jobs/<id>/scene/     the uploaded scene (scene.glb, scene.gltf, or the zip's files)
    jobs/<id>/run/       the run folder (runs.py); with Ray, batch/run/ inside a batch folder
    jobs/<id>/output.txt the child process's output
    .uploads/            uploads while they stream in

A crash or cancel of the child never takes the server down. A server killed with its children (SIGKILL to its
process group) leaves the job "running" in job.json: the next server requeues it, and the run resumes from its
folder (runs.py), so it ends with exactly the textures of a run that was never interrupted. The child dies with
the server, even though it runs in a process group of its own (cli/child.py asks the kernel for that).
"""
from __future__ import annotations

import json
import logging
import os
import secrets
import shutil
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import torch

from ..errors import RoomPainterError
from ..files import atomic_write, read_json
from ..paint_options import check_options, options_argv, options_config, options_row
from ..plan import RunOptions, plan
from ..runs import GLB, RunFiles, is_run_folder, run_status
from .uploads import UploadRefused, place

log = logging.getLogger("roompainter")

STATES = ("queued", "running", "done", "failed", "cancelled")
FINAL_STATES = ("done", "failed", "cancelled")
JOBS, UPLOADS, JOB_FILE, LOG_FILE = "jobs", ".uploads", "job.json", "output.txt"


@dataclass
class JobSettings:
    """How the server runs its jobs.

    Attributes:
        workdir: the work folder (jobs/, .uploads/).
        max_upload_mb: the most an upload may be (counted as it streams in).
        max_unpacked_mb: the most an uploaded archive may unpack to (`serve --jobs`: 4 x max_upload_mb).
        max_queue: the most jobs queued or running at once (a new one past it is refused, HTTP 429).
        address: a Ray cluster to send each job to (as `roompainter batch --address`); None: a child process here.
        device: the torch device of the jobs (`paint --device`).
        devices: one worker per device, each running one job at a time (default: one per CUDA GPU where `device`
            is "auto" and there are several, else one).
        stop_grace_s: seconds a cancelled or stopped child has to save its state before it is killed.
    """

    workdir: Path
    max_upload_mb: float = 512.0
    max_unpacked_mb: float = 2048.0
    max_queue: int = 16
    address: str | None = None
    device: str = "auto"
    devices: list[str] | None = None
    stop_grace_s: float = 10.0


class JobNotFound(RoomPainterError):
    pass


class Jobs:
    """The jobs of one work folder and the worker thread that runs them (see the module docstring)."""

    def __init__(self, settings: JobSettings):
        self.settings = settings
        self.root = Path(settings.workdir).resolve()
        self._lock = threading.Lock()          # guards the job records and the running child
        self._wake = threading.Event()
        self._stopping = threading.Event()
        self._threads: list[threading.Thread] = []
        self._procs: dict[str, subprocess.Popen] = {}      # job id -> its running child
        self._cancel: set[str] = set()

    # -- the folder ------------------------------------------------------------------------------------------
    @property
    def spool(self) -> Path:
        """Where uploads stream in."""
        return self.root / UPLOADS

    def folder(self, jid: str) -> Path:
        if not isinstance(jid, str) or not jid or not all(c.isalnum() or c == "-" for c in jid):
            raise JobNotFound(f"no job '{jid}'")
        d = self.root / JOBS / jid
        if not (d / JOB_FILE).is_file():
            raise JobNotFound(f"no job '{jid}'")
        return d

    def record(self, jid: str) -> dict:
        rec = read_json(self.folder(jid) / JOB_FILE)
        if not isinstance(rec, dict):
            raise JobNotFound(f"job '{jid}': its {JOB_FILE} is damaged")
        return rec

    def _write(self, rec: dict) -> None:
        atomic_write(self.root / JOBS / rec["id"] / JOB_FILE, json.dumps(rec, indent=2))

    def _update(self, jid: str, **changes) -> dict:
        rec = self.record(jid)
        rec.update(changes)
        self._write(rec)
        return rec

    def ids(self) -> list[str]:
        """Every job, oldest first."""
        d = self.root / JOBS
        recs = []
        for p in d.iterdir() if d.is_dir() else []:
            try:
                recs.append(self.record(p.name))
            except (JobNotFound, RoomPainterError):
                continue
        return [r["id"] for r in sorted(recs, key=lambda r: (r.get("created", 0), r["id"]))]

    def run_folder(self, jid: str) -> Path:
        return self.folder(jid) / self.record(jid)["run"]

    # -- new jobs --------------------------------------------------------------------------------------------
    def create(self, upload: Path, options: dict) -> str:
        """A new queued job from an upload (a spooled file, moved or unpacked into the job's folder) and its
        options, checked as `roompainter paint` checks them (the scene is read and the run planned). Raises
        UploadRefused (400, 413, 429) with a one-line message; a refused job leaves nothing behind."""
        s = self.settings
        with self._lock:
            live = sum(self.record(j).get("state") in ("queued", "running") for j in self.ids())
        if live >= s.max_queue:
            upload.unlink(missing_ok=True)
            raise UploadRefused(429, f"the queue is full ({live} jobs queued or running; --max-queue {s.max_queue})")
        jid = f"{time.strftime('%Y%m%d-%H%M%S')}-{secrets.token_hex(3)}"
        d = self.root / JOBS / jid
        d.mkdir(parents=True)
        try:
            try:
                opts = check_options(options)
            except RoomPainterError as e:
                raise UploadRefused(400, str(e)) from None
            scene = place(upload, d / "scene", int(s.max_unpacked_mb * 2**20))
            run = "batch/run" if s.address else "run"
            try:
                plan(options_config(opts), RunOptions(scene=str(scene), out=str(d / run), quiet=True,
                                                      device=s.device))
            except RoomPainterError as e:
                msg = str(e).replace(str(d) + "/", "")
                if scene.suffix == ".gltf" and "cannot be read" in msg:     # its data was beside it, not sent
                    msg += " (upload a GLB, a glTF with its data embedded, or a zip of the glTF and its files)"
                raise UploadRefused(400, msg) from None
            rec = {"id": jid, "state": "queued", "created": time.time(), "options": opts,
                   "scene": str(scene.relative_to(d)), "run": run, "error": "", "exit_code": None,
                   "attempts": 0}
            self._write(rec)
        except BaseException:
            upload.unlink(missing_ok=True)
            shutil.rmtree(d, ignore_errors=True)
            raise
        log.info("job %s queued", jid)
        self._wake.set()
        return jid

    # -- where a job stands ------------------------------------------------------------------------------------
    def status(self, jid: str) -> dict:
        """{"id", "state", "stage", "instances_done", "instances", "step", "steps", "eta_s", "error", ...}: the
        job's record and its run folder's progress (web.server.run_status)."""
        rec = self.record(jid)
        run = self.folder(jid) / rec["run"]
        st = run_status(run) if run.is_dir() else {}
        state = rec.get("state", "queued")
        live = state == "running"
        return {"id": jid, "state": state,
                "stage": "done" if state == "done" else st.get("stage") if live else None,
                "instances_done": st.get("instances_done", 0), "instances": st.get("instances"),
                "step": st.get("step") if live else None, "steps": st.get("steps") if live else None,
                "eta_s": st.get("eta_s") if live else None, "elapsed_s": st.get("elapsed_s") if live else None,
                "message": st.get("message", "") if live else state, "error": rec.get("error", ""),
                "created": rec.get("created"), "prompt": rec.get("options", {}).get("prompt", ""),
                "status_url": f"/api/jobs/{jid}",
                "result_url": f"/api/jobs/{jid}/result.glb" if state == "done" else None,
                "view_url": f"/run/{jid}/" if run.is_dir() else None}

    def runs(self) -> dict[str, Path]:
        """The jobs whose run folder exists, by id (the viewer's pages, /run/<id>/)."""
        out = {}
        for jid in self.ids():
            try:
                p = self.run_folder(jid)
            except RoomPainterError:
                continue
            if is_run_folder(p):
                out[jid] = p
        return out

    def result(self, jid: str) -> Path | None:
        """The job's painted scene (runs.GLB) when it is done."""
        if self.record(jid).get("state") != "done":
            return None
        p = self.run_folder(jid) / GLB
        return p if p.is_file() else None

    # -- cancel and resume -----------------------------------------------------------------------------------
    def cancel(self, jid: str) -> dict:
        """Cancel a queued or running job (a running child gets SIGINT, then SIGKILL after stop_grace_s); its run
        folder stays, resumable with `resume`. A finished job is left as it is."""
        with self._lock:
            rec = self.record(jid)
            if rec.get("state") in ("queued", "running"):
                self._cancel.add(jid)
                if rec["state"] == "queued":
                    self._update(jid, state="cancelled", error="")
                proc = self._procs.get(jid)
        if proc is not None:
            self._stop_child(proc)
        return self.status(jid)

    def resume(self, jid: str) -> dict:
        """Queue a cancelled or failed job again: its run resumes from its folder."""
        with self._lock:
            if self.record(jid).get("state") in ("cancelled", "failed"):
                self._cancel.discard(jid)
                self._update(jid, state="queued", error="")
        self._wake.set()
        return self.status(jid)

    # -- the worker ------------------------------------------------------------------------------------------
    def start(self) -> None:
        """List the old jobs, requeue the unfinished ones (a server that was killed left them running), and start
        the worker."""
        (self.root / JOBS).mkdir(parents=True, exist_ok=True)
        for p in self.spool.glob("*") if self.spool.is_dir() else []:     # uploads cut off by a kill
            p.unlink(missing_ok=True)
        for jid in self.ids():
            if self.record(jid).get("state") == "running":
                self._update(jid, state="queued")
                log.info("job %s: resumed (the server stopped while it ran)", jid)
        for device in self.devices():
            t = threading.Thread(target=self._loop, args=(device,), name=f"roompainter-jobs-{device}", daemon=True)
            t.start()
            self._threads.append(t)

    def devices(self) -> list[str]:
        """One worker per device: `settings.devices`; else, with device "auto" on a machine of several CUDA GPUs,
        one per GPU; else one on `settings.device`."""
        if self.settings.devices:
            return list(self.settings.devices)
        if self.settings.device == "auto" and not self.settings.address and torch.cuda.device_count() > 1:
            return [f"cuda:{i}" for i in range(torch.cuda.device_count())]
        return [self.settings.device]

    def stop(self) -> None:
        """Stop the workers; a running job's child is stopped (its run saves what it finished) and the job stays
        "running" in its record, so the next server resumes it."""
        self._stopping.set()
        self._wake.set()
        with self._lock:
            procs = list(self._procs.values())
        for proc in procs:
            self._stop_child(proc)
        for t in self._threads:
            t.join(self.settings.stop_grace_s + 5)

    def _claim(self) -> str | None:
        """The oldest queued job, marked running (under the lock, so two workers never take the same one)."""
        with self._lock:
            for jid in self.ids():
                rec = self.record(jid)
                if rec.get("state") == "queued" and jid not in self._cancel:
                    self._update(jid, state="running", error="", exit_code=None,
                                 attempts=rec.get("attempts", 0) + 1, started=time.time())
                    return jid
        return None

    def _loop(self, device: str) -> None:
        while not self._stopping.is_set():
            jid = self._claim()
            if jid is None:
                self._wake.wait(1.0)
                self._wake.clear()
                continue
            try:
                self._run(jid, device)
            except Exception as e:  # noqa: BLE001 - one job's trouble (a damaged record) must not stop the queue
                log.error("job %s: %s", jid, e)
                try:
                    self._update(jid, state="failed", error=f"{type(e).__name__}: {e}")
                except RoomPainterError:
                    pass

    def command(self, jid: str, device: str | None = None) -> list[str]:
        """The child process's command line for the job, on `device` (default settings.device)."""
        device = device or self.settings.device
        rec, d = self.record(jid), self.folder(jid)
        child = [sys.executable, "-m", "roompainter.cli.child"]
        if self.settings.address:
            manifest = d / "batch.jsonl"
            atomic_write(manifest, json.dumps({"id": "run", "scene": str(d / rec["scene"]),
                                               **options_row(rec["options"])}) + "\n")
            return child + ["batch", str(manifest), "--out", str(d / "batch"), "--address", self.settings.address,
                            "--device", device]
        return child + ["paint", str(d / rec["scene"]), "--out", str(d / rec["run"]), "--device", device,
                        *options_argv(rec["options"])]

    def _run(self, jid: str, device: str) -> None:
        """Run a claimed job in its child process on `device` and record how it ended."""
        d = self.folder(jid)
        with self._lock:
            if jid in self._cancel:           # cancelled between its claim and here
                self._cancel.discard(jid)
                self._update(jid, state="cancelled", error="")
                return
            rec = self.record(jid)
            cmd = self.command(jid, device)
            logf = open(d / LOG_FILE, "ab")
            start = logf.tell()
            env = {**os.environ, "PYTHONUNBUFFERED": "1", "ROOMPAINTER_SERVER_PID": str(os.getpid())}
            # A process group of its own: a Ctrl-C at the server's terminal reaches the server alone, which then
            # stops the child itself and leaves the job to resume (`stop`); a cancel signals the whole group.
            proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=logf, stderr=subprocess.STDOUT, cwd=d,
                                    env=env, process_group=0)
            self._procs[jid] = proc
        log.info("job %s: running on %s (attempt %d)", jid, device, rec["attempts"])
        rc = proc.wait()
        logf.close()
        with self._lock:
            self._procs.pop(jid, None)
            if self._stopping.is_set() and jid not in self._cancel:
                return                    # the server is stopping: the next one resumes the job
            if jid in self._cancel:
                self._cancel.discard(jid)
                self._update(jid, state="cancelled", exit_code=rc, error="")
                log.info("job %s: cancelled", jid)
                return
            finished = RunFiles(d / rec["run"]).finished("full")
            if rc == 0 and finished:
                self._update(jid, state="done", exit_code=rc, finished=time.time())
                log.info("job %s: done", jid)
                return
            error = _error_line(d / LOG_FILE, start, rc)
            self._update(jid, state="failed", exit_code=rc, error=error)
            log.info("job %s: failed: %s", jid, error)

    def _stop_child(self, proc: subprocess.Popen) -> None:
        """SIGINT to the child's process group (a run saves what it has finished and stops), then SIGKILL after
        stop_grace_s."""
        def signal_group(sig) -> None:
            try:
                os.killpg(proc.pid, sig)
            except (ProcessLookupError, PermissionError):
                pass
        signal_group(signal.SIGINT)
        try:
            proc.wait(self.settings.stop_grace_s)
        except subprocess.TimeoutExpired:
            signal_group(signal.SIGKILL)


def _error_line(logfile: Path, start: int, rc: int) -> str:
    """The one-line error of a failed child: its last "error: ..." (paint) or "failed: ..." (batch) line since
    `start`, else what its exit code says."""
    try:
        with open(logfile, "rb") as f:
            f.seek(start)
            lines = f.read().decode("utf-8", "replace").splitlines()
    except OSError:
        lines = []
    for line in reversed(lines):
        if line.startswith("error: "):
            return line[len("error: "):].strip()
        if line.startswith("failed: "):
            return line[len("failed: "):].strip()
    if rc < 0:
        return f"the paint process was killed by signal {-rc} ({signal.Signals(-rc).name})"
    return f"the paint process exited with code {rc}; see the job's {LOG_FILE}"
