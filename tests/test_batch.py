"""`roompainter batch`: manifests, the shorthand, and a real local Ray instance running three small jobs."""
from __future__ import annotations

import csv
import json
import subprocess
import sys

import pytest

from conftest import fixture

SMALL = ["--model", "tiny", "--quiet", "--set", "render.res=64", "--set", "sampler.steps=4",
         "--set", "atlas.max_size=128", "--set", "atlas.texels_per_metre=32", "--set", "render.preview_res=64",
         "--set", "rigs.room.views=4", "--set", "rigs.furniture.views=3", "--set", "rigs.furniture.top_views=1"]


def batch(*args, check=None):
    r = subprocess.run([sys.executable, "-m", "roompainter.cli.main", "batch", *args], capture_output=True,
                       text=True, timeout=1200)
    if check is not None:
        assert r.returncode == check, r.stderr[-3000:]
    return r


def summary(out):
    with open(out / "summary.csv") as f:
        return {r["job"]: r for r in csv.DictReader(f)}


def test_manifest_and_shorthand_rows(tmp_path):
    from roompainter.batch import read_manifest, shorthand_jobs
    from roompainter.errors import RoomPainterError

    m = tmp_path / "m.jsonl"
    m.write_text('{"scene": "sample", "prompt": "A Chinese style bedroom", "seed": 4, "sampler.steps": 7}\n'
                 '# a comment\n'
                 '{"scene": "rooms/a.glb", "room": "Bedroom-1", "prompt": "p", "sampler": {"guidance_start": 8}}\n')
    a, b = read_manifest(m)
    assert a.scene is None and a.seed == 4 and a.overrides == ["sampler.steps=7"] and a.id == "001_sample"
    assert b.scene == str(tmp_path / "rooms" / "a.glb") and b.room == "Bedroom-1"
    assert b.overrides == ["sampler.guidance_start=8"]
    # A list value reads back as the same list (config.override_text), strings and all.
    from roompainter.config import Config

    m.write_text('{"scene": "sample", "scene.room_frame_names": ["^shell", "Wall"], "render.res": 64}\n')
    (j,) = read_manifest(m)
    cfg = Config().override(j.overrides)
    assert cfg.scene.room_frame_names == ["^shell", "Wall"] and cfg.render.res == 64
    c = tmp_path / "m.csv"
    c.write_text("scene,prompt,seed,overrides\nsample,A room,2,sampler.steps=3;render.res=64\n")
    (j,) = read_manifest(c)
    assert j.seed == 2 and j.overrides == ["sampler.steps=3", "render.res=64"]
    (tmp_path / "scenes").mkdir()
    for n in ("x.glb", "y.obj", "notes.txt"):
        (tmp_path / "scenes" / n).write_text("")
    jobs = shorthand_jobs(str(tmp_path / "scenes"), "a {style} living room", ["Chinese", "Japanese", "industrial"])
    assert [j.id for j in jobs] == ["x-Chinese", "x-Japanese", "x-industrial", "y-Chinese", "y-Japanese",
                                    "y-industrial"]
    assert jobs[2].prompt == "a industrial living room"
    for text, what in [('{"prompt": "p"}\n', "no 'scene'"), ('{"scene": "s", "colour": 1}\n', "unknown column"),
                       ("not json\n", "line 1 is not JSON"), ('{"scene": "s", "seed": "x"}\n', "not an integer"),
                       ('{"scene": "a", "id": "j"}\n{"scene": "b", "id": "j"}\n', "repeats")]:
        m.write_text(text)
        with pytest.raises(RoomPainterError, match=what):
            read_manifest(m)


def test_sequential_without_ray_reports_a_bad_manifest_in_one_line(tmp_path):
    r = batch(str(tmp_path / "none.jsonl"), "--out", str(tmp_path / "o"), check=2)
    assert r.stderr.strip().count("\n") == 0 and "cannot read manifest" in r.stderr and "Traceback" not in r.stderr


