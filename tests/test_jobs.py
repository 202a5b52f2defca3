"""The job server (`roompainter serve --jobs`): uploads, jobs run in child processes, progress events, results,
cancel, restart and resume, and its safety (token, sizes, archives, options)."""
import io
import json
import os
import signal
import socket
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import httpx
import numpy as np
import pytest
from PIL import Image

from roompainter.paint_options import options_argv, options_config, options_row
from roompainter.web.app import make_app
from roompainter.web.jobs import JobSettings, Jobs

DATA = Path(__file__).resolve().parent / "data"
KITCHEN = DATA / "kitchen_counter.glb"
TOOLS = Path(__file__).resolve().parent / "tools"
# A tiny paint of the kitchen with enough steps that stage 1 and each instance outlast a few of the progress
# file's writes (every 0.2 s here: runs.PROGRESS_EVERY_S), so the step count is seen rising inside each.
OPTIONS = {"prompt": "A Japanese style kitchen", "model": "tiny", "steps": 40, "res": 64, "seed": 5, "pbr": False,
           "set": ["atlas.max_size=256", "render.preview_res=128"]}


class Server:
    """`roompainter serve --jobs` in a process group of its own (so a test can kill the group whole)."""

    def __init__(self, workdir: Path, *extra: str):
        env = {**os.environ, "ROOMPAINTER_PROGRESS_EVERY_S": "0.2"}
        self.proc = subprocess.Popen([sys.executable, "-m", "roompainter.cli.main", "serve", "--jobs", "--workdir",
                                      str(workdir), "--port", "0", *extra], stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True, start_new_session=True, env=env)
        line = self.proc.stdout.readline()
        assert "serving" in line, (line, self.proc.stderr.read() if self.proc.poll() is not None else "")
        self.url = "http://127.0.0.1:" + line.split("localhost:")[1].split("/")[0]

    def post(self, scene: Path = KITCHEN, options=None, **kw) -> httpx.Response:
        with open(scene, "rb") as f:
            return httpx.post(f"{self.url}/api/jobs", files={"scene": (scene.name, f)},
                              data={"options": json.dumps(OPTIONS if options is None else options)}, timeout=120,
                              **kw)

    def status(self, jid: str) -> dict:
        return httpx.get(f"{self.url}/api/jobs/{jid}", timeout=30).json()

    def wait(self, jid: str, until, timeout: float = 600) -> dict:
        t0 = time.time()
        while time.time() - t0 < timeout:
            st = self.status(jid)
            if until(st):
                return st
            time.sleep(0.3)
        raise AssertionError(f"job {jid} never reached the state wanted: {st}")

    def kill_group(self) -> None:
        os.killpg(self.proc.pid, signal.SIGKILL)
        self.proc.wait(30)

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(30)
            except subprocess.TimeoutExpired:
                self.kill_group()


def textures(run: Path) -> dict:
    return {p.name: np.asarray(Image.open(p)) for p in sorted((run / "textures").glob("*.png"))}


@pytest.fixture(scope="module")
def painted(tmp_path_factory):
    """One job painted through a real server on loopback, its event stream read as it ran."""
    work = tmp_path_factory.mktemp("jobs")
    srv = Server(work / "w")
    try:
        r = srv.post()
        assert r.status_code == 201, r.text
        jid = r.json()["id"]
        assert r.json()["status_url"] == f"/api/jobs/{jid}"
        events = []
        with httpx.stream("GET", f"{srv.url}/api/jobs/{jid}/events", timeout=600) as s:
            for line in s.iter_lines():
                if line.startswith("data: "):
                    events.append(json.loads(line[len("data: "):]))
        listed = httpx.get(f"{srv.url}/api/jobs", timeout=30).json()
        glb = httpx.get(f"{srv.url}/api/jobs/{jid}/result.glb", timeout=60)
        metrics = httpx.get(f"{srv.url}/api/jobs/{jid}/files/metrics.json", timeout=30)
        outside = httpx.get(f"{srv.url}/api/jobs/{jid}/files/..%2Fjob.json", timeout=30)
        page = httpx.get(f"{srv.url}/run/{jid}/api/status", timeout=30)
        yield {"srv": srv, "id": jid, "events": events, "listed": listed, "glb": glb, "metrics": metrics,
               "outside": outside, "page": page, "run": work / "w" / "jobs" / jid / "run", "work": work}
    finally:
        srv.stop()


