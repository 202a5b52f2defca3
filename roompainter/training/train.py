"""Train the demo model on procedural rooms: seeded, resumable, with a progress bar and a loss log.

    python -m roompainter.training --out runs/demo-train --seed 0 [--rooms 24] [--decoder-steps 3000]
                                   [--steps 2500] [--minutes 90]

Stages, each resumable from the output folder (a rerun continues where the last one stopped):
  1. data/room_XXX.npz: the training views of each random room (data.py);
  2. the VAE: tiny's constructed x8 encoder (8 x 8 block colours, exact) with a decoder trained on top of it
     for --decoder-steps (`train_decoder`: L1, per-block detail and block-mean terms), so the latent space is
     the constructed one and the decoder puts back the detail its blur lost (a whole VAE trained here
     reconstructed worse: CHANGELOG 0.2.0); --decoder-steps 0 keeps the constructed decoder. Then the latents
     of every view and its mirror image (latents.npz), used as they come (the exported VAE has scaling factor
     1, so the sampler sees what the networks were trained on; their spread is recorded);
  3. UNet + ControlNet + both text encoders together on SDXL's noise schedule, 10% of the captions dropped to
     the zero embedding the sampler uses for an empty negative prompt, an EMA of the weights (the EMA is what
     is saved), batches drawn uniformly over all views. The target is v = sqrt(abar) eps - sqrt(1 - abar) x0,
     not SDXL's epsilon: an epsilon model this small never learned x0 at the noisiest steps, where the room's
     colours are decided (its x0 error there was above that of predicting the data mean;
     benchmarks/notes/demo_model_training.md);
  4. model/: the components in diffusers' folder layout (safetensors) with roompainter.json, loadable by
     `load_models(folder)`; loss.csv (and decoder_loss.csv) hold the loss logs and training.json the record.

Results depend only on the seed and the step counts (the data order, noise and dropout come from one
seeded generator whose state is checkpointed), up to float rounding that differs with the CPU thread count;
`--threads` is recorded. `--minutes` is a safety stop: a run that hits it saves a checkpoint and says so.
"""
from __future__ import annotations

import argparse
import copy
import csv
import json
import math
import sys
import time
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F
from tqdm import tqdm

from ..cli.common import Parser, positive_float, positive_int, run_cli
from ..diffusion import configs
from ..diffusion.configs import SCHEDULER
from ..diffusion.ddpm import alphas_cumprod
from ..diffusion.models import Models, save_models, word_tokenizer
from ..diffusion.tiny_vae import build_tiny_vae
from ..errors import InputError
from ..files import atomic_npz, atomic_write, writable_folder
from .data import room_views
from .materials import STYLES

# prediction and room_share are fixed now (CHANGELOG 0.4: --prediction and --room-share, tried and not shipped,
# were removed); they stay fixed settings, so a folder trained with other values is refused
DEFAULTS = dict(rooms=24, res=256, vae_batch=8, vae_crop=128, decoder_steps=3000,
                decoder_lr=5e-4, detail_weight=2.0, steps=2500, batch=16, room_share=0.0,
                lr=5e-4, warmup=200, ema=0.999, cfg_drop=0.1, ckpt_every=200, prediction="v_prediction")
# The trained model's profile: the config values it recommends for itself, written to its roompainter.json
# ("config"); a run takes them where the user gave nothing (Config.apply_profile). All were tuned on this model
# at 256 px and are measured against the paper's values in benchmarks/RESULTS.md ("demo"):
# - guidance 5 -> 3.5: the paper's 10 -> 7 is tuned for SDXL; here it pushes the views towards flat block colours;
# - the two-band merge (detail_exponent 32, sigma 1.5 px): keeps the fine pattern the views draw out of step;
# - the border feather (8 px): the decoded images drift in colour at their borders;
# - phase boundaries moved to the view size (reference 1024 px): a 256 px view's layout forms at smaller t.
# One is not tuned but a fact: the model learnt unlit procedural albedo, so its views hold no lighting for the
# demo PBR estimator to take out (pbr.shaded_input false). And its procedural world makes every piece, and each
# of the room's floor, walls and ceiling, one material: one roughness and metallic per part (pbr.consensus,
# measured with benchmarks/pbr_bench.py, benchmarks/notes/changelog-0.4.0.md: parts missing a target 6 -> 4 of 44
# held out, 23 -> 21 of 48 in the kitchen).
RECOMMENDED_CONFIG = {"sampler.guidance_start": 5.0, "sampler.guidance_end": 3.5, "texture.detail_exponent": 32.0,
                      "texture.detail_sigma_px": 1.5, "texture.border_feather_px": 8.0,
                      "sampler.phase_reference_res": 1024, "pbr.shaded_input": False, "pbr.consensus": "part"}


