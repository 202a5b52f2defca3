"""The PBR step: estimators (the registry, Marigold's pipeline on a random-weights build saved and loaded back,
the shipped demo estimator), the maps merged into each atlas, their exports (GLB metallic-roughness, OBJ
Pr/Pm), resuming, edits, the viewer's lit mode and the demo estimator's training command."""
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
from PIL import Image

from test_pipeline import metrics, paint, textures

TOOLS = Path(__file__).parent / "tools"
VIEWS = ["--set", "rigs.global_.views=3", "--set", "rigs.room.views=3", "--set", "rigs.furniture.views=3",
         "--steps", "3", "--seed", "5"]


@pytest.fixture(scope="module")
def marigold_folder(tmp_path_factory):
    """Marigold's pipeline at test size with random weights, saved (safetensors) as a local folder."""
    from roompainter.intrinsics.estimators import build_marigold

    folder = tmp_path_factory.mktemp("marigold") / "marigold-tiny"
    build_marigold("tiny").save_pretrained(folder, safe_serialization=True)
    return folder


@pytest.fixture(scope="module")
def pbr_run(tmp_path_factory, marigold_folder):
    out = tmp_path_factory.mktemp("runs") / "pbr"
    paint(out, *VIEWS, "--pbr", str(marigold_folder))
    return out


def _glb(path: Path) -> dict:
    from roompainter.scene.gltf import read_gltf
    return read_gltf(path).tree


def test_the_marigold_path_paints_pbr_maps_end_to_end(pbr_run, marigold_folder, tmp_path):
    """Loaded from its folder through MarigoldIntrinsicsPipeline.from_pretrained: maps for every instance, merged
    into the atlases, in textures/albedo|roughness|metallic, in the GLB and the MTL; the colour untouched."""
    m = metrics(pbr_run)
    assert m["pbr"]["estimator"] == str(marigold_folder) and m["time_s"]["pbr"] > 0
    tex = textures(pbr_run)
    assert set(m["pbr"]["instances"]) == {r["name"] for r in m["instances"]}
    for name, img in tex.items():
        for sub, ch in (("albedo", 3), ("roughness", None), ("metallic", None)):
            mp = np.asarray(Image.open(pbr_run / "textures" / sub / name))
            assert mp.shape[:2] == img.shape[:2] and (mp.ndim == 3) == (ch == 3), (sub, name, mp.shape)
    for v in m["pbr"]["instances"].values():
        assert 0.0 <= v["roughness"] <= 1.0 and 0.0 <= v["metallic"] <= 1.0
    # The GLB: pbrMetallicRoughness with the albedo as base colour and the packed map, factors 1.
    tree = _glb(pbr_run / "textured.glb")
    assert len(tree["materials"]) == len(tex)
    for mat in tree["materials"]:
        pbr = mat["pbrMetallicRoughness"]
        assert "metallicRoughnessTexture" in pbr and pbr["metallicFactor"] == 1.0
        assert pbr.get("roughnessFactor", 1.0) == 1.0
    mtl = (pbr_run / "textured.mtl").read_text()
    assert mtl.count("map_Pr textures/roughness/") == len(tex) and mtl.count("map_Pm textures/metallic/") == len(tex)
    assert mtl.count("\nPr ") == len(tex) and mtl.count("map_Kd textures/0") == len(tex)
    # --pbr none: the same painting, bit for bit, and the GLB as it always was (no maps).
    none = tmp_path / "none"
    paint(none, *VIEWS, "--pbr", "none")
    assert textures(none).keys() == tex.keys() and all(np.array_equal(textures(none)[k], tex[k]) for k in tex)
    assert (none / "textured.obj").read_bytes() == (pbr_run / "textured.obj").read_bytes()
    assert not (none / "textures" / "albedo").exists() and "pbr" not in metrics(none)
    assert all("metallicRoughnessTexture" not in mt["pbrMetallicRoughness"]
               for mt in _glb(none / "textured.glb")["materials"])
    # A rerun resumes: every instance's maps are read back, nothing estimated again.
    log_before = (pbr_run / "log.txt").read_text()
    paint(pbr_run, *VIEWS, "--pbr", str(marigold_folder))
    assert "PBR estimator" not in (pbr_run / "log.txt").read_text()[len(log_before):]
    assert m["pbr"]["weights"].startswith(f"{marigold_folder}@") and len(m["pbr"]["weights"].split("@")[1]) == 16
    # Maps that other weights made under the same name are estimated again, not resumed.
    saved = {}
    for f in sorted((pbr_run / "pbr").glob("*.npz")):
        with np.load(f) as z:
            saved[f] = {k: z[k] for k in z.files}
        np.savez(f, **{**saved[f], "estimator": np.array("other@0123456789abcdef")})
    log_before = (pbr_run / "log.txt").read_text()
    paint(pbr_run, *VIEWS, "--pbr", str(marigold_folder))
    log = (pbr_run / "log.txt").read_text()[len(log_before):]
    assert "PBR estimator" in log and log.count("made by other estimator weights") == len(saved)
    assert all(np.array_equal(np.load(f)["maps"], z["maps"]) for f, z in saved.items())


