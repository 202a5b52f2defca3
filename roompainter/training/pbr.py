"""Train the demo PBR estimator on procedural rooms: seeded, resumable, with a progress bar and a loss log.

    python -m roompainter.training pbr --out runs/pbr-train --seed 0 [--rooms 10] [--kitchens 3] [--steps 4000]
                                       [--minutes 30]

Stages, each resumable from the output folder:
  1. data/room_XXX.npz: views of random bedrooms, then of `--kitchens` random kitchens (rooms.py), in each style,
     from the rigs of both stages (a share of each rig's views), each rendered twice: unlit (the procedural albedo,
     what the demo diffusion model was trained on and paints) and shaded (`shade_views`: two or three point lights
     and an ambient term, Lambert plus a GGX specular lobe with the material's roughness, metals tinted by their
     albedo), with the per-pixel albedo, roughness and metallic of STYLE_SURFACES, and the views' geometry planes
     (normal and height: intrinsics/net.py `geometry_planes`);
  2. the network (intrinsics/net.py) on random crops: half of each batch shaded, half unlit and degraded (the
     slight blur, noise and colour drift of a decoded painting), each with its `lit` plane (1 shaded, 0 unlit) and its
     geometry planes (mirrored with the crop where it is flipped); L1 on albedo
     and roughness, binary cross-entropy on metallic, foreground pixels only. Adam with a cosine schedule and
     an EMA of the weights (what is saved);
  3. the level model (intrinsics/level.py): fitted to the trained network's estimates of the shaded views (every
     LEVEL["fit_every"]-th view), then its spread net on the same views, its smoothing and shrinkage chosen on
     views it was not fitted on; OUT/level.pt;
  4. model/: model.safetensors, level.safetensors and roompainter.json (what the estimator loads), training.json
     the record.

`--level-only` fits stage 3 alone for the estimator already in --model-dir (weights trained before the level
model existed), on OUT's data, and adds it to that folder.

Results depend only on the seed and the settings (one seeded generator, checkpointed with the model), up to
float rounding that differs with the CPU thread count.
"""
from __future__ import annotations

import argparse
import copy
import json
import math
import sys
import time
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

from ..atlas import unwrap_scene
from ..cli.common import nonnegative_int
from ..config import AtlasConfig, RigsConfig
from ..errors import InputError
from ..files import atomic_write
from ..intrinsics import level as lv
from ..intrinsics.bake import surface_set
from ..intrinsics.estimators import LEVEL_FILE, load_demo
from ..intrinsics.level import linear_to_srgb, srgb_to_linear
from ..intrinsics.net import CHANNELS, IntrinsicsNet, geometry_planes
from ..render import make_rasterizer
from ..render.texturing import TextureSet, render
from ..texture.padding import pad_textures
from .data import ROOM_TYPES, paint_scene, training_rigs
from .materials import FRAME_CLASSES, STYLES, category_class, frame_class, room_params, surface
from .train import (command_parser, cosine_lr, ema_step, fit_steps, optimise, record, room_files, run_command,
                    save_checkpoint, say_saved, training_folder)

# degrade: what the unlit views are made to look like, now always "mild" (CHANGELOG 0.4: "painting" was removed);
# a fixed setting, so a folder trained with "painting" is refused
DEFAULTS = dict(rooms=10, kitchens=3, res=256, views_per_rig=3, steps=4000, batch=8, crop=112, lr=2e-3, warmup=100,
                ema=0.998, ckpt_every=100, level_steps=3000, degrade="mild")
# the level model's stage: which views it is fitted on and which choose its smoothing (its steps: --level-steps)
LEVEL = dict(fit_every=4, choose_every=12, choose_from=1)
# The training views read the true atlases only through bilinear lookups at points on the charts, so their
# padding fills one ring of texels (pad_textures `reach`): the data come out bit for bit as with the whole
# padding (checked on the default command's 13 rooms), at about half of a room's data time.
PAD_REACH = 1
FIXED = ("seed", "rooms", "kitchens", "res", "views_per_rig", "batch", "crop", "degrade")
# given on the command line
SETTINGS = ("rooms", "res", "views_per_rig", "steps", "batch", "crop", "ckpt_every", "level_steps")


def _log(msg: str) -> None:
    print(f"[train-pbr {time.strftime('%H:%M:%S')}] {msg}", file=sys.stderr, flush=True)


