"""`roompainter-gl view`: an interactive window over a scene or a run folder (needs a display and glfw).

The G-buffers are made by the same rasterizer as everywhere else (offscreen, EGL) and shown in a glfw
window. Keys: 1 depth, 2 normal, 3 similarity, 4 instance, 5 uv, 6 mask, 7 texel maps (atlas validity),
8 painted textures (run folders), [ / ] previous / next atlas; mouse drag orbits, W A S D walk,
R resets, Esc or Q quits.
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np
from PIL import Image

from .atlas import unwrap_scene
from .cameras import Camera, global_rig
from .config import Config
from .errors import RoomPainterError
from .imaging import depth_picture, instance_picture, normal_picture, save_png, uv_picture
from .render import make_rasterizer, render
from .runs import is_run_folder, load_run
from .scene import load_scene

MODES = ["depth", "normal", "similarity", "instance", "uv", "mask", "texels", "textured"]


def _load(target: str | None):
    if target and Path(target).is_dir():
        if not is_run_folder(target):
            raise RoomPainterError(f"{target}: not a run folder")
        run = load_run(target)
        return run.cfg, run.scene, run.textures
    cfg = Config()
    return cfg, unwrap_scene(load_scene(target, cfg.scene), cfg.atlas), None


def run_viewer(args) -> int:
    if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        raise RoomPainterError("no display: roompainter-gl view needs a screen (DISPLAY is not set); "
                               "use render-buffers to write the buffers to PNG instead")
    try:
        # optional (the viewer extra): needs a display
        import glfw
    except ImportError:
        raise RoomPainterError("glfw is not installed: pip install 'roompainter[viewer]'") from None
    # the GL context is made on first use (EGL or OSMesa)
    import moderngl

    res = args.res
    if not glfw.init():
        raise RoomPainterError("glfw could not start on this display")
    glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)
    glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)
    glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)
    win = glfw.create_window(res, res, "roompainter-gl view", None, None)
    if not win:
        glfw.terminate()
        raise RoomPainterError("glfw could not open a window (no GL 3.3 on this display)")
    glfw.make_context_current(win)
    ctx = moderngl.create_context()
    prog = ctx.program(vertex_shader="""#version 330
        out vec2 uv; void main(){ vec2 p = vec2((gl_VertexID==1)?3.0:-1.0, (gl_VertexID==2)?3.0:-1.0);
        uv = vec2(p.x * 0.5 + 0.5, 0.5 - p.y * 0.5); gl_Position = vec4(p, 0.0, 1.0); }""",
                       fragment_shader="""#version 330
        uniform sampler2D img; in vec2 uv; out vec4 c; void main(){ c = vec4(texture(img, uv).rgb, 1.0); }""")
    vao = ctx.vertex_array(prog, [])
    tex = ctx.texture((res, res), 3, dtype="f1")
    # The window's (GLX) context exists first; the renderer's EGL context is made after it and each is
    # made current before use.
    cfg, scene, textures = _load(args.target)
    rast = make_rasterizer(scene, "gl", "cpu")
    glfw.make_context_current(win)
    maps = None
    cam0 = global_rig(scene, cfg.rigs, res).cameras[0]
    state = {"mode": 0, "atlas": 0, "eye": cam0.eye.copy(), "target": cam0.target.copy(), "drag": None,
             "dirty": True}
    keymap = {getattr(glfw, f"KEY_{i + 1}"): i for i in range(len(MODES))}

    def on_key(w, key, sc, action, mods):
        if action not in (glfw.PRESS, glfw.REPEAT):
            return
        if key in (glfw.KEY_ESCAPE, glfw.KEY_Q):
            glfw.set_window_should_close(w, True)
        elif key in keymap:
            state["mode"] = keymap[key]
        elif key in (glfw.KEY_LEFT_BRACKET, glfw.KEY_RIGHT_BRACKET):
            state["atlas"] = (state["atlas"] + (1 if key == glfw.KEY_RIGHT_BRACKET else -1)) % len(scene)
        elif key == glfw.KEY_R:
            state["eye"], state["target"] = cam0.eye.copy(), cam0.target.copy()
        elif key in (glfw.KEY_W, glfw.KEY_S, glfw.KEY_A, glfw.KEY_D):
            f = state["target"] - state["eye"]
            f[1] = 0
            f /= max(np.linalg.norm(f), 1e-9)
            r = np.cross(f, [0, 1, 0])
            step = {glfw.KEY_W: f, glfw.KEY_S: -f, glfw.KEY_A: -r, glfw.KEY_D: r}[key] * 0.1
            state["eye"] = state["eye"] + step
            state["target"] = state["target"] + step
        state["dirty"] = True

    def on_move(w, x, y):
        if state["drag"] is not None:
            dx = (x - state["drag"][0]) * 0.005
            state["drag"] = (x, y)
            d = state["eye"] - state["target"]
            c, s = np.cos(dx), np.sin(dx)
            state["eye"] = state["target"] + np.array([c * d[0] + s * d[2], d[1], -s * d[0] + c * d[2]])
            state["dirty"] = True

    def on_button(w, button, action, mods):
        state["drag"] = glfw.get_cursor_pos(w) if action == glfw.PRESS else None

    glfw.set_key_callback(win, on_key)
    glfw.set_cursor_pos_callback(win, on_move)
    glfw.set_mouse_button_callback(win, on_button)
    frame = None
    n = 0
    while not glfw.window_should_close(win):
        if state["dirty"]:
            mode = MODES[state["mode"]]
            rast.ctx.__enter__()   # the renderer's context is a different one from the window's
            if mode == "texels":
                maps = maps or rast.texel_maps()
                m = maps[state["atlas"] % len(maps)]
                pic = np.where(m.valid.numpy()[..., None], m.normal.numpy() * 0.5 + 0.5, 0.0)
                pic = np.asarray(Image.fromarray((pic * 255).astype(np.uint8)).resize((res, res)))
            else:
                cam = Camera(state["eye"], state["target"], cam0.fov_y, res, res)
                gb = rast.gbuffers([cam])
                g = {k: v[0] for k, v in gb.numpy().items()}
                m = g["mask"]
                if mode == "textured" and textures is not None:
                    pic = render(textures, gb)[0].numpy()
                else:
                    pic = {"depth": lambda: depth_picture(g["depth"], m),
                           "normal": lambda: normal_picture(g["normal"], m),
                           "similarity": lambda: g["similarity"],
                           "instance": lambda: instance_picture(g["instance"], len(scene)),
                           "uv": lambda: uv_picture(g["uv"], m), "mask": lambda: m.astype(np.float32),
                           "textured": lambda: normal_picture(g["normal"], m)}[mode]()
            rast.ctx.__exit__(None, None, None)
            glfw.make_context_current(win)
            frame = np.asarray(pic)
            if frame.dtype != np.uint8:
                frame = (np.clip(frame, 0, 1) * 255).astype(np.uint8)
            if frame.ndim == 2:
                frame = np.repeat(frame[..., None], 3, -1)
            tex.write(np.ascontiguousarray(frame[..., :3]).tobytes())
            glfw.set_window_title(win, f"roompainter-gl view: {mode}")
            state["dirty"] = False
        ctx.clear()
        tex.use(0)
        vao.render(mode=moderngl.TRIANGLES, vertices=3)
        glfw.swap_buffers(win)
        glfw.poll_events()
        n += 1
        if args.frames and n >= args.frames:
            break
    if args.screenshot:
        shot = np.frombuffer(ctx.screen.read(components=3), np.uint8).reshape(res, res, 3)[::-1]
        save_png(args.screenshot, shot)
    glfw.destroy_window(win)
    glfw.terminate()
    return 0