def bar(total: int, desc: str, initial: int = 0):
    """A tqdm bar; without a terminal it prints a line every 30 s (a log file stays readable)."""
    tty = sys.stderr.isatty()
    return tqdm(total=total, desc=desc, initial=initial, unit="step", mininterval=0.5 if tty else 30.0,
                ascii=not tty, dynamic_ncols=tty)


@torch.no_grad()
def ema_step(ema: torch.nn.Module, net: torch.nn.Module, step: int, decay: float) -> None:
    """One step of the weights' exponential moving average, its decay warmed up over the first steps."""
    d = min(decay, (1 + step) / (10 + step))
    for pe, pm in zip(ema.parameters(), net.parameters()):
        pe.mul_(d).add_(pm.detach(), alpha=1 - d)


def command_parser(name: str, doc: str, minutes: float, what: str, defaults: dict | None = None,
                   counts: tuple[str, ...] = ()) -> argparse.ArgumentParser:
    """The parser of training command `name` ("" for the demo model's, "pbr", "words"; `doc` its module
    docstring) with the options every one has: --out, --seed, --minutes, --threads and --model-dir; and a
    positive whole-number option for each setting in `counts` (`ckpt_every`: --ckpt-every), its default in
    `defaults`."""
    ap = Parser(prog=f"python -m roompainter.training {name}".strip(), description=doc.splitlines()[0])
    ap.add_argument("--out", required=True, help="training folder (resumable)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--minutes", type=positive_float, default=minutes, help="safety stop for the whole run")
    ap.add_argument("--threads", type=positive_int, default=2,
                    help="torch CPU threads (recorded; rounding depends on it)")
    ap.add_argument("--model-dir", default=None, help=f"where the {what} goes (default OUT/model)")
    for k in counts:
        ap.add_argument("--" + k.replace("_", "-"), type=positive_int, default=defaults[k])
    return ap


def run_command(ap: argparse.ArgumentParser, train, argv: list[str] | None) -> int:
    """A training command: `train(args, argv)` on `argv` parsed by `ap`, with the CLIs' one-line errors; an
    interrupt keeps the last checkpoint, which the same command resumes."""
    a = ap.parse_args(argv)

    def body() -> int:
        try:
            return train(a, argv)
        except KeyboardInterrupt:
            print(f"interrupted: the last checkpoint in {Path(a.out)} is kept; the same command resumes it",
                  file=sys.stderr)
            return 130

    return run_cli(body)


def training_folder(a: argparse.Namespace, want: dict, fixed: tuple[str, ...], markers: tuple[str, ...],
                    from_defaults: tuple[str, ...] = ()) -> tuple[Path, float, float]:
    """A training command's start: torch on --threads, --out made and its settings checked (`check_settings`);
    returns (the folder, the start time, the --minutes deadline), times as time.time()."""
    torch.set_num_threads(a.threads)
    out = writable_folder(a.out)
    check_settings(out, want, fixed, markers, from_defaults)
    t0 = time.time()
    return out, t0, t0 + 60 * a.minutes


def record(name: str, a: argparse.Namespace, argv: list[str] | None, out: Path, p: dict, t0: float, views: int,
           step: int, stopped: bool, **extra) -> dict:
    """training.json's record of command `name` ("" for the demo model's): the command line, seed, threads,
    settings, views, `extra`, steps done, final loss (OUT/loss.csv), whether --minutes stopped it, minutes, torch."""
    args = argv if argv is not None else sys.argv[1 + bool(name):]
    return {"command": " ".join(["python -m roompainter.training", *([name] if name else []), *args]),
            "seed": a.seed, "threads": a.threads, "params": p, "views": views, **extra, "steps_done": step,
            "final_loss": final_loss(out / "loss.csv"), "stopped_by_minutes": stopped,
            "minutes_this_session": (time.time() - t0) / 60, "torch": torch.__version__}


