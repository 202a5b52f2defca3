"""End to end, with the tiny model at small sizes (64-pixel views, 10 steps, small atlases)."""
import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import torch
import trimesh
from PIL import Image

from conftest import furnished_fixture_room

SMALL = ["--model", "tiny", "--res", "64", "--steps", "10", "--quiet", "--set", "atlas.max_size=256",
         "--set", "atlas.texels_per_metre=64", "--set", "render.preview_res=128"]


def paint(out, *extra, check=True):
    r = subprocess.run([sys.executable, "-m", "roompainter.cli.main", "paint", "--out", str(out), *SMALL, *extra],
                       capture_output=True, text=True, timeout=900)
    if check:
        assert r.returncode == 0, r.stderr[-2000:]
    return r


def metrics(out):
    return json.loads((Path(out) / "metrics.json").read_text())


def textures(out):
    return {p.name: np.asarray(Image.open(p)) for p in sorted((Path(out) / "textures").glob("*.png"))}


@pytest.fixture(scope="module")
def full_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("runs") / "full"
    r = paint(out, "--seed", "3")
    assert "random weights" in r.stderr          # the tiny banner
    return out


def test_stage1_contract_and_mvis_consistency(tmp_path):
    paint(tmp_path / "mvis", "--stage1-only")
    paint(tmp_path / "plain", "--stage1-only", "--no-mvis")
    a, b = metrics(tmp_path / "mvis"), metrics(tmp_path / "plain")
    for k in ["model", "real_weights", "device", "seed", "time_s", "nfe", "consistency_rmse"]:
        assert k in a
    assert a["real_weights"] is False and a["model"] == "tiny" and a["nfe"] == 10 * 6 * 2
    # The tiny model has no profile: the paper's boundaries as written, at any view size, recorded per stage.
    assert a["phase_boundaries"] == {"mvis": {"first_end": 0.9, "integrate_end": 0.5, "alternate_end": 0.3},
                                     "mvrs": {"first_end": 0.8, "integrate_end": 0.5, "alternate_end": 0.3}}
    assert a["consistency_rmse"] <= 0.5 * b["consistency_rmse"], (a["consistency_rmse"], b["consistency_rmse"])
    st1 = tmp_path / "mvis" / "stage1"
    assert len(list((st1 / "views").glob("*.png"))) == 6 and (tmp_path / "mvis" / "contact.png").exists()
    assert len(list((st1 / "textures").glob("*.png"))) == 8
    cfg = json.loads((tmp_path / "mvis" / "config.json").read_text())
    assert cfg["sampler"]["steps"] == 10 and cfg["render"]["res"] == 64 and cfg["model"]["name"] == "tiny"
    prompts = json.loads((st1 / "done.json").read_text())["prompts"]
    assert all(p.startswith("A Chinese style bedroom") for p in prompts)
    assert any(" with " in p and "double bed" in p for p in prompts)


def test_same_seed_same_result_and_no_attn_differs(tmp_path):
    paint(tmp_path / "a", "--stage1-only", "--seed", "5")
    paint(tmp_path / "b", "--stage1-only", "--seed", "5")
    paint(tmp_path / "c", "--stage1-only", "--seed", "5", "--no-attn")
    ta, tb, tc = textures(tmp_path / "a"), textures(tmp_path / "b"), textures(tmp_path / "c")
    assert all(np.array_equal(ta[k], tb[k]) for k in ta)
    assert any(not np.array_equal(ta[k], tc[k]) for k in ta)


