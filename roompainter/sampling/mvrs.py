"""MVRS, the paper's Algorithm 2: repaint one instance from its own rig, keeping what stage 1 painted.

The paper decouples the room into its K instances and runs MVRS on each alone: by default
(stage2.context = "instance") the rig's G-buffers, depth control, painted mask P^n and rendered stage-1 image
I_MVIS^n hold instance k only, on an empty background. With stage2.context = "scene" the rig renders inside
the furnished room and the other instances take part as context and occluders (only k receives paint).

The stage-1 texture is rendered into the instance's views (I_MVIS) with its painted coverage (P). Early steps
are RePaint: the painted latents, noised to the step, replace the sampled ones under P. The middle steps add
the texture merge of MVIS (with RePaint), then come alternating and plain steps.
"""
from __future__ import annotations

import time

import torch
import torch.nn.functional as F

from ..cameras import furniture_rig, room_rig
from ..config import Config
from ..diffusion.ddpm import DDPMSchedule
from ..diffusion.denoiser import Denoiser
from ..diffusion.prompts import direction_word, furniture_prompt, room_frame_prompt
from ..files import atomic_npz
from ..imaging import save_png, views_sheet
from ..progress import Progress
from ..render.texturing import TextureSet
from .fill_views import add_fill_views
from .mvis import StageResult, finish, sample
from .schedule import plan
from .views import RigViews, prepare


def latent_mask(coverage: torch.Tensor, factor: int = 8, threshold: float = 1.0) -> torch.Tensor:
    """(N, H, W) painted coverage in [0, 1] -> (N, 1, H/8, W/8) float mask of the latents that count as
    painted: those whose factor x factor pixel block has at least `threshold` mean coverage (1.0: the whole
    block; a rounding slack of 1e-4 keeps bilinear sums of 0.99999994 in)."""
    m = F.avg_pool2d(coverage[:, None].float(), factor)
    return (m >= threshold - 1e-4).float()