def test_the_estimator_is_told_whether_the_views_are_lit(tmp_path, monkeypatch):
    """pbr.shaded_input reaches the estimator the run loads (the demo estimator's lit plane), and the maps'
    identity says which way they were made."""
    from roompainter.config import Config
    from roompainter.intrinsics import estimators
    from roompainter.pipeline import RunOptions, paint as paint_here

    asked, given = [], []

    class Fake:                                         # maps of zeros: the wiring is under test, not the network
        takes_geometry = True

        def __call__(self, images, geometry=None):
            given.append((images.shape, geometry))
            return torch.zeros(*images.shape[:-1], 5)

    def fake(name, *args, shaded=True, **kw):
        asked.append((name, shaded))
        return Fake()

    monkeypatch.setattr(estimators, "load_estimator", fake)
    cfg = Config()
    cfg.override(["model.name=tiny", "render.res=64", "sampler.steps=2", "seed=5", "atlas.max_size=256",
                  "atlas.texels_per_metre=64", "render.preview_res=128", "rigs.global_.views=3", "rigs.room.views=3",
                  "rigs.furniture.views=3", "pbr.estimator=demo", "pbr.shaded_input=false"])
    m = paint_here(cfg, RunOptions(out=str(tmp_path / "run"), quiet=True, device="cpu"))
    assert asked == [("demo", False)] and m["pbr"]["weights"].endswith("+unlit")
    assert m["pbr"]["weights"] == estimators.Resolved("demo", unlit=True).weights()
    # Each instance's views came with their geometry planes: the floor's face up, from floor level.
    assert given and all(g is not None and g.shape == (*shape[:-1], 5) for shape, g in given)
    geo = torch.cat([g.reshape(-1, 5) for _, g in given])
    fg = geo.abs().sum(1) > 0
    assert float(geo[fg].min()) >= 0 and float(geo[fg].max()) <= 1
    up = fg & (geo[:, 3] > 0.99)                         # world normal straight up: the floor and tops
    assert up.sum() > 100 and float(geo[up, 4].min()) < 0.05


def test_geometry_planes_turn_normals_to_the_camera():
    """A floor seen from above at 45 degrees: the normal faces up in the world, and in the camera's axes it
    points up and towards the camera equally, whichever side the mesh's normal was given on; the height plane
    runs from floor to ceiling, and the background is 0."""
    import math

    from roompainter.cameras import Camera
    from roompainter.intrinsics.net import geometry_planes

    cam = Camera(eye=np.array([0.0, 2.0, 2.0]), target=np.array([0.0, 0.0, 0.0]), fov_y=1.0)
    pos = torch.tensor([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 1.5, 0.0]]).view(1, 1, 3, 3)
    nrm = torch.tensor([[0.0, 1.0, 0.0], [0.0, -2.0, 0.0], [0.0, 1.0, 0.0]]).view(1, 1, 3, 3)
    mask = torch.tensor([[[True, True, False]]])
    g = geometry_planes(pos, nrm, mask, [cam], np.array([[-1.0, 0.0, -1.0], [1.0, 3.0, 1.0]]))
    h = (math.sqrt(0.5) + 1) / 2
    want = torch.tensor([0.5, h, h, 1.0, 0.0])
    assert torch.allclose(g[0, 0, 0], want, atol=1e-5) and torch.allclose(g[0, 0, 1], want, atol=1e-5)
    assert torch.equal(g[0, 0, 2], torch.zeros(5))


@pytest.mark.skipif(shutil.which("node") is None, reason="the Khronos validator needs node (apt install nodejs)")
def test_pbr_glbs_pass_the_khronos_validator(pbr_run, marigold_folder, tmp_path):
    """Both GLB writers with PBR maps: the per-instance export and the user's own glTF given back (painted
    without stage 2, so its maps come from the stage-1 views)."""
    from test_scene_back import paint_nested

    _, nested = paint_nested(tmp_path, 2, "--pbr", str(marigold_folder))
    m = metrics(nested)
    assert set(m["pbr"]["instances"]) == {"room_frame", "table", "vase", "mirror"}
    mats = [mt for mt in _glb(nested / "textured.glb")["materials"] if "roompainter_instance" in mt.get("extras", {})]
    assert mats and all("metallicRoughnessTexture" in mt["pbrMetallicRoughness"] for mt in mats)
    for glb in (pbr_run / "textured.glb", nested / "textured.glb"):
        r = subprocess.run(["node", str(TOOLS / "validate_gltf.js"), str(glb)], capture_output=True, text=True,
                           timeout=120)
        report = json.loads(r.stdout.strip().splitlines()[-1])
        assert report["errors"] == 0, report


