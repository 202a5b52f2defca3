"""Paper components that each fail a test when taken out (issue #27): the rising merge exponent inside the
sampling loop, seam padding in a run, the CFG halves kept apart (and the split-halves path equal to the joint
one), the phase boundaries that reach the sampler, and RePaint's noise level. Plus the plan a dry run prints.
"""
import json
import subprocess
import sys

import numpy as np
import pytest
import torch

from roompainter.config import Config


@pytest.fixture(scope="module")
def tiny():
    from roompainter.diffusion.models import build_tiny
    return build_tiny()


@pytest.fixture(scope="module")
def setup(sample_gl):
    return sample_gl


def _stage1_views(setup, res=64, views=3):
    from roompainter.cameras import global_rig
    from roompainter.sampling.views import prepare

    scene, rast, maps, sizes = setup
    cfg = Config()
    cfg.rigs.global_.views = views
    v = prepare(global_rig(scene, cfg.rigs, res), rast, maps, sizes, cfg.texture, ["A Chinese style bedroom."] * views)
    return v, cfg


def test_the_merge_exponent_rises_inside_the_sampling_loop(setup, tiny, monkeypatch):
    """Each integration step merges with exp(t) of its own step, linearly from exp_start to exp_end: a
    constant exponent in the loop fails this."""
    from roompainter.diffusion.ddpm import DDPMSchedule
    from roompainter.diffusion.denoiser import Denoiser
    from roompainter.sampling.mvis import mvis
    from roompainter.texture.merge import merge_exponent
    from roompainter.texture.projector import Projector, valid_texels

    views, cfg = _stage1_views(setup)
    cfg.sampler.steps = 10
    seen = []
    real = Projector.merge

    def spy(self, images, exponent):
        seen.append(exponent)
        return real(self, images, exponent)

    monkeypatch.setattr(Projector, "merge", spy)
    schedule = DDPMSchedule.make(10)
    r = mvis(Denoiser(tiny), schedule, views, cfg, valid_texels(setup[2], setup[3], "cpu"),
             torch.Generator().manual_seed(0))
    inside = seen[:-1]                     # the last call is the final merge, at exp_end
    want = [merge_exponent(st.index, 10, cfg.texture.exp_start, cfg.texture.exp_end) for st in r.steps if st.integrate]
    assert len(inside) == len(want) >= 3 and inside == pytest.approx(want)
    assert all(b > a for a, b in zip(inside, inside[1:]))
    assert seen[-1] == cfg.texture.exp_end


def test_a_run_seam_pads_its_textures(tmp_path):
    """Texels off the painted charts but within the pad radius of painted ones carry colour in the final
    textures (no black rims at chart borders): taking pad_textures out of the stage finish fails this."""
    from test_pipeline import paint

    from roompainter.runs import load_run

    out = tmp_path / "run"
    paint(out, "--steps", "2", "--stage1-only", "--set", "rigs.global_.views=3")
    run = load_run(out)
    tex, painted = run.textures, run.painted
    ring = 0
    for k, side in enumerate(tex.sizes):
        if not side:
            continue
        o = tex.offsets[k]
        p = painted[o:o + side * side].view(side, side)
        near = torch.nn.functional.max_pool2d(p[None, None].float(), 3, 1, 1)[0, 0].bool() & ~p
        img = tex.view(k)
        ring += int(near.sum())
        assert (img[near].amax(-1) > 1 / 255).float().mean() > 0.99, run.scene.instances[k].name
    assert ring > 100


def test_cfg_halves_stay_apart_and_split_halves_equal_the_joint_batch(setup, tiny):
    """The conditional half of a batch never attends to the unconditional one: with both halves in one batch,
    another negative embedding leaves the conditional prediction as it is. More views than `chunk` (each half
    run on its own) give the joint batch's result. Guidance 1 runs the conditional half alone."""
    from roompainter.diffusion.denoiser import Denoiser, PromptEmbeds

    views, _ = _stage1_views(setup, views=3)
    related = views.rig.related
    g = torch.Generator().manual_seed(1)
    x = torch.randn((3, 4, 8, 8), generator=g)
    control = views.control
    joint, split = Denoiser(tiny, chunk=8), Denoiser(tiny, chunk=2)
    emb = joint.encode_prompts(["A Chinese style bedroom."] * 3)
    other = PromptEmbeds(emb.hidden, emb.pooled, torch.randn(emb.neg_hidden.shape, generator=g),
                         None if emb.neg_pooled is None else torch.randn(emb.neg_pooled.shape, generator=g))
    c = split.eps(x, 501, emb, control, 7.5, related)
    d = joint.eps(x, 501, emb, control, 7.5, related)
    assert torch.allclose(c, d, atol=1e-4), float((c - d).abs().max())
    assert joint.nfe == 3 * 2 and split.nfe == 3 * 2      # both halves evaluated
    # The denoiser made last holds the models' attention processors (attention.install), so it runs the rest.
    alone = Denoiser(tiny, chunk=8)
    alone.attn.set_layout(related)
    a = alone._batches(x, 501, emb, control, True)[1]          # (unconditional, conditional), one batch
    b = alone._batches(x, 501, other, control, True)[1]
    assert torch.allclose(a, b, atol=1e-5), float((a - b).abs().max())
    cond = alone.eps(x, 501, other, control, 1.0, related)     # guidance 1: the conditional half alone
    assert torch.allclose(cond, a, atol=1e-5) and alone.nfe == 2 * 3 * 2 + 3