def say_saved(folder: Path, rec: dict, a: argparse.Namespace, before: str, log=None) -> None:
    """The command's last line: where the model went, and, where --minutes stopped it `before` something, that a
    rerun continues."""
    (log or _log)(f"saved {folder} (steps {rec['steps_done']}, final loss {rec['final_loss']})" + (
        f"; stopped by --minutes {a.minutes:g} before {before}: rerun to continue" if rec["stopped_by_minutes"]
        else ""))


def _log(msg: str) -> None:
    print(f"[train {time.strftime('%H:%M:%S')}] {msg}", file=sys.stderr, flush=True)


def save_checkpoint(obj, path: Path) -> None:
    """torch.save through a temporary file and a rename: a killed run leaves the last whole checkpoint."""
    tmp = path.with_name(path.name + ".partial")
    torch.save(obj, tmp)
    tmp.replace(path)


def fit_steps(name: str, ck: Path, logf: Path, steps: int, state: dict, gen: torch.Generator, step_fn,
              every: int, deadline: float) -> tuple[int, bool]:
    """The loop every training stage shares, resumable: load checkpoint `ck` where there is one (each of
    `state`'s modules and optimisers under its key, the generator and the step), then
    `step_fn(step) -> (loss, lr or None)` up to `steps`, with a line "step,loss[,lr]" per step in `logf`, a
    progress bar `name`, and a checkpoint every `every` steps, at the end and at `deadline`
    (time.time()). Returns (steps done, whether the deadline stopped it before `steps`)."""
    step = 0
    if ck.exists():
        s = torch.load(ck, weights_only=False)
        for k, v in state.items():
            v.load_state_dict(s[k])
        gen.set_state(s["gen"])
        step = s["step"]
    if step >= steps:
        return step, False
    log = open(logf, "a")
    pb = bar(steps, name, initial=step)
    stopped = False
    while step < steps:
        loss, lr = step_fn(step)
        step += 1
        log.write(f"{step},{loss:.5f}" + (f",{lr:.6f}\n" if lr is not None else "\n"))
        pb.set_postfix(loss=f"{loss:.4f}", refresh=False)
        pb.update(1)
        if step % every == 0 or step == steps or time.time() > deadline:
            save_checkpoint({**{k: v.state_dict() for k, v in state.items()}, "gen": gen.get_state(), "step": step}, ck)
            log.flush()
            if time.time() > deadline and step < steps:
                stopped = True
                break
    pb.close()
    log.close()
    return step, stopped


# -- 1. data ---------------------------------------------------------------------------------------------------
def room_files(out: Path, rooms: int, make, log) -> list:
    """out/data/room_XXX.npz for r < rooms, each made by `make(r)` (a dict of arrays, saved atomically; `log`
    says how long it took) unless already there: the data stage both training commands resume. Returns them
    loaded (np.load)."""
    d = out / "data"
    d.mkdir(parents=True, exist_ok=True)
    for r in range(rooms):
        f = d / f"room_{r:03d}.npz"
        if f.exists():
            continue
        t0 = time.perf_counter()
        arrays = make(r)
        atomic_npz(f, **arrays)
        log(f"data: room {r + 1}/{rooms}: {len(next(iter(arrays.values())))} views in "
            f"{time.perf_counter() - t0:.1f} s")
    return [np.load(d / f"room_{r:03d}.npz") for r in range(rooms)]


def build_data(out: Path, seed: int, rooms: int, res: int, room_type: str = "bedroom") -> dict:
    """The views of `rooms` random rooms of `room_type` (data.py room_views), made or read back (room_files)."""
    def make(r: int) -> dict:
        v = room_views(seed * 1000 + r, res, room_type=room_type)
        return dict(images=v.images, control=v.control, prompts=np.array(v.prompts), style=v.style, room=v.room)

    parts = room_files(out, rooms, make, _log)
    return {"images": np.concatenate([p["images"] for p in parts]),
            "control": np.concatenate([p["control"] for p in parts]),
            "prompts": [str(s) for p in parts for s in p["prompts"]],
            "style": np.concatenate([p["style"] for p in parts]),
            "room": np.concatenate([p["room"] for p in parts])}


