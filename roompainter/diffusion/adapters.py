"""Image adapters: a reference image's embeddings and the decoupled cross-attention (IP-Adapter) that reads them.

    adapter = load_adapter("auto", models)      # the table's adapter for the model (SDXL: h94's; demo: packaged)
    attach(models.unet, adapter)                # attn2 layers get IP-Adapter processors (attn1 keeps its own)
    cond, neg = adapter.embed([image])          # (M, D) or (M, 257, D): one per image, and the unconditional

IP-Adapter (Ye et al. 2023) adds a second key/value projection to every cross-attention (attn2) layer of the
UNet. It reads a few tokens made from the image's embedding, beside the text's 77:
out = attn(q, k_text, v_text) + scale x attn(q, k_img, v_img). RoomPainter's related-view attention sits on
the self-attention layers (attn1), so the two coexist. Both are diffusers' own classes: the weights go in through
`UNet2DConditionModel._load_ip_adapter_weights` (what diffusers' pipelines' `load_ip_adapter` calls; RoomPainter
builds its modules itself, without a pipeline), and the UNet reads `added_cond_kwargs["image_embeds"]`.

Adapters (ADAPTERS):
- `ip-adapter_sdxl` (h94/IP-Adapter, its CLIP ViT-bigG image encoder), the SDXL default;
- `ip-adapter-plus_sdxl_vit-h` (16 tokens from the ViT-H encoder's penultimate hidden states);
- `ip-adapter_sd15` for SD 1.5;
- `demo`: trained here for the demo model (training/adapter.py): the demo VAE's encoder plus a trained pooling
  head, 4 tokens; shipped in the package (weights/demo_adapter);
- `random`: random weights of the real shapes for the model's UNet (ip-adapter_sdxl's for sdxl-random, with a
  ViT-bigG-shaped encoder), built in code, for tests and timing.

The real files come from the local Hugging Face cache, safetensors only, under the models' offline rule: where one
is missing and the hub cannot be reached, one line says how to download it.
"""
from __future__ import annotations

import contextlib
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

from ..errors import ModelError
from ..files import folder_digest
from . import configs
from .models import _hub_reachable

# The packaged demo adapter (python -m roompainter.training adapter).
DEMO_ADAPTER_FOLDER = Path(__file__).resolve().parents[1] / "weights" / "demo_adapter"
DEMO_ADAPTER_FILE = "ip_adapter.safetensors"
DEMO_ENCODER_FILE = "image_encoder.safetensors"
IP_REPO = "h94/IP-Adapter"
# The CLIP image encoders' input: 224 px, normalised with CLIP's mean and deviation (their preprocessor_config).
CLIP_SIZE = 224
CLIP_MEAN = (0.48145466, 0.4578275, 0.40821073)
CLIP_STD = (0.26862954, 0.26130258, 0.27577711)
# ViT-bigG/14 (ip-adapter_sdxl's encoder), for the random build of its shapes: CLIP's laion2B config.
VIT_BIGG = dict(hidden_size=1664, intermediate_size=8192, num_attention_heads=16, num_hidden_layers=48,
                patch_size=14, image_size=224, projection_dim=1280, hidden_act="gelu")
# A tiny CLIP vision tower for the tiny model (tests): the CLIP code path at a size that runs in milliseconds.
TINY_VISION = dict(hidden_size=32, intermediate_size=37, num_attention_heads=4, num_hidden_layers=2, patch_size=8,
                   image_size=32, projection_dim=32, hidden_act="gelu")


@dataclass(frozen=True)
class AdapterEntry:
    """One row of the adapter table.

    Attributes:
        repo, weight: the hub repository and the adapter's safetensors file in it (None: built or packaged).
        encoder: the image encoder's folder in the repository (CLIPVisionModelWithProjection).
        hidden: the adapter reads the encoder's penultimate hidden states ("plus"), not its image embedding.
        families: the model families it fits.
    """

    repo: str | None
    weight: str | None
    encoder: str | None
    hidden: bool = False
    families: tuple[str, ...] = ("sdxl",)


