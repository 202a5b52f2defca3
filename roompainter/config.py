"""One configuration tree for every parameter of RoomPainter, with the paper's values as defaults.

The tree is a set of plain dataclasses. It loads from a JSON or TOML file (any subset of keys), takes
``section.key=value`` overrides from the command line, and is saved as JSON with every run, so a run folder
always says exactly which parameters produced it.

Units: lengths in metres, angles in degrees (converted to radians where cameras are built), timesteps as
fractions of T (the number of training timesteps, 1000 for Stable Diffusion).
"""
from __future__ import annotations

import dataclasses
import functools
import json
import math
import tomllib
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from .errors import ConfigError


@dataclass
class SceneConfig:
    """How a scene file is read."""

    up: Literal["auto", "y", "z"] = "auto"   # the source file's up axis
    scale: float = 1.0            # multiplies every coordinate (e.g. 0.01 for centimetres)
    split_components: bool = False  # a single mesh with no nodes/groups is split into connected components
    # Extra regular expressions (matched case-insensitively against node names) that mark room-frame parts,
    # on top of the built-in 3D-FRONT names (WallInner, Floor, Ceiling, Door, ...).
    room_frame_names: list[str] = field(default_factory=list)
    # When no node name marks a room frame: an instance whose horizontal footprint covers at least this
    # fraction of the scene's footprint (a floor or ceiling slab) is taken as room frame. 0 disables it.
    frame_footprint_fraction: float = 0.8


@dataclass
class AtlasConfig:
    """UV unwrapping (xatlas) and texture sizes; one atlas (texture) per instance."""

    texels_per_metre: float = 256.0   # texel-density target: texture side grows with sqrt(surface area)
    min_size: int = 128               # texture side bounds, texels
    max_size: int = 2048
    size_multiple: int = 64           # texture sides are rounded up to a multiple of this
    padding: int = 4                  # gutter between charts, texels
    # "auto": a mesh's own UVs are kept where they form a usable atlas (atlas.check_uvs: one unit tile, little
    # overlap and few degenerate faces, a texel density near the target), else xatlas unwraps it; "keep": kept
    # wherever they are usable at all (inside one tile, no overlap test); "unwrap": always xatlas.
    uvs: Literal["auto", "keep", "unwrap"] = "auto"
    max_overlap: float = 0.01         # "auto": at most this share of the UV area covered twice
    max_degenerate: float = 0.01      # "auto": at most this share of the faces with zero UV area
    max_density_ratio: float = 4.0    # "auto": texel density within this factor of texels_per_metre
    max_unwrap_triangles: int = 2_000_000   # a mesh this large is refused rather than unwrapped (give it UVs)
    workers: int = 0                  # unwrapping processes (0: one per core); 1 unwraps in this process
    cache: bool = True                # unwrap results cached on disk, keyed by mesh content
    cache_dir: str = ""               # "" = $ROOMPAINTER_CACHE or ~/.cache/roompainter


@dataclass
class CircleRigConfig:
    """Cameras on a circle around the room centre, looking at the centre: stage 1 (MVIS, `rigs.global_`) and the
    room frame's stage 2 (MVRS, `rigs.room`: more views, a wider FOV)."""

    views: int = 6
    radius_fraction: float = 0.5      # circle radius = this x the room's shortest horizontal axis
    fov_deg: float = 60.0             # vertical field of view
    height_fraction: float = 0.5      # camera height between floor (0) and ceiling (1)
    # Stage 1's related views on each side (left and right neighbour); stage 2 relates all of a rig's views.
    neighbours: int = 1


@dataclass
class FurnitureRigConfig:
    """Stage 2 (MVRS) for one furniture piece: views around it, looking at its centre."""

    views: int = 9
    distance_factor: float = 0.95     # camera distance = this x the bounding-box diagonal
    fov_deg: float = 60.0
    ring_elevation_deg: float = 25.0  # all views but the top ones sit on a ring at this elevation
    top_views: int = 1                # views looking down on the piece
    top_elevation_deg: float = 70.0
    # Views from below (beyond the paper, whose rigs never see a piece's underside): added to the rig of a piece
    # whose downward-facing surface above the floor (higher than `underside_clearance_m`) is at least
    # `underside_min_share` of its area (a table top: about half). 0 = the paper's rig.
    underside_views: int = 0
    underside_elevation_deg: float = -35.0
    underside_min_share: float = 0.2
    underside_clearance_m: float = 0.1