# -- 1. data ---------------------------------------------------------------------------------------------------
def shade_views(albedo: torch.Tensor, rough: torch.Tensor, metal: torch.Tensor, pos: torch.Tensor,
                normal: torch.Tensor, eyes: torch.Tensor, room: tuple, gen: torch.Generator) -> torch.Tensor:
    """Shaded sRGB renders of N views from their per-pixel materials and geometry.

    albedo: (N, H, W, 3) sRGB; rough, metal: (N, H, W); pos: (N, H, W, 3) world metres; normal: (N, H, W, 3)
    unit; eyes: (N, 3) camera positions; room: (lo, hi) bounds, metres (Y up), where the lights go. Each view
    gets its own 2 or 3 point lights under the ceiling and an ambient level, from `gen`.
    """
    lo, hi = (torch.as_tensor(b, dtype=torch.float32) for b in room)
    base = srgb_to_linear(albedo)
    f0 = 0.04 * (1 - metal[..., None]) + base * metal[..., None]
    diffuse = base * (1 - metal[..., None])
    v = F.normalize(eyes[:, None, None, :] - pos, dim=-1)
    n = torch.where(((normal * v).sum(-1, keepdim=True) < 0), -normal, normal)
    nv = (n * v).sum(-1).clamp_min(1e-4)
    a2 = (rough.clamp_min(0.05) ** 2) ** 2
    k = (rough + 1) ** 2 / 8
    out = []
    for i in range(len(albedo)):
        amb = 0.15 + 0.2 * float(torch.rand((), generator=gen))
        col = amb * (diffuse[i] + 0.6 * f0[i])
        for _ in range(2 + int(torch.rand((), generator=gen) < 0.5)):
            lp = lo + (hi - lo) * torch.tensor([0.15, 0.8, 0.15]) + (hi - lo) * torch.rand(3, generator=gen) * \
                torch.tensor([0.7, 0.15, 0.7])
            power = 1.2 + 1.6 * float(torch.rand((), generator=gen))
            d = lp - pos[i]
            dist2 = (d * d).sum(-1)
            ldir = d / dist2.sqrt()[..., None].clamp_min(1e-6)
            nl = (n[i] * ldir).sum(-1).clamp_min(0)
            h = F.normalize(ldir + v[i], dim=-1)
            nh = (n[i] * h).sum(-1).clamp_min(0)
            vh = (v[i] * h).sum(-1).clamp_min(0)
            dd = a2[i] / (math.pi * (nh * nh * (a2[i] - 1) + 1) ** 2)
            fr = f0[i] + (1 - f0[i]) * ((1 - vh) ** 5)[..., None]
            g = (nl / (nl * (1 - k[i]) + k[i])) * (nv[i] / (nv[i] * (1 - k[i]) + k[i]))
            spec = fr * (dd * g / (4 * nl.clamp_min(1e-4) * nv[i]))[..., None]
            irr = (power / (1 + 0.3 * dist2) * nl)[..., None]
            col = col + irr * (diffuse[i] + math.pi * spec.clamp(max=20.0))
        out.append(linear_to_srgb(col))
    return torch.stack(out)


def room_views(seed: int, res: int, views_per_rig: int, atlas=None, room_type: str = "bedroom"
               ) -> dict[str, np.ndarray]:
    """Training views of random room `seed` of `room_type` (data.py ROOM_TYPES: bedroom or kitchen) in every
    style: up to `views_per_rig` views of each rig (the global
    rig, the room rig with the frame alone, each piece's rig with the piece alone), unlit and shaded.
    `atlas`: the AtlasConfig to unwrap with (default the config's, uncached).

    Returns uint8 arrays: albedo, shaded (V, H, W, 3) sRGB; roughness, metallic (V, H, W) x 255; geometry
    (V, H, W, 5) x 255 (intrinsics/net.py geometry_planes); mask (V, H, W) bool; style (V,) index into STYLES.
    """
    gen = torch.Generator().manual_seed(20_000 + seed)
    scene = unwrap_scene(ROOM_TYPES[room_type][0](seed), atlas or AtlasConfig(cache=False))
    rast = make_rasterizer(scene, "gl", "cpu")
    try:
        maps = rast.texel_maps()
        sizes = [int(i.texture_size or 0) for i in scene.instances]
        views = []
        for _, rig, k in training_rigs(scene, RigsConfig(), res):
            pick = torch.randperm(len(rig.cameras), generator=gen)[:views_per_rig].sort().values.tolist()
            cams = [rig.cameras[j] for j in pick]
            views.append((cams, rast.gbuffers(cams, None if k is None else [k])))
        valid = torch.cat([m.valid.reshape(-1) for m in maps])
        geo = surface_set(maps, sizes, valid, "cpu", PAD_REACH)    # padded: true_surfaces takes it as it is
        params = room_params(seed)
        keys = ("albedo", "shaded", "roughness", "metallic", "geometry", "mask", "style")
        out: dict[str, list] = {k: [] for k in keys}
        for si, style in enumerate(STYLES):
            full = true_surfaces(scene, maps, sizes, valid, style, params, geo, PAD_REACH)
            for cams, gb in views:
                img = render(full, gb, background=(0.0,) * full.channels)
                mask = gb.mask
                eyes = torch.tensor(np.array([c.eye for c in cams]), dtype=torch.float32)
                shaded = shade_views(img[..., :3], img[..., 3], img[..., 4], img[..., 5:8],
                                     F.normalize(img[..., 8:11], dim=-1), eyes, scene.room_bounds, gen)
                shaded = torch.where(mask[..., None], shaded, torch.zeros_like(shaded))
                out["albedo"].append(_u8(img[..., :3]))
                out["shaded"].append(_u8(shaded))
                out["roughness"].append(_u8(img[..., 3]))
                out["metallic"].append(_u8(img[..., 4]))
                out["geometry"].append(_u8(geometry_planes(img[..., 5:8], img[..., 8:11], mask, cams,
                                                           scene.room_bounds)))
                out["mask"].append(mask.cpu().numpy())
                out["style"].append(np.full(len(cams), si))
    finally:
        rast.release()
    return {k: np.concatenate(v) for k, v in out.items()}