def test_an_edit_recomputes_the_maps_of_what_it_repaints(pbr_run, marigold_folder, tmp_path):
    from test_edit import edit

    out = tmp_path / "edit"
    edit(pbr_run, "--instance", "double_bed", "--seed", "9", "--out", str(out))
    m = metrics(out)
    assert set(m["pbr"]["instances"]) == set(metrics(pbr_run)["pbr"]["instances"])
    for p in sorted((pbr_run / "textures" / "roughness").glob("*.png")):
        same = (out / "textures" / "roughness" / p.name).read_bytes() == p.read_bytes()
        assert same == ("double_bed" not in p.name), p.name
    assert "PBR estimator" in (out / "log.txt").read_text()


def test_part_consensus_gives_each_part_one_material():
    """pbr.consensus "part": a piece's roughness becomes its mean and its metallic its median over its valid
    texels, the room frame's floor, walls and ceiling (by texel normal) each their own; albedo and texels off the
    charts are left as they were."""
    from types import SimpleNamespace

    from roompainter.intrinsics.consensus import part_consensus
    from roompainter.render.texturing import TextureSet

    gen = torch.Generator().manual_seed(0)
    s = 8
    normal = torch.zeros(s, s, 3)
    normal[:3, :, 1], normal[3:6, :, 0], normal[6:, :, 1] = 1.0, 1.0, -1.0       # floor, wall and ceiling rows
    valid = torch.ones(s, s, dtype=torch.bool)
    valid[:, -1] = False
    tmaps = [SimpleNamespace(valid=valid, normal=normal), SimpleNamespace(valid=valid, normal=normal)]
    scene = SimpleNamespace(instances=[SimpleNamespace(is_room_frame=True), SimpleNamespace(is_room_frame=False)])
    data = torch.rand(2 * s * s, 5, generator=gen)
    data[s * s:, 4] = (torch.rand(s * s, generator=gen) < 0.7).float()       # the piece: mostly read as metal
    maps = part_consensus(TextureSet([s, s], data.clone()), tmaps, scene, [0, 1])
    out = maps.data.view(2, s, s, 5)
    before = data.view(2, s, s, 5)
    assert torch.equal(out[..., :3], before[..., :3])
    assert torch.equal(out[:, ~valid], before[:, ~valid])
    for k, rows in ((0, slice(0, 3)), (0, slice(3, 6)), (0, slice(6, 8)), (1, slice(0, 8))):
        sel = valid.clone()
        sel[:rows.start] = False
        sel[rows.stop:] = False
        n = int(sel.sum())
        assert torch.allclose(out[k][sel][:, 3], before[k][sel][:, 3].mean().expand(n), atol=1e-6), (k, rows)
        assert len(out[k][sel][:, 3].unique()) == 1
        assert torch.equal(out[k][sel][:, 4], before[k][sel][:, 4].median().expand(n)), (k, rows)
    assert float(out[1][valid][0, 4]) == 1.0                                     # the majority: metal
    assert len(out[0][valid][:, 3].unique()) == 3                                # three parts in the frame


def test_part_consensus_on_a_finished_run_makes_only_its_pbr_maps_again(pbr_run, marigold_folder, tmp_path):
    """Rerun with pbr.consensus=part, a finished run is not refused, keeps its stage-2 pieces and colour textures,
    and makes its PBR pieces again (the saved maps are the exported ones): one roughness and one metallic value
    per piece over its charts, the mean and the median of the per-texel maps it made before; the albedo as it
    was."""
    from roompainter.evaluate import load_run
    from roompainter.render import make_rasterizer

    out = tmp_path / "part"
    shutil.copytree(pbr_run, out)
    stage2 = {p.name: p.read_bytes() for p in (out / "instances").glob("*.npz")}
    pbr_pieces = {p.name: p.read_bytes() for p in (out / "pbr").glob("*.npz")}
    paint(out, *VIEWS, "--pbr", str(marigold_folder), "--set", "pbr.consensus=part")
    assert stage2 and {p.name: p.read_bytes() for p in (out / "instances").glob("*.npz")} == stage2
    assert all((out / "pbr" / n).read_bytes() != b for n, b in pbr_pieces.items())
    assert all(np.array_equal(a, b) for a, b in zip(textures(out).values(), textures(pbr_run).values()))
    runs = [load_run(pbr_run), load_run(out)]
    rast = make_rasterizer(runs[0].scene, runs[0].cfg.render.backend, "cpu")
    try:
        tmaps = rast.texel_maps()
    finally:
        rast.release()
    pieces = 0
    for k, inst in enumerate(runs[0].scene.instances):
        s = runs[0].pbr.sizes[k]
        if inst.is_room_frame or not s:
            continue
        before, after = (r.pbr.data[r.pbr.offsets[k]:r.pbr.offsets[k + 1]].view(s, s, 5)[tmaps[k].valid.cpu()]
                         for r in runs)
        assert torch.equal(after[:, :3], before[:, :3]), inst.name
        # the pieces are saved in 8 bits: the mean made from the floats is within one level of the saved texels'
        assert float((after[:, 3] - before[:, 3].mean()).abs().max()) <= 1 / 255 + 1e-6, inst.name
        assert torch.equal(after[:, 4], before[:, 4].median().expand(len(before))), inst.name
        assert len(after[:, 3].unique()) == 1, inst.name
        pieces += int(len(before[:, 3].unique()) > 1)
    assert pieces >= 2                               # per texel they varied: the test sees the change
    assert (metrics(out)["pbr"]["consensus"], metrics(pbr_run)["pbr"]["consensus"]) == ("part", "none")


