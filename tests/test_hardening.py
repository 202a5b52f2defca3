"""Bad input and faults, as a careless or hostile user makes them: every case ends with a non-zero exit and
exactly one line on stderr that names the file or option, never a traceback and never a hang. Inputs are made
in tmp_path by the test. Then the security cases: OBJ/MTL injection, --force, and the recovery of damaged run
folders."""
import json
import os
import shutil
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import FIXTURES, readline

SMALL = ["--model", "tiny", "--res", "64", "--steps", "2", "--quiet", "--set", "atlas.max_size=128",
         "--set", "atlas.texels_per_metre=32", "--set", "render.preview_res=64", "--set", "render.previews=2"]


def _cli(*args, timeout=120, cwd=None):
    mods = {"gl": "roompainter.cli.gl", "train": "roompainter.training"}
    mod = mods.get(args[0], "roompainter.cli.main") if args else "roompainter.cli.main"
    argv = list(args[1:]) if args and args[0] in mods else list(args)
    return subprocess.run([sys.executable, "-m", mod, *argv], capture_output=True, text=True, timeout=timeout,
                          cwd=cwd)


# -- inputs, made in tmp_path -------------------------------------------------------------------------------
def _write(p: Path, text: str | bytes) -> str:
    p.parent.mkdir(parents=True, exist_ok=True)
    (p.write_bytes if isinstance(text, bytes) else p.write_text)(text)
    return str(p)


def _obj(p: Path, verts, faces) -> str:
    lines = [f"v {a} {b} {c}" for a, b, c in verts] + [f"f {a} {b} {c}" for a, b, c in faces]
    return _write(p, "\n".join(lines) + "\n")


CUBE_V = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
CUBE_F = [(1, 2, 4), (1, 4, 3), (5, 7, 8), (5, 8, 6), (1, 5, 6), (1, 6, 2), (3, 4, 8), (3, 8, 7), (1, 3, 7),
          (1, 7, 5), (2, 6, 8), (2, 8, 4)]


def _cube(t, scale=1.0, name="big.obj"):
    return _obj(t / name, [(a * scale, b * scale, c * scale) for a, b, c in CUBE_V], CUBE_F)


def _gltf(t: Path, uri: str) -> str:
    """A tetrahedron in glTF whose buffer lives at `uri`."""
    p = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
    tris = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
    data = struct.pack("<36f", *[c for t in tris for i in t for c in p[i]])
    tree = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "name": "tet"}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 12, "type": "VEC3",
                           "min": [0, 0, 0], "max": [1, 1, 1]}],
            "bufferViews": [{"buffer": 0, "byteLength": 144}], "buffers": [{"byteLength": 144, "uri": uri}]}
    (t / "outside").mkdir(exist_ok=True)
    (t / "outside" / "secret.bin").write_bytes(data)
    return _write(t / "scene" / "room.gltf", json.dumps(tree))


def _symlink_gltf(t: Path) -> str:
    p = _gltf(t, "link/secret.bin")
    os.symlink(t / "outside", t / "scene" / "link")
    return p


def _house(t: Path, room_value=None, mesh=None, child=None, furniture=None) -> str:
    mesh = mesh or {"uid": "m1", "type": "Floor", "xyz": [0, 0, 0, 4, 0, 0, 4, 0, 4, 0, 0, 4],
                    "faces": [0, 1, 2, 0, 2, 3]}
    child = child or {"ref": "m1", "instanceid": "c1"}
    rooms = room_value if room_value is not None else [{"instanceid": "Bedroom-1", "children": [child]}]
    house = {"mesh": [mesh], "furniture": furniture or [], "scene": {"room": rooms}}
    return _write(t / "house.json", json.dumps(house))


def _fifo(t: Path) -> str:
    p = t / "pipe.glb"
    os.mkfifo(p)
    return str(p)


def _furniture_house(t: Path, jid="chair1", model: bytes | None = b"garbage\x00\xff", mkdir=True):
    furn = [{"uid": "f1", "jid": jid, "title": "chair", "size": [0.5, 0.9, 0.5]}]
    child = {"ref": "f1", "instanceid": "c2", "pos": [1, 0, 1]}
    house = _house(t, child=child, furniture=furn)
    fut = t / "future"
    if mkdir:
        fut.mkdir()
    if model is not None:
        _write(fut / jid / "raw_model.obj", model)
    return house, str(fut)


def _config(t: Path, data, name="cfg.json") -> str:
    return _write(t / name, json.dumps(data) if name.endswith(".json") else data)


