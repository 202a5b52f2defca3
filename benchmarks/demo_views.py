"""The demo model on single views of a room it never saw: how well it predicts x0 at each noise level, and how
close a plain 20-step sample comes to the procedural image. This is where the epsilon and v-prediction demo
models differ (issue #14; RESULTS.md "demo_views").

    python benchmarks/demo_views.py [--models demo,runs/demo-eps-model] [--room 9001] [--steps 20]
                                    [--out runs/demo-views] [--no-write]

Held-out views: `room_views(ROOM)` (training used rooms seed * 1000 + 0..23), 16 of them (per style: two whole-room
views, one room-frame view, one piece). For every model:
  - x0 RMSE at t = 300, 700, 900, 950: the training views' latents noised to t, the model's x0 prediction with
    its own prompt (no guidance), RMSE in latent units over the three colour channels. "mean" is the error of
    predicting the held-out latents' mean colour everywhere, which carries no information about the view;
  - sample error: DDPM from noise with the paper's guidance (10 -> 7), no related-view attention, decoded;
    mean absolute difference to the procedural image over 16 x 16-pixel blocks (colour layout, not detail).
A contact sheet per model (rows: procedural, sampled) goes to OUT.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import describe, write_section  # noqa: E402

from roompainter.config import SamplerConfig  # noqa: E402
from roompainter.diffusion.ddpm import DDPMSchedule  # noqa: E402
from roompainter.diffusion.denoiser import Denoiser  # noqa: E402
from roompainter.diffusion.models import load_models  # noqa: E402
from roompainter.files import slug  # noqa: E402
from roompainter.imaging import save_png  # noqa: E402
from roompainter.training.data import room_views  # noqa: E402

TS = (300, 700, 900, 950)


def pick(views) -> list[int]:
    """Per style: the first two whole-room views, the first room-frame view and the first piece."""
    out = []
    for s in sorted(set(views.style.tolist())):
        ix = [i for i in range(len(views)) if views.style[i] == s]
        frame = [i for i in ix if views.prompts[i].endswith("without furniture.")]
        piece = [i for i in ix if views.prompts[i].endswith(" view")]
        whole = [i for i in ix if i not in frame and i not in piece]
        out += whole[:2] + frame[:1] + piece[:1]
    return out


@torch.no_grad()
def measure(model: str, views, idx: list[int], steps: int, seed: int) -> dict:
    m = load_models(model, device="cpu")
    den = Denoiser(m, attention=False)
    sched = DDPMSchedule.make(steps)
    img = torch.from_numpy(views.images[idx]).float() / 255
    ctrl = torch.from_numpy(views.control[idx]).float()[:, None].expand(-1, 3, -1, -1) / 255
    emb = den.encode_prompts([views.prompts[i] for i in idx])
    z0 = den.encode(img)
    g = torch.Generator().manual_seed(seed)
    row = {"model": model, "prediction": m.prediction_type}
    mean = z0[:, :3].mean((0, 2, 3), keepdim=True)
    row["x0_rmse_mean"] = float((z0[:, :3] - mean).pow(2).mean().sqrt())
    for t in TS:
        a = sched.alpha_bar(t)
        eps = torch.randn(z0.shape, generator=g)
        xt = a ** 0.5 * z0 + (1 - a) ** 0.5 * eps
        e = den.eps(xt, t, emb, ctrl, 1.0, None)
        row[f"x0_rmse_{t}"] = float((sched.predict_x0(xt, e, t) - z0)[:, :3].pow(2).mean().sqrt())
    sc = SamplerConfig()
    x = torch.randn(z0.shape, generator=g)
    n = len(sched.timesteps)
    for k, t in enumerate(sched.timesteps.tolist()):
        w = sc.guidance_start + (sc.guidance_end - sc.guidance_start) * k / max(n - 1, 1)
        x0 = sched.predict_x0(x, den.eps(x, t, emb, ctrl, w, None), t)
        x = sched.step(x, x0, t, torch.randn(x.shape, generator=g))
    out = den.decode(x)
    blk = lambda a: torch.nn.functional.avg_pool2d(a.permute(0, 3, 1, 2), 16)  # noqa: E731
    row["sample_error"] = float((blk(out) - blk(img)).abs().mean())
    row["images"] = out
    return row


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--models", default="demo", help="comma-separated model names or folders")
    ap.add_argument("--room", type=int, default=9001, help="held-out random room seed")
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default="runs/demo-views")
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args()
    torch.set_num_threads(min(torch.get_num_threads(), 2))
    views = room_views(a.room, 256)
    idx = pick(views)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    gt = views.images[idx]
    rows = []
    for model in a.models.split(","):
        r = measure(model, views, idx, a.steps, a.seed)
        sheet = np.concatenate([np.concatenate(list(gt), 1),
                                np.concatenate(list((r.pop("images").numpy() * 255).round().astype(np.uint8)), 1)])
        save_png(out / f"{slug(model)}.png", sheet)
        rows.append(r)
    text = ["### The demo model on single held-out views (benchmarks/demo_views.py)", "",
            f"Machine: {describe()}. Command `python benchmarks/demo_views.py --models {a.models} --room {a.room} "
            f"--steps {a.steps}`. {len(idx)} views of random room {a.room} (not a training room), 4 per style.", "",
            "| model | prediction | x0 RMSE t=300 | t=700 | t=900 | t=950 | predicting the mean | 20-step sample "
            "error (16 px blocks) |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        text.append(f"| {r['model']} | {r['prediction']} | " + " | ".join(f"{r[f'x0_rmse_{t}']:.3f}" for t in TS)
                    + f" | {r['x0_rmse_mean']:.3f} | {r['sample_error']:.3f} |")
    block = "\n".join(text)
    print(block)
    if not a.no_write:
        write_section("demo_views", block)


if __name__ == "__main__":
    main()
