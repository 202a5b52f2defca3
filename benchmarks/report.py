"""What every benchmark shares: the machine it ran on, writing its section of RESULTS.md, one benchmark paint."""
from __future__ import annotations

import os
import platform


def describe() -> str:
    import torch

    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    n = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    gpu = torch.cuda.get_device_name(0) if torch.cuda.is_available() else "no GPU"
    return f"{cpu}, {n} cores, torch {torch.__version__} ({torch.get_num_threads()} threads), {gpu}"


def write_section(name: str, text: str) -> None:
    """Put `text` into RESULTS.md between <!-- name:begin --> and <!-- name:end --> (appended if absent)."""
    from pathlib import Path

    path = Path(__file__).resolve().parent / "RESULTS.md"
    body = path.read_text() if path.exists() else "# Benchmark results\n"
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    block = f"{begin}\n{text.rstrip()}\n{end}"
    if begin in body and end in body:
        a, b = body.index(begin), body.index(end) + len(end)
        body = body[:a] + block + body[b:]
    else:
        body = body.rstrip() + "\n\n" + block + "\n"
    path.write_text(body)


def timed_paint(cmd: list[str], what: str) -> float:
    """Run a paint command line (a child process, so its memory peak is its own), printing it; its wall seconds.
    A failed paint stops the benchmark with the end of its stderr, named for `what`."""
    return timed_paint_rss(cmd, what)[0]


def timed_paint_rss(cmd: list[str], what: str) -> tuple[float, float]:
    """`timed_paint`, and the child's own peak resident memory in GB (its rusage, not the largest child's so far)."""
    import os
    import subprocess
    import sys
    import tempfile
    import time

    print(" ".join(cmd[2:]), file=sys.stderr, flush=True)
    with tempfile.TemporaryFile("w+") as err:
        t0 = time.perf_counter()
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.perf_counter() - t0
        proc.returncode = os.waitstatus_to_exitcode(status)
        if proc.returncode != 0:
            err.seek(0)
            raise SystemExit(f"{what}: paint failed: {err.read().strip()[-800:]}")
    return wall, usage.ru_maxrss / 1e6


def paint_variant(prompt: str, model: str, res: int, steps: int, sets: list[str], scene: str | None,
                  run_dir, device: str, label: str) -> dict:
    """Paint (or resume) one benchmark run: the paper's config with these overrides; returns its metrics."""
    import sys

    from roompainter.batch import worker_models
    from roompainter.config import Config
    from roompainter.pipeline import RunOptions, paint

    cfg = Config()
    cfg.prompt, cfg.model.name = prompt, model
    cfg.render.res = res
    cfg.sampler.steps = steps
    cfg.override(sets)
    models, _ = worker_models(cfg, device)
    print(f"{label} -> {run_dir}", file=sys.stderr, flush=True)
    return paint(cfg, RunOptions(scene=scene, out=str(run_dir), quiet=True, device=device), models=models)
