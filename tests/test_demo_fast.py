"""The fast demo (`--model demo-fast`): the demo model with its distilled few-step UNet, shipped in the package, and
every feature that works with `demo` working with it (PBR maps, per-instance prompts, edit, batch)."""
import json
import subprocess
import sys

import torch

from test_edit import edit
from test_pipeline import metrics

TINY_RIGS = ["--res", "64", "--set", "rigs.global_.views=2", "--set", "rigs.room.views=2", "--set",
             "rigs.furniture.views=2", "--set", "rigs.furniture.top_views=0", "--set", "atlas.max_size=256",
             "--set", "atlas.texels_per_metre=64", "--set", "render.preview_res=64", "--set", "render.previews=2"]


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "roompainter.cli.main", *args], capture_output=True, text=True,
                          timeout=900)


def test_demo_fast_is_the_demo_with_its_student_unet_and_profile():
    from roompainter.diffusion.models import load_models, model_profile

    demo, fast = load_models("demo", "cpu"), load_models("demo-fast", "cpu")
    assert fast.name == "demo-fast" and fast.native_res == demo.native_res == 256
    for a, b in zip(demo.text_encoders[1].parameters(), fast.text_encoders[1].parameters()):
        assert torch.equal(a, b)
    assert any(not torch.equal(a, b) for a, b in zip(demo.unet.parameters(), fast.unet.parameters()))
    from roompainter.training.fast import PROFILE

    rec = model_profile("demo-fast", "cpu").recommends
    demo_rec = model_profile("demo", "cpu").recommends
    # the demo's profile, with the student's (the shipped one is what the training command writes) on top
    assert {k: rec[k] for k in demo_rec if k not in PROFILE} == {k: v for k, v in demo_rec.items() if k not in PROFILE}
    assert {k: rec[k] for k in PROFILE} == PROFILE
    assert rec["sampler.steps"] <= 8 and rec["sampler.guidance_start"] <= 1 and rec["sampler.guidance_end"] <= 1


def test_demo_fast_paints_with_pbr_and_instance_prompts_then_edits_and_batches(tmp_path):
    out = tmp_path / "paint"
    r = _cli("paint", "--model", "demo-fast", "--out", str(out), "--quiet", *TINY_RIGS,
             "--instance-prompt", "double_bed=red leather double bed")
    assert r.returncode == 0, r.stderr[-2000:]
    m = metrics(out)
    assert m["model"] == "demo-fast" and m["pbr"]["estimator"] == "demo"
    views = 2 + 2 + 7 * 2 + 2          # + the views from below of the desk and the lamp (the profile's)
    steps = json.loads((out / "config.json").read_text())["sampler"]["steps"]
    assert m["nfe"] == views * steps                    # no guidance pass
    assert (out / "textured.glb").is_file() and 0 < m["coverage_final"] <= 1
    e = edit(out, "--instance", "double_bed", "--strength", "0.6", "--out", str(tmp_path / "edit"))
    assert e.returncode == 0
    assert metrics(tmp_path / "edit")["model"] == "demo-fast"
    jobs = tmp_path / "jobs.csv"
    jobs.write_text("id,scene,prompt,model\none,sample,A Japanese style bedroom,demo-fast\n")
    r = _cli("batch", str(jobs), "--out", str(tmp_path / "batch"), "--no-ray", "--retries", "0", "--quiet",
             *[x for x in TINY_RIGS if x != "--res" and x != "64"], "--set", "render.res=64")
    assert r.returncode == 0, r.stderr[-2000:]
    assert metrics(tmp_path / "batch" / "one")["model"] == "demo-fast"
