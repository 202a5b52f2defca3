"""The model registry: SDXL (+ depth ControlNet), SD 1.5, any local diffusers folder, and two weightless builds.

    models = load_models("tiny", device="cpu")          # random tiny SDXL-shaped models, no download
    models = load_models("sdxl", device="cuda")         # real weights from the Hugging Face cache
    models = load_models("/path/to/folder")             # a saved pipeline folder (save_models / diffusers)

Real weights go through diffusers' `from_pretrained`, safetensors only, never remote code. They are looked up in
the local cache first; when they are not there and the hub cannot be reached, loading fails at once with a
message that names the model id, the cache folder, how to download it, and the `tiny` option.
"""
from __future__ import annotations

import hashlib
import json
import logging
import os
import socket
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import torch

from . import configs
from ..devices import resolve_device
from ..errors import ModelError
from ..files import folder_digest
from .configs import SCHEDULER
from .lora import FAST_LORAS, fuse_lora, lora_profile, lora_source
from .tiny_vae import build_tiny_vae

log = logging.getLogger("roompainter")
logging.getLogger("diffusers").setLevel(logging.ERROR)
logging.getLogger("transformers").setLevel(logging.ERROR)

# The SDXL base and the parameters of each family's networks (UNet + ControlNet + both text encoders + VAE), from
# their configs.
SDXL_BASE = "stabilityai/stable-diffusion-xl-base-1.0"
_SDXL = 2_567_463_684 + 123_060_480 + 694_659_840 + 83_653_863
_SD15 = 859_520_964 + 361_278_083 + 123_060_480 + 83_653_863
# Seconds per UNet evaluation (one view, one guidance half, ControlNet and the texture step included) at a view
# size, for the dry run's time estimate: device type -> (seconds, px, basis). SDXL: 1024 px, 30 steps with
# guidance in 3.3 s on one A100 (diffusers' published figure, SDPA), plus the depth ControlNet at about half a
# UNet: a lower bound for any CUDA card of that class.
_SDXL_SPEED = {"cuda": (3.3 / 60 * 1.5, 1024, "SDXL's published A100 speed plus the ControlNet")}
_CPU_DEMO = "the sample room on 2 CPU cores (benchmarks/RESULTS.md, demo)"
# A batch job's default time limit for the small models: tiny paints the sample room in about 8 minutes on 2 CPU
# cores, so a job still running after an hour is stuck. Real models have none (a large room on a slow GPU may
# take many hours).
SMALL_MODEL_TIMEOUT_S = 3600.0


@dataclass(frozen=True)
class ModelEntry:
    """One row of the model table: what a named model is, known without loading it.

    Attributes:
        family: "sdxl" or "sd15".
        res: the native view size, pixels.
        base, controlnet: hub ids, for the models whose real weights load from the hub (None for the builds).
        parameters: how many the networks hold (None: count a folder's files, or unknown).
        speed: device type -> (seconds per NFE, at px, basis) where measured or published.
        timeout_s: a batch job's default time limit (None: none).
        lora: the LoRA fused into its UNet (diffusion/lora.py FAST_LORAS name; None: none).
    """

    family: str
    res: int
    base: str | None = None
    controlnet: str | None = None
    parameters: int | None = None
    speed: dict = field(default_factory=dict)
    timeout_s: float | None = None
    lora: str | None = None


