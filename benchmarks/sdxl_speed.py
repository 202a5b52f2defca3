"""The full-size SDXL architecture (random weights) timed at the paper's settings and at sdxl-fast's: seconds per NFE
(one view, one guidance half, ControlNet included), the VAE's decode + encode of an integration step, and the
sample room's time projected from them (its rigs' views x steps x halves, plus the integration steps), with the
peak GPU memory. For a machine with a GPU (benchmarks/gpu_checks.sh runs it); `--model tiny --res 64` checks the
script on a CPU.

    python benchmarks/sdxl_speed.py [--model sdxl-random] [--res 1024] [--views 9] [--dtype bf16] [--json]

The sdxl-fast row fuses a random LoRA of the TCD layout (diffusion/lora.py random_lora, rank 64) into the UNet
first, so its time includes nothing a real LoRA would not cost: fused, it is the plain UNet.
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import torch
from safetensors.torch import save_file

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report import describe  # noqa: E402

from roompainter.config import Config  # noqa: E402
from roompainter.diffusion.denoiser import Denoiser  # noqa: E402
from roompainter.diffusion.lora import random_lora  # noqa: E402
from roompainter.diffusion.models import load_models  # noqa: E402
from roompainter.diffusion.samplers import timesteps_for  # noqa: E402
from roompainter.sampling.schedule import step_plan  # noqa: E402

# The sample room's rigs: stage 1's 6 views, the room frame's 12, and 7 pieces of 9 views.
RIGS = [6, 12] + [9] * 7


def sync(dev):
    if dev.type == "cuda":
        torch.cuda.synchronize()


def time_eps(dn: Denoiser, n: int, res: int, guidance: float, repeats: int = 2) -> float:
    """Seconds per NFE of one guided (or unguided) step of n views."""
    dev = dn.device
    x = torch.randn(n, 4, res // 8, res // 8, device=dev)
    ctrl = torch.rand(n, 3, res, res, device=dev)
    emb = dn.encode_prompts(["A Chinese style bedroom"] * n)
    related = [[j for j in range(n) if j != i] for i in range(n)]
    dn.eps(x, 500, emb, ctrl, guidance, related)            # warm-up
    sync(dev)
    nfe0, t0 = dn.nfe, time.perf_counter()
    for _ in range(repeats):
        dn.eps(x, 500, emb, ctrl, guidance, related)
    sync(dev)
    return (time.perf_counter() - t0) / (dn.nfe - nfe0)


def time_vae(dn: Denoiser, n: int, res: int) -> float:
    dev = dn.device
    z = torch.randn(n, 4, res // 8, res // 8, device=dev)
    dn.encode(dn.decode(z))
    sync(dev)
    t0 = time.perf_counter()
    dn.encode(dn.decode(z))
    sync(dev)
    return time.perf_counter() - t0


def project(cfg: Config, per_nfe: float, vae_per_view: float) -> tuple[int, float]:
    """(NFE, seconds) of the sample room at cfg's sampler: every rig's views x steps x halves, and a decode +
    encode of its views at each integration step."""
    s = cfg.sampler
    ts = timesteps_for(s.kind, s.steps, s.train_timesteps, s.original_steps)
    nfe, secs = 0, 0.0
    for i, views in enumerate(RIGS):
        steps = step_plan(ts, s, cfg.texture, "mvis" if i == 0 else "mvrs")
        for st in steps:
            halves = 2 if st.guidance > 1 else 1
            nfe += views * halves
            secs += views * halves * per_nfe + (views * vae_per_view if st.integrate else 0.0)
    return nfe, secs


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default="sdxl-random")
    ap.add_argument("--res", type=int, default=1024)
    ap.add_argument("--views", type=int, default=9)
    ap.add_argument("--dtype", default="bf16")
    ap.add_argument("--device", default="auto")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    m = load_models(a.model, a.device, a.dtype)
    dev = m.device
    if dev.type == "cuda":
        torch.cuda.reset_peak_memory_stats()
    rows = {}
    dn = Denoiser(m, chunk=a.views)
    paper = Config()
    rows["paper"] = {"per_nfe_s": time_eps(dn, a.views, a.res, 7.0), "vae_s": time_vae(dn, a.views, a.res)}
    unet_for_layout = m.unet
    del dn, m                                   # one copy of the weights at a time
    if dev.type == "cuda":
        torch.cuda.empty_cache()
    with tempfile.TemporaryDirectory() as d:
        f = Path(d) / "tcd_layout.safetensors"
        save_file(random_lora(unet_for_layout, rank=64, seed=1), str(f))
        del unet_for_layout
        t0 = time.perf_counter()
        m = load_models(a.model, a.device, a.dtype, lora=str(f))
        fuse_s = time.perf_counter() - t0
    dn = Denoiser(m, chunk=a.views)
    fast = Config()
    fast.apply_profile({"sampler.kind": "tcd", "sampler.steps": 4, "sampler.guidance_start": 0.0,
                        "sampler.guidance_end": 0.0})
    rows["sdxl-fast"] = {"per_nfe_s": time_eps(dn, a.views, a.res, 0.0), "vae_s": time_vae(dn, a.views, a.res),
                         "load_and_fuse_s": fuse_s}
    out = {"machine": describe(), "model": a.model, "res": a.res, "views": a.views, "dtype": a.dtype}
    for name, cfg in (("paper", paper), ("sdxl-fast", fast)):
        r = rows[name]
        nfe, secs = project(cfg, r["per_nfe_s"], r["vae_s"] / a.views)
        r.update({"room_nfe": nfe, "room_s": round(secs, 1), "per_nfe_s": round(r["per_nfe_s"], 4),
                  "vae_s": round(r["vae_s"], 3)})
        out[name] = r
    out["peak_gpu_gib"] = round(torch.cuda.max_memory_allocated() / 2**30, 2) if dev.type == "cuda" else None
    print(json.dumps(out) if a.json else json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