def test_a_job_paints_and_its_events_show_the_stages_in_order(painted, tmp_path):
    ev = painted["events"]
    assert ev[-1]["state"] == "done" and ev[-1]["error"] == ""
    for k in ("id", "state", "stage", "instances_done", "instances", "step", "steps", "eta_s", "error"):
        assert k in ev[0], k
    stages = [e["stage"] for e in ev if e["state"] == "running" and e["stage"]]
    order = [s for i, s in enumerate(stages) if i == 0 or stages[i - 1] != s]
    canon = ["stage 1", "stage 2", "pbr", "exports", "done"]     # a short stage may fall between two looks
    assert order[:2] == ["stage 1", "stage 2"] and order[-1] == "done", order
    assert [canon.index(x) for x in order] == sorted(canon.index(x) for x in order), order
    # The step count rises inside stage 1 and inside each instance of stage 2 (instance k: instances_done == k).
    s1 = [e["step"] for e in ev if e["stage"] == "stage 1" and e["step"] is not None]
    assert len(s1) >= 2 and s1 == sorted(s1) and s1[-1] > s1[0] and all(e["steps"] == 40 for e in ev
                                                                         if e["stage"] == "stage 1" and e["steps"])
    n = ev[-1]["instances"]
    assert n == 3
    for k in range(n):
        steps = [e["step"] for e in ev if e["stage"] == "stage 2" and e["instances_done"] == k and e["step"]]
        assert len(steps) >= 2 and steps == sorted(steps) and steps[-1] > steps[0], (k, steps)
    assert any(e["eta_s"] is not None for e in ev if e["stage"] == "stage 2")
    # The job is listed, its result and files are served, and nothing outside its run folder is.
    assert [j["id"] for j in painted["listed"]] == [painted["id"]] and painted["listed"][0]["state"] == "done"
    assert painted["glb"].status_code == 200 and painted["glb"].content[:4] == b"glTF"
    assert painted["metrics"].json()["model"] == "tiny"
    assert painted["outside"].status_code == 404
    assert painted["page"].json()["complete"] is True
    glb = tmp_path / "result.glb"
    glb.write_bytes(painted["glb"].content)
    r = subprocess.run(["node", str(TOOLS / "validate_gltf.js"), str(glb)], capture_output=True, text=True,
                       timeout=300)
    report = json.loads(r.stdout.strip().splitlines()[-1])
    assert report["errors"] == 0, report


def test_a_server_killed_with_its_job_resumes_it_to_the_same_textures(painted, tmp_path):
    """SIGKILL to the server's whole process group mid-job; a new server on the same folder finishes the job,
    with the textures of the job that was never interrupted."""
    srv = Server(tmp_path / "w")
    try:
        jid = srv.post().json()["id"]
        srv.wait(jid, lambda s: s["stage"] == "stage 2" and (s["instances_done"] or 0) >= 1)
        srv.kill_group()
    finally:
        srv.stop()
    run = tmp_path / "w" / "jobs" / jid / "run"
    assert not (run / "metrics.json").exists()
    assert json.loads((run.parent / "job.json").read_text())["state"] == "running"
    srv = Server(tmp_path / "w")
    try:
        listed = httpx.get(f"{srv.url}/api/jobs", timeout=30).json()
        assert [j["id"] for j in listed] == [jid]
        st = srv.wait(jid, lambda s: s["state"] in ("done", "failed"))
        assert st["state"] == "done", st
    finally:
        srv.stop()
    assert "already done, skipped" in (run / "log.txt").read_text()     # it resumed, not restarted
    a, b = textures(run), textures(painted["run"])
    assert a.keys() == b.keys() and len(a) == 3
    for k in a:
        assert np.array_equal(a[k], b[k]), k