def test_full_run_outputs(full_run):
    m = metrics(full_run)
    for k in ["model", "real_weights", "device", "seed", "time_s", "nfe", "peak_mem_bytes", "coverage_stage1",
              "coverage_final", "novel_view_unpainted", "consistency_rmse", "instances"]:
        assert k in m
    assert set(m["time_s"]) >= {"total", "stage1", "stage2", "instances"}
    names = [i["name"] for i in m["instances"]]
    assert len(names) == 8 == len(set(names))                    # every instance repainted, once
    for row in m["instances"]:
        assert {"name", "category", "kind", "coverage", "views", "time_s"} <= set(row)
        base = 12 if row["kind"] == "room_frame" else 9           # the paper's rigs
        assert row["views"] == base and row["coverage"] > 0
    # Decoupled, the room frame's 12 views see the floor under and behind the furniture that stage 1's six
    # views in the furnished room could not: its coverage rises by at least 0.2, to at least 0.95
    # (measured 0.998 from 0.6 or so).
    frame = next(r for r in m["instances"] if r["kind"] == "room_frame")
    assert frame["coverage"] >= max(0.95, frame["coverage_stage1"] + 0.2), frame
    for f in ["textured.glb", "textured.obj", "textured.mtl", "config.json", "log.txt", "previews/contact.png"]:
        assert (full_run / f).exists(), f
    assert len(list((full_run / "previews").glob("preview*.png"))) == 10
    glb = trimesh.load(full_run / "textured.glb", force="scene")
    assert len(glb.geometry) == 8
    mats = set()
    for g in glb.geometry.values():
        assert g.visual.kind == "texture" and g.visual.material.baseColorTexture is not None
        mats.add(g.visual.material.name)
    assert len(mats) == 8
    obj = (full_run / "textured.obj").read_text()
    assert obj.count("\nusemtl ") == 8
    for line in (full_run / "textured.mtl").read_text().splitlines():
        if line.startswith("map_Kd"):
            assert (full_run / line.split()[1]).exists()


def test_stage2_fills_what_stage1_leaves(full_run, tmp_path):
    paint(tmp_path / "s1", "--seed", "3", "--no-mvrs")
    s1, full = metrics(tmp_path / "s1"), metrics(full_run)
    assert (tmp_path / "s1" / "textured.glb").exists() and "instances" not in s1
    assert full["novel_view_unpainted"] < 0.5 * s1["novel_view_unpainted"]


def test_resume_after_kill_matches_uninterrupted(full_run, tmp_path):
    out = tmp_path / "killed"
    cmd = [sys.executable, "-m", "roompainter.cli.main", "paint", "--out", str(out), *SMALL, "--seed", "3"]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    inst = out / "instances"
    t0 = time.time()
    while time.time() - t0 < 600 and len(list(inst.glob("*.npz"))) < 3 and p.poll() is None:
        time.sleep(0.2)
    assert p.poll() is None, "the run ended before it could be killed"
    p.send_signal(signal.SIGKILL)
    p.wait()
    done_before = len(list(inst.glob("*.npz")))
    assert 3 <= done_before < 8
    paint(out, "--seed", "3")
    log = (out / "log.txt").read_text()
    assert log.count("already done, skipped") == done_before
    assert log.count("repainted in") == 8                          # each instance repainted exactly once
    a, b = textures(full_run), textures(out)
    assert a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)


def test_other_settings_refused_unless_forced(full_run, tmp_path):
    out = tmp_path / "x"
    paint(out, "--stage1-only", "--seed", "1")
    r = paint(out, "--stage1-only", "--seed", "2", check=False)
    lines = [ln for ln in r.stderr.splitlines() if ln.startswith("error")]
    assert r.returncode != 0 and len(lines) == 1 and "different settings" in lines[0] and "Traceback" not in r.stderr
    paint(out, "--stage1-only", "--seed", "2", "--force")
    assert metrics(out)["seed"] == 2


