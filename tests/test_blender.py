"""The Blender add-on, as a user runs it: its zip (`roompainter blender-addon`) installed into headless Blender
(`pip install bpy`, in a venv of its own), painting the fixture kitchen through a real `roompainter serve --jobs`
with the tiny model; the painted maps must land on the user's own objects and nothing else may change."""
import json
import os
import subprocess
import sys
import venv
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from test_jobs import KITCHEN, Server

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = Path(__file__).resolve().parent / "blender" / "paint_kitchen.py"
# Blender as a Python module: ROOMPAINTER_BPY_PYTHON names its interpreter (CI builds one); otherwise the test
# makes a venv with `pip install bpy` once, in the user's cache.
CACHE = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "roompainter" / "bpy-venv"


def bpy_python() -> str:
    given = os.environ.get("ROOMPAINTER_BPY_PYTHON")
    if given:
        return given
    py = CACHE / "bin" / "python"
    if not py.exists():
        venv.create(CACHE, with_pip=True)
        r = subprocess.run([str(py), "-m", "pip", "install", "-q", "bpy"], capture_output=True, text=True,
                           timeout=1200)
        if r.returncode != 0:
            pytest.skip(f"bpy does not install here (Blender's module needs its own Python version): "
                        f"{r.stderr.strip().splitlines()[-1] if r.stderr.strip() else r.returncode}")
    return str(py)


@pytest.fixture(scope="module")
def blender_run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("blender")
    py = bpy_python()
    addon = tmp / "roompainter-blender.zip"
    r = subprocess.run([sys.executable, "-m", "roompainter.cli.main", "blender-addon", "--out", str(addon)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and addon.is_file(), r.stderr
    srv = Server(tmp / "w")
    try:
        # Blender's user folders (where the extension installs) inside the test's folder, not the user's.
        env = {**os.environ, "BLENDER_USER_RESOURCES": str(tmp / "blender-user")}
        shot = os.environ.get("ROOMPAINTER_BLENDER_SHOT")
        r = subprocess.run([py, str(SCRIPT), str(addon), srv.url, str(KITCHEN), str(tmp / "out"),
                            *([shot] if shot else [])], capture_output=True, text=True, timeout=900, env=env)
        assert r.returncode == 0, (r.stdout[-3000:], r.stderr[-3000:])
    finally:
        srv.stop()
    report = json.loads((tmp / "out" / "report.json").read_text())
    run = tmp / "w" / "jobs" / report["job"] / "run"
    return report, run, tmp / "out"


def test_the_addon_paints_the_kitchen_onto_the_users_own_objects(blender_run):
    report, run, out = blender_run
    assert report["result"] == ["FINISHED"], report["status"]
    metrics = json.loads((run / "metrics.json").read_text())
    names = [i["name"] for i in metrics["instances"]]
    assert sorted(report["objects"]) == sorted(names) and len(names) == 3
    for k, name in enumerate(names):
        o = report["objects"][name]
        assert o["material"] == f"RoomPainter {name}" and o["packed"]
        # The base colour image holds the painted texture's pixels (Blender's rows run bottom first): with PBR
        # maps, the painted albedo (export.base_color), as in the run's GLB.
        w, h = o["size"]
        px = np.fromfile(out / f"{name}.rgba", np.float32).reshape(h, w, 4)[::-1, :, :3]
        folder = "textures/albedo" if metrics["pbr"]["base_color"] == "albedo" else "textures"
        tex = np.asarray(Image.open(run / folder / f"{k:03d}_{name}.png").convert("RGB"), np.float32) / 255
        assert px.shape == tex.shape and np.abs(px - tex).max() < 1.5 / 255, name
        # The PBR maps are wired: roughness and metallic read the packed map.
        assert o["roughness_linked"] and o["metallic_linked"]
        # Kept UVs: the material reads the object's own layer; unwrapped: a new layer beside the old ones.
        used = metrics["uvs"][name]["used"]
        assert o["uv_map"] == ("UVMap" if used == "kept" else "RoomPainter"), (name, used, o["uv_map"])
        assert o["old_uv_unchanged"] and json.loads(o["previous"]) == ["17 - Default"]
        assert "100.0%" in report["last"]["objects"][name]
    assert {metrics["uvs"][n]["used"] for n in names} == {"kept", "unwrapped"}
    # The object's own prompt went to the server as its instance prompt.
    job = json.loads((run.parent / "job.json").read_text())
    assert list(job["options"]["instance_prompts"].values()) == ["a pale oak shelf"]


def test_a_server_error_is_one_line_in_blender(blender_run):
    report, _, _ = blender_run
    gone, bad = report["refusals"]["tiny"], report["refusals"]["no-such-model"]
    assert gone["result"] == ["CANCELLED"] and "cannot reach the RoomPainter server" in gone["status"]
    assert bad["result"] == ["CANCELLED"] and "answered 400" in bad["status"] and "no-such-model" in bad["status"]
    assert "\n" not in gone["status"] + bad["status"] and "Traceback" not in gone["status"] + bad["status"]
    for r in (gone, bad):      # a script sees the report as RuntimeError("Error: <the line>")
        assert r["raised"].strip() == f"Error: {r['status']}", r


def test_nothing_else_of_the_scene_changes_and_restore_puts_the_materials_back(blender_run):
    report, _, _ = blender_run
    before, after = report["before"], report["after"]
    assert sorted(before) == sorted(after)              # no object added, removed or renamed
    for name, b in before.items():
        a = after[name]
        for key in ("type", "modifiers", "collections", "vertices"):
            assert a[key] == b[key], (name, key)
        assert np.allclose(a["matrix"], b["matrix"], atol=0), name
        if b["uv_layers"] is not None:
            assert a["uv_layers"][:len(b["uv_layers"])] == b["uv_layers"]
            assert set(a["uv_layers"]) - set(b["uv_layers"]) <= {"RoomPainter"}
    assert any(m for b in before.values() for m in b["modifiers"])       # the scene had a modifier to keep
    assert report["restored"] == {n: b["materials"] for n, b in before.items() if b["type"] == "MESH"}
