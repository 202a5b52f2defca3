"""The GL rasterizer: G-buffers and texel maps from the GLSL passes in shaders/, read back as torch tensors.

The whole scene is one vertex/index buffer and one draw call. The global face id rides on each face's last
vertex as a `flat` attribute (see PackedGeometry.with_face_per_last_vertex). Geometry is uploaded once per
rasterizer; each view costs one background pass, one geometry pass and the read-back of three targets into
host memory (pinned on CUDA), reused between calls where the caller has let go of the last result.
"""
from __future__ import annotations

import sys
from collections.abc import Sequence
from importlib import resources
from pathlib import Path

import moderngl
import numpy as np
import torch

from ..cameras import Camera
from ..scene.model import Scene
from .buffers import BACKFACE_BIAS, GBuffers, PackedGeometry, TexelMap
from .context import get_context

_FLIP_Y = np.diag([1.0, -1.0, 1.0, 1.0])
# Views queued ahead of the read-back, each in its own framebuffer (44 MB at 1024^2).
FRAMES_IN_FLIGHT = 6


def shader_source(name: str) -> str:
    """Text of shaders/<name>, from the installed package or, in a source checkout, the top-level folder."""
    try:
        return resources.files("roompainter.shaders").joinpath(name).read_text()
    except (ModuleNotFoundError, FileNotFoundError):
        return (Path(__file__).resolve().parents[2] / "shaders" / name).read_text()


_TORCH_DTYPES = {np.dtype(np.float32): torch.float32, np.dtype(np.int32): torch.int32}


def _refs_when_free() -> int:
    holder = (np.empty(1),)
    return sys.getrefcount(holder[0])   # the same expression _ReadbackBuffers uses: the tuple's and the call's


class _ReadbackBuffers:
    """Host memory the read-backs copy into, given again to the next call of the same size once every tensor
    of the last result is gone.

    Fresh memory costs a page fault per 4 kB page on first touch: filling the 240 MB of six 1024^2 views
    takes 84 ms in fresh memory against 31 ms in memory already mapped (benchmarks/RESULTS.md). A caller
    that keeps its G-buffers (the sampler keeps each rig's) gets fresh memory on the next call; one that
    drops them (candidate views, previews, a benchmark loop) gets the same pages back. The arrays go out
    through torch.from_numpy, whose storage holds one reference to its array for as long as any tensor
    viewing it lives, so an array that only this object references is free. Pinned memory (for a CUDA copy)
    is always fresh. Holds at most one set: 40 bytes a pixel of the last call.
    """

    _FREE = _refs_when_free()

    def __init__(self, pin: bool):
        self.pin = pin
        self._arrays: tuple[np.ndarray, ...] = ()

    def take(self, specs: list[tuple[tuple[int, ...], type]]) -> list[torch.Tensor]:
        """Uninitialised host tensors of these (shape, numpy dtype)."""
        if self.pin:
            return [torch.empty(shape, dtype=_TORCH_DTYPES[np.dtype(dt)], pin_memory=True) for shape, dt in specs]
        if not self._free_for(specs):
            # torch's allocator rather than numpy's: numpy asks for transparent huge pages on large blocks, and
            # with them 20-40% of the calls on the development VM took up to twice as long.
            self._arrays = tuple(torch.empty(shape, dtype=_TORCH_DTYPES[np.dtype(dt)]).numpy() for shape, dt in specs)
        return [torch.from_numpy(a) for a in self._arrays]

    def _free_for(self, specs) -> bool:
        if [(a.shape, a.dtype) for a in self._arrays] != [(tuple(sh), np.dtype(dt)) for sh, dt in specs]:
            return False
        return all(sys.getrefcount(self._arrays[i]) <= self._FREE for i in range(len(specs)))

    def clear(self) -> None:
        self._arrays = ()


def _f4(m: np.ndarray) -> bytes:
    return np.ascontiguousarray(m.T, dtype=np.float32).tobytes()  # GLSL matrices are column-major


