"""Your scene back: a painted glTF keeps the input's nodes, transforms, materials and authored UVs; an OBJ comes
back in its own frame and units."""
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
import trimesh

from roompainter.atlas import unwrap_scene
from roompainter.config import AtlasConfig, SceneConfig
from roompainter.export import export_glb, export_obj
from roompainter.render import TextureSet
from roompainter.scene import load_scene
from roompainter.scene.gltf import accessor, gltf_parts, read_gltf

TOOLS = Path(__file__).resolve().parent / "tools"


def _grid(n=12, mirror=False):
    """A bent n x n grid (vertices in cm, Z up) with clean UVs, or UVs folded onto one half (mirrored)."""
    g = np.linspace(0, 1, n + 1)
    u, v = np.meshgrid(g, g)
    uv = np.stack([u.ravel(), v.ravel()], 1)
    if mirror:
        uv[:, 0] = 0.5 - np.abs(uv[:, 0] - 0.5)
    xyz = np.stack([80 * u.ravel(), 60 * v.ravel(), 10 * np.sin(3 * u.ravel())], 1)
    q = (np.arange(n)[None, :] + (n + 1) * np.arange(n)[:, None]).ravel()
    f = np.concatenate([np.stack([q, q + 1, q + n + 2], 1), np.stack([q, q + n + 2, q + n + 1], 1)])
    return xyz, f, uv


class _Builder:
    def __init__(self):
        self.blob, self.tree = bytearray(), {"asset": {"version": "2.0"}, "bufferViews": [], "accessors": []}

    def acc(self, arr, kind, ctype=5126, target=34962):
        arr = np.ascontiguousarray(arr, np.float32 if ctype == 5126 else np.uint32)
        self.blob += b"\0" * (-len(self.blob) % 4)
        self.tree["bufferViews"].append({"buffer": 0, "byteOffset": len(self.blob), "byteLength": arr.nbytes,
                                         "target": target})
        self.blob += arr.tobytes()
        a = {"bufferView": len(self.tree["bufferViews"]) - 1, "componentType": ctype, "count": len(arr),
             "type": kind}
        if kind == "VEC3":
            a["min"], a["max"] = arr.min(0).tolist(), arr.max(0).tolist()
        self.tree["accessors"].append(a)
        return len(self.tree["accessors"]) - 1

    def prim(self, v, f, uv=None, material=None):
        p = {"attributes": {"POSITION": self.acc(v, "VEC3")}, "indices": self.acc(f.ravel(), "SCALAR", 5125, 34963)}
        if uv is not None:
            p["attributes"]["TEXCOORD_0"] = self.acc(uv, "VEC2")
        if material is not None:
            p["material"] = material
        return p

    def glb(self, path):
        from roompainter.export_gltf import _Writer
        from roompainter.scene.gltf import GltfFile

        self.tree["buffers"] = [{"byteLength": len(self.blob)}]
        w = _Writer(GltfFile(path, self.tree, [bytes(self.blob)]))
        w.tree["asset"] = {"version": "2.0", "generator": "RoomPainter tests"}
        path.write_bytes(w.glb())