def test_fixture_room_end_to_end(tmp_path):
    from roompainter.scene.compose import save_glb
    scene_path = tmp_path / "fixture_room.glb"
    save_glb(furnished_fixture_room(), scene_path)
    out = tmp_path / "fx"
    paint(out, str(scene_path), "--prompt", "A Japanese style kitchen", "--set", "rigs.furniture.views=3",
          "--set", "rigs.room.views=4")
    m = metrics(out)
    cats = {r["category"] for r in m["instances"]}
    assert {"chair", "sink", "refrigerator", "room"} <= cats
    prompts = json.loads((out / "stage1" / "done.json").read_text())["prompts"]
    assert any("refrigerator" in p or "lower shelf" in p or "cube" in p for p in prompts)
    fridge = next((out / "instances").glob("*refrigerator.npz"))
    p2 = [str(p) for p in np.load(fridge)["prompts"]]
    assert all(p.startswith("A Japanese-style refrigerator, ") and p.endswith(" view") for p in p2)
    # The chair's own UVs are a usable atlas and are kept; the fridge (one node, four materials) stacks its
    # charts, so it is unwrapped.
    uvs = m["uvs"]
    assert uvs["frl_apartment_chair_05"]["used"] == "kept"
    fridge_uvs = uvs["frl_apartment_refrigerator"]
    assert fridge_uvs["used"] == "unwrapped" and "overlaps" in fridge_uvs["why"] and fridge_uvs["overlap"] > 0.01


