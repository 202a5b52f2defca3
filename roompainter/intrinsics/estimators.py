"""The PBR estimator registry: what turns a view into its albedo, roughness and metallic.

    est = load_estimator("demo", device="cpu")            # the small network trained here (net.py)
    est = load_estimator("marigold", device="cuda")       # Marigold IID appearance v1.1, from the local cache
    est = load_estimator("/path/to/marigold-folder")      # a saved MarigoldIntrinsicsPipeline folder
    maps = est(images)            # (N, H, W, 3) sRGB in [0, 1] -> (N, H, W, 5): albedo RGB (sRGB), roughness, metallic
    maps = est(images, geometry)  # where est.takes_geometry (the demo estimator): (N, H, W, 5) geometry planes too

Names: `auto` (resolve_estimator: marigold where its weights are in the local cache, demo where the painting
model is the demo model, else none), `marigold`, `demo`, `none`, `marigold-random` (Marigold's full-size
architecture with random weights, for timing) and `marigold-tiny` (the same pipeline at test size), or a folder.
Marigold loads through diffusers' `MarigoldIntrinsicsPipeline.from_pretrained`, safetensors only, from the
local cache; where its weights are absent the error says how to get them.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import torch

from . import level as lv
from ..diffusion.models import _quiet_loaders, offline_tokenizer
from ..errors import ModelError
from ..files import folder_digest
from .net import IntrinsicsNet

MARIGOLD_ID = "prs-eth/marigold-iid-appearance-v1-1"
# The estimator table: every name --pbr and pbr.estimator take besides a folder, and what it is.
ESTIMATORS = {
    "auto": "marigold where its weights are in the local cache, demo with the demo model, else none",
    "marigold": f"Marigold IID appearance v1.1 ({MARIGOLD_ID}) through diffusers, from the local cache",
    "demo": "the small network trained here on procedural rooms (python -m roompainter.training pbr)",
    "none": "no PBR maps: the painted texture is the base colour",
    "marigold-random": "Marigold's full-size architecture with random weights (timing)",
    "marigold-tiny": "Marigold's architecture at toy width with random weights (tests)",
}
DEMO_FOLDER = Path(__file__).resolve().parents[1] / "weights" / "pbr_demo"
LEVEL_FILE = "level.safetensors"      # the demo estimator's level model (level.py), beside model.safetensors
NAMES = f"{', '.join(ESTIMATORS)}, or a local Marigold pipeline folder"

# Marigold v1.1's appearance targets, as its model_index.json names them: the albedo (sRGB), then a stack of
# roughness and metallicity (linear) in one RGB image.
APPEARANCE = {"target_names": ["albedo", "material"], "albedo": {"prediction_space": "srgb"},
              "material": {"prediction_space": "stack", "sub_target_names": ["roughness", "metallicity", None]},
              "roughness": {"prediction_space": "linear", "up_to_scale": False},
              "metallicity": {"prediction_space": "linear", "up_to_scale": False}}
# Stable Diffusion 2's UNet (Marigold's base) with the image latent and two target latents in, two out.
MARIGOLD_UNET = dict(sample_size=96, in_channels=12, out_channels=8, layers_per_block=2,
                     block_out_channels=(320, 640, 1280, 1280), attention_head_dim=(5, 10, 20, 20),
                     down_block_types=("CrossAttnDownBlock2D",) * 3 + ("DownBlock2D",),
                     up_block_types=("UpBlock2D",) + ("CrossAttnUpBlock2D",) * 3, cross_attention_dim=1024,
                     use_linear_projection=True, norm_num_groups=32)
MARIGOLD_TEXT = dict(hidden_size=1024, intermediate_size=4096, num_attention_heads=16, num_hidden_layers=23,
                     hidden_act="gelu", projection_dim=512, max_position_embeddings=77)
MARIGOLD_VAE = dict(in_channels=3, out_channels=3, latent_channels=4, block_out_channels=(128, 256, 512, 512),
                    layers_per_block=2, down_block_types=("DownEncoderBlock2D",) * 4,
                    up_block_types=("UpDecoderBlock2D",) * 4, sample_size=768, scaling_factor=0.18215)
TINY = {"unet": dict(MARIGOLD_UNET, block_out_channels=(32, 64), attention_head_dim=(2, 4), layers_per_block=1,
                     down_block_types=("CrossAttnDownBlock2D", "DownBlock2D"),
                     up_block_types=("UpBlock2D", "CrossAttnUpBlock2D"), cross_attention_dim=32, sample_size=32),
        "text": dict(MARIGOLD_TEXT, hidden_size=32, intermediate_size=37, num_attention_heads=4, num_hidden_layers=2,
                     projection_dim=32),
        "vae": dict(MARIGOLD_VAE, block_out_channels=(8, 16, 32, 32), layers_per_block=1, norm_num_groups=4,
                    sample_size=64)}
SCHEDULER = dict(num_train_timesteps=1000, beta_start=0.00085, beta_end=0.012, beta_schedule="scaled_linear",
                 clip_sample=False, set_alpha_to_one=False, steps_offset=1, prediction_type="v_prediction",
                 timestep_spacing="trailing")


@dataclass
class Resolved:
    """What an estimator name becomes here: `name` (marigold, demo, none, a folder) and why (for `auto`).
    `weights()` names the weights it would load, so maps saved with other weights are not resumed."""

    name: str
    why: str = ""
    unlit: bool = False      # the views are unlit (config pbr.shaded_input false): the demo estimator's input

    def weights(self) -> str:
        """The weights' identity: "<name>@<16 hex>" from the estimator's safetensors files (their bytes up to
        256 MB in all, as the demo estimator's; beyond that their names, sizes and times, as a Marigold folder's),
        Marigold's cached snapshot for `marigold`, the name alone for none and the random builds; "+unlit" where
        a demo or folder estimator is told its views are unlit (its maps differ). Unlit, the demo estimator's
        level model (LEVEL_FILE, shaded views only) is left out: it does not change those maps."""
        if self.name == "none" or self.name.startswith("marigold-"):
            return self.name
        if self.name == "marigold":
            # optional (the diffusion extra): only to find or fetch weights
            from huggingface_hub import try_to_load_from_cache

            index = try_to_load_from_cache(MARIGOLD_ID, "model_index.json")
            return f"{MARIGOLD_ID}@{Path(index).parent.name}" if isinstance(index, str) else MARIGOLD_ID
        digest = folder_digest(DEMO_FOLDER if self.name == "demo" else Path(self.name), "*.safetensors",
                               skip=(LEVEL_FILE,) if self.unlit else ())
        return f"{self.name}@{digest}" + ("+unlit" if self.unlit else "")


def marigold_cached() -> bool:
    """Whether Marigold's appearance weights are in the local Hugging Face cache (no network is asked)."""
    # optional (the diffusion extra): only to find or fetch weights
    from huggingface_hub import try_to_load_from_cache

    return isinstance(try_to_load_from_cache(MARIGOLD_ID, "model_index.json"), str)


