import json
import os
import subprocess
import sys

import numpy as np
import pytest
import torch

from conftest import MESH_FIXTURES, fixture
from roompainter.atlas import unwrap_scene
from roompainter.cameras import Camera, global_rig
from roompainter.config import AtlasConfig
from roompainter.render import TextureSet, make_rasterizer, render
from roompainter.scene import load_scene, sample_room


def _scene(name, tmp):
    s = sample_room() if name == "sample" else load_scene(fixture(name))
    return unwrap_scene(s, AtlasConfig(cache_dir=str(tmp), max_size=256))


def _agreement(a, b):
    face = (a.face == b.face).float().mean().item()
    inst = (a.instance == b.instance).float().mean().item()
    same = (a.face == b.face) & a.mask
    rel = ((a.depth - b.depth).abs() / b.depth.clamp_min(1e-6))
    both = a.mask & b.mask
    return face, inst, rel[same].max().item(), (rel[both] <= 1e-4).float().mean().item()


@pytest.mark.parametrize("name", ["sample"] + MESH_FIXTURES)
@pytest.mark.parametrize("res", [512, 1024])
def test_gl_matches_torch_reference(name, res, tmp_path):
    s = _scene(name, tmp_path)
    cams = global_rig(s, res=res).cameras
    if res == 1024:
        cams = cams[::3]          # the reference takes about a second per 1024^2 view
    a = make_rasterizer(s, "gl").gbuffers(cams)
    b = make_rasterizer(s, "torch").gbuffers(cams)
    assert a.mask.any()
    face, inst, same_face_depth, both_depth = _agreement(a, b)
    assert face >= 0.995 and inst >= 0.995
    assert same_face_depth <= 1e-4          # where both hit the same face
    assert both_depth >= 0.995              # where both hit anything (silhouettes differ by a pixel)
    same = (a.face == b.face) & a.mask
    assert (a.uv - b.uv).abs()[same].max() < 1e-3
    assert (a.similarity - b.similarity).abs()[same].max() < 1e-3
    # Normals: a few pixels on smooth meshes with sharply varying normals differ by about 1e-3, because GL
    # and torch set up the interpolation from different corners; a wrong normal would be off by far more.
    dn = (a.normal - b.normal).abs()[same].amax(-1)
    assert (dn <= 1e-3).float().mean() >= 0.9999 and dn.max() < 5e-3


def test_buffer_conventions(sample_unwrapped):
    s = sample_unwrapped
    rig = global_rig(s, res=128)
    gb = make_rasterizer(s, "gl").gbuffers(rig.cameras)
    n, h, w = gb.shape
    assert (n, h, w) == (6, 128, 128)
    assert gb.face.dtype == torch.int32 and gb.instance.dtype == torch.int32 and gb.mask.dtype == torch.bool
    # Row 0 is the top of the image: the ceiling up there, the floor at the bottom.
    assert (gb.normal[:, 0, :, 1] < -0.9).float().mean() > 0.9          # ceiling across the top row
    assert (gb.normal[:, -1, :, 1] < -0.5).float().mean() < 0.05        # none of it along the bottom
    assert (gb.similarity >= 0).all() and (gb.similarity <= 1).all()
    assert (gb.depth[gb.mask] > 0).all() and (gb.depth[~gb.mask] == 0).all()
    assert int(gb.face.max()) < s.triangles
    # Face ids are global: the face's instance is the pixel's instance.
    fi = torch.from_numpy(np.repeat(np.arange(len(s)), [i.triangles for i in s]))
    assert (fi[gb.face[gb.mask].long()] == gb.instance[gb.mask]).all()


def test_integer_targets_really_cleared(tmp_path):
    s = _scene("chair.glb", tmp_path)
    r = make_rasterizer(s, "gl")
    c = s.instances[0].center
    at = Camera(c + [0, 0, 2.0], c, np.radians(50), 64, 64)
    away = Camera(c + [0, 0, 2.0], c + [0, 0, 4.0], np.radians(50), 64, 64)
    gb = r.gbuffers([at, away, at])
    assert gb.mask[0].any() and not gb.mask[1].any()
    assert (gb.face[1] == -1).all() and (gb.instance[1] == -1).all()
    assert torch.equal(gb.face[0], gb.face[2])
    gb2 = r.gbuffers([away])
    assert (gb2.face == -1).all()


