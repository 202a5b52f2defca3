"""Per-instance prompts at paint time and `roompainter edit` (issue #15), with the tiny model at small sizes."""
import hashlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from conftest import one_line_error
from test_pipeline import SMALL, metrics, paint

BED_TEXT = "red leather double bed"


def cli(*args, timeout=900):
    return subprocess.run([sys.executable, "-m", "roompainter.cli.main", *args], capture_output=True, text=True,
                          timeout=timeout)


def edit(src, *extra, check=True):
    r = cli("edit", str(src), "--quiet", *extra)
    if check:
        assert r.returncode == 0, r.stderr[-2000:]
    return r


def tree_hashes(root: Path, skip=("edits",)) -> dict:
    out = {}
    for p in sorted(root.rglob("*")):
        rel = p.relative_to(root)
        if p.is_file() and rel.parts[0] not in skip:
            out[str(rel)] = hashlib.sha256(p.read_bytes()).hexdigest()
    return out


def pixels(run) -> dict:
    return {p.name: np.asarray(Image.open(p)) for p in sorted((Path(run) / "textures").glob("*.png"))}


@pytest.fixture(scope="module")
def source(tmp_path_factory):
    out = tmp_path_factory.mktemp("edit") / "src"
    paint(out, "--seed", "5", "--instance-prompt", f"double_bed={BED_TEXT}")
    return out, tree_hashes(out)


def test_instance_prompt_replaces_the_category_in_stage2(source):
    out, _ = source
    bed = np.load(out / "instances" / "001_double_bed.npz")
    assert all(str(p).startswith(f"A Chinese-style {BED_TEXT}, ") for p in bed["prompts"])
    wardrobe = np.load(out / "instances" / "002_wardrobe.npz")
    assert all(str(p).startswith("A Chinese-style wardrobe, ") for p in wardrobe["prompts"])
    assert json.loads((out / "config.json").read_text())["instance_prompts"] == {"double_bed": BED_TEXT}
    # Stage 1 names the bed by its category as before.
    assert all(BED_TEXT not in p for p in json.loads((out / "stage1" / "done.json").read_text())["prompts"])


def test_instance_prompts_from_a_config_file(tmp_path):
    from roompainter.config import Config
    from roompainter.sampling.mvrs import instance_prompts
    from roompainter.cameras import furniture_rig
    from roompainter.scene import sample_room

    f = tmp_path / "c.toml"
    f.write_text('[instance_prompts]\nwardrobe = "A Japanese-style tall wardrobe"\nroom_frame = "white walls"\n')
    cfg = Config.load(f)
    scene = sample_room()
    k = next(i for i, x in enumerate(scene.instances) if x.name == "wardrobe")
    rig = furniture_rig(scene, scene.instances[k], cfg.rigs, 64)
    ps = instance_prompts(scene, k, rig, cfg.prompt, cfg.instance_prompts)
    assert all(p.startswith("A Japanese-style tall wardrobe, ") for p in ps)      # names its own style
    assert instance_prompts(scene, 0, rig, cfg.prompt, cfg.instance_prompts)[0] == \
        "A Chinese style bedroom, white walls, without furniture."
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"instance_prompts": {"wardrobe": 3}}))
    r = cli("paint", "--config", str(bad), "--out", str(tmp_path / "x"), *SMALL)
    one_line_error(r, "instance_prompts")


def test_unknown_instance_prompt_is_one_line_listing_instances(tmp_path):
    r = cli("paint", "--out", str(tmp_path / "x"), *SMALL, "--instance-prompt", "sofa=blue velvet sofa")
    one_line_error(r, "sofa", "no such instance", "room_frame", "double_bed", "table_lamp")
    assert not (tmp_path / "x" / "run.json").exists()
    one_line_error(cli("paint", "--out", str(tmp_path / "y"), *SMALL, "--instance-prompt", "sofa"), "NAME=TEXT")


def test_edit_keeps_every_other_instance_bit_identical(source):
    src, hashes = source
    r = edit(src, "--instance", "wardrobe")
    new = src / "edits" / "1"
    assert new.is_dir(), r.stderr
    for f in ("textured.glb", "textured.obj", "previews/contact.png", "metrics.json", "config.json",
              "stage1/painted.npz", "instances/002_wardrobe.npz"):
        assert (new / f).exists(), f
    a, b = pixels(src), pixels(new)
    assert a.keys() == b.keys()
    for name in a:
        if name == "002_wardrobe.png":
            assert (a[name] != b[name]).any()
        else:
            assert np.array_equal(a[name], b[name]), name
            assert (src / "textures" / name).read_bytes() == (new / "textures" / name).read_bytes()
    m = metrics(new)
    assert m["edited"] == ["wardrobe"] and m["edit_source"] == str(src.resolve())
    rows = {row["name"]: row for row in m["instances"]}
    assert rows["wardrobe"]["edited"] is True and rows["desk"]["edited"] is False
    cfg = json.loads((new / "config.json").read_text())
    assert m["edits"][-1]["instances"] == ["wardrobe"] and m["edits"][-1]["source"] == str(src.resolve())
    assert cfg["seed"] == 6 and m["edits"][-1]["seed"] == 6     # a new sample: the source's seed + 1
    assert tree_hashes(src) == hashes                         # the source run is never modified
    # eval reads an edited run and says what was edited.
    r = cli("eval", str(new), "--json")
    assert r.returncode == 0, r.stderr[-2000:]
    row = json.loads(r.stdout)["runs"][0]
    assert row["edited"] == "wardrobe"
    # The same command again finds the same folder and has nothing to do.
    edit(src, "--instance", "wardrobe")
    assert not (src / "edits" / "2").exists()


