"""RoomPainter for Blender: paint the open scene (or a collection) through a RoomPainter job server.

A thin client, on the standard library alone: torch and the models stay with the server (`roompainter serve
--jobs`), which may be another machine. The sidebar's RoomPainter tab (3D view, N) holds the settings; scripts
set `bpy.context.scene.roompainter` and call `bpy.ops.roompainter.paint(wait=True)`, which blocks until the
job ends. The painted maps go on the user's own objects, matched by name (apply.py).
"""
from __future__ import annotations

import json
import tempfile
import threading
import time
from pathlib import Path

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, IntProperty, PointerProperty, StringProperty

from . import apply as painting
from .client import Client, ServerError

# The custom property that gives an object its own stage-2 text (RoomPainter's instance prompt).
PROMPT_PROPERTY = "roompainter_prompt"
POLL_S = 1.0


class RoomPainterSettings(bpy.types.PropertyGroup):
    server: StringProperty(name="Server", default="http://127.0.0.1:8000",
                           description="The RoomPainter job server (roompainter serve --jobs)")
    token: StringProperty(name="Token", default="", subtype="PASSWORD",
                          description="The server's --token, where it has one")
    prompt: StringProperty(name="Prompt", default="A Chinese style bedroom",
                           description="What the whole room looks like")
    model: StringProperty(name="Model", default="auto",
                          description="auto, demo, demo-fast, tiny, sdxl, sdxl-fast, ... (as paint --model)")
    steps: IntProperty(name="Steps", default=0, min=0, description="Sampling steps (0: the model's default)")
    res: IntProperty(name="Resolution", default=0, min=0, description="View resolution (0: the model's own)")
    seed: IntProperty(name="Seed", default=0, min=0)
    pbr: BoolProperty(name="PBR maps", default=True, description="Also estimate roughness and metallic maps")
    settings: StringProperty(name="Settings", default="",
                             description="More config keys, KEY=VALUE separated by ';' (as paint --set)")
    target: EnumProperty(name="Paint", items=[("SCENE", "The scene", "Every visible mesh object"),
                                              ("COLLECTION", "The collection", "The active collection's objects")],
                         default="SCENE")
    job: StringProperty(name="Job", default="")
    status: StringProperty(name="Status", default="")
    progress: FloatProperty(name="Progress", default=0.0, min=0.0, max=1.0, subtype="FACTOR")


def _targets(context) -> list:
    s = context.scene.roompainter
    if s.target == "COLLECTION":
        objs = context.view_layer.active_layer_collection.collection.all_objects
    else:
        objs = context.view_layer.objects
    return [o for o in objs if o.type == "MESH" and o.visible_get()]


def options(context, objects) -> dict:
    """The job's options (the server's `options` JSON) from the settings and the objects' own prompts."""
    s = context.scene.roompainter
    out = {"prompt": s.prompt, "pbr": bool(s.pbr)}
    if s.model.strip():
        out["model"] = s.model.strip()
    for key in ("steps", "res", "seed"):
        if getattr(s, key) > 0 or key == "seed":
            out[key] = int(getattr(s, key))
    extra = [item.strip() for item in s.settings.split(";") if item.strip()]
    if extra:
        out["set"] = extra
    own = {o.name: str(o[PROMPT_PROPERTY]) for o in objects if str(o.get(PROMPT_PROPERTY, "")).strip()}
    if own:
        out["instance_prompts"] = own
    return out


def export_scene(context, objects, path: Path) -> None:
    """The objects as one GLB (Y up, the objects' own meshes, modifiers not applied: the maps go back onto the
    meshes as they are), the user's selection restored afterwards."""
    selected = [o for o in context.view_layer.objects if o.select_get()]
    active = context.view_layer.objects.active
    try:
        for o in context.view_layer.objects:
            o.select_set(o in objects)
        bpy.ops.export_scene.gltf(filepath=str(path), export_format="GLB", use_selection=True, export_yup=True,
                                  export_apply=False, export_materials="PLACEHOLDER", export_cameras=False,
                                  export_lights=False, export_extras=False, export_animations=False)
    finally:
        for o in context.view_layer.objects:
            o.select_set(o in selected)
        context.view_layer.objects.active = active


def _progress(st: dict) -> tuple[float, str]:
    """The share done and one line for the panel, from a job's status."""
    stage, state = st.get("stage"), st.get("state")
    n, k = st.get("instances") or 0, st.get("instances_done") or 0
    step, steps = st.get("step"), st.get("steps")
    frac = (step / steps) if step and steps else 0.0
    if state == "done":
        return 1.0, "done"
    if state in ("failed", "cancelled") or stage is None:
        return 0.0, st.get("error") or state or ""
    share = {"stage 1": 0.4 * frac, "stage 2": 0.4 + 0.5 * ((k + frac) / n if n else 0.0), "pbr": 0.9,
             "exports": 0.95, "done": 1.0}.get(stage, 0.0)
    return share, st.get("message") or stage


class _Job:
    """One paint's talk with the server, run off Blender's main thread (modal) or on it (wait=True)."""

    def __init__(self, client: Client, scene: Path, opts: dict, workdir: Path):
        self.client, self.scene, self.opts, self.workdir = client, scene, opts, workdir
        self.status: dict = {}
        self.result: Path | None = None
        self.error: str | None = None
        self.done = threading.Event()
        self.cancelled = False

    def run(self) -> None:
        try:
            job = self.client.submit(self.scene, self.opts)
            self.status = {"id": job["id"], "state": "queued"}
            while not self.cancelled:
                self.status = self.client.status(job["id"])
                if self.status["state"] in ("done", "failed", "cancelled"):
                    break
                time.sleep(POLL_S)
            if self.status.get("state") == "done":
                self.result = self.client.download(self.status["result_url"], self.workdir / "painted.glb")
            elif self.status.get("state") == "failed":
                self.error = f"RoomPainter job {job['id']} failed: {self.status.get('error') or 'no reason given'}"
            else:
                self.error = f"RoomPainter job {job['id']} was cancelled"
        except ServerError as e:
            self.error = str(e)
        except Exception as e:  # noqa: BLE001 - the user sees one line, never a traceback
            self.error = f"RoomPainter: {type(e).__name__}: {e}"
        finally:
            self.done.set()