def test_another_estimator_on_a_finished_run_makes_only_its_pbr_maps_again(pbr_run, tmp_path):
    """--pbr is not part of the fingerprint (the PBR pieces carry the estimator's weights): a finished run
    rerun with another estimator is not refused, keeps its stage-2 pieces and colour textures, and makes its
    PBR pieces again with the new one."""
    out = tmp_path / "demo-pbr"
    shutil.copytree(pbr_run, out)
    stage2 = {p.name: p.read_bytes() for p in (out / "instances").glob("*.npz")}
    pbr_pieces = {p.name: p.read_bytes() for p in (out / "pbr").glob("*.npz")}
    paint(out, *VIEWS, "--pbr", "demo")
    assert stage2 and {p.name: p.read_bytes() for p in (out / "instances").glob("*.npz")} == stage2
    assert pbr_pieces and all((out / "pbr" / n).read_bytes() != b for n, b in pbr_pieces.items())
    assert all(np.array_equal(a, b) for a, b in zip(textures(out).values(), textures(pbr_run).values()))
    assert metrics(out)["pbr"]["estimator"] == "demo" and metrics(out)["fingerprint"] == metrics(pbr_run)["fingerprint"]


def test_estimator_names_and_missing_weights_are_one_line_errors(tmp_path, monkeypatch):
    from roompainter.errors import ModelError
    from roompainter.intrinsics.estimators import resolve_estimator

    monkeypatch.setenv("HF_HUB_CACHE", str(tmp_path / "empty-cache"))
    monkeypatch.setattr("huggingface_hub.constants.HF_HUB_CACHE", str(tmp_path / "empty-cache"))
    assert resolve_estimator("auto", "demo").name == "demo"
    r = resolve_estimator("auto", "tiny")
    assert r.name == "none" and "hf download prs-eth/marigold-iid-appearance-v1-1" in r.why
    with pytest.raises(ModelError, match="hf download prs-eth/marigold-iid-appearance-v1-1"):
        resolve_estimator("marigold", "demo")
    with pytest.raises(ModelError, match="unknown PBR estimator"):
        resolve_estimator("nonsense", "demo")
    r = subprocess.run([sys.executable, "-m", "roompainter.cli.main", "paint", "--model", "tiny", "--pbr", "nope",
                        "--out", str(tmp_path / "x"), "--dry-run"], capture_output=True, text=True, timeout=120)
    assert r.returncode != 0 and len(r.stderr.strip().splitlines()) == 1 and "unknown PBR estimator" in r.stderr
    r = subprocess.run([sys.executable, "-m", "roompainter.cli.main", "paint", "--model", "demo", "--dry-run",
                        "--json", "--out", str(tmp_path / "x")], capture_output=True, text=True, timeout=120,
                       env={**__import__("os").environ, "HF_HUB_CACHE": str(tmp_path / "empty-cache")})
    d = json.loads(r.stdout)
    assert d["pbr"]["estimator"] == "demo" and "pbr.estimator" not in d["differs_from_paper"]
    # The demo model paints unlit albedo: its profile tells the estimator so, and the maps' identity says it.
    assert d["pbr"]["shaded_input"] is False and d["config"]["pbr"]["shaded_input"] is False
    from roompainter.intrinsics.estimators import DEMO_FOLDER, LEVEL_FILE, Resolved
    shaded, unlit = Resolved("demo").weights(), Resolved("demo", unlit=True).weights()
    assert unlit.startswith("demo@") and unlit.endswith("+unlit") and unlit != shaded + "+unlit"
    # Unlit, the level model (shaded views only) is left out of the identity: the same as a folder without it.
    bare = tmp_path / "bare"
    shutil.copytree(DEMO_FOLDER, bare)
    (bare / LEVEL_FILE).unlink()
    digest = unlit.removeprefix("demo@").removesuffix("+unlit")
    assert Resolved(str(bare)).weights() == f"{bare}@{digest}"
    assert Resolved(str(bare), unlit=True).weights() == f"{bare}@{digest}+unlit"


