"""The samplers beyond DDPM, the step plan on few-step grids, the shared noise texture, and the LoRAs fused into the
UNet (issue: fast sampling). No download: diffusers' schedulers are the reference for the steps, LoRAs are built in
code with random values."""
import json
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest
import torch

from roompainter.config import Config
from roompainter.diffusion.lora import LORA_TARGETS, check_layout, fuse_lora, random_lora
from roompainter.diffusion.samplers import KINDS, GridSampler, make_sampler, timesteps_for
from roompainter.sampling.schedule import evaluations_per_view, step_plan

BASE = dict(num_train_timesteps=1000, beta_start=0.00085, beta_end=0.012, beta_schedule="scaled_linear")


def _model(x, t):
    """A fake epsilon model that depends on x and t, so a wrong step shows."""
    return 0.3 * x + 0.01 * float(t) / 1000.0


def _ours(s, x, noises=None):
    s.begin()
    for i, t in enumerate(s.timesteps.tolist()):
        x0 = s.predict_x0(x, _model(x, t), t)
        x = s.step(x, x0, t, None if noises is None else noises[i])
    return x


def _theirs(sch, x, **kw):
    for t in sch.timesteps.tolist():
        x = sch.step(_model(x, t), t, x, **kw).prev_sample
    return x


@pytest.mark.parametrize("steps", [4, 10])
def test_ddim_matches_diffusers(steps):
    from diffusers import DDIMScheduler

    sch = DDIMScheduler(**BASE, timestep_spacing="leading", steps_offset=1, set_alpha_to_one=True, clip_sample=False)
    sch.set_timesteps(steps)
    s = make_sampler("ddim", steps)
    assert s.timesteps.tolist() == sch.timesteps.tolist()
    x = torch.linspace(-1, 1, 16).view(1, 1, 4, 4)
    assert torch.allclose(_ours(s, x.double()).float(), _theirs(sch, x), rtol=1e-4, atol=1e-5)


@pytest.mark.parametrize("steps", [4, 10, 20])
def test_dpmpp_2m_matches_diffusers_on_its_grid(steps):
    from diffusers import DPMSolverMultistepScheduler

    sch = DPMSolverMultistepScheduler(**BASE, timestep_spacing="leading", steps_offset=1, algorithm_type="dpmsolver++",
                                      solver_order=2, lower_order_final=True, final_sigmas_type="zero")
    sch.set_timesteps(steps)
    s = GridSampler("dpmpp-2m", steps)
    s.timesteps = sch.timesteps.long()          # diffusers spaces DPM-Solver's grid its own way: compare the steps
    ts = s.timesteps.tolist()
    s._next = dict(zip(ts, ts[1:] + [-1]))
    x = torch.linspace(-1, 1, 16).view(1, 1, 4, 4)
    assert torch.allclose(_ours(s, x.double()).float(), _theirs(sch, x), rtol=1e-4, atol=1e-5)


@pytest.mark.parametrize("gamma", [0.0, 0.3])
def test_tcd_matches_diffusers_up_to_the_last_step(gamma):
    from diffusers import TCDScheduler

    sch = TCDScheduler(**BASE, timestep_spacing="leading", steps_offset=1)
    sch.set_timesteps(4)
    s = make_sampler("tcd", 4, gamma=gamma)
    assert s.timesteps.tolist() == sch.timesteps.tolist() == [999, 759, 499, 259]
    x = xd = torch.linspace(-1, 1, 16).view(1, 1, 4, 4)
    x = x.double()
    for t in s.timesteps.tolist()[:-1]:              # the last step lands on x0 here, on t = 0 in diffusers
        n = torch.randn(1, 1, 4, 4, generator=torch.Generator().manual_seed(t))
        x = s.step(x, s.predict_x0(x, _model(x, t), t), t, n.double())
        xd = sch.step(_model(xd, t), t, xd, eta=gamma, generator=torch.Generator().manual_seed(t)).prev_sample
        assert torch.allclose(x.float(), xd, rtol=1e-4, atol=1e-5), t


def test_the_distilled_grids_are_trailing():
    assert timesteps_for("euler-trailing", 4).tolist() == [999, 749, 499, 249]
    assert timesteps_for("lcm", 4).tolist() == [999, 759, 499, 259]
    assert timesteps_for("ddpm", 4).tolist() == [751, 501, 251, 1]       # leading, as the paper's DDPM
    # Euler's step of the probability-flow ODE is DDIM with eta 0, on its own grid.
    e = make_sampler("euler-trailing", 4)
    d = GridSampler("ddim", 4)
    d.timesteps, d._next = e.timesteps, e._next
    x = torch.randn(1, 4, 4, 4, generator=torch.Generator().manual_seed(0))
    assert torch.equal(_ours(e, x), _ours(d, x))


