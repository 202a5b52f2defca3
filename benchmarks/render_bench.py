"""G-buffer time per view, GL (moderngl on EGL and on OSMesa) against the pure-torch reference, same scene,
cameras, resolution.

    python benchmarks/render_bench.py [--json] [--device cuda] [--gl egl,osmesa]

Times are per view for the full G-buffer (depth, normal, similarity, instance, face, uv, mask) with the
read-back into torch tensors on --device. `gl_ms` drops each result before the next call, as a loop over rigs
does, so GL copies into the memory it used last time; `gl_kept_ms` holds every result, so each call writes
into fresh memory (its first touch is page faults). Each GL platform of --gl runs in a process of its own
(ROOMPAINTER_GL), since a process holds one. Each figure is the median of --repeats runs after one warm-up run
(llvmpipe compiles shader variants on first use). Targets on 2 CPU cores: GL <= 100 ms at 1024^2 on the
200k-triangle scene and GL >= 10x faster than the reference; on a GPU: <= 2 ms for the sample room.
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report import describe  # noqa: E402

from roompainter.atlas import unwrap_scene  # noqa: E402
from roompainter.cameras import global_rig  # noqa: E402
from roompainter.config import AtlasConfig  # noqa: E402
from roompainter.render import make_rasterizer  # noqa: E402
from roompainter.scene import sample_room  # noqa: E402
from roompainter.scene.sample import dense_room  # noqa: E402


def per_view_ms(rast, cams, repeats: int, device: str, keep: bool = False) -> float:
    """Median ms per view. keep=False drops each result before the next call (so GL reuses its read-back
    memory); keep=True holds every result, so each call writes into fresh memory."""
    warm = rast.gbuffers(cams)
    times, kept = [], [warm] if keep else []
    del warm
    for _ in range(repeats):
        if device.startswith("cuda"):
            torch.cuda.synchronize()
        t0 = time.perf_counter()
        gb = rast.gbuffers(cams)
        if device.startswith("cuda"):
            torch.cuda.synchronize()
        times.append((time.perf_counter() - t0) / len(cams))
        if keep:
            kept.append(gb)
        del gb
    return 1000 * statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="one JSON object per line")
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--res", type=int, nargs="+", default=[512, 1024])
    ap.add_argument("--no-torch", action="store_true", help="time the GL path only")
    ap.add_argument("--gl", default="egl,osmesa", help="GL platforms, comma-separated (each in its own process)")
    a = ap.parse_args()
    platforms = [x for x in a.gl.split(",") if x]
    if len(platforms) > 1:
        import os
        import subprocess

        rows = []
        for i, pf in enumerate(platforms):
            args = [sys.executable, __file__, "--json", "--device", a.device, "--repeats", str(a.repeats), "--gl", pf,
                    "--res", *map(str, a.res)] + (["--no-torch"] if a.no_torch or i else [])
            r = subprocess.run(args, capture_output=True, text=True, env=dict(os.environ, ROOMPAINTER_GL=pf))
            if r.returncode:
                raise SystemExit(f"{pf}: {r.stderr.strip().splitlines()[-1] if r.stderr.strip() else 'failed'}")
            rows += [json.loads(ln) for ln in r.stdout.splitlines() if ln.startswith("{")]
        _print(rows, a)
        return
    atlas = AtlasConfig(max_size=1024)
    scenes = {"sample": unwrap_scene(sample_room(), atlas), "dense": unwrap_scene(dense_room(0.05), atlas)}
    rows = []
    for name, scene in scenes.items():
        gl = make_rasterizer(scene, "gl", a.device)
        ref = None if a.no_torch else make_rasterizer(scene, "torch", a.device)
        for res in a.res:
            cams = global_rig(scene, res=res).cameras
            g = per_view_ms(gl, cams, a.repeats, a.device)
            g_kept = per_view_ms(gl, cams, a.repeats, a.device, keep=True)
            t = None if ref is None else per_view_ms(ref, cams, max(1, a.repeats // 2), a.device)
            row = {"gl": platforms[0], "scene": name, "triangles": scene.triangles, "res": res, "views": len(cams),
                   "gl_ms": round(g, 2), "torch_ms": None if t is None else round(t, 1),
                   "ratio": None if t is None else round(t / g, 1), "gl_kept_ms": round(g_kept, 2),
                   "ratio_kept": None if t is None else round(t / g_kept, 1)}
            rows.append(row)
            if a.json:
                print(json.dumps(row), flush=True)
    if not a.json:
        _print(rows, a)


def _print(rows: list[dict], a) -> None:
    if a.json:
        for r in rows:
            print(json.dumps(r))
        return
    print(f"machine: {describe()}  device: {a.device}")
    print(f"{'gl':<7} {'scene':<8} {'triangles':>9} {'res':>5} {'views':>5} {'gl ms/view':>11} {'torch ms/view':>14} "
          f"{'ratio':>6} {'gl kept':>8} {'ratio kept':>10}")
    for r in rows:
        print(f"{r['gl']:<7} {r['scene']:<8} {r['triangles']:>9} {r['res']:>5} {r['views']:>5} {r['gl_ms']:>11.2f} "
              f"{(r['torch_ms'] or float('nan')):>14.1f} {(r['ratio'] or float('nan')):>6.1f} "
              f"{r['gl_kept_ms']:>8.2f} {(r['ratio_kept'] or float('nan')):>10.1f}")


if __name__ == "__main__":
    main()
