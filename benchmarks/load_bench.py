"""Loading + unwrapping the sample room, cold (empty atlas cache) and warm (cached). Target: <= 10 s / <= 1 s.

    python benchmarks/load_bench.py [--json]
"""
from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report import describe  # noqa: E402

from roompainter.atlas import unwrap_scene  # noqa: E402
from roompainter.config import AtlasConfig  # noqa: E402
from roompainter.scene import load_scene  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    rows = []
    for rep in range(a.repeats):
        cache = tempfile.mkdtemp(prefix="rp-atlas-")
        cfg = AtlasConfig(cache_dir=cache)
        t0 = time.perf_counter()
        scene = unwrap_scene(load_scene(None), cfg)
        cold = time.perf_counter() - t0
        t0 = time.perf_counter()
        unwrap_scene(load_scene(None), cfg)
        warm = time.perf_counter() - t0
        shutil.rmtree(cache, ignore_errors=True)
        rows.append({"scene": "sample", "triangles": scene.triangles, "cold_s": round(cold, 3),
                     "warm_s": round(warm, 3)})
    best = {"scene": "sample", "triangles": rows[0]["triangles"], "cold_s": min(r["cold_s"] for r in rows),
            "warm_s": min(r["warm_s"] for r in rows), "machine": describe()}
    if a.json:
        print(json.dumps(best))
    else:
        print(f"sample room, {best['triangles']} triangles: load+unwrap cold {best['cold_s']:.3f} s (target 10), "
              f"warm {best['warm_s']:.3f} s (target 1)   [{best['machine']}]")


if __name__ == "__main__":
    main()
