"""LoRAs fused into the UNet: the distilled few-step SDXL LoRAs (`--model sdxl-fast`) and any SDXL LoRA
(`--lora PATH_OR_ID`).

    n = fuse_lora(models.unet, lora_path("tcd"), scale=1.0)    # models.lora_path: a table name, a hub id,
                                                                # "repo:file" or a local file

RoomPainter builds its modules itself (no pipeline), so a LoRA is loaded onto the UNet alone: its file is read
with diffusers' SDXL LoRA reader (which converts the kohya "lora_unet_..." layout and diffusers' older ones into
peft's), put on the UNet with `load_lora_adapter` (peft), fused into the weights with `fuse_lora` at
`model.lora_scale`, and the adapter layers dropped (`unload_lora`), so sampling runs the plain UNet at its speed.
Text-encoder layers in a file are not used (none of the distilled LoRAs has any).

`random_lora` builds a LoRA in either layout with random values for any UNet (tiny, or SDXL's on the meta
device), over the modules the published distillation scripts adapt (LORA_TARGETS): the tests fuse one into
`tiny`, and check the layout against the full SDXL UNet without allocating it.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import torch

from ..errors import ModelError

DEFAULT_FILE = "pytorch_lora_weights.safetensors"


@dataclass(frozen=True)
class LoraEntry:
    """A named LoRA: where it lives, its licence, and the settings it is distilled for (a model profile:
    Config.apply_profile's dotted keys)."""

    repo: str
    file: str
    licence: str
    profile: dict = field(default_factory=dict)


def _fast(kind: str, steps: int) -> dict:
    # The LoRAs' recipes: no guidance pass (guidance <= 1 runs the conditional half alone). The shared noise
    # texture is Consistency²'s, which paints with SDXL at 4 LCM steps that way (nothing here can measure SDXL).
    return {"sampler.kind": kind, "sampler.steps": steps, "sampler.guidance_start": 0.0,
            "sampler.guidance_end": 0.0, "sampler.noise": "texture"}


FAST_LORAS = {
    "tcd": LoraEntry("h1t/TCD-SDXL-LoRA", DEFAULT_FILE, "MIT", _fast("tcd", 4)),
    "lightning-4": LoraEntry("ByteDance/SDXL-Lightning", "sdxl_lightning_4step_lora.safetensors", "openrail++",
                             _fast("euler-trailing", 4)),
    "lightning-8": LoraEntry("ByteDance/SDXL-Lightning", "sdxl_lightning_8step_lora.safetensors", "openrail++",
                             _fast("euler-trailing", 8)),
    "lcm": LoraEntry("latent-consistency/lcm-lora-sdxl", DEFAULT_FILE, "openrail++", _fast("lcm", 4)),
}

# The module names the LCM-LoRA and TCD distillation scripts adapt in the SDXL UNet (attention projections,
# feed-forwards, resnet convolutions, the time embedding projections, down- and upsamplers).
LORA_TARGETS = ("to_q", "to_k", "to_v", "to_out.0", "proj_in", "proj_out", "ff.net.0.proj", "ff.net.2", "conv1",
                "conv2", "conv_shortcut", "downsamplers.0.conv", "upsamplers.0.conv", "time_emb_proj")


def lora_profile(spec: str) -> dict:
    """The settings a named LoRA is distilled for ({} for a file or hub id of no known recipe)."""
    entry = FAST_LORAS.get(spec)
    return dict(entry.profile) if entry else {}


def lora_source(spec: str) -> Path | tuple[str, str]:
    """Where LoRA `spec` is: a local safetensors file (a file, or a folder holding pytorch_lora_weights.safetensors
    or one .safetensors file), or (hub repo, file) for a table name (FAST_LORAS), "repo:file.safetensors" or a
    hub id (its pytorch_lora_weights.safetensors). models.lora_path fetches hub files by the registry's rules."""
    p = Path(spec).expanduser()
    if p.is_file():
        return p
    if p.is_dir():
        files = sorted(p.glob("*.safetensors"))
        if (p / DEFAULT_FILE).is_file():
            return p / DEFAULT_FILE
        if len(files) == 1:
            return files[0]
        raise ModelError(f"--lora {spec}: a folder needs {DEFAULT_FILE} or exactly one .safetensors file "
                         f"(found {len(files)})")
    if spec in FAST_LORAS:
        return FAST_LORAS[spec].repo, FAST_LORAS[spec].file
    if re.fullmatch(r"[\w.-]+/[\w.-]+(:[\w./-]+\.safetensors)?", spec):
        repo, _, name = spec.partition(":")
        return repo, name or DEFAULT_FILE
    raise ModelError(f"--lora {spec}: no such file or folder, and not a LoRA name ({', '.join(FAST_LORAS)}) or "
                     f"hub id")


def _unet_state(path: Path) -> tuple[dict, dict | None]:
    """The UNet layers of LoRA file `path` in peft's layout ("unet.<module>.lora_A.weight"), and their alphas."""
    # heavy, optional (the diffusion extra): the SDXL LoRA reader converts the kohya and older diffusers layouts
    from diffusers import StableDiffusionXLPipeline

    try:
        state, alphas = StableDiffusionXLPipeline.lora_state_dict(str(path))
    except (OSError, ValueError, KeyError, RuntimeError) as e:
        raise ModelError(f"{path}: not a LoRA RoomPainter can read ({str(e).splitlines()[0][:200]})") from None
    unet = {k: v for k, v in state.items() if k.startswith("unet.")}
    if not unet:
        raise ModelError(f"{path}: holds no UNet layers (a LoRA for another network?)")
    return unet, ({k: v for k, v in alphas.items() if k.startswith("unet.")} or None) if alphas else None


def check_layout(unet, path: Path) -> int:
    """Check that every layer of LoRA file `path` fits a module of `unet` (name and shape), without loading
    anything into it (works on the meta device); returns the number of adapted modules. ModelError naming the
    first layer that does not fit."""
    return _check(unet, _unet_state(path)[0], path)


def _check(unet, state: dict, path: Path) -> int:
    mods = dict(unet.named_modules())
    seen = set()
    for key, w in state.items():
        m = re.fullmatch(r"unet\.(.+?)[._](lora_A|lora_B|lora\.down|lora\.up)\.weight", key)
        if m is None:
            continue
        # diffusers' older attention-processor names: attn1.processor.to_k_lora is attn1.to_k
        name = re.sub(r"\.processor\.(to_[qkv])$", r".\1", m.group(1)).replace(".processor.to_out", ".to_out.0")
        ab = "A" if m.group(2) in ("lora_A", "lora.down") else "B"
        mod = mods.get(name)
        if mod is None or not hasattr(mod, "weight"):
            raise ModelError(f"{path}: layer {key} names no module of the UNet")
        out_f, in_f = mod.weight.shape[0], mod.weight.shape[1]
        if (ab == "A" and w.shape[1] != in_f) or (ab == "B" and w.shape[0] != out_f):
            raise ModelError(f"{path}: layer {key} has shape {tuple(w.shape)}; {name} is {tuple(mod.weight.shape)}")
        seen.add(name)
    return len(seen)


def fuse_lora(unet, path: Path, scale: float = 1.0) -> int:
    """Fuse the LoRA in file `path` into `unet` in place at `scale`; returns the number of modules it changed."""
    state, alphas = _unet_state(path)
    n = _check(unet, state, path)
    dtype = next(unet.parameters()).dtype
    state = {k: v.to(dtype) for k, v in state.items()}     # in place of the file's copy: one copy at a time
    try:
        unet.load_lora_adapter(state, network_alphas=alphas, prefix="unet", adapter_name="roompainter")
    except ImportError as e:
        raise ModelError(f"--lora needs peft (pip install peft): {e}") from None
    del state
    unet.fuse_lora(lora_scale=float(scale))
    unet.unload_lora()
    return n


def random_lora(unet, rank: int = 4, layout: str = "diffusers", seed: int = 0, std: float = 0.05) -> dict:
    """A LoRA of `unet`'s LORA_TARGETS modules with random values (N(0, std^2), both factors), as a state dict
    in `layout`: "diffusers" (peft's names under "unet.", as diffusers saves a LoRA: TCD-SDXL) or "kohya"
    ("lora_unet_<module with _>.lora_down/lora_up.weight" and ".alpha": LCM-LoRA, SDXL-Lightning). Shapes come
    from the modules, so a meta-device UNet works (the tensors are made on the CPU)."""
    g = torch.Generator().manual_seed(seed)
    out = {}
    for name, mod in unet.named_modules():
        if not any(name == t or name.endswith("." + t) for t in LORA_TARGETS) or not hasattr(mod, "weight"):
            continue
        w = mod.weight
        conv = w.dim() == 4
        a_shape = (rank, w.shape[1], *w.shape[2:]) if conv else (rank, w.shape[1])
        b_shape = (w.shape[0], rank, 1, 1) if conv else (w.shape[0], rank)
        a = torch.randn(a_shape, generator=g) * std
        b = torch.randn(b_shape, generator=g) * std
        if layout == "kohya":
            base = "lora_unet_" + name.replace(".", "_")
            out[base + ".lora_down.weight"], out[base + ".lora_up.weight"] = a, b
            out[base + ".alpha"] = torch.tensor(float(rank))
        else:
            out[f"unet.{name}.lora_A.weight"], out[f"unet.{name}.lora_B.weight"] = a, b
    return out
