import os
import subprocess
import sys

import numpy as np
import pytest
import torch

from roompainter.diffusion.attention import RelatedViewAttnProcessor
from roompainter.diffusion.ddpm import DDPMSchedule


@pytest.fixture(scope="module")
def tiny():
    from roompainter.diffusion.models import build_tiny
    return build_tiny()


def test_timesteps_are_sdxls():
    s = DDPMSchedule.make(50)
    assert s.timesteps[:3].tolist() == [981, 961, 941] and s.timesteps[-1].item() == 1


def test_posterior_step_equals_diffusers():
    from diffusers import DDPMScheduler

    from roompainter.diffusion.configs import SCHEDULER

    ref = DDPMScheduler(**SCHEDULER)
    ref.set_timesteps(50)
    ours = DDPMSchedule.make(50)
    assert ref.timesteps.tolist() == ours.timesteps.tolist()
    g = torch.Generator().manual_seed(0)
    x = torch.randn(2, 4, 8, 8, generator=g)
    for t in ours.timesteps.tolist():
        eps = torch.randn(2, 4, 8, 8, generator=g)
        seed = 1000 + t
        expect = ref.step(eps, t, x, generator=torch.Generator().manual_seed(seed)).prev_sample
        noise = torch.randn(x.shape, generator=torch.Generator().manual_seed(seed))
        got = ours.step(x, ours.predict_x0(x, eps, t), t, noise)
        assert torch.allclose(got.float(), expect.float(), atol=1e-4, rtol=1e-4), t
        x = expect


def _attn():
    from diffusers.models.attention_processor import Attention, AttnProcessor2_0
    torch.manual_seed(0)
    a = Attention(query_dim=16, heads=2, dim_head=8)
    return a, AttnProcessor2_0()


def test_one_view_equals_stock_processor():
    a, stock = _attn()
    x = torch.randn(2, 10, 16)                       # two guidance halves of one view
    p = RelatedViewAttnProcessor()
    p.set_layout([[0]])
    assert torch.allclose(p(a, x), stock(a, x), atol=1e-6)


def test_related_views_and_halves():
    a, _ = _attn()
    n, L = 5, 7
    p = RelatedViewAttnProcessor()
    ring = [[i, (i - 1) % n, (i + 1) % n] for i in range(n)]
    p.set_layout(ring)
    x = torch.randn(2 * n, L, 16)                    # two halves of five views
    base = p(a, x)
    near = x.clone()
    near[1] += 1.0                                   # view 1 is related to view 0
    far = x.clone()
    far[3] += 1.0                                    # view 3 is not
    other_half = x.clone()
    other_half[n + 0] += 1.0                         # view 0 of the other half
    assert not torch.allclose(p(a, near)[0], base[0], atol=1e-5)
    assert torch.allclose(p(a, far)[0], base[0], atol=1e-6)
    assert torch.allclose(p(a, other_half)[0], base[0], atol=1e-6)
    p.enabled = False
    assert torch.allclose(p(a, near)[0], p(a, x)[0], atol=1e-6)   # --no-attn: views independent


def test_all_related_fold_equals_explicit_concatenation():
    a, _ = _attn()
    n = 4
    x = torch.randn(2 * n, 6, 16)
    fold = RelatedViewAttnProcessor()
    fold.set_layout([[i] + [j for j in range(n) if j != i] for i in range(n)])
    assert fold._all
    explicit = RelatedViewAttnProcessor()
    explicit.set_layout([[i] + [j for j in range(n) if j != i] for i in range(n)])
    explicit._all = False                              # force the gather path
    assert torch.allclose(fold(a, x), explicit(a, x), atol=1e-5)


def test_sdxl_random_has_the_real_parameter_count():
    from roompainter.diffusion.models import build_random
    m = build_random("sdxl", "meta")
    n = sum(p.numel() for p in m.unet.parameters())
    assert abs(n - 2.567e9) / 2.567e9 < 0.01
    assert sum(k.endswith("attn1.processor") for k in m.unet.attn_processors) == 70
    assert abs(sum(p.numel() for p in m.controlnet.parameters()) - 1.25e9) / 1.25e9 < 0.02