def nested_glb(path: Path) -> Path:
    """A Z-up centimetre room under a root node that turns it Y up in metres: nested nodes with rotations and
    scales, a mesh two nodes share, a piece with authored UVs, a mirrored two-material piece, one without UVs,
    a camera node, and materials with a normal map, roughness, metallic and alpha mode."""
    b = _Builder()
    box = trimesh.creation.box((400, 400, 4))                  # cm, Z up
    vase = trimesh.creation.cylinder(8, 30, sections=24)
    gv, gf, guv = _grid()
    mv, mf, muv = _grid(mirror=True)
    half = len(mf) // 2
    import io

    from PIL import Image
    buf = io.BytesIO()
    Image.new("RGB", (4, 4), (128, 128, 255)).save(buf, format="PNG")     # a flat normal map
    png = buf.getvalue()
    b.blob += b"\0" * (-len(b.blob) % 4)
    b.tree["bufferViews"].append({"buffer": 0, "byteOffset": len(b.blob), "byteLength": len(png)})
    b.blob += png
    b.tree.update(
        images=[{"bufferView": len(b.tree["bufferViews"]) - 1, "mimeType": "image/png"}],
        samplers=[{}], textures=[{"source": 0, "sampler": 0}],
        materials=[{"name": "wood", "normalTexture": {"index": 0},
                    "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.4, 0.3, 0.9], "roughnessFactor": 0.7,
                                             "metallicFactor": 0.1}},
                   {"name": "metal", "alphaMode": "MASK", "alphaCutoff": 0.4,
                    "pbrMetallicRoughness": {"roughnessFactor": 0.2, "metallicFactor": 1.0}}],
        cameras=[{"type": "perspective", "perspective": {"yfov": 1.0, "znear": 0.1}}])
    b.tree["meshes"] = [
        {"name": "slab", "primitives": [b.prim(box.vertices, box.faces)]},
        {"name": "vase", "primitives": [b.prim(vase.vertices, vase.faces, material=1)]},
        {"name": "table", "primitives": [b.prim(gv, gf, guv, material=0)]},
        {"name": "mirror", "primitives": [b.prim(mv, mf[:half], muv, material=0),
                                          b.prim(mv, mf[half:], muv, material=1)]}]
    zrot = [0.0, 0.0, float(np.sin(np.pi / 12)), float(np.cos(np.pi / 12))]
    b.tree["nodes"] = [
        {"name": "Z_up_root", "rotation": [-0.7071067811865476, 0, 0, 0.7071067811865476], "scale": [0.01] * 3,
         "children": [1, 3, 4, 5, 6]},
        {"name": "table", "mesh": 2, "translation": [-50, 20, 75], "rotation": zrot, "scale": [1, 1.2, 1],
         "children": [2]},
        {"name": "vase", "mesh": 1, "translation": [30, 20, 15], "scale": [0.5, 0.5, 0.5]},
        {"name": "mirror", "mesh": 3, "translation": [60, -120, 40], "rotation": [0, 0, 0.7071068, 0.7071068]},
        {"name": "Floor", "mesh": 0, "translation": [0, 0, -2]},
        {"name": "Ceiling", "mesh": 0, "translation": [0, 0, 260]},
        {"name": "cam", "camera": 0, "translation": [0, -150, 160]}]
    b.tree["scenes"], b.tree["scene"] = [{"nodes": [0]}], 0
    b.glb(path)
    return path


def _world_triangles(path):
    """{node name: (F, 3, 3) world-space triangles} of a glTF file."""
    parts, _ = gltf_parts(read_gltf(Path(path)), str(path))
    return {p.name: p.vertices[p.faces] for p in parts}


def _painted(tmp_path, path, **atlas):
    scene = unwrap_scene(load_scene(path), AtlasConfig(cache=False, max_size=256, **atlas))
    sizes = [i.texture_size for i in scene]
    tex = TextureSet(sizes, torch.rand(sum(s * s for s in sizes), 3, generator=torch.Generator().manual_seed(0)))
    out = tmp_path / "textured.glb"
    export_glb(out, scene, tex)
    return scene, out