# (id, builder(tmp) -> argv, what the error line must name). "gl" first runs roompainter-gl.
CASES = [
    # scene files
    ("missing-file", lambda t: ["scene-info", str(t / "nope.glb")], "nope.glb"),
    ("folder-as-scene", lambda t: ["scene-info", str(t)], "folder"),
    ("unknown-format", lambda t: ["scene-info", _write(t / "room.txt", "hello")], "unknown format"),
    ("empty-glb", lambda t: ["scene-info", _write(t / "e.glb", b"")], "e.glb"),
    ("garbage-glb", lambda t: ["scene-info", _write(t / "g.glb", os.urandom(300))], "g.glb"),
    ("garbage-gltf", lambda t: ["scene-info", _write(t / "g.gltf", "{not json")], "g.gltf"),
    ("binary-obj", lambda t: ["scene-info", _write(t / "b.obj", bytes(range(256)) * 4)], "b.obj"),
    ("obj-vertices-only", lambda t: ["scene-info", _write(t / "v.obj", "v 0 0 0\nv 1 0 0\n")], "v.obj"),
    ("ply-point-cloud", lambda t: ["scene-info", _write(t / "p.ply", "ply\nformat ascii 1.0\nelement vertex 2\n"
                                                       "property float x\nproperty float y\nproperty float z\n"
                                                       "end_header\n0 0 0\n1 1 1\n")], "p.ply"),
    ("obj-nan", lambda t: ["scene-info", _obj(t / "n.obj", [(0, 0, 0), (1, 0, 0), ("nan", 1, 0)], [(1, 2, 3)])],
     "n.obj"),
    ("obj-bad-index", lambda t: ["scene-info", _obj(t / "i.obj", [(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(1, 2, 9)])],
     "i.obj"),
    ("fifo-scene-info", lambda t: ["scene-info", _fifo(t)], "not a regular file"),
    ("fifo-paint", lambda t: ["paint", _fifo(t), "--out", str(t / "run"), *SMALL], "not a regular file"),
    ("gltf-parent-uri", lambda t: ["scene-info", _gltf(t, "../outside/secret.bin")], "outside the scene's folder"),
    ("gltf-absolute-uri", lambda t: ["scene-info", _gltf(t, str(t / "outside" / "secret.bin"))], "outside"),
    ("gltf-file-url", lambda t: ["scene-info", _gltf(t, f"file://{t}/outside/secret.bin")], "outside"),
    ("gltf-encoded-parent", lambda t: ["scene-info", _gltf(t, "%2e%2e%2foutside%2fsecret.bin")], "outside"),
    ("gltf-symlink-out", lambda t: ["scene-info", _symlink_gltf(t)], "outside"),
    ("gltf-http-uri", lambda t: ["scene-info", _gltf(t, "http://example.com/secret.bin")], "outside"),
    ("scale-inf", lambda t: ["scene-info", "--scale", "inf"], "--scale"),
    ("scale-nan", lambda t: ["scene-info", "--scale", "nan"], "--scale"),
    ("scale-negative", lambda t: ["scene-info", "--scale", "-1"], "--scale"),
    ("scale-1e300", lambda t: ["scene-info", str(FIXTURES / "chair.glb"), "--scale", "1e300"], "m across"),
    ("scale-1e-300", lambda t: ["scene-info", str(FIXTURES / "chair.glb"), "--scale", "1e-300"], "m across"),
    ("coords-1e20", lambda t: ["paint", _cube(t, 1e20), "--out", str(t / "run"), *SMALL], "m across"),
    ("coords-1e30", lambda t: ["scene-info", _cube(t, 1e30)], "m across"),
    ("flat-plane", lambda t: ["paint", _obj(t / "floor.obj", [(0, 0, 0), (4, 0, 0), (4, 0, 4), (0, 0, 4)],
                                            [(1, 2, 3), (1, 3, 4)]), "--out", str(t / "run"), *SMALL], "flat"),
    ("room-on-glb", lambda t: ["scene-info", str(FIXTURES / "chair.glb"), "--room", "Bedroom-1"], "--room"),
    ("future-dir-on-glb", lambda t: ["scene-info", str(FIXTURES / "chair.glb"), "--future-dir", str(t)],
     "--future-dir"),
    ("room-on-sample", lambda t: ["paint", "--room", "x", "--out", str(t / "run"), *SMALL], "--room"),
    # 3D-FRONT
    ("front-room-object", lambda t: ["scene-info", _house(t, room_value={"instanceid": "a"}), "--room", "a"],
     "house.json"),
    ("front-room-string", lambda t: ["scene-info", _house(t, room_value="Bedroom"), "--room", "a"], "house.json"),
    ("front-xyz-not-3", lambda t: ["scene-info", _house(t, mesh={"uid": "m1", "type": "Floor", "xyz": [0, 0, 0, 1],
                                                                  "faces": [0, 0, 0]}), "--room", "Bedroom-1"], "xyz"),
    ("front-strings-for-numbers", lambda t: ["scene-info", _house(t, child={"ref": "m1", "pos": ["a", "b", "c"]}),
                                             "--room", "Bedroom-1"], "pos"),
    ("front-rotation-2", lambda t: ["scene-info", _house(t, child={"ref": "m1", "rot": [0, 1]}), "--room",
                                    "Bedroom-1"], "rot"),
    ("front-faces-strings", lambda t: ["scene-info", _house(t, mesh={"uid": "m1", "type": "Floor", "xyz": [0] * 9,
                                                                     "faces": "012"}), "--room", "Bedroom-1"], "faces"),
    ("front-unhashable-uid", lambda t: ["scene-info", _house(t, child={"ref": ["m1"]}), "--room", "Bedroom-1"],
     "ref"),
    ("front-missing-future-dir", lambda t: ["scene-info", *(lambda h, f: [h, "--room", "Bedroom-1", "--future-dir",
                                                                          f])(*_furniture_house(t, mkdir=False,
                                                                                                model=None))],
     "--future-dir"),
    ("front-jid-escapes", lambda t: ["scene-info", *(lambda h, f: [h, "--room", "Bedroom-1", "--future-dir", f])(
        *_furniture_house(t, jid="../../etc", model=None))], "escape"),
    ("front-unknown-room", lambda t: ["scene-info", _house(t), "--room", "Kitchen-9"], "Kitchen-9"),
    ("front-no-room", lambda t: ["scene-info", _house(t)], "--room"),
    ("front-not-json", lambda t: ["scene-info", _write(t / "h.json", "{oops")], "h.json"),
    ("front-not-a-house", lambda t: ["scene-info", _write(t / "h.json", "[1, 2]")], "h.json"),
    # config values
    ("cfg-steps-float", lambda t: ["paint", "--config", _config(t, {"sampler": {"steps": 2.5}}), "--out",
                                   str(t / "run")], "sampler.steps"),
    ("cfg-steps-string", lambda t: ["paint", "--config", _config(t, {"sampler": {"steps": "abc"}}), "--out",
                                    str(t / "run")], "sampler.steps"),
    ("cfg-res-string", lambda t: ["paint", "--config", _config(t, {"render": {"res": "512"}}), "--out",
                                  str(t / "run")], "render.res"),
    ("cfg-top-level-list", lambda t: ["paint", "--config", _config(t, [1, 2]), "--out", str(t / "run")], "config"),
    ("cfg-numeric-prompt", lambda t: ["paint", "--config", _config(t, {"prompt": 3}), "--out", str(t / "run")],
     "prompt"),
    ("cfg-bool-as-int", lambda t: ["paint", "--config", _config(t, {"sampler": {"attention": 1}}), "--out",
                                   str(t / "run")], "sampler.attention"),
    ("cfg-section-as-value", lambda t: ["paint", "--config", _config(t, {"sampler": 3}), "--out", str(t / "run")],
     "sampler"),
    ("cfg-unknown-key", lambda t: ["paint", "--config", _config(t, {"sampler": {"stepz": 3}}), "--out",
                                   str(t / "run")], "sampler.stepz"),
    ("cfg-missing-file", lambda t: ["paint", "--config", str(t / "none.json"), "--out", str(t / "run")], "none.json"),
    ("cfg-bad-json", lambda t: ["paint", "--config", _write(t / "c.json", "{x"), "--out", str(t / "run")], "c.json"),
    ("cfg-bad-toml", lambda t: ["paint", "--config", _write(t / "c.toml", "a = = 1"), "--out", str(t / "run")],
     "c.toml"),
    ("set-train-timesteps-1", lambda t: ["paint", "--set", "sampler.train_timesteps=1", "--out", str(t / "run")],
     "sampler.train_timesteps"),
    ("steps-100000", lambda t: ["paint", "--steps", "100000", "--out", str(t / "run"), "--model", "tiny"],
     "sampler.steps"),
    ("res-100000", lambda t: ["paint", "--res", "100000", "--out", str(t / "run"), "--model", "tiny"], "--res"),
    ("res-not-multiple-of-8", lambda t: ["paint", "--res", "100", "--out", str(t / "run")], "render.res"),
    ("previews-0", lambda t: ["paint", "--set", "render.previews=0", "--out", str(t / "run")], "render.previews"),
    ("set-not-a-number", lambda t: ["paint", "--set", "sampler.steps=abc", "--out", str(t / "run")],
     "sampler.steps"),
    ("set-no-equals", lambda t: ["paint", "--set", "sampler.steps", "--out", str(t / "run")], "sampler.steps"),
    ("set-unknown-key", lambda t: ["paint", "--set", "nope.key=1", "--out", str(t / "run")], "nope.key"),
    ("set-removed-key", lambda t: ["paint", "--set", "stage2.context=scene", "--out", str(t / "run")],
     "stage2.context' was removed"),
    ("set-fov-200", lambda t: ["paint", "--set", "rigs.furniture.fov_deg=200", "--out", str(t / "run")],
     "rigs.furniture.fov_deg"),
    ("steps-zero", lambda t: ["paint", "--steps", "0", "--out", str(t / "run")], "--steps"),
    ("unknown-model", lambda t: ["paint", "--model", "sdxxl", "--out", str(t / "run"), "--res", "64"], "sdxxl"),
    # devices
    ("device-bogus", lambda t: ["paint", "--device", "bogus", "--out", str(t / "run"), *SMALL], "--device"),
    ("device-cuda7", lambda t: ["paint", "--device", "cuda:7", "--out", str(t / "run"), *SMALL], "--device"),
    ("device-cuda", lambda t: ["paint", "--device", "cuda", "--out", str(t / "run"), *SMALL], "--device"),
    # run folders
    ("out-is-a-file", lambda t: ["paint", "--out", _write(t / "f.txt", "x"), *SMALL], "f.txt"),
    ("out-below-a-file", lambda t: ["paint", "--out", str(Path(_write(t / "f.txt", "x")) / "run"), *SMALL],
     "f.txt"),
    ("out-unwritable", lambda t: ["paint", "--out", "/proc/roompainter-run", *SMALL], "/proc/roompainter-run"),
    ("out-foreign-folder-force", lambda t: ["paint", "--out", str(Path(_write(t / "mine" / "notes.txt", "keep"))
                                                                 .parent), "--force", *SMALL], "no RoomPainter run"),
    # roompainter-gl
    ("gl-texture-size-huge", lambda t: ["gl", "roundtrip", "--texture-size", "100000"], "--texture-size"),
    ("gl-texture-size-1", lambda t: ["gl", "roundtrip", "--texture-size", "1"], "--texture-size"),
    ("gl-res-huge", lambda t: ["gl", "render-buffers", "--out", str(t / "b"), "--res", "100000"], "--res"),
    ("gl-unknown-instance", lambda t: ["gl", "render-buffers", "--out", str(t / "b"), "--instance", "sofa"], "sofa"),
    # batch
    ("batch-missing-manifest", lambda t: ["batch", str(t / "none.jsonl"), "--out", str(t / "b"), "--no-ray"],
     "none.jsonl"),
    ("batch-negative-timeout", lambda t: ["batch", str(t / "m.jsonl"), "--out", str(t / "b"), "--job-timeout", "-1"],
     "--job-timeout"),
    ("batch-not-utf8", lambda t: ["batch", _write(t / "m.csv", b"scene,prompt\nsample,caf\xe9 room\n"), "--out",
                                  str(t / "b"), "--no-ray"], "not UTF-8"),
    ("batch-csv-extra-fields", lambda t: ["batch", _write(t / "m.csv", "scene,prompt\nsample,A room, with a comma\n"),
                                          "--out", str(t / "b"), "--no-ray"], "more field"),
    ("batch-edit-row-model", lambda t: ["batch", _write(t / "m.jsonl", json.dumps(
        {"edit": str(t / "run"), "instances": "double_bed", "model": "tiny"}) + "\n"), "--out", str(t / "b"),
        "--no-ray"], "takes no 'model'"),
    # every command validates the config the same way
    ("scene-info-set-up", lambda t: ["scene-info", "--set", "scene.up=x"], "scene.up"),
    ("scene-info-set-gamma-inf", lambda t: ["scene-info", "--set", "texture.gamma=inf"], "texture.gamma"),
    ("scene-info-set-dtype", lambda t: ["scene-info", "--set", "model.dtype=int8"], "model.dtype"),
    ("scene-info-set-max-size", lambda t: ["scene-info", "--set", "atlas.max_size=100000000"], "atlas.max_size"),
    ("gl-set-up", lambda t: ["gl", "render-buffers", "--out", str(t / "b"), "--set", "scene.up=x"], "scene.up"),
    ("set-guidance-nan", lambda t: ["paint", "--set", "sampler.guidance_start=nan", "--out", str(t / "run")],
     "sampler.guidance_start"),
    ("set-guidance-negative", lambda t: ["paint", "--set", "sampler.guidance_end=-2", "--out", str(t / "run")],
     "sampler.guidance_end"),
    ("set-uvs-bogus", lambda t: ["scene-info", "--set", "atlas.uvs=sometimes"], "atlas.uvs"),
    ("set-keep-existing-uvs", lambda t: ["scene-info", "--set", "atlas.keep_existing_uvs=true"],
     "atlas.keep_existing_uvs' was removed"),
    ("gl-out-is-a-file", lambda t: ["gl", "render-buffers", "--out", _write(t / "f.txt", "x"), "--res", "32"],
     "f.txt"),
    ("gl-out-unwritable", lambda t: ["gl", "render-buffers", "--out", "/proc/rp-buffers", "--res", "32"],
     "/proc/rp-buffers"),
    # the training command
    ("train-out-is-a-file", lambda t: ["train", "--out", _write(t / "f.txt", "x")], "f.txt"),
    ("train-rooms-0", lambda t: ["train", "--out", str(t / "tr"), "--rooms", "0"], "--rooms"),
    ("train-ckpt-every-0", lambda t: ["train", "--out", str(t / "tr"), "--ckpt-every", "0"], "--ckpt-every"),
    ("train-threads-0", lambda t: ["train", "--out", str(t / "tr"), "--threads", "0"], "--threads"),
    ("train-seed-abc", lambda t: ["train", "--out", str(t / "tr"), "--seed", "abc"], "--seed"),
    ("train-minutes-nan", lambda t: ["train", "--out", str(t / "tr"), "--minutes", "nan"], "--minutes"),
    ("train-minutes-negative", lambda t: ["train", "--out", str(t / "tr"), "--minutes", "-1"], "--minutes"),
    ("train-rerun-other-seed", lambda t: ["train", "--out", _train_folder(t), "--seed", "5"], "--seed 0, not 5"),
    ("train-rerun-other-res", lambda t: ["train", "--out", _train_folder(t), "--res", "128"], "--res 256, not 128"),
    # The image adapter's step sampling comes from its DEFAULTS (no flag): a folder begun with other shares is
    # refused by the setting's name, before anything is trained into it.
    ("train-adapter-other-shares", lambda t: ["train", "adapter", "--out", _adapter_folder(t, free_share=0.6)],
     "free_share 0.6, not 0.8"),
]


def _adapter_folder(t: Path, **changed) -> str:
    """An image adapter's training folder begun with the default settings but `changed`."""
    from roompainter.training.adapter import DEFAULTS, FIXED

    d = t / "ad"
    _write(d / "settings.json", json.dumps({"seed": 0, "base": "demo",
                                            **{k: DEFAULTS[k] for k in FIXED[1:-1]}, **changed}))
    return str(d)


def _train_folder(t: Path) -> str:
    """A training folder begun with the default settings (its settings.json as the first run wrote it)."""
    from roompainter.training.train import DEFAULTS, FIXED

    d = t / "tr"
    _write(d / "settings.json", json.dumps({"seed": 0, **{k: DEFAULTS[k] for k in FIXED if k != "seed"}}))
    return str(d)


def _damaged(kind):
    def make(t, run):
        dst = t / "run"
        shutil.copytree(run, dst)
        if kind == "truncated-npz":
            p = dst / "stage1" / "painted.npz"
            p.write_bytes(p.read_bytes()[:200])
        elif kind == "truncated-instance-npz":
            p = next((dst / "instances").glob("*.npz"))
            p.write_bytes(p.read_bytes()[:100])
        elif kind == "corrupt-metrics":
            (dst / "metrics.json").write_text('{"model": ')
        elif kind == "truncated-png":
            p = sorted((dst / "textures").glob("*.png"))[1]
            p.write_bytes(p.read_bytes()[:150])
        elif kind == "missing-textures":
            shutil.rmtree(dst / "textures")
        elif kind == "not-a-run":
            (dst / "metrics.json").unlink()
        return ["eval", str(dst)]
    return make


EVAL_CASES = [("truncated-npz", "painted.npz"), ("truncated-instance-npz", ".npz"), ("corrupt-metrics", "metrics.json"),
              ("truncated-png", ".png"), ("missing-textures", "textures"), ("not-a-run", "metrics.json")]


def _check(r, names):
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert r.returncode != 0, (r.returncode, r.stderr[-500:])
    assert "Traceback" not in r.stderr, r.stderr[-2000:]
    assert len(lines) == 1, lines
    assert names in lines[0], (names, lines[0])


def test_enough_cases():
    assert len(CASES) + len(EVAL_CASES) >= 60


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_bad_input_is_one_line(case, tmp_path):
    _, build, names = case
    _check(_cli(*build(tmp_path), timeout=60), names)


def test_the_plan_refuses_a_bad_out_before_anything_loads_or_is_written(tmp_path):
    """The run folder is checked when the run is planned (plan.plan -> RunFolder.check), so a bad --out is told
    before a model loads (SDXL's load takes minutes), and nothing is written into it."""
    from roompainter.config import Config
    from roompainter.errors import RoomPainterError
    from roompainter.plan import RunOptions, plan

    cfg = Config()
    cfg.model.name = "tiny"
    f = Path(_write(tmp_path / "f.txt", "x"))
    foreign = Path(_write(tmp_path / "mine" / "notes.txt", "keep")).parent
    other = Path(_write(tmp_path / "other" / "run.json", json.dumps({"tool": "sometool"}))).parent
    for out, force, says in ((f, False, "is a file"), (f / "run", False, "Not a directory"),
                             (foreign, True, "no RoomPainter run"), (other, True, "not written by RoomPainter")):
        with pytest.raises(RoomPainterError, match=says):
            plan(cfg, RunOptions(out=str(out), force=force))
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["f.txt", "mine", "notes.txt", "other", "run.json"]
    assert plan(cfg, RunOptions(out=str(tmp_path / "new" / "run"))).out == tmp_path / "new" / "run"
    assert not (tmp_path / "new").exists()


@pytest.fixture(scope="module")
def finished_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("hard") / "run"
    r = _cli("paint", "--out", str(out), *SMALL)
    assert r.returncode == 0, r.stderr[-2000:]
    return out


@pytest.mark.parametrize("case", EVAL_CASES, ids=[c[0] for c in EVAL_CASES])
def test_eval_of_a_damaged_run_is_one_line(case, finished_run, tmp_path):
    kind, names = case
    _check(_cli(*_damaged(kind)(tmp_path, finished_run), timeout=120), names)


# -- security ---------------------------------------------------------------------------------------------
EVIL = "chair\nmtllib ../../../etc/passwd\nv 1e9 1e9 1e9"


def test_names_cannot_inject_obj_or_mtl_directives(tmp_path):
    import trimesh

    from roompainter.atlas import unwrap_scene
    from roompainter.config import AtlasConfig
    from roompainter.export import export_glb, export_obj
    from roompainter.render.texturing import TextureSet
    from roompainter.scene import load_scene

    sc = trimesh.Scene()
    sc.add_geometry(trimesh.creation.box(extents=(4, 2.5, 4)), node_name="Floor_wall")
    sc.add_geometry(trimesh.creation.box(extents=(0.5, 1, 0.5)), node_name=EVIL)
    src = tmp_path / "evil.glb"
    sc.export(src)
    scene = unwrap_scene(load_scene(src), AtlasConfig(max_size=64, cache=False))
    assert EVIL in scene.names
    tex = TextureSet.zeros([i.texture_size for i in scene.instances], 3)
    export_obj(tmp_path / "textured.obj", scene, tex)
    export_glb(tmp_path / "textured.glb", scene, tex)
    obj = (tmp_path / "textured.obj").read_text().splitlines()
    assert sum(ln.startswith("mtllib") for ln in obj) == 1 and obj[1] == "mtllib textured.mtl"
    # The whole name stays on its own `o` line, as text; no line of its own becomes a directive.
    assert not any(("1e9" in ln or "passwd" in ln) and not ln.startswith(("o ", "usemtl ")) for ln in obj)
    assert all(len(ln.split()) == 2 for ln in obj if ln.startswith("usemtl "))   # a slug: one word
    assert any(ln.startswith("o chair mtllib ../../../etc/passwd v 1e9") for ln in obj)
    assert sum(ln.startswith("v ") for ln in obj) == sum(len(i.vertices) for i in scene.instances)
    mtl = (tmp_path / "textured.mtl").read_text()
    assert all(ln.split()[0] in ("newmtl", "Ka", "Kd", "Ks", "d", "illum", "map_Kd") and
               (ln.split()[0] not in ("newmtl", "map_Kd") or len(ln.split()) == 2)
               for ln in mtl.splitlines() if ln.strip())
    assert "../" not in mtl.replace("_.._", "")
    back = trimesh.load(tmp_path / "textured.glb", force="scene")
    assert EVIL in back.graph.nodes                     # the GLB keeps the name, as data


def test_force_removes_only_what_a_run_writes(tmp_path):
    from roompainter.config import Config
    from roompainter.runs import RunFolder

    root = tmp_path / "run"
    (root / "stage1").mkdir(parents=True)
    (root / "run.json").write_text(json.dumps({"tool": "roompainter", "fingerprint": "another", "created": 1.0}))
    (root / "stage1" / "done.json").write_text("{}")
    (root / "textured.glb").write_text("old")
    mine = [root / "notes.txt", root / "stage1" / "my.partial", root / "data" / ".x.partial",
            root / "previews" / "holiday.jpg"]
    for p in mine:
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text("keep")
    cfg = Config()
    with pytest.raises(Exception, match="different settings"):
        RunFolder(root, "mine", {}, cfg).open()
    RunFolder(root, "mine", {}, cfg, force=True).open()
    assert all(p.read_text() == "keep" for p in mine)
    assert not (root / "stage1" / "done.json").exists() and not (root / "textured.glb").exists()
    # A folder that holds no run is never taken over, --force or not.
    other = tmp_path / "other"
    other.mkdir()
    (other / "thesis.tex").write_text("keep")
    with pytest.raises(Exception, match="no RoomPainter run"):
        RunFolder(other, "mine", {}, cfg, force=True).open()
    assert (other / "thesis.tex").read_text() == "keep"


def test_glb_uri_inside_the_folder_still_loads(tmp_path):
    from roompainter.scene import load_scene

    p = _gltf(tmp_path, "data.bin")
    shutil.copy(tmp_path / "outside" / "secret.bin", tmp_path / "scene" / "data.bin")
    r = _cli("scene-info", p, "--json")
    assert r.returncode == 0, r.stderr
    assert load_scene(p).triangles == 4


# -- damaged run folders recover ------------------------------------------------------------------------------
def _textures(root):
    from PIL import Image
    return {p.name: np.asarray(Image.open(p)) for p in sorted((root / "textures").glob("*.png"))}


def test_damaged_run_folder_recovers(finished_run, tmp_path):
    run = tmp_path / "run"
    shutil.copytree(finished_run, run)
    st1 = run / "stage1" / "painted.npz"
    st1.write_bytes(st1.read_bytes()[:300])
    inst = sorted((run / "instances").glob("*.npz"))[2]
    inst.write_bytes(b"garbage")
    (run / "stage1" / "done.json").write_text("{oops")
    (run / "run.json").write_text("[not json")
    (run / "metrics.json").unlink()
    r = _cli("paint", "--out", str(run), *SMALL)
    assert r.returncode == 0, r.stderr[-1500:]
    log = (run / "log.txt").read_text()
    assert "run.json was unreadable" in log and "stage 1: recomputed" in log
    assert f"recomputed: {inst}: truncated or damaged" in log
    assert log.count("already done, skipped") == 7
    ref = _textures(finished_run)
    got = _textures(run)
    assert ref.keys() == got.keys() and all(np.array_equal(ref[k], got[k]) for k in ref)


def test_a_failed_start_does_not_lock_the_folder(tmp_path):
    out = tmp_path / "run"
    r = _cli("paint", "--out", str(out), *SMALL[:0], "--model", "sdxxl", "--res", "64")
    assert r.returncode != 0
    r = _cli("paint", "--out", str(out), "--stage1-only", *SMALL)     # corrected, no --force
    assert r.returncode == 0, r.stderr[-1500:]
    assert (out / "stage1" / "done.json").exists()


def test_batch_job_timeout_stops_a_job_and_goes_on(tmp_path):
    manifest = tmp_path / "m.jsonl"
    manifest.write_text(json.dumps({"id": "slow", "scene": "sample", "model": "tiny"}) + "\n"
                        + json.dumps({"id": "missing", "scene": str(tmp_path / "nope.glb"), "model": "tiny"}) + "\n")
    out = tmp_path / "b"
    r = _cli("batch", str(manifest), "--out", str(out), "--no-ray", "--job-timeout", "3", "--retries", "1",
             timeout=300)
    assert r.returncode == 1
    import csv
    rows = {row["job"]: row for row in csv.DictReader(open(out / "summary.csv"))}
    assert rows["slow"]["status"] == "failed" and "timed out after 3 s" in rows["slow"]["error"]
    assert rows["slow"]["attempts"] == "1"                        # a timeout is not retried
    assert rows["missing"]["status"] == "failed" and "no such file" in rows["missing"]["error"]


# -- model folders: validated whole before anything is written ---------------------------------------------
def _meta_edit(**kw):
    def make(d: Path):
        meta = json.loads((d / "roompainter.json").read_text())
        (d / "roompainter.json").write_text(json.dumps({**meta, **kw}))
    return make


MODEL_CASES = [
    ("scheduler-not-json", lambda d: (d / "scheduler" / "scheduler_config.json").write_text("{"), "scheduler_config"),
    ("scheduler-a-list", lambda d: (d / "scheduler" / "scheduler_config.json").write_text("[1]"), "scheduler_config"),
    ("native-res-a-string", _meta_edit(native_res="abc"), "native_res"),
    ("vae-norm-eps-a-string", _meta_edit(vae_norm_eps="x"), "vae_norm_eps"),
    ("profile-guidance-nan", _meta_edit(config={"sampler.guidance_start": float("nan"), "sampler.guidance_end": 3.0}),
     "sampler.guidance_start"),
    ("profile-guidance-negative", _meta_edit(config={"sampler.guidance_start": -2.0, "sampler.guidance_end": 3.0}),
     "sampler.guidance_start"),
    ("unet-weights-garbage", lambda d: (d / "unet" / "diffusion_pytorch_model.safetensors").write_bytes(b"garbage"),
     "UNet2DConditionModel"),
]


@pytest.fixture(scope="module")
def tiny_folder(tmp_path_factory):
    from roompainter.diffusion.models import build_tiny, save_models
    return save_models(build_tiny(), tmp_path_factory.mktemp("models") / "tiny")


@pytest.mark.parametrize("case", MODEL_CASES, ids=[c[0] for c in MODEL_CASES])
def test_a_broken_model_folder_is_one_line_and_writes_nothing(case, tiny_folder, tmp_path):
    _, damage, names = case
    folder = tmp_path / "model"
    shutil.copytree(tiny_folder, folder)
    damage(folder)
    out = tmp_path / "run"
    r = _cli("paint", "--model", str(folder), "--out", str(out), *SMALL[2:], timeout=300)
    _check(r, names)
    assert not out.exists()                      # no run.json, config.json or log.txt left behind
    assert "Loading weights" not in r.stderr and "it/s]" not in r.stderr


def test_eval_json_is_strict_json():
    from roompainter.cli.main import _finite
    assert json.dumps(_finite({"a": float("nan"), "b": [1.0, float("inf")], "c": "x"}), allow_nan=False) == \
        '{"a": null, "b": [1.0, null], "c": "x"}'


# -- run folders have one owner ------------------------------------------------------------------------------
_HOLD = """
import sys, time
from pathlib import Path
from roompainter.runs import FolderLock
FolderLock(Path(sys.argv[1])).acquire()
print("held", flush=True)
time.sleep(600)
"""


def test_a_run_folder_has_one_writer_and_a_dead_ones_lock_is_taken_over(tmp_path):
    from roompainter.errors import RoomPainterError
    from roompainter.runs import FolderLock

    folder = tmp_path / "run"
    folder.mkdir()
    holder = subprocess.Popen([sys.executable, "-c", _HOLD, str(folder)], stdout=subprocess.PIPE, text=True)
    try:
        assert readline(holder.stdout).strip() == "held"
        with pytest.raises(RoomPainterError, match=f"in use by another RoomPainter process \\(pid {holder.pid}\\)"):
            FolderLock(folder).acquire()
        r = _cli("paint", "--out", str(folder), *SMALL)      # a second run on the folder: one line, nothing done
        _check(r, "in use by another RoomPainter process")
    finally:
        holder.kill()
        holder.wait()
    lock = FolderLock(folder).acquire()           # the killed process's lock is free again
    assert (folder / ".lock").read_text() == str(os.getpid())
    lock.release()


def test_a_folder_whose_run_json_another_tool_wrote_is_never_touched(tmp_path, finished_run):
    from roompainter.config import Config
    from roompainter.errors import RoomPainterError
    from roompainter.runs import RunFolder

    mine = tmp_path / "mine"
    files = {"run.json": json.dumps({"job": 7, "owner": "someone else"}), "textures/photo.png": "keep",
             "notes.txt": "keep", "stage1/done.json": "{}"}
    for rel, text in files.items():
        _write(mine / rel, text)
    for force in (False, True):
        with pytest.raises(RoomPainterError, match="not written by RoomPainter"):
            RunFolder(mine, "fp", {}, Config(), force=force).open()
    r = _cli("edit", str(finished_run), "--instance", "double_bed", "--out", str(mine), "--force", "--quiet")
    _check(r, "not written by RoomPainter")
    assert {rel: (mine / rel).read_text() for rel in files} == files


def test_an_edit_never_writes_inside_its_source(tmp_path, finished_run):
    src = tmp_path / "src"
    shutil.copytree(finished_run, src)
    for out in (src / "stage1" / "sub", src / "textures", src / "edits" / "a" / "deeper"):
        _check(_cli("edit", str(src), "--instance", "double_bed", "--out", str(out), "--quiet"), "inside the run")
        assert not out.exists() or out == src / "textures"


def test_four_concurrent_edits_of_one_run_each_get_a_whole_folder(tmp_path, finished_run):
    from roompainter.runs import RunFiles

    src = tmp_path / "src"
    shutil.copytree(finished_run, src)
    prompts = ["red leather double bed", "blue velvet double bed", "oak double bed", "white iron double bed"]
    procs = [subprocess.Popen([sys.executable, "-m", "roompainter.cli.main", "edit", str(src), "--instance",
                               "double_bed", "--prompt", p, "--quiet", "--seed", str(i)],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for i, p in enumerate(prompts)]
    results = [(p.wait(timeout=900), p.stderr.read()) for p in procs]
    for rc, err in results:
        assert "Traceback" not in err, err[-2000:]
        assert rc == 0 or len([ln for ln in err.splitlines() if ln.strip()]) == 1, err
    folders = sorted(d for d in (src / "edits").iterdir() if d.is_dir())
    done = [d for d in folders if RunFiles(d).finished("full")]
    assert len(done) == sum(rc == 0 for rc, _ in results) >= 1
    seen = set()
    for d in done:
        m, cfg = RunFiles(d).metrics(), RunFiles(d).config()
        assert m["fingerprint"] == json.loads((d / "run.json").read_text())["fingerprint"]
        prompt = cfg.instance_prompts["double_bed"]
        assert prompt in prompts and prompt not in seen and m["edits"][-1]["prompt"] == prompt
        seen.add(prompt)
    # The source stays as it was: a full run, with no nested run in its stage 1.
    assert RunFiles(src).finished("full") and not list((src / "stage1").rglob("run.json"))


# -- batch manifests ----------------------------------------------------------------------------------------
def test_manifest_with_excel_bom_reads(tmp_path):
    from roompainter.batch import read_manifest
    m = _write(tmp_path / "m.csv", "\ufeffscene,prompt,sampler.steps\nsample,A room,3\n".encode("utf-8"))
    (job,) = read_manifest(m)
    assert job.scene is None and job.prompt == "A room" and job.overrides == ["sampler.steps=3"]


def test_a_damaged_failure_record_is_passed_over(tmp_path, monkeypatch):
    import roompainter.batch as b
    from roompainter.config import Config

    out = tmp_path / "o"
    _write(out / ".batch" / "a.failed.json", b"\x00\xffgarbage")
    (out / ".batch" / "b.failed.json").mkdir(parents=True)
    monkeypatch.setattr(b, "run_job", lambda job, *a, **k: {"id": job.id, "status": "done", "metrics": {}})
    rows = b.run_batch([b.PaintJob(id="a", scene=None), b.PaintJob(id="b", scene=None)], out, Config(),
                       b.BatchOptions(use_ray=False, quiet=True))
    assert [r["status"] for r in rows] == ["done", "done"]


def test_edit_rows_keep_their_config_keys_and_bad_ones_are_bad_input(tmp_path, finished_run):
    from roompainter.batch import job_plan, read_manifest, run_job
    from roompainter.config import Config

    src = tmp_path / "src"
    shutil.copytree(finished_run, src)
    m = _write(tmp_path / "m.jsonl", "\n".join(json.dumps(r) for r in [
        {"id": "e1", "edit": str(src), "instances": "double_bed", "sampler.steps": 3,
         "instance_prompts": {"double_bed": "oak bed"}},
        {"id": "e2", "edit": str(src), "instances": "double_bed", "strength": 2},
        {"id": "e3", "edit": str(tmp_path / "missing"), "instances": "double_bed"}]) + "\n")
    jobs = read_manifest(m)
    base = Config().override(["texture.pad_radius=4"])                        # the batch's --set
    p = job_plan(base, jobs[0], tmp_path / "b")
    assert p.cfg.sampler.steps == 3 and p.cfg.texture.pad_radius == 4
    assert p.cfg.instance_prompts["double_bed"] == "oak bed" and p.cfg.model.name == "tiny"
    for job, says in ((jobs[1], "--strength"), (jobs[2], "missing")):
        res = run_job(job, tmp_path / "b", base)
        assert res["status"] == "failed" and res["kind"] == "input" and says in res["error"], res