@dataclass
class RigsConfig:
    global_: CircleRigConfig = field(default_factory=CircleRigConfig)
    room: CircleRigConfig = field(default_factory=lambda: CircleRigConfig(views=12, fov_deg=80.0))
    furniture: FurnitureRigConfig = field(default_factory=FurnitureRigConfig)
    wall_margin: float = 0.05         # cameras stay this far inside the room's bounds, metres
    near: float = 0.02                # clip planes, metres
    far: float = 100.0


@dataclass
class RenderConfig:
    res: int = 0                      # view resolution, pixels (square); 0 = the model's native size (SDXL 1024)
    backend: Literal["gl", "torch"] = "gl"   # moderngl (EGL/OSMesa), or the pure-torch reference rasterizer
    previews: int = 10                # novel views rendered after painting (metrics and previews/)
    preview_res: int = 512
    preview_min_share: float = 0.3    # each preview sees at least this share of the instances (export.py)


@dataclass
class TextureConfig:
    """Back-projection, dynamic merge and seam padding."""

    exp_start: float = 1.0            # dynamic-merge exponent at the first sampling step ...
    exp_end: float = 6.0              # ... rising linearly to this at the last
    gamma: float = 1e-6               # keeps the merge finite where no view sees a texel
    # Two-band merge (beyond the paper, which merges whole views with exp(t)): each view is split into a blur
    # of detail_sigma_px pixels and the fine rest; the blur merges with exp(t), the fine rest with
    # max(exp(t), detail_exponent), i.e. from the best-facing view almost alone (texture/merge.py
    # `band_merge`). Tuned on the demo model, so only its profile sets it; 0 = the paper's one-band merge.
    detail_exponent: float = 0.0
    detail_sigma_px: float = 1.5
    # Merge weights falling linearly over this many pixels to each view's border (beyond the paper, whose
    # weights are the similarity masks alone): the demo model's decoded images drift in colour at their
    # borders. Only the demo profile sets it; 0 = the paper's weights.
    border_feather_px: float = 0.0
    depth_tolerance: float = 0.01     # a texel is visible when |z_texel - z_buffer| <= this x z_buffer
    pad_radius: int = 8               # unpainted texels this close (texels) to painted ones are filled
    background: tuple[float, float, float] = (0.0, 0.0, 0.0)  # colour where no texture is painted


@dataclass
class PhaseConfig:
    """Phase boundaries over t, as fractions of T, from the paper's supplement (A.3 and A.4)."""

    first_end: float                  # T..first_end: plain (MVIS) or RePaint (MVRS)
    integrate_end: float = 0.5        # first_end..integrate_end: texture integration every step
    alternate_end: float = 0.3        # integrate_end..alternate_end: every other step; then plain to 0