@pytest.mark.parametrize("family", ["sdxl", "sd15"])
def test_full_size_processors_land_on_every_attn1_and_no_attn2(family):
    """The full-size architectures (built on the meta device, no memory): the denoiser installs related-view
    attention on all of the UNet's self-attention layers (SDXL: 70) and on none of its cross-attention layers,
    and leaves the ControlNet's stock; the dry run's parameter figures are the built models'."""
    from roompainter.diffusion.attention import RelatedViewAttnProcessor
    from roompainter.diffusion.denoiser import Denoiser
    from roompainter.diffusion.models import build_random, parameter_count

    m = build_random(family, "meta", torch.bfloat16)
    assert next(m.unet.parameters()).dtype == torch.bfloat16       # built in the target dtype, not cast
    Denoiser(m)
    procs = m.unet.attn_processors
    ours = {k for k, p in procs.items() if isinstance(p, RelatedViewAttnProcessor)}
    attn1 = {k for k in procs if k.endswith("attn1.processor")}
    assert ours == attn1 and len(attn1) == (70 if family == "sdxl" else 16)
    assert not any(k.endswith("attn2.processor") for k in ours)
    assert not any(isinstance(p, RelatedViewAttnProcessor) for p in m.controlnet.attn_processors.values())
    n = sum(p.numel() for mod in (m.unet, m.controlnet, m.vae, *m.text_encoders) for p in mod.parameters())
    assert abs(n - parameter_count(f"{family}-random")) / n < 0.001


def test_tiny_vae_round_trips(tiny):
    from roompainter.diffusion.denoiser import Denoiser
    d = Denoiser(tiny)
    yy, xx = torch.meshgrid(torch.linspace(0, 1, 64), torch.linspace(0, 1, 64), indexing="ij")
    img = torch.stack([0.5 + 0.3 * torch.sin(4 * xx), 0.4 + 0.3 * yy, 0.6 - 0.2 * xx * yy], -1)[None]
    z = d.encode(img)
    assert z.shape == (1, 4, 8, 8)
    assert (d.decode(z) - img).abs().mean() < 0.01


def test_save_and_load_by_folder(tiny, tmp_path):
    from roompainter.diffusion.denoiser import Denoiser
    from roompainter.diffusion.models import load_models, save_models
    folder = save_models(tiny, tmp_path / "tiny-pipe")
    assert (folder / "unet" / "diffusion_pytorch_model.safetensors").exists()
    loaded = load_models(str(folder), device="cpu")
    assert loaded.family == "sdxl" and loaded.real_weights is False and loaded.native_res == 256
    x = torch.randn(2, 4, 8, 8, generator=torch.Generator().manual_seed(0))
    ctrl = torch.rand(2, 3, 64, 64, generator=torch.Generator().manual_seed(1))
    outs = []
    for m in (tiny, loaded):
        d = Denoiser(m)
        emb = d.encode_prompts(["a room", "a bed"], "")
        outs.append(d.eps(x, 501, emb, ctrl, 7.5, [[0, 1], [1, 0]]))
    assert torch.allclose(outs[0], outs[1], atol=1e-5)


def test_v_prediction_round_trips_and_is_turned_into_epsilon(tiny, tmp_path):
    """The identity behind eps_from_v, and a folder whose scheduler config says v_prediction: its raw output
    (here tiny's own) reaches the sampler as sqrt(abar) v + sqrt(1 - abar) x_t after guidance."""
    import dataclasses
    import json

    from roompainter.diffusion.ddpm import alphas_cumprod, eps_from_v
    from roompainter.diffusion.denoiser import Denoiser
    from roompainter.diffusion.models import load_models, save_models

    g = torch.Generator().manual_seed(3)
    x0, eps = torch.randn(2, 4, 8, 8, generator=g), torch.randn(2, 4, 8, 8, generator=g)
    a = float(alphas_cumprod()[700])
    x_t = a ** 0.5 * x0 + (1 - a) ** 0.5 * eps
    v = a ** 0.5 * eps - (1 - a) ** 0.5 * x0
    assert torch.allclose(eps_from_v(v, x_t, a), eps, atol=1e-5)

    folder = save_models(dataclasses.replace(tiny, prediction_type="v_prediction"), tmp_path / "v-pipe")
    cfg = json.loads((folder / "scheduler" / "scheduler_config.json").read_text())
    assert cfg["prediction_type"] == "v_prediction" and cfg["beta_schedule"] == "scaled_linear"
    vm = load_models(str(folder), device="cpu")
    assert vm.prediction_type == "v_prediction"
    assert load_models(str(save_models(tiny, tmp_path / "e-pipe")), device="cpu").prediction_type == "epsilon"
    ctrl = torch.rand(2, 3, 64, 64, generator=g)
    outs = []
    for m in (tiny, vm):
        d = Denoiser(m)
        outs.append(d.eps(x_t, 700, d.encode_prompts(["a room", "a bed"], ""), ctrl, 7.5, None))
    assert torch.allclose(outs[1], eps_from_v(outs[0], x_t, a), atol=1e-5)
    assert not torch.allclose(outs[1], outs[0], atol=1e-3)