def test_gltf_export_keeps_nodes_transforms_uvs_and_materials(tmp_path):
    src = nested_glb(tmp_path / "nested.glb")
    scene, out = _painted(tmp_path, src)
    uvs = {i.name: i.uvs["used"] for i in scene}
    assert uvs == {"room_frame": "unwrapped", "table": "kept", "vase": "unwrapped", "mirror": "unwrapped"}, uvs
    a, b = read_gltf(src).tree, read_gltf(out).tree
    # The same node names, parents and transforms (a node's mesh may be a copy: two nodes shared one).
    strip = [{k: v for k, v in n.items() if k != "mesh"} for n in a["nodes"]]
    assert strip == [{k: v for k, v in n.items() if k != "mesh"} for n in b["nodes"]]
    assert b["nodes"][4]["mesh"] != b["nodes"][5]["mesh"] and b["cameras"] == a["cameras"]
    # Every mesh's triangles, in world space, where the input had them.
    wa, wb = _world_triangles(src), _world_triangles(out)
    assert set(wa) == set(wb)
    for name in wa:
        assert wa[name].shape == wb[name].shape and np.abs(wa[name] - wb[name]).max() < 1e-5, name
    # The kept UVs: the input's vertices, indices and TEXCOORD_0, read by the painted base colour.
    gin, gout = read_gltf(src), read_gltf(out)
    pin, pout = a["meshes"][2]["primitives"][0], b["meshes"][b["nodes"][1]["mesh"]]["primitives"][0]
    assert pout["attributes"]["POSITION"] == pin["attributes"]["POSITION"] and pout["indices"] == pin["indices"]
    mat = b["materials"][pout["material"]]
    uv_set = mat["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"]
    assert np.array_equal(accessor(gout, pout["attributes"][f"TEXCOORD_{uv_set}"]),
                          accessor(gin, pin["attributes"]["TEXCOORD_0"]))
    # Material properties carried over; only the base colour is the painting (its alpha kept).
    assert mat["normalTexture"] == {"index": 0} and mat["pbrMetallicRoughness"]["roughnessFactor"] == 0.7
    assert mat["pbrMetallicRoughness"]["baseColorFactor"] == [1.0, 1.0, 1.0, 0.9]
    # The two-material mirror keeps its two primitives and materials, sharing the instance's one texture.
    mirror = b["meshes"][b["nodes"][3]["mesh"]]["primitives"]
    mats = [b["materials"][p["material"]] for p in mirror]
    assert len(mirror) == 2 and mats[1]["alphaMode"] == "MASK"
    assert mats[1]["pbrMetallicRoughness"]["metallicFactor"] == 1
    assert len({m["pbrMetallicRoughness"]["baseColorTexture"]["index"] for m in mats}) == 1
    # Unwrapped primitives: each new vertex is an input vertex (vertex_map), with the atlas in a new TEXCOORD.
    vin = accessor(gin, a["meshes"][3]["primitives"][0]["attributes"]["POSITION"])
    vout = accessor(gout, mirror[0]["attributes"]["POSITION"])
    assert {tuple(x) for x in vout} <= {tuple(x) for x in vin}
    assert "TEXCOORD_1" in mirror[0]["attributes"]


@pytest.mark.skipif(shutil.which("node") is None, reason="the Khronos validator needs node (apt install nodejs)")
def test_exported_glb_passes_the_khronos_validator(tmp_path):
    for src in (nested_glb(tmp_path / "nested.glb"), Path(__file__).parent / "data" / "kitchen_counter.glb"):
        _, out = _painted(tmp_path, src)
        r = subprocess.run(["node", str(TOOLS / "validate_gltf.js"), str(out)], capture_output=True, text=True,
                           timeout=120)
        report = json.loads(r.stdout.strip().splitlines()[-1])
        assert report["errors"] == 0, report
        out.unlink()


def paint_nested(tmp_path: Path, steps: int = 3, *extra: str) -> tuple[Path, Path]:
    """(nested_glb, its run folder) painted with the tiny model at tiny sizes (stage 1, exported); `extra`: more
    paint arguments."""
    src = nested_glb(tmp_path / "nested.glb")
    run = tmp_path / "run"
    r = subprocess.run([sys.executable, "-m", "roompainter.cli.main", "paint", str(src), "--out", str(run),
                        "--model", "tiny", "--res", "64", "--steps", str(steps), "--no-mvrs", "--quiet",
                        "--set", "atlas.max_size=128", "--set", "render.previews=2", "--set",
                        "render.preview_res=64", *extra], capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-2000:]
    return src, run