def true_surfaces(scene, maps, sizes: list[int], valid: torch.Tensor, style: str, params: dict, geo,
                  reach: int | None = None):
    """The procedural truth of every instance's texels in `style` as one seam-padded 11-channel TextureSet:
    albedo RGB (sRGB), roughness, metallic, then the `geo` surface set's position (metres) and normal
    (intrinsics/bake.py surface_set, seam-padded from the same `valid`). maps: the texel maps; valid: (sum T^2,)
    bool; params: room_params; reach: the padding's (pad_textures; None pads every texel)."""
    # Only roughness and metallic need padding here: the padding fills a texel from valid texels alone, and
    # treats channels apart, so the albedo (paint_scene) and geo, padded already, would come out the same. The
    # padding is most of a training room's data time.
    rm = TextureSet(sizes, torch.cat([_surface_texels(scene, k, maps[k], style) for k in range(len(scene))]))
    rm = pad_textures(rm, valid, valid, radius=0, reach=reach)
    tex = paint_scene(scene, maps, sizes, style, params, reach)
    return TextureSet(sizes, torch.cat([tex.data, rm.data, geo.data], 1))


def _surface_texels(scene, k: int, m, style: str) -> torch.Tensor:
    """(T * T, 2) roughness and metallic of instance k's texels in `style` (room frame: by the texel's normal)."""
    nrm = m.normal.reshape(-1, 3).float()
    inst = scene.instances[k]
    if not inst.is_room_frame:
        return torch.tensor(surface(style, category_class(inst.category))).expand(len(nrm), 2).clone()
    table = torch.tensor([surface(style, c) for c in FRAME_CLASSES])
    return table[frame_class(nrm)]


def _u8(x: torch.Tensor) -> np.ndarray:
    return (x.clamp(0, 1) * 255 + 0.5).to(torch.uint8).cpu().numpy()


def build_data(out: Path, seed: int, rooms: int, res: int, views_per_rig: int, kitchens: int = 0
               ) -> dict[str, np.ndarray]:
    """The views of `rooms` bedrooms (data/room_000 on), then of `kitchens` kitchens (the files after them)."""
    def make(r: int) -> dict:
        if r < rooms:
            return room_views(training_room(seed, r), res, views_per_rig)
        return room_views(training_room(seed, r - rooms, "kitchen"), res, views_per_rig, room_type="kitchen")

    parts = room_files(out, rooms + kitchens, make, _log)
    return {k: np.concatenate([p[k] for p in parts]) for k in parts[0].files}


def training_room(seed: int, r: int, room_type: str = "bedroom") -> int:
    """The random-room seed of training room r of `room_type` (the benchmark's held-out rooms use seeds beyond
    these; the demo model's words were taught on kitchens 0 on)."""
    return (50_000 if room_type == "bedroom" else 60_000) + seed * 1000 + r