def test_the_shipped_demo_estimator_reads_materials_off_procedural_views():
    """On a room its training never saw, shaded and unlit, each told which (its lit plane): roughness and metallic
    right; an unlit view's colours kept, most of a shaded view's lighting taken out, less of it when the
    estimator is told the view is unlit. The level model sets the shaded views' level: without it the error is
    higher, and the estimate follows a brightened or darkened view's level far more (RESULTS "pbr_views")."""
    from roompainter.config import AtlasConfig
    from roompainter.intrinsics.estimators import load_estimator
    from roompainter.training.pbr import room_views

    d = room_views(987_654, 256, 1, AtlasConfig(cache=False, texels_per_metre=128))
    est = load_estimator("demo")
    assert est.level is not None
    mask = torch.from_numpy(d["mask"])
    alb = torch.from_numpy(d["albedo"]).float() / 255
    geo = torch.from_numpy(d["geometry"]).float() / 255
    shaded = torch.from_numpy(d["shaded"]).float() / 255
    for key in ("shaded", "albedo"):
        est.shaded = key == "shaded"
        out = est(torch.from_numpy(d[key]).float() / 255, geo)
        rough = (out[..., 3] - torch.from_numpy(d["roughness"]).float() / 255).abs()[mask].mean()
        metal = ((out[..., 4] > 0.5) == torch.from_numpy(d["metallic"] > 127))[mask].float().mean()
        assert rough < 0.12 and metal > 0.95, (key, float(rough), float(metal))
        err = (out[..., :3] - alb).abs()[mask].mean()
        if key == "shaded":
            assert err < 0.6 * (shaded - alb).abs()[mask].mean()
            est.shaded = False
            told_unlit = est(shaded, geo)
            assert (told_unlit[..., :3] - alb).abs()[mask].mean() > err + 0.01
        else:
            assert err < 0.04
    est.shaded = True

    def level(x):
        return float(torch.log(est(x, geo)[..., :3][mask].mean()))

    def response():          # d log(estimate's level) / d log(the view's gain), the view scaled by 0.7 and 1.4
        return (level((shaded * 1.4).clamp(0, 1)) - level(shaded * 0.7)) / float(np.log(2))

    with_level, lev = response(), est.level
    est.level = None
    without = response()
    err_without = (est(shaded, geo)[..., :3] - alb).abs()[mask].mean()
    est.level = lev
    assert (est(shaded, geo)[..., :3] - alb).abs()[mask].mean() < 0.85 * err_without
    assert with_level < 0.6 * without and without > 0.5, (with_level, without)
    est.shaded = False                                   # unlit views: the level model is not used
    unlit = est(alb, geo)
    est.level = None
    assert torch.equal(est(alb, geo), unlit)


def test_the_level_model_sets_the_level_and_keeps_the_detail():
    """A level model that expects one brightness everywhere brings a view's estimate to it in linear light, keeps
    its pattern (the gain is smooth) and leaves the background alone."""
    from roompainter.intrinsics import level as lv

    net = lv.LevelNet(8)
    with torch.no_grad():
        for p in net.parameters():
            p.zero_()
        net.f[-1].bias.fill_(float(np.log(0.3)))                  # expected: mean linear channel 0.3
    model = lv.LevelModel(net, 1 / 16)
    x = torch.full((1, 64, 64, 3), 0.2)
    x[..., 0] = 0.4
    x[:, :, ::8] *= 0.7                                          # a pattern of stripes, 1 px every 8
    mask = torch.zeros(1, 64, 64, dtype=torch.bool)
    mask[:, 8:56, 8:56] = True
    y = model.correct(x, mask)
    lin = lv.srgb_to_linear(y[mask]).mean(-1)
    assert abs(float(lin.mean()) - 0.3) < 0.02
    assert torch.equal(y[~mask], x[~mask])
    stripe, rest = y[0, 20:44, 16], y[0, 20:44, 20]              # column 16 is a stripe, 20 is not
    assert bool((lv.srgb_to_linear(stripe)[:, 0] < 0.8 * lv.srgb_to_linear(rest)[:, 0]).all())
    chroma_in = lv.features(x, mask)[0][mask]
    assert torch.allclose(lv.features(y, mask)[0][mask], chroma_in, atol=0.05)       # the colour's hue kept