@dataclass
class SamplerConfig:
    # The sampler (diffusion/samplers.py): "ddpm", the paper's; "ddim" (with `eta`) and "dpmpp-2m" (DPM-Solver++
    # 2M) for any model in fewer steps; "tcd", "lcm" and "euler-trailing" for distilled models (sdxl-fast's
    # LoRAs, demo-fast). Each puts the texture-integrated x0 between the model call and its step.
    kind: Literal["ddpm", "ddim", "dpmpp-2m", "tcd", "lcm", "euler-trailing"] = "ddpm"
    steps: int = 50
    eta: float = 0.0                  # ddim: 0 deterministic, 1 DDPM's variance
    tcd_gamma: float = 0.3            # tcd: the share of each step re-noised (its scheduler's eta; 0 deterministic)
    original_steps: int = 50          # lcm, tcd: the grid the model was distilled on; their steps are taken from it
    # Where each step's fresh noise comes from: "view" (the paper), drawn per view; "texture" (Consistency²,
    # beyond the paper), one Gaussian texture per instance rendered into every view (sampling/noise.py), so
    # the views' new noise agrees where they see the same surface; background and uncovered latents keep view
    # noise.
    noise: Literal["view", "texture"] = "view"
    # A grid of at most this many steps is too coarse for the phases: every step after the first integrates
    # (MVRS keeps RePaint where the phases say in the first half of the steps, never in the second), as
    # Consistency² merges at every step of 4 (schedule.step_plan).
    few_steps: int = 8
    train_timesteps: int = 1000
    # Classifier-free guidance, linear over the steps (the paper's 10 -> 7, for SDXL). A model's profile may
    # recommend its own pair (the demo model's 5 -> 3.5); see Config.apply_profile.
    guidance_start: float = 10.0
    guidance_end: float = 7.0
    controlnet_scale: float = 1.0
    mvis: PhaseConfig = field(default_factory=lambda: PhaseConfig(first_end=0.9))
    mvrs: PhaseConfig = field(default_factory=lambda: PhaseConfig(first_end=0.8))
    # The view size (px) at which the phase boundaries above hold. 0 (the paper): the fractions as written at
    # every size. N > 0 (beyond the paper; the demo model's profile sets 1024): views of another size use the
    # boundaries moved to the same signal-to-noise ratio scaled by (N / size)^2 (sampling/schedule.py
    # `phases_at`), since a small view's layout forms at smaller t.
    phase_reference_res: int = 0
    sigma: float = 0.01               # an instance covering more than this share of a view's pixels is named
    negative_prompt: str = ""
    chunk: int = 8                    # views per UNet batch (x2 for guidance): bounds memory
    attention: bool = True            # related-view attention (--no-attn turns it off)
    # The paper puts related-view attention in the denoising U-Net; true adds it to the ControlNet's
    # self-attention layers too (what RoomPainter did before 0.2).
    attention_in_controlnet: bool = False
    repaint: bool = True              # MVRS keeps the painted latents under P (RePaint); false: an ablation
    # A latent counts as painted (known) where at least this share of its 8x8 pixel block is painted: 1.0
    # keeps black unpainted pixels at hole borders out of the known content.
    repaint_threshold: float = 1.0
    use_mvis: bool = True             # --no-mvis: sample views independently, merge at the end
    use_mvrs: bool = True             # --no-mvrs: stage 1 only


@dataclass
class ModelConfig:
    name: str = "auto"                # auto, demo, demo-fast, tiny, sdxl, sdxl-fast, sdxl-small, sd15, ..., a folder
    # auto: bf16 on CUDA, fp32 on CPU
    dtype: Literal["auto", "fp32", "float32", "bf16", "bfloat16", "fp16", "float16"] = "auto"
    fp16_fix_vae: bool = False
    # A LoRA fused into the UNet (diffusion/lora.py): a name of its table (tcd, lightning-4, lightning-8, lcm), a
    # hub id ("h1t/TCD-SDXL-LoRA", or "repo:file.safetensors"), or a local file or folder; "" none. sdxl-fast
    # is sdxl with its default, tcd.
    lora: str = ""
    lora_scale: float = 1.0


@dataclass
class ReferenceConfig:
    """Reference images (beyond the paper: IP-Adapter, diffusion/adapters.py). None by default: the paper's
    text-only painting."""

    image: str = ""                   # the room's reference: every view of both stages is conditioned on it
    # instance name -> its own reference: its stage-2 rig, and in stage 1 as `instance_stage1` says
    instances: dict[str, str] = field(default_factory=dict)
    scale: float = 1.0                # the image attention's weight (diffusers' default); 0 reads no image
    adapter: str = "auto"             # auto (the model's: demo's own, or ip-adapter_sdxl), or a name of its table
    # Where an instance's own image acts in stage 1. "masked": inside that instance's pixels of each view (masked
    # image attention; the rest of each view reads the room's image, if any). "none": not at all, so stage 1
    # paints as it would without the image, and that instance's stage-1 paint is not kept into stage 2, whose
    # rig paints it from its image alone (no RePaint of stage 1's colours). A model that keeps one style across
    # an image pulls the rest of the room towards a masked image; "none" leaves every other instance as it was.
    instance_stage1: Literal["masked", "none"] = "masked"