def test_missing_weights_fail_fast_with_a_useful_message(tmp_path):
    code = ("import time; from roompainter.diffusion.models import load_models\n"
            "t = time.time()\n"
            "try:\n    load_models('sdxl', device='cpu')\nexcept Exception as e:\n"
            "    print(type(e).__name__, time.time() - t); print(e)\n")
    env = dict(os.environ, HF_HOME=str(tmp_path / "hf"), HF_HUB_OFFLINE="1")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120)
    kind, secs = r.stdout.splitlines()[0].split()
    msg = r.stdout.splitlines()[1]
    assert kind == "ModelError" and float(secs) < 60      # no network wait (a hub timeout would take minutes)
    assert "stabilityai/stable-diffusion-xl-base-1.0" in msg and str(tmp_path / "hf") in msg and "tiny" in msg


def test_guidance_and_phase_plan():
    from roompainter.config import Config
    from roompainter.sampling.schedule import step_plan
    c = Config()
    s = DDPMSchedule.make(50)
    p = step_plan(s.timesteps, c.sampler, c.texture, "mvis")
    assert p[0].guidance == 10.0 and abs(p[-1].guidance - 7.0) < 1e-9
    assert p[0].exponent == 1.0 and p[-1].exponent == 6.0
    integ = [st.t for st in p if st.integrate]
    assert all(t <= 900 for t in integ) and min(integ) > 300
    assert all(st.integrate for st in p if 500 < st.t <= 900)
    alt = [st.integrate for st in p if 300 < st.t <= 500]
    assert any(alt) and not all(alt)
    r = step_plan(s.timesteps, c.sampler, c.texture, "mvrs")
    assert all(st.repaint and not st.integrate for st in r if st.t > 800)
    assert all(st.repaint and st.integrate for st in r if 500 < st.t <= 800)
    assert not any(st.repaint for st in r if st.t <= 500)
    assert not any(st.integrate for st in step_plan(s.timesteps, c.sampler, c.texture, "mvis", use_integration=False))


def test_phase_boundaries_move_with_the_view_size():
    import math

    from roompainter.config import Config
    from roompainter.sampling.schedule import phases_at, step_plan
    c = Config()
    c.sampler.phase_reference_res = 1024            # the demo model's profile (the paper's default is 0)
    s = DDPMSchedule.make(20)
    ac = s.alphas_cumprod
    def snr(f):
        return float(ac[round(f * 1000)] / (1 - ac[round(f * 1000)]))
    # At the paper's 1024 px (and with the shift off) the boundaries are the paper's fractions.
    assert phases_at(c.sampler.mvis, 1024, 1024, ac) == c.sampler.mvis
    assert phases_at(c.sampler.mvis, 256, 0, ac) == c.sampler.mvis
    for ph in (c.sampler.mvis, c.sampler.mvrs):
        for res in (512, 256):
            moved = phases_at(ph, res, 1024, ac)
            pairs = [(ph.first_end, moved.first_end), (ph.integrate_end, moved.integrate_end),
                     (ph.alternate_end, moved.alternate_end)]
            for old, new in pairs:
                # Earlier in t (less noise), where the SNR is (1024 / res)^2 times the paper's boundary's.
                assert new < old
                assert math.isclose(snr(new), snr(old) * (1024 / res) ** 2, rel_tol=0.08)
            assert 1.0 >= moved.first_end >= moved.integrate_end >= moved.alternate_end >= 0.0
    # A 256 px plan integrates at smaller t than the fractions as written: every step from 551 to 151, then 101
    # (of the alternating 101 and 51).
    p = step_plan(s.timesteps, c.sampler, c.texture, "mvis", res=256, alphas_cumprod=ac)
    assert [st.t for st in p if st.integrate] == [551, 501, 451, 401, 351, 301, 251, 201, 151, 101]
    assert [st.t for st in step_plan(s.timesteps, c.sampler, c.texture, "mvis") if st.integrate] == [
        851, 801, 751, 701, 651, 601, 551, 501, 451, 351]
    c.sampler.phase_reference_res = 0
    assert step_plan(s.timesteps, c.sampler, c.texture, "mvis", res=256, alphas_cumprod=ac) == step_plan(
        s.timesteps, c.sampler, c.texture, "mvis")