def test_the_level_model_trusts_the_colours_by_their_spread():
    """With a spread net, a pixel whose colour says little about the level (a wide spread) hardly moves the gain,
    and a view of such pixels alone keeps the network's own level (the shrinkage); a narrow spread sets the
    level as the model without one does. Where one colour is narrow and one wide, the narrow one sets the gain."""
    from roompainter.intrinsics import level as lv

    def constant(value):
        net = lv.LevelNet(8)
        with torch.no_grad():
            for p in net.parameters():
                p.zero_()
            net.f[-1].bias.fill_(float(value))
        return net

    mean = constant(np.log(0.3))                                 # expected: mean linear channel 0.3
    x = torch.full((1, 64, 64, 3), 0.2)
    x[..., 0] = 0.4
    mask = torch.zeros(1, 64, 64, dtype=torch.bool)
    mask[:, 8:56, 8:56] = True

    def level(model, y=None):
        y = model.correct(x, mask) if y is None else y
        return float(lv.srgb_to_linear(y[mask]).mean(-1).mean())

    own = level(None, x)
    assert abs(level(lv.LevelModel(mean, 1 / 16, constant(np.log(0.01)), tau=0.4)) - 0.3) < 0.02
    assert abs(level(lv.LevelModel(mean, 1 / 16, constant(np.log(5.0)), tau=0.4)) / own - 1) < 0.02
    untrusting = lv.LevelModel(mean, 1 / 16, constant(np.log(5.0)), tau=None)        # weighted, not shrunk
    assert abs(level(untrusting) - 0.3) < 0.02
    assert torch.equal(lv.LevelModel(mean, 1 / 16, constant(np.log(0.01)), 0.4).correct(x, mask)[~mask], x[~mask])

    class Split(torch.nn.Module):                    # expectation and spread that differ between two colours
        def __init__(self, left, right):
            super().__init__()
            self.left, self.right = float(left), float(right)

        def forward(self, chroma, hist):
            return torch.where(chroma[..., 0] > 0.3, torch.tensor(self.left), torch.tensor(self.right))

    two = x.clone()
    two[:, :, 32:, 0] = 0.2                                      # the right half grey, the left half red
    red = lv.features(two, mask)[0][0, 30, 20, 0]
    assert red > 0.3 and lv.features(two, mask)[0][0, 30, 40, 0].abs() < 0.05
    # red expects 0.3 with a narrow spread; grey expects 0.05 with a wide one: the gain follows red
    model = lv.LevelModel(Split(np.log(0.3), np.log(0.05)), 1 / 4, Split(np.log(0.01), np.log(5.0)), tau=None)
    y = model.correct(two, mask)
    left = lv.srgb_to_linear(y[0, 20:44, 12:28]).mean(-1).mean()
    assert abs(float(left) - 0.3) < 0.05


def test_choosing_the_smoothing_scores_each_candidate_as_correct_does():
    """`choose` smooths once per sigma and tries each tau on that: every candidate's error is the one the level
    model of that sigma and tau gives through `correct`, bit for bit, and the least of them is chosen."""
    from roompainter.intrinsics import level as lv

    torch.manual_seed(0)
    net, spread = lv.LevelNet(8), lv.LevelNet(8)
    x = torch.rand(3, 32, 32, 3)
    truth = torch.rand(3, 32, 32, 3)
    mask = torch.rand(3, 32, 32) > 0.3
    for sp in (spread, None):
        sigma, tau, errs = lv.choose(net, x, truth, mask, sp)
        for s in lv.SIGMAS:
            for t in (lv.TAUS if sp is not None else (None,)):
                key = f"{s:.6f}" if sp is None else f"{s:.6f}/{'none' if t is None else f'{t:.2f}'}"
                y = lv.LevelModel(net, s, sp, t).correct(x, mask)
                assert errs[key] == float((y - truth).abs()[mask].mean()), key
        assert len(errs) == len(lv.SIGMAS) * (len(lv.TAUS) if sp is not None else 1)
        best = f"{sigma:.6f}" if sp is None else f"{sigma:.6f}/{'none' if tau is None else f'{tau:.2f}'}"
        assert errs[best] == min(errs.values())


def test_the_pbr_training_data_takes_kitchens_after_the_bedrooms(tmp_path):
    """--kitchens adds random kitchens' views after the bedrooms' (their own seeds): the metal a bedroom has in
    its lamps alone is a kitchen's refrigerator, sink and oven too."""
    from roompainter.training.pbr import build_data, training_room

    data = build_data(tmp_path, 0, 1, 64, 1, kitchens=1)
    bedroom, kitchen = (np.load(tmp_path / "data" / f"room_{r:03d}.npz") for r in (0, 1))
    assert len(data["mask"]) == len(bedroom["mask"]) + len(kitchen["mask"])
    assert training_room(0, 0, "kitchen") != training_room(0, 0)

    def metal_share(d):
        return float((d["metallic"][d["mask"]] > 127).mean())

    assert metal_share(kitchen) > 2 * metal_share(bedroom) and metal_share(kitchen) > 0.05


