"""Hostile and careless scene files (issue #51): a table of cases, each built here in code, each ending in a
one-line error with a non-zero exit and nothing in --out, or in a correct result; a private canary file beside a
hostile .gltf that no output may ever hold, with a swap of a file for a link between load and export."""
from __future__ import annotations

import io
import json
import os
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh
from PIL import Image

from conftest import FIXTURES, one_line_error

SMALL = ["--model", "tiny", "--res", "64", "--steps", "2", "--quiet", "--set", "atlas.max_size=128",
         "--set", "atlas.texels_per_metre=32", "--set", "render.preview_res=64", "--set", "render.previews=2"]
CANARY = "CANARY-7f3a9c1e-PRIVATE"


def cli(*args, timeout=300):
    return subprocess.run([sys.executable, "-m", "roompainter.cli.main", *args], capture_output=True, text=True,
                          timeout=timeout)


def png(color=(200, 40, 40), size=8) -> bytes:
    buf = io.BytesIO()
    Image.new("RGB", (size, size), color).save(buf, format="PNG")
    return buf.getvalue()


class Room:
    """A small glTF room built in code: walls and floor (an inward box), a textured double bed with a
    baseColorFactor, and a night table with vertex colours; its buffer lives in room.bin beside room.gltf and
    its image in wood.png. A case edits `tree` (or the files) before `write()`."""

    def __init__(self, folder: Path):
        self.folder = folder
        folder.mkdir(parents=True, exist_ok=True)
        self.blob = bytearray()
        self.tree = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 1, 2]}], "nodes": [],
                     "meshes": [], "accessors": [], "bufferViews": [], "buffers": [{"uri": "room.bin"}],
                     "materials": [{"name": "wood", "pbrMetallicRoughness": {
                         "baseColorFactor": [0.8, 0.7, 0.6, 1.0], "baseColorTexture": {"index": 0}}}],
                     "textures": [{"source": 0}], "images": [{"uri": "wood.png"}]}
        room = trimesh.creation.box(extents=(4.0, 2.6, 4.0))
        room.apply_translation((0, 1.3, 0))
        room.invert()
        bed = trimesh.creation.box(extents=(1.6, 0.5, 2.0))
        bed.apply_translation((0, 0.25, 0))
        table = trimesh.creation.box(extents=(0.5, 0.6, 0.4))
        table.apply_translation((1.4, 0.3, -1.2))
        for name, mesh, extra in (("walls", room, {}), ("double_bed", bed, {"material": 0, "uv": True}),
                                  ("night_table", table, {"color": True})):
            v = np.asarray(mesh.vertices, np.float32)
            prim = {"attributes": {"POSITION": self.acc(v, "VEC3", bounds=True)},
                    "indices": self.acc(np.asarray(mesh.faces, np.uint32).ravel(), "SCALAR", 5125)}
            if extra.get("uv"):
                prim["attributes"]["TEXCOORD_0"] = self.acc((v[:, [0, 2]] - v[:, [0, 2]].min(0)) / 2.0, "VEC2")
            if extra.get("color"):
                prim["attributes"]["COLOR_0"] = self.acc(np.full((len(v), 4), 0.5, np.float32), "VEC4")
            if "material" in extra:
                prim["material"] = extra["material"]
            self.tree["meshes"].append({"primitives": [prim]})
            self.tree["nodes"].append({"name": name, "mesh": len(self.tree["meshes"]) - 1})
        (folder / "wood.png").write_bytes(png())

    def acc(self, arr: np.ndarray, kind: str, ctype: int = 5126, bounds: bool = False) -> int:
        while len(self.blob) % 4:
            self.blob += b"\0"
        data = np.ascontiguousarray(arr).tobytes()
        self.tree["bufferViews"].append({"buffer": 0, "byteOffset": len(self.blob), "byteLength": len(data)})
        self.blob += data
        a = {"bufferView": len(self.tree["bufferViews"]) - 1, "componentType": ctype, "count": int(len(arr)),
             "type": kind}
        if bounds:
            a["min"], a["max"] = [float(x) for x in arr.min(0)], [float(x) for x in arr.max(0)]
        self.tree["accessors"].append(a)
        return len(self.tree["accessors"]) - 1

    def write(self, text: str | None = None) -> str:
        self.tree["buffers"][0]["byteLength"] = len(self.blob)
        if not (self.folder / "room.bin").is_fifo():
            (self.folder / "room.bin").write_bytes(bytes(self.blob))
        p = self.folder / "room.gltf"
        p.write_text(text if text is not None else json.dumps(self.tree))
        return str(p)


