"""The job server against the CLI: the fixture kitchen painted with the same options through `roompainter serve
--jobs` (upload, queue, a child process, the event stream) and by `roompainter paint` itself.

    python benchmarks/job_server.py [--model tiny] [--out runs/job-server] [--no-write]

For each: wall seconds (the server's from the upload's first byte to the last event), and for the server the
events its stream sent, how many of them carried a step inside stage 1 and inside stage 2, and whether the
textures equal the CLI's bit for bit. With the default progress rhythm (at most one progress write a second).
The table goes into RESULTS.md between the "job_server" markers.
"""
from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import time
from importlib.metadata import version
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report import describe, timed_paint, write_section  # noqa: E402

import httpx  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
KITCHEN = ROOT / "tests" / "data" / "kitchen_counter.glb"


def textures(run: Path) -> dict:
    return {p.name: np.asarray(Image.open(p)) for p in sorted((run / "textures").glob("*.png"))}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default="tiny")
    ap.add_argument("--out", default="runs/job-server")
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args()
    out = Path(a.out).resolve()
    shutil.rmtree(out, ignore_errors=True)
    options = {"prompt": "A Japanese style kitchen", "model": a.model, "seed": 1}

    cli_run = out / "cli"
    cli_wall = timed_paint([sys.executable, "-m", "roompainter.cli.main", "paint", str(KITCHEN), "--out",
                            str(cli_run), "--prompt", options["prompt"], "--model", a.model, "--seed", "1",
                            "--quiet"], "cli")

    srv = subprocess.Popen([sys.executable, "-m", "roompainter.cli.main", "serve", "--jobs", "--workdir",
                            str(out / "server"), "--port", "0"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                           text=True, start_new_session=True)
    try:
        url = "http://127.0.0.1:" + srv.stdout.readline().split("localhost:")[1].split("/")[0]
        t0 = time.perf_counter()
        with open(KITCHEN, "rb") as f:
            jid = httpx.post(f"{url}/api/jobs", files={"scene": f}, data={"options": json.dumps(options)},
                             timeout=120).json()["id"]
        events = []
        with httpx.stream("GET", f"{url}/api/jobs/{jid}/events", timeout=3600) as s:
            for line in s.iter_lines():
                if line.startswith("data: "):
                    events.append(json.loads(line[len("data: "):]))
        wall = time.perf_counter() - t0
    finally:
        srv.terminate()
        srv.wait(60)
    run = out / "server" / "jobs" / jid / "run"
    a_tex, b_tex = textures(run), textures(cli_run)
    same = a_tex.keys() == b_tex.keys() and all(np.array_equal(a_tex[k], b_tex[k]) for k in a_tex)
    in1 = sum(1 for e in events if e["stage"] == "stage 1" and e["step"])
    in2 = sum(1 for e in events if e["stage"] == "stage 2" and e["step"])
    m = json.loads((run / "metrics.json").read_text())
    text = "\n".join([
        "## The job server (`benchmarks/job_server.py`)", "",
        f"{describe()}; {version('roompainter')}, {time.strftime('%Y-%m-%d')}; "
        f"`python benchmarks/job_server.py --model {a.model}`. The fixture kitchen with "
        f"`{json.dumps(options)}` ({m['steps']} steps, NFE {m['nfe']}), painted by the CLI and through "
        "`roompainter serve --jobs` (upload, queue, child process, event stream to the end).", "",
        "| path | wall s | events | with a step in stage 1 | in stage 2 | final state | textures as the CLI's |",
        "|---|---|---|---|---|---|---|",
        f"| `roompainter paint` | {cli_wall:.1f} | | | | | |",
        f"| `serve --jobs` + upload | {wall:.1f} | {len(events)} | {in1} | {in2} | {events[-1]['state']} | "
        f"{'identical' if same else 'DIFFERENT'} |"])
    print(text)
    if not a.no_write:
        write_section("job_server", text)


if __name__ == "__main__":
    main()
