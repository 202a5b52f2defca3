"""Stage 2 as the paper does it: each instance decoupled from the room, its rig, RePaint and the attention
placement. Each test fails when the paper's piece it names is taken out."""
import pytest
import torch

from roompainter.config import Config
from roompainter.texture.projector import valid_texels


@pytest.fixture(scope="module")
def setup(sample_gl):
    return sample_gl


def _views(setup, k, res=64):
    from roompainter.sampling.mvrs import instance_views

    scene, rast, maps, sizes = setup
    cfg = Config()
    return instance_views(scene, k, cfg, res, rast, maps, sizes), cfg


def test_decoupled_views_hold_their_instance_only(setup):
    """Depth, ids, similarity and the depth control image of a stage-2 rig come from instance k alone."""
    scene = setup[0]
    for k, inst in enumerate(scene.instances):
        v, _ = _views(setup, k)
        gb = v.gb
        assert set(gb.instance.unique().tolist()) <= {-1, k}, inst.name
        assert inst.is_room_frame or (gb.instance == -1).any()     # a piece stands on an empty background
        bg = ~gb.mask
        assert (gb.depth[bg] == 0).all() and (gb.similarity[bg] == 0).all()
        assert (v.control[:, 0][bg] == 0).all() and (v.control[:, 0][gb.mask] > 0).any()
        # Every view shows the piece: nothing occludes it and the cameras look at its centre.
        assert (gb.mask.flatten(1).float().mean(1) > 0.02).all(), inst.name


def test_decoupled_room_rig_sees_the_floor_under_the_furniture(setup):
    """With the furniture gone, the room frame's 12 views see the floor under the bed, which the furnished
    room hides from every view of stage 1's rig."""
    from roompainter.cameras import global_rig
    from roompainter.sampling.views import prepare

    scene, rast, maps, sizes = setup
    k = next(i for i, inst in enumerate(scene.instances) if inst.is_room_frame)

    def seen(v):
        tx = v.projector.texels
        return set(tx.texel[tx.weight > 0].tolist())

    dec, cfg = _views(setup, k, res=128)
    furnished = prepare(global_rig(scene, cfg.rigs, 128), rast, maps, sizes, cfg.texture, [], paint_instances={k})
    assert len(dec.rig) == 12
    a, b = seen(dec), seen(furnished)
    m = next(m for m in maps if m.instance == k)
    bed = scene.instances[scene.index("double_bed")]
    pos = m.position.reshape(-1, 3)
    lo, hi = bed.bbox
    under = (m.valid.reshape(-1) & (pos[:, 1] < scene.room_bounds[0, 1] + 0.01) & (pos[:, 0] > lo[0] + 0.1)
             & (pos[:, 0] < hi[0] - 0.1) & (pos[:, 2] > lo[2] + 0.1) & (pos[:, 2] < hi[2] - 0.1))
    ids = set((torch.nonzero(under).squeeze(1)).tolist())
    assert len(ids) > 50
    assert len(ids & a) > 0.99 * len(ids) and len(ids & b) < 0.5 * len(ids), (len(ids & a), len(ids & b), len(ids))


def test_latent_mask_needs_the_whole_block():
    from roompainter.sampling.mvrs import latent_mask

    cov = torch.ones(1, 16, 16)
    cov[0, 3, 3] = 0.0                         # one unpainted pixel in the first block
    assert latent_mask(cov)[0, 0].tolist() == [[0.0, 1.0], [1.0, 1.0]]
    assert latent_mask(cov, threshold=0.75)[0, 0].tolist() == [[1.0, 1.0], [1.0, 1.0]]
    bilinear = torch.full((1, 8, 8), 0.99999994)  # a float sum of weights that is 1 in exact arithmetic
    assert latent_mask(bilinear).item() == 1.0


@pytest.fixture(scope="module")
def tiny():
    from roompainter.diffusion.models import build_tiny
    return build_tiny()


def test_attention_in_the_unet_only_by_default(tiny):
    from roompainter.diffusion.attention import RelatedViewAttnProcessor
    from roompainter.diffusion.denoiser import Denoiser

    def ours(model):
        return sum(isinstance(p, RelatedViewAttnProcessor) for p in model.attn_processors.values())

    d = Denoiser(tiny)
    assert ours(tiny.unet) > 0 and ours(tiny.controlnet) == 0
    d = Denoiser(tiny, attention_in_controlnet=True)
    assert ours(tiny.controlnet) > 0 and ours(tiny.controlnet) == sum(
        n.endswith("attn1.processor") for n in tiny.controlnet.attn_processors)
    Denoiser(tiny)                              # a shared model never keeps the last denoiser's setting
    assert ours(tiny.controlnet) == 0 and d.attn is not None


def test_repaint_keeps_what_stage1_painted(setup, tiny):
    """MVRS without its RePaint step (the painted latents kept under P) loses the stage-1 colours of the
    instance; with it, they survive far better. Fixed seed, tiny model, 128-pixel views, 10 steps.

    The tiny model's random weights scramble content in the plain steps after the RePaint phase, with or
    without RePaint, so the gap is measured twice: with the paper's phases (RePaint to 0.5 T), and with the
    RePaint phase run to the last step (integrate_end = alternate_end = 0), which isolates the mechanism.
    Measured: 0.178 against 0.326 and 0.078 against 0.275 (mean absolute RGB error)."""
    from roompainter.diffusion.ddpm import DDPMSchedule
    from roompainter.diffusion.denoiser import Denoiser
    from roompainter.sampling.mvrs import mvrs
    from roompainter.texture.pattern import pattern_textures

    scene, rast, maps, sizes = setup
    k = scene.index("wardrobe")
    base_tex, valid = pattern_textures(maps, sizes)
    off = base_tex.offsets
    sl = slice(off[k], off[k + 1])
    errors = {}
    for to_end in (False, True):
        for repaint in (True, False):
            views, cfg = _views(setup, k, res=128)
            cfg.sampler.steps = 10
            cfg.sampler.repaint = repaint
            if to_end:
                cfg.sampler.mvrs.integrate_end = cfg.sampler.mvrs.alternate_end = 0.0
            schedule = DDPMSchedule.make(cfg.sampler.steps, cfg.sampler.train_timesteps)
            r = mvrs(Denoiser(tiny), schedule, views, cfg, valid_texels(maps, sizes, "cpu"),
                     (base_tex, valid.clone()), torch.Generator().manual_seed(7))
            seen = torch.zeros_like(valid)
            seen[views.projector.texels.texel] = True
            sel = seen[sl] & valid[sl]
            errors[to_end, repaint] = float((r.textures.data[sl][sel] - base_tex.data[sl][sel]).abs().mean())
    assert errors[False, True] < 0.7 * errors[False, False], errors
    assert errors[True, True] < 0.4 * errors[True, False], errors
