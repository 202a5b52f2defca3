"""`roompainter serve` (issue #18): the HTTP server's refusals, the progress read from a run folder, and the page
in a real headless Chromium (Debian's chromium, driven by Playwright; nothing is downloaded)."""
import http.client
import io
import json
import shutil
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from conftest import readline
from roompainter.web.server import find_runs, make_server, run_status
from test_pipeline import paint

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
# The network flags keep Chromium from reaching for Google's hosts, which a closed network refuses (slowly).
CHROMIUM_ARGS = ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync", "--disable-quic",
                 "--no-first-run"]


class Served:
    def __init__(self, runs):
        self.srv = make_server(find_runs([Path(r) for r in runs]), "127.0.0.1", 0)
        self.port = self.srv.server_address[1]
        threading.Thread(target=self.srv.serve_forever, daemon=True).start()

    def get(self, raw_path: str) -> tuple[int, bytes]:
        """GET the path exactly as written (no client-side normalisation of '..' or escapes)."""
        c = http.client.HTTPConnection("127.0.0.1", self.port, timeout=30)
        c.putrequest("GET", raw_path, skip_accept_encoding=True)
        c.endheaders()
        r = c.getresponse()
        body = r.read()
        c.close()
        return r.status, body

    def close(self):
        self.srv.shutdown()
        self.srv.server_close()


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    batch = tmp_path_factory.mktemp("serve")
    out = batch / "sample"
    paint(out, "--seed", "2")
    return out


def fake_run(root: Path) -> Path:
    (root / "textures").mkdir(parents=True)
    (root / "run.json").write_text(json.dumps({"fingerprint": "abc"}))
    (root / "textures" / "000_room_frame.png").write_bytes(b"png")
    return root


def test_only_files_inside_the_run_folder_are_served(tmp_path):
    run = fake_run(tmp_path / "run")
    secret = tmp_path / "secret.txt"
    secret.write_text("secret")
    (run / "link_out").symlink_to(secret)
    (run / "textures" / "dir_out").symlink_to(tmp_path, target_is_directory=True)
    s = Served([run])
    try:
        assert s.get("/run/0/files/run.json")[0] == 200
        assert s.get("/run/0")[0] == 302                       # to /run/0/, where the page's relative URLs work
        assert s.get("/run/0/files/textures/000_room_frame.png") == (200, b"png")
        for bad in ["/run/0/files/../secret.txt", "/run/0/files/textures/../../secret.txt",
                    "/run/0/files/%2e%2e/secret.txt", "/run/0/files/..%2fsecret.txt", "/run/0/files/..%2Fsecret.txt",
                    "/run/0/files/textures%2f000_room_frame.png", "/run/0/files/..%5csecret.txt",
                    "/run/0/files/..\\secret.txt", "/run/0/files//etc/passwd", "/run/0/files/%2fetc%2fpasswd",
                    "/run/0/files/link_out", "/run/0/files/textures/dir_out/secret.txt", "/run/0/files/",
                    "/run/0/files/textures", "/run/0/files/run.json%00.png", "/run/1/files/run.json",
                    "/static/../server.py", "/static/%2e%2e/server.py", "/run/0/api/mask/9.png", "/nothing"]:
            code, body = s.get(bad)
            assert code == 404, bad
            assert b"secret" not in body
    finally:
        s.close()


def test_progress_of_a_run_still_painting(tmp_path):
    """The status comes from progress.json, which the pipeline writes as it goes (stage, instance k of K,
    ETA), not from the prose of log.txt."""
    from roompainter.runs import RunFolder
    from roompainter.config import Config

    run = fake_run(tmp_path / "run")
    folder = RunFolder(run, "abc", {}, Config())
    assert run_status(run)["stage"] == "stage 1"
    folder.progress("stage 1", 0, 8, 12.0, latest="painting the whole room")
    assert run_status(run)["stage"] == "stage 1"
    folder.progress("stage 2", 2, 8, 60.0, 180.0, "double_bed repainted in 30.0 s (9 views)")
    st = run_status(run)
    assert st["stage"] == "stage 2" and st["instances_done"] == 2 and st["instances"] == 8
    assert st["eta_s"] == pytest.approx(180.0)
    assert "2/8" in st["message"] and "ETA 3.0 min" in st["message"] and "double_bed" in st["message"]
    assert not st["complete"]
    folder.progress("exports", elapsed=300.0)
    assert run_status(run)["stage"] == "exports"


