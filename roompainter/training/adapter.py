"""Train the demo model's image adapter (`--reference` with the demo model): IP-Adapter on the frozen demo UNet.

    python -m roompainter.training adapter --out runs/demo-adapter --seed 0
                                           [--bedrooms 6] [--kitchens 2] [--steps 1900] [--minutes 30]

The adapter is IP-Adapter's design at the demo model's size, in h94's file layout, so the run loads it as it
loads SDXL's (diffusion/adapters.py):
- the image encoder is the demo VAE's encoder (the model's own, frozen) and a trained pooling head
  (adapters.DemoImageEncoder: a per-pixel MLP over the latents, mean and max pooled: a learned bag of colours);
- an ImageProjection turns its embedding into 4 tokens, and every cross-attention (attn2) layer of the UNet gets
  a decoupled key/value projection of them (to_k_ip, to_v_ip, started from the text's to_k, to_v, as IP-Adapter
  does).
The UNet, ControlNet, text encoders and VAE stay frozen: only the adapter trains (so the demo model is unchanged
and the adapter is small).

Data: the training views of random bedrooms and kitchens (the demo model's generator, data.py). A view's
reference is a whole-room view (the global rig's) of another room in the same style, mirrored at random, so the
adapter must carry the style from another room's picture, not copy the view. The prompt is style-free ("A Chinese
style bedroom with ..." -> "A bedroom with ...") in `free_share` of the samples and empty in `text_drop`, so the
image must carry the style; the image is dropped (zero embedding, the sampler's unconditional side) in
`image_drop`. Loss: the demo model's v-prediction MSE on SDXL's noise schedule, with `high_t_share` of the
samples drawn from the noisier timesteps (t >= `high_t`), where a view's colours are decided.

Seeded like the other training commands and resumable from --out (the data, and the fit's checkpoints).
"""
from __future__ import annotations

import argparse
import json
import re
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

from ..diffusion.adapters import (DEMO_ADAPTER_FILE, DEMO_ENCODER_FILE, DemoImageEncoder, cross_layers, detach,
                                  flat_state)
from ..diffusion.denoiser import Denoiser
from ..diffusion.models import load_models
from ..errors import InputError
from ..files import atomic_write
from .materials import STYLES
from .train import (_log, bedrooms_and_kitchens, command_parser, cosine_lr, fit_steps, optimise, record, run_command,
                    say_saved, sdxl_alphas_cumprod, training_folder)

DEFAULTS = dict(bedrooms=6, kitchens=2, steps=1900, batch=16, lr=1e-3, warmup=50, ckpt_every=100, tokens=4,
                width=64, embed_dim=64, free_share=0.8, text_drop=0.1, image_drop=0.1, high_t_share=0.5, high_t=500)
# What a rerun into the same --out may not change: the data, and the sampling of the training steps (the checkpoint
# of a run with other shares is not a step of this one).
SAMPLING = ("free_share", "text_drop", "image_drop", "high_t_share", "high_t")       # DEFAULTS only: no flags
FIXED = ("seed", "bedrooms", "kitchens", *SAMPLING, "base")
COUNTS = ("bedrooms", "kitchens", "steps", "batch", "ckpt_every")     # the settings with flags
# The adapter's profile: the config values it recommends for itself, written to its roompainter.json ("config")
# and applied where the user gave nothing (diffusion/adapters.py adapter_profile). Tuned on the demo model, on a
# validation room the benchmark does not paint (random room 920_001, references from room 920_101): style
# accuracy 0.72 at scale 1, 0.84 at 2; RESULTS.md "reference" measures scale 2 on held-out rooms. And
# instance_stage1 "none", measured on the sample room
# (RESULTS.md "reference"): the demo UNet keeps one style across a view, so a masked instance image in stage 1 moved
# every other instance by 9-29 delta E (seed to seed: 2-7); kept to the instance's rig, it moves none of them.
PROFILE: dict = {"reference.scale": 2.0, "reference.instance_stage1": "none"}


def style_free(prompt: str) -> str:
    """The prompt without its style words: "A Chinese style bedroom with ..." -> "A bedroom with ...",
    "A Japanese-style wardrobe, front view" -> "A wardrobe, front view"."""
    for s in STYLES:
        prompt = re.sub(rf"\b{re.escape(s)}[- ]style\s+", "", prompt)
    return prompt


def whole_room(prompt: str) -> bool:
    """Whether a training view is one of the global rig's (the whole room): not a piece's nor the frame's."""
    return "-style" not in prompt and "without furniture" not in prompt