def bedrooms_and_kitchens(out: Path, seed: int, bedrooms: int, kitchens: int, res: int) -> dict:
    """`build_data` of `bedrooms` bedrooms (out/bedrooms) and `kitchens` kitchens (out/kitchens), joined: the
    bedrooms' views first. "room" numbers the bedrooms 0.. and the kitchens from 10,000, so no two rooms share one."""
    beds = build_data(out / "bedrooms", seed, bedrooms, res)
    kits = build_data(out / "kitchens", seed, kitchens, res, room_type="kitchen")
    data = {k: np.concatenate([beds[k], kits[k]]) for k in ("images", "control", "style")}
    data["prompts"] = beds["prompts"] + kits["prompts"]
    data["room"] = np.concatenate([beds["room"], kits["room"] + 10_000])
    return data


# -- 2. VAE ----------------------------------------------------------------------------------------------------
def _crops(imgs: np.ndarray, n: int, c: int, gen: torch.Generator) -> torch.Tensor:
    """(n, 3, c, c) random crops in [-1, 1] of random views of (V, H, W, 3) uint8 images."""
    v, h, w, _ = imgs.shape
    c = min(c, h, w)
    idx = torch.randint(v, (n,), generator=gen)
    oy = torch.randint(h - c + 1, (n,), generator=gen)
    ox = torch.randint(w - c + 1, (n,), generator=gen)
    return torch.stack([torch.from_numpy(imgs[int(i), int(a):int(a) + c, int(b):int(b) + c])
                        for i, a, b in zip(idx, oy, ox)]).permute(0, 3, 1, 2).float() / 127.5 - 1


def _detail(t: torch.Tensor, block: int = 8) -> torch.Tensor:
    """(B, C, H, W) -> (B, C, H/block, W/block): the mean |image gradient| over each block (phase-free detail)."""
    dx = F.pad((t[..., :, 1:] - t[..., :, :-1]).abs(), (0, 1, 0, 0))
    dy = F.pad((t[..., 1:, :] - t[..., :-1, :]).abs(), (0, 0, 0, 1))
    return F.avg_pool2d(dx + dy, block)


def train_decoder(out: Path, vae, data: dict, seed: int, p: dict, deadline: float):
    """Train the decoder (and post_quant_conv) of the constructed VAE; its encoder stays the exact block mean.

    The latents are 8 x 8 block colours, so where a pattern's phase inside a block is not in them, a decoder
    trained on pixels alone learns their blur. The loss therefore adds the L1 distance between the per-block
    mean |gradient| of the reconstruction and of the image (`_detail`, which does not depend on where inside a
    block a line falls), weighted by `detail_weight`, and the L1 distance of the 8 x 8 block means (so that
    encode(decode(z)) stays z, which MVIS's decode -> merge -> encode round trips rely on). Adam over random
    crops of the views, resumable from OUT/decoder_ckpt.pt (model, optimiser and crop generator), the loss in
    OUT/decoder_loss.csv.
    """
    if p["decoder_steps"] <= 0:
        return vae
    vae.encoder.requires_grad_(False)
    vae.quant_conv.requires_grad_(False)
    n = p["decoder_steps"]

    def lr_at(step):
        # Warm-up: conv_out reads channels that all carry the constructed +SHIFT offset (tiny_vae.py), so
        # full-size first steps throw the output far off.
        return p["decoder_lr"] * min(1.0, (step + 1) / p["warmup"]) * 0.5 * (1 + math.cos(math.pi * step / n))

    opt = torch.optim.Adam(list(vae.decoder.parameters()) + list(vae.post_quant_conv.parameters()), lr=lr_at(0))
    gen = torch.Generator().manual_seed(seed + 5)

    def one(step):
        x = _crops(data["images"], p["vae_batch"], p["vae_crop"], gen)
        for g in opt.param_groups:
            g["lr"] = lr_at(step)
        with torch.no_grad():
            z = vae.encode(x).latent_dist.mean
        rec = vae.decode(z).sample
        loss = ((rec - x).abs().mean() + p["detail_weight"] * (_detail(rec) - _detail(x)).abs().mean()
                + (F.avg_pool2d(rec, 8) - F.avg_pool2d(x, 8)).abs().mean())
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        return loss.item(), None

    vae.train()
    fit_steps("decoder", out / "decoder_ckpt.pt", out / "decoder_loss.csv", n, {"model": vae, "opt": opt}, gen, one,
              p["ckpt_every"], deadline)
    return vae.eval()


