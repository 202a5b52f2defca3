"""Loading + unwrapping: the sample room and synthetic furnished rooms of 10k to 1M triangles in 30 pieces,
cold (empty atlas cache) and warm (cached), with the peak memory of each. Target on 2 cores: 300k triangles
in 30 pieces <= 60 s cold and <= 2 s warm.

    python benchmarks/load_bench.py [--sizes 10000,100000,300000,1000000] [--uvs] [--json]

Each scene is written to a GLB first (so loading parses a real file) and measured in a fresh process, whose
peak resident memory (ru_maxrss) is reported, with that of the largest unwrapping worker process. The pieces
are closed tori without UVs, so every one goes through xatlas; `--uvs` measures the same scenes with clean UVs
of their own (kept by atlas.uvs = auto, so nothing is unwrapped).
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report import describe  # noqa: E402

PIECES = 30


def make_scene(triangles: int, path: Path, uvs: bool) -> int:
    """A 10 x 10 x 3 m room (its frame a box) with PIECES tori sharing `triangles`; returns the triangle count."""
    import numpy as np
    import trimesh

    scene = trimesh.Scene()
    frame = trimesh.creation.box((10, 3, 10))
    frame.apply_translation((0, 1.5, 0))
    scene.add_geometry(frame, node_name="Floor_walls", geom_name="Floor_walls")
    per = max(triangles // PIECES, 8)
    minor = max(int(np.sqrt(per / 8)), 3)
    major = max(per // (2 * minor), 3)
    for k in range(PIECES):
        t = _torus(0.3, 0.1, major, minor, uvs)
        t.apply_translation((-4 + 1.6 * (k % 6), 0.5 + 0.4 * (k // 6), -4 + 1.6 * (k // 6)))
        scene.add_geometry(t, node_name=f"piece_{k:02d}", geom_name=f"piece_{k:02d}")
    path.write_bytes(scene.export(file_type="glb"))
    return int(sum(len(g.faces) for g in scene.geometry.values()))


def _torus(big: float, small: float, major: int, minor: int, uvs: bool):
    """A closed torus of 2 x major x minor triangles; with `uvs`, its (around, across) angles as a clean atlas
    (the seam's vertices doubled, as a UV-mapped model has them), else welded and without UVs."""
    import numpy as np
    import trimesh

    a, b = np.meshgrid(np.linspace(0, 2 * np.pi, major + 1), np.linspace(0, 2 * np.pi, minor + 1), indexing="ij")
    v = np.stack([(big + small * np.cos(b)) * np.cos(a), small * np.sin(b), (big + small * np.cos(b)) * np.sin(a)],
                 -1).reshape(-1, 3)
    q = (np.arange(major)[:, None] * (minor + 1) + np.arange(minor)[None, :]).ravel()
    f = np.concatenate([np.stack([q, q + 1, q + minor + 2], 1), np.stack([q, q + minor + 2, q + minor + 1], 1)])
    if not uvs:
        return trimesh.Trimesh(v, f, process=True)         # merges the seam: no UVs, one closed surface
    uv = np.stack([a.ravel() / (2 * np.pi), b.ravel() / (2 * np.pi)], 1)
    return trimesh.Trimesh(v, f, visual=trimesh.visual.TextureVisuals(uv=uv), process=False)


def _measure(path: str, cache: str) -> dict:
    """In this (fresh) process: load + unwrap cold, then again warm; the peak memory."""
    import resource
    import time

    from roompainter.atlas import unwrap_scene
    from roompainter.config import AtlasConfig
    from roompainter.scene import load_scene

    cfg = AtlasConfig(cache_dir=cache)
    times = []
    for _ in range(2):
        t0 = time.perf_counter()
        scene = unwrap_scene(load_scene(None if path == "sample" else path), cfg)
        times.append(time.perf_counter() - t0)
    kept = sum(i.uvs["used"] == "kept" for i in scene.instances)
    return {"triangles": scene.triangles, "instances": len(scene), "kept_uvs": kept, "cold_s": round(times[0], 3),
            "warm_s": round(times[1], 3),
            "peak_rss_mib": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1),
            "peak_worker_rss_mib": round(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024, 1)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="10000,100000,300000,1000000")
    ap.add_argument("--uvs", action="store_true", help="pieces with clean UVs of their own (kept, not unwrapped)")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--measure", nargs=2, help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.measure:
        print(json.dumps(_measure(*a.measure)))
        return
    rows = []
    with tempfile.TemporaryDirectory(prefix="rp-load-") as d:
        scenes = [("sample", "sample")]
        for n in [int(x) for x in a.sizes.split(",") if x]:
            p = Path(d) / f"room_{n}.glb"
            make_scene(n, p, a.uvs)
            scenes.append((f"{n // 1000}k in {PIECES} pieces" + (" (own UVs)" if a.uvs else ""), str(p)))
        for name, path in scenes:
            cache = tempfile.mkdtemp(prefix="cache-", dir=d)
            r = subprocess.run([sys.executable, __file__, "--measure", path, cache], capture_output=True, text=True)
            if r.returncode:
                print(r.stderr, file=sys.stderr)
                raise SystemExit(f"{name}: failed")
            row = {"scene": name, **json.loads(r.stdout.strip().splitlines()[-1])}
            rows.append(row)
            if not a.json:
                print(f"{name:<28} {row['triangles']:>9,} triangles, {row['kept_uvs']}/{row['instances']} kept UVs: "
                      f"cold {row['cold_s']:.2f} s, warm {row['warm_s']:.3f} s, peak {row['peak_rss_mib']:.0f} MiB "
                      f"(largest unwrap worker {row['peak_worker_rss_mib']:.0f} MiB)",
                      flush=True)
    if a.json:
        print(json.dumps({"rows": rows, "machine": describe()}))
    else:
        print(f"[{describe()}]")


if __name__ == "__main__":
    main()