class AdapterNets(torch.nn.Module):
    """What trains: the pooling head, and (attached to the UNet) the image projection and the attn2 layers'
    image keys and values."""

    def __init__(self, unet, p: dict):
        super().__init__()
        # heavy, optional (the diffusion extra): the UNet's own IP-Adapter classes
        from diffusers.models.attention_processor import IPAdapterAttnProcessor2_0

        self.encoder = DemoImageEncoder(4, p["width"], p["embed_dim"])
        cross = unet.config.cross_attention_dim
        proj = {"proj.weight": torch.randn(p["tokens"] * cross, p["embed_dim"]) * p["embed_dim"] ** -0.5,
                "proj.bias": torch.zeros(p["tokens"] * cross), "norm.weight": torch.ones(cross),
                "norm.bias": torch.zeros(cross)}
        layers = dict(unet.named_modules())
        ip = {}
        for name, _, key in cross_layers(unet):
            attn = layers[name[:-len(".processor")]]
            ip[f"{key}.to_k_ip.weight"] = attn.to_k.weight.detach().clone()
            ip[f"{key}.to_v_ip.weight"] = attn.to_v.weight.detach().clone()
        unet._load_ip_adapter_weights([{"image_proj": proj, "ip_adapter": ip}], low_cpu_mem_usage=False)
        self.proj = unet.encoder_hid_proj
        self.procs = torch.nn.ModuleList([p for p in unet.attn_processors.values()
                                          if isinstance(p, IPAdapterAttnProcessor2_0)])

    def state(self) -> dict:
        """The adapter's tensors in h94's layout (adapters.split_state's parts)."""
        proj = self.proj.image_projection_layers[0]
        image_proj = {"proj.weight": proj.image_embeds.weight, "proj.bias": proj.image_embeds.bias,
                      "norm.weight": proj.norm.weight, "norm.bias": proj.norm.bias}
        ip = {}
        for i, proc in enumerate(self.procs):
            ip[f"{2 * i + 1}.to_k_ip.weight"] = proc.to_k_ip[0].weight
            ip[f"{2 * i + 1}.to_v_ip.weight"] = proc.to_v_ip[0].weight
        return {"image_proj": {k: v.detach().contiguous() for k, v in image_proj.items()},
                "ip_adapter": {k: v.detach().contiguous() for k, v in ip.items()}}


def train_adapter(out: Path, models, data: dict, p: dict, seed: int, deadline: float):
    """Fit the adapter on the frozen demo model; returns (AdapterNets, steps, stopped)."""
    unet, cn, vae = models.unet, models.controlnet, models.vae
    for mod in (unet, cn, vae, *models.text_encoders):
        mod.eval().requires_grad_(False)
    dn = Denoiser(models, attention=False)       # for its text encoding; installed before the adapter
    nets = AdapterNets(unet, p)
    opt = torch.optim.AdamW(nets.parameters(), lr=p["lr"], weight_decay=0.0)
    gen = torch.Generator().manual_seed(seed + 31)
    abar = sdxl_alphas_cumprod()
    images, ctrl = data["images"], data["control"]
    n, res = len(images), int(ctrl.shape[-1])
    prompts = data["prompts"]
    free = [style_free(s) for s in prompts]
    style, room = data["style"], data["room"]
    with torch.no_grad():
        lat = torch.cat([vae.encode(torch.from_numpy(images[a:a + 64]).permute(0, 3, 1, 2).float() / 127.5 - 1
                                    ).latent_dist.mean for a in range(0, n, 64)]) * float(vae.config.scaling_factor)
    # reference candidates: the whole-room views, by style and room
    glob = np.array([whole_room(s) for s in prompts])
    cands = {(int(s), int(r)): np.flatnonzero(glob & (style == s) & (room == r)) for s in range(len(STYLES))
             for r in np.unique(room)}
    rooms = np.unique(room)
    emb_cache: dict[str, tuple] = {}

    def embed(texts):
        for s in texts:
            if s not in emb_cache:
                e = dn.encode_prompts([s])
                emb_cache[s] = (e.hidden, e.pooled)
        return torch.cat([emb_cache[s][0] for s in texts]), torch.cat([emb_cache[s][1] for s in texts])

    def reference_of(i: int) -> int:
        others = [r for r in rooms if r != room[i] and len(cands[(int(style[i]), int(r))])]
        r = others[int(torch.randint(len(others), (1,), generator=gen))]
        pool = cands[(int(style[i]), int(r))]
        return int(pool[int(torch.randint(len(pool), (1,), generator=gen))])

    def one(step):
        b = p["batch"]
        idx = torch.randint(n, (b,), generator=gen)
        flip = torch.rand(b, generator=gen) < 0.5
        z0 = torch.where(flip[:, None, None, None], lat[idx].flip(-1), lat[idx])
        c = torch.from_numpy(ctrl[idx.numpy()]).float() / 255
        c = torch.where(flip[:, None, None], c.flip(-1), c)[:, None].expand(-1, 3, -1, -1)
        # half the samples at the noisier half of the schedule, where a view's colours (its style) are decided
        t = torch.where(torch.rand(b, generator=gen) < p["high_t_share"],
                        torch.randint(p["high_t"], len(abar), (b,), generator=gen),
                        torch.randint(len(abar), (b,), generator=gen))
        eps = torch.randn(z0.shape, generator=gen)
        a = abar[t][:, None, None, None]
        xt = a.sqrt() * z0 + (1 - a).sqrt() * eps
        target = a.sqrt() * eps - (1 - a).sqrt() * z0
        u = torch.rand(b, generator=gen)
        texts = ["" if u[j] < p["text_drop"] else free[i] if u[j] < p["text_drop"] + p["free_share"] else prompts[i]
                 for j, i in enumerate(idx.tolist())]
        hidden, pooled = embed(texts)
        ref = torch.tensor([reference_of(i) for i in idx.tolist()])
        rflip = torch.rand(b, generator=gen) < 0.5
        zr = torch.where(rflip[:, None, None, None], lat[ref].flip(-1), lat[ref])
        keep = (torch.rand(b, generator=gen) >= p["image_drop"]).float()[:, None]
        img = nets.encoder(zr) * keep
        added = {"text_embeds": pooled, "time_ids": torch.tensor([[res, res, 0, 0, res, res]],
                                                                  dtype=xt.dtype).expand(b, -1)}
        with torch.no_grad():
            down, mid = cn(xt, t, encoder_hidden_states=hidden, controlnet_cond=c, added_cond_kwargs=added,
                           return_dict=False)
        v = unet(xt, t, encoder_hidden_states=hidden, added_cond_kwargs={**added, "image_embeds": [img[:, None]]},
                 down_block_additional_residuals=down, mid_block_additional_residual=mid, return_dict=False)[0]
        loss = F.mse_loss(v, target)
        lr = cosine_lr(p, step)
        optimise(opt, nets, loss, lr)
        return loss.item(), lr

    nets.train()
    step, stopped = fit_steps("adapter", out / "adapter_ckpt.pt", out / "loss.csv", p["steps"],
                              {"adapter": nets, "opt": opt}, gen, one, p["ckpt_every"], deadline)
    return nets.eval(), step, stopped