def resolve_estimator(name: str, painting_model: str, demo_source: bool = False) -> Resolved:
    """`auto` -> marigold where its weights are in the local cache, demo where the painting model is the demo
    model (`painting_model` "demo", or a folder whose `demo_source` it is), else none; other names unchanged.
    Raises ModelError for a name that is neither a registry name nor a folder."""
    if name == "auto":
        if marigold_cached():
            return Resolved("marigold", f"auto: Marigold's weights ({MARIGOLD_ID}) are in the local cache")
        if painting_model == "demo" or demo_source:
            return Resolved("demo", "auto: the painting model is the demo model, so the demo estimator")
        return Resolved("none", f"auto: no PBR maps (Marigold's weights, {MARIGOLD_ID}, are not in the local "
                                f"cache and the painting model is not the demo model); --pbr marigold after "
                                f"`hf download {MARIGOLD_ID}`")
    if name == "marigold" and not marigold_cached():
        raise _missing_marigold(MARIGOLD_ID)
    if name in ESTIMATORS:
        return Resolved(name)
    folder = Path(name)
    if folder.is_dir():
        if not ((folder / "model_index.json").is_file() or (folder / "roompainter.json").is_file()):
            raise ModelError(f"--pbr {name}: not a PBR estimator folder (no model_index.json of a Marigold "
                             f"pipeline, no roompainter.json of a demo estimator)")
        check_folder(folder)
        return Resolved(name)
    raise ModelError(f"unknown PBR estimator '{name}' (expected {NAMES})")