def test_glb_texel_lands_where_it_should(tmp_path):
    """A texture with four coloured quadrants, exported and re-read: each face keeps its colour."""
    from roompainter.atlas import unwrap_scene
    from roompainter.config import AtlasConfig
    from roompainter.export import export_glb
    from roompainter.render import TextureSet
    from roompainter.render.texturing import bilinear_taps, gather_bilinear
    from roompainter.scene import sample_room

    s = unwrap_scene(sample_room(), AtlasConfig(cache_dir=str(tmp_path), max_size=128))
    s.instances = s.instances[:2]
    sizes = [i.texture_size for i in s]
    tex = TextureSet.zeros(sizes, 3)
    for k, T in enumerate(sizes):
        v = tex.view(k)
        v[: T // 2, : T // 2] = torch.tensor([1.0, 0, 0])
        v[: T // 2, T // 2:] = torch.tensor([0, 1.0, 0])
        v[T // 2:, : T // 2] = torch.tensor([0, 0, 1.0])
        v[T // 2:, T // 2:] = torch.tensor([1.0, 1.0, 0])
    export_glb(tmp_path / "t.glb", s, tex)
    back = trimesh.load(tmp_path / "t.glb", force="scene")
    for k, inst in enumerate(s.instances):
        g = next(g for name, g in back.geometry.items() if name.startswith(f"{k:03d}_"))
        img = np.asarray(g.visual.material.baseColorTexture.convert("RGB"), dtype=np.float32) / 255
        cen_uv = torch.from_numpy(g.visual.uv[g.faces].mean(1)).float()     # trimesh flips glTF's v back
        ours = torch.from_numpy(inst.uv[inst.faces].mean(1))
        idx, w = bilinear_taps(ours, torch.full((len(ours),), k), sizes, tex.offsets)
        want = gather_bilinear(tex.data, idx, w)
        T = img.shape[0]
        col = (cen_uv[:, 0] * T).long().clamp(0, T - 1)
        row = ((1 - cen_uv[:, 1]) * T).long().clamp(0, T - 1)
        got = torch.from_numpy(img[row.numpy(), col.numpy()])
        clean = (want.max(1).values > 0.99) & ((want - want.round()).abs().max(1).values < 1e-3)
        assert clean.sum() > 20
        assert torch.allclose(got[clean], want[clean], atol=0.02)


def test_eval_recomputes_saved_metrics_and_says_what_is_unavailable(full_run, tmp_path):
    s1 = tmp_path / "s1"
    paint(s1, "--seed", "3", "--no-mvrs")
    r = subprocess.run([sys.executable, "-m", "roompainter.cli.main", "eval", str(full_run), str(s1), "--json"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    res = json.loads(r.stdout)
    full, only1 = res["runs"]
    for run, saved in ((full, metrics(full_run)), (only1, metrics(s1))):
        assert run["coverage_final"] == pytest.approx(saved["coverage_final"], abs=1e-6)
        assert run["novel_view_unpainted"] == pytest.approx(saved["novel_view_unpainted"], abs=2e-3)
        # Recomputed from the 8-bit PNGs of stage 1's views and textures.
        assert run["consistency_rmse"] == pytest.approx(saved["consistency_rmse_stage1"], abs=0.02)
        assert run["seam_score"] > 0 and run["seam_pairs"] > 0
    assert only1["novel_view_unpainted"] > full["novel_view_unpainted"]
    try:
        import open_clip  # noqa: F401 - imported only to see whether it is installed
    except ImportError:
        assert "clip_score" not in full and "not installed" in res["unavailable"]["clip_score"]
        table = subprocess.run([sys.executable, "-m", "roompainter.cli.main", "eval", str(full_run)],
                               capture_output=True, text=True, timeout=600).stdout
        assert table.startswith("| run |") and "| n/a |" in table and "CLIP: unavailable here" in table


NOTE = " [tiny model: random weights, not a real painting]"


def test_preview_sheet_labels_every_cell_and_says_no_real_weights(full_run):
    """previews/contact.png is exactly the sheet of the saved previews with the expected title (the prompt and
    the no-real-weights note) and a label over every one of the ten cells, the second row included."""
    from roompainter.imaging import contact_sheet

    sheet = np.asarray(Image.open(full_run / "previews" / "contact.png").convert("RGB"))
    imgs = [np.asarray(Image.open(full_run / "previews" / f"preview{i:02d}.png").convert("RGB")) for i in range(10)]
    seen = metrics(full_run)["preview_instances_seen"]
    labels = [[f"novel view {i + j} ({seen[i + j]} instances)" for j in range(5)] for i in (0, 5)]
    want = contact_sheet([imgs[:5], imgs[5:]], ["", ""], [], title=f"A Chinese style bedroom: 10 novel views{NOTE}",
                         cell=256, cell_labels=labels)
    assert np.array_equal(sheet, want)
    blank = contact_sheet([imgs[:5], imgs[5:]], ["", ""], [], title=f"A Chinese style bedroom: 10 novel views{NOTE}",
                          cell=256, cell_labels=[[""] * 5, [""] * 5])
    # Every cell's label strip holds text.
    diff = (sheet != blank).any(-1)
    rows = np.nonzero(diff.any(1))[0]
    bands = np.split(rows, np.nonzero(np.diff(rows) > 1)[0] + 1)
    assert len(bands) == 2
    for band in bands:
        cols = np.nonzero(diff[band].any(0))[0]
        assert len(np.split(cols, np.nonzero(np.diff(cols) > 40)[0] + 1)) == 5


def _title_lines(sheet: np.ndarray) -> int:
    """Lines of title text: bands of rows above the first label with near-white title pixels."""
    white = (sheet[:80] >= 235).all(-1).any(1)
    rows = np.nonzero(white)[0]
    return 0 if not len(rows) else len(np.split(rows, np.nonzero(np.diff(rows) > 3)[0] + 1))


def test_stage_sheets_show_depth_final_and_rendered_per_view(full_run):
    from roompainter.imaging import _wrap

    st1 = np.asarray(Image.open(full_run / "stage1" / "contact.png").convert("RGB"))
    prompts = json.loads((full_run / "stage1" / "done.json").read_text())["prompts"]
    title = f"stage 1 (MVIS): {prompts[0]}{NOTE}"
    cell, lw = 160, 6 * 7 + 12
    assert st1.shape[1] == lw + 3 * (cell + 4) + 4                       # depth, final, rendered back
    lines = len(_wrap(title, st1.shape[1] - 12))
    assert lines >= 2 and _title_lines(st1) == lines                     # wrapped, not cut off
    assert st1.shape[0] == 14 * lines + 8 + 18 + 6 * (cell + 4) + 4      # six views
    from roompainter.files import slug

    for k, row in enumerate(metrics(full_run)["instances"]):
        base = full_run / "instances" / f"{k:03d}_{slug(row['name'])}"
        sheet = np.asarray(Image.open(base.with_suffix(".png")).convert("RGB"))
        first = str(np.load(base.with_suffix(".npz"))["prompts"][0])
        seam = f"stage seam {row['stage_seam']:.2f}"
        title = f"stage 2 (MVRS), {row['name']}: {row['views']} views, {seam}, {first}{NOTE}"
        lines = len(_wrap(title, sheet.shape[1] - 12))
        lw_k = len(f"view {row['views'] - 1}") * 7 + 12                  # the row labels' column
        assert sheet.shape[1] == lw_k + 4 * (cell + 4) + 4               # depth, P, final, rendered back
        assert sheet.shape[0] == 14 * lines + 8 + 18 + row["views"] * (cell + 4) + 4   # one row per view


def test_glb_has_normals_and_buffer_targets(full_run):
    import struct

    data = (full_run / "textured.glb").read_bytes()
    (n,) = struct.unpack_from("<I", data, 12)
    tree = json.loads(data[20:20 + n])
    for mesh in tree["meshes"]:
        for prim in mesh["primitives"]:
            assert {"POSITION", "NORMAL", "TEXCOORD_0"} <= set(prim["attributes"])
            for a in list(prim["attributes"].values()) + [prim["indices"]]:
                assert tree["bufferViews"][tree["accessors"][a]["bufferView"]].get("target") in (34962, 34963)
    back = trimesh.load(full_run / "textured.glb", force="scene")
    for g in back.geometry.values():
        nrm = np.asarray(g.vertex_normals)
        assert np.allclose(np.linalg.norm(nrm, axis=1), 1, atol=1e-3)
        # Flat pieces keep their faces' normals (no averaging across box edges).
        assert np.allclose(nrm[g.faces[:, 0]], g.face_normals, atol=1e-3)


def test_progress_lines_without_a_terminal(tmp_path):
    r = subprocess.run([sys.executable, "-m", "roompainter.cli.main", "paint", "--out", str(tmp_path / "p"),
                        *[a for a in SMALL if a != "--quiet"], "--steps", "2"],
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-2000:]
    lines = r.stderr.splitlines()
    assert any(ln.startswith("roompainter: stage 1 done in ") for ln in lines)
    stage2 = [ln for ln in lines if ln.startswith("roompainter: stage 2: ")]
    assert len(stage2) == 8 and "1/8 room_frame repainted in" in stage2[0]
    assert all("elapsed" in ln and "ETA" in ln for ln in stage2) and stage2[-1].endswith("ETA -")


def test_a_run_resumes_only_with_the_weights_that_painted_it(tmp_path):
    """The model's weights are part of a run's fingerprint: the same command with a model folder whose weights
    changed is refused (no stale piece is kept), --force paints again with the new weights; the built-in
    random builds are their name."""
    from safetensors.torch import load_file, save_file

    from roompainter.diffusion.models import build_tiny, save_models, weights_identity

    folder = save_models(build_tiny(), tmp_path / "tiny-pipe")
    assert weights_identity("tiny") == "tiny"
    before = weights_identity(str(folder))
    out = tmp_path / "run"
    paint(out, "--stage1-only", "--model", str(folder))
    first = np.load(out / "stage1" / "painted.npz")["texels"]
    assert json.loads((out / "run.json").read_text())["weights"] == before
    unet = folder / "unet" / "diffusion_pytorch_model.safetensors"
    w = load_file(str(unet))
    name = next(k for k in w if k.endswith("conv_out.weight"))
    w[name] = w[name] * 1.5
    save_file(w, str(unet))
    assert weights_identity(str(folder)) != before
    r = paint(out, "--stage1-only", "--model", str(folder), check=False)
    assert r.returncode != 0 and "Traceback" not in r.stderr
    assert "different settings, scene or model weights" in r.stderr.strip().splitlines()[-1]
    paint(out, "--stage1-only", "--model", str(folder), "--force")
    assert not np.array_equal(np.load(out / "stage1" / "painted.npz")["texels"], first)


def test_the_models_recommended_guidance_is_used_unless_the_user_sets_it(tmp_path):
    """A model folder that recommends its guidance (as the demo model's does) paints with it; --set wins; the
    run's config.json, log and metrics say which was used, and the fingerprint follows it."""
    from roompainter.diffusion.models import build_tiny, save_models

    folder = save_models(build_tiny(), tmp_path / "tiny-pipe")
    meta = json.loads((folder / "roompainter.json").read_text())
    (folder / "roompainter.json").write_text(json.dumps({**meta, "sampler": {"guidance_start": 4.0,
                                                                             "guidance_end": 2.0}}))

    def guidance(out):
        s = json.loads((out / "config.json").read_text())["sampler"]
        return s["guidance_start"], s["guidance_end"], metrics(out)["guidance"]["from"]

    paint(tmp_path / "model", "--stage1-only", "--model", str(folder))
    assert guidance(tmp_path / "model") == (4.0, 2.0, "model")
    assert "the model's profile: sampler.guidance_start=4.0" in (tmp_path / "model" / "log.txt").read_text()
    paint(tmp_path / "user", "--stage1-only", "--model", str(folder), "--set", "sampler.guidance_end=6")
    assert guidance(tmp_path / "user") == (10.0, 6.0, "config")
    a = np.load(tmp_path / "model" / "stage1" / "painted.npz")["texels"]
    b = np.load(tmp_path / "user" / "stage1" / "painted.npz")["texels"]
    assert not np.allclose(a, b)                                  # the guidance reached the sampler
    # Rerunning the same command finds its own run (same fingerprint), not "different settings".
    r = paint(tmp_path / "model", "--stage1-only", "--model", str(folder))
    assert "different settings" not in r.stderr
    assert "stage 1 already done" in (tmp_path / "model" / "log.txt").read_text()
    # A folder recommending what no config has is refused in one line, before anything is written.
    (folder / "roompainter.json").write_text(json.dumps({**meta, "sampler": {"guidance": 4.0}}))
    r = paint(tmp_path / "bad", "--stage1-only", "--model", str(folder), check=False)
    assert r.returncode != 0 and "Traceback" not in r.stderr and not (tmp_path / "bad").exists()
    assert "profile" in r.stderr and "is not usable" in r.stderr and "sampler.guidance" in r.stderr


def test_preview_cameras_show_the_room(sample_gl):
    """Novel views that see the room: preview 0 sees the most instances (at least three in the sample room),
    each sees at least render.preview_min_share of them, and together they see every instance."""
    from roompainter.config import Config
    from roompainter.export import PREVIEW_JUDGE_RES, PREVIEW_SEEN_SHARE, preview_cameras

    scene, rast, _, _ = sample_gl
    cfg = Config()
    cams, seen = preview_cameras(scene, cfg, 128, 10, rast=rast)
    assert len(cams) == 10 and seen == sorted(seen, reverse=True) and seen[0] >= 3
    assert min(seen) >= int(np.ceil(cfg.render.preview_min_share * len(scene)))
    from roompainter.cameras import Camera
    small = [Camera(c.eye, c.target, c.fov_y, PREVIEW_JUDGE_RES, PREVIEW_JUDGE_RES, c.up, c.near, c.far) for c in cams]
    ids = rast.gbuffers(small).instance.numpy().reshape(len(cams), -1)
    union = set()
    for v, n in zip(ids, seen):
        counts = np.bincount(v[v >= 0], minlength=len(scene))
        shown = set(np.nonzero(counts >= PREVIEW_SEEN_SHARE * v.size)[0])
        assert len(shown) == n
        union |= shown
    assert union == set(range(len(scene)))
    # Rendered at the preview size, preview 0 still shows at least three instances.
    big = rast.gbuffers([cams[0]]).instance.numpy()
    assert len(set(np.unique(big)) - {-1}) >= 3