def test_sequential_batch_reports_a_failed_job_and_keeps_going(tmp_path):
    """--no-ray runs the jobs here, one after another; a broken job fails cleanly and is recorded."""
    m = tmp_path / "jobs.csv"
    m.write_text("id,scene,prompt\nbad1,missing1.glb,A room\nbad2,missing2.glb,A room\n")
    out = tmp_path / "o"
    r = batch(str(m), "--out", str(out), "--no-ray", "--retries", "0", "--model", "tiny", check=1)
    assert "Traceback" not in r.stderr and r.stderr.count("failed: bad") == 2
    assert "jobs: 0 done, " in r.stderr and "1 failed, " in r.stderr and "ETA" in r.stderr   # status lines
    rows = summary(out)
    assert [rows[j]["status"] for j in ("bad1", "bad2")] == ["failed", "failed"]
    assert rows["bad2"]["attempts"] == "1" and "missing2.glb: no such file" in rows["bad2"]["error"]
    # Fixing the input (the scene appears) makes the next run try the job again.
    (tmp_path / "missing1.glb").write_bytes(b"not a glb")
    batch(str(m), "--out", str(out), "--no-ray", "--retries", "0", "--model", "tiny", check=1)
    rows = summary(out)
    assert rows["bad1"]["ran"] == "yes" and rows["bad2"]["ran"] == "no"


def test_ray_batch_three_jobs_one_broken_then_rerun_does_nothing(tmp_path):
    pytest.importorskip("ray")
    from roompainter.scene.compose import save_glb
    from conftest import furnished_fixture_room

    fixture("simple_room.glb")
    room = tmp_path / "fixture_room.glb"
    save_glb(furnished_fixture_room(), room)
    manifest = tmp_path / "jobs.jsonl"
    manifest.write_text("\n".join(json.dumps(r) for r in [
        {"scene": "sample", "prompt": "A Chinese style bedroom", "seed": 1},
        {"scene": room.name, "prompt": "A Japanese style kitchen", "id": "kitchen"},
        {"scene": "missing/broken.glb", "prompt": "A broken room", "id": "broken"}]) + "\n")
    out = tmp_path / "batch"
    r = batch(str(manifest), "--out", str(out), "--local-cpus", "2", "--retries", "1", *SMALL, check=1)
    assert "Traceback" not in r.stderr
    rows = summary(out)
    assert rows["001_sample"]["status"] == "done" and rows["kitchen"]["status"] == "done"
    assert rows["broken"]["status"] == "failed" and "broken.glb: no such file" in rows["broken"]["error"]
    assert rows["broken"]["attempts"] == "1"            # bad input: not retried (see test_retries_...)
    for j in ("001_sample", "kitchen"):
        m = json.loads((out / j / "metrics.json").read_text())
        assert m["model"] == "tiny" and float(rows[j]["coverage_final"]) == pytest.approx(m["coverage_final"], abs=1e-5)
        assert (out / j / "textured.glb").exists()
    # Models are loaded once per worker process, not once per job.
    ran = [r for r in rows.values() if r["worker"]]
    assert sum(r["models_loaded"] == "yes" for r in ran) == len({r["worker"] for r in ran})
    md = (out / "summary.md").read_text()
    assert "2 of 3 jobs done" in md and "| kitchen |" in md

    before = {p: p.stat().st_mtime_ns for p in out.rglob("*") if p.is_file() and p.parent != out}
    loud = [a for a in SMALL if a != "--quiet"]
    r2 = batch(str(manifest), "--out", str(out), "--local-cpus", "2", "--retries", "1", *loud, check=1)
    rows2 = summary(out)
    assert all(r["ran"] == "no" for r in rows2.values()), rows2
    assert [rows2[j]["status"] for j in ("001_sample", "kitchen", "broken")] == ["done", "done", "failed"]
    assert "3 of 3 jobs already finished or failed on unchanged input" in r2.stderr
    assert "running" not in r2.stderr                               # nothing to run: no Ray started
    after = {p: p.stat().st_mtime_ns for p in out.rglob("*") if p.is_file() and p.parent != out}
    assert after == before                                          # no run folder was touched


def test_retries_errors_but_not_bad_input(tmp_path, monkeypatch):
    """A job that failed with an error is retried; one that failed on bad input is not (it cannot help)."""
    import roompainter.batch as b
    from roompainter.config import Config

    calls = {}

    def fake_run_job(job, out, base, device="auto", planned=None):
        calls[job.id] = calls.get(job.id, 0) + 1
        if job.id == "flaky" and calls[job.id] == 1:
            return {"id": job.id, "status": "failed", "kind": "error", "error": "worker hiccup"}
        if job.id == "bad":
            return {"id": job.id, "status": "failed", "kind": "input", "error": "x.glb: no such file"}
        return {"id": job.id, "status": "done", "metrics": {"model": "tiny"}}

    monkeypatch.setattr(b, "run_job", fake_run_job)
    jobs = [b.PaintJob(id="flaky", scene=None), b.PaintJob(id="bad", scene=None)]
    rows = {r["job"]: r for r in b.run_batch(jobs, tmp_path / "o", Config(), b.BatchOptions(use_ray=False,
                                                                                             retries=2, quiet=True))}
    assert calls == {"flaky": 2, "bad": 1}
    assert rows["flaky"]["status"] == "done" and rows["flaky"]["attempts"] == 2
    assert rows["bad"]["status"] == "failed" and rows["bad"]["attempts"] == 1


