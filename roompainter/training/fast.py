"""Distil a few-step student of the demo model (`--model demo-fast`): consistency distillation, guidance included.

    python -m roompainter.training fast --base demo --out runs/demo-fast --seed 0
                                        [--bedrooms 6] [--kitchens 2] [--trajectories 320] [--steps 900]
                                        [--minutes 30]

The student is a copy of the base's UNet that maps a point x_t of the teacher's sampling trajectory straight to
where that trajectory ends: the consistency function of Song et al. 2023, f(x_t, t) = x_0 of the ODE through x_t.
Consistency distillation learns f by bootstrapping from one teacher step at a time; here the student's grid is
only 4 timesteps, so the teacher's whole trajectory is cheap enough to integrate, and f is fitted to it directly:

1. data/: the training views of random bedrooms and kitchens (the base's own training generator, data.py);
2. trajectories.npz: the teacher (the base with its profile's guidance, 5 -> 3.5, both guidance halves) samples
   --trajectories views with DDIM over the 20-step trailing grid (999, 949, ..., 49), which holds the student's
   4 timesteps (STUDENT_T: 999, 749, 499, 249); the latents at those 4 and the final x0 are kept;
3. the student: the base UNet fine-tuned (AdamW, cosine) so that its x0 at (x_t, t) is the trajectory's end, on
   the conditional half only (guidance is distilled in: the student runs at guidance 0, one evaluation a view
   and step); the base's ControlNet, text encoders and VAE are used as they are and frozen;
4. model/: unet/ (safetensors) with roompainter.json naming the base and the student's profile (the sampler, its
   steps and guidance), and training.json; `load_models` puts the UNet into the base (diffusion/models.py).

Seeded like the other training commands and resumable from --out (each stage, and the fit's checkpoints).
"""
from __future__ import annotations

import argparse
import copy
import json
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

from ..diffusion.denoiser import Denoiser
from ..diffusion.models import load_models
from ..diffusion.samplers import GridSampler
from ..errors import InputError
from ..files import atomic_npz, atomic_write
from .train import (_log, bedrooms_and_kitchens, command_parser, cosine_lr, fit_steps, optimise, record, run_command,
                    say_saved, training_folder)

# The student's grid (euler-trailing's at 4 steps) and the teacher's (trailing at 20 steps, which holds it).
STUDENT_T = (999, 749, 499, 249)
TEACHER_STEPS = 20
DEFAULTS = dict(bedrooms=6, kitchens=2, trajectories=320, teacher_batch=16, steps=900, batch=16, lr=1e-4,
                warmup=50, ckpt_every=100, guidance_start=5.0, guidance_end=3.5)
FIXED = ("seed", "bedrooms", "kitchens", "trajectories", "base")
COUNTS = ("bedrooms", "kitchens", "trajectories", "steps", "batch", "ckpt_every")     # the settings with flags
# The student's profile: the base's, with the sampler it was distilled for: TCD's step (gamma 0.3, its recipe)
# on the trailing 4-step grid, guidance 0 (distilled in), and the shared noise texture, which measured a little
# better than view noise on the sample room (benchmarks/notes/results-0.4.0.md, "Fast sampling"). RESULTS.md
# "fast" measures the rest against the student with the demo's profile: the paper's one-band merge
# (the demo's two-band merge sharpens detail the 4-step student does not draw, at 3x the merge's cost), and one
# view from below for pieces with an exposed underside (a table top), which no rig of the paper sees.
PROFILE = {"sampler.kind": "tcd", "sampler.steps": 4, "sampler.guidance_start": 0.0, "sampler.guidance_end": 0.0,
           "sampler.noise": "texture", "texture.detail_exponent": 0.0, "rigs.furniture.underside_views": 1}