def test_batches_shrink_to_the_memory(setup, tiny, monkeypatch):
    """A batch that runs out of memory is halved and the step redone, with the same result and NFE; with one
    guidance half of the related views at a time and still no memory, the error is one line."""
    from roompainter.diffusion.denoiser import Denoiser
    from roompainter.errors import ModelError

    views, _ = _stage1_views(setup, views=3)
    x = torch.randn((3, 4, 8, 8), generator=torch.Generator().manual_seed(2))
    ref = Denoiser(tiny, chunk=8)
    emb = ref.encode_prompts(["A Chinese style bedroom."] * 3)
    want = ref.eps(x, 501, emb, views.control, 7.5, views.rig.related)
    d = Denoiser(tiny, chunk=8)
    real = d._forward

    def small(x, *a):
        if x.shape[0] > 3:                       # both halves of 3 views at once do not fit
            raise torch.OutOfMemoryError("fake")
        return real(x, *a)

    monkeypatch.setattr(d, "_forward", small)
    got = d.eps(x, 501, emb, views.control, 7.5, views.rig.related)
    assert d.chunk < 3 and torch.allclose(got, want, atol=1e-4) and d.nfe == ref.nfe == 6
    monkeypatch.setattr(d, "_forward", lambda *a: (_ for _ in ()).throw(torch.OutOfMemoryError("fake")))
    with pytest.raises(ModelError, match="one guidance half of 3 views"):
        d.eps(x, 501, emb, views.control, 7.5, views.rig.related)


def test_the_moved_phase_boundaries_reach_the_sampler(tmp_path):
    """The timesteps at which a run integrated lie inside the boundaries metrics.json records, and those are
    the moved ones at a small view size with phase_reference_res set (the sampler and the record come from
    one resolution): a sampler that ignored the moved boundaries fails this."""
    from test_pipeline import metrics, paint

    out = tmp_path / "run"
    paint(out, "--steps", "20", "--res", "64", "--set", "sampler.phase_reference_res=256", "--set",
          "rigs.global_.views=2", "--set", "rigs.room.views=2", "--set", "rigs.furniture.views=2")
    m = metrics(out)
    T = 1000
    for stage in ("mvis", "mvrs"):
        b = m["phase_boundaries"][stage]
        ts = m["integrated_t"][stage]
        assert ts, stage
        assert b["first_end"] < {"mvis": 0.9, "mvrs": 0.8}[stage]             # moved from the paper's
        assert all(b["alternate_end"] * T < t <= b["first_end"] * T + 1e-6 for t in ts), (stage, b, ts)
        # The paper's fractions would have integrated at t = 851 (MVIS) or 751 (MVRS); the moved ones do not.
        assert max(ts) < {"mvis": 851, "mvrs": 751}[stage]


def test_repaint_noises_the_known_latents_to_the_next_step(setup, tiny, monkeypatch):
    """RePaint puts the painted latents back at the noise level of the latents they replace: the step's
    result x_{t-1}, i.e. the schedule's prev(t), not t itself."""
    from roompainter.diffusion.ddpm import DDPMSchedule
    from roompainter.diffusion.denoiser import Denoiser
    from roompainter.sampling.mvrs import instance_views, mvrs
    from roompainter.texture.pattern import pattern_textures
    from roompainter.texture.projector import valid_texels

    scene, rast, maps, sizes = setup
    k = scene.index("wardrobe")
    cfg = Config()
    cfg.sampler.steps = 10
    views = instance_views(scene, k, cfg, 64, rast, maps, sizes)
    schedule = DDPMSchedule.make(10)
    levels = []
    real = DDPMSchedule.add_noise

    def spy(self, x, noise, t):
        levels.append(int(t))
        return real(self, x, noise, t)

    monkeypatch.setattr(DDPMSchedule, "add_noise", spy)
    tex, valid = pattern_textures(maps, sizes)
    r = mvrs(Denoiser(tiny), schedule, views, cfg, valid_texels(maps, sizes, "cpu"), (tex, valid),
             torch.Generator().manual_seed(0))
    repaint_steps = [st for st in r.steps if st.repaint]
    assert len(repaint_steps) >= 3
    assert levels == [schedule.prev(st.t) for st in repaint_steps]


def test_a_glb_scene_without_fronts_prompts_each_first_camera_front(tmp_path):
    """End to end on a GLB scene whose pieces carry no front: the prompts a run saves in instances/*.npz read
    "front view" for every piece's first camera."""
    from test_cameras import _export_glb
    from test_pipeline import paint

    from roompainter.scene import sample_room

    glb = tmp_path / "room.glb"
    _export_glb(sample_room(), glb)
    out = tmp_path / "run"
    paint(out, str(glb), "--steps", "1", "--set", "rigs.global_.views=2", "--set", "rigs.room.views=2",
          "--set", "rigs.furniture.views=3", "--set", "rigs.furniture.top_views=0")
    saved = {p.stem: list(np.load(p)["prompts"]) for p in sorted((out / "instances").glob("*.npz"))}
    pieces = {k: v for k, v in saved.items() if "room_frame" not in k}
    assert len(pieces) == 7
    for name, prompts in pieces.items():
        assert str(prompts[0]).endswith(", front view"), (name, prompts)
        assert not any(str(p).endswith(", front view") for p in prompts[1:]), (name, prompts)   # 120 deg apart