def export(folder: Path, nets: AdapterNets, p: dict, rec: dict) -> Path:
    # heavy, optional (the diffusion extra): safetensors writes the weights
    from safetensors.torch import save_file

    folder.mkdir(parents=True, exist_ok=True)
    state = nets.state()
    save_file(flat_state(state), str(folder / DEMO_ADAPTER_FILE))
    save_file({k: v.detach().contiguous() for k, v in nets.encoder.state_dict().items()},
              str(folder / DEMO_ENCODER_FILE))
    n = sum(v.numel() for part in state.values() for v in part.values()) + \
        sum(q.numel() for q in nets.encoder.parameters())
    meta = {"kind": "demo", "base": "demo", "encoder": nets.encoder.config, "tokens": p["tokens"], "size": 256,
            "parameters": n, "styles": list(STYLES), "config": dict(PROFILE)}
    atomic_write(folder / "roompainter.json", json.dumps(meta, indent=2))
    atomic_write(folder / "training.json", json.dumps(rec, indent=2))
    return folder


def build_parser() -> argparse.ArgumentParser:
    ap = command_parser("adapter", __doc__, 30.0, "adapter", DEFAULTS, COUNTS)
    ap.add_argument("--base", default="demo", help="the model the adapter is for: demo (default) or a "
                                                   "demo-trained folder")
    return ap


def main(argv: list[str] | None = None) -> int:
    return run_command(build_parser(), _train, argv)


def _train(a: argparse.Namespace, argv: list[str] | None) -> int:
    p = dict(DEFAULTS, **{k: getattr(a, k) for k in COUNTS})
    out, t0, deadline = training_folder(a, {"seed": a.seed, "base": a.base, **{k: p[k] for k in FIXED[1:-1]}},
                                        FIXED, ("data", "adapter_ckpt.pt"), SAMPLING)
    models = load_models(a.base, "cpu", "fp32")
    if models.prediction_type != "v_prediction" or models.family != "sdxl":
        raise InputError(f"--base {a.base}: the adapter is fitted through the demo model's v-prediction UNet")
    detach(models.unet)
    data = bedrooms_and_kitchens(out, a.seed, p["bedrooms"], p["kitchens"], models.native_res)
    _log(f"data: {len(data['prompts'])} views")
    nets, step, stopped = train_adapter(out, models, data, p, a.seed, deadline)
    rec = record("adapter", a, argv, out, p, t0, len(data["prompts"]), step, stopped)
    folder = export(Path(a.model_dir) if a.model_dir else out / "model", nets, p, rec)
    say_saved(folder, rec, a, f"step {p['steps']}")
    return 0