MODELS = {
    "demo": ModelEntry("sdxl", 256, speed={"cpu": (346.4 / 8100, 256, _CPU_DEMO)}, timeout_s=SMALL_MODEL_TIMEOUT_S),
    "tiny": ModelEntry("sdxl", 256, speed={"cpu": (390.5 / 8100, 256, _CPU_DEMO)}, timeout_s=SMALL_MODEL_TIMEOUT_S),
    "sdxl": ModelEntry("sdxl", 1024, SDXL_BASE, "diffusers/controlnet-depth-sdxl-1.0", _SDXL + 1_251_468_162,
                       _SDXL_SPEED),
    # SDXL base with a distilled LoRA fused into the UNet (TCD by default; --lora picks another), the same ControlNet.
    "sdxl-fast": ModelEntry("sdxl", 1024, SDXL_BASE, "diffusers/controlnet-depth-sdxl-1.0", _SDXL + 1_251_468_162,
                            _SDXL_SPEED, lora="tcd"),
    # The demo model with its few-step student UNet (python -m roompainter.training fast).
    "demo-fast": ModelEntry("sdxl", 256, speed={"cpu": (95.3 / 324, 256, _CPU_DEMO)}, timeout_s=SMALL_MODEL_TIMEOUT_S),
    "sdxl-small": ModelEntry("sdxl", 1024, SDXL_BASE, "diffusers/controlnet-depth-sdxl-1.0-small",
                             _SDXL + 200_000_000, _SDXL_SPEED),
    "sd15": ModelEntry("sd15", 512, "stable-diffusion-v1-5/stable-diffusion-v1-5",
                       "lllyasviel/control_v11f1p_sd15_depth", _SD15),
    "sdxl-random": ModelEntry("sdxl", 1024, parameters=_SDXL + 1_251_468_162, speed=_SDXL_SPEED),
    "sd15-random": ModelEntry("sd15", 512, parameters=_SD15),
}
FP16_FIX_VAE = "madebyollin/sdxl-vae-fp16-fix"
# The demo model's weights ship inside the package (trained by roompainter.training; see benchmarks/RESULTS.md).
DEMO_FOLDER = Path(__file__).resolve().parents[1] / "weights" / "demo"
# The fast demo's student: its UNet and profile only; the rest is the demo model's.
DEMO_FAST_FOLDER = Path(__file__).resolve().parents[1] / "weights" / "demo_fast"
# What `auto` paints with where SDXL cannot run (a CPU): the fast demo, which met the acceptance of its issue
# against the demo model at the paper's 50 steps (benchmarks/RESULTS.md "fast"); `--model demo` is that run.
CPU_AUTO = "demo-fast"
# Packaged models: name -> their folder.
PACKAGED = {"demo": DEMO_FOLDER, "demo-fast": DEMO_FAST_FOLDER}
NAMES = f"auto, {', '.join(MODELS)}, or a local diffusers folder"


@dataclass
class Models:
    """The components the sampler needs.

    Attributes:
        name: registry name or folder.
        family: "sdxl" (two text encoders, pooled embeddings and time ids) or "sd15".
        unet, controlnet, vae: diffusers modules (controlnet may be None: then no depth conditioning).
        tokenizers, text_encoders: one (sd15) or two (sdxl).
        real_weights: False for tiny and sdxl-random.
        native_res: the resolution the model was trained at, pixels.
        dtype: compute dtype of unet/controlnet; vae_dtype: the VAE's (float32 where it needs an upcast).
        prediction_type: what the UNet predicts, as a diffusers scheduler config says it: "epsilon" (SDXL,
            SD 1.5) or "v_prediction" (the demo model, SD 2.x); the denoiser turns either into epsilon.
    """

    name: str
    family: str
    unet: object
    controlnet: object
    vae: object
    tokenizers: list
    text_encoders: list
    real_weights: bool
    native_res: int
    dtype: torch.dtype = torch.float32
    vae_dtype: torch.dtype = torch.float32
    extra: dict = field(default_factory=dict)
    prediction_type: str = "epsilon"

    @property
    def device(self) -> torch.device:
        return next(self.unet.parameters()).device

    @property
    def vae_scale(self) -> float:
        return float(self.vae.config.scaling_factor)


def resolve_dtype(dtype: str, device: torch.device) -> torch.dtype:
    if dtype in ("auto", "", None):
        return torch.bfloat16 if device.type == "cuda" else torch.float32
    try:
        return {"fp32": torch.float32, "float32": torch.float32, "bf16": torch.bfloat16, "bfloat16": torch.bfloat16,
                "fp16": torch.float16, "float16": torch.float16}[dtype]
    except KeyError:
        raise ModelError(f"unknown dtype '{dtype}' (expected auto, fp32, bf16 or fp16)") from None


# -- offline tokenizer -------------------------------------------------------------------------------------
def _bytes_to_unicode() -> dict[int, str]:
    """CLIP's byte -> printable-unicode table (the byte-level alphabet of its BPE)."""
    bs = list(range(ord("!"), ord("~") + 1)) + list(range(ord("¡"), ord("¬") + 1)) + list(range(ord("®"), ord("ÿ") + 1))
    cs = bs[:]
    n = 0
    for b in range(256):
        if b not in bs:
            bs.append(b)
            cs.append(256 + n)
            n += 1
    return dict(zip(bs, map(chr, cs)))


def offline_tokenizer(folder: str | Path | None = None):
    """A byte-level CLIPTokenizer built without any download: the 256 byte symbols, the same with "</w>",
    and the two special tokens (514 entries), with no merges. Written to `folder` (a temp folder by default)
    and loaded back with from_pretrained, which is what makes transformers build it properly."""
    return word_tokenizer([], folder)