def test_stage_seam_sees_a_step_between_the_regions():
    from roompainter.metrics import stage_seam

    side = 32
    valid = torch.ones(side, side, dtype=torch.bool)
    s1 = torch.zeros(side, side, dtype=torch.bool)
    s1[:, :16] = True
    yy, xx = torch.meshgrid(torch.arange(side), torch.arange(side), indexing="ij")
    smooth = torch.stack([xx / side, yy / side, 0.5 + 0 * xx], -1).float()
    assert stage_seam(smooth, s1, valid, valid) == pytest.approx(1.0, rel=0.5)
    red = smooth.clone()
    red[:, 16:, 0] += 0.3                                    # stage 2 painted its half redder
    assert stage_seam(red, s1, valid, valid) > 5
    assert stage_seam(red, s1, s1, valid) is None             # nothing first painted in stage 2


def cli(*args):
    return subprocess.run([sys.executable, "-m", "roompainter.cli.main", *args], capture_output=True, text=True,
                          timeout=600)


def test_dry_run_prints_the_plan_and_writes_nothing(tmp_path):
    """--dry-run loads no weights and writes nothing. SDXL runs the paper: nothing differs from it, and the
    sample room's NFE is 8100 (6 x 50 x 2 in stage 1, (12 + 7 x 9) x 50 x 2 in stage 2). The demo model lists
    its profile's keys with source "profile"; a user's --set wins and says so."""
    out = tmp_path / "never"
    r = cli("paint", "--model", "sdxl", "--dry-run", "--json", "--out", str(out))
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert {"model", "config", "differs_from_paper", "views", "nfe"} <= set(d)
    assert d["model"] == "sdxl" and d["differs_from_paper"] == {} and d["nfe"] == 8100
    assert d["views"]["stage 1"] == 6 and d["views"]["room_frame"] == 12 and d["views"]["double_bed"] == 9
    assert d["config"]["texture"]["detail_exponent"] == 0.0 and d["profile"]["source"] is None
    assert not out.exists()
    r = cli("paint", "--model", "demo", "--dry-run", "--json", "--out", str(out), "--set",
            "texture.border_feather_px=2", "--steps", "20")
    d = json.loads(r.stdout)
    diff = d["differs_from_paper"]
    assert diff["sampler.guidance_start"] == {"value": 5.0, "paper": 10.0, "source": "profile"}
    assert diff["texture.detail_exponent"]["source"] == "profile"
    assert diff["sampler.phase_reference_res"]["value"] == 1024
    assert diff["texture.border_feather_px"] == {"value": 2.0, "paper": 0.0, "source": "--set"}
    assert diff["sampler.steps"]["source"] == "--steps" and d["nfe"] == 8100 * 20 // 50
    assert not out.exists()
    # The text form says the same for people.
    r = cli("paint", "--model", "sdxl", "--dry-run")
    assert r.returncode == 0 and "differs from the paper: nothing" in r.stdout and "NFE 8100" in r.stdout


def test_auto_on_a_machine_without_sdxl_takes_the_fast_demo_and_its_profile(monkeypatch):
    """--model auto falls back to the fast demo where SDXL cannot run (here: no CUDA), and its profile (the demo's
    with the student's on top) comes with it (the fallback on a CUDA machine without SDXL's weights goes the same
    way, through load_models). The paper's 50 steps are `--model demo`."""
    from roompainter.plan import RunOptions, plan

    from roompainter.diffusion import models

    p = plan(Config(), RunOptions(out="x"))
    assert p.resolved_model == "demo-fast" and p.cfg.sampler.kind == "tcd" and p.cfg.sampler.steps == 4
    assert p.cfg.sampler.guidance_start == 0.0 and p.guidance_from == "model" and p.nfe < 400
    assert p.cfg.texture.border_feather_px == 8.0                  # the demo's profile, under the student's
    demo = plan(Config().override(["model.name=demo"]), RunOptions(out="x"))
    assert demo.resolved_model == "demo" and demo.nfe == 8100 and np.isclose(demo.cfg.texture.detail_exponent, 32.0)
    # On CUDA without SDXL's weights (none cached here, no hub) auto is the fast demo, profile included.
    monkeypatch.setenv("HF_HUB_OFFLINE", "1")
    prof = models.model_profile("auto", torch.device("cuda"))
    assert prof.resolved == "demo-fast" and prof.recommends["sampler.steps"] == 4
    monkeypatch.setattr(models, "weights_reachable", lambda name: True)
    prof = models.model_profile("auto", torch.device("cuda"))
    assert prof.resolved == "sdxl" and prof.recommends == {}