@dataclass
class PbrConfig:
    """The intrinsics step after stage 2 (beyond the paper, which paints colour only): per-view albedo, roughness
    and metallic from an estimator, merged into each atlas as the colour is (intrinsics/bake.py)."""

    # a name of the estimator table (intrinsics/estimators.py ESTIMATORS: auto, the default, is Marigold where
    # its weights are in the local cache, demo with the demo model, else none) or a local folder
    estimator: str = "auto"
    steps: int = 0                    # Marigold's denoising steps (0: the model's own default, 4 for v1.1)
    ensemble: int = 1                 # Marigold's ensemble size
    processing_res: int = 0           # Marigold's processing resolution, pixels (0: the model's own default)
    batch: int = 4                    # views per estimator call: bounds memory
    # Whether the painted views have lighting in them, as SDXL paints (the paper's model); the demo model paints
    # unlit albedo, and its profile sets false. The demo estimator takes it as an input (intrinsics/net.py).
    shaded_input: bool = True
    # "part": one roughness (the mean) and one metallic (the median) per part (a furniture piece whole; the room
    # frame's floor, walls and ceiling apart: intrinsics/consensus.py), for painting models whose objects are one
    # material; "none": per texel, as merged. The demo model's profile sets "part".
    consensus: Literal["none", "part"] = "none"


@dataclass
class ExportConfig:
    # The GLB's base colour where the PBR step ran: "albedo" (the estimate, lit by the viewer's lights) or
    # "painted" (the painted texture, its painted lighting included). The OBJ's map_Kd is always the painting.
    base_color: Literal["albedo", "painted"] = "albedo"


