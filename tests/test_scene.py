import json
import subprocess
import sys

import numpy as np
import pytest
import trimesh

from conftest import fixture, furnished_fixture_room, one_line_error
from roompainter.config import SceneConfig
from roompainter.errors import SceneError
from roompainter.scene import load_scene, parse_name, sample_room, style_word


@pytest.mark.parametrize("name,cat,frame", [
    ("bed/king-size bed_76820ac7-7003-438b-b449-77dafe208332", "king-size bed", False),
    ("table/night table_0a1b2c3d-0000-1111-2222-333344445555", "night table", False),
    ("WallInner_327301593508739754/0", "room", True),
    ("Floor_327301593508739754/0", "room", True),
    ("Ceiling_1234/0", "room", True),
    ("Door_99/0", "room", True),
    ("Pocket_5", "room", True),
    ("WallTop_5/1", "room", True),
    ("WallBottom_5/1", "room", True),
    ("lighting/floor lamp_76820ac7-7003-438b-b449-77dafe208332", "floor lamp", False),
    ("floor_lamp.001", "floor lamp", False),
    ("wall_north", "room", True),
    ("Cube.003", "cube", False),
    ("frl_apartment_chair_05", "chair", False),
    ("night_table.001", "night table", False),
])
def test_names_parse_into_categories(name, cat, frame):
    assert parse_name(name) == (cat, frame)


def test_style_word():
    assert style_word("A Chinese style bedroom") == "Chinese"
    assert style_word("a modern living room") == "modern"
    assert style_word("An Art Deco style living room") == "Art Deco"


def test_sample_room():
    s = sample_room()
    assert [i.kind for i in s].count("room_frame") == 1
    cats = {i.category for i in s.furniture}
    assert {"double bed", "wardrobe", "night table", "desk", "chair", "table lamp"} <= cats
    assert sum(i.category == "night table" for i in s) == 2
    assert 3000 <= s.triangles <= 20000
    lo, hi = s.room_frame.bbox
    assert np.allclose([hi[1] - lo[1]], [2.8]) and 3.9 < hi[0] - lo[0] < 4.3 and 4.4 < hi[2] - lo[2] < 4.8
    again = sample_room()
    assert all(np.array_equal(a.vertices, b.vertices) and np.array_equal(a.faces, b.faces) for a, b in zip(s, again))
    # Room-frame faces look into the room; furniture faces look out of their piece.
    rf = s.room_frame
    c = rf.vertices[rf.faces].mean(1)
    inward = ((s.room_bounds.mean(0) - c) * rf.face_normals).sum(1) > 0
    assert inward.mean() > 0.95
    for inst in s.furniture:
        assert inst.area > 0


def test_sample_room_has_door_and_window_openings():
    rf = sample_room().room_frame
    c = rf.vertices[rf.faces].mean(1)
    south = np.abs(c[:, 2] - 2.25) < 1e-4                  # faces in the plane of the door wall
    in_door = south & (c[:, 0] > 0.5) & (c[:, 0] < 1.5) & (c[:, 1] < 2.0)
    east = np.abs(c[:, 0] - 2.0) < 1e-4
    in_window = east & (c[:, 2] > -1.5) & (c[:, 2] < 0.5) & (c[:, 1] > 1.0) & (c[:, 1] < 2.0)
    assert south.sum() > 50 and east.sum() > 50
    assert not in_door.any() and not in_window.any()


def test_glb_fixture_z_up_detected_and_converted():
    s = load_scene(fixture("simple_room.glb"))
    assert s.up == "z"
    lo, hi = s.bounds
    assert abs((hi[1] - lo[1]) - 2.2) < 0.05                # height is Y after normalisation
    assert 10 < hi[0] - lo[0] < 11 and 10.5 < hi[2] - lo[2] < 11.2
    assert len(s) == 7 and s.room_frame is not None        # the floor slab is recognised as room frame
    forced = load_scene(fixture("simple_room.glb"), SceneConfig(up="y"))
    assert forced.up == "y" and forced.bounds[1, 1] - forced.bounds[0, 1] > 10