def _write_tokenizer(folder: Path, words: list[str]):
    # heavy, optional (the diffusion extra): loaded only with a model
    from transformers import CLIPTokenizer

    chars = list(_bytes_to_unicode().values())
    vocab = {c: i for i, c in enumerate(chars)}
    vocab.update({c + "</w>": i + 256 for i, c in enumerate(chars)})
    vocab["<|startoftext|>"] = 512
    vocab["<|endoftext|>"] = 513
    merges: list[str] = []
    seen: set[str] = set()
    for w in words:
        sym = list(w[:-1]) + [w[-1] + "</w>"]
        cur = sym[0]
        for nxt in sym[1:]:
            pair = f"{cur} {nxt}"
            cur = cur + nxt
            if pair not in seen:
                seen.add(pair)
                merges.append(pair)
            vocab.setdefault(cur, len(vocab))
    (folder / "vocab.json").write_text(json.dumps(vocab))
    (folder / "merges.txt").write_text("#version: 0.2\n" + "".join(f"{m}\n" for m in merges))
    (folder / "tokenizer_config.json").write_text(json.dumps({"model_max_length": 77, "bos_token": "<|startoftext|>",
                                                              "eos_token": "<|endoftext|>",
                                                              "pad_token": "<|endoftext|>",
                                                              "unk_token": "<|endoftext|>"}))
    return CLIPTokenizer.from_pretrained(str(folder), model_max_length=77, local_files_only=True)


def word_tokenizer(words, folder: str | Path | None = None):
    """The offline byte-level tokenizer plus BPE merges that make each of `words` one token (lower case).

    Each word gets the chain of merges that builds it from its first letter rightwards. BPE applies the
    lowest-ranked pair first, so one word's merges can split another: the chains are ordered longest word
    first, and a word that still splits moves to the front until none does. Other text falls back to bytes.
    """
    folder = Path(folder or tempfile.mkdtemp(prefix="rp-tok-"))
    folder.mkdir(parents=True, exist_ok=True)
    order = sorted(dict.fromkeys(x.lower() for x in words), key=lambda w: (-len(w), w))
    for _ in range(20):
        tok = _write_tokenizer(folder, order)
        split = [w for w in order if len(tok(w).input_ids) != 3]
        if not split:
            break
        order = split + [w for w in order if w not in split]
    return tok


# -- weightless builds -------------------------------------------------------------------------------------
def build_tiny(device="cpu", seed: int = 0) -> Models:
    """Tiny SDXL-shaped models built in code: random UNet, depth ControlNet and two CLIP text encoders (from a
    fixed seed, so every build is the same model), and a constructed x8 VAE that round-trips images
    (see tiny_vae.py for why it is not random).
    """
    # heavy, optional (the diffusion extra): loaded only with a model
    from diffusers import ControlNetModel, UNet2DConditionModel
    from transformers import CLIPTextConfig, CLIPTextModel, CLIPTextModelWithProjection

    gen_state = torch.random.get_rng_state()
    torch.manual_seed(seed)
    try:
        unet = UNet2DConditionModel(**configs.TINY_UNET)
        controlnet = ControlNetModel.from_unet(unet, conditioning_embedding_out_channels=configs.TINY_CONTROLNET_EMBED)
        vae = build_tiny_vae(configs.TINY_VAE)
        tok = offline_tokenizer()
        tcfg = CLIPTextConfig(vocab_size=len(tok), bos_token_id=512, eos_token_id=513, pad_token_id=513,
                              **configs.TINY_TEXT)
        te1 = CLIPTextModel(tcfg)
        te2 = CLIPTextModelWithProjection(tcfg)
    finally:
        torch.random.set_rng_state(gen_state)
    m = Models("tiny", "sdxl", unet, controlnet, vae, [tok, tok], [te1, te2], real_weights=False,
               native_res=MODELS["tiny"].res)
    return to_device(m, torch.device(device), torch.float32)