def gltf(edit=None, files=None):
    """A case builder: the room with `edit(tree)` applied and `files(folder)` run, written; returns argv."""
    def build(t: Path):
        r = Room(t / "scene")
        if edit:
            edit(r.tree)
        if files:
            files(r.folder)
        return r.write()
    return build


def _deep(n):
    v = {}
    for _ in range(n):
        v = {"a": v}
    return v


def _set(path, value):
    """An edit that sets tree[path...] = value (path: keys and indices)."""
    def edit(tree):
        d = tree
        for k in path[:-1]:
            d = d[k]
        d[path[-1]] = value
    return edit


def _both(*edits):
    def edit(tree):
        for e in edits:
            e(tree)
    return edit


def _short(attr):
    """The attribute `attr` of the bed (mesh 1) or night table (mesh 2) with one value fewer than POSITION."""
    def edit(tree):
        mesh = 1 if attr == "TEXCOORD_0" else 2
        a = tree["accessors"][tree["meshes"][mesh]["primitives"][0]["attributes"][attr]]
        a["count"] -= 1
    return edit


def _sparse(ctype, index_bytes):
    """A sparse substitution on the walls' POSITION accessor whose indices are `index_bytes` of `ctype`."""
    def edit(tree):
        tree["buffers"].append({"byteLength": 16, "uri": "data:application/octet-stream;base64,"
                                + __import__("base64").b64encode(index_bytes + bytes(16 - len(index_bytes))).decode()})
        tree["bufferViews"] += [{"buffer": 1, "byteLength": 4}, {"buffer": 1, "byteOffset": 4, "byteLength": 12}]
        n = len(tree["bufferViews"])
        tree["accessors"][0]["sparse"] = {"count": 1, "indices": {"bufferView": n - 2, "componentType": ctype},
                                          "values": {"bufferView": n - 1}}
    return edit


def _fifo(name):
    def files(folder):
        p = folder / name
        if p.exists():
            p.unlink()
        os.mkfifo(p)
    return files


def _unbacked(count):
    """A node whose mesh's POSITION has no bufferView: `count` zero vertices, by the spec."""
    def edit(tree):
        tree["accessors"].append({"componentType": 5126, "count": count, "type": "VEC3"})
        tree["meshes"].append({"primitives": [{"attributes": {"POSITION": len(tree["accessors"]) - 1}}]})
        tree["nodes"].append({"name": "ghost", "mesh": len(tree["meshes"]) - 1})
        tree["scenes"][0]["nodes"].append(len(tree["nodes"]) - 1)
    return edit


def _obj_with(mtl_fifo=False, tex_fifo=False):
    def build(t: Path):
        d = t / "scene"
        d.mkdir()
        (d / "room.obj").write_text("mtllib room.mtl\no walls\nv 0 0 0\nv 4 0 0\nv 4 0 4\nusemtl a\nf 1 2 3\n")
        if mtl_fifo:
            os.mkfifo(d / "room.mtl")
        else:
            (d / "room.mtl").write_text("newmtl a\nmap_Kd tex.png\n")
            os.mkfifo(d / "tex.png") if tex_fifo else (d / "tex.png").write_bytes(png())
        return str(d / "room.obj")
    return build