# Stand-ins for run_job in the sequential runner's worker process (module level: the spawned worker imports
# them by name).
def _stuck_job(job, out, base, device="auto", planned=None):
    """A job nothing in the process can interrupt: every signal blocked, a process of its own started, and a
    wait that never ends. Only a kill of its process group stops it."""
    import os
    import signal
    import time
    from pathlib import Path

    if job.id != "stuck":
        return {"id": job.id, "status": "done", "metrics": {"model": "tiny"}, "pid": os.getpid()}
    signal.pthread_sigmask(signal.SIG_BLOCK, set(signal.Signals) - {signal.SIGKILL, signal.SIGSTOP})
    child = subprocess.Popen(["sleep", "600"])
    (Path(out) / "pids").write_text(f"{os.getpid()} {child.pid}")
    while True:
        time.sleep(0.1)


def _dying_job(job, out, base, device="auto", planned=None):
    import os

    if job.id == "dies":
        os._exit(3)
    return {"id": job.id, "status": "done", "metrics": {"model": "tiny"}, "pid": os.getpid()}


def _alive(pid: int) -> bool:
    import os

    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    try:                                      # a zombie (killed, not yet reaped by its parent) counts as gone
        return open(f"/proc/{pid}/stat").read().split(")")[-1].split()[0] != "Z"
    except OSError:
        return False


def test_a_job_past_its_limit_is_killed_with_what_it_started(tmp_path):
    """The sequential runner stops a job at its limit whatever it does (here: all signals blocked and a process
    of its own), and the next job runs in a fresh worker."""
    import roompainter.batch as b
    from roompainter.config import Config

    w = b._Worker(target=_stuck_job)
    try:
        warm = w.run(b.PaintJob(id="warm", scene=None), tmp_path, Config(), "cpu", limit=120.0)   # started
        res = w.run(b.PaintJob(id="stuck", scene=None), tmp_path, Config(), "cpu", limit=5.0)
        assert res["status"] == "failed" and res["kind"] == "timeout", res
        assert "timed out after 5 s" in res["error"]
        worker, child = map(int, (tmp_path / "pids").read_text().split())
        assert worker == warm["pid"] and not _alive(worker) and not _alive(child)
        nxt = w.run(b.PaintJob(id="next", scene=None), tmp_path, Config(), "cpu", limit=60.0)
        assert nxt["status"] == "done" and nxt["pid"] != worker
    finally:
        w.stop()


def test_a_worker_that_dies_fails_its_job_and_the_next_gets_a_new_one(tmp_path):
    import roompainter.batch as b
    from roompainter.config import Config

    w = b._Worker(target=_dying_job)
    try:
        first = w.run(b.PaintJob(id="first", scene=None), tmp_path, Config(), "cpu", limit=60.0)
        res = w.run(b.PaintJob(id="dies", scene=None), tmp_path, Config(), "cpu", limit=60.0)
        assert res["status"] == "failed" and res["kind"] == "crash" and "exit code 3" in res["error"], res
        nxt = w.run(b.PaintJob(id="next", scene=None), tmp_path, Config(), "cpu", limit=60.0)
        assert nxt["status"] == "done" and nxt["pid"] != first["pid"]
    finally:
        w.stop()
    assert w.proc is None and not _alive(nxt["pid"])


def test_one_batch_per_folder(tmp_path):
    import roompainter.batch as b
    from roompainter.config import Config
    from roompainter.errors import RoomPainterError
    from roompainter.runs import FolderLock

    out = tmp_path / "o"
    out.mkdir()
    held = FolderLock(out).acquire()
    try:
        with pytest.raises(RoomPainterError, match="batch folder is in use by another RoomPainter process"):
            b.run_batch([b.PaintJob(id="a", scene=None)], out, Config(), b.BatchOptions(use_ray=False, quiet=True))
    finally:
        held.release()