@pytest.mark.parametrize("backend", ["gl", "torch"])
def test_uv_space_covers_every_triangle(backend, sample_unwrapped):
    s = sample_unwrapped
    maps = make_rasterizer(s, backend).texel_maps()
    assert len(maps) == len(s)
    for m in maps:
        inst = s.instances[m.instance]
        T = m.size
        t = inst.uv[inst.faces] * T
        area = np.abs((t[:, 1, 0] - t[:, 0, 0]) * (t[:, 2, 1] - t[:, 0, 1])
                      - (t[:, 2, 0] - t[:, 0, 0]) * (t[:, 1, 1] - t[:, 0, 1])) / 2
        big = area > 1.0
        cen = t[big].mean(1)
        col = np.clip(cen[:, 0].astype(int), 0, T - 1)
        row = np.clip((T - cen[:, 1]).astype(int), 0, T - 1)     # v up -> row 0 at the top
        assert m.valid.numpy()[row, col].all(), inst.name
        # Every valid texel carries a face of its own instance and a point on the instance.
        off = s.face_offsets
        f = m.face[m.valid]
        assert ((f >= off[m.instance]) & (f < off[m.instance + 1])).all()
        # Texels marked only by the GL edge lines may sit up to half a texel past an edge's end.
        lo, hi = inst.bbox
        half_texel = 0.5 * float(np.sqrt(inst.area / (0.5 * T * T)))
        p = m.position[m.valid].numpy()
        assert (p >= lo - half_texel).all() and (p <= hi + half_texel).all()