ADAPTERS = {
    "ip-adapter_sdxl": AdapterEntry(IP_REPO, "sdxl_models/ip-adapter_sdxl.safetensors", "sdxl_models/image_encoder"),
    "ip-adapter-plus_sdxl_vit-h": AdapterEntry(IP_REPO, "sdxl_models/ip-adapter-plus_sdxl_vit-h.safetensors",
                                               "models/image_encoder", hidden=True),
    "ip-adapter_sd15": AdapterEntry(IP_REPO, "models/ip-adapter_sd15.safetensors", "models/image_encoder",
                                    families=("sd15",)),
    "demo": AdapterEntry(None, None, None, families=("sdxl",)),
    "random": AdapterEntry(None, None, None, families=("sdxl", "sd15")),
}
NAMES = "auto, " + ", ".join(ADAPTERS)


def is_adapter_folder(name: str) -> bool:
    """Whether `name` is a folder holding a demo-kind adapter (`python -m roompainter.training adapter`'s)."""
    p = Path(name)
    return p.is_dir() and (p / DEMO_ADAPTER_FILE).is_file() and (p / "roompainter.json").is_file()


def adapter_for(name: str, model_name: str, demo: bool, real_weights: bool, family: str = "sdxl") -> str:
    """The adapter `name` means for model `model_name` (resolved, of `family`): "auto" is `demo` for the demo model
    and its fast student (`demo`: the model is demo-trained), `random` for the random builds, else
    `ip-adapter_sdxl`, or `ip-adapter_sd15` for an SD 1.5 model."""
    if name != "auto":
        if name not in ADAPTERS and not is_adapter_folder(name):
            raise ModelError(f"unknown reference adapter '{name}' (expected {NAMES}, or a folder that "
                             f"`python -m roompainter.training adapter` made)")
        return name
    if demo:
        return "demo"
    if not real_weights or model_name in ("tiny", "sdxl-random", "sd15-random"):
        return "random"
    return "ip-adapter_sd15" if family == "sd15" else "ip-adapter_sdxl"


class DemoImageEncoder(torch.nn.Module):
    """The demo adapter's image encoder: the demo VAE's encoder (frozen, the model's own; not stored here) and a
    trained pooling head over its latents: a per-latent-pixel MLP, then the mean and the maximum over the image
    (a learned bag of colours, blind to where in the view they are), then a linear map to the embedding.

    forward: (B, 4, h, w) VAE latents -> (B, embed_dim).
    """

    def __init__(self, latent_channels: int = 4, width: int = 64, embed_dim: int = 64):
        super().__init__()
        self.point = torch.nn.Sequential(torch.nn.Conv2d(latent_channels, width, 1), torch.nn.SiLU(),
                                         torch.nn.Conv2d(width, width, 1), torch.nn.SiLU())
        self.out = torch.nn.Linear(2 * width, embed_dim)
        self.config = {"latent_channels": latent_channels, "width": width, "embed_dim": embed_dim}

    def forward(self, z: torch.Tensor) -> torch.Tensor:
        f = self.point(z)
        return self.out(torch.cat([f.mean((2, 3)), f.amax((2, 3))], -1))