# (id, builder(tmp) -> scene path, the words the one error line must hold). Each runs `scene-info` and
# `paint --dry-run`: both must refuse in one line, before any painting, and leave --out empty.
REFUSED = [
    ("base-color-factor-3", gltf(_set(["materials", 0, "pbrMetallicRoughness", "baseColorFactor"], [1, 1, 1])),
     "baseColorFactor"),
    ("material-out-of-range", gltf(_set(["meshes", 1, "primitives", 0, "material"], 7)), "material"),
    ("unused-view-missing-buffer", gltf(lambda t: t["bufferViews"].append({"buffer": 3, "byteLength": 4})),
     "bufferViews[8]"),
    ("color-shorter-than-position", gltf(_short("COLOR_0")), "COLOR_0"),
    ("texcoord-shorter-than-position", gltf(_short("TEXCOORD_0")), "TEXCOORD_0"),
    ("image-data-uri-without-comma", gltf(_set(["images", 0, "uri"], "data:image/png;base64")), "images[0]"),
    ("image-uri-empty", gltf(_set(["images", 0, "uri"], "")), "images[0]"),
    ("image-not-an-image", gltf(files=lambda d: (d / "wood.png").write_text("just text")), "images[0]"),
    ("image-jpeg-claims-png", gltf(_set(["images", 0, "mimeType"], "image/png"),
                                   lambda d: Image.new("RGB", (8, 8)).save(d / "wood.png", format="JPEG")), "claims"),
    ("extras-700-deep", gltf(_set(["materials", 0, "extras"], _deep(700))), "nested"),
    ("json-20000-deep", lambda t: Room(t / "s").write('{"asset": ' * 20000 + "1" + "}" * 20000), "nested"),
    ("nul-in-uri", gltf(_set(["images", 0, "uri"], "wood%00.png")), "images[0]"),
    ("extensions-required-5", gltf(_set(["extensionsRequired"], 5)), "extensionsRequired"),
    ("extensions-used-object", gltf(_set(["extensionsUsed"], [{}])), "extensionsUsed"),
    ("unknown-required-extension", gltf(_set(["extensionsRequired"], ["EXT_made_up"])), "EXT_made_up"),
    ("stride-below-element", gltf(_set(["bufferViews", 0, "byteStride"], 4)), "byteStride"),
    ("stride-negative", gltf(_set(["bufferViews", 0, "byteStride"], -12)), "byteStride"),
    ("sparse-signed-indices", gltf(_sparse(5122, struct.pack("<h", -1))), "sparse"),
    ("sparse-index-past-count", gltf(_sparse(5125, struct.pack("<I", 10_000))), "sparse"),
    ("invalid-mode", gltf(_set(["meshes", 0, "primitives", 0, "mode"], 9)), "mode"),
    ("node-cycle-no-roots", gltf(_both(lambda t: t.pop("scenes"), lambda t: t.pop("scene"),
                                       _set(["nodes", 0, "children"], [1]), _set(["nodes", 1, "children"], [0]))),
     "cycle"),
    ("unbacked-count-2-28", gltf(_unbacked(1 << 28)), "limit"),
    ("fifo-buffer", gltf(files=_fifo("room.bin")), "not a regular file"),
    ("fifo-image", gltf(files=_fifo("wood.png")), "not a regular file"),
    ("fifo-mtl", _obj_with(mtl_fifo=True), "not a regular file"),
    ("fifo-obj-texture", _obj_with(tex_fifo=True), "not a regular file"),
]


@pytest.mark.parametrize("case, build, words", REFUSED, ids=[c[0] for c in REFUSED])
def test_a_hostile_scene_is_one_line_before_painting(tmp_path, case, build, words):
    scene = build(tmp_path)
    one_line_error(cli("scene-info", scene, timeout=120), words)
    out = tmp_path / "run"
    one_line_error(cli("paint", scene, "--dry-run", "--out", str(out), *SMALL, timeout=120), words)
    assert not out.exists() or not any(out.iterdir())