def train_vae(out: Path, data: dict, seed: int, p: dict, deadline: float):
    """The constructed x8 VAE (tiny_vae.py) with its decoder trained on top of it (train_decoder)."""
    # The constructed VAE leaves its mid-block attention's q, k, v at their random initialisation (its output
    # projection is zero, so they do not matter to it), but the decoder trains from them: seeded.
    torch.manual_seed(seed + 4)
    return train_decoder(out, build_tiny_vae(configs.TINY_VAE), data, seed, p, deadline).eval()


@torch.no_grad()
def encode_all(out: Path, vae, data: dict) -> tuple[np.ndarray, float]:
    f = out / "latents.npz"
    if f.exists():
        z = np.load(f)
        return z["latents"], float(z["scale"])
    lat = []
    for flip in (False, True):
        for a in range(0, len(data["images"]), 32):
            x = torch.from_numpy(data["images"][a:a + 32]).permute(0, 3, 1, 2).float() / 127.5 - 1
            if flip:
                x = x.flip(-1)
            lat.append(vae.encode(x).latent_dist.mean)
    z = torch.cat(lat)
    scale = float(1.0 / z.std())
    z = z.numpy().astype(np.float32)
    atomic_npz(f, latents=z, scale=scale)
    return z, scale


# -- 3. UNet + ControlNet + text encoders ----------------------------------------------------------------------
def build_networks(seed: int):
    # heavy, optional (the diffusion extra): loaded only with a model
    from diffusers import ControlNetModel, UNet2DConditionModel
    from transformers import CLIPTextConfig, CLIPTextModel, CLIPTextModelWithProjection

    torch.manual_seed(seed + 2)
    tok = word_tokenizer(configs.DEMO_WORDS)
    unet = UNet2DConditionModel(**configs.DEMO_UNET)
    cn = ControlNetModel.from_unet(unet, conditioning_embedding_out_channels=configs.TINY_CONTROLNET_EMBED)
    tcfg = CLIPTextConfig(vocab_size=len(tok), bos_token_id=512, eos_token_id=513, pad_token_id=513,
                          **configs.DEMO_TEXT)
    return tok, unet, cn, CLIPTextModel(tcfg), CLIPTextModelWithProjection(tcfg)


class _Nets(torch.nn.Module):
    def __init__(self, unet, cn, te1, te2):
        super().__init__()
        self.unet, self.cn, self.te1, self.te2 = unet, cn, te1, te2

    def text(self, ids: torch.Tensor):
        o1 = self.te1(ids, output_hidden_states=True)
        o2 = self.te2(ids, output_hidden_states=True)
        return torch.cat([o1.hidden_states[-2], o2.hidden_states[-2]], -1), o2.text_embeds

    def forward(self, x, t, ids, drop, control, res: int):
        hidden, pooled = self.text(ids)
        keep = (~drop).float()
        hidden = hidden * keep[:, None, None]
        pooled = pooled * keep[:, None]
        b = x.shape[0]
        added = {"text_embeds": pooled, "time_ids": torch.tensor([[res, res, 0, 0, res, res]],
                                                                  dtype=x.dtype).expand(b, -1)}
        down, mid = self.cn(x, t, encoder_hidden_states=hidden, controlnet_cond=control, added_cond_kwargs=added,
                            return_dict=False)
        return self.unet(x, t, encoder_hidden_states=hidden, added_cond_kwargs=added,
                         down_block_additional_residuals=down, mid_block_additional_residual=mid,
                         return_dict=False)[0]


def sdxl_alphas_cumprod() -> torch.Tensor:
    """(T,) float32 cumulative alphas of SDXL's schedule: scaled-linear betas over 1000 steps."""
    T = SCHEDULER["num_train_timesteps"]
    return alphas_cumprod(T, SCHEDULER["beta_start"], SCHEDULER["beta_end"]).float()