def build_random(family: str = "sdxl", device="cpu", dtype: torch.dtype = torch.float32) -> Models:
    """The full-size SDXL (`family` "sdxl": UNet, depth ControlNet, VAE and both text encoders) or SD 1.5
    ("sd15") architecture with random weights.

    Built directly on `device` in `dtype` (no float32 copy first: the SDXL components hold about 4.7 B
    parameters, 19 GB in float32); "meta" builds the structure without allocating memory. Token ids come from
    the offline byte-level tokenizer, which is enough for timing. The VAE is built in float32 where fp16 would
    overflow (as to_device keeps it).
    """
    # heavy, optional (the diffusion extra): loaded only with a model
    from diffusers import AutoencoderKL, ControlNetModel, UNet2DConditionModel
    from transformers import CLIPTextConfig, CLIPTextModel, CLIPTextModelWithProjection

    dev = torch.device(device)
    tok = offline_tokenizer()
    sdxl = family == "sdxl"
    vae_cfg = configs.SDXL_VAE if sdxl else configs.SD15_VAE
    vae_dtype = torch.float32 if (dtype == torch.float16 and vae_cfg.get("force_upcast")) else dtype
    ids = dict(bos_token_id=512, eos_token_id=513, pad_token_id=513)
    old = torch.get_default_dtype()
    try:
        with dev:
            torch.set_default_dtype(dtype)
            unet = UNet2DConditionModel(**(configs.SDXL_UNET if sdxl else configs.SD15_UNET))
            controlnet = ControlNetModel(**(configs.SDXL_CONTROLNET if sdxl else configs.SD15_CONTROLNET))
            encs = [CLIPTextModel(CLIPTextConfig(**ids, **(configs.SDXL_TEXT_1 if sdxl else configs.SD15_TEXT)))]
            if sdxl:
                encs.append(CLIPTextModelWithProjection(CLIPTextConfig(**ids, **configs.SDXL_TEXT_2)))
            torch.set_default_dtype(vae_dtype)
            vae = AutoencoderKL(**vae_cfg)
    finally:
        torch.set_default_dtype(old)
    name = "sdxl-random" if sdxl else "sd15-random"
    m = Models(name, family, unet, controlnet, vae, [tok] * len(encs), encs, real_weights=False,
               native_res=MODELS[name].res)
    if dev.type == "meta":
        return m
    return to_device(m, dev, dtype)


def to_device(m: Models, device: torch.device, dtype: torch.dtype) -> Models:
    """Move to `device`; UNet/ControlNet/text encoders in `dtype`, the VAE in float32 when fp16 would overflow."""
    force_upcast = bool(getattr(m.vae.config, "force_upcast", False))
    vae_dtype = torch.float32 if (dtype == torch.float16 and force_upcast) else dtype
    def move(mod, dt):
        if next(mod.parameters()).dtype != dt:
            mod.to(dtype=dt)
        mod.to(device=device).eval().requires_grad_(False)

    for mod in (m.unet, m.controlnet, *m.text_encoders):
        if mod is not None:
            move(mod, dtype)
    move(m.vae, vae_dtype)
    m.dtype, m.vae_dtype = dtype, vae_dtype
    return m


# -- real weights ----------------------------------------------------------------------------------------
def _hub_reachable(timeout: float = 3.0) -> bool:
    if os.environ.get("HF_HUB_OFFLINE", "0") not in ("0", "", "false", "False"):
        return False
    try:
        socket.create_connection(("huggingface.co", 443), timeout=timeout).close()
        return True
    except OSError:
        return False


def _on_hub(name: str) -> bool:
    """Whether `name` is a model of the table whose real weights come from the hub."""
    return name in MODELS and MODELS[name].base is not None


def weights_reachable(name: str) -> bool:
    """Whether registry model `name`'s weights can load here: both repositories in the local cache, or the hub
    reachable (to download them)."""
    # optional (the diffusion extra): only to find or fetch weights
    from huggingface_hub import try_to_load_from_cache

    entry = MODELS[name]
    cached = all(isinstance(try_to_load_from_cache(repo, f), str)
                 for repo, f in ((entry.base, "model_index.json"), (entry.controlnet, "config.json")))
    return cached or _hub_reachable()


def _missing_weights(model_id: str) -> ModelError:
    # optional (the diffusion extra): only to find or fetch weights
    from huggingface_hub import constants

    return ModelError(
        f"model weights for '{model_id}' are not in the local cache ({constants.HF_HUB_CACHE}) and the hub cannot "
        f"be reached; download them on a connected machine with `hf download {model_id}` (then copy the cache), "
        f"or run with --model tiny (random weights, no download)")


def _from_pretrained(cls, model_id: str, **kw):
    """cls.from_pretrained: local cache first, the hub only if reachable; safetensors only, no remote code."""
    kw = {"use_safetensors": True, **kw}
    try:
        return cls.from_pretrained(model_id, local_files_only=True, **kw)
    except (OSError, ValueError, EnvironmentError) as e:
        if Path(model_id).exists():
            raise ModelError(f"{model_id}: cannot load {cls.__name__} ({str(e).splitlines()[0][:200]})") from None
        if not _hub_reachable():
            raise _missing_weights(model_id) from None
        return cls.from_pretrained(model_id, **kw)


