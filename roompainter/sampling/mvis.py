"""MVIS, the paper's Algorithm 1: N views sampled together, their x0 predictions merged in texture space at
the integration steps, and the merged texture rendered back as every view's x0.

    result = mvis(denoiser, schedule, views, cfg, valid, generator)
"""
from __future__ import annotations

from dataclasses import dataclass

import torch
from tqdm import tqdm

from ..config import Config, PhaseConfig
from ..diffusion.ddpm import DDPMSchedule
from ..diffusion.denoiser import Denoiser
from ..render.texturing import TextureSet
from ..texture.padding import pad_textures
from ..timing import CLOCK
from .noise import TextureNoise
from .schedule import step_plan
from .views import RigViews


@dataclass
class StageResult:
    textures: TextureSet        # merged from the final views, seam-padded
    painted: torch.Tensor       # (sum T^2,) bool
    images: torch.Tensor        # (N, H, W, 3) each view's final decoded image
    rendered: torch.Tensor      # (N, H, W, 3) the merged, padded texture rendered back into each view
    consistency_rmse: float     # RMSE between final images and the texture rendered back, foreground pixels
    known: torch.Tensor | None = None   # (N, H, W) stage 2: the painted coverage P the views started from
    steps: list | None = None            # the schedule.Step plan the stage ran


def consistency_rmse(images: torch.Tensor, rendered: torch.Tensor, mask: torch.Tensor) -> float:
    """RMSE over foreground pixels, RGB in [0, 1]."""
    if not mask.any():
        return 0.0
    d = (images - rendered)[mask]
    return float(d.pow(2).mean().sqrt())


def merge_views(views: RigViews, images: torch.Tensor, valid: torch.Tensor, cfg: Config,
           base: tuple[TextureSet, torch.Tensor] | None = None, instances: set[int] | None = None) -> StageResult:
    """Merge the final images, seam-pad, and measure how well the texture explains each view.

    `base` (textures, painted) is painted over: texels this rig did not paint keep the base's values.
    `instances`: the atlases the rig paints (only those need padding again).
    """
    tex, painted = views.projector.merge(images, cfg.texture.exp_end)
    if base is not None:
        btex, bpainted = base
        keep = ~painted
        tex.data[keep] = btex.data[keep]
        painted = painted | bpainted
    with CLOCK.section("projection_merge", painted.device):
        padded = pad_textures(tex, valid, painted, cfg.texture.pad_radius, instances)
    rendered = views.projector.render(padded)
    fg = views.mask
    return StageResult(padded, painted, images, rendered, consistency_rmse(images, rendered, fg))


def sample(denoiser: Denoiser, schedule: DDPMSchedule, views: RigViews, cfg: Config, steps: list,
           generator: torch.Generator, progress: bool, desc: str, after_step=None,
           x_init: torch.Tensor | None = None, on_step=None) -> torch.Tensor:
    """The sampling loop both stages share: noise -> guided eps -> x0 (texture-integrated at the integration
    steps) -> the sampler's step (`schedule`: DDPM, the paper's, or a diffusion.samplers.GridSampler).
    `after_step(step, x, noise)` may rewrite the new latents (MVRS's RePaint). `on_step(done, total)` is told
    after every step (the run folder's progress file); it reads nothing of the sampling. `x_init`: the latents at the
    first of `steps` (default pure noise; an edit's noised old texture). With `sampler.noise = "texture"` the
    starting and each step's fresh noise come from one noise texture (sampling/noise.py).

    Returns the final latents (N, 4, H/8, W/8).
    """
    s = cfg.sampler
    dev = denoiser.device
    n, h, w = views.gb.shape
    shape = (n, 4, h // 8, w // 8)
    shared = TextureNoise(views.projector) if s.noise == "texture" else None

    def fresh() -> torch.Tensor:
        z = torch.randn(shape, generator=generator, device=dev)
        return z if shared is None else shared.draw(z, generator)

    schedule.begin()
    x = fresh() if x_init is None else x_init
    emb = denoiser.encode_prompts(views.prompts, s.negative_prompt)
    emb.image = views.reference
    related = views.rig.related if s.attention else None
    control = views.control.to(dev)
    for i, st in enumerate(tqdm(steps, desc=desc, unit="step", disable=not progress, leave=False)):
        eps = denoiser.eps(x, st.t, emb, control, st.guidance, related)
        x0 = schedule.predict_x0(x, eps, st.t)
        if st.integrate:
            images = denoiser.decode(x0)
            tex, painted = views.projector.merge(images, st.exponent)
            x0 = denoiser.encode(views.composite(tex, painted, images))
        noise = fresh()
        x = schedule.step(x, x0, st.t, noise)
        if after_step is not None:
            x = after_step(st, x, noise)
        if on_step is not None:
            on_step(i + 1, len(steps))
    return x


def mvis(denoiser: Denoiser, schedule: DDPMSchedule, views: RigViews, cfg: Config, valid: torch.Tensor,
         generator: torch.Generator, progress: bool = False, desc: str = "stage 1",
         phases: PhaseConfig | None = None, on_step=None) -> StageResult:
    """Sample the rig's views with multi-view integrated sampling; returns the merged texture. `phases`: the
    stage's boundaries (schedule.stage_phases; default: resolved here for the views' size); `on_step`: as in
    `sample`."""
    steps = step_plan(schedule.timesteps, cfg.sampler, cfg.texture, "mvis", use_integration=cfg.sampler.use_mvis,
                 res=views.gb.shape[-1], alphas_cumprod=schedule.alphas_cumprod, phases=phases)
    x = sample(denoiser, schedule, views, cfg, steps, generator, progress, desc, on_step=on_step)
    r = merge_views(views, denoiser.decode(x), valid, cfg)
    r.steps = steps
    return r