@dataclass
class Config:
    prompt: str = "A Chinese style bedroom"
    seed: int = 0
    # Instance name -> its own text in stage-2 prompts, in place of its category ("red leather double bed":
    # "A Chinese-style red leather double bed, side view"). Stage 1 names pieces by category as before.
    instance_prompts: dict[str, str] = field(default_factory=dict)
    scene: SceneConfig = field(default_factory=SceneConfig)
    atlas: AtlasConfig = field(default_factory=AtlasConfig)
    rigs: RigsConfig = field(default_factory=RigsConfig)
    render: RenderConfig = field(default_factory=RenderConfig)
    texture: TextureConfig = field(default_factory=TextureConfig)
    sampler: SamplerConfig = field(default_factory=SamplerConfig)
    model: ModelConfig = field(default_factory=ModelConfig)
    pbr: PbrConfig = field(default_factory=PbrConfig)
    export: ExportConfig = field(default_factory=ExportConfig)
    reference: ReferenceConfig = field(default_factory=ReferenceConfig)

    def __post_init__(self) -> None:
        # Dotted key -> where it was given ("file", "--set", or the CLI flag that set it); a model profile's
        # recommendations never replace them. The keys a profile set are kept apart, in _profile.
        self._given: dict[str, str] = {}
        self._profile: set[str] = set()

    def given(self, key: str) -> bool:
        """Whether `key` ("sampler.guidance_start") was set by a config file, an override or a CLI flag."""
        return key in self._given

    def source(self, key: str) -> str:
        """Where the value of dotted `key` comes from: "file", "--set", a CLI flag ("--steps"), "profile" (the
        model's recommendation) or "default"."""
        return self._given.get(key) or ("profile" if key in self._profile else "default")

    def apply_profile(self, values: dict[str, Any]) -> dict[str, Any]:
        """Take the values a model's profile recommends ({"sampler.guidance_start": 5.0, ...}, dotted keys) where
        the user gave nothing: a key (or a group of keys that only make sense together, PROFILE_GROUPS: the
        guidance pair, the two-band merge) is set when no file, override or flag gave any of it and it is still
        at its default, else the whole group keeps the config's values (so a user's guidance_end never meets a
        model's guidance_start). Returns what was set, {dotted key: value}. An unknown or ill-typed key raises
        ConfigError, naming it."""
        defaults = Config()
        todo: dict[str, Any] = {}
        for key, v in values.items():
            node, leaf, name = _resolve(self, key)
            if dataclasses.is_dataclass(getattr(node, leaf)):
                raise ConfigError(f"config key '{key}' is a section, not a value")
            todo[name] = _typed(v, _field_types(type(node))[leaf], key)
        groups: list[list[str]] = []
        for key in todo:
            group = next((g for g in PROFILE_GROUPS if key in g), (key,))
            members = [k for k in group if k in todo]
            if members not in groups:
                groups.append(members)
        applied: dict[str, Any] = {}
        for members in groups:
            # A value already at the recommendation counts as untouched, so applying twice reports the same.
            if any(self.given(k) or _get(self, k) not in (_get(defaults, k), todo[k]) for k in members):
                continue
            for k in members:
                node, leaf, _ = _resolve(self, k)
                setattr(node, leaf, todo[k])
                self._profile.add(k)
                applied[k] = todo[k]
        return applied

    def differs_from(self, other: "Config", skip: tuple[str, ...] = ()) -> dict[str, tuple[Any, Any]]:
        """{dotted key: (this value, other's value)} for every leaf that differs, but the keys under `skip`."""
        a, b = flatten(self.to_dict()), flatten(other.to_dict())
        return {k: (a[k], b.get(k)) for k in a if a[k] != b.get(k) and not any(
            k == s or k.startswith(s + ".") for s in skip)}

    # -- serialisation -------------------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        return _to_dict(self)

    def save(self, path: str | Path) -> None:
        Path(path).write_text(json.dumps(self.to_dict(), indent=2) + "\n")

    @classmethod
    def from_dict(cls, data: dict[str, Any], saved: bool = False) -> "Config":
        """The config of `data` (any subset of keys). `saved`: the config.json of a run folder, where keys an
        earlier version wrote and this one removed (REMOVED) are passed over, so older runs still load."""
        if not isinstance(data, dict):
            raise ConfigError(f"a config must be a table/object of keys (got a {type(data).__name__})")
        cfg = cls()
        _update(cfg, data, "", cfg._given, saved)
        atlas = data.get("atlas")
        if saved and isinstance(atlas, dict) and "uvs" not in atlas:
            # A run made before atlas.uvs: it kept UVs only where keep_existing_uvs said so.
            cfg.atlas.uvs = "keep" if atlas.get("keep_existing_uvs") else "unwrap"
        return cfg

    @classmethod
    def load(cls, path: str | Path, saved: bool = False) -> "Config":
        path = Path(path)
        try:
            text = path.read_text()
        except OSError as e:
            raise ConfigError(f"{path}: cannot read config ({e.strerror})") from None
        try:
            data = tomllib.loads(text) if path.suffix == ".toml" else json.loads(text)
        except (ValueError, tomllib.TOMLDecodeError) as e:
            raise ConfigError(f"{path}: not valid {'TOML' if path.suffix == '.toml' else 'JSON'} ({e})") from None
        return cls.from_dict(data, saved)

    def validate(self) -> "Config":
        """Raise ConfigError, naming the key, for a value no run can use (0 steps, a negative size, phase
        boundaries out of order); returns self."""
        for key, v in flatten(self.to_dict()).items():      # NaN and infinity are no setting of anything
            for x in v if isinstance(v, list) else [v]:
                if isinstance(x, float) and not math.isfinite(x):
                    raise ConfigError(f"config key '{key}' must be a finite number (got {v!r})")
        for key, value, options in _literals(self):
            if value not in options:
                *rest, last = (f"'{o}'" for o in options)
                raise ConfigError(f"config key '{key}' must be {', '.join(rest)} or {last} (got {value!r})")
        for key, ok, want in _CHECKS:
            node: Any = self
            for part in key.split("."):
                node = getattr(node, part)
            if not ok(node):
                raise ConfigError(f"config key '{key}' must be {want} (got {node!r})")
        for name in ("mvis", "mvrs"):
            ph = getattr(self.sampler, name)
            if not 1.0 >= ph.first_end >= ph.integrate_end >= ph.alternate_end >= 0.0:
                raise ConfigError(f"config keys 'sampler.{name}.*': phase boundaries must satisfy 1 >= first_end "
                                  f">= integrate_end >= alternate_end >= 0 (got {ph.first_end}, "
                                  f"{ph.integrate_end}, {ph.alternate_end})")
        if self.sampler.kind in ("lcm", "tcd") and self.sampler.steps > self.sampler.original_steps:
            raise ConfigError(f"config key 'sampler.steps' must be at most sampler.original_steps "
                              f"({self.sampler.original_steps}) with the {self.sampler.kind} sampler; got "
                              f"{self.sampler.steps}")
        if self.sampler.steps > self.sampler.train_timesteps:
            raise ConfigError(f"config key 'sampler.steps' must be at most sampler.train_timesteps "
                              f"({self.sampler.train_timesteps}); got {self.sampler.steps}")
        if self.rigs.far <= self.rigs.near:
            raise ConfigError(f"config key 'rigs.far' must be larger than rigs.near ({self.rigs.near})")
        if self.atlas.max_size < self.atlas.min_size:
            raise ConfigError(f"config key 'atlas.max_size' must be at least atlas.min_size ({self.atlas.min_size})")
        return self

    def override(self, assignments: list[str], source: str = "--set") -> "Config":
        """Apply ``section.key=value`` strings in place (``rigs.global_.views=8``); returns self. `source` says
        where they came from (a CLI flag that sets a key passes its own name)."""
        for a in assignments:
            if "=" not in a:
                raise ConfigError(f"override '{a}' is not of the form section.key=value")
            key, value = a.split("=", 1)
            node, leaf, name = _resolve(self, key.strip())
            setattr(node, leaf, _coerce(value, _field_types(type(node))[leaf], key))
            self._given[name] = source
        return self