def load_pretrained(name: str, device: torch.device, dtype: torch.dtype, fp16_fix_vae: bool = False) -> Models:
    """Load a registry entry or a local folder (a diffusers SDXL/SD1.5 pipeline folder or a `save_models` folder)."""
    # heavy, optional (the diffusion extra): loaded only with a model
    from diffusers import AutoencoderKL, ControlNetModel, UNet2DConditionModel
    from transformers import CLIPTextModel, CLIPTextModelWithProjection, CLIPTokenizer

    if _on_hub(name):
        entry = MODELS[name]
        base, cn_id, family, res, extra = entry.base, entry.controlnet, entry.family, entry.res, {}
    else:
        folder = Path(name)
        if not folder.is_dir():
            raise ModelError(f"unknown model '{name}' (expected {NAMES})")
        base = str(folder)
        cn_id = str(folder / "controlnet") if (folder / "controlnet").is_dir() else None
        family = "sdxl" if (folder / "text_encoder_2").is_dir() else "sd15"
        extra = read_meta(folder / "roompainter.json") if (folder / "roompainter.json").exists() else {}
        res = extra.get("native_res", 1024 if family == "sdxl" else 512)
    prediction = _prediction_type(base)        # a folder is checked whole before any weight loads
    _quiet_loaders()
    kw = {"torch_dtype": dtype}
    unet = _from_pretrained(UNet2DConditionModel, base, subfolder="unet", **kw)
    vae_id = FP16_FIX_VAE if (fp16_fix_vae and family == "sdxl") else base
    vae = _from_pretrained(AutoencoderKL, vae_id, **({} if vae_id != base else {"subfolder": "vae"}), **kw)
    if vae_id == base:
        mods = dict(vae.named_modules())
        for mod_name, eps in extra.get("vae_norm_eps", {}).items():
            if isinstance(mods.get(mod_name), torch.nn.GroupNorm):
                mods[mod_name].eps = float(eps)
    controlnet = _from_pretrained(ControlNetModel, cn_id, **kw) if cn_id else None
    toks = [_from_pretrained(CLIPTokenizer, base, subfolder="tokenizer", use_safetensors=None)]
    encs = [_from_pretrained(CLIPTextModel, base, subfolder="text_encoder", **kw)]
    if family == "sdxl":
        toks.append(_from_pretrained(CLIPTokenizer, base, subfolder="tokenizer_2", use_safetensors=None))
        encs.append(_from_pretrained(CLIPTextModelWithProjection, base, subfolder="text_encoder_2", **kw))
    real = extra.get("real_weights", True)
    m = Models(name, family, unet, controlnet, vae, toks, encs, real_weights=real, native_res=res,
               extra={k: v for k, v in extra.items() if k in ("source", "trained_on", "styles", "sampler", "config")},
               prediction_type=prediction)
    return to_device(m, device, dtype)


def _quiet_loaders() -> None:
    """No loading bars or notices from diffusers and transformers: a run prints its own progress."""
    # heavy, optional (the diffusion extra): loaded only with a model
    import diffusers.utils.logging as dlog
    import transformers.utils.logging as tlog

    for lib in (dlog, tlog):
        lib.disable_progress_bar()
        lib.set_verbosity_error()


def _prediction_type(base: str) -> str:
    """A local folder's scheduler/scheduler_config.json says what its UNet predicts; hub entries and folders
    without one are epsilon models (SDXL, SD 1.5)."""
    f = Path(base) / "scheduler" / "scheduler_config.json"
    if not f.is_file():
        return "epsilon"
    try:
        kind = json.loads(f.read_text()).get("prediction_type", "epsilon")
    except (OSError, UnicodeDecodeError, ValueError, AttributeError):
        raise ModelError(f"{f}: unreadable (not a JSON object)") from None
    if kind not in ("epsilon", "v_prediction"):
        raise ModelError(f"{f}: prediction_type '{kind}' is not supported (epsilon or v_prediction)")
    return kind