def test_texels_per_metre_1e308_is_one_line(tmp_path):
    one_line_error(cli("scene-info", "--set", "atlas.texels_per_metre=1e308"), "atlas.texels_per_metre")


def test_a_5_kb_file_declaring_huge_accessors_stays_under_1_gb(tmp_path):
    """Values without a bufferView (zeros, as the spec says) up to gltf.MAX_UNBACKED_VALUES pass, any more are
    refused; so the most a 5 KB file can make scene-info allocate stays far below 1 GB."""
    from roompainter.scene.gltf import MAX_UNBACKED_VALUES

    scene = gltf(_unbacked(MAX_UNBACKED_VALUES // 3))(tmp_path)
    assert os.path.getsize(scene) + os.path.getsize(Path(scene).parent / "room.bin") < 5000
    code = ("import resource, subprocess, sys; r = subprocess.run(sys.argv[1:]); "
            "print(r.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    r = subprocess.run([sys.executable, "-c", code, sys.executable, "-m", "roompainter.cli.main", "scene-info",
                        scene], capture_output=True, text=True, timeout=300)
    rc, kb = map(int, r.stdout.split()[-2:])
    assert "Traceback" not in r.stderr, r.stderr[-2000:]
    assert rc == 0 or len(r.stderr.strip().splitlines()) == 1, r.stderr[-2000:]
    assert kb < 1 << 20, f"scene-info peaked at {kb / 1024:.0f} MB"


def test_a_zero_scale_node_is_left_out_with_a_warning(tmp_path):
    scene = gltf(_set(["nodes", 2, "scale"], [0, 0, 0]))(tmp_path)
    r = cli("scene-info", scene, "--json")
    assert r.returncode == 0, r.stderr
    names = [i["name"] for i in json.loads(r.stdout)["instances"]]
    assert "night_table" not in names and "double_bed" in names
    assert "zero scale" in r.stderr and "night_table" in r.stderr


def _tree_bytes(folder: Path) -> bytes:
    return b"".join(p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file() and not p.is_symlink())


def test_no_output_holds_a_private_file_the_scene_names_but_does_not_use(tmp_path):
    """An unused image and an unused buffer that name private files beside the scene, and a used image swapped
    for a link to a private file between load and export: no file of the run holds the canary, and the GLB's
    image is the bytes the loader checked."""
    def files(d):
        (d / ".ssh").mkdir()
        (d / ".ssh" / "id_rsa").write_text(f"-----BEGIN KEY----- {CANARY}")
        (d / "notes").mkdir()
        (d / "notes" / "tax.txt").write_text(f"income {CANARY}")

    def edit(t):
        t["images"].append({"uri": ".ssh/id_rsa", "mimeType": "image/png"})
        t["textures"].append({"source": 1})            # a texture no material uses

    scene = gltf(edit, files)(tmp_path)
    tree = json.loads(Path(scene).read_text())
    tree["buffers"].append({"byteLength": 24, "uri": "notes/tax.txt"})
    Path(scene).write_text(json.dumps(tree))
    out = tmp_path / "run"
    r = cli("paint", scene, "--out", str(out), *SMALL)
    assert r.returncode == 0, r.stderr[-2000:]
    assert CANARY.encode() not in _tree_bytes(out)

    # The swap, between load and export, in one process.
    from roompainter.config import Config
    from roompainter.export_gltf import export_like_source
    from roompainter.scene.gltf import read_gltf
    from roompainter.scene.load import load_scene

    scene_obj = load_scene(scene, Config().scene)
    wood = Path(scene).parent / "wood.png"
    checked = wood.read_bytes()
    wood.unlink()
    os.symlink(Path(scene).parent / "notes" / "tax.txt", wood)
    glb = tmp_path / "swapped.glb"
    assert export_like_source(glb, scene_obj, [None] * len(scene_obj.instances))
    data = glb.read_bytes()
    assert CANARY.encode() not in data
    g = read_gltf(glb)
    assert len(g.tree["images"]) == 1 and len(g.tree["textures"]) == 1
    bv = g.tree["bufferViews"][g.tree["images"][0]["bufferView"]]
    assert g.buffers[0][bv.get("byteOffset", 0):bv.get("byteOffset", 0) + bv["byteLength"]] == checked


def _obj_room(t: Path, usemtl: bool) -> str:
    """An OBJ room: named walls, floor, a bed (two materials inside one object when `usemtl`) and a nightstand."""
    lines, n = [], 0
    pieces = [("walls", (4, 2.6, 4), (0, 1.3, 0), True), ("floor", (4, 0.02, 4), (0, -0.01, 0), False),
              ("double_bed", (1.6, 0.5, 2.0), (0, 0.25, 0), False), ("nightstand", (0.5, 0.6, 0.4), (1.4, 0.3, -1.2),
                                                                       False)]
    if usemtl:
        lines.append("mtllib room.mtl")
        (t / "room.mtl").write_text("newmtl a\nKd 1 0 0\nnewmtl b\nKd 0 1 0\n")
    for name, ext, at, inward in pieces:
        box = trimesh.creation.box(extents=ext)
        box.apply_translation(at)
        if inward:
            box.invert()
        lines.append(f"o {name}")
        lines += [f"v {a:.4f} {b:.4f} {c:.4f}" for a, b, c in box.vertices]
        for k, (a, b, c) in enumerate(box.faces):
            if usemtl and k in (0, len(box.faces) // 2):
                lines.append(f"usemtl {'ab'[k > 0]}")
            lines.append(f"f {a + 1 + n} {b + 1 + n} {c + 1 + n}")
        n += len(box.vertices)
    p = t / ("room_mtl.obj" if usemtl else "room.obj")
    p.write_text("\n".join(lines) + "\n")
    return str(p)


@pytest.mark.parametrize("usemtl", [False, True])
def test_obj_objects_become_named_instances_and_the_room_frame_is_found(tmp_path, usemtl):
    r = cli("scene-info", _obj_room(tmp_path, usemtl), "--json")
    assert r.returncode == 0, r.stderr
    inst = json.loads(r.stdout)["instances"]
    frame = [i for i in inst if i["kind"] == "room_frame"]
    furniture = sorted(i["name"] for i in inst if i["kind"] != "room_frame")
    assert len(frame) == 1 and frame[0]["triangles"] == 24, inst       # walls and floor, 12 triangles each
    assert furniture == ["double_bed", "nightstand"], inst
    assert "no room frame" not in r.stderr


def test_the_fixture_glb_still_paints_back_as_its_own_file(tmp_path):
    out = tmp_path / "run"
    r = cli("paint", str(FIXTURES / "chair.glb"), "--out", str(out), *SMALL)
    assert r.returncode == 0, r.stderr[-2000:]
    from roompainter.scene.gltf import read_gltf
    src, t = read_gltf(FIXTURES / "chair.glb").tree, read_gltf(out / "textured.glb").tree
    assert t["asset"]["generator"] == "RoomPainter"
    assert [n.get("name") for n in t["nodes"]] == [n.get("name") for n in src["nodes"]]   # the user's own tree
    assert any(m.get("extras", {}).get("roompainter_instance") == 0 for m in t["materials"])


def _pbr_folder(t: Path, damage: str) -> str:
    """The shipped demo estimator copied, then damaged."""
    import shutil

    from roompainter.intrinsics.estimators import DEMO_FOLDER

    d = t / "pbr"
    shutil.copytree(DEMO_FOLDER, d)
    if damage == "corrupt-safetensors":
        (d / "model.safetensors").write_bytes(b"\x10\x00\x00\x00\x00\x00\x00\x00{not a header}")
    elif damage == "no-weights":
        (d / "model.safetensors").unlink()
    elif damage == "meta-not-json":
        (d / "roompainter.json").write_text("{widths: ")
    return str(d)


@pytest.mark.parametrize("damage", ["corrupt-safetensors", "no-weights", "meta-not-json"])
def test_a_damaged_pbr_folder_is_refused_when_the_run_is_planned(tmp_path, damage):
    out = tmp_path / "run"
    for extra in (["--dry-run"], []):
        one_line_error(cli("paint", "--pbr", _pbr_folder(tmp_path / damage / str(len(extra)), damage), "--out",
                           str(out), *SMALL, *extra), "damaged PBR estimator")
        assert not out.exists() or not any(out.iterdir())


ESC_ID = "Kids\x1b[31mRoom-9"
LONG_ID = "Library-" + "x" * 300


def front_house(t: Path) -> tuple[str, str]:
    """A 3D-FRONT house in the dataset's own forms: a nested `bbox`, numeric and missing room ids, a repeated
    id, an id that looks like a path, a 300-character id, an id with an ANSI escape, furniture without models,
    an unreadable model, and a room whose children all refer to nothing. Returns (house, models folder)."""
    meshes, rooms = [], []

    def room(rid, r, furniture=("bed",)):
        x = 5.0 * r
        for uid, xyz, kind in ((f"floor{r}", [x, 0, 0, x + 4, 0, 0, x + 4, 0, 4, x, 0, 4], "Floor"),
                               (f"wall{r}", [x, 0, 0, x + 4, 0, 0, x + 4, 2.6, 0, x, 2.6, 0], "WallInner")):
            meshes.append({"uid": uid, "type": kind, "xyz": xyz, "faces": [0, 2, 1, 0, 3, 2]})
        kids = [{"ref": f"floor{r}"}, {"ref": f"wall{r}"}]
        kids += [{"ref": f, "instanceid": f"{f}{r}", "pos": [x + 1 + i, 0, 2]} for i, f in enumerate(furniture)]
        rooms.append({**({} if rid is None else {"instanceid": rid}), "type": "Bedroom", "children": kids})

    room("Bedroom-1", 0, ("bed", "nested"))
    room("Bedroom-1", 1, ("broken",))                         # the same id again
    room(17, 2)                                               # a numeric id
    room(None, 3)                                             # no id
    room("../x", 4)
    room(LONG_ID, 5)
    room(ESC_ID, 6)
    rooms.append({"instanceid": "Ghost-1", "children": [{"ref": "nothing-here"}, {"ref": "nor-here"}]})
    furniture = [{"uid": "bed", "jid": "no-model", "title": "bed/double bed", "size": [1.6, 0.5, 2.0]},
                 {"uid": "nested", "jid": "n1", "title": "cabinet/storage", "bbox": [[0.65, 0.89, 0.302]]},
                 {"uid": "broken", "jid": "b1", "title": "chair/armchair", "size": [0.6, 0.9, 0.6]}]
    house = t / "house.json"
    house.write_text(json.dumps({"mesh": meshes, "furniture": furniture, "scene": {"room": rooms}}))
    fut = t / "future"
    (fut / "b1").mkdir(parents=True)
    (fut / "b1" / "raw_model.obj").write_bytes(b"garbage\x00\xff")
    return str(house), str(fut)


PLANNED = ["Bedroom-1", "Bedroom-1-2", "17", "room3", "../x", LONG_ID, "Kids\\x1b[31mRoom-9"]


def test_room_all_plans_every_room_of_a_house_in_the_datasets_forms(tmp_path):
    house, fut = front_house(tmp_path)
    loud = [a for a in SMALL if a != "--quiet"]              # the left-out room is a warning
    r = cli("paint", house, "--room", "all", "--future-dir", fut, "--dry-run", "--json", "--out", str(tmp_path / "o"),
            *loud)
    assert r.returncode == 0, r.stderr[-2000:]
    plans = json.loads(r.stdout)
    assert [p["room"] for p in plans] == PLANNED
    folders = [p["folder"] for p in plans]
    assert len(set(folders)) == len(folders) and all(len(f) <= 60 and not f.startswith(".") and "/" not in f
                                                       for f in folders), folders
    assert "Ghost-1" in r.stderr and "left out" in r.stderr
    assert "\x1b" not in r.stdout + r.stderr
    for name in ("17", "room3"):                            # stand-in names that --room takes
        one = cli("scene-info", house, "--room", name, "--json")
        assert one.returncode == 0, one.stderr
    info = json.loads(cli("scene-info", house, "--room", "Bedroom-1", "--future-dir", fut, "--json").stdout)
    box = next(i for i in info["instances"] if i["name"] == "storage")
    assert np.allclose(np.subtract(box["bbox"][1], box["bbox"][0]), [0.65, 0.89, 0.302], atol=1e-3)
    second = cli("scene-info", house, "--room", "Bedroom-1-2", "--future-dir", fut)
    assert second.returncode == 0 and "unreadable furniture model" in second.stderr and "armchair" in second.stderr


def test_room_all_paints_every_room_once_and_keeps_the_houses_ids(tmp_path):
    house, fut = front_house(tmp_path)
    out = tmp_path / "house"
    r = cli("paint", house, "--room", "all", "--future-dir", fut, "--out", str(out), "--no-mvrs", *SMALL,
            timeout=1500)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "\x1b" not in r.stdout + r.stderr
    from roompainter.files import bounded_slug
    from roompainter.scene.gltf import read_gltf

    ids = ["Bedroom-1", "Bedroom-1", 17, None, "../x", LONG_ID, ESC_ID]
    for name, raw, index in zip(PLANNED, ids, [0, 1, 2, 3, 4, 5, 6]):
        rec = json.loads((out / bounded_slug(name) / "front3d.json").read_text())
        assert rec["room"] == name and rec["instanceid"] == raw and rec["index"] == index
    assert not (tmp_path / "x").exists() and not list(out.glob("*/../x"))
    names = [n.get("name") for n in read_gltf(out / "house.glb").tree["nodes"]]
    assert all(names.count(name) == 1 for name in PLANNED), names       # each room once, none twice


def test_a_furniture_model_that_is_a_pipe_becomes_a_box_with_a_warning(tmp_path):
    house, fut = front_house(tmp_path)
    model = Path(fut) / "b1" / "raw_model.obj"
    model.unlink()
    os.mkfifo(model)
    r = cli("scene-info", house, "--room", "Bedroom-1-2", "--future-dir", fut, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "unreadable furniture model" in r.stderr and "not a regular file" in r.stderr


def test_a_damaged_marigold_folder_is_refused_before_it_loads(tmp_path):
    from roompainter.errors import ModelError
    from roompainter.intrinsics.estimators import check_folder

    d = tmp_path / "marigold"
    (d / "unet").mkdir(parents=True)
    (d / "model_index.json").write_text(json.dumps({"_class_name": "MarigoldIntrinsicsPipeline",
                                                    "unet": ["diffusers", "UNet2DConditionModel"],
                                                    "scheduler": ["diffusers", "DDIMScheduler"]}))
    (d / "unet" / "config.json").write_text("{}")
    (d / "unet" / "diffusion_pytorch_model.bin").write_bytes(b"pickle")
    with pytest.raises(ModelError, match="unet has no weights"):
        check_folder(d)
    (d / "unet" / "diffusion_pytorch_model.safetensors").write_bytes(b"\x10" + bytes(7) + b"{broken")
    with pytest.raises(ModelError, match="damaged PBR estimator"):
        check_folder(d)
    (d / "model_index.json").write_text("{not json")
    with pytest.raises(ModelError, match="damaged PBR estimator"):
        check_folder(d)