def test_cancel_keeps_the_run_folder_and_resume_finishes_it(tmp_path):
    srv = Server(tmp_path / "w")
    try:
        jid = srv.post().json()["id"]
        srv.wait(jid, lambda s: s["stage"] == "stage 1" and s["step"])
        r = httpx.delete(f"{srv.url}/api/jobs/{jid}", timeout=60)
        assert r.status_code == 200
        st = srv.wait(jid, lambda s: s["state"] != "running", timeout=60)
        assert st["state"] == "cancelled", st
        run = tmp_path / "w" / "jobs" / jid / "run"
        assert (run / "run.json").exists() and not (run / "metrics.json").exists()
        r = httpx.post(f"{srv.url}/api/jobs/{jid}/resume", timeout=30)
        assert r.json()["state"] in ("queued", "running")
        assert srv.wait(jid, lambda s: s["state"] in ("done", "failed"))["state"] == "done"
    finally:
        srv.stop()


def test_a_non_loopback_bind_needs_a_token():
    r = subprocess.run([sys.executable, "-m", "roompainter.cli.main", "serve", "--jobs", "--host", "0.0.0.0",
                        "--port", "0"], capture_output=True, text=True, timeout=120)
    assert r.returncode != 0
    assert r.stderr.strip().count("\n") == 0 and "without --token" in r.stderr, r.stderr


def test_a_600_mb_upload_is_refused_before_a_byte_is_written(tmp_path):
    srv = Server(tmp_path / "w")
    try:
        port = int(srv.url.rsplit(":", 1)[1])
        with socket.create_connection(("127.0.0.1", port), timeout=30) as s:
            s.sendall(b"POST /api/jobs HTTP/1.1\r\nHost: x\r\nContent-Type: multipart/form-data; boundary=b\r\n"
                      b"Content-Length: 629145600\r\n\r\n" + b"x" * 65536)
            head = s.recv(65536).decode("latin-1")
        assert head.startswith("HTTP/1.1 413"), head[:200]
        assert not [p for p in (tmp_path / "w").rglob("*") if p.is_file()], list((tmp_path / "w").rglob("*"))
    finally:
        srv.stop()


def _client(tmp_path, token=None, **kw):
    from fastapi.testclient import TestClient
    jobs = Jobs(JobSettings(tmp_path / "w", **kw))        # not started: jobs stay queued
    return jobs, TestClient(make_app(jobs=jobs, token=token))


def _post(client, data: bytes, options=None, name="scene.glb", headers=None):
    return client.post("/api/jobs", files={"scene": (name, data)},
                       data={"options": json.dumps(OPTIONS if options is None else options)}, headers=headers)


def test_a_wrong_token_is_401_and_the_right_one_passes(tmp_path):
    jobs, c = _client(tmp_path, token="s3cret")
    assert c.get("/api/jobs").status_code == 401
    assert c.get("/api/jobs", headers={"Authorization": "Bearer nope"}).status_code == 401
    assert c.get("/", headers={"Authorization": "Bearer nope"}).status_code == 401
    assert _post(c, KITCHEN.read_bytes(), headers={"Authorization": "Bearer wrong"}).status_code == 401
    assert not (tmp_path / "w" / "jobs").exists() or not any((tmp_path / "w" / "jobs").iterdir())
    ok = c.get("/api/jobs", headers={"Authorization": "Bearer s3cret"})
    assert ok.status_code == 200 and ok.json() == []
    assert c.get("/?token=s3cret").status_code == 200                  # a browser: once in the URL, then a cookie
    assert c.get("/api/jobs").status_code == 200


def test_a_streamed_upload_past_the_limit_is_413_and_leaves_nothing(tmp_path):
    """No Content-Length to trust: the bytes are counted as they come."""
    jobs, c = _client(tmp_path, max_upload_mb=1)
    body = (b"--b\r\nContent-Disposition: form-data; name=\"scene\"; filename=\"s.glb\"\r\n\r\n" + b"glTF"
            + os.urandom(3 << 20) + b"\r\n--b--\r\n")

    def chunks():
        for i in range(0, len(body), 1 << 16):
            yield body[i:i + (1 << 16)]
    r = c.post("/api/jobs", content=chunks(), headers={"Content-Type": "multipart/form-data; boundary=b"})
    assert r.status_code == 413 and "limit" in r.json()["error"]
    assert not [p for p in (tmp_path / "w").rglob("*") if p.is_file()]


def _zip(members: dict) -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        for name, data in members.items():
            z.writestr(name, data)
    return buf.getvalue()