@dataclass
class ImageAdapter:
    """An IP-Adapter and its image encoder, ready to attach to a UNet.

    Attributes:
        name: the table's name.
        state: {"image_proj": {...}, "ip_adapter": {...}}: the adapter's tensors in h94's layout.
        encoder: CLIPVisionModelWithProjection, or DemoImageEncoder (with `vae`, the demo VAE it reads).
        kind: "clip" (the image embedding), "clip-hidden" (penultimate hidden states: "plus"), "demo".
        size: the encoder's input, pixels (square).
        tokens: image tokens per image in each attn2 layer.
        identity: what a run's fingerprint records of its weights.
    """

    name: str
    state: dict
    encoder: torch.nn.Module
    kind: str
    size: int
    tokens: int
    identity: str
    vae: object = None
    extra: dict = field(default_factory=dict)

    def release(self) -> None:
        """Drop the image encoder and the loaded tensors once the run's images are embedded and the adapter is
        attached (the UNet holds its own copy): sdxl's ViT-bigG is 3.7 GB in bf16, and sampling needs neither.
        `embed` then refuses; attaching it again works only onto the UNet it is attached to."""
        self.encoder = None
        self.state = {}

    @torch.no_grad()
    def embed(self, images: list[np.ndarray]) -> tuple[torch.Tensor, torch.Tensor]:
        """(conditional, unconditional) embeddings of M images ((H, W, 3) uint8 sRGB, any size): (M, D) for
        "clip" and "demo", (M, L, D) for "clip-hidden". The unconditional side is zeros, as diffusers' pipelines
        take it, except for "plus", whose is the encoder's hidden states of a black image."""
        enc = self.encoder
        if enc is None:
            raise RuntimeError(f"reference adapter '{self.name}': its encoder was released (ImageAdapter.release)")
        dev, dt = next(enc.parameters()).device, next(enc.parameters()).dtype
        x = torch.stack([square(torch.from_numpy(np.ascontiguousarray(im)).float() / 255, self.size)
                         for im in images]).permute(0, 3, 1, 2).to(dev)
        if self.kind == "demo":
            vae = self.vae
            z = vae.encode((x * 2 - 1).to(next(vae.parameters()).dtype)).latent_dist.mean
            cond = enc(z.to(dt) * float(vae.config.scaling_factor)).float()
            return cond, torch.zeros_like(cond)
        mean = torch.tensor(CLIP_MEAN, device=dev)[:, None, None]
        std = torch.tensor(CLIP_STD, device=dev)[:, None, None]
        pix = ((x - mean) / std).to(dt)
        if self.kind == "clip-hidden":
            cond = enc(pix, output_hidden_states=True).hidden_states[-2].float()
            neg = enc(torch.zeros_like(pix), output_hidden_states=True).hidden_states[-2].float()
            return cond, neg
        cond = enc(pix).image_embeds.float()
        return cond, torch.zeros_like(cond)


def square(img: torch.Tensor, size: int) -> torch.Tensor:
    """(H, W, 3) float image -> (size, size, 3): the centre square, resized (area filter when shrinking)."""
    h, w = img.shape[:2]
    s = min(h, w)
    y, x = (h - s) // 2, (w - s) // 2
    sq = img[y:y + s, x:x + s].permute(2, 0, 1)[None]
    mode = "area" if s > size else "bilinear"
    out = F.interpolate(sq, size=(size, size), mode=mode, **({} if mode == "area" else {"align_corners": False}))
    return out[0].permute(1, 2, 0).clamp(0, 1)


# -- h94's layout ----------------------------------------------------------------------------------------------
def split_state(flat: dict) -> dict:
    """A flat IP-Adapter file ("image_proj.proj.weight", "ip_adapter.1.to_k_ip.weight", ...) -> its two parts."""
    out = {"image_proj": {}, "ip_adapter": {}}
    for k, v in flat.items():
        part, _, rest = k.partition(".")
        if part not in out:
            raise ModelError(f"not an IP-Adapter file: key '{k}' is neither image_proj.* nor ip_adapter.*")
        out[part][rest] = v
    if not out["image_proj"] or not out["ip_adapter"]:
        raise ModelError("not an IP-Adapter file: it lacks image_proj.* or ip_adapter.* tensors")
    return out


def flat_state(state: dict) -> dict:
    """The inverse of split_state: one flat dict to save."""
    return {f"{part}.{k}": v for part in ("image_proj", "ip_adapter") for k, v in state[part].items()}


def cross_layers(unet) -> list[tuple[str, int, int]]:
    """(processor name, hidden size, key id in h94's numbering) of every cross-attention (attn2) layer of `unet`:
    h94 numbers all attention layers in the UNet's order, attn1 even and attn2 odd, as diffusers loads them."""
    cfg = unet.config
    out = []
    key = 1
    for name in unet.attn_processors:
        if name.endswith("attn1.processor"):
            continue
        if name.startswith("mid_block"):
            hidden = cfg.block_out_channels[-1]
        elif name.startswith("up_blocks"):
            hidden = list(reversed(cfg.block_out_channels))[int(name[len("up_blocks.")])]
        else:
            hidden = cfg.block_out_channels[int(name[len("down_blocks.")])]
        out.append((name, hidden, key))
        key += 2
    return out