def check_folder(folder: Path) -> None:
    """One-line ModelError unless an estimator folder can be loaded, so that a damaged one is refused when the
    run is planned, not after its stage 2: a demo estimator is loaded (it is small); a Marigold pipeline's
    model_index.json is read and each component's config and safetensors headers with it."""
    if not (folder / "model_index.json").is_file():
        load_demo(torch.device("cpu"), 1, folder)
        return
    # optional (the diffusion extra): only to read weights
    from safetensors import SafetensorError, safe_open

    try:
        index = json.loads((folder / "model_index.json").read_text())
        for comp, spec in index.items():
            if comp.startswith("_") or not isinstance(spec, list) or spec[0] is None:
                continue
            sub = folder / comp
            if not sub.is_dir():
                raise ModelError(f"--pbr {folder}: its model_index.json names {comp}, which has no folder")
            weights = sorted(sub.glob("*.safetensors"))     # the loader reads safetensors only
            if (sub / "config.json").is_file() and not weights:
                raise ModelError(f"--pbr {folder}: {comp} has no weights (*.safetensors)")
            for w in weights:
                with safe_open(str(w), "pt"):
                    pass
    except (OSError, ValueError, TypeError, IndexError, SafetensorError) as e:
        raise ModelError(f"--pbr {folder}: damaged PBR estimator ({str(e).splitlines()[0][:200]})") from None


def _missing_marigold(source: str) -> ModelError:
    # optional (the diffusion extra): only to find or fetch weights
    from huggingface_hub import constants

    return ModelError(f"Marigold's weights ('{source}') are not in the local cache ({constants.HF_HUB_CACHE}); "
                      f"download them with `hf download {source}` (then copy the cache), or run with --pbr demo "
                      f"or --pbr none")


class DemoEstimator:
    """The small network trained on procedural rooms (net.py, `python -m roompainter.training pbr`). `shaded`:
    whether the views it is given have lighting in them (config pbr.shaded_input), its `lit` plane.
    `takes_geometry`: whether it needs the views' geometry planes (net.py geometry_planes) beside the images.
    `level`: its level model (level.py) where it has one, which sets the level of shaded views' albedo; the
    foreground it works on is where the geometry planes are not all 0."""

    def __init__(self, net, device: torch.device, batch: int, shaded: bool = True, level=None):
        self.net, self.device, self.batch = net.to(device).eval(), device, batch
        self.name, self.shaded, self.takes_geometry, self.level = "demo", shaded, net.geometry_input, level

    @torch.no_grad()
    def __call__(self, images: torch.Tensor, geometry: torch.Tensor | None = None) -> torch.Tensor:
        """(N, H, W, 3) sRGB in [0, 1], geometry (N, H, W, 5) where `takes_geometry` -> (N, H, W, 5) maps."""
        out = []
        for i in range(0, len(images), self.batch):
            geo = None if geometry is None else geometry[i:i + self.batch].to(self.device).permute(0, 3, 1, 2)
            maps = self.net(images[i:i + self.batch].to(self.device).permute(0, 3, 1, 2).float(),
                            float(self.shaded), geo).permute(0, 2, 3, 1)
            if self.shaded and self.level is not None and geo is not None:
                mask = geo.permute(0, 2, 3, 1).amax(-1) > 0
                maps = torch.cat([self.level.correct(maps[..., :3], mask), maps[..., 3:]], -1)
            out.append(maps)
        return torch.cat(out).to(images.device)