def save_models(m: Models, folder: str | Path) -> Path:
    """Write the components in diffusers' folder layout (safetensors), loadable by `load_models(folder)`."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    m.unet.save_pretrained(folder / "unet")
    m.vae.save_pretrained(folder / "vae")
    if m.controlnet is not None:
        m.controlnet.save_pretrained(folder / "controlnet")
    m.tokenizers[0].save_pretrained(folder / "tokenizer")
    m.text_encoders[0].save_pretrained(folder / "text_encoder")
    if m.family == "sdxl":
        m.tokenizers[1].save_pretrained(folder / "tokenizer_2")
        m.text_encoders[1].save_pretrained(folder / "text_encoder_2")
    # GroupNorm eps is not part of a diffusers config, and the constructed VAE (tiny_vae.py) depends on it:
    # record every norm whose eps differs from the config's, so loading restores it.
    default_eps = float(getattr(m.vae.config, "norm_eps", 1e-6) or 1e-6)
    eps = {name: float(mod.eps) for name, mod in m.vae.named_modules()
           if isinstance(mod, torch.nn.GroupNorm) and float(mod.eps) != default_eps}

    (folder / "scheduler").mkdir(exist_ok=True)
    (folder / "scheduler" / "scheduler_config.json").write_text(json.dumps(
        {"_class_name": "DDPMScheduler", **SCHEDULER, "prediction_type": m.prediction_type}, indent=2))
    (folder / "roompainter.json").write_text(json.dumps({"family": m.family, "native_res": m.native_res,
                                                         "real_weights": m.real_weights, "source": m.name,
                                                         **({"vae_norm_eps": eps} if eps else {})}))
    return folder


def load_demo(device: torch.device, dtype: torch.dtype) -> Models:
    """The demo model from the package folder (diffusers layout, loaded like any local folder)."""
    if not (DEMO_FOLDER / "roompainter.json").exists():
        raise ModelError(f"the demo model's weights are not in the package ({DEMO_FOLDER}); reinstall RoomPainter, "
                         f"or train them with `python -m roompainter.training --out DIR` and use --model DIR/model")
    m = load_pretrained(str(DEMO_FOLDER), device, dtype)
    m.name = "demo"
    return m


def demo_trained(name: str) -> bool:
    """Whether model `name` is the demo model or a folder that `python -m roompainter.training` made (its
    roompainter.json's source is "demo"), read without loading it."""
    if name in PACKAGED:
        return True
    meta = _meta_file(name)
    if meta is None or not meta.is_file():
        return False
    try:
        return read_meta(meta).get("source") == "demo"
    except ModelError:
        return False


def lora_identity(spec: str) -> str:
    """The identity of LoRA `spec` for a fingerprint, read without loading it: a local file's name and content
    digest, a hub file's repo, file and cached snapshot ("not cached" where absent)."""
    src = lora_source(spec)
    if isinstance(src, Path):
        h = hashlib.sha256()
        with open(src, "rb") as f:
            for chunk in iter(lambda: f.read(1 << 20), b""):
                h.update(chunk)
        return f"lora:{src.name}@{h.hexdigest()[:16]}"
    # optional (the diffusion extra): only to find or fetch weights
    from huggingface_hub import try_to_load_from_cache

    hit = try_to_load_from_cache(*src)
    return f"lora:{src[0]}/{src[1]}@{Path(hit).parent.name if isinstance(hit, str) else 'not cached'}"


def weights_identity(name: str, lora: str = "") -> str:
    """weights_identity of the model with LoRA `lora` (or the model's own) fused: "<model's>;<lora_identity>"."""
    spec = lora or (MODELS[name].lora if name in MODELS else None) or ""
    return _weights_identity(name) + (f";{lora_identity(spec)}" if spec else "")


def _weights_identity(name: str) -> str:
    """The identity of the weights model `name` (resolved: not "auto") paints with, for a run's fingerprint, read
    without loading them: a resumed run must not keep pieces that other weights painted. The built-in random
    builds (tiny, sdxl-random, sd15-random) are their name (their weights are made from a fixed seed in code);
    the demo model and a local folder are "<name>@<folder_digest of every file>" (weights, tokenizers,
    profile); a registry model is its hub ids with the cached snapshot of each ("not cached" where absent)."""
    # optional (the diffusion extra): only to find or fetch weights
    from huggingface_hub import try_to_load_from_cache

    if name == "demo-fast":
        return f"demo-fast@{folder_digest(DEMO_FAST_FOLDER)}+{_weights_identity('demo')}"
    if _on_hub(name):
        ids = (MODELS[name].base, MODELS[name].controlnet)
        snaps = [try_to_load_from_cache(i, f) for i, f in zip(ids, ("model_index.json", "config.json"))]
        return ";".join(f"{i}@{Path(s).parent.name if isinstance(s, str) else 'not cached'}"
                        for i, s in zip(ids, snaps))
    if name in MODELS and name != "demo":
        return name
    folder = DEMO_FOLDER if name == "demo" else Path(name)
    return f"{name}@{folder_digest(folder)}"


def weights_note(m: Models) -> str:
    """What a picture made by this model is, for titles: "" for real weights."""
    if m.real_weights:
        return ""
    if m.name == "demo" or m.extra.get("source") == "demo":
        return " [demo model: trained on procedural rooms, not SDXL]"
    return f" [{m.name} model: random weights, not a real painting]"


def banner(m: Models) -> str:
    """The note printed before and after a run with a model that is not SDXL-class ("" for real weights)."""
    if m.real_weights:
        return ""
    real = ("For real textures use a CUDA GPU with --model sdxl (weights: `hf download "
            "stabilityai/stable-diffusion-xl-base-1.0` and `hf download diffusers/controlnet-depth-sdxl-1.0`).")
    if m.name == "demo" or m.extra.get("source") == "demo":
        return ("NOTE: the 'demo' model is a small model trained by RoomPainter on procedural rooms (Chinese, "
                "Japanese, "
                "industrial and Scandinavian materials), not SDXL: it paints those simple materials. " + real)
    return (f"NOTE: the '{m.name}' model has random weights: this texture shows the pipeline at work, not a real "
            f"painting. " + real)


@dataclass
class ModelProfile:
    """What a model is, read without loading it: its resolved name, native size, and the config values it
    recommends for itself (its roompainter.json "config": dotted keys, applied by Config.apply_profile where
    the user gave nothing). Models without a profile (SDXL, SD 1.5, tiny, sdxl-random, a folder whose
    roompainter.json has none) run the paper's values.

    Attributes:
        name: as given ("auto", "demo", "sdxl", a folder).
        resolved: what `auto` becomes here ("sdxl" on CUDA, else CPU_AUTO: "demo-fast"); else `name`.
        native_res: the view size the model was trained at, pixels.
        recommends: {dotted config key: value}; {} for none.
        source: the roompainter.json the recommendation came from, or None.
    """

    name: str
    resolved: str
    native_res: int
    recommends: dict = field(default_factory=dict)
    source: str | None = None


def _meta_file(name: str) -> Path | None:
    """The roompainter.json of a model folder (the packaged demo model's for "demo"), None for registry
    models and the weightless builds."""
    folder = PACKAGED.get(name) or (None if name in MODELS else Path(name))
    return folder / "roompainter.json" if folder is not None else None


def read_meta(meta: Path) -> dict:
    """A model folder's roompainter.json, checked: a one-line ModelError naming the file and the key for
    anything of the wrong shape or type."""
    try:
        d = json.loads(meta.read_text())
    except (OSError, UnicodeDecodeError, ValueError):
        raise ModelError(f"{meta}: unreadable (not a JSON object)") from None
    if not isinstance(d, dict):
        raise ModelError(f"{meta}: unreadable (not a JSON object)")
    checks = {"native_res": lambda v: isinstance(v, int) and not isinstance(v, bool) and v > 0 and v % 8 == 0,
              "vae_norm_eps": lambda v: isinstance(v, dict) and all(
                  isinstance(x, (int, float)) and not isinstance(x, bool) and x > 0 for x in v.values()),
              "real_weights": lambda v: isinstance(v, bool),
              "sampler": lambda v: isinstance(v, dict), "config": lambda v: isinstance(v, dict)}
    for key, ok in checks.items():
        if key in d and not ok(d[key]):
            raise ModelError(f"{meta}: '{key}' has the wrong type or value ({d[key]!r})")
    return d


def model_profile(name: str, device: str | torch.device = "auto", lora: str = "") -> ModelProfile:
    """The profile of model `name` on `device`, read without loading weights (see ModelProfile). `auto`
    counts as `sdxl` on CUDA where its weights are in the cache or the hub answers, and as CPU_AUTO (with its
    profile) elsewhere, as load_models picks it. A LoRA of the table (`lora`, or the model's own: sdxl-fast's
    tcd) brings the settings it is distilled for; demo-fast's are the demo's with its student's on top."""
    dev = device if isinstance(device, torch.device) else resolve_device(device)
    resolved = ("sdxl" if dev.type == "cuda" and weights_reachable("sdxl") else CPU_AUTO) if name == "auto" else name
    spec = lora or (MODELS[resolved].lora if resolved in MODELS else None) or ""
    if spec and lora_profile(spec):
        return ModelProfile(name, resolved, MODELS[resolved].res if resolved in MODELS else 1024,
                            lora_profile(spec), f"LoRA {spec} ({FAST_LORAS[spec].repo})")
    meta = _meta_file(resolved)
    if meta is None:
        return ModelProfile(name, resolved, MODELS[resolved].res)
    folder = meta.parent
    if not folder.is_dir():
        raise ModelError(f"unknown model '{name}' (expected {NAMES})")
    d = read_meta(meta) if meta.is_file() else {}
    family = d.get("family") or ("sdxl" if (folder / "text_encoder_2").is_dir() else "sd15")
    res = int(d.get("native_res", 1024 if family == "sdxl" else 512))
    # "config": dotted keys; "sampler": sampler keys, as models made by RoomPainter 0.2 recommend guidance.
    rec = {f"sampler.{k}": v for k, v in d.get("sampler", {}).items()}
    if resolved == "demo-fast":
        base = model_profile("demo", dev)
        rec, res = {**base.recommends, **rec}, base.native_res
    rec.update(d.get("config", {}))
    return ModelProfile(name, resolved, res, rec, str(meta) if rec else None)


def parameter_count(name: str) -> int | None:
    """How many parameters model `name` has, without loading it: the registry's figures, or the shapes in a
    folder's safetensors headers; None where unknown."""
    if name in MODELS and name not in PACKAGED:
        return MODELS[name].parameters
    folder = DEMO_FOLDER if name in PACKAGED else Path(name)      # demo-fast: the demo with another UNet
    files = sorted(folder.glob("*/*.safetensors")) if folder.is_dir() else []
    if not files:
        return None
    # optional (the diffusion extra): only to read or write weights
    from safetensors import safe_open

    n = 0
    for f in files:
        try:
            with safe_open(str(f), "pt") as z:
                for k in z.keys():
                    shape = z.get_slice(k).get_shape()
                    n += int(torch.tensor(shape).prod()) if shape else 1
        except Exception:  # noqa: BLE001 - an unreadable file only makes the estimate unknown
            return None
    return n


def lora_path(spec: str) -> Path:
    """The local file of LoRA `spec` (lora.lora_source): a local file as it is; a hub file from the local cache,
    or from the hub where it answers, else the registry's one-line error saying how to fetch it."""
    src = lora_source(spec)
    if isinstance(src, Path):
        return src
    # optional (the diffusion extra): only to find or fetch weights
    from huggingface_hub import hf_hub_download, try_to_load_from_cache

    repo, file = src
    hit = try_to_load_from_cache(repo, file)
    if isinstance(hit, str):
        return Path(hit)
    if not _hub_reachable():
        raise _missing_weights(f"{repo} ({file})")
    return Path(hf_hub_download(repo, file))


def load_demo_fast(device: torch.device, dtype: torch.dtype) -> Models:
    """The demo model with the fast student's UNet in place of its own."""
    # heavy, optional (the diffusion extra): loaded only with a model
    from diffusers import UNet2DConditionModel

    if not (DEMO_FAST_FOLDER / "unet").is_dir():
        raise ModelError(f"the fast demo's student is not in the package ({DEMO_FAST_FOLDER}); reinstall RoomPainter, "
                         f"or distil it with `python -m roompainter.training fast --out DIR`")
    m = load_demo(device, dtype)
    m.unet = UNet2DConditionModel.from_pretrained(str(DEMO_FAST_FOLDER / "unet"), torch_dtype=dtype,
                                                  use_safetensors=True, local_files_only=True)
    m.unet.to(device=device).eval().requires_grad_(False)
    m.name = "demo-fast"
    return m


def load_models(name: str = "auto", device: str | torch.device = "auto", dtype: str = "auto",
                fp16_fix_vae: bool = False, lora: str = "", lora_scale: float = 1.0) -> Models:
    """Load a model by registry name or folder, with LoRA `lora` (or the model's own: sdxl-fast's) fused into
    its UNet at `lora_scale`.

    `auto` picks `sdxl` when CUDA is available and its weights load, and CPU_AUTO otherwise.
    """
    dev = device if isinstance(device, torch.device) else resolve_device(device)
    dt = resolve_dtype(dtype, dev)
    spec = lora or (MODELS[name].lora if name in MODELS else None) or ""
    path = lora_path(spec) if spec else None          # a LoRA that cannot be had is told before any weight loads
    m = _load(name, dev, dt, fp16_fix_vae)
    if path is not None:
        n = fuse_lora(m.unet, path, lora_scale)
        m.extra["lora"] = {"lora": spec, "file": str(path), "scale": float(lora_scale), "modules": n}
    return m


def _load(name: str, dev: torch.device, dt: torch.dtype, fp16_fix_vae: bool) -> Models:
    if name == "auto":
        if dev.type == "cuda":
            try:
                return load_pretrained("sdxl", dev, dt, fp16_fix_vae)
            except ModelError as e:
                log.warning("%s; using the %s model instead", e, CPU_AUTO)
        name = CPU_AUTO
    if name == "demo":
        return load_demo(dev, dt)
    if name == "demo-fast":
        return load_demo_fast(dev, dt)
    if name == "tiny":
        return build_tiny(dev)
    if name in ("sdxl-random", "sd15-random"):
        return build_random(name.split("-")[0], dev, dt)
    return load_pretrained(name, dev, dt, fp16_fix_vae)