@pytest.mark.parametrize("kind", KINDS)
def test_every_sampler_ends_on_the_x0_it_is_given(kind):
    """A model whose x0 is always the same point: every sampler must land on it (the texture-integrated x0 is
    what the views end as)."""
    s = make_sampler(kind, 4)
    g = torch.Generator().manual_seed(1)
    target = torch.randn(1, 4, 4, 4, generator=g)
    x = torch.randn(1, 4, 4, 4, generator=g)
    s.begin()
    for t in s.timesteps.tolist():
        x = s.step(x, target, t, torch.randn(1, 4, 4, 4, generator=g))
    assert torch.allclose(x, target, atol=1e-5)


def test_dpmpp_2m_keeps_the_integrated_x0_in_its_history():
    """The second-order step uses the last step's x0 as given (integrated), not the model's own."""
    s = make_sampler("dpmpp-2m", 4)
    x = torch.ones(1, 4, 2, 2)
    a, b = torch.zeros_like(x), torch.full_like(x, 0.5)
    t0, t1 = s.timesteps.tolist()[:2]
    s.begin()
    x1 = s.step(x, a, t0, None)
    y_a = s.step(x1, b, t1, None)
    s.begin()
    s.step(x, b, t0, None)                 # another first x0
    y_b = s.step(x1, b, t1, None)
    assert not torch.allclose(y_a, y_b)


def test_the_step_plan_integrates_every_step_after_the_first_on_few_steps():
    cfg = Config()
    cfg.sampler.kind = "tcd"
    ts = timesteps_for("tcd", 4)
    mvis = step_plan(ts, cfg.sampler, cfg.texture, "mvis")
    assert [st.integrate for st in mvis] == [False, True, True, True]
    mvrs = step_plan(ts, cfg.sampler, cfg.texture, "mvrs")
    assert [st.integrate for st in mvrs] == [False, True, True, True]
    assert [st.repaint for st in mvrs] == [True, True, False, False]       # RePaint where t / T > 0.5, as the paper
    # ... but never in the second half, even where the phases' boundary lies below every timestep (a small view's)
    low = replace(cfg.sampler.mvrs, integrate_end=0.1, alternate_end=0.05)
    assert [st.repaint for st in step_plan(ts, cfg.sampler, cfg.texture, "mvrs", phases=low)] == \
        [True, True, False, False]
    eight = timesteps_for("tcd", 8)
    assert [st.repaint for st in step_plan(eight, cfg.sampler, cfg.texture, "mvrs", phases=low)] == [True] * 4 + \
        [False] * 4
    # DDPM follows the phases at any step count: RePaint down to 0.1 T
    ddpm = step_plan(timesteps_for("ddpm", 50), Config().sampler, cfg.texture, "mvrs", phases=low)
    assert [st.repaint for st in ddpm] == [st.t / 1000 > 0.1 for st in ddpm] and sum(st.repaint for st in ddpm) > 40
    cfg.sampler.few_steps = 0                                             # the phases' fractions as written
    assert [st.integrate for st in step_plan(ts, cfg.sampler, cfg.texture, "mvis")] == [False, True, True, False]
    # DDPM keeps the paper's phases at any step count (the behaviour test's 6 steps).
    ddpm = Config().sampler
    plan6 = step_plan(timesteps_for("ddpm", 6), ddpm, cfg.texture, "mvis")
    ddpm.few_steps = 0
    assert plan6 == step_plan(timesteps_for("ddpm", 6), ddpm, cfg.texture, "mvis")
    assert [st.integrate for st in plan6] == [True, True, True, False, False, False]      # 834, 667, 500 (t / T)


def test_guidance_at_most_one_is_one_evaluation_a_step():
    s = Config().sampler
    assert evaluations_per_view(s, timesteps_for("ddpm", 50)) == 100
    s.guidance_start = s.guidance_end = 0.0
    assert evaluations_per_view(s, timesteps_for("tcd", 4)) == 4


def test_the_denoiser_runs_one_half_without_guidance():
    from roompainter.diffusion.denoiser import Denoiser
    from roompainter.diffusion.models import build_tiny

    dn = Denoiser(build_tiny(), attention=False)
    emb = dn.encode_prompts(["a room"] * 2)
    x = torch.randn(2, 4, 8, 8, generator=torch.Generator().manual_seed(0))
    ctrl = torch.zeros(2, 3, 64, 64)
    cond = dn.eps(x, 500, emb, ctrl, 0.0, None)
    assert dn.nfe == 2
    guided = dn.eps(x, 500, emb, ctrl, 1.0, None)
    assert dn.nfe == 4 and torch.allclose(cond, guided)        # guidance 1 is the conditional half as well
    dn.eps(x, 500, emb, ctrl, 5.0, None)
    assert dn.nfe == 8