def teacher_trajectories(out: Path, models, data: dict, p: dict, seed: int) -> dict:
    """trajectories.npz (made or read back): x (K, 4, 4, h, w) at STUDENT_T, x0 (K, 4, h, w) the trajectory's
    end, view (K,) the data view each started from."""
    f = out / "trajectories.npz"
    if f.exists():
        z = np.load(f)
        return {k: z[k] for k in z.files}
    dn = Denoiser(models, attention=False)
    ddim = GridSampler("euler-trailing", TEACHER_STEPS)
    ts = [int(t) for t in ddim.timesteps]
    if not set(STUDENT_T) <= set(ts):
        raise InputError(f"the teacher's grid {ts} does not hold the student's {STUDENT_T}")
    gen = torch.Generator().manual_seed(seed + 21)
    n = len(data["prompts"])
    k = p["trajectories"]
    views = torch.randperm(n, generator=gen)[:k]
    res = int(data["control"].shape[-1])
    xs, x0s = [], []
    for a in range(0, k, p["teacher_batch"]):
        idx = views[a:a + p["teacher_batch"]]
        ctrl = torch.from_numpy(data["control"][idx.numpy()]).float()[:, None].expand(-1, 3, -1, -1) / 255
        emb = dn.encode_prompts([data["prompts"][i] for i in idx.tolist()])
        x = torch.randn((len(idx), 4, res // 8, res // 8), generator=gen)
        kept = {}
        for i, t in enumerate(ts):
            if t in STUDENT_T:
                kept[t] = x.clone()
            g = p["guidance_start"] + (p["guidance_end"] - p["guidance_start"]) * i / (len(ts) - 1)
            eps = dn.eps(x, t, emb, ctrl, g, None)
            x = ddim.step(x, ddim.predict_x0(x, eps, t), t, None)
        xs.append(torch.stack([kept[t] for t in STUDENT_T], 1))
        x0s.append(x)
        _log(f"teacher: {min(a + len(idx), k)}/{k} trajectories")
    z = {"x": torch.cat(xs).numpy(), "x0": torch.cat(x0s).numpy(), "view": views.numpy()}
    atomic_npz(f, **z)
    return z


def train_student(out: Path, models, data: dict, traj: dict, p: dict, seed: int, deadline: float):
    """Fit the student UNet (a copy of the base's) to the trajectories; returns (student, steps, stopped)."""
    student = copy.deepcopy(models.unet).train().requires_grad_(True)
    cn = models.controlnet.eval().requires_grad_(False)
    dn = Denoiser(models, attention=False)
    opt = torch.optim.AdamW(student.parameters(), lr=p["lr"], weight_decay=0.0)
    gen = torch.Generator().manual_seed(seed + 23)
    abar = dn.alpha_bars.float()
    x_all, x0_all = torch.from_numpy(traj["x"]), torch.from_numpy(traj["x0"])
    views = traj["view"]
    prompts = [data["prompts"][i] for i in views]
    ctrl_all = data["control"][views]
    res = int(ctrl_all.shape[-1])
    emb_cache = {}

    def embed(texts):
        for s in texts:
            if s not in emb_cache:
                e = dn.encode_prompts([s])
                emb_cache[s] = (e.hidden, e.pooled)
        return torch.cat([emb_cache[s][0] for s in texts]), torch.cat([emb_cache[s][1] for s in texts])

    def one(step):
        b = p["batch"]
        idx = torch.randint(len(views), (b,), generator=gen)
        j = torch.randint(len(STUDENT_T), (b,), generator=gen)
        t = torch.tensor(STUDENT_T)[j]
        xt = x_all[idx, j]
        target = x0_all[idx]
        hidden, pooled = embed([prompts[i] for i in idx.tolist()])
        c = torch.from_numpy(ctrl_all[idx.numpy()]).float()[:, None].expand(-1, 3, -1, -1) / 255
        added = {"text_embeds": pooled, "time_ids": torch.tensor([[res, res, 0, 0, res, res]],
                                                                  dtype=xt.dtype).expand(b, -1)}
        with torch.no_grad():
            down, mid = cn(xt, t, encoder_hidden_states=hidden, controlnet_cond=c, added_cond_kwargs=added,
                           return_dict=False)
        v = student(xt, t, encoder_hidden_states=hidden, added_cond_kwargs=added,
                    down_block_additional_residuals=down, mid_block_additional_residual=mid, return_dict=False)[0]
        a = abar[t][:, None, None, None]
        x0 = a.sqrt() * xt - (1 - a).sqrt() * v            # the v-prediction's x0
        loss = F.mse_loss(x0, target)
        lr = cosine_lr(p, step)
        optimise(opt, student, loss, lr)
        return loss.item(), lr

    step, stopped = fit_steps("student", out / "student_ckpt.pt", out / "loss.csv", p["steps"],
                              {"student": student, "opt": opt}, gen, one, p["ckpt_every"], deadline)
    return student.eval().requires_grad_(False), step, stopped


def export(folder: Path, student, base: str, rec: dict) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    student.save_pretrained(folder / "unet")
    meta = {"family": "sdxl", "base": base, "source": "demo", "real_weights": False, "student_of": base,
            "config": dict(PROFILE)}
    atomic_write(folder / "roompainter.json", json.dumps(meta, indent=2))
    atomic_write(folder / "training.json", json.dumps(rec, indent=2))
    return folder


def build_parser() -> argparse.ArgumentParser:
    ap = command_parser("fast", __doc__, 30.0, "student", DEFAULTS, COUNTS)
    ap.add_argument("--base", default="demo", help="the teacher: demo (default) or a demo-trained folder")
    return ap


def main(argv: list[str] | None = None) -> int:
    return run_command(build_parser(), _train, argv)


def _train(a: argparse.Namespace, argv: list[str] | None) -> int:
    p = dict(DEFAULTS, **{k: getattr(a, k) for k in COUNTS})
    out, t0, deadline = training_folder(a, {"seed": a.seed, "base": a.base, **{k: p[k] for k in FIXED[1:-1]}},
                                        FIXED, ("data", "trajectories.npz", "student_ckpt.pt"))
    models = load_models(a.base, "cpu", "fp32")
    if models.prediction_type != "v_prediction":
        raise InputError(f"--base {a.base}: the student is fitted through a v-prediction UNet (the demo model's)")
    data = bedrooms_and_kitchens(out, a.seed, p["bedrooms"], p["kitchens"], models.native_res)
    _log(f"data: {len(data['prompts'])} views")
    traj = teacher_trajectories(out, models, data, p, a.seed)
    student, step, stopped = train_student(out, models, data, traj, p, a.seed, deadline)
    rec = record("fast", a, argv, out, p, t0, len(data["prompts"]), step, stopped,
                 student_t=list(STUDENT_T), teacher_steps=TEACHER_STEPS)
    folder = export(Path(a.model_dir) if a.model_dir else out / "model", student, a.base, rec)
    say_saved(folder, rec, a, f"step {p['steps']}")
    return 0