def test_the_pbr_training_views_need_one_ring_of_padding(monkeypatch):
    """The training views read the true atlases only through bilinear lookups at points on the charts: padded one
    ring deep (PAD_REACH), they are what the whole padding gives, bit for bit; the texels beyond are left."""
    from roompainter.config import AtlasConfig
    from roompainter.render.texturing import TextureSet
    from roompainter.texture.padding import pad_textures
    from roompainter.training import pbr as tp

    atlas = AtlasConfig(cache=False, texels_per_metre=64)
    ring = tp.room_views(tp.training_room(0, 0), 64, 1, atlas)
    monkeypatch.setattr(tp, "PAD_REACH", None)
    whole = tp.room_views(tp.training_room(0, 0), 64, 1, atlas)
    assert tp.PAD_REACH is None and ring.keys() == whole.keys()
    for k in ring:
        assert np.array_equal(ring[k], whole[k]), k
    valid = torch.zeros(16, 16, dtype=torch.bool)
    valid[4:8, 4:8] = True
    tex = TextureSet([16], torch.rand(256, 2))
    one, full = (pad_textures(tex, valid.view(-1), valid.view(-1), 0, reach=r).view(0) for r in (1, None))
    near = torch.zeros(16, 16, dtype=torch.bool)
    near[3:9, 3:9] = True
    assert torch.equal(one[near], full[near]) and torch.equal(one[~near], tex.view(0)[~near])
    assert not torch.equal(full[~near], tex.view(0)[~near])