def test_a_zip_that_climbs_out_is_400_and_writes_nothing(tmp_path):
    jobs, c = _client(tmp_path)
    data = _zip({"room.obj": "v 0 0 0\n", "../x": "escaped", "sub/../../y": "escaped"})
    r = _post(c, data, name="room.zip")
    assert r.status_code == 400 and "outside the job's folder" in r.json()["error"], r.text
    assert not (tmp_path / "x").exists() and not (tmp_path / "w" / "x").exists()
    assert not [p for p in (tmp_path / "w").rglob("*") if p.is_file()]
    # A link member is refused too.
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        z.writestr("room.obj", "v 0 0 0\n")
        info = zipfile.ZipInfo("tex.png")
        info.external_attr = 0o120777 << 16
        z.writestr(info, "/etc/passwd")
    r = _post(c, buf.getvalue(), name="room.zip")
    assert r.status_code == 400 and "link" in r.json()["error"]


def test_a_zip_of_obj_mtl_and_texture_is_queued(tmp_path):
    jobs, c = _client(tmp_path)
    corners = "".join(f"v {x} {y} {z}\n" for x in (0, 1) for y in (0, 1) for z in (0, 1))
    quads = ((1, 2, 4, 3), (5, 7, 8, 6), (1, 5, 6, 2), (3, 4, 8, 7), (1, 3, 7, 5), (2, 6, 8, 4))
    obj = ("mtllib room.mtl\n" + corners + "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl wood\n"
           + "".join(f"f {a}/1 {b}/2 {c}/3 {d}/4\n" for a, b, c, d in quads))
    png = io.BytesIO()
    Image.new("RGB", (4, 4), (200, 100, 50)).save(png, format="PNG")
    r = _post(c, _zip({"room/room.obj": obj, "room/room.mtl": "newmtl wood\nmap_Kd wood.png\n",
                       "room/wood.png": png.getvalue()}), name="room.zip")
    assert r.status_code == 201, r.text
    jid = r.json()["id"]
    st = c.get(f"/api/jobs/{jid}").json()
    assert st["state"] == "queued" and st["stage"] is None
    assert (tmp_path / "w" / "jobs" / jid / "scene" / "room" / "wood.png").is_file()
    assert c.delete(f"/api/jobs/{jid}").json()["state"] == "cancelled"


@pytest.mark.parametrize("options, message", [
    ({"steps": 0}, "'steps' must be a whole number of at least 1"),
    ({"model": "no-such-model"}, "no-such-model"),
    ({"set": ["sampler.kind=bogus"]}, "sampler.kind"),
    ({"colour": "red"}, "unknown key 'colour'"),
    ({"instance_prompts": {"no_such_piece": "red"}}, "no_such_piece"),
])
def test_a_bad_option_is_400_with_the_one_line_message(tmp_path, options, message):
    jobs, c = _client(tmp_path)
    r = _post(c, KITCHEN.read_bytes(), {**OPTIONS, **options})
    assert r.status_code == 400, r.text
    err = r.json()["error"]
    assert message in err and "\n" not in err, err
    assert not (tmp_path / "w" / "jobs").exists() or not any((tmp_path / "w" / "jobs").iterdir())


def test_not_a_scene_and_a_full_queue_are_refused(tmp_path):
    jobs, c = _client(tmp_path, max_queue=1)
    r = _post(c, b"hello, not a scene")
    assert r.status_code == 400 and "not a GLB" in r.json()["error"]
    assert _post(c, KITCHEN.read_bytes()).status_code == 201
    r = _post(c, KITCHEN.read_bytes())
    assert r.status_code == 429 and "queue is full" in r.json()["error"]
    assert c.get("/api/jobs/no-such-job").status_code == 404


def test_the_options_are_the_paint_flags():
    """The server's options become exactly the config `roompainter paint` makes of the same flags."""
    from roompainter.cli.common import build_config
    from roompainter.cli.main import PAINT_FLAGS, build_parser
    from roompainter.paint_options import apply_flags
    opts = {**OPTIONS, "instance_prompts": {"sink": "white ceramic"}, "sampler": "ddim", "noise": "texture",
            "reference": "/refs/room.png", "reference_scale": 0.5, "instance_references": {"sink": "/refs/tile.png"}}
    args = build_parser().parse_args(["paint", "--out", "x", *options_argv(opts)])
    cfg = apply_flags(build_config(args), [(key, getattr(args, dest), flag) for dest, key, flag in PAINT_FLAGS])
    cfg.instance_prompts.update(args.instance_prompt or {})
    cfg.reference.instances.update(args.instance_reference or {})
    assert options_config(opts).to_dict() == cfg.validate().to_dict()
    assert cfg.reference.image == "/refs/room.png" and cfg.reference.scale == 0.5
    assert cfg.reference.instances == {"sink": "/refs/tile.png"}
    assert options_config({"pbr": False}).pbr.estimator == "none"
    row = options_row(opts)
    assert row["sampler.steps"] == 40 and row["overrides"] == OPTIONS["set"] and row["model"] == "tiny"
    assert row["reference.image"] == "/refs/room.png" and row["instance_references"] == {"sink": "/refs/tile.png"}