# -- the shared noise texture --------------------------------------------------------------------------------
def test_texture_noise_has_unit_variance_and_agrees_between_views(sample_gl):
    from roompainter.cameras import global_rig
    from roompainter.sampling.noise import TextureNoise
    from roompainter.sampling.views import prepare

    scene, rast, maps, sizes = sample_gl
    cfg = Config()
    views = prepare(global_rig(scene, cfg.rigs, 64), rast, maps, sizes, cfg.texture, [])
    tn = TextureNoise(views.projector)
    g = torch.Generator().manual_seed(0)
    draws = torch.stack([tn.draw(torch.full(tn.shape, 7.0), g) for _ in range(400)])
    on = tn.on_scene.expand(tn.shape)
    assert on.float().mean() > 0.3
    assert torch.all(draws[:, ~on] == 7.0)                     # off the scene: the view's own noise, untouched
    var = draws[:, on].var(0)
    assert 0.85 < float(var.mean()) < 1.15 and float(draws[:, on].mean().abs()) < 0.05
    # Neighbouring views see some surface in common: their noise agrees there, which view noise never does.
    flat = draws.reshape(400, tn.shape[0], -1)
    onv = on.reshape(tn.shape[0], -1)
    corr = []
    for k in range(tn.shape[0] - 1):
        a, b = flat[:, k][:, onv[k]], flat[:, k + 1][:, onv[k + 1]]
        c = (a - a.mean(0)).T @ (b - b.mean(0)) / (400 * a.std(0)[:, None] * b.std(0)[None])
        corr.append(float(c.max()))
    assert tn.cell > 1 and max(corr) > 0.8


# -- LoRAs -------------------------------------------------------------------------------------------------
def _save(sd, path):
    from safetensors.torch import save_file

    save_file(sd, str(path))
    return path


def test_a_lora_fused_into_tiny_changes_it_the_same_in_either_layout(tmp_path):
    from roompainter.diffusion.models import build_tiny, load_models

    ref = build_tiny().unet
    x = torch.randn(1, 4, 8, 8, generator=torch.Generator().manual_seed(0))
    pooled = ref.add_embedding.linear_1.in_features - 6 * ref.config.addition_time_embed_dim
    kw = dict(encoder_hidden_states=torch.randn(1, 77, ref.config.cross_attention_dim),
              added_cond_kwargs={"text_embeds": torch.randn(1, pooled),
                                 "time_ids": torch.tensor([[64, 64, 0, 0, 64, 64.]])})
    with torch.no_grad():
        before = ref(x, 500, **kw).sample
    outs = {}
    for layout in ("diffusers", "kohya"):
        m = build_tiny()
        f = _save(random_lora(m.unet, rank=4, layout=layout, std=0.2), tmp_path / f"{layout}.safetensors")
        assert fuse_lora(m.unet, f, 1.0) == check_layout(m.unet, f) > 0
        assert not any("lora" in n for n, _ in m.unet.named_modules())    # fused: plain layers again
        with torch.no_grad():
            outs[layout] = m.unet(x, 500, **kw).sample
    assert torch.equal(outs["diffusers"], outs["kohya"])
    assert float((outs["diffusers"] - before).abs().mean()) > 1e-3
    # Through the loader, as --lora PATH and model.lora_scale do; scale 0 changes nothing.
    m = load_models("tiny", "cpu", lora=str(tmp_path / "kohya.safetensors"), lora_scale=0.0)
    with torch.no_grad():
        assert torch.allclose(m.unet(x, 500, **kw).sample, before, atol=1e-6)
    assert m.extra["lora"]["scale"] == 0.0 and m.extra["lora"]["modules"] > 0


def test_the_lora_layout_fits_the_full_sdxl_unet_on_the_meta_device(tmp_path):
    from roompainter.diffusion.models import build_random

    unet = build_random("sdxl", "meta").unet
    targets = sum(any(n == t or n.endswith("." + t) for t in LORA_TARGETS) for n, _ in unet.named_modules())
    for layout in ("diffusers", "kohya"):
        f = _save(random_lora(unet, rank=1, layout=layout), tmp_path / f"{layout}.safetensors")
        assert check_layout(unet, f) == targets > 700
    # A LoRA for another UNet is told, naming the layer.
    from roompainter.diffusion.models import build_tiny
    from roompainter.errors import ModelError

    f = _save(random_lora(build_tiny().unet, rank=1), tmp_path / "tiny.safetensors")
    with pytest.raises(ModelError, match="layer unet"):
        check_layout(unet, f)


def _cli(*args, check=True):
    r = subprocess.run([sys.executable, "-m", "roompainter.cli.main", *args], capture_output=True, text=True,
                       timeout=600)
    if check:
        assert r.returncode == 0, r.stderr[-2000:]
    return r