def test_prompts():
    from roompainter.cameras import Camera
    from roompainter.diffusion.prompts import direction_word, furniture_prompt, view_prompt
    from roompainter.scene import sample_room
    s = sample_room()
    inst = torch.full((10, 10), 0)
    inst[:5, :5] = s.index("wardrobe")
    inst[0, 0] = s.index("chair")                        # 1% exactly: not more than sigma
    inst[9, :3] = s.index("desk")
    assert view_prompt("A Chinese style bedroom", s, inst) == "A Chinese style bedroom with wardrobe and desk."
    c = np.zeros(3)
    front = np.array([0, 0, 1.0])
    assert direction_word(Camera([0, 0.2, 2], c, 1.0), c, front) == "front"
    assert direction_word(Camera([2, 0.2, 0], c, 1.0), c, front) == "side"
    assert direction_word(Camera([1.4, 0.2, 1.4], c, 1.0), c, front) == "front side"
    assert direction_word(Camera([0, 0.2, -2], c, 1.0), c, front) == "rear"
    assert direction_word(Camera([0, 3, 0.5], c, 1.0), c, front) == "top-down"
    want = "A Chinese-style single bed, front view"
    assert furniture_prompt("A Chinese style bedroom", "single bed", "front") == want


def test_depth_control_convention():
    from roompainter.render.buffers import GBuffers
    from roompainter.sampling.views import depth_control
    d = torch.tensor([[[0.0, 1.0], [2.0, 4.0]]])
    m = d > 0
    z = torch.zeros(1, 2, 2)
    ids = torch.where(m, 0, -1)
    gb = GBuffers(d, torch.zeros(1, 2, 2, 3), z, ids, ids.clone(), torch.zeros(1, 2, 2, 2), m)
    c = depth_control(gb)
    assert c.shape == (1, 3, 2, 2)
    assert c[0, 0, 0, 0] == 0 and c[0, 0, 0, 1] == 1 and c[0, 0, 1, 1] == 0 and 0 < c[0, 0, 1, 0] < 1


def test_a_folder_says_its_profile(tiny, tmp_path):
    """roompainter.json "config" (dotted keys; 0.2's "sampler" too) is read without loading the model, before a
    run's fingerprint; registry names and folders without one have no profile (they run the paper)."""
    import json

    from roompainter.diffusion.models import load_models, model_profile, save_models
    from roompainter.errors import ModelError
    from roompainter.training.train import RECOMMENDED_CONFIG

    folder = save_models(tiny, tmp_path / "tiny-pipe")
    assert model_profile(str(folder), "cpu").recommends == {} and model_profile(str(folder), "cpu").source is None
    meta = json.loads((folder / "roompainter.json").read_text())
    (folder / "roompainter.json").write_text(json.dumps({**meta, "sampler": {"guidance_start": 4.0},
                                                         "config": {"texture.border_feather_px": 2.0}}))
    prof = model_profile(str(folder), "cpu")
    assert prof.recommends == {"sampler.guidance_start": 4.0, "texture.border_feather_px": 2.0}
    assert prof.source == str(folder / "roompainter.json") and prof.native_res == tiny.native_res
    assert load_models(str(folder), device="cpu").extra["config"] == {"texture.border_feather_px": 2.0}
    assert model_profile("demo", "cpu").recommends == RECOMMENDED_CONFIG
    assert model_profile("auto", "cpu").recommends == model_profile("demo-fast", "cpu").recommends
    assert model_profile("auto", "cpu").resolved == "demo-fast"
    for name in ("tiny", "sdxl", "sdxl-small", "sd15", "sdxl-random"):
        assert model_profile(name, "cpu").recommends == {}, name
    for bad in ({"sampler": [4.0]}, {"native_res": "big"}, {"vae_norm_eps": {"x": "tiny"}}, {"config": 3}):
        (folder / "roompainter.json").write_text(json.dumps({**meta, **bad}))
        with pytest.raises(ModelError, match="wrong type") as e:
            model_profile(str(folder), "cpu")
        assert "\n" not in str(e.value)