# -- 2. training -----------------------------------------------------------------------------------------------
def _degrade(x: torch.Tensor, gen: torch.Generator) -> torch.Tensor:
    """(B, 3, H, W) unlit views made to look like decoded paintings: a slight blur, per-image colour gain and
    offset, and noise, over the whole view."""
    b = x.shape[0]
    s = torch.rand(b, 1, 1, 1, generator=gen)
    blur = F.avg_pool2d(F.pad(x, (1, 1, 1, 1), mode="replicate"), 3, stride=1)
    x = x * (1 - s) + blur * s
    gain = 1 + 0.08 * (torch.rand(b, 3, 1, 1, generator=gen) * 2 - 1)
    off = 0.03 * (torch.rand(b, 3, 1, 1, generator=gen) * 2 - 1)
    noise = 0.02 * torch.rand(b, 1, 1, 1, generator=gen) * torch.randn(x.shape, generator=gen)
    return (x * gain + off + noise).clamp(0, 1)


def _batch(data: dict, idx: torch.Tensor, crop: int, gen: torch.Generator):
    n, h, w = data["mask"].shape
    c = min(crop, h, w)
    oy = torch.randint(0, h - c + 1, (len(idx),), generator=gen)
    ox = torch.randint(0, w - c + 1, (len(idx),), generator=gen)

    def cut(key):
        return torch.stack([torch.from_numpy(np.ascontiguousarray(data[key][int(i), int(a):int(a) + c,
                                                                             int(b):int(b) + c]))
                            for i, a, b in zip(idx, oy, ox)])

    alb = cut("albedo").permute(0, 3, 1, 2).float() / 255
    shaded = cut("shaded").permute(0, 3, 1, 2).float() / 255
    rough = cut("roughness").float()[:, None] / 255
    metal = cut("metallic").float()[:, None] / 255
    mask = cut("mask")[:, None].float()
    geo = cut("geometry").permute(0, 3, 1, 2).float() / 255
    lit = torch.arange(len(idx)) % 2 == 0
    x = torch.where(lit[:, None, None, None], shaded, _degrade(alb, gen))
    flip = torch.rand(len(idx), generator=gen) < 0.5
    f = flip[:, None, None, None]
    # A mirrored view mirrors its camera's right axis: the normal's right component changes sign (on the
    # foreground; the background stays 0).
    mirrored = torch.cat([torch.where(mask > 0, 1 - geo[:, :1], geo[:, :1]), geo[:, 1:]], 1)
    geo = torch.where(f, mirrored.flip(-1), geo)
    return [torch.where(f, t.flip(-1), t) for t in (x, alb, rough, metal, mask)] + [lit.float(), geo]


def loss_of(raw: torch.Tensor, x: torch.Tensor, alb, rough, metal, mask) -> torch.Tensor:
    """L1 on albedo and roughness, binary cross-entropy on the metallic logit, over the foreground `mask`."""
    m = mask.expand_as(alb)
    pa = IntrinsicsNet.decode(raw, x)[:, :3]
    pr = torch.sigmoid(raw[:, 3:4])
    la = ((pa - alb).abs() * m).sum() / m.sum().clamp_min(1)
    lr = ((pr - rough).abs() * mask).sum() / mask.sum().clamp_min(1)
    lm = (F.binary_cross_entropy_with_logits(raw[:, 4:5], metal, reduction="none") * mask).sum() \
        / mask.sum().clamp_min(1)
    return la + lr + 0.5 * lm


def train(out: Path, data: dict, seed: int, p: dict, deadline: float):
    torch.manual_seed(seed + 11)
    net = IntrinsicsNet()
    ema = copy.deepcopy(net).requires_grad_(False)
    opt = torch.optim.Adam(net.parameters(), lr=p["lr"])
    gen = torch.Generator().manual_seed(seed + 12)
    fg = torch.from_numpy(data["mask"].reshape(len(data["mask"]), -1).mean(1) > 0.02)
    usable = torch.nonzero(fg)[:, 0]

    def one(step):
        idx = usable[torch.randint(len(usable), (p["batch"],), generator=gen)]
        x, alb, rough, metal, mask, lit, geo = _batch(data, idx, p["crop"], gen)
        loss = loss_of(net.raw(x, lit, geo), x, alb, rough, metal, mask)
        lr = cosine_lr(p, step)
        optimise(opt, None, loss, lr)
        ema_step(ema, net, step, p["ema"])           # GroupNorm only: the network has no buffers to copy
        return loss.item(), lr

    net.train()
    step, stopped = fit_steps("pbr estimator", out / "pbr_ckpt.pt", out / "loss.csv", p["steps"],
                              {"model": net, "ema": ema, "opt": opt}, gen, one, p["ckpt_every"], deadline)
    return ema.eval(), step, stopped