def test_painted_nested_glb_end_to_end(tmp_path):
    """Painted with the tiny model: the run's textured.glb is the input's tree."""
    src, run = paint_nested(tmp_path)
    a, b = read_gltf(src).tree, read_gltf(run / "textured.glb").tree
    assert [n.get("name") for n in a["nodes"]] == [n.get("name") for n in b["nodes"]]
    assert [n.get("children") for n in a["nodes"]] == [n.get("children") for n in b["nodes"]]
    wa, wb = _world_triangles(src), _world_triangles(run / "textured.glb")
    assert all(np.abs(wa[k] - wb[k]).max() < 1e-5 for k in wa)
    m = json.loads((run / "metrics.json").read_text())
    assert m["uvs"]["table"]["used"] == "kept" and "overlaps" in m["uvs"]["mirror"]["why"]
    # vertex_map.npz: per unwrapped instance, the loaded vertex each exported vertex copies (OBJ order).
    vm = np.load(run / "vertex_map.npz")
    assert sorted(k.split("_", 1)[1] for k in vm.files) == ["mirror", "room_frame", "vase"]
    obj_v = sum(1 for ln in (run / "textured.obj").read_text().splitlines() if ln.startswith("v "))
    kept = next(i for i in load_scene(src).instances if i.name == "table")
    assert obj_v == sum(len(vm[k]) for k in vm.files) + len(kept.vertices)


def test_obj_comes_back_in_its_own_frame_and_units(tmp_path):
    """A Z-up centimetre OBJ, read with --up z --scale 0.01, is exported Z-up in centimetres."""
    room = trimesh.creation.box((400, 300, 250))                # cm; Z up: 250 cm tall
    room.apply_translation((0, 0, 125))
    chair = trimesh.creation.box((50, 50, 90))
    chair.apply_translation((50, 20, 45))
    src = tmp_path / "room_cm.obj"
    trimesh.Scene({"Floor": room, "chair": chair}).export(src)
    scene = unwrap_scene(load_scene(src, SceneConfig(up="z", scale=0.01)), AtlasConfig(cache=False, max_size=128))
    assert scene.up == "z" and scene.bounds[1][1] == pytest.approx(2.5, abs=1e-4)   # inside: Y up, metres
    sizes = [i.texture_size for i in scene]
    out = tmp_path / "textured.obj"
    export_obj(out, scene, TextureSet(sizes, torch.zeros(sum(s * s for s in sizes), 3)))
    v = np.array([[float(x) for x in ln.split()[1:]] for ln in out.read_text().splitlines() if ln.startswith("v ")])
    lo, hi = v.min(0), v.max(0)
    assert np.allclose(lo, [-200, -150, 0], atol=1e-3) and np.allclose(hi, [200, 150, 250], atol=1e-3)


def test_front3d_models_keep_their_uvs_and_are_listed_for_the_house(tmp_path):
    """A 3D-FUTURE model with its own atlas keeps it; front3d.json says, per painted model, its uid, jid,
    placement and texture."""
    from roompainter.export import export_front3d

    xyz, f, uv = _grid()
    bed = trimesh.Trimesh(xyz / 100, f, visual=trimesh.visual.TextureVisuals(uv=uv), process=False)
    (tmp_path / "future" / "bed-1").mkdir(parents=True)
    bed.export(tmp_path / "future" / "bed-1" / "raw_model.obj")
    house = {"mesh": [{"uid": "m1", "type": "Floor", "xyz": [0, 0, 0, 4, 0, 0, 4, 0, 3, 0, 0, 3],
                       "faces": [0, 2, 1, 0, 3, 2]},
                      {"uid": "m2", "type": "WallInner", "xyz": [0, 0, 0, 4, 0, 0, 4, 2.6, 0, 0, 2.6, 0],
                       "faces": [0, 1, 2, 0, 2, 3]}],
             "furniture": [{"uid": "f1", "jid": "bed-1", "title": "bed/double bed", "bbox": [0.8, 0.6, 0.1]}],
             "scene": {"room": [{"instanceid": "Bedroom-1", "children": [
                 {"ref": "m1"}, {"ref": "m2"},
                 {"ref": "f1", "instanceid": "furniture/7", "pos": [2, 0.3, 1], "rot": [0, 0.7071068, 0, 0.7071068],
                  "scale": [1, 1, 1]}]}]}}
    p = tmp_path / "house.json"
    p.write_text(json.dumps(house))
    scene = unwrap_scene(load_scene(p, room="Bedroom-1", future_dir=tmp_path / "future"),
                         AtlasConfig(cache=False, max_size=256))
    bed_inst = next(i for i in scene if i.category == "double bed")
    assert bed_inst.uvs["used"] == "kept" and np.allclose(bed_inst.uv, uv, atol=1e-6)
    assert export_front3d(tmp_path / "front3d.json", scene)
    d = json.loads((tmp_path / "front3d.json").read_text())
    assert d["room"] == "Bedroom-1" and d["house"] == str(p)
    model = next(m for m in d["models"] if m.get("jid") == "bed-1")
    k = scene.index(bed_inst.name)
    assert model["uid"] == "f1" and model["instanceid"] == "furniture/7" and model["pos"] == [2, 0.3, 1]
    assert model["rot"] == [0, 0.7071068, 0, 0.7071068] and model["texture"] == f"textures/{k:03d}_double_bed.png"
    assert {m["uid"] for m in d["models"] if m["instance"] == "room_frame"} == {"m1", "m2"}


