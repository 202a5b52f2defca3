"""Planning at scale (issue #51): `--dry-run` of a GLB with many nodes sharing one mesh, and `--room all
--dry-run` of a 3D-FRONT house with many rooms. Both must plan in full (exit 0) in linear time.

    python benchmarks/plan_scale.py                    # 100,000 nodes and 5,000 rooms (the acceptance sizes)
    python benchmarks/plan_scale.py --nodes 4000 --rooms 500 --timeout 600

Prints, per case, the wall time of the whole command (Python start and imports included), its exit code and the
peak memory of the process, as JSON lines.
"""
from __future__ import annotations

import argparse
import json
import struct
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np


def nodes_glb(path: Path, n: int) -> Path:
    """A room (an inward box named walls) and `n` nodes on a grid that all use one box mesh (a stool)."""
    def box(ext, inward=False):
        x, y, z = (e / 2 for e in ext)
        v = np.array([[a, b, c] for a in (-x, x) for b in (0, 2 * y) for c in (-z, z)], np.float32)
        f = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1], [2, 3, 7], [2, 7, 6],
                      [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]], np.uint32)
        return v, (f[:, [0, 2, 1]] if inward else f)

    blob, views, accs, meshes = bytearray(), [], [], []
    for v, f in (box((40.0, 3.0, 40.0), inward=True), box((0.3, 0.2, 0.3))):
        prim = {}
        for key, arr, kind in (("POSITION", v, "VEC3"), ("indices", f.ravel(), "SCALAR")):
            views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": arr.nbytes})
            blob += arr.tobytes()
            acc = {"bufferView": len(views) - 1, "componentType": 5126 if kind == "VEC3" else 5125,
                   "count": len(arr), "type": kind}
            if kind == "VEC3":
                acc.update(min=arr.min(0).tolist(), max=arr.max(0).tolist())
            accs.append(acc)
            prim.setdefault("attributes", {})
            if key == "POSITION":
                prim["attributes"]["POSITION"] = len(accs) - 1
            else:
                prim["indices"] = len(accs) - 1
        meshes.append({"primitives": [prim]})
    side = int(np.ceil(np.sqrt(n)))
    nodes = [{"name": "walls", "mesh": 0}]
    nodes += [{"name": f"stool_{i}", "mesh": 1, "translation": [-19.5 + 39.0 * (i % side) / side, 0.0,
                                                                -19.5 + 39.0 * (i // side) / side]}
              for i in range(n)]
    tree = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": list(range(len(nodes)))}],
            "nodes": nodes, "meshes": meshes, "accessors": accs, "bufferViews": views,
            "buffers": [{"byteLength": len(blob)}]}
    js = json.dumps(tree).encode()
    js += b" " * (-len(js) % 4)
    body = struct.pack("<I4s", len(js), b"JSON") + js + struct.pack("<I4s", len(blob), b"BIN\0") + bytes(blob)
    path.write_bytes(struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body)
    return path


def house_json(path: Path, n: int) -> Path:
    """A 3D-FRONT house of `n` rooms in a row, each a floor, two walls and two pieces of furniture (boxes:
    no models folder)."""
    meshes, rooms = [], []
    furniture = [{"uid": "bed", "jid": "b", "title": "bed/double bed", "bbox": [[1.6, 0.5, 2.0]]},
                 {"uid": "table", "jid": "t", "title": "table/night table", "size": [0.5, 0.6, 0.4]}]
    for r in range(n):
        x = 5.0 * r
        quad = {f"floor{r}": ([x, 0, 0, x + 4, 0, 0, x + 4, 0, 4, x, 0, 4], "Floor"),
                f"wallA{r}": ([x, 0, 0, x + 4, 0, 0, x + 4, 2.6, 0, x, 2.6, 0], "WallInner"),
                f"wallB{r}": ([x, 0, 4, x, 2.6, 4, x + 4, 2.6, 4, x + 4, 0, 4], "WallInner")}
        for uid, (xyz, kind) in quad.items():
            meshes.append({"uid": uid, "type": kind, "xyz": xyz, "faces": [0, 2, 1, 0, 3, 2]})
        children = [{"ref": uid, "instanceid": f"{uid}-c"} for uid in quad]
        children += [{"ref": "bed", "instanceid": f"bed{r}", "pos": [x + 2, 0, 2]},
                     {"ref": "table", "instanceid": f"table{r}", "pos": [x + 3.5, 0, 0.5]}]
        rooms.append({"instanceid": f"Bedroom-{r}", "type": "Bedroom", "children": children})
    path.write_text(json.dumps({"mesh": meshes, "furniture": furniture, "scene": {"room": rooms}}))
    return path


# Runs the command in a process of its own and prints its peak memory, so that each case's figure is its own
# (RUSAGE_CHILDREN of this process would be the largest of all commands so far).
_PEAK = ("import resource, subprocess, sys; r = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL); "
         "print(r.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")


def timed(argv: list[str], timeout: float) -> dict:
    t0 = time.perf_counter()
    try:
        r = subprocess.run([sys.executable, "-c", _PEAK, *argv], capture_output=True, text=True, timeout=timeout)
        rc, kb = (int(x) for x in r.stdout.split()[-2:])
        err = r.stderr.strip().splitlines()[-1:] if rc else []
    except subprocess.TimeoutExpired:
        rc, kb, err = None, 0, [f"still running after {timeout:g} s (killed)"]
    return {"seconds": round(time.perf_counter() - t0, 1), "exit": rc, "peak_mb": round(kb / 1024), "error": err}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nodes", type=int, default=100_000)
    ap.add_argument("--rooms", type=int, default=5000)
    ap.add_argument("--timeout", type=float, default=600)
    a = ap.parse_args()
    cli = [sys.executable, "-m", "roompainter.cli.main", "paint"]
    with tempfile.TemporaryDirectory() as d:
        d = Path(d)
        glb = nodes_glb(d / "nodes.glb", a.nodes)
        r = timed([*cli, str(glb), "--model", "tiny", "--dry-run", "--json", "--out", str(d / "a")], a.timeout)
        print(json.dumps({"case": f"{a.nodes}-node GLB --dry-run", "file_mb": round(glb.stat().st_size / 1e6, 1),
                          **r}), flush=True)
        house = house_json(d / "house.json", a.rooms)
        r = timed([*cli, str(house), "--room", "all", "--model", "tiny", "--dry-run", "--json", "--out",
                   str(d / "b")], a.timeout)
        print(json.dumps({"case": f"{a.rooms}-room house --room all --dry-run",
                          "file_mb": round(house.stat().st_size / 1e6, 1), **r}), flush=True)


if __name__ == "__main__":
    main()