def random_state(unet, embed_dim: int, tokens: int = 4, seed: int = 0, std: float = 0.02,
                 device: str | torch.device = "cpu", dtype: torch.dtype = torch.float32) -> dict:
    """Random IP-Adapter tensors of the real layout for `unet` (ImageProjection from `embed_dim` to `tokens`
    tokens, to_k_ip/to_v_ip for every attn2 layer), from a fixed seed. On the meta device nothing is allocated."""
    cross = unet.config.cross_attention_dim
    g = torch.Generator().manual_seed(seed)
    meta = torch.device(device).type == "meta"

    def rnd(*shape):
        if meta:
            return torch.empty(shape, device="meta", dtype=dtype)
        return (torch.randn(shape, generator=g) * std).to(device=device, dtype=dtype)

    proj = {"proj.weight": rnd(tokens * cross, embed_dim), "proj.bias": rnd(tokens * cross),
            "norm.weight": (torch.ones(cross, dtype=dtype, device=device)), "norm.bias": rnd(cross)}
    ip = {}
    for _, hidden, key in cross_layers(unet):
        ip[f"{key}.to_k_ip.weight"] = rnd(hidden, cross)
        ip[f"{key}.to_v_ip.weight"] = rnd(hidden, cross)
    return {"image_proj": proj, "ip_adapter": ip}


# -- attach and detach -----------------------------------------------------------------------------------------
def attach(unet, adapter: ImageAdapter) -> int:
    """Load `adapter` into `unet`'s attn2 layers (IP-Adapter processors) and its image projection; attn1 layers
    get the stock processor (the denoiser installs its related-view one after). Returns how many attn2 layers got
    one. Attaching the adapter already attached does nothing."""
    if getattr(unet, "_roompainter_adapter", None) == adapter.identity:
        return len(cross_layers(unet))
    detach(unet)
    n_layers = len(cross_layers(unet))
    want = {f"{key}.to_k_ip.weight" for _, _, key in cross_layers(unet)}
    missing = sorted(want - set(adapter.state["ip_adapter"]))
    if missing:
        raise ModelError(f"reference adapter '{adapter.name}' does not fit this UNet: it lacks {len(missing)} of its "
                         f"{n_layers} cross-attention layers (e.g. ip_adapter.{missing[0]})")
    first = next(unet.parameters())
    old = torch.get_default_dtype()
    try:
        # diffusers builds the processors' layers in the default dtype and casts the UNet after: built in the
        # UNet's own dtype, a bf16 SDXL skips an fp32 copy of them (1.4 GB) at the run's memory peak
        torch.set_default_dtype(first.dtype if first.dtype.is_floating_point else old)
        with torch.device("meta") if first.device.type == "meta" else contextlib.nullcontext():
            unet._load_ip_adapter_weights([adapter.state], low_cpu_mem_usage=False)
    except (RuntimeError, KeyError) as e:
        detach(unet)
        raise ModelError(f"reference adapter '{adapter.name}' does not fit this UNet "
                         f"({str(e).splitlines()[0][:200]})") from None
    finally:
        torch.set_default_dtype(old)
    unet._roompainter_adapter = adapter.identity
    return n_layers


def detach(unet) -> None:
    """Take any IP-Adapter out of `unet` (its image projection, and the attn2 processors, back to stock), so a
    model shared between runs paints without a reference as it did before one was attached."""
    # heavy, optional (the diffusion extra): loaded only with a model
    from diffusers.models.attention_processor import AttnProcessor2_0

    if getattr(unet, "encoder_hid_proj", None) is not None and unet.config.encoder_hid_dim_type == "ip_image_proj":
        unet.encoder_hid_proj = None
        unet.config.encoder_hid_dim_type = None
        unet.set_attn_processor({name: AttnProcessor2_0() for name in unet.attn_processors})
    unet._roompainter_adapter = None


def attached(unet) -> bool:
    return getattr(unet, "_roompainter_adapter", None) is not None


def set_scale(unet, scale) -> None:
    """Every IP-Adapter processor's scale: a float (one image, or several read as one set of tokens), or a list,
    one per image (masked images)."""
    for proc in unet.attn_processors.values():
        if hasattr(proc, "to_k_ip"):
            proc.scale = [scale]