def test_serve_cli_needs_a_token_off_localhost_and_refuses_non_runs(tmp_path):
    r = subprocess.run([sys.executable, "-m", "roompainter.cli.main", "serve", str(tmp_path)], capture_output=True,
                       text=True, timeout=60)
    assert r.returncode != 0 and "not a run folder" in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    run = fake_run(tmp_path / "run")
    r = subprocess.run([sys.executable, "-m", "roompainter.cli.main", "serve", str(run), "--host", "0.0.0.0",
                        "--port", "0"], capture_output=True, text=True, timeout=60)
    assert r.returncode != 0 and len(r.stderr.strip().splitlines()) == 1
    assert "refusing to listen on 0.0.0.0 without --token" in r.stderr and "SSH tunnel" in r.stderr
    p = subprocess.Popen([sys.executable, "-m", "roompainter.cli.main", "serve", str(run), "--host", "0.0.0.0",
                          "--port", "0", "--token", "s3cret"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True)
    try:
        url = readline(p.stdout)
        assert url.startswith("serving 1 run at http://")
    finally:
        p.terminate()
        p.wait(timeout=30)


def open_page(browser, url, size):
    page = browser.new_page(viewport={"width": size, "height": size})
    msgs = []
    page.on("console", lambda m: msgs.append(f"{m.type}: {m.text}") if m.type in ("error", "warning") else None)
    page.on("pageerror", lambda e: msgs.append(f"pageerror: {e}"))
    page.goto(url)
    page.wait_for_function("window.roompainter && window.roompainter.ready", timeout=120_000)
    page.wait_for_timeout(300)
    return page, msgs


def test_the_page_shows_the_room_as_the_previews_do(finished, browser):
    info = json.loads((finished / "metrics.json").read_text())
    cams = json.loads((finished / "previews" / "cameras.json").read_text())
    size = cams[0]["width"]
    s = Served([finished])
    try:
        for view in (0, 4):
            page, msgs = open_page(browser, f"http://127.0.0.1:{s.port}/run/0/?view={view}&ui=0", size)
            state = page.evaluate("window.roompainter")
            n = len(info["instances"])
            assert state["meshes"] == n and state["textures"] == n and state["instances"] == n, state
            assert state["errors"] == [] and msgs == [], (state, msgs)
            shot = np.asarray(Image.open(io.BytesIO(page.screenshot())).convert("RGB")).astype(np.float32)
            ref = np.asarray(Image.open(finished / "previews" / f"preview{view:02d}.png").convert("RGB"))
            diff = np.abs(shot - ref).mean() / 255
            assert diff < 0.03, diff
            # Not a blank page: the preview itself differs from black by far more.
            assert np.abs(ref.astype(np.float32)).mean() / 255 > 5 * diff
            page.close()
        # The panel: prompt, model with its warning, instances with categories, the toggles and the sheets.
        page, msgs = open_page(browser, f"http://127.0.0.1:{s.port}/run/0/", 900)
        assert "Chinese style bedroom" in page.inner_text("#prompt")
        assert "tiny" in page.inner_text("#model") and "random weights" in page.inner_text("#note")
        names = page.inner_text("#instances")
        assert all(r["name"] in names and r["category"] in names for r in info["instances"])
        assert page.locator("#sheets img").count() == 2
        before = page.screenshot()
        page.check("input[value=mask]")
        page.wait_for_timeout(500)
        page.check("input[value=stage1]")
        page.wait_for_timeout(500)
        page.uncheck("#instances input[data-index='0']")
        page.wait_for_timeout(300)
        assert page.screenshot() != before
        assert page.evaluate("window.roompainter.errors") == [] and msgs == [], msgs
        page.close()
    finally:
        s.close()


def test_a_batch_folder_is_an_index_of_its_runs(finished, browser):
    batch = finished.parent
    shutil.copytree(finished, batch / "copy", symlinks=True)
    s = Served([batch])
    try:
        code, body = s.get("/")
        assert code == 200 and body.count(b'href="/run/') == 2
        page = browser.new_page()
        page.goto(f"http://127.0.0.1:{s.port}/")
        page.click("text=copy")
        page.wait_for_function("window.roompainter && window.roompainter.ready", timeout=120_000)
        assert page.evaluate("window.roompainter.meshes") == len(json.loads(
            (finished / "metrics.json").read_text())["instances"])
        page.close()
    finally:
        s.close()


def test_the_page_follows_a_run_until_it_finishes(finished, browser, tmp_path):
    live = tmp_path / "live"
    shutil.copytree(finished, live)
    for f in ("metrics.json", "textured.glb"):
        (live / f).unlink()
    for p in sorted((live / "instances").glob("*.npz"))[3:]:
        p.unlink()
    s = Served([live])
    try:
        page, msgs = open_page(browser, f"http://127.0.0.1:{s.port}/run/0/", 600)
        assert page.evaluate("window.roompainter.meshes") == 0
        page.wait_for_function("document.getElementById('status').textContent.includes('stage 2')", timeout=30_000)
        assert "3/8 instances" in page.inner_text("#status")
        shutil.copy(finished / "textured.glb", live / "textured.glb")
        for p in (finished / "instances").glob("*.npz"):
            shutil.copy(p, live / "instances" / p.name)
        shutil.copy(finished / "metrics.json", live / "metrics.json")
        page.wait_for_function("window.roompainter.meshes === 8", timeout=60_000)
        assert "finished" in page.inner_text("#status")
        assert msgs == [], msgs
        page.close()
    finally:
        s.close()


def test_no_endpoint_reads_through_links_out_of_the_run(tmp_path):
    """api/info, api/status and api/mask read every file of the run through the same containment check as
    /files/: links that leave the run count as missing, and nothing of what they point at is served."""
    run = fake_run(tmp_path / "run")
    outside = tmp_path / "outside"
    (outside / "previews").mkdir(parents=True)
    (outside / "previews" / "cameras.json").write_text(json.dumps([{"eye": [0, 0, 0], "secret": "CAMSECRET"}]))
    (outside / "metrics.json").write_text(json.dumps({"model": "METRICSSECRET", "fingerprint": "abc"}))
    (outside / "progress.json").write_text(json.dumps({"stage": "stage 2", "latest": "PROGRESSSECRET"}))
    Image.new("RGB", (8, 8), (1, 2, 3)).save(outside / "tex.png")
    (run / "previews").symlink_to(outside / "previews", target_is_directory=True)
    (run / "metrics.json").symlink_to(outside / "metrics.json")
    (run / "progress.json").symlink_to(outside / "progress.json")
    (run / "textures" / "001_chair.png").symlink_to(outside / "tex.png")
    s = Served([run])
    try:
        for path in ("/run/0/api/info", "/run/0/api/status", "/"):
            code, body = s.get(path)
            assert code in (200, 302) and b"SECRET" not in body, (path, body[:300])
        info = json.loads(s.get("/run/0/api/info")[1])
        assert info["cameras"] == [] and info["model"] != "METRICSSECRET"
        assert [i["texture"] for i in info["instances"]] == ["textures/000_room_frame.png"]
        assert s.get("/run/0/api/mask/1.png")[0] == 404
    finally:
        s.close()


def test_hostile_requests_and_damaged_runs_get_answers_not_tracebacks(tmp_path):
    good = fake_run(tmp_path / "batch" / "a")
    bad = fake_run(tmp_path / "batch" / "b")
    (bad / "metrics.json").write_text(json.dumps({"fingerprint": "abc", "instances": "not a list", "model": [1],
                                                  "edited": 3, "time_s": 5}))
    (bad / "progress.json").write_text(json.dumps({"stage": "stage 2", "instances_done": "x", "eta_s": "soon"}))
    (bad / "previews").mkdir()
    (bad / "previews" / "cameras.json").write_text(json.dumps({"not": "a list"}))
    s = Served([tmp_path / "batch"])
    try:
        code, body = s.get("/")
        assert code == 200 and body.count(b"<tr>") == 3                     # header + both runs
        assert s.get("/run/" + "9" * 5000 + "/api/info")[0] == 404
        assert s.get("/run/0/api/mask/" + "9" * 5000 + ".png")[0] == 404
        assert s.get("/run/0/api/mask/0.png")[0] == 404                      # "png" bytes: not an image
        code, body = s.get("/run/1/api/info")
        assert code == 200 and json.loads(body)["instances"][0]["name"] == "room_frame"
        assert s.get("/run/1/api/status")[0] == 200
        # The README's query strings survive the redirects.
        single = Served([good])
        try:
            c = http.client.HTTPConnection("127.0.0.1", single.port, timeout=30)
            c.request("GET", "/?view=3&ui=0")
            r = c.getresponse()
            assert r.status == 302 and r.getheader("Location") == "/run/0/?view=3&ui=0"
            c.close()
            c = http.client.HTTPConnection("127.0.0.1", single.port, timeout=30)
            c.request("GET", "/run/0?view=2")
            r = c.getresponse()
            assert r.status == 302 and r.getheader("Location") == "/run/0/?view=2"
        finally:
            single.close()
    finally:
        s.close()


def test_idle_connections_time_out(tmp_path, monkeypatch):
    """An idle connection is closed after SOCKET_TIMEOUT_S, so many idle clients cannot hold every thread."""
    import socket
    import time

    from roompainter.web import server

    monkeypatch.setattr(server.Handler, "timeout", 0.5)
    s = Served([fake_run(tmp_path / "run")])
    try:
        socks = [socket.create_connection(("127.0.0.1", s.port), timeout=5) for _ in range(20)]
        time.sleep(1.5)
        closed = 0
        for k in socks:
            try:
                closed += k.recv(1) == b""
            except OSError:
                closed += 1
            k.close()
        assert closed == 20
        assert s.get("/run/0/api/status")[0] == 200                       # and the server still answers
    finally:
        s.close()
    assert server.SOCKET_TIMEOUT_S <= 60


def test_three_js_opens_the_users_own_glb_given_back(browser, tmp_path):
    """A glTF input's textured.glb (the user's tree, painted) loads in three.js: every primitive textured and
    told to its instance through the materials' extras."""
    from test_scene_back import paint_nested

    _, run = paint_nested(tmp_path, steps=2)
    s = Served([run])
    try:
        page, msgs = open_page(browser, f"http://127.0.0.1:{s.port}/run/0/", 400)
        state = page.evaluate("window.roompainter")
        # Floor and Ceiling (the room frame), the table, the vase and the mirror's two primitives.
        assert state["meshes"] == 6 and state["textures"] == 6 and state["instances"] == 4, state
        assert state["errors"] == [] and msgs == [], (state, msgs)
        page.close()
    finally:
        s.close()