@torch.no_grad()
def _estimates(net, data: dict, idx: np.ndarray, batch: int = 8) -> torch.Tensor:
    """The network's albedo (N, H, W, 3) sRGB of the shaded views `idx`."""
    out = []
    for i in range(0, len(idx), batch):
        j = idx[i:i + batch]
        img = torch.from_numpy(data["shaded"][j]).permute(0, 3, 1, 2).float() / 255
        geo = torch.from_numpy(data["geometry"][j]).permute(0, 3, 1, 2).float() / 255
        out.append(net(img, 1.0, geo)[:, :3].permute(0, 2, 3, 1))
    return torch.cat(out)


def fit_level(out: Path, data: dict, net, seed: int, step: int, steps: int) -> dict:
    """Stage 3: the level model of `net` (trained `step` steps), fitted `steps` steps: {"state": LevelNet state,
    "spread": its spread net's state, "sigma", "tau", "errors" (the albedo error of each candidate smoothing and
    shrinkage on the views that choose them), "uncorrected"
    (theirs without it)}. Kept in OUT/level.pt for the same step and steps, so a rerun takes it back."""
    path = out / "level.pt"
    if path.is_file():
        ck = torch.load(path, weights_only=True)
        if ck.get("step") == step and ck.get("steps") == steps and "spread" in ck:
            return ck
    n = len(data["mask"])
    fit_idx = np.arange(0, n, LEVEL["fit_every"])
    choose_idx = np.arange(LEVEL["choose_from"], n, LEVEL["choose_every"])
    if not len(choose_idx):                         # a folder of one view (tests): it chooses on what it fits
        choose_idx = fit_idx
    _log(f"level model: the network's estimates of {len(fit_idx) + len(choose_idx)} shaded views")
    t0 = time.time()

    def views(idx):
        return (_estimates(net, data, idx), torch.from_numpy(data["albedo"][idx]).float() / 255,
                torch.from_numpy(data["mask"][idx]))

    fit_views = views(fit_idx)
    lnet = lv.fit(*fit_views, seed=seed + 13, steps=steps)
    spread = lv.fit_spread(lnet, *fit_views, seed=seed + 17, steps=steps)
    del fit_views
    est, alb, mask = views(choose_idx)
    sigma, tau, errors = lv.choose(lnet, est, alb, mask, spread)
    ck = {"state": lnet.state_dict(), "spread": spread.state_dict(), "sigma": sigma, "tau": tau, "errors": errors,
          "step": step, "steps": steps, "uncorrected": float((est - alb).abs()[mask].mean()), "hidden": lv.HIDDEN}
    save_checkpoint(ck, path)
    _log(f"level model: sigma {sigma:.4f} of the view width, tau {tau}, albedo error {min(errors.values()):.4f} on "
         f"{len(choose_idx)} views it was not fitted on ({ck['uncorrected']:.4f} without it), "
         f"{time.time() - t0:.0f} s")
    return ck


def save_level(folder: Path, ck: dict, command: str = "") -> None:
    """Write stage 3's level model into an estimator folder: LEVEL_FILE and roompainter.json's "level" (with
    the `command` that fitted it, where it was fitted alone)."""
    # optional (the diffusion extra): only to read or write weights
    from safetensors.torch import save_file

    tensors = {**ck["state"], **{lv.SPREAD_PREFIX + k: v for k, v in ck["spread"].items()}}
    save_file({k: v.contiguous() for k, v in tensors.items()}, str(folder / LEVEL_FILE))
    meta = json.loads((folder / "roompainter.json").read_text())
    meta["level"] = {"hidden": ck["hidden"], "sigma": ck["sigma"], "spread": True, "tau": ck["tau"],
                     "bins": lv.BINS, "range": lv.RANGE, "eps": lv.EPS, "sigma_tau_errors": ck["errors"],
                     "uncorrected_error": ck["uncorrected"], "steps": ck["steps"],
                     **({"command": command} if command else {})}
    atomic_write(folder / "roompainter.json", json.dumps(meta, indent=2))


def train_mean(data: dict) -> dict:
    """The training views' mean roughness, metallic and albedo over their foreground pixels: the baseline the
    benchmark compares the estimator with."""
    m = data["mask"]
    return {"roughness": float(data["roughness"][m].mean() / 255), "metallic": float(data["metallic"][m].mean() / 255),
            "albedo": [float(v) for v in data["albedo"][m].mean(0) / 255]}