class ROOMPAINTER_OT_paint(bpy.types.Operator):
    """Paint the scene (or the active collection) through the RoomPainter server"""

    bl_idname = "roompainter.paint"
    bl_label = "Paint with RoomPainter"
    bl_options = {"REGISTER", "UNDO"}

    wait: BoolProperty(name="Wait", default=False, options={"SKIP_SAVE"},
                       description="Block until the job ends (for scripts)")

    def _start(self, context) -> bool:
        s = context.scene.roompainter
        self.objects = _targets(context)
        if not self.objects:
            self.report({"ERROR"}, "RoomPainter: no visible mesh objects to paint")
            return False
        try:
            client = Client(s.server, s.token)
        except ServerError as e:
            self.report({"ERROR"}, str(e))
            return False
        self.workdir = Path(tempfile.mkdtemp(prefix="roompainter-"))
        scene = self.workdir / "scene.glb"
        export_scene(context, self.objects, scene)
        self.names = [o.name for o in self.objects]
        self.job = _Job(client, scene, options(context, self.objects), self.workdir)
        s.status, s.progress, s.job = "uploading", 0.0, ""
        return True

    def _finish(self, context) -> set:
        s = context.scene.roompainter
        job = self.job
        s.job = str(job.status.get("id", ""))
        if job.error:
            s.status = job.error
            self.report({"ERROR"}, job.error)
            return {"CANCELLED"}
        try:
            painted = painting.read_result(job.result)
            objects = [bpy.data.objects[n] for n in self.names if n in bpy.data.objects]
            report = painting.apply_result(painted, objects, self.workdir)
        except Exception as e:  # noqa: BLE001 - one line for the user, never a traceback
            msg = f"RoomPainter: the result could not be applied ({type(e).__name__}: {e})"
            s.status = msg
            self.report({"ERROR"}, msg)
            return {"CANCELLED"}
        s.status, s.progress = f"painted {len(report)} objects", 1.0
        context.scene["roompainter_last"] = json.dumps({"job": s.job, "objects": report})
        self.report({"INFO"}, f"RoomPainter: painted {len(report)} objects (job {s.job})")
        return {"FINISHED"}

    def execute(self, context):
        if not self._start(context):
            return {"CANCELLED"}
        if self.wait or bpy.app.background:
            self.job.run()
            return self._finish(context)
        threading.Thread(target=self.job.run, daemon=True).start()
        wm = context.window_manager
        self.timer = wm.event_timer_add(0.5, window=context.window)
        wm.modal_handler_add(self)
        return {"RUNNING_MODAL"}

    def modal(self, context, event):
        s = context.scene.roompainter
        if event.type == "ESC":
            self.job.cancelled = True
            if self.job.status.get("id"):
                try:
                    self.job.client.cancel(self.job.status["id"])
                except ServerError:
                    pass
        if event.type != "TIMER":
            return {"PASS_THROUGH"}
        if self.job.status:
            s.job = str(self.job.status.get("id", ""))
            s.progress, s.status = _progress(self.job.status)
            context.workspace.status_text_set(f"RoomPainter: {s.status}")
            for area in context.screen.areas:
                area.tag_redraw()
        if not self.job.done.is_set():
            return {"RUNNING_MODAL"}
        context.window_manager.event_timer_remove(self.timer)
        context.workspace.status_text_set(None)
        return self._finish(context)


class ROOMPAINTER_OT_restore(bpy.types.Operator):
    """Put back the materials the painted objects had before RoomPainter painted them"""

    bl_idname = "roompainter.restore"
    bl_label = "Restore previous materials"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        n = painting.restore(context.view_layer.objects)
        self.report({"INFO"}, f"RoomPainter: restored the materials of {n} objects")
        return {"FINISHED"}


class ROOMPAINTER_PT_panel(bpy.types.Panel):
    bl_label = "RoomPainter"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "RoomPainter"

    def draw(self, context):
        s = context.scene.roompainter
        col = self.layout.column()
        col.prop(s, "server")
        col.prop(s, "token")
        col.prop(s, "prompt")
        col.prop(s, "model")
        row = col.row()
        row.prop(s, "steps")
        row.prop(s, "res")
        col.prop(s, "seed")
        col.prop(s, "pbr")
        col.prop(s, "settings")
        col.prop(s, "target", expand=True)
        obj = context.active_object
        if obj is not None:
            col.label(text=f"{obj.name}'s own text (custom property {PROMPT_PROPERTY}):")
            if PROMPT_PROPERTY in obj:
                col.prop(obj, f'["{PROMPT_PROPERTY}"]', text="")
            else:
                col.label(text="  none: Object Properties > Custom Properties")
        col.operator(ROOMPAINTER_OT_paint.bl_idname, icon="BRUSH_DATA")
        if s.status:
            col.progress(factor=s.progress, type="BAR", text=s.status[:80])
        col.operator(ROOMPAINTER_OT_restore.bl_idname, icon="LOOP_BACK")


CLASSES = (RoomPainterSettings, ROOMPAINTER_OT_paint, ROOMPAINTER_OT_restore, ROOMPAINTER_PT_panel)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Scene.roompainter = PointerProperty(type=RoomPainterSettings)


def unregister():
    del bpy.types.Scene.roompainter
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