def test_sdxl_fast_dry_run_is_few_evaluations_with_its_profile_listed():
    fast = json.loads(_cli("paint", "--model", "sdxl-fast", "--dry-run", "--json", "--device", "cpu").stdout)
    assert fast["nfe"] == 324 <= 400
    assert fast["profile"]["source"].startswith("LoRA tcd")
    diff = fast["differs_from_paper"]
    for key in ("sampler.kind", "sampler.steps", "sampler.guidance_start", "sampler.guidance_end"):
        assert diff[key]["source"] == "profile", key
    assert diff["sampler.kind"]["value"] == "tcd" and diff["sampler.steps"]["value"] == 4
    paper = json.loads(_cli("paint", "--model", "sdxl", "--dry-run", "--json", "--device", "cpu").stdout)
    assert paper["nfe"] == 8100 and paper["differs_from_paper"] == {}
    light = json.loads(_cli("paint", "--model", "sdxl-fast", "--lora", "lightning-8", "--dry-run", "--json",
                            "--device", "cpu").stdout)
    assert light["config"]["sampler"]["kind"] == "euler-trailing" and light["nfe"] == 8 * 81
    # A user's flag wins over the profile, and its source says so.
    mine = json.loads(_cli("paint", "--model", "sdxl-fast", "--steps", "6", "--dry-run", "--json",
                           "--device", "cpu").stdout)
    assert mine["differs_from_paper"]["sampler.steps"] == {"value": 6, "paper": 50, "source": "--steps"}


def test_a_missing_lora_is_one_line():
    r = _cli("paint", "--model", "tiny", "--lora", "/no/such/lora.safetensors", "--dry-run", check=False)
    assert r.returncode != 0 and "Traceback" not in r.stderr
    assert "--lora /no/such/lora.safetensors" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    r = _cli("paint", "--model", "tiny", "--sampler", "heun", "--dry-run", check=False)
    assert r.returncode != 0 and "Traceback" not in r.stderr


@pytest.mark.parametrize("kind", ["dpmpp-2m", "tcd"])
def test_tiny_paints_the_sample_room_with_a_fast_sampler(tmp_path, kind):
    from test_pipeline import metrics, paint

    out = tmp_path / kind
    paint(out, "--sampler", kind, "--steps", "3", "--noise", "texture", "--set", "sampler.guidance_start=0",
          "--set", "sampler.guidance_end=0", "--set", "rigs.global_.views=3", "--set", "rigs.room.views=3",
          "--set", "rigs.furniture.views=2", "--stage1-only")
    m = metrics(out)
    assert m["nfe"] == 3 * 3                                   # 3 views x 3 steps, one half each
    assert m["integrated_t"]["mvis"] == timesteps_for(kind, 3).tolist()[1:]
    cfg = json.loads((Path(out) / "config.json").read_text())
    assert cfg["sampler"]["kind"] == kind and cfg["sampler"]["noise"] == "texture"


def test_each_distinct_prompt_is_encoded_once_and_the_vae_runs_only_at_integration_steps(sample_gl, monkeypatch):
    """Time outside the networks: the text encoders see each distinct prompt once per run (the denoiser keeps
    its embeddings), and the VAE decodes and encodes the views only at the steps that integrate, batched."""
    from roompainter.cameras import global_rig
    from roompainter.diffusion.denoiser import Denoiser
    from roompainter.diffusion.models import build_tiny
    from roompainter.sampling.mvis import sample
    from roompainter.sampling.views import prepare

    scene, rast, maps, sizes = sample_gl
    cfg = Config()
    cfg.sampler.kind, cfg.sampler.steps = "tcd", 4
    dn = Denoiser(build_tiny(), attention=False)
    texts, vae_calls = [], []
    real_text, real_decode, real_encode = dn._encode_text, dn.decode, dn.encode
    monkeypatch.setattr(dn, "_encode_text", lambda t: texts.append(t) or real_text(t))
    monkeypatch.setattr(dn, "decode", lambda z: vae_calls.append(("decode", len(z))) or real_decode(z))
    monkeypatch.setattr(dn, "encode", lambda x: vae_calls.append(("encode", len(x))) or real_encode(x))
    views = prepare(global_rig(scene, cfg.rigs, 64), rast, maps, sizes, cfg.texture, [])
    views.prompts = (["a", "b"] * len(views.rig))[:len(views.rig)]
    schedule = make_sampler("tcd", 4)
    steps = step_plan(schedule.timesteps, cfg.sampler, cfg.texture, "mvis")
    for _ in range(2):                                          # two rigs of one run
        sample(dn, schedule, views, cfg, steps, torch.Generator().manual_seed(0), False, "t")
    assert sorted(texts) == ["a", "b"]
    n = len(views.rig)
    assert vae_calls == [("decode", n), ("encode", n)] * (3 * 2)      # 3 integrating steps of 4, in each rig