class MarigoldEstimator:
    """diffusers' MarigoldIntrinsicsPipeline with the appearance targets: albedo, roughness, metallicity."""

    def __init__(self, pipe, name: str, steps: int, ensemble: int, processing_res: int, batch: int, seed: int):
        props = pipe.target_properties or {}
        if props.get("target_names") != APPEARANCE["target_names"]:
            raise ModelError(f"{name}: not Marigold's appearance model (its targets are "
                             f"{props.get('target_names')}, not albedo and material)")
        self.pipe, self.name, self.takes_geometry = pipe, name, False
        self.steps, self.ensemble, self.res, self.batch, self.seed = steps, ensemble, processing_res, batch, seed

    @torch.no_grad()
    def __call__(self, images: torch.Tensor, geometry: torch.Tensor | None = None) -> torch.Tensor:
        """(N, H, W, 3) sRGB in [0, 1] -> (N, H, W, 5) maps; Marigold sees the images alone (`geometry` unused)."""
        n = len(images)
        gen = torch.Generator(device=self.pipe.device).manual_seed(self.seed)
        out = self.pipe(images.permute(0, 3, 1, 2).float().clamp(0, 1).to(self.pipe.device, self.pipe.dtype),
                        num_inference_steps=self.steps or None, ensemble_size=self.ensemble,
                        processing_resolution=self.res or None, match_input_resolution=True, batch_size=self.batch,
                        generator=gen, output_type="pt").prediction.float()
        pred = out.view(n, 2, 3, *out.shape[-2:])                   # (N, targets, 3, H, W)
        maps = torch.cat([pred[:, 0], pred[:, 1, :2]], 1)           # albedo RGB, roughness, metallicity
        return maps.permute(0, 2, 3, 1).clamp(0, 1).to(images.device)


def build_marigold(size: str = "full", device="cpu", dtype: torch.dtype = torch.float32, seed: int = 0):
    """A MarigoldIntrinsicsPipeline with Marigold's architecture (`size` "full": SD 2's UNet with 12 input and 8
    output channels, its VAE and 23-layer text encoder; "tiny": the same blocks, narrow) and random weights from
    `seed`. Nothing is downloaded: the tokenizer is the offline byte-level one."""
    # heavy, optional (the diffusion extra): loaded only with a model
    from diffusers import AutoencoderKL, DDIMScheduler, MarigoldIntrinsicsPipeline, UNet2DConditionModel
    from transformers import CLIPTextConfig, CLIPTextModel

    _quiet_loaders()
    cfg = {"unet": MARIGOLD_UNET, "text": MARIGOLD_TEXT, "vae": MARIGOLD_VAE} if size == "full" else TINY
    state = torch.random.get_rng_state()
    torch.manual_seed(seed)
    try:
        unet = UNet2DConditionModel(**cfg["unet"])
        vae = AutoencoderKL(**cfg["vae"])
        tok = offline_tokenizer()
        te = CLIPTextModel(CLIPTextConfig(vocab_size=len(tok), bos_token_id=512, eos_token_id=513, pad_token_id=513,
                                          **cfg["text"]))
    finally:
        torch.random.set_rng_state(state)
    pipe = MarigoldIntrinsicsPipeline(unet=unet, vae=vae, scheduler=DDIMScheduler(**SCHEDULER), text_encoder=te,
                                      tokenizer=tok, prediction_type="intrinsics", target_properties=APPEARANCE,
                                      default_denoising_steps=4,
                                      default_processing_resolution=768 if size == "full" else 64)
    pipe.set_progress_bar_config(disable=True)
    return pipe.to(device) if dtype == torch.float32 else pipe.to(device, dtype)


def _load_marigold(source: str, device, dtype: torch.dtype):
    # heavy, optional (the diffusion extra): loaded only with a model
    from diffusers import MarigoldIntrinsicsPipeline

    _quiet_loaders()
    try:
        pipe = MarigoldIntrinsicsPipeline.from_pretrained(source, use_safetensors=True, local_files_only=True,
                                                          torch_dtype=dtype)
    except (OSError, ValueError, EnvironmentError) as e:
        if Path(source).exists():
            raise ModelError(f"{source}: cannot load a Marigold pipeline ({str(e).splitlines()[0][:200]})") from None
        raise _missing_marigold(source) from None
    pipe.set_progress_bar_config(disable=True)
    return pipe.to(device)