def test_paint_a_whole_house_room_by_room(tmp_path):
    """`paint house.json --room all`: each room is its own run (a batch, on Ray), and house.glb holds every
    room under a node of its own."""
    box = {"uid": "f1", "jid": "none", "title": "table/desk", "bbox": [1.0, 0.8, 0.6]}
    floor = [0, 0, 0, 4, 0, 0, 4, 0, 3, 0, 0, 3]
    wall = [0, 0, 0, 4, 0, 0, 4, 2.6, 0, 0, 2.6, 0]
    house = {"mesh": [{"uid": "m1", "type": "Floor", "xyz": floor, "faces": [0, 2, 1, 0, 3, 2]},
                      {"uid": "m2", "type": "WallInner", "xyz": wall, "faces": [0, 1, 2, 0, 2, 3]}],
             "furniture": [box],
             "scene": {"room": [
                 {"instanceid": "Bedroom-1", "children": [{"ref": "m1"}, {"ref": "m2"},
                                                          {"ref": "f1", "pos": [2, 0, 1.5]}]},
                 {"instanceid": "Study-2", "children": [{"ref": "m1", "pos": [5, 0, 0]},
                                                        {"ref": "m2", "pos": [5, 0, 0]},
                                                        {"ref": "f1", "pos": [7, 0, 1.5]}]},
                 {"instanceid": "Empty-3", "children": []}]}}
    p = tmp_path / "house.json"
    p.write_text(json.dumps(house))
    out = tmp_path / "house"
    r = subprocess.run([sys.executable, "-m", "roompainter.cli.main", "paint", str(p), "--room", "all", "--out",
                        str(out), "--model", "tiny", "--res", "64", "--steps", "2", "--no-mvrs", "--quiet",
                        "--set", "atlas.max_size=128", "--set", "render.previews=2", "--set", "render.preview_res=64"],
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-2000:]
    from roompainter.files import bounded_slug

    for room in ("Bedroom-1", "Study-2"):
        m = json.loads((out / bounded_slug(room) / "metrics.json").read_text())
        assert m["nfe"] > 0 and (out / bounded_slug(room) / "front3d.json").is_file()
    assert not (out / bounded_slug("Empty-3")).exists()
    t = read_gltf(out / "house.glb").tree
    names = [n.get("name") for n in t["nodes"]]
    for room in ("Bedroom-1", "Study-2"):
        node = t["nodes"][names.index(room)]
        kids = [t["nodes"][c]["name"] for c in node.get("children", [])]
        assert kids and all(k.startswith(f"{room}/") for k in kids), kids
    # The study stands 5 m along x from the bedroom, as in the house.
    tri = _world_triangles(out / "house.glb")
    xs = {room: np.concatenate([v.reshape(-1, 3) for k, v in tri.items() if k.startswith(room)])[:, 0]
          for room in ("Bedroom-1", "Study-2")}
    assert xs["Study-2"].min() == pytest.approx(xs["Bedroom-1"].min() + 5, abs=1e-4)
