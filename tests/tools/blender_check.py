"""Blender's view of a RoomPainter GLB: run with Blender's Python (`pip install bpy`, ~370 MB; not part of CI).

    python tests/tools/blender_check.py runs/x/textured.glb [source.glb]

Imports the GLB with Blender's glTF importer and prints one JSON object: per mesh object its name, parent, world
matrix, vertex count, and per material slot whether the Principled BSDF's Base Color is linked to an image
texture, whether a normal map is linked, and its roughness and metallic inputs (a value, or "linked" to a map).
With a source GLB, also the objects whose world matrix differs from the source's by more than 1e-5.
"""
import json
import sys

import bpy


def objects(path):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=path)
    out = {}
    for o in bpy.data.objects:
        row = {"type": o.type, "parent": o.parent.name if o.parent else None,
               "world": [list(r) for r in o.matrix_world]}
        if o.type == "MESH":
            row["vertices"] = len(o.data.vertices)
            row["materials"] = []
            for slot in o.material_slots:
                m = slot.material
                bsdf = next((n for n in m.node_tree.nodes if n.type == "BSDF_PRINCIPLED"), None) if m else None

                def inp(name):
                    s = bsdf.inputs.get(name) if bsdf else None
                    return None if s is None else ("linked" if s.is_linked else round(float(s.default_value), 4))

                base = bsdf.inputs.get("Base Color") if bsdf else None
                row["materials"].append({
                    "name": m.name if m else None,
                    "base_color_image": bool(base and base.is_linked and base.links[0].from_node.type == "TEX_IMAGE"),
                    "normal_map": bool(bsdf and bsdf.inputs["Normal"].is_linked),
                    "roughness": inp("Roughness"), "metallic": inp("Metallic")})
        out[o.name] = row
    return out


got = objects(sys.argv[1])
report = {"objects": got}
if len(sys.argv) > 2:
    src = objects(sys.argv[2])
    report["world_differs"] = [n for n, r in src.items() if n in got and max(
        abs(a - b) for ra, rb in zip(r["world"], got[n]["world"]) for a, b in zip(ra, rb)) > 1e-5]
    report["missing"] = [n for n in src if n not in got]
print(json.dumps(report))