def test_node_transform_gives_metres():
    s = load_scene(fixture("chair.glb"))
    (inst,) = s.instances
    ext = inst.bbox[1] - inst.bbox[0]
    assert 0.7 < ext.max() < 1.2 and inst.category == "chair"
    half = load_scene(fixture("chair.glb"), SceneConfig(scale=0.5))
    assert np.allclose(half.instances[0].vertices, inst.vertices * 0.5, atol=1e-5)


def test_obj_groups_and_file_name_category():
    s = load_scene(fixture("chair_model.obj"))
    assert len(s) >= 3 and all(i.category == "chair" for i in s)
    assert s.triangles >= 12000


def test_all_fixtures_load():
    for name in ["kitchen_counter.glb", "fridge_body.glb"]:
        s = load_scene(fixture(name))
        assert len(s) >= 1 and s.triangles > 0


def test_furnished_fixture_room():
    s = furnished_fixture_room()
    cats = {i.category for i in s.furniture}
    assert {"chair", "sink", "refrigerator"} <= cats
    floor = s.room_frame.bbox[1, 1]
    chair = s.instances[s.index("frl_apartment_chair_05")]
    assert abs(chair.bbox[0, 1] - floor) < 1e-4


def test_ply_single_mesh_and_components(tmp_path):
    a = trimesh.creation.box(extents=(1, 1, 1))
    b = trimesh.creation.box(extents=(1, 1, 1))
    b.apply_translation((3, 0, 0))
    m = trimesh.util.concatenate([a, b])
    p = tmp_path / "two.ply"
    m.export(p)
    assert len(load_scene(p)) == 1
    split = load_scene(p, SceneConfig(split_components=True))
    assert len(split) == 2 and all(i.triangles == 12 for i in split)


def test_quads_triangulated_and_degenerates_dropped(tmp_path):
    p = tmp_path / "quad.obj"
    p.write_text("o panel\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 2 2\nf 1 2 3 4\nf 1 1 2\nf 1 2 5\n")
    s = load_scene(p)
    (inst,) = s.instances
    assert inst.triangles == 3                               # quad -> 2, degenerate (1,1,2) dropped, +1


def test_nan_vertices_name_the_node(tmp_path):
    p = tmp_path / "nan.obj"
    p.write_text("o broken_piece\nv 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n")
    with pytest.raises(SceneError, match="broken_piece"):
        load_scene(p)


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "roompainter.cli.main", *args], capture_output=True, text=True,
                          timeout=300)


def test_bad_input_errors(tmp_path):
    assert "no such file" in one_line_error(_cli("scene-info", str(tmp_path / "nope.glb")))
    (tmp_path / "x.xyz").write_text("1 2 3")
    assert "unknown format" in one_line_error(_cli("scene-info", str(tmp_path / "x.xyz")))
    (tmp_path / "empty.gltf").write_text(json.dumps({"asset": {"version": "2.0"}, "scene": 0,
                                                      "scenes": [{"nodes": [0]}], "nodes": [{"name": "root"}]}))
    assert "empty" in one_line_error(_cli("scene-info", str(tmp_path / "empty.gltf")))
    (tmp_path / "pts.ply").write_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                      "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n")
    assert "no faces" in one_line_error(_cli("scene-info", str(tmp_path / "pts.ply")))
    (tmp_path / "nan.obj").write_text("o bad_node\nv 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n")
    assert "bad_node" in one_line_error(_cli("scene-info", str(tmp_path / "nan.obj")))
    (tmp_path / "garbage.glb").write_bytes(b"not a glb at all")
    one_line_error(_cli("scene-info", str(tmp_path / "garbage.glb")))


def test_no_room_frame_is_a_warning():
    r = _cli("scene-info", str(fixture("chair.glb")))
    assert r.returncode == 0 and "no room frame" in r.stderr