# -- loading ---------------------------------------------------------------------------------------------------
def load_adapter(name: str, models, device=None) -> ImageAdapter:
    """Adapter `name` (resolved: not "auto"; a table name or an adapter folder) for `models`, on the models'
    device in their dtype."""
    if name not in ADAPTERS:
        return load_demo_adapter(models, Path(name))
    entry = ADAPTERS[name]
    if models.family not in entry.families:
        raise ModelError(f"reference adapter '{name}' is for {'/'.join(entry.families)} models, not "
                         f"{models.family} ({models.name}); use --reference-adapter auto")
    dev = device or models.device
    if name == "demo":
        return load_demo_adapter(models)
    if name == "random":
        return random_adapter(models)
    return _load_hub(name, entry, models, dev)


def load_demo_adapter(models, folder: Path | None = None) -> ImageAdapter:
    """The demo adapter (packaged, or a folder that `python -m roompainter.training adapter` made) for the demo
    model `models` (its VAE feeds the encoder)."""
    # heavy, optional (the diffusion extra): loaded only with a model
    from safetensors.torch import load_file

    folder = Path(folder or DEMO_ADAPTER_FOLDER)
    if not (folder / DEMO_ADAPTER_FILE).is_file():
        raise ModelError(f"the demo reference adapter is not in the package ({folder}); reinstall RoomPainter, or "
                         f"train it with `python -m roompainter.training adapter --out DIR`")
    meta = json.loads((folder / "roompainter.json").read_text())
    enc = DemoImageEncoder(**meta["encoder"])
    enc.load_state_dict(load_file(str(folder / DEMO_ENCODER_FILE)))
    dev, dt = models.device, models.dtype
    enc.to(device=dev, dtype=dt).eval().requires_grad_(False)
    state = split_state({k: v.to(device=dev, dtype=dt) for k, v in load_file(str(folder / DEMO_ADAPTER_FILE)).items()})
    name = "demo" if folder == DEMO_ADAPTER_FOLDER else str(folder)
    return ImageAdapter(name, state, enc, "demo", int(meta["size"]), int(meta["tokens"]),
                        f"demo-adapter@{folder_digest(folder)}", vae=models.vae, extra=meta)


def random_adapter(models, seed: int = 0) -> ImageAdapter:
    """Random weights of the real shapes for `models`' UNet, with a random CLIP image encoder: ViT-bigG's shapes
    for a full-size UNet (sdxl-random, sd15-random), a tiny tower for a small one (tiny)."""
    # heavy, optional (the diffusion extra): loaded only with a model
    from transformers import CLIPVisionConfig, CLIPVisionModelWithProjection

    unet = models.unet
    dev, dt = models.device, models.dtype
    small = unet.config.cross_attention_dim < 512
    vcfg = CLIPVisionConfig(**(TINY_VISION if small else VIT_BIGG))
    old = torch.get_default_dtype()
    state_rng = torch.random.get_rng_state()
    torch.manual_seed(seed)
    try:
        with torch.device(dev):
            torch.set_default_dtype(dt)
            enc = CLIPVisionModelWithProjection(vcfg)
    finally:
        torch.set_default_dtype(old)
        torch.random.set_rng_state(state_rng)
    enc.eval().requires_grad_(False)
    state = random_state(unet, vcfg.projection_dim, seed=seed, device=dev, dtype=dt)
    return ImageAdapter("random", state, enc, "clip", vcfg.image_size, 4, "random-adapter")


def _cached(repo: str, file: str) -> Path:
    """A hub file from the local cache, or from the hub where it answers; else the one-line missing error."""
    # optional (the diffusion extra): only to find or fetch weights
    from huggingface_hub import hf_hub_download, try_to_load_from_cache

    hit = try_to_load_from_cache(repo, file)
    if isinstance(hit, str):
        return Path(hit)
    if not _hub_reachable():
        raise missing_adapter(repo, file)
    return Path(hf_hub_download(repo, file))


def missing_adapter(repo: str, file: str) -> ModelError:
    # optional (the diffusion extra): only to find or fetch weights
    from huggingface_hub import constants

    return ModelError(f"reference adapter file '{repo}/{file}' is not in the local cache ({constants.HF_HUB_CACHE}) "
                      f"and the hub cannot be reached; download it on a connected machine with `hf download {repo} "
                      f"{file}` (and the encoder's config.json and model.safetensors beside it), then copy the cache")