def test_with_an_address_a_job_is_a_one_row_batch_on_ray(tmp_path):
    jobs, c = _client(tmp_path, address="ray://head:10001")
    jid = _post(c, KITCHEN.read_bytes()).json()["id"]
    cmd = jobs.command(jid)
    assert cmd[cmd.index("batch") + 2:cmd.index("batch") + 6] == ["--out", str(tmp_path / "w" / "jobs" / jid /
                                                                             "batch"), "--address", "ray://head:10001"]
    row = json.loads(Path(cmd[cmd.index("batch") + 1]).read_text())
    assert row["id"] == "run" and row["model"] == "tiny" and row["scene"].endswith("scene.glb")
    assert jobs.run_folder(jid) == tmp_path / "w" / "jobs" / jid / "batch" / "run"


def test_with_address_local_a_job_runs_on_ray(tmp_path):
    """`--address local` starts a Ray instance of the batch's own: the job is a one-row batch on it."""
    srv = Server(tmp_path / "w", "--address", "local")
    try:
        jid = srv.post(options={**OPTIONS, "steps": 4}).json()["id"]
        st = srv.wait(jid, lambda s: s["state"] in ("done", "failed"))
        assert st["state"] == "done", st
        assert httpx.get(f"{srv.url}/api/jobs/{jid}/result.glb", timeout=60).content[:4] == b"glTF"
    finally:
        srv.stop()
    log = (tmp_path / "w" / "jobs" / jid / "output.txt").read_text()
    assert "on Ray (local" in log and (tmp_path / "w" / "jobs" / jid / "batch" / "run" / "metrics.json").is_file()


def test_progress_is_written_at_most_once_a_second(tmp_path, monkeypatch):
    from roompainter import runs
    from roompainter.config import Config
    rf = runs.RunFolder(tmp_path / "r", "fp", {}, Config())
    (tmp_path / "r").mkdir()
    rf.progress("stage 1", elapsed=0.0)
    assert not rf.step_progress("stage 1", 1, 10, 0.1)               # within the second of the last write
    monkeypatch.setattr(runs, "PROGRESS_EVERY_S", 0.0)
    assert rf.step_progress("stage 1", 2, 10, 0.2, eta=1.6, latest="painting")
    p = json.loads((tmp_path / "r" / "progress.json").read_text())
    assert (p["stage"], p["step"], p["steps"], p["eta_s"]) == ("stage 1", 2, 10, 1.6)


def test_batch_status_lines_and_serve_show_the_step(tmp_path, caplog):
    """A run's progress file at a sampling step reaches `roompainter serve`'s status and the batch's log lines."""
    import logging

    from roompainter.batch import BatchOptions, PaintJob, _Runner
    from roompainter.config import Config
    from roompainter.runs import RunFolder, run_status
    rf = RunFolder(tmp_path / "job1", "fp", {}, Config())
    rf.open()
    rf.progress("stage 2", 1, 3, elapsed=20.0)
    rf._written = float("-inf")
    rf.step_progress("stage 2", 12, 50, 30.0, eta=45.0, latest="repainting sink")
    rf.close()
    st = run_status(tmp_path / "job1")
    assert (st["stage"], st["instances_done"], st["instances"], st["step"], st["steps"]) == ("stage 2", 1, 3, 12, 50)
    assert "step 12/50" in st["message"] and "ETA 45 s" in st["message"]
    runner = _Runner(tmp_path, Config(), BatchOptions(use_ray=False))
    runner.status_lines = True
    with caplog.at_level(logging.INFO, logger="roompainter"):
        runner._status([PaintJob(id="job1", scene=None)])
    assert "job job1: stage 2 (MVRS): 1/3 instances repainted, step 12/50, ETA 45 s" in caplog.text