def test_scene_info_json_contract():
    r = _cli("scene-info", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["up"] in ("y", "z") and len(d["bounds"]) == 2
    assert sum(i["kind"] == "room_frame" for i in d["instances"]) == 1
    for i in d["instances"]:
        assert {"name", "category", "kind", "triangles", "bbox"} <= set(i)
        assert isinstance(i["triangles"], int) and len(i["bbox"]) == 2 and len(i["bbox"][0]) == 3


def _house(tmp_path, jid_ok="model-a", jid_missing="model-b", jid_bad=None):
    house = {
        "mesh": [
            {"uid": "m1", "type": "Floor", "xyz": [0, 0, 0, 4, 0, 0, 4, 0, 3, 0, 0, 3], "faces": [0, 2, 1, 0, 3, 2]},
            {"uid": "m2", "type": "WallInner", "xyz": [0, 0, 0, 4, 0, 0, 4, 2.6, 0, 0, 2.6, 0],
             "faces": [0, 1, 2, 0, 2, 3]},
        ],
        "furniture": [{"uid": "f1", "jid": jid_ok, "title": "bed/king-size bed", "bbox": [2, 0.5, 2.1]},
                      {"uid": "f2", "jid": jid_missing, "title": "table/night table", "bbox": [0.5, 0.6, 0.4]}],
        "scene": {"room": [
            {"instanceid": "Bedroom-17", "type": "Bedroom", "children": [
                {"ref": "m1", "pos": [0, 0, 0], "rot": [0, 0, 0, 1], "scale": [1, 1, 1]},
                {"ref": "m2", "pos": [0, 0, 0], "rot": [0, 0, 0, 1], "scale": [1, 1, 1]},
                {"ref": "f1", "pos": [2, 0, 1.2], "rot": [0, 0.7071068, 0, 0.7071068], "scale": [1, 1, 1]},
                {"ref": "f2", "pos": [0.5, 0, 0.4], "rot": [0, 0, 0, 1], "scale": [1, 1, 1]}]},
            {"instanceid": "LivingRoom-3", "type": "LivingRoom", "children": []}]},
    }
    if jid_bad:
        house["furniture"].append({"uid": "f3", "jid": jid_bad, "title": "chair", "bbox": [0.4, 0.9, 0.4]})
        house["scene"]["room"][0]["children"].append({"ref": "f3", "pos": [1, 0, 1], "rot": [0, 0, 0, 1],
                                                      "scale": [1, 1, 1]})
    p = tmp_path / "house.json"
    p.write_text(json.dumps(house))
    fut = tmp_path / "future"
    (fut / jid_ok).mkdir(parents=True)
    box = trimesh.creation.box(extents=(2.0, 0.5, 2.1))
    box.apply_translation((0, 0.25, 0))
    box.export(fut / jid_ok / "raw_model.obj")
    (fut / "model_info.json").write_text(json.dumps([{"model_id": jid_ok, "category": "King-size Bed",
                                                      "super-category": "Bed"}]))
    return p, fut


def test_front3d_room(tmp_path, caplog):
    p, fut = _house(tmp_path)
    s = load_scene(p, room="Bedroom-17", future_dir=fut)
    assert s.room_frame is not None and s.room_frame.triangles == 4
    cats = sorted(i.category for i in s.furniture)
    assert cats == ["king-size bed", "night table"]
    bed = next(i for i in s.furniture if i.category == "king-size bed")
    ext = bed.bbox[1] - bed.bbox[0]
    assert abs(ext[0] - 2.1) < 1e-3 and abs(ext[2] - 2.0) < 1e-3    # rotated 90 degrees about Y
    assert np.allclose(bed.front, [1, 0, 0], atol=1e-5)
    assert any("replaced by boxes" in w for w in s.warnings)


def test_front3d_cli_cases(tmp_path):
    p, fut = _house(tmp_path)
    r = _cli("scene-info", str(p))
    line = one_line_error(r)
    assert "Bedroom-17" in line and "LivingRoom-3" in line
    assert "no room 'Kitchen-1'" in one_line_error(_cli("scene-info", str(p), "--room", "Kitchen-1"))
    r = _cli("scene-info", str(p), "--room", "Bedroom-17", "--future-dir", str(fut), "--json")
    assert r.returncode == 0, r.stderr
    assert r.stderr.count("replaced by boxes") == 1
    d = json.loads(r.stdout)
    assert {"king-size bed", "night table", "room"} == {i["category"] for i in d["instances"]}


def test_front3d_escaping_jid_rejected(tmp_path):
    p, fut = _house(tmp_path, jid_bad="../../etc")
    with pytest.raises(SceneError, match="escape"):
        load_scene(p, room="Bedroom-17", future_dir=fut)
