"""MVRS, the paper's Algorithm 2: repaint one instance from its own rig, keeping what stage 1 painted.

The paper decouples the room into its K instances and runs MVRS on each alone: the rig's G-buffers, depth
control, painted mask P^n and rendered stage-1 image I_MVIS^n hold instance k only, on an empty background.

The stage-1 texture is rendered into the instance's views (I_MVIS) with its painted coverage (P). Early steps
are RePaint: the painted latents, noised to the step, replace the sampled ones under P. The middle steps add
the texture merge of MVIS (with RePaint), then come alternating and plain steps.
"""
from __future__ import annotations

import torch
import torch.nn.functional as F

from ..cameras import furniture_rig, piece_front, room_rig
from ..config import Config, PhaseConfig
from ..diffusion.ddpm import DDPMSchedule
from ..diffusion.denoiser import Denoiser
from ..diffusion.prompts import direction_word, furniture_prompt, room_frame_prompt
from ..render.texturing import TextureSet
from .mvis import StageResult, merge_views, sample
from .schedule import step_plan
from .views import RigViews, prepare


def latent_mask(coverage: torch.Tensor, factor: int = 8, threshold: float = 1.0) -> torch.Tensor:
    """(N, H, W) painted coverage in [0, 1] -> (N, 1, H/8, W/8) float mask of the latents that count as
    painted: those whose factor x factor pixel block has at least `threshold` mean coverage (1.0: the whole
    block; a rounding slack of 1e-4 keeps bilinear sums of 0.99999994 in)."""
    m = F.avg_pool2d(coverage[:, None].float(), factor)
    return (m >= threshold - 1e-4).float()


def mvrs(denoiser: Denoiser, schedule: DDPMSchedule, views: RigViews, cfg: Config, valid: torch.Tensor,
         base: tuple[TextureSet, torch.Tensor], generator: torch.Generator, progress: bool = False,
         desc: str = "stage 2", init: TextureSet | None = None, strength: float = 1.0,
         phases: PhaseConfig | None = None, on_step=None) -> StageResult:
    """Repaint the instance the rig's projector paints, starting from `base` (stage-1 textures, painted).

    Editing (SDEdit): with `strength` S < 1, `init` (the instance's old texture) rendered into the views and
    noised to the first step at or below S x T starts the sampling, and the steps above it are skipped, so
    the old layout stays and its look changes; S = 1 samples from pure noise. `phases`: the stage's boundaries
    (schedule.stage_phases; default: resolved here for the views' size). `on_step(done, total)`: told after
    every step (mvis.sample).
    """
    tex1, painted1 = base
    # The painted views and mask (P^n), from the stage-1 texture.
    rendered = views.projector.render(tex1.with_coverage(painted1), background=(0.0, 0.0, 0.0, 0.0))
    cov = rendered[..., 3] * views.gb.mask.to(rendered.device)
    p_lat = latent_mask(cov, threshold=cfg.sampler.repaint_threshold)
    x_known = denoiser.encode(rendered[..., :3])

    def repaint(st, x, noise):
        if not (st.repaint and cfg.sampler.repaint):
            return x
        known = schedule.add_noise(x_known, noise, schedule.prev(st.t))
        return p_lat * known + (1 - p_lat) * x

    steps = step_plan(schedule.timesteps, cfg.sampler, cfg.texture, "mvrs", use_integration=cfg.sampler.use_mvis,
                 res=views.gb.shape[-1], alphas_cumprod=schedule.alphas_cumprod, phases=phases)
    x_init = None
    if init is not None and strength < 1.0:
        steps = [st for st in steps if st.t <= strength * cfg.sampler.train_timesteps] or steps[-1:]
        z_old = denoiser.encode(views.projector.render(init, background=(0.0, 0.0, 0.0)))
        noise = torch.randn(z_old.shape, generator=generator, device=z_old.device)
        x_init = schedule.add_noise(z_old, noise, steps[0].t)
    x = sample(denoiser, schedule, views, cfg, steps, generator, progress, desc, after_step=repaint,
               x_init=x_init, on_step=on_step)
    r = merge_views(views, denoiser.decode(x), valid, cfg, base=base, instances=views.projector.paint_instances)
    r.known, r.steps = cov, steps
    return r


def instance_rig(scene, k: int, cfg: Config, res: int):
    """The stage-2 rig of instance k: the room rig for the room frame, else its furniture rig."""
    inst = scene.instances[k]
    return room_rig(scene, cfg.rigs, res) if inst.is_room_frame else furniture_rig(scene, inst, cfg.rigs, res)


def instance_views(scene, k: int, cfg: Config, res: int, rast, maps, sizes) -> RigViews:
    """Instance k's stage-2 rig and its views, the instance drawn alone and the only one receiving paint."""
    rig = instance_rig(scene, k, cfg, res)
    prompts = instance_prompts(scene, k, rig, cfg.prompt, cfg.instance_prompts)
    return prepare(rig, rast, maps, sizes, cfg.texture, prompts, paint_instances={k}, draw={k})


def instance_prompts(scene, k: int, rig, holistic: str, texts: dict[str, str] | None = None) -> list[str]:
    """The stage-2 prompt of each view of instance k's rig; `texts` (cfg.instance_prompts) gives a piece
    its own text in place of its category. A view's word (front, side, ...) is measured from the same front
    that placed the rig's cameras (`cameras.piece_front`), so the first camera always reads "front view"."""
    inst = scene.instances[k]
    text = (texts or {}).get(inst.name)
    if inst.is_room_frame:
        return [room_frame_prompt(holistic, text)] * len(rig)
    front = piece_front(scene, inst)
    return [furniture_prompt(holistic, inst.category, direction_word(c, inst.center, front), text)
            for c in rig.cameras]
