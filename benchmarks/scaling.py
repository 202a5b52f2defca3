"""How the cost of one sampling step grows with the scene and the settings.

    python benchmarks/scaling.py [--device cpu|cuda] [--model tiny] [--quick] [--no-write]

One factor at a time, from the sample room at 512² views and about 4 M texels:
  instances     the sample room's furniture repeated (8 .. 64 instances)
  triangles     the sample room subdivided (10 k .. 1 M triangles; UVs carried over from the unwrapped room)
  res           view resolution (256 .. 1024)
  texels        total texture size (1 M .. 16 M texels)
For each point it times, for the 6 views of the global rig: the G-buffers (render), building the projector
(projection), one back-projection + dynamic merge (merge), rendering the texture back (R), a VAE decode +
encode (vae) and one guided UNet + ControlNet evaluation (unet, `--model`, tiny by default). Each point runs in
its own process so that its peak memory (resident set on a CPU, CUDA allocator peak on a GPU) is its own.
Writes scaling.png beside this file and a table into RESULTS.md between the scaling markers.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report import describe, write_section  # noqa: E402

HERE = Path(__file__).resolve().parent
PARTS = ["render", "projection", "merge", "R", "vae", "unet"]
SWEEPS = {
    "instances": [8, 16, 32, 64],
    "triangles": [0.0, 0.1, 0.05, 0.026],      # max edge (m) of the subdivision; 0 = the sample room itself
    "res": [256, 512, 1024],
    "texels": [1 << 20, 1 << 22, 1 << 24],
}
QUICK = {"instances": [8, 32], "triangles": [0.0, 0.05], "res": [256, 512], "texels": [1 << 20, 1 << 22]}


# -- scenes ---------------------------------------------------------------------------------------------------
def many_instances(n: int):
    """The sample room with its 7 furniture pieces repeated, shrunk and spread over the floor, up to n instances."""
    from dataclasses import replace

    from roompainter.scene import sample_room

    base = sample_room()
    frame = [i for i in base.instances if i.is_room_frame]
    furn = [i for i in base.instances if not i.is_room_frame]
    lo, hi = base.room_bounds
    out, k = list(frame), 0
    side = int(np.ceil(np.sqrt(max(n - len(frame), 1))))
    while len(out) < n:
        src = furn[k % len(furn)]
        gx, gz = k % side, k // side
        c = src.vertices.mean(0)
        target = np.array([lo[0] + (gx + 0.5) * (hi[0] - lo[0]) / side, c[1] * 0.5,
                           lo[2] + (gz + 0.5) * (hi[2] - lo[2]) / side])
        s = 0.8 / side
        v = (src.vertices - c) * s + target
        v[:, 1] -= v[:, 1].min() - lo[1]
        out.append(replace(src, name=f"{src.name}_{k}", vertices=v.astype(np.float32)))
        k += 1
    return replace(base, instances=out, source=f"sample x{n} instances")


def subdivided(scene, max_edge: float):
    """Every triangle of an unwrapped scene split until no edge exceeds max_edge metres, UVs interpolated."""
    import trimesh
    from dataclasses import replace

    insts = []
    for inst in scene.instances:
        v, f, idx = trimesh.remesh.subdivide_to_size(inst.vertices.astype(np.float64), inst.faces,
                                                     max_edge=max_edge, max_iter=20, return_index=True)
        # New vertices lie on their source triangle: carry the UVs over by barycentric coordinates.
        tri = inst.vertices[inst.faces[idx]].astype(np.float64)       # (F', 3, 3)
        uvt = inst.uv[inst.faces[idx]].astype(np.float64)             # (F', 3, 2)
        uv = np.zeros((len(v), 2))
        for c in range(3):
            p = v[f[:, c]]
            e0, e1, e2 = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0], p - tri[:, 0]
            d00, d01, d11 = (e0 * e0).sum(1), (e0 * e1).sum(1), (e1 * e1).sum(1)
            d20, d21 = (e2 * e0).sum(1), (e2 * e1).sum(1)
            den = np.maximum(d00 * d11 - d01 * d01, 1e-20)
            b1, b2 = (d11 * d20 - d01 * d21) / den, (d00 * d21 - d01 * d20) / den
            uv[f[:, c]] = (1 - b1 - b2)[:, None] * uvt[:, 0] + b1[:, None] * uvt[:, 1] + b2[:, None] * uvt[:, 2]
        insts.append(replace(inst, vertices=v.astype(np.float32), faces=f.astype(np.int32),
                             uv=uv.astype(np.float32), normals=None))
    return replace(scene, instances=insts)


# -- one point (child process) -----------------------------------------------------------------------------
def _timed(fn, sync, repeat=3):
    fn()
    sync()
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        sync()
        ts.append(time.perf_counter() - t0)
    return 1000 * float(np.median(ts))


def point(kind: str, value: float, device: str, model: str) -> dict:
    import torch

    from roompainter.atlas import unwrap_scene
    from roompainter.batch import worker_models
    from roompainter.cameras import global_rig
    from roompainter.config import AtlasConfig, Config
    from roompainter.diffusion.denoiser import Denoiser
    from roompainter.metrics import peak_memory, reset_peak_memory
    from roompainter.render import make_rasterizer
    from roompainter.sampling.views import depth_control
    from roompainter.scene import sample_room
    from roompainter.texture import Projector

    dev = torch.device(device)
    sync = torch.cuda.synchronize if dev.type == "cuda" else (lambda: None)
    res, texels = 512, 1 << 22
    scene = many_instances(int(value)) if kind == "instances" else sample_room()
    if kind == "res":
        res = int(value)
    if kind == "texels":
        texels = int(value)
    # Texel density chosen so that the atlases total about `texels`.
    area = sum(i.area for i in scene.instances)
    tpm = float(np.sqrt(texels * 0.7 / area))
    atlas = AtlasConfig(texels_per_metre=tpm, max_size=8192, min_size=16)
    scene = unwrap_scene(scene, atlas)
    if kind == "triangles" and value > 0:
        scene = subdivided(scene, float(value))
    sizes = [int(i.texture_size or 0) for i in scene.instances]
    cfg = Config()
    cfg.model.name = model
    cams = global_rig(scene, cfg.rigs, res).cameras
    reset_peak_memory()
    rast = make_rasterizer(scene, "gl", dev)
    maps = rast.texel_maps()
    gb = rast.gbuffers(cams)
    out = {"kind": kind, "value": value, "instances": len(scene), "triangles": scene.triangles, "res": res,
           "texels": int(sum(s * s for s in sizes)), "views": len(cams)}
    ms = {"render": _timed(lambda: rast.gbuffers(cams), sync)}
    proj = None

    def build():
        nonlocal proj
        proj = Projector(gb, cams, maps, sizes, cfg.texture)
    ms["projection"] = _timed(build, sync, repeat=1)
    imgs = torch.rand((len(cams), res, res, 3), device=dev)
    tex = {}

    def merge():
        tex["t"], _ = proj.merge(imgs, 6.0)
    ms["merge"] = _timed(merge, sync)
    ms["R"] = _timed(lambda: proj.render(tex["t"]), sync)
    models, _ = worker_models(cfg, device)
    den = Denoiser(models, chunk=len(cams))
    with torch.no_grad():
        lat = den.encode(imgs)
        ms["vae"] = _timed(lambda: den.encode(den.decode(lat)), sync, repeat=1)
        emb = den.encode_prompts(["A Chinese style bedroom"] * len(cams))
        ctrl = depth_control(gb).to(dev)
        rel = global_rig(scene, cfg.rigs, res).related
        ms["unet"] = _timed(lambda: den.eps(lat, 500, emb, ctrl, 7.5, rel), sync, repeat=1)
    out["ms"] = ms
    out["peak_mem_bytes"] = peak_memory(dev)
    return out


# -- driver -------------------------------------------------------------------------------------------------
def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--model", default="tiny")
    ap.add_argument("--quick", action="store_true", help="two points per sweep")
    ap.add_argument("--no-write", action="store_true")
    ap.add_argument("--point", nargs=2, metavar=("KIND", "VALUE"), help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.point:
        print(json.dumps(point(a.point[0], float(a.point[1]), a.device, a.model)))
        return
    rows = []
    for kind, values in (QUICK if a.quick else SWEEPS).items():
        for v in values:
            r = subprocess.run([sys.executable, __file__, "--point", kind, str(v), "--device", a.device,
                                "--model", a.model], capture_output=True, text=True, env=os.environ.copy())
            if r.returncode != 0:
                print(f"{kind}={v}: failed: {r.stderr.strip().splitlines()[-1] if r.stderr.strip() else r.returncode}",
                      file=sys.stderr)
                continue
            row = json.loads(r.stdout.strip().splitlines()[-1])
            rows.append(row)
            print(f"{kind}={v}: " + ", ".join(f"{p} {row['ms'][p]:.0f} ms" for p in PARTS) +
                  f", peak {row['peak_mem_bytes'] / 2**30:.2f} GiB", file=sys.stderr)
    _plot(rows, HERE / "scaling.png")
    lines = ["### Scaling (benchmarks/scaling.py)", "",
             f"Machine: {describe()}; model `{a.model}` for vae/unet; 6 global-rig views per step; ms per step "
             f"(all 6 views), projection = building the projector (once per rig). Plot: `benchmarks/scaling.png`.", "",
             "| sweep | instances | triangles | res | texels | " + " | ".join(PARTS) + " | peak memory |",
             "|---|---|---|---|---|" + "---|" * len(PARTS) + "---|"]
    for r in rows:
        lines.append(f"| {r['kind']} | {r['instances']} | {r['triangles']:,} | {r['res']} | {r['texels']:,} | " +
                     " | ".join(f"{r['ms'][p]:.0f}" for p in PARTS) + f" | {r['peak_mem_bytes'] / 2**30:.2f} GiB |")
    text = "\n".join(lines)
    print(text)
    if not a.no_write:
        write_section("scaling", text)


def _plot(rows: list[dict], path: Path) -> None:
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed (pip install matplotlib): no plot", file=sys.stderr)
        return
    fig, axes = plt.subplots(1, 4, figsize=(18, 4.2))
    for ax, kind in zip(axes, SWEEPS):
        rs = [r for r in rows if r["kind"] == kind]
        if not rs:
            continue
        x = [r[kind] for r in rs]     # each row holds its sweep's quantity under the sweep's name
        for p in PARTS:
            ax.plot(x, [r["ms"][p] for r in rs], marker="o", label=p)
        ax2 = ax.twinx()
        ax2.plot(x, [r["peak_mem_bytes"] / 2**30 for r in rs], "k--", label="peak memory")
        ax2.set_ylabel("peak memory (GiB)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(kind)
        ax.set_ylabel("ms per step (6 views)")
        ax.set_title(f"cost vs {kind}")
    axes[0].legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


if __name__ == "__main__":
    main()
