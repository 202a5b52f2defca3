"""Run by tests/test_blender.py in Blender's own Python (`pip install bpy`, in a venv of its own):

    python paint_kitchen.py ADDON_ZIP SERVER_URL SCENE_GLB OUT_DIR [SHOT_PNG]

It installs the add-on from its zip as a user would (Install from Disk), opens the scene, adds what an artist's
scene has (a modifier, a second UV layer, a camera, an object's own prompt), paints through the server with
`bpy.ops.roompainter.paint(wait=True)`, and writes OUT_DIR/report.json with what changed, and each painted
object's base colour image as raw float32 RGBA (Blender's rows: bottom first) for the test to compare.
"""
import json
import os
import sys
from pathlib import Path

import bpy

addon_zip, server, scene_glb, out = sys.argv[1], sys.argv[2], sys.argv[3], Path(sys.argv[4])
shot = sys.argv[5] if len(sys.argv) > 5 else None
out.mkdir(parents=True, exist_ok=True)

bpy.ops.wm.read_factory_settings(use_empty=True)
r = bpy.ops.extensions.package_install_files(filepath=addon_zip, repo="user_default", enable_on_install=True)
assert r == {"FINISHED"}, r
assert hasattr(bpy.ops.roompainter, "paint"), "the add-on did not register"

bpy.ops.import_scene.gltf(filepath=scene_glb)
meshes = sorted((o for o in bpy.data.objects if o.type == "MESH"), key=lambda o: o.name)
# What an artist's scene has beside the meshes: a modifier, a second UV layer, a camera in a collection of its
# own, and one object's own text.
meshes[0].modifiers.new("Bevel", "BEVEL")
meshes[1].data.uv_layers.new(name="Lightmap")
cams = bpy.data.collections.new("Cameras")
bpy.context.scene.collection.children.link(cams)
cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
cams.objects.link(cam)
meshes[1]["roompainter_prompt"] = "a pale oak shelf"


def uv_data(o):
    return {layer.name: [tuple(round(c, 6) for c in d.uv) for d in layer.data] for layer in o.data.uv_layers}


def state():
    return {o.name: {"type": o.type, "matrix": [list(row) for row in o.matrix_world],
                     "modifiers": [(m.name, m.type) for m in o.modifiers],
                     "collections": sorted(c.name for c in o.users_collection),
                     "vertices": len(o.data.vertices) if o.type == "MESH" else None,
                     "uv_layers": [layer.name for layer in o.data.uv_layers] if o.type == "MESH" else None,
                     "materials": [s.material.name if s.material else None for s in o.material_slots]}
            for o in bpy.data.objects}


before = state()
uv_before = {o.name: uv_data(o) for o in meshes}
s = bpy.context.scene.roompainter
# A server that is not there, and one that refuses the options: one line each, nothing changed. (An operator
# called from a script raises its ERROR report as a RuntimeError; from the panel, Blender shows the report.)
refusals = {}
for server_url, model in (("http://127.0.0.1:9", "tiny"), (server, "no-such-model")):
    s.server, s.model = server_url, model
    try:
        got = sorted(bpy.ops.roompainter.paint(wait=True))
        raised = ""
    except RuntimeError as e:
        got, raised = ["CANCELLED"], str(e)
    refusals[model] = {"result": got, "status": s.status, "raised": raised}
assert state() == before
s.server, s.prompt, s.model, s.steps, s.res, s.seed, s.pbr = server, "A Japanese style kitchen", "tiny", 4, 64, 3, True
s.settings = "pbr.estimator=demo; atlas.max_size=512; render.preview_res=128"
if shot:        # the README's picture: a real paint (the demo student), at its own sizes
    s.model, s.steps, s.res, s.settings = "demo-fast", 0, 0, ""
result = bpy.ops.roompainter.paint(wait=True)
after = state()
report = {"result": sorted(result), "refusals": refusals, "before": before, "after": after, "status": s.status,
          "job": s.job, "last": json.loads(bpy.context.scene.get("roompainter_last", "{}")), "objects": {}}
import numpy as np  # noqa: E402 - Blender's Python ships numpy; only the image dump needs it

for o in meshes:
    mats = [sl.material for sl in o.material_slots if sl.material is not None]
    if not mats or not mats[0].get("roompainter"):
        continue
    nt = mats[0].node_tree
    bsdf = next(n for n in nt.nodes if n.type == "BSDF_PRINCIPLED")
    tex = bsdf.inputs["Base Color"].links[0].from_node
    uvnode = tex.inputs["Vector"].links[0].from_node
    img = tex.image
    px = np.empty(img.size[0] * img.size[1] * 4, np.float32)
    img.pixels.foreach_get(px)
    px.tofile(out / f"{o.name}.rgba")
    rough = bsdf.inputs["Roughness"].links
    report["objects"][o.name] = {
        "material": mats[0].name, "image": img.name, "size": list(img.size), "packed": img.packed_file is not None,
        "uv_map": uvnode.uv_map, "roughness_linked": bool(rough),
        "metallic_linked": bool(bsdf.inputs["Metallic"].links),
        "old_uv_unchanged": all(uv_data(o).get(k) == v for k, v in uv_before[o.name].items()),
        "previous": o.get("roompainter_previous_materials")}
if shot:
    sc = bpy.context.scene
    from mathutils import Vector
    cam.location = Vector((2.2, -2.3, 1.7))
    cam.rotation_euler = (Vector((-0.17, -0.1, 0.4)) - cam.location).to_track_quat("-Z", "Y").to_euler()
    cam.data.lens = 30
    sc.camera = cam
    sc.render.engine = "BLENDER_WORKBENCH"
    sc.display.shading.color_type = "TEXTURE"
    sc.display.shading.light = "STUDIO"
    sc.render.resolution_x, sc.render.resolution_y = 960, 540
    sc.render.filepath = shot
    bpy.ops.render.render(write_still=True)
# Restoring puts the user's own materials back.
bpy.ops.roompainter.restore()
report["restored"] = {o.name: [s.material.name if s.material else None for s in o.material_slots] for o in meshes}
(out / "report.json").write_text(json.dumps(report, indent=1))
print("report written", flush=True)
# bpy 4.2 as a module can crash while the interpreter tears Blender down (after everything above is written);
# leave without the teardown, as Blender itself does when a script run with --python ends.
os._exit(0)
