"""Peak memory of atlas.uv_coverage_tiles (the overlap check of kept UVs) at a large texture size (issue #51).

    python benchmarks/uv_coverage_memory.py --size 8192

Prints the size, the triangles, the overlap found and the process's peak resident memory in MB (its baseline,
numpy and the package imported, is printed too).
"""
import argparse
import json
import resource
import time

import numpy as np
import trimesh

from roompainter import atlas


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=8192)
    a = ap.parse_args()
    base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    m = trimesh.creation.icosphere(subdivisions=5)               # 20,480 triangles, a spherical UV map
    d = m.vertices / np.linalg.norm(m.vertices, axis=1, keepdims=True)
    uv = np.stack([0.5 + np.arctan2(d[:, 0], d[:, 2]) / (2 * np.pi), 0.5 + np.arcsin(d[:, 1]) / np.pi], 1)
    t0 = time.perf_counter()
    covered = twice = 0
    for _, c in atlas.uv_coverage_tiles(uv, np.asarray(m.faces), a.size):
        covered, twice = covered + int((c >= 1).sum()), twice + int((c >= 2).sum())
    print(json.dumps({"size": a.size, "triangles": len(m.faces), "overlap": round(twice / max(covered, 1), 4),
                      "seconds": round(time.perf_counter() - t0, 1), "baseline_mb": round(base),
                      "peak_mb": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)}))


if __name__ == "__main__":
    main()