def noised_batch(idx: torch.Tensor, lat: torch.Tensor, ctrl: np.ndarray, abar: torch.Tensor, gen: torch.Generator,
                 v_prediction: bool):
    """One training batch of views `idx`: each mirrored at random (its latent and control together), noised at a
    random timestep. lat: (2N, 4, h, w) latents, the N views then their mirrors; ctrl: (N, H, W) uint8 depth
    controls; abar: `sdxl_alphas_cumprod`. Returns x_t (B, 4, h, w), t (B,), the control (B, 3, H, W) in [0, 1]
    and the target: v = sqrt(abar) eps - sqrt(1 - abar) x0, or eps."""
    b, n = len(idx), len(ctrl)
    flip = torch.rand(b, generator=gen) < 0.5
    z0 = lat[idx + flip.long() * n]
    c = torch.from_numpy(ctrl[idx.numpy()]).float() / 255
    c = torch.where(flip[:, None, None], c.flip(-1), c)
    c = c[:, None].expand(-1, 3, -1, -1)
    t = torch.randint(len(abar), (b,), generator=gen)
    eps = torch.randn(z0.shape, generator=gen)
    a = abar[t][:, None, None, None]
    xt = a.sqrt() * z0 + (1 - a).sqrt() * eps
    return xt, t, c, (a.sqrt() * eps - (1 - a).sqrt() * z0 if v_prediction else eps)


def cosine_lr(p: dict, step: int) -> float:
    """p["lr"] warmed up linearly over p["warmup"] steps and decayed on a half cosine over p["steps"]."""
    return p["lr"] * min(1.0, (step + 1) / p["warmup"]) * (0.5 + 0.5 * math.cos(math.pi * step / p["steps"]))


def optimise(opt: torch.optim.Optimizer, model: torch.nn.Module | None, loss: torch.Tensor, lr: float,
             clip: float = 1.0) -> None:
    """One optimiser step on `loss` at learning rate `lr`, the gradients of `model` clipped to norm `clip` (no
    clipping where `model` is None)."""
    for g in opt.param_groups:
        g["lr"] = lr
    opt.zero_grad(set_to_none=True)
    loss.backward()
    if model is not None:
        torch.nn.utils.clip_grad_norm_(model.parameters(), clip)
    opt.step()


def train_diffusion(out: Path, data: dict, latents: np.ndarray, seed: int, p: dict, deadline: float):
    tok, unet, cn, te1, te2 = build_networks(seed)
    nets = _Nets(unet, cn, te1, te2)
    ema = copy.deepcopy(nets).requires_grad_(False)
    opt = torch.optim.AdamW(nets.parameters(), lr=p["lr"], weight_decay=0.01)
    gen = torch.Generator().manual_seed(seed + 3)

    abar = sdxl_alphas_cumprod()
    ids_all = tok(data["prompts"], padding="max_length", max_length=77, truncation=True,
                  return_tensors="pt").input_ids
    n = len(data["prompts"])
    lat = torch.from_numpy(latents)
    ctrl = data["control"]
    res = int(ctrl.shape[-1])

    def one(step):
        idx = torch.randint(n, (p["batch"],), generator=gen)
        xt, t, c, target = noised_batch(idx, lat, ctrl, abar, gen, p["prediction"] == "v_prediction")
        drop = torch.rand(p["batch"], generator=gen) < p["cfg_drop"]
        pred = nets(xt, t, ids_all[idx], drop, c, res)
        loss = F.mse_loss(pred, target)
        lr = cosine_lr(p, step)
        optimise(opt, nets, loss, lr)
        ema_step(ema, nets, step, p["ema"])
        return loss.item(), lr

    nets.train()
    step, stopped = fit_steps("unet+controlnet", out / "diffusion_ckpt.pt", out / "loss.csv", p["steps"],
                              {"model": nets, "ema": ema, "opt": opt}, gen, one, p["ckpt_every"], deadline)
    return tok, ema.eval(), step, stopped


def final_loss(path: Path, last: int = 200) -> float | None:
    if not path.exists():
        return None
    rows = [r for r in csv.reader(open(path)) if r]
    vals = [float(r[1]) for r in rows[-last:]]
    return float(sum(vals) / len(vals)) if vals else None