def _at_least(lo: float):
    return lambda v: v >= lo


def _fov(v: float) -> bool:
    return 0.0 < v < 180.0


# The largest texture or render target side the GL rasterizer is sure to have (GL_MAX_TEXTURE_SIZE of llvmpipe
# and of NVIDIA's drivers).
MAX_TEXTURE = 16384

# (key, test, what the error says the value must be) for Config.validate.
_CHECKS: list[tuple[str, Any, str]] = [
    ("scene.scale", lambda v: v > 0, "positive"),
    ("scene.frame_footprint_fraction", lambda v: 0.0 <= v <= 1.0, "in [0, 1]"),
    ("sampler.guidance_start", _at_least(0), "at least 0"),
    ("sampler.guidance_end", _at_least(0), "at least 0"),
    ("sampler.controlnet_scale", _at_least(0), "at least 0"),
    ("atlas.max_size", lambda v: v <= MAX_TEXTURE, f"at most {MAX_TEXTURE} (the GL texture limit)"),
    ("render.preview_res", lambda v: v <= MAX_TEXTURE, f"at most {MAX_TEXTURE}"),
    ("sampler.steps", _at_least(1), "at least 1"),
    ("reference.scale", lambda v: 0.0 <= v <= 10.0, "in [0, 10]"),
    ("sampler.eta", lambda v: 0.0 <= v <= 1.0, "in [0, 1]"),
    ("sampler.tcd_gamma", lambda v: 0.0 <= v < 1.0, "in [0, 1)"),
    ("sampler.original_steps", _at_least(1), "at least 1"),
    ("sampler.few_steps", _at_least(0), "at least 0 (0: the phases at every step count)"),
    ("sampler.train_timesteps", _at_least(2), "at least 2"),
    ("sampler.chunk", _at_least(1), "at least 1"),
    ("sampler.phase_reference_res", _at_least(0), "at least 0 (0: the boundaries as written at every size)"),
    ("sampler.sigma", lambda v: 0.0 <= v < 1.0, "in [0, 1)"),
    ("render.res", lambda v: v >= 0 and v % 8 == 0, "0 (the model's size) or a positive multiple of 8"),
    ("render.previews", _at_least(1), "at least 1 (novel_view_unpainted is measured on them)"),
    ("render.preview_res", _at_least(8), "at least 8"),
    ("render.preview_min_share", lambda v: 0.0 <= v <= 1.0, "in [0, 1]"),
    ("sampler.repaint_threshold", lambda v: 0.0 < v <= 1.0, "in (0, 1]"),
    ("atlas.min_size", _at_least(8), "at least 8"),
    ("atlas.size_multiple", _at_least(1), "at least 1"),
    ("atlas.texels_per_metre", lambda v: 0 < v <= 1e6, "positive and at most 1e6 (a texel per micrometre)"),
    ("atlas.padding", _at_least(0), "at least 0"),
    ("atlas.max_overlap", lambda v: 0.0 <= v <= 1.0, "in [0, 1]"),
    ("atlas.max_degenerate", lambda v: 0.0 <= v <= 1.0, "in [0, 1]"),
    ("atlas.max_density_ratio", _at_least(1), "at least 1"),
    ("atlas.max_unwrap_triangles", _at_least(1), "at least 1"),
    ("atlas.workers", _at_least(0), "at least 0 (0: one per core)"),
    ("rigs.global_.views", _at_least(1), "at least 1"),
    ("rigs.room.views", _at_least(1), "at least 1"),
    ("rigs.furniture.views", _at_least(1), "at least 1"),
    ("rigs.furniture.top_views", _at_least(0), "at least 0"),
    ("rigs.furniture.underside_views", _at_least(0), "at least 0"),
    ("rigs.global_.fov_deg", _fov, "between 0 and 180 degrees"),
    ("rigs.room.fov_deg", _fov, "between 0 and 180 degrees"),
    ("rigs.furniture.fov_deg", _fov, "between 0 and 180 degrees"),
    ("rigs.near", lambda v: v > 0, "positive"),
    ("texture.pad_radius", _at_least(0), "at least 0"),
    ("texture.gamma", lambda v: v > 0, "positive"),
    ("texture.depth_tolerance", lambda v: v > 0, "positive"),
    ("texture.detail_exponent", _at_least(0), "at least 0"),
    ("texture.detail_sigma_px", lambda v: v > 0, "positive"),
    ("texture.border_feather_px", _at_least(0), "at least 0"),
    ("pbr.steps", _at_least(0), "at least 0 (0: the estimator's own default)"),
    ("pbr.ensemble", _at_least(1), "at least 1"),
    ("pbr.processing_res", lambda v: v >= 0 and v % 8 == 0, "0 (the estimator's default) or a multiple of 8"),
    ("pbr.batch", _at_least(1), "at least 1"),
]