def export(folder: Path, ema, record: dict, mean: dict) -> Path:
    # optional (the diffusion extra): only to read or write weights
    from safetensors.torch import save_file

    folder.mkdir(parents=True, exist_ok=True)
    save_file({k: v.contiguous() for k, v in ema.state_dict().items()}, str(folder / "model.safetensors"))
    atomic_write(folder / "roompainter.json", json.dumps(
        {"kind": "pbr-estimator", "architecture": "IntrinsicsNet", "widths": list(ema.widths),
         "lit_input": ema.lit_input, "geometry_input": ema.geometry_input, "outputs": list(CHANNELS),
         "trained_on": "procedural rooms (roompainter.training pbr)", "styles": list(STYLES),
         "train_mean": mean}, indent=2))
    atomic_write(folder / "training.json", json.dumps(record, indent=2))
    return folder


def _read_record(path: Path) -> dict:
    """An earlier session's training.json (its minutes add up), {} where there is none."""
    try:
        d = json.loads(path.read_text())
    except (OSError, ValueError):
        return {}
    return d if isinstance(d, dict) else {}


def build_parser() -> argparse.ArgumentParser:
    ap = command_parser("pbr", __doc__, 30.0, "estimator", DEFAULTS, SETTINGS)
    ap.add_argument("--kitchens", type=nonnegative_int, default=DEFAULTS["kitchens"],
                    help="random kitchens to train on besides the --rooms bedrooms (their refrigerators, sinks "
                         "and ovens are the metal that bedrooms lack)")
    ap.add_argument("--level-only", action="store_true",
                    help="fit the level model alone for the estimator in --model-dir (default OUT/model), on "
                         "OUT's data, and add it there")
    return ap


def main(argv: list[str] | None = None) -> int:
    return run_command(build_parser(), _train, argv)


def _train(a: argparse.Namespace, argv: list[str] | None) -> int:
    if a.res % 8 or a.res < 64 or a.crop % 8:
        raise InputError(f"--res {a.res} and --crop {a.crop}: must be multiples of 8, --res at least 64")
    p = dict(DEFAULTS, **{k: getattr(a, k) for k in SETTINGS}, kitchens=a.kitchens)
    out, t0, deadline = training_folder(a, {"seed": a.seed, **{k: p[k] for k in FIXED if k != "seed"}}, FIXED,
                                        ("data", "pbr_ckpt.pt"))
    data = build_data(out, a.seed, p["rooms"], p["res"], p["views_per_rig"], p["kitchens"])
    _log(f"data: {len(data['mask'])} views from {p['rooms']} bedrooms and {p['kitchens']} kitchens")
    if a.level_only:
        return _level_only(a, out, data)
    ema, step, stopped = train(out, data, a.seed, p, deadline)
    # --minutes bounds the level stage's start too (it takes 2 to 3 minutes): a rerun fits it
    stopped = stopped or time.time() > deadline
    level = None if stopped else fit_level(out, data, ema, a.seed, step, p["level_steps"])
    prev = _read_record(out / "model" / "training.json") if not a.model_dir else {}
    rec = record("pbr", a, argv, out, p, t0, int(len(data["mask"])), step, stopped,
                 rooms=[training_room(a.seed, r) for r in range(p["rooms"])],
                 **({"kitchens": [training_room(a.seed, r, "kitchen") for r in range(p["kitchens"])]}
                    if p["kitchens"] else {}))
    rec["minutes_total"] = float(prev.get("minutes_total", 0.0)) + rec["minutes_this_session"]
    folder = export(Path(a.model_dir) if a.model_dir else out / "model", ema, rec, train_mean(data))
    if level is not None:
        save_level(folder, level)
    say_saved(folder, rec, a, f"step {p['steps']}" if step < p["steps"] else "the level model", _log)
    return 0


def _level_only(a: argparse.Namespace, out: Path, data: dict) -> int:
    folder = Path(a.model_dir) if a.model_dir else out / "model"
    if not (folder / "model.safetensors").is_file():
        raise InputError(f"--level-only: no estimator in {folder} (model.safetensors): give it with --model-dir")
    net = load_demo(torch.device("cpu"), folder=folder).net
    record = _read_record(folder / "training.json")
    save_level(folder, fit_level(out, data, net, a.seed, int(record.get("steps_done", 0)), a.level_steps),
               "python -m roompainter.training pbr " + " ".join(sys.argv[2:]))
    _log(f"saved the level model in {folder}")
    return 0