def load_demo(device: torch.device, batch: int = 8, folder: Path = DEMO_FOLDER, shaded: bool = True) -> DemoEstimator:
    # optional (the diffusion extra): only to read or write weights
    from safetensors import SafetensorError
    from safetensors.torch import load_file

    meta = folder / "roompainter.json"
    if not meta.is_file():
        raise ModelError(f"the demo PBR estimator's weights are not in the package ({folder}); reinstall "
                         f"RoomPainter, or train them with `python -m roompainter.training pbr --out DIR`")
    try:
        d = json.loads(meta.read_text())
        if d.get("view_context"):
            raise ModelError(f"{folder}: trained with the view-context branch (--view-context), which was measured, "
                             f"not shipped, and removed in 0.4.0; train it again without it")
        net = IntrinsicsNet(tuple(d["widths"]), bool(d.get("lit_input", False)), bool(d.get("geometry_input", False)))
        net.load_state_dict(load_file(str(folder / "model.safetensors")))
        level = None
        if "level" in d:
            got = {k: d["level"].get(k) for k in ("bins", "range", "eps")}
            if got != {"bins": lv.BINS, "range": lv.RANGE, "eps": lv.EPS}:
                raise ModelError(f"{folder}: its level model was fitted on other features ({got}); fit it again "
                                 f"with `python -m roompainter.training pbr --level-only`")
            tensors, hidden = load_file(str(folder / LEVEL_FILE)), int(d["level"]["hidden"])
            lnet, spread = lv.LevelNet(hidden), None
            lnet.load_state_dict({k: v for k, v in tensors.items() if not k.startswith(lv.SPREAD_PREFIX)})
            if d["level"].get("spread"):            # fitted with its spread net (files before it have none)
                spread = lv.LevelNet(hidden)
                spread.load_state_dict({k.removeprefix(lv.SPREAD_PREFIX): v for k, v in tensors.items()
                                        if k.startswith(lv.SPREAD_PREFIX)})
                spread = spread.to(device)
            tau = d["level"].get("tau")
            level = lv.LevelModel(lnet.to(device), float(d["level"]["sigma"]), spread,
                                  None if tau is None else float(tau))
    except (OSError, ValueError, KeyError, RuntimeError, TypeError, SafetensorError) as e:
        raise ModelError(f"{folder}: damaged PBR estimator ({str(e).splitlines()[0][:200]})") from None
    return DemoEstimator(net, device, batch, shaded, level)


def load_estimator(name: str, device="cpu", dtype: torch.dtype = torch.float32, steps: int = 0, ensemble: int = 1,
                   processing_res: int = 0, batch: int = 8, seed: int = 0, shaded: bool = True):
    """The estimator of a resolved name (resolve_estimator), on `device`; None for `none`. `shaded`: whether
    its input views have lighting in them (the demo estimator's `lit` plane; Marigold takes every view as lit)."""
    device = torch.device(device)
    if name == "none":
        return None
    if name == "demo":
        return load_demo(device, batch, shaded=shaded)
    if name.startswith("marigold-") and name in ESTIMATORS:
        pipe = build_marigold("full" if name == "marigold-random" else "tiny", device, dtype)
    elif name == "marigold" or Path(name).is_dir():
        folder = Path(name) if name != "marigold" else None
        if folder is not None and not (folder / "model_index.json").exists():
            return load_demo(device, batch, folder, shaded)  # a demo estimator trained here (roompainter.json)
        pipe = _load_marigold(str(folder) if folder else MARIGOLD_ID, device, dtype)
    else:
        raise ModelError(f"unknown PBR estimator '{name}' (expected {NAMES})")
    return MarigoldEstimator(pipe, name, steps, ensemble, processing_res, batch, seed)