def test_serve_without_jobs_is_the_viewer_of_the_standard_library_server(tmp_path):
    """`roompainter serve` on FastAPI answers every viewer path as the standard library server does (one set of
    routes, web/server.route), escapes and traversals included."""
    from fastapi.testclient import TestClient
    from test_serve import Served, fake_run
    runs = [fake_run(tmp_path / "a"), fake_run(tmp_path / "b")]
    c, s = TestClient(make_app(runs)), Served(runs)
    try:
        for path in ("/", "/run/0", "/run/1/", "/run/1/api/status", "/run/0/api/info", "/run/0/files/run.json",
                     "/run/0/files/../../etc/passwd", "/run/0/files/%2e%2e/x", "/run/0/files/textures%2f000.png",
                     "/run/7/", "/static/viewer.js", "/static/../pyproject.toml", "/nothing"):
            code, body = s.get(path)
            r = c.get(path, follow_redirects=False)
            assert r.status_code == code, path
            if code == 200 and "api/" not in path and path != "/":
                assert r.content == body, path
    finally:
        s.close()
    assert c.get("/api/jobs").status_code == 404          # no job API without --jobs


def test_the_job_servers_index_lists_every_job_with_its_state(tmp_path):
    jobs, c = _client(tmp_path)
    jid = _post(c, KITCHEN.read_bytes()).json()["id"]
    page = c.get("/").text
    assert "1 jobs" in page and jid in page and "queued" in page and OPTIONS["prompt"] in page
    jobs.cancel(jid)
    assert "cancelled" in c.get("/").text


def test_one_worker_per_device_runs_jobs_side_by_side(tmp_path, monkeypatch):
    """With two devices (two GPUs), two jobs run at once, each on its own device; each job is claimed once."""
    jobs, c = _client(tmp_path, devices=["cuda:0", "cuda:1"])
    ids = [_post(c, KITCHEN.read_bytes()).json()["id"] for _ in range(3)]
    seen = []
    child = "import sys, time; time.sleep(4); print('error: the stand-in paints nothing'); sys.exit(2)"
    monkeypatch.setattr(jobs, "command", lambda jid, device=None: seen.append((jid, device)) or
                        [sys.executable, "-c", child])
    jobs.start()
    try:
        t0 = time.time()
        while time.time() - t0 < 60 and sum(jobs.status(j)["state"] == "running" for j in ids) < 2:
            time.sleep(0.1)
        assert sum(jobs.status(j)["state"] == "running" for j in ids) == 2
        assert jobs.status(ids[2])["state"] == "queued"          # the third waits for a free device
        assert sorted(d for _, d in seen) == ["cuda:0", "cuda:1"]
        # The stand-in child paints nothing, so each job ends failed, the third after the first two.
        t0 = time.time()
        while time.time() - t0 < 60 and any(jobs.status(j)["state"] in ("queued", "running") for j in ids):
            time.sleep(0.2)
        assert [jobs.status(j)["state"] for j in ids] == ["failed"] * 3
        assert jobs.status(ids[0])["error"] == "the stand-in paints nothing"     # the child's one line
        assert sorted(j for j, _ in seen) == sorted(ids)
    finally:
        jobs.stop()


def test_a_gltf_with_embedded_data_is_queued_and_an_external_one_is_400(tmp_path):
    import trimesh
    jobs, c = _client(tmp_path)
    scene = trimesh.load(str(KITCHEN), force="scene")
    gltf = scene.export(file_type="gltf", embed_buffers=True)["model.gltf"]
    r = _post(c, gltf, name="kitchen.gltf")
    assert r.status_code == 201, r.text
    assert (tmp_path / "w" / "jobs" / r.json()["id"] / "scene" / "scene.gltf").is_file()
    tree = json.loads(gltf)
    tree["buffers"][0]["uri"] = "kitchen.bin"           # data beside the file, which an upload cannot bring
    r = _post(c, json.dumps(tree).encode(), name="kitchen.gltf")
    assert r.status_code == 400 and "buffers[0] cannot be read" in r.json()["error"], r.text
    assert "with its data embedded" in r.json()["error"]