def test_render_samples_the_right_texels(sample_unwrapped):
    s = sample_unwrapped
    rig = global_rig(s, res=96)
    gb = make_rasterizer(s, "gl").gbuffers(rig.cameras)
    sizes = [i.texture_size for i in s]
    tex = TextureSet.zeros(sizes, 3)
    for k in range(len(s)):
        v = tex.view(k)
        T = sizes[k]
        v[: T // 2] = torch.tensor([1.0, 0.0, float(k) / 10])   # top rows: v > 0.5
        v[T // 2:] = torch.tensor([0.0, 1.0, float(k) / 10])
    img = render(tex, gb, background=(0.25, 0.25, 0.25))
    m = gb.mask
    assert torch.allclose(img[~m], torch.tensor(0.25))
    assert torch.allclose(img[m][:, 2], gb.instance[m].float() / 10, atol=1e-6)
    v = gb.uv[..., 1]
    clear = m & ((v - 0.5).abs() > 0.02)
    for k in range(len(s)):
        T = sizes[k]
        sel = clear & (gb.instance == k) & ((v - 0.5).abs() > 2.0 / T)
        assert torch.allclose(img[sel & (v > 0.5)][:, 0], torch.tensor(1.0))
        assert torch.allclose(img[sel & (v < 0.5)][:, 1], torch.tensor(1.0))


def _gl_cli(*args, env=None):
    return subprocess.run([sys.executable, "-m", "roompainter.cli.gl", *args], capture_output=True, text=True,
                          env=env, timeout=300)


def test_render_buffers_contract(tmp_path):
    out = tmp_path / "b"
    r = _gl_cli("render-buffers", "--out", str(out), "--res", "64", "--quiet")
    assert r.returncode == 0, r.stderr
    b = np.load(out / "buffers.npz")
    want = {"depth": (3, np.float32), "normal": (4, np.float32), "similarity": (3, np.float32),
            "instance": (3, np.int32), "face": (3, np.int32), "uv": (4, np.float32), "mask": (3, np.bool_)}
    for k, (nd, dt) in want.items():
        assert b[k].ndim == nd and b[k].dtype == dt, k
    assert b["depth"].shape == (6, 64, 64)
    assert (b["instance"][~b["mask"]] == -1).all()
    assert list(b["instance_names"])[0] == "room_frame"
    assert (out / "contact.png").exists() and (out / "view05_instance.png").exists()
    r = _gl_cli("render-buffers", "--out", str(tmp_path / "f"), "--rig", "furniture", "--instance", "desk",
                "--views", "3", "--res", "48", "--backend", "torch", "--quiet")
    assert r.returncode == 0, r.stderr
    b = np.load(tmp_path / "f" / "buffers.npz")
    assert b["depth"].shape == (3, 48, 48)
    names = list(b["instance_names"])
    assert (b["instance"] == names.index("desk")).mean() > 0.05
    r = _gl_cli("render-buffers", "--out", str(tmp_path / "x"), "--rig", "furniture", "--instance", "sofa")
    assert r.returncode != 0 and "no instance 'sofa'" in r.stderr and "Traceback" not in r.stderr


def test_render_buffers_bad_arguments(tmp_path):
    # --instance alone means that instance's furniture rig; a name that is not there is an error, not ignored.
    r = _gl_cli("render-buffers", "--out", str(tmp_path / "i"), "--instance", "desk", "--res", "32", "--quiet")
    assert r.returncode == 0, r.stderr
    assert np.load(tmp_path / "i" / "buffers.npz")["depth"].shape[0] == 9
    for args, says in ((["--instance", "sofa"], "no instance 'sofa'"),
                       (["--rig", "room", "--instance", "desk"], "goes with --rig furniture"),
                       (["--res", "-5"], "--res: must be at least 8"),
                       (["--views", "0"], "--views: must be at least 1"),
                       (["--set", "rigs.global_.views=0"], "'rigs.global_.views' must be at least 1")):
        r = _gl_cli("render-buffers", "--out", str(tmp_path / "x"), "--res", "32", *args)
        assert r.returncode == 2 and says in r.stderr.splitlines()[-1] and "Traceback" not in r.stderr, args


def test_missing_egl_is_one_line_and_suggests_torch(tmp_path):
    env = dict(os.environ, __EGL_VENDOR_LIBRARY_FILENAMES=str(tmp_path / "none.json"), ROOMPAINTER_GL="egl")
    r = _gl_cli("render-buffers", "--out", str(tmp_path / "b"), "--res", "32", env=env)
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert r.returncode != 0 and len(lines) == 1 and "Traceback" not in r.stderr
    assert "EGL" in lines[0] and "--backend torch" in lines[0]
    r = _gl_cli("render-buffers", "--out", str(tmp_path / "b"), "--res", "32", "--backend", "torch", env=env)
    assert r.returncode == 0, r.stderr
    # auto: EGL cannot start, so OSMesa renders.
    r = _gl_cli("info", "--json", env=dict(env, ROOMPAINTER_GL="auto"))
    assert r.returncode == 0 and json.loads(r.stdout)["platform"] == "osmesa", r.stderr


def test_missing_osmesa_is_one_line(tmp_path):
    env = dict(os.environ, ROOMPAINTER_GL="osmesa", ROOMPAINTER_OSMESA_LIBRARY=str(tmp_path / "libOSMesa.so.8"))
    r = _gl_cli("info", env=env)
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert r.returncode != 0 and len(lines) == 1 and "Traceback" not in r.stderr
    assert "libosmesa6" in lines[0] and "Mesa 25.1" in lines[0] and "--backend torch" in lines[0]
    r = _gl_cli("info", env=dict(os.environ, ROOMPAINTER_GL="vulkan"))
    assert r.returncode != 0 and "ROOMPAINTER_GL=vulkan" in r.stderr.splitlines()[-1]


def test_info_json():
    r = _gl_cli("info", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert {"platform", "vendor", "renderer", "version", "max_texture_size"} <= set(d)
    assert d["max_texture_size"] >= 2048
    for platform in ("egl", "osmesa"):
        r = _gl_cli("info", "--json", "--gl", platform)
        assert r.returncode == 0 and json.loads(r.stdout)["platform"] == platform, r.stderr


_OSMESA_BUFFERS = """
import sys, numpy as np
from roompainter.atlas import unwrap_scene
from roompainter.cameras import global_rig
from roompainter.config import AtlasConfig, RigsConfig
from roompainter.render import make_rasterizer
from roompainter.scene import sample_room
s = unwrap_scene(sample_room(), AtlasConfig(cache_dir=sys.argv[2], max_size=256))
r = make_rasterizer(s, "gl", "cpu")
gb = r.gbuffers(global_rig(s, RigsConfig(), 128).cameras)
from roompainter.render.context import get_context
np.savez(sys.argv[1], face=gb.face.numpy(), depth=gb.depth.numpy(), platform=get_context("cpu").extra["platform"])
"""


def test_osmesa_renders_what_egl_renders(tmp_path):
    """The same G-buffers from an OSMesa context as from EGL (both Mesa's llvmpipe)."""
    out = {}
    for platform in ("egl", "osmesa"):
        r = subprocess.run([sys.executable, "-c", _OSMESA_BUFFERS, str(tmp_path / f"{platform}.npz"),
                            str(tmp_path / "atlas")], env=dict(os.environ, ROOMPAINTER_GL=platform),
                           capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stderr[-2000:]
        out[platform] = np.load(tmp_path / f"{platform}.npz")
        assert str(out[platform]["platform"]) == platform
    assert (out["egl"]["face"] == out["osmesa"]["face"]).mean() > 0.999
    assert np.allclose(out["egl"]["depth"], out["osmesa"]["depth"], atol=1e-5)


def test_face_per_last_vertex_layout():
    import trimesh

    from roompainter.render import PackedGeometry
    from roompainter.scene.model import Instance, Scene

    ico = trimesh.creation.icosphere(subdivisions=2)  # closed and smooth: F = 2V - 4, so some must duplicate
    inst = Instance(name="ball", category="object", vertices=ico.vertices.astype(np.float32),
                    faces=ico.faces.astype(np.int32), normals=ico.vertex_normals.astype(np.float32))
    g = PackedGeometry.from_scene(Scene(instances=[inst], up="y"))
    g2, vertex_face = g.with_face_per_last_vertex()
    assert len(np.unique(g2.faces[:, 2])) == len(g2.faces)                   # every last vertex is its own
    assert (vertex_face[g2.faces[:, 2]] == np.arange(len(g2.faces))).all()
    assert len(g.positions) < len(g2.positions) <= len(g.faces) + len(g.positions)
    # Same triangles in the same order, rotated only: the corner positions cycle, winding kept.
    a, b = g.positions[g.faces], g2.positions[g2.faces]
    rolled = np.stack([np.roll(a, s, axis=1) for s in range(3)])                   # (3, F, 3, 3)
    assert (np.abs(rolled - b[None]).max(axis=(2, 3)) == 0).any(axis=0).all()
    assert (g2.face_instance == g.face_instance).all()


def test_readback_memory_is_reused_only_when_let_go(sample_unwrapped):
    r = make_rasterizer(sample_unwrapped, "gl")
    cams = global_rig(sample_unwrapped, res=64).cameras
    a = r.gbuffers(cams)
    ptr = a.depth.data_ptr()
    del a
    b = r.gbuffers(cams)
    assert b.depth.data_ptr() == ptr                          # nothing held it: the same memory again
    held = b.normal[2:3]                                      # a view keeps the whole block in use
    before = held.clone()
    del b
    c = r.gbuffers(cams[::-1])                                # other views: an aliased block would change
    assert c.depth.data_ptr() != ptr and torch.equal(held, before)
    assert not torch.equal(c.normal[2:3], before)


def test_llvm_packages_load_before_the_first_egl_context(tmp_path):
    """triton (brought by torch's CUDA wheels) segfaults when imported after llvmpipe has started; RoomPainter
    imports it before its first EGL context. A stand-in package records which came first; where the real
    triton is installed, the crashing order is run for real."""
    fake = tmp_path / "fake" / "triton"
    fake.mkdir(parents=True)
    marker = tmp_path / "order.txt"
    (fake / "__init__.py").write_text(
        "import sys\n"
        "ctx = sys.modules.get('roompainter.render.context')\n"
        f"open({str(marker)!r}, 'w').write('after' if ctx is not None and ctx._CONTEXTS else 'before')\n")
    code = "from roompainter.render.context import get_context; get_context('cpu'); import triton"
    env = dict(os.environ, PYTHONPATH=str(tmp_path / "fake"))
    r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert marker.read_text() == "before"

    import importlib.util
    if importlib.util.find_spec("triton") is not None:   # torch's CUDA wheel: the real thing
        r = subprocess.run([sys.executable, "-c", code + "; import diffusers"], capture_output=True, text=True,
                           timeout=300)
        assert r.returncode == 0, (r.returncode, r.stderr[-1000:])