def test_the_pbr_training_command_resumes_and_exports_a_loadable_estimator(tmp_path):
    from roompainter.intrinsics.estimators import load_estimator, resolve_estimator

    out = tmp_path / "train"
    args = [sys.executable, "-m", "roompainter.training", "pbr", "--out", str(out), "--rooms", "1", "--kitchens", "0",
            "--res", "64", "--views-per-rig", "1", "--steps", "3", "--batch", "2", "--crop", "32",
            "--ckpt-every", "2", "--level-steps", "4"]
    r = subprocess.run(args, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    rec = json.loads((out / "model" / "training.json").read_text())
    assert rec["steps_done"] == 3 and len((out / "loss.csv").read_text().splitlines()) == 3
    first = (out / "model" / "model.safetensors").read_bytes()
    level = (out / "model" / "level.safetensors").read_bytes()
    assert json.loads((out / "model" / "roompainter.json").read_text())["level"]["steps"] == 4
    r = subprocess.run(args, capture_output=True, text=True, timeout=600)        # finished: nothing more to do
    assert r.returncode == 0 and len((out / "loss.csv").read_text().splitlines()) == 3
    assert (out / "model" / "model.safetensors").read_bytes() == first
    assert "level model: the network" not in r.stderr and (out / "model" / "level.safetensors").read_bytes() == level
    # --level-only adds the level model to weights made before it, from the training folder's data.
    bare = tmp_path / "bare"
    shutil.copytree(out / "model", bare)
    (bare / "level.safetensors").unlink()
    meta = json.loads((bare / "roompainter.json").read_text())
    meta.pop("level")
    (bare / "roompainter.json").write_text(json.dumps(meta))
    assert load_estimator(str(bare)).level is None
    (out / "level.pt").unlink()
    r = subprocess.run(args + ["--level-only", "--model-dir", str(bare)], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    assert (bare / "level.safetensors").read_bytes() == level and (bare / "model.safetensors").read_bytes() == first
    assert "--level-only" in json.loads((bare / "roompainter.json").read_text())["level"]["command"]
    r = subprocess.run(args + ["--level-only", "--model-dir", str(tmp_path / "none")], capture_output=True,
                       text=True, timeout=600)
    assert r.returncode != 0 and "no estimator in" in r.stderr and "Traceback" not in r.stderr
    other = args[:-2] + ["--crop", "40"]
    r = subprocess.run(other, capture_output=True, text=True, timeout=600)
    assert r.returncode != 0 and "--crop 32, not 40" in r.stderr and "Traceback" not in r.stderr
    painting = tmp_path / "painting"            # a folder of the removed --degrade painting
    painting.mkdir()
    (painting / "settings.json").write_text(json.dumps({"degrade": "painting"}))
    r = subprocess.run([*args[:5], str(painting), *args[6:]], capture_output=True, text=True, timeout=600)
    assert r.returncode != 0 and "--degrade painting, not mild" in r.stderr and "Traceback" not in r.stderr
    est = load_estimator(resolve_estimator(str(out / "model"), "tiny").name)
    y = est(torch.rand(2, 64, 64, 3), torch.rand(2, 64, 64, 5))
    assert y.shape == (2, 64, 64, 5) and float(y.min()) >= 0 and float(y.max()) <= 1
    assert est.net.lit_input and est.takes_geometry and est.level is not None and est.level.spread is not None
    assert "tau" in json.loads((out / "model" / "roompainter.json").read_text())["level"]
    # A level model saved before its spread net (no "spread" in roompainter.json) loads as one without it.
    from safetensors.torch import load_file, save_file

    prior = tmp_path / "prior"
    shutil.copytree(out / "model", prior)
    meta = json.loads((prior / "roompainter.json").read_text())
    del meta["level"]["spread"], meta["level"]["tau"]
    (prior / "roompainter.json").write_text(json.dumps(meta))
    from roompainter.intrinsics.level import SPREAD_PREFIX

    save_file({k: v for k, v in load_file(str(prior / "level.safetensors")).items()
               if not k.startswith(SPREAD_PREFIX)}, str(prior / "level.safetensors"))
    lev = load_estimator(str(prior)).level
    assert lev is not None and lev.spread is None and lev.tau is None
    with pytest.raises(ValueError, match="geometry planes"):
        est(torch.rand(1, 64, 64, 3))
    # Weights saved before the lit plane (no "lit_input" in roompainter.json) load as a three-plane network.
    from roompainter.intrinsics.net import IntrinsicsNet

    old = tmp_path / "old"
    old.mkdir()
    net = IntrinsicsNet(lit_input=False, geometry_input=False)
    save_file(net.state_dict(), str(old / "model.safetensors"))
    meta = json.loads((out / "model" / "roompainter.json").read_text())
    meta.pop("lit_input")
    meta.pop("geometry_input")
    meta.pop("level")
    (old / "roompainter.json").write_text(json.dumps(meta))
    est = load_estimator(str(old))
    assert not est.net.lit_input and not est.takes_geometry
    assert est(torch.rand(1, 40, 48, 3)).shape == (1, 40, 48, 5)
    # A network trained with the removed view-context branch is refused in one line.
    from roompainter.errors import ModelError

    (old / "roompainter.json").write_text(json.dumps({**meta, "view_context": True}))
    with pytest.raises(ModelError, match="view-context branch"):
        load_estimator(str(old))


def test_eval_shows_the_materials(pbr_run):
    r = subprocess.run([sys.executable, "-m", "roompainter.cli.main", "eval", str(pbr_run), "--json"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    row = json.loads(r.stdout)["runs"][0]
    saved = metrics(pbr_run)["pbr"]["instances"]
    assert row["materials"] == saved and row["roughness"] == pytest.approx(
        sum(v["roughness"] for v in saved.values()) / len(saved))
    r = subprocess.run([sys.executable, "-m", "roompainter.cli.main", "eval", str(pbr_run)], capture_output=True,
                       text=True, timeout=600)
    assert "| double_bed |" in r.stdout and "roughness" in r.stdout


def test_the_viewer_lights_the_pbr_materials(pbr_run, browser):
    """Lit: the GLB's standard materials with their roughness and metalness maps under the room light; unlit:
    the painting as the previews show it (not the albedo the GLB's base colour holds)."""
    from test_serve import Served, open_page

    cams = json.loads((pbr_run / "previews" / "cameras.json").read_text())
    size = cams[0]["width"]
    s = Served([pbr_run])
    try:
        page, msgs = open_page(browser, f"http://127.0.0.1:{s.port}/run/0/?view=0&ui=0&lit=1", size)
        state = page.evaluate("window.roompainter")
        assert state["lit"] and state["pbrMaterials"] == state["meshes"] > 0, state
        lit = np.asarray(Image.open(__import__("io").BytesIO(page.screenshot())).convert("RGB")).astype(np.float32)
        assert lit.mean() > 10 and state["errors"] == [] and msgs == [], (state, msgs)
        page.evaluate("document.querySelector('input[value=unlit]').click()")     # the panel is hidden (ui=0)
        page.wait_for_timeout(500)
        assert not page.evaluate("window.roompainter.lit")
        shot = np.asarray(Image.open(__import__("io").BytesIO(page.screenshot())).convert("RGB")).astype(np.float32)
        ref = np.asarray(Image.open(pbr_run / "previews" / "preview00.png").convert("RGB")).astype(np.float32)
        assert np.abs(shot - ref).mean() / 255 < 0.03
        assert np.abs(lit - ref).mean() / 255 > 0.03          # lit is not the painting shown flat
        page.close()
    finally:
        s.close()