# Keys that earlier versions had, and why they went: a config file that still sets one is told so.
REMOVED = {
    "stage2": "stage 2 always renders each instance alone, as the paper decouples it (0.3 removed the "
              "'scene' context, its fill views and camera moves)",
    "rigs.fill": "the hole-filling views existed only for the removed stage2.context = 'scene'",
    "rigs.furniture.max_fov_deg": "it applied only to the removed stage2.context = 'scene'",
    "atlas.keep_existing_uvs": "atlas.uvs chooses the UVs now ('auto', the default, keeps usable ones; 'keep'; "
                               "'unwrap')",
    "edit": "an edit's settings are its command's options (recorded in the run's metrics, 'edits')",
}


def _removed(full: str) -> str | None:
    parts = full.split(".")
    return next((REMOVED[".".join(parts[:i])] for i in range(1, len(parts) + 1) if ".".join(parts[:i]) in REMOVED),
                None)


def _field_name(node: Any, name: str, full: str) -> str:
    names = {f.name for f in dataclasses.fields(node)} if dataclasses.is_dataclass(node) else set()
    for cand in (name, name + "_", name.replace("-", "_")):
        if cand in names:
            return cand
    why = _removed(full)
    if why:
        raise ConfigError(f"config key '{full}' was removed: {why}")
    raise ConfigError(f"unknown config key '{full}'")


# Profile keys that apply together or not at all (Config.apply_profile).
PROFILE_GROUPS = (("sampler.guidance_start", "sampler.guidance_end"),
                  ("texture.detail_exponent", "texture.detail_sigma_px"))


def _resolve(cfg: Any, key: str) -> tuple[Any, str, str]:
    """(section object, field name, dotted key as the config spells it) of dotted `key` ("rigs.global.views"
    finds rigs.global_.views); ConfigError naming `key` for a key the tree has not."""
    *parents, leaf = key.split(".")
    node, path = cfg, []
    for p in parents:
        path.append(_field_name(node, p, key))
        node = getattr(node, path[-1])
    leaf = _field_name(node, leaf, key)
    return node, leaf, ".".join([*path, leaf])


def _get(cfg: Any, key: str) -> Any:
    node, leaf, _ = _resolve(cfg, key)
    return getattr(node, leaf)


def flatten(d: dict, prefix: str = "", keep: tuple[str, ...] = ("instance_prompts",)) -> dict[str, Any]:
    """Nested tables as {dotted key: value}; the tables named in `keep` stay whole (they are values)."""
    out: dict[str, Any] = {}
    for k, v in d.items():
        if isinstance(v, dict) and k not in keep:
            out.update(flatten(v, f"{prefix}{k}.", keep))
        else:
            out[prefix + k] = v
    return out


def override_text(v: Any) -> str:
    """A value as an override's text, which Config.override reads back to the same value."""
    if isinstance(v, bool):
        return str(v).lower()
    return json.dumps(list(v)) if isinstance(v, (list, tuple)) else str(v)