def export(out: Path, folder: Path, tok, ema: _Nets, vae, scale: float, record: dict) -> Path:
    # The networks were trained on the VAE's latents as they come (latents.npz, unscaled), so the sampler must
    # see them the same way: scaling factor 1. `scale` (1 / their spread) is recorded, not applied.
    vae.register_to_config(scaling_factor=1.0)
    record = {**record, "latent_std": 1.0 / scale}
    m = Models("demo", "sdxl", ema.unet, ema.cn, vae, [tok, tok], [ema.te1, ema.te2], real_weights=False,
               native_res=int(record["params"]["res"]), prediction_type=record["params"]["prediction"])
    save_models(m, folder)
    meta = json.loads((folder / "roompainter.json").read_text())
    meta.update({"trained_on": "procedural rooms (roompainter.training)", "styles": list(STYLES),
                 "source": "demo", "config": dict(RECOMMENDED_CONFIG)})
    atomic_write(folder / "roompainter.json", json.dumps(meta, indent=2))
    atomic_write(folder / "training.json", json.dumps(record, indent=2))
    return folder


# The settings that decide what a training folder holds (its data, its VAE, its networks): a rerun in the same
# folder must keep them (it resumes); --steps, --minutes, --threads, --ckpt-every and --model-dir may change.
FIXED = ("seed", "rooms", "res", "decoder_steps", "batch", "prediction", "room_share")


def check_settings(out: Path, want: dict, fixed: tuple[str, ...], markers: tuple[str, ...],
                   from_defaults: tuple[str, ...] = ()) -> None:
    """Record a training folder's `fixed` settings (`want`) on its first run; refuse a rerun that changes any of
    them, and a folder that holds training files (`markers`) but no record of their settings. The refusal names a
    setting by its flag, or by its name for those in `from_defaults` (settings the command takes from its DEFAULTS,
    with no flag, so they change only with the code)."""
    def flag(k: str) -> str:
        return k if k in from_defaults else "--" + k.replace("_", "-")

    f = out / "settings.json"
    if f.exists():
        try:
            had = json.loads(f.read_text())
        except (OSError, UnicodeDecodeError, ValueError):
            raise InputError(f"{f}: damaged; use another --out") from None
        changed = [k for k in fixed if k in had and had[k] != want[k]]
        if changed:
            raise InputError(f"--out {out}: holds a training run made with other settings ("
                             + ", ".join(f"{flag(k)} {had[k]}, not {want[k]}" for k in changed)
                             + "); use another --out, or the same settings to resume it")
    elif any((out / m).exists() for m in markers):
        raise InputError(f"--out {out}: holds training files of unknown settings (no settings.json); use another "
                         f"--out")
    atomic_write(f, json.dumps(want, indent=2))


def build_parser() -> argparse.ArgumentParser:
    ap = command_parser("", __doc__, 90.0, "model", DEFAULTS, ("rooms", "batch", "res", "ckpt_every"))
    for k in ("decoder_steps", "steps"):        # checked in _train, with one message for both
        ap.add_argument("--" + k.replace("_", "-"), type=int, default=DEFAULTS[k])
    return ap


def main(argv: list[str] | None = None) -> int:
    return run_command(build_parser(), _train, argv)


def _train(a: argparse.Namespace, argv: list[str] | None) -> int:
    if a.steps < 1 or a.decoder_steps < 0:
        raise InputError("--steps must be at least 1 and --decoder-steps at least 0")
    if a.res % 8 or a.res < 64:
        raise InputError(f"--res {a.res}: must be a multiple of 8 of at least 64")
    p = dict(DEFAULTS, rooms=a.rooms, decoder_steps=a.decoder_steps, steps=a.steps,
             batch=a.batch, res=a.res, ckpt_every=a.ckpt_every)
    out, t0, deadline = training_folder(a, {"seed": a.seed, **{k: p[k] for k in FIXED if k != "seed"}}, FIXED,
                                        ("data", "diffusion_ckpt.pt"))
    data = build_data(out, a.seed, p["rooms"], p["res"])
    _log(f"data: {len(data['prompts'])} views from {p['rooms']} rooms")
    vae = train_vae(out, data, a.seed, p, deadline)
    latents, scale = encode_all(out, vae, data)
    _log(f"vae: latent scale {scale:.4f}")
    tok, ema, step, stopped = train_diffusion(out, data, latents, a.seed, p, deadline)
    rec = record("", a, argv, out, p, t0, len(data["prompts"]), step, stopped,
                 decoder_final_loss=final_loss(out / "decoder_loss.csv"))
    folder = export(out, Path(a.model_dir) if a.model_dir else out / "model", tok, ema, vae, scale, rec)
    say_saved(folder, rec, a, f"step {p['steps']}")
    return 0