def _load_hub(name: str, entry: AdapterEntry, models, dev) -> ImageAdapter:
    # heavy, optional (the diffusion extra): loaded only with a model
    from safetensors.torch import load_file
    from transformers import CLIPVisionModelWithProjection

    weight = _cached(entry.repo, entry.weight)
    _cached(entry.repo, f"{entry.encoder}/config.json")
    enc_file = _cached(entry.repo, f"{entry.encoder}/model.safetensors")
    dt = models.dtype
    state = split_state({k: v.to(device=dev, dtype=dt) for k, v in load_file(str(weight)).items()})
    try:
        enc = CLIPVisionModelWithProjection.from_pretrained(str(enc_file.parent), torch_dtype=dt,
                                                            use_safetensors=True, local_files_only=True)
    except (OSError, ValueError) as e:
        raise ModelError(f"{enc_file.parent}: cannot load the image encoder ({str(e).splitlines()[0][:200]})") from None
    enc.to(device=dev).eval().requires_grad_(False)
    tokens = int(state["image_proj"]["latents"].shape[1]) if entry.hidden else 4
    return ImageAdapter(name, state, enc, "clip-hidden" if entry.hidden else "clip", CLIP_SIZE, tokens,
                        f"{entry.repo}/{entry.weight}@{weight.parent.name}")


def adapter_identity(name: str) -> str:
    """The identity of adapter `name` (resolved) for a run's fingerprint, read without loading it."""
    if name == "demo":
        return f"demo-adapter@{folder_digest(DEMO_ADAPTER_FOLDER)}" if DEMO_ADAPTER_FOLDER.is_dir() else "demo-adapter"
    if name == "random":
        return "random-adapter"
    if name not in ADAPTERS:
        return f"demo-adapter@{folder_digest(Path(name))}"
    entry = ADAPTERS[name]
    # optional (the diffusion extra): only to find or fetch weights
    from huggingface_hub import try_to_load_from_cache

    hit = try_to_load_from_cache(entry.repo, entry.weight)
    return f"{entry.repo}/{entry.weight}@{Path(hit).parent.name if isinstance(hit, str) else 'not cached'}"


def adapter_profile(name: str) -> dict:
    """The config values adapter `name` (resolved) recommends for itself ({} for none): a demo-kind adapter's
    roompainter.json "config" (dotted keys, tuned on the demo model), applied where the user gave nothing, as a
    model's profile is."""
    if name == "demo" or is_adapter_folder(name):
        f = (DEMO_ADAPTER_FOLDER if name == "demo" else Path(name)) / "roompainter.json"
        if f.is_file():
            return dict(json.loads(f.read_text()).get("config", {}))
    return {}


def adapter_parameters(name: str, unet_config: dict | None = None) -> int | None:
    """How many parameters adapter `name` (resolved) and its image encoder hold, known without loading: the
    random build and ip-adapter_sdxl counted from their shapes on the meta device for a UNet of `unet_config`
    (default SDXL's), the demo adapter from its record; None where unknown (another hub adapter)."""
    if name == "demo" or is_adapter_folder(name):
        f = (DEMO_ADAPTER_FOLDER if name == "demo" else Path(name)) / "roompainter.json"
        return int(json.loads(f.read_text()).get("parameters", 0)) or None if f.is_file() else None
    if name not in ("random", "ip-adapter_sdxl"):
        return None
    # heavy, optional (the diffusion extra): the shapes are built on the meta device
    from diffusers import UNet2DConditionModel
    from transformers import CLIPVisionConfig, CLIPVisionModelWithProjection

    cfg = unet_config or configs.SDXL_UNET
    with torch.device("meta"):
        unet = UNet2DConditionModel(**cfg)
        vcfg = CLIPVisionConfig(**(TINY_VISION if unet.config.cross_attention_dim < 512 else VIT_BIGG))
        enc = CLIPVisionModelWithProjection(vcfg)
    state = random_state(unet, vcfg.projection_dim, device="meta")
    return sum(p.numel() for p in enc.parameters()) + sum(v.numel() for part in state.values() for v in part.values())