@functools.lru_cache(maxsize=None)
def _field_types(cls: type) -> dict[str, Any]:
    # Cached: resolving the annotations is most of a validate(), which planning runs per room of a house.
    return typing.get_type_hints(cls)


def _literals(node: Any, prefix: str = ""):
    """(dotted key, value, its options) of every Literal field below `node`, the fields that take one of a few
    names."""
    for name, ftype in _field_types(type(node)).items():
        value = getattr(node, name)
        if dataclasses.is_dataclass(value):
            yield from _literals(value, f"{prefix}{name}.")
        elif typing.get_origin(ftype) is Literal:
            yield f"{prefix}{name}", value, typing.get_args(ftype)


def _coerce(text: str, ftype: Any, key: str) -> Any:
    origin = typing.get_origin(ftype)
    try:
        if ftype is bool:
            low = text.strip().lower()
            if low not in ("1", "0", "true", "false", "yes", "no", "on", "off"):
                raise ValueError(text)
            return low in ("1", "true", "yes", "on")
        if ftype in (int, float, str) or origin is Literal:        # a Literal's options: Config.validate
            return str(text) if origin is Literal else ftype(text)
        if origin in (list, tuple):
            value = json.loads(text) if text.strip().startswith("[") else [v for v in text.split(",") if v]
            (inner, *_) = typing.get_args(ftype) or (str,)
            value = [inner(v) for v in value]
            return tuple(value) if origin is tuple else value
    except (ValueError, TypeError):
        raise ConfigError(f"config key '{key}': cannot read '{text}' as {getattr(ftype, '__name__', ftype)}") from None
    if origin is dict:
        raise ConfigError(f"config key '{key}' is a table: give it in a config file (or --instance-prompt NAME=TEXT)")
    raise ConfigError(f"config key '{key}' is a section, not a value")


def _to_dict(obj: Any) -> Any:
    if dataclasses.is_dataclass(obj):
        return {f.name: _to_dict(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
    if isinstance(obj, dict):
        return {k: _to_dict(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_to_dict(v) for v in obj]
    return obj


def _update(node: Any, data: dict[str, Any], prefix: str, given: dict[str, str], saved: bool = False) -> None:
    """Set `data`'s keys on `node` (a section at dotted `prefix`), recording each leaf's dotted key in `given`;
    `saved`: pass over removed keys (see Config.from_dict)."""
    types = _field_types(type(node))
    for k, v in data.items():
        if saved and _removed(prefix + k):
            continue
        name = _field_name(node, k, prefix + k)
        cur = getattr(node, name)
        if dataclasses.is_dataclass(cur):
            if not isinstance(v, dict):
                raise ConfigError(f"config key '{prefix}{k}' is a section; give it a table/object")
            _update(cur, v, f"{prefix}{name}.", given, saved)
        else:
            setattr(node, name, _typed(v, types[name], prefix + k))
            given[prefix + name] = "file"


def _typed(v: Any, ftype: Any, key: str) -> Any:
    """A value from a config file, checked against its field's type: 2.5 is not a step count, "abc" is not
    a resolution and 3 is not a prompt (JSON and TOML carry types, so nothing is converted but int -> float
    and list -> tuple)."""
    origin = typing.get_origin(ftype)
    number = not isinstance(v, bool)
    ok, want = {bool: (isinstance(v, bool), "true or false"), int: (number and isinstance(v, int), "a whole number"),
                float: (number and isinstance(v, (int, float)), "a number"), str: (isinstance(v, str), "a string"),
                Literal: (isinstance(v, str), "a string"),
                dict: (isinstance(v, dict) and all(isinstance(a, str) and isinstance(b, str) for a, b in v.items()),
                       "a table of names to strings"),
                list: (isinstance(v, (list, tuple)), "a list"), tuple: (isinstance(v, (list, tuple)), "a list"),
                }.get(origin or ftype, (True, ""))
    if not ok:
        raise ConfigError(f"config key '{key}' must be {want} (got {v!r})")
    if ftype is float:
        return float(v)
    if origin in (list, tuple):
        (inner, *_) = typing.get_args(ftype) or (str,)
        items = [_typed(x, inner, key) for x in v]
        return tuple(items) if origin is tuple else items
    return dict(v) if origin is dict else v