def test_lower_strength_changes_the_texture_less(source, tmp_path):
    src, hashes = source
    old = pixels(src)["002_wardrobe.png"].astype(np.float32)
    diffs = {}
    for s in ("1", "0.3"):
        out = tmp_path / f"s{s}"
        edit(src, "--instance", "wardrobe", "--strength", s, "--seed", "11", "--out", str(out))
        diffs[s] = float(np.abs(pixels(out)["002_wardrobe.png"].astype(np.float32) - old).mean())
    assert 0 < diffs["0.3"] < diffs["1"], diffs
    assert tree_hashes(src) == hashes


def test_edit_with_a_prompt_and_an_edit_of_an_edit(source, tmp_path):
    src, hashes = source
    first = tmp_path / "first"
    edit(src, "--instance", "desk", "--prompt", "A Japanese-style writing desk", "--out", str(first))
    z = np.load(first / "instances" / "005_desk.npz")
    assert all(str(p).startswith("A Japanese-style writing desk, ") for p in z["prompts"])
    second = tmp_path / "second"
    edit(first, "--instance", "chair", "--out", str(second))
    a, b = pixels(first), pixels(second)
    for name in a:
        if name != "006_chair.png":
            assert np.array_equal(a[name], b[name]), name     # the first edit's desk included
    assert (a["006_chair.png"] != b["006_chair.png"]).any()
    m = metrics(second)
    assert [e["instances"] for e in m["edits"]] == [["desk"], ["chair"]]
    assert tree_hashes(src) == hashes


def test_a_killed_edit_resumes(source, tmp_path):
    src, _ = source
    args = ["--instance", "wardrobe", "--instance", "desk", "--seed", "21"]
    whole = tmp_path / "whole"
    edit(src, *args, "--out", str(whole))
    out = tmp_path / "killed"
    p = subprocess.Popen([sys.executable, "-m", "roompainter.cli.main", "edit", str(src), "--quiet", *args, "--out",
                          str(out)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    t0 = time.time()
    while not (out / "instances" / "002_wardrobe.npz").exists():
        assert p.poll() is None, "the edit ended before it could be killed"
        assert time.time() - t0 < 600
        time.sleep(0.05)
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    assert not (out / "metrics.json").exists()
    edit(src, *args, "--out", str(out))
    assert "wardrobe: already done, skipped" in (out / "log.txt").read_text()
    a, b = pixels(whole), pixels(out)
    assert all(np.array_equal(a[n], b[n]) for n in a)


def test_edit_refuses_what_it_cannot_edit(source, tmp_path):
    src, hashes = source
    one_line_error(edit(tmp_path / "nothing", "--instance", "desk", check=False), "no such run folder")
    (tmp_path / "empty").mkdir()
    one_line_error(edit(tmp_path / "empty", "--instance", "desk", check=False), "not a finished RoomPainter run")
    s1 = tmp_path / "s1"
    paint(s1, "--stage1-only")
    one_line_error(edit(s1, "--instance", "desk", check=False), "stage-1-only")
    one_line_error(edit(src, "--instance", "sofa", check=False), "sofa", "no such instance", "wardrobe")
    one_line_error(edit(src, "--instance", "desk", "--strength", "1.5", check=False), "--strength")
    one_line_error(edit(src, "--instance", "desk", "--out", str(src), check=False), "never modifies")
    assert tree_hashes(src) == hashes


def test_batch_runs_edit_rows_and_instance_prompts(source, tmp_path):
    src, hashes = source
    man = tmp_path / "jobs.jsonl"
    small = {"render.res": 64, "sampler.steps": 4, "atlas.max_size": 256, "atlas.texels_per_metre": 64,
             "render.preview_res": 128}
    man.write_text("\n".join(json.dumps(r) for r in [
        {"id": "bed", "scene": "sample", "model": "tiny", "instance_prompts": {"double_bed": BED_TEXT}, **small},
        {"id": "redo", "edit": str(src), "instances": ["night_table_left"], "strength": 0.5}]) + "\n")
    r = cli("batch", str(man), "--out", str(tmp_path / "b"), "--no-ray", "--quiet")
    assert r.returncode == 0, r.stderr[-2000:]
    bed = np.load(tmp_path / "b" / "bed" / "instances" / "001_double_bed.npz")
    assert BED_TEXT in str(bed["prompts"][0])
    m = metrics(tmp_path / "b" / "redo")
    assert m["edited"] == ["night_table_left"]
    a, b = pixels(src), pixels(tmp_path / "b" / "redo")
    assert all(np.array_equal(a[n], b[n]) for n in a if n != "003_night_table_left.png")
    summary = (tmp_path / "b" / "summary.csv").read_text()
    assert "night_table_left" in summary
    assert tree_hashes(src) == hashes