class GLRasterizer:
    """G-buffers, texel maps and the GL context for one scene.

    Args:
        scene: the (unwrapped) scene; instance ids are list positions.
        device: torch device the buffers are returned on.
    """

    backend = "gl"

    def __init__(self, scene: Scene, device: str | torch.device = "cpu"):
        self.scene = scene
        self.device = torch.device(device)
        self.ctx = get_context(str(self.device))
        self.geom, vertex_face = PackedGeometry.from_scene(scene).with_face_per_last_vertex()
        ctx = self.ctx
        g = self.geom
        self._prog = ctx.program(vertex_shader=shader_source("gbuffer.vert"),
                                 fragment_shader=shader_source("gbuffer.frag"))
        self._bg = ctx.program(vertex_shader=shader_source("background.vert"),
                               fragment_shader=shader_source("background.frag"))
        self._vbo_p = ctx.buffer(g.positions.tobytes())
        self._vbo_n = ctx.buffer(g.normals.tobytes())
        self._vbo_uv = ctx.buffer(g.uv.tobytes())
        self._vbo_i = ctx.buffer(g.vertex_instance.astype(np.int32).tobytes())
        self._vbo_f = ctx.buffer(vertex_face.tobytes())
        self._ibo = ctx.buffer(g.faces.astype(np.uint32).tobytes())
        self._vao = ctx.vertex_array(self._prog, [(self._vbo_p, "3f", "in_position"),
                                                  (self._vbo_n, "3f", "in_normal"),
                                                  (self._vbo_uv, "2f", "in_uv"),
                                                  (self._vbo_i, "i", "in_instance"),
                                                  (self._vbo_f, "i", "in_face")],
                                     index_buffer=self._ibo, index_element_size=4)
        self._bg_vao = ctx.vertex_array(self._bg, [])
        self._fbos: list = []
        self._fbo_size = None
        self._host = _ReadbackBuffers(pin=self.device.type == "cuda")

    # -- view-space G-buffers ------------------------------------------------------------------------------
    def _framebuffers(self, w: int, h: int, count: int) -> list:
        """`count` framebuffers of w x h (kept between calls), each (fbo, [geometry, ids, normal] textures)."""
        if self._fbo_size != (w, h):
            self._release_fbos()
            self._fbo_size = (w, h)
        ctx = self.ctx
        while len(self._fbos) < count:
            tex = [ctx.texture((w, h), 4, dtype="f4"), ctx.texture((w, h), 2, dtype="i4"),
                   ctx.texture((w, h), 4, dtype="f4")]
            for t in tex:
                t.filter = (0x2600, 0x2600)  # GL_NEAREST: no filtering of ids or UVs
            depth = ctx.depth_renderbuffer((w, h))
            self._fbos.append((ctx.framebuffer(color_attachments=tex, depth_attachment=depth), tex, depth))
        return self._fbos[:count]

    def _release_fbos(self) -> None:
        for fbo, tex, depth in self._fbos:
            fbo.release()
            for t in tex:
                t.release()
            depth.release()
        self._fbos = []

    def gbuffers(self, cameras: list[Camera], instances: Sequence[int] | None = None) -> GBuffers:
        """Render every camera (all of one size). Returns GBuffers of shape (N, H, W) on `self.device`.

        `instances`: draw only these instance ids (stage 2's decoupled rigs); nothing else occludes them and
        the rest of the image is background. Their triangles are index ranges of the one scene buffer, so
        nothing is uploaded again. Default: the whole scene.

        Up to `FRAMES_IN_FLIGHT` views are queued, each in its own framebuffer of a ring, ahead of the
        read-back: on llvmpipe the calling thread sets up and bins the next views' triangles (and copies
        finished views out) while the raster threads are still shading, and a read-back waits only for its
        own view.
        """
        if not cameras:
            raise ValueError("no cameras")
        w, h = cameras[0].width, cameras[0].height
        n = len(cameras)
        if any((c.width, c.height) != (w, h) for c in cameras):
            raise ValueError("all cameras of one call must have the same image size")
        geo, ids, nrm = self._host.take([((n, h, w, 4), np.float32), ((n, h, w, 2), np.int32),
                                         ((n, h, w, 4), np.float32)])
        geo_np, ids_np, nrm_np = geo.numpy(), ids.numpy(), nrm.numpy()
        ctx = self.ctx
        ring = max(1, min(FRAMES_IN_FLIGHT, n))
        fbos = self._framebuffers(w, h, ring)
        ranges = self._index_ranges(instances)
        self._prog["u_backface_bias"].value = BACKFACE_BIAS
        ctx.provoking_vertex = moderngl.LAST_VERTEX_CONVENTION  # v_face comes from the last vertex

        def submit(k: int) -> None:
            cam = cameras[k]
            fbo = fbos[k % ring][0]
            fbo.use()
            fbo.viewport = (0, 0, w, h)
            ctx.disable(moderngl.DEPTH_TEST)  # the background pass writes every pixel of every target
            self._bg_vao.render(mode=0x0004, vertices=3)
            ctx.enable(moderngl.DEPTH_TEST)
            self._depth_clear(fbo)
            self._prog["u_view"].write(_f4(cam.view_matrix()))
            # Flipping y in clip space puts the image's top row at framebuffer row 0, so the read-back needs
            # no flip; winding flips too, which is harmless since nothing is culled.
            self._prog["u_proj"].write(_f4(_FLIP_Y @ cam.projection_matrix()))
            self._prog["u_eye"].value = tuple(float(x) for x in cam.eye)
            for first, count in ranges:
                self._vao.render(mode=0x0004, vertices=count, first=first)

        for k in range(ring):
            submit(k)
        for k in range(n):
            tex = fbos[k % ring][1]
            # glGetTexImage on the attachments is several times faster than glReadPixels on llvmpipe. It
            # waits for view k only; the views queued after it keep the raster threads busy meanwhile.
            tex[0].read_into(geo_np[k])
            tex[1].read_into(ids_np[k])
            tex[2].read_into(nrm_np[k])
            if k + ring < n:
                submit(k + ring)
        dev = self.device
        geo, ids, nrm = (t.to(dev, non_blocking=True) for t in (geo, ids, nrm))
        face = ids[..., 0]
        return GBuffers(depth=geo[..., 0], normal=nrm[..., :3], similarity=geo[..., 1], instance=ids[..., 1],
                        face=face, uv=geo[..., 2:4], mask=face >= 0)

    def _index_ranges(self, instances: Sequence[int] | None) -> list[tuple[int, int]]:
        """(first index, index count) of the draws: the whole buffer, or the listed instances' faces
        (faces keep the scene's instance order, so each instance is one contiguous range)."""
        offs = self.scene.face_offsets
        if instances is None:
            return [(0, 3 * int(offs[-1]))]
        ks = sorted(set(int(k) for k in instances))
        if any(not 0 <= k < len(self.scene.instances) for k in ks):
            raise ValueError(f"instance ids {ks} out of range for {len(self.scene.instances)} instances")
        return [(3 * int(offs[k]), 3 * int(offs[k + 1] - offs[k])) for k in ks if offs[k + 1] > offs[k]]

    def _depth_clear(self, fbo) -> None:
        # Clear only the depth attachment: colour writes masked so the background pass's values stay.
        mask = fbo.color_mask
        fbo.color_mask = [(False, False, False, False)] * 3
        fbo.clear(depth=1.0)
        fbo.color_mask = mask

    # -- UV space ------------------------------------------------------------------------------------------
    def texel_maps(self) -> list[TexelMap]:
        """One TexelMap per instance that has an atlas (instance.texture_size set)."""
        ctx = self.ctx
        prog = ctx.program(vertex_shader=shader_source("uvspace.vert"), fragment_shader=shader_source("uvspace.frag"))
        clear = ctx.program(vertex_shader=shader_source("background.vert"),
                            fragment_shader=shader_source("uvclear.frag"))
        clear_vao = ctx.vertex_array(clear, [])
        g = self.geom
        offsets = self.scene.face_offsets
        out = []
        for k, inst in enumerate(self.scene.instances):
            if not inst.texture_size:
                continue
            T = int(inst.texture_size)
            f = g.faces[offsets[k]:offsets[k + 1]]
            face_ids = np.arange(offsets[k], offsets[k + 1], dtype=np.int32)
            tri_idx = f.reshape(-1)
            edge_idx = f[:, [0, 1, 1, 2, 2, 0]].reshape(-1)
            maps = []
            for idx, fid, mode in ((tri_idx, np.repeat(face_ids, 3), 0x0004),
                                   (edge_idx, np.repeat(face_ids, 6), 0x0001)):
                bufs = [ctx.buffer(g.positions[idx].tobytes()), ctx.buffer(g.normals[idx].tobytes()),
                        ctx.buffer(g.uv[idx].tobytes()), ctx.buffer(fid.astype(np.int32).tobytes())]
                vao = ctx.vertex_array(prog, [(bufs[0], "3f", "in_position"), (bufs[1], "3f", "in_normal"),
                                              (bufs[2], "2f", "in_uv"), (bufs[3], "i", "in_face")])
                maps.append((vao, mode, bufs))
            tex = [ctx.texture((T, T), 4, dtype="f4"), ctx.texture((T, T), 4, dtype="f4"),
                   ctx.texture((T, T), 1, dtype="i4")]
            fbo = ctx.framebuffer(color_attachments=tex)
            fbo.use()
            fbo.viewport = (0, 0, T, T)
            ctx.disable(moderngl.DEPTH_TEST)
            clear_vao.render(mode=0x0004, vertices=3)
            # Triangles first, then their edges as 1-texel lines: a line marks every texel it crosses, so
            # charts thinner than a texel still get texels (a cheap conservative coverage).
            tri_vao, _, _ = maps[0]
            line_vao, _, _ = maps[1]
            line_vao.render(mode=0x0001)
            tri_vao.render(mode=0x0004)
            pos = np.empty((T, T, 4), np.float32)
            nrm = np.empty((T, T, 4), np.float32)
            fid = np.empty((T, T), np.int32)
            tex[0].read_into(pos)
            tex[1].read_into(nrm)
            tex[2].read_into(fid)
            for vao, _, bufs in maps:
                vao.release()
                for b in bufs:
                    b.release()
            fbo.release()
            for t in tex:
                t.release()
            # GL rows run bottom-up in UV space (v = 0 first): flip to row 0 = top of the texture.
            pos_t = torch.from_numpy(np.ascontiguousarray(pos[::-1, :, :3]))
            nrm_t = torch.from_numpy(np.ascontiguousarray(nrm[::-1, :, :3]))
            fid_t = torch.from_numpy(np.ascontiguousarray(fid[::-1]))
            out.append(TexelMap(k, pos_t.to(self.device), nrm_t.to(self.device), fid_t.to(self.device),
                                (fid_t >= 0).to(self.device)))
        clear_vao.release()
        prog.release()
        clear.release()
        return out

    def release(self) -> None:
        for obj in (self._vao, self._bg_vao, self._vbo_p, self._vbo_n, self._vbo_uv, self._vbo_i, self._vbo_f,
                    self._ibo, self._prog, self._bg):
            obj.release()
        self._release_fbos()
        self._host.clear()