def mvrs(denoiser: Denoiser, schedule: DDPMSchedule, views: RigViews, cfg: Config, valid: torch.Tensor,
         base: tuple[TextureSet, torch.Tensor], generator: torch.Generator, progress: bool = False,
         desc: str = "stage 2", init: TextureSet | None = None, strength: float = 1.0) -> StageResult:
    """Repaint the instance the rig's projector paints, starting from `base` (stage-1 textures, painted).

    Editing (SDEdit): with `strength` S < 1, `init` (the instance's old texture) rendered into the views and
    noised to the first step at or below S x T starts the sampling, and the steps above it are skipped, so
    the old layout stays and its look changes; S = 1 samples from pure noise.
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

    steps = plan(schedule.timesteps, cfg.sampler, cfg.texture, "mvrs", use_integration=cfg.sampler.use_mvis,
                 res=views.gb.shape[-1], alphas_cumprod=schedule.alphas_cumprod)
    x_init = None
    if init is not None and strength < 1.0:
        steps = [st for st in steps if st.t <= strength * cfg.sampler.train_timesteps] or steps[-1:]
        z_old = denoiser.encode(views.projector.render(init, background=(0.0, 0.0, 0.0)))
        noise = torch.randn(z_old.shape, generator=generator, device=z_old.device)
        x_init = schedule.add_noise(z_old, noise, steps[0].t)
    x = sample(denoiser, schedule, views, cfg, steps, generator, progress, desc, after_step=repaint,
               x_init=x_init)
    r = finish(views, denoiser.decode(x), valid, cfg, base=base, instances=views.projector.paint_instances)
    r.known = cov
    return r


def instance_rig(scene, k: int, cfg: Config, res: int, rast=None, texel_maps=None, sizes=None):
    """The stage-2 rig of instance k: the room rig or its furniture rig (placed for `stage2.context`), plus
    the hole-filling views (`sampling.fill_views`) when a rasterizer and the texel maps are given and the
    context takes them."""
    inst = scene.instances[k]
    dec = decoupled(cfg)
    rig = (room_rig(scene, cfg.rigs, res, decoupled=dec) if inst.is_room_frame
           else furniture_rig(scene, inst, cfg.rigs, res, decoupled=dec))
    if rast is not None and texel_maps is not None:
        rig = add_fill_views(rig, scene, k, rast, texel_maps, sizes, cfg)
    return rig


def decoupled(cfg: Config) -> bool:
    """Stage 2 renders each instance alone (the paper), not inside the furnished room."""
    return cfg.stage2.context == "instance"


def instance_views(scene, k: int, cfg: Config, res: int, rast, maps, sizes) -> RigViews:
    """Instance k's stage-2 rig and its views: the instance alone (decoupled) or inside the whole scene, only
    instance k receiving paint."""
    rig = instance_rig(scene, k, cfg, res, rast, maps, sizes)
    prompts = instance_prompts(scene, k, rig, cfg.prompt, cfg.instance_prompts)
    return prepare(rig, rast, maps, sizes, cfg.texture, prompts, paint_instances={k},
                   draw={k} if decoupled(cfg) else None)


def instance_prompts(scene, k: int, rig, holistic: str, texts: dict[str, str] | None = None) -> list[str]:
    """The stage-2 prompt of each view of instance k's rig; `texts` (cfg.instance_prompts) gives a piece
    its own text in place of its category."""
    inst = scene.instances[k]
    text = (texts or {}).get(inst.name)
    if inst.is_room_frame:
        return [room_frame_prompt(holistic, text)] * len(rig)
    return [furniture_prompt(holistic, inst.category, direction_word(c, inst.center, inst.front), text)
            for c in rig.cameras]


def repaint_scene(run, scene, cfg: Config, rast, maps, sizes, valid, tex1: TextureSet, painted1: torch.Tensor,
                  denoiser: Denoiser, schedule: DDPMSchedule, res: int, times: dict, quiet: bool, generator_for,
                  title_note: str = ""):
    """Stage 2 over every instance (resuming from the run folder). Returns (textures, painted, instance rows,
    mean stage-2 consistency RMSE).

    Each instance starts from the stage-1 texture (the paper takes the union of the per-instance results), so
    the order of the instances, and which of them a previous run finished, does not change any result.
    """
    import numpy as np

    from ..metrics import coverage

    final = tex1.clone()
    final_painted = painted1.clone()
    offs = tex1.offsets
    rows, rmses = [], []
    t_stage = time.perf_counter()
    done_before = 0.0
    prog = Progress(len(scene), "stage 2", "inst", quiet)
    for k, inst in enumerate(scene.instances):
        sl = slice(offs[k], offs[k + 1])
        path = run.instance_path(k, inst.name)
        z = run.load_instance(k, inst.name)
        if z is not None:
            final.data[sl] = torch.from_numpy(z["texels"]).to(final.data.device)
            final_painted[sl] = torch.from_numpy(z["painted"]).to(final.data.device)
            t_inst, rmse, nfe = float(z["time_s"]), float(z["consistency_rmse"]), int(z["nfe"])
            n_views = int(z["views"])
            denoiser.nfe += nfe
            done_before += t_inst
            run.log(f"instance {inst.name}: already done, skipped")
            what = f"{inst.name} done before (skipped)"
        else:
            t0 = time.perf_counter()
            nfe0 = denoiser.nfe
            views = instance_views(scene, k, cfg, res, rast, maps, sizes)
            n_views, prompts = len(views.rig), views.prompts
            prog.set_postfix(inst.name)
            r = mvrs(denoiser, schedule, views, cfg, valid, (tex1, painted1), generator_for(2, k), prog.bar_on,
                     desc=inst.name)
            t_inst, rmse, nfe = time.perf_counter() - t0, r.consistency_rmse, denoiser.nfe - nfe0
            final.data[sl] = r.textures.data[sl]
            final_painted[sl] = r.painted[sl]
            save_png(path.with_suffix(".png"), views_sheet(
                views.control.cpu().numpy(), r.images.cpu().numpy(), r.rendered.cpu().numpy(),
                f"stage 2 (MVRS), {inst.name}: {n_views} views, {prompts[0]}{title_note}", r.known.cpu().numpy()))
            atomic_npz(path, texels=r.textures.data[sl].cpu().numpy(), painted=r.painted[sl].cpu().numpy(),
                       time_s=t_inst, consistency_rmse=rmse, nfe=nfe, prompts=np.array(prompts), views=n_views,
                       fingerprint=np.array(run.fp))
            run.log(f"instance {inst.name}: repainted in {t_inst:.1f} s ({n_views} views)")
            what = f"{inst.name} repainted in {t_inst:.1f} s ({n_views} views)"
        times["instances"][inst.name] = t_inst
        rmses.append(rmse)
        rows.append({"name": inst.name, "category": inst.category, "kind": inst.kind,
                     "coverage_stage1": coverage(scene, maps, painted1, {k}),
                     "coverage": coverage(scene, maps, final_painted, {k}), "views": n_views, "time_s": t_inst,
                     "consistency_rmse": rmse})
        prog.update(what, skipped=z is not None)
    prog.close()
    times["stage2"] = time.perf_counter() - t_stage + done_before
    return final, final_painted, rows, float(sum(rmses) / max(len(rmses), 1))
