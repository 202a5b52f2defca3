"""The one place an OpenGL context is made: headless EGL or OSMesa, through moderngl.

ROOMPAINTER_GL chooses the platform: "egl", "osmesa" or "auto" (the default: EGL, then OSMesa where EGL
cannot start; the log says which it took, and `roompainter-gl info` reports it).

EGL: on a CUDA machine the EGL device that drives the same GPU as torch is chosen (EGL enumerates devices in
its own order, not CUDA's; EGL_CUDA_DEVICE_NV tells which is which). ROOMPAINTER_EGL_DEVICE=<index>
overrides the choice. Without CUDA, Mesa's software renderer (llvmpipe) is used.

OSMesa: Mesa's off-screen library (libOSMesa, Debian's libosmesa6), a GL 3.3 core context made through ctypes
and handed to moderngl with a loader that resolves GL functions through OSMesaGetProcAddress. It renders on
the CPU (llvmpipe) and needs no EGL at all. Mesa 25.1 removed it.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import importlib
import importlib.util
import logging
import os
import sys

from ..errors import RenderError

log = logging.getLogger("roompainter")
_CONTEXTS: dict[int | None, object] = {}

EGL_HELP = ("install the EGL runtime (Debian/Ubuntu: apt-get install libegl1 libgl1-mesa-dri libegl-mesa0; "
            "on NVIDIA machines the driver's libEGL_nvidia), or use --backend torch")


def _egl_device_for_cuda(cuda_index: int) -> int | None:
    """EGL device index whose EGL_CUDA_DEVICE_NV equals `cuda_index`, or None when it cannot be told."""
    try:
        lib = ctypes.CDLL(ctypes.util.find_library("EGL") or "libEGL.so.1")
        get_proc = lib.eglGetProcAddress
        get_proc.restype = ctypes.c_void_p
        get_proc.argtypes = [ctypes.c_char_p]
        q_devices_p = get_proc(b"eglQueryDevicesEXT")
        q_attrib_p = get_proc(b"eglQueryDeviceAttribEXT")
        if not q_devices_p or not q_attrib_p:
            return None
        q_devices = ctypes.CFUNCTYPE(ctypes.c_uint, ctypes.c_int, ctypes.POINTER(ctypes.c_void_p),
                                     ctypes.POINTER(ctypes.c_int))(q_devices_p)
        q_attrib = ctypes.CFUNCTYPE(ctypes.c_uint, ctypes.c_void_p, ctypes.c_int,
                                    ctypes.POINTER(ctypes.c_long))(q_attrib_p)
        n = ctypes.c_int(0)
        devs = (ctypes.c_void_p * 16)()
        if not q_devices(16, devs, ctypes.byref(n)):
            return None
        EGL_CUDA_DEVICE_NV = 0x323A
        for i in range(n.value):
            val = ctypes.c_long(-1)
            if q_attrib(devs[i], EGL_CUDA_DEVICE_NV, ctypes.byref(val)) and val.value == cuda_index:
                return i
    except (OSError, AttributeError):
        return None
    return None


def choose_egl_device(torch_device: str | None = None) -> int | None:
    """EGL device index for a torch device string ("cuda:1"), from the environment override or NVIDIA's
    CUDA attribute; None means EGL's default (Mesa on a machine without a GPU)."""
    env = os.environ.get("ROOMPAINTER_EGL_DEVICE")
    if env not in (None, ""):
        return int(env)
    if torch_device and str(torch_device).startswith("cuda"):
        idx = int(str(torch_device).split(":")[1]) if ":" in str(torch_device) else 0
        return _egl_device_for_cuda(idx)
    return None


# Packages that carry an LLVM of their own and crash the process (SIGSEGV) when imported after Mesa's
# llvmpipe has started inside it; imported first, both work. torch's CUDA wheels bring triton, which diffusers
# imports through peft, so a user who renders before loading a model would die there.
LLVM_FIRST = ("triton",)


def _import_llvm_users_first() -> None:
    """Import the installed LLVM_FIRST packages before the first EGL context (a no-op where none is)."""
    for name in LLVM_FIRST:
        if name in sys.modules or importlib.util.find_spec(name) is None:
            continue
        try:
            importlib.import_module(name)
        except Exception as e:  # noqa: BLE001 - a broken optional package must not stop rendering
            log.debug("could not import %s before EGL: %s", name, e)


PLATFORMS = ("auto", "egl", "osmesa")
OSMESA_HELP = ("install Mesa's OSMesa (Debian/Ubuntu: apt-get install libosmesa6; Mesa 25.1 and later removed "
               "it, so newer distributions lack it: use ROOMPAINTER_GL=egl), or use --backend torch")


def gl_platform(platform: str | None = None) -> str:
    """The platform asked for: `platform`, else $ROOMPAINTER_GL, else "auto"; RenderError for another name."""
    p = (platform or os.environ.get("ROOMPAINTER_GL") or "auto").strip().lower()
    if p not in PLATFORMS:
        raise RenderError(f"ROOMPAINTER_GL={p}: unknown OpenGL platform (expected egl, osmesa or auto)")
    return p


def get_context(torch_device: str | None = None, platform: str | None = None):
    """A cached moderngl context on the chosen platform (gl_platform; one EGL context per EGL device, one
    OSMesa context). Its `extra` says which platform it is ("egl" or "osmesa").

    Raises:
        RenderError: one line naming the missing library or package when no platform can start.
    """
    p = gl_platform(platform)
    if p == "osmesa":
        return _osmesa_context()
    try:
        return _egl_context(torch_device)
    except RenderError as e:
        if p == "egl":
            raise
        try:
            ctx = _osmesa_context()
        except RenderError as e2:
            raise RenderError(f"{e}; OSMesa could not start either ({e2})") from None
        log.info("EGL could not start (%s): rendering with OSMesa", e)
        return ctx


class _OSMesaLoader:
    """What moderngl.init_context asks of a loader: GL function addresses, from OSMesaGetProcAddress."""

    def __init__(self, lib, current):
        self.lib, self.current = lib, current

    def __enter__(self):
        self.current()

    def __exit__(self, *args):
        pass

    def load_opengl_function(self, name: str) -> int:
        return self.lib.OSMesaGetProcAddress(name.encode()) or 0

    def release(self) -> None:
        pass


def _osmesa_context():
    if "osmesa" in _CONTEXTS:
        return _CONTEXTS["osmesa"]
    moderngl = _moderngl()
    name = os.environ.get("ROOMPAINTER_OSMESA_LIBRARY") or ctypes.util.find_library("OSMesa") or "libOSMesa.so.8"
    try:
        lib = ctypes.CDLL(name)
        lib.OSMesaCreateContextAttribs.restype = ctypes.c_void_p
        lib.OSMesaCreateContextAttribs.argtypes = [ctypes.POINTER(ctypes.c_int), ctypes.c_void_p]
        lib.OSMesaMakeCurrent.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int]
        lib.OSMesaGetProcAddress.restype = ctypes.c_void_p
        lib.OSMesaGetProcAddress.argtypes = [ctypes.c_char_p]
    except (OSError, AttributeError):
        raise RenderError(f"OSMesa is not available ({name} not found): {OSMESA_HELP}") from None
    _import_llvm_users_first()
    # OSMESA_FORMAT RGBA, 24-bit depth, core profile 3.3 (the shaders' #version 330).
    attrs = (ctypes.c_int * 11)(0x22, 0x1908, 0x30, 24, 0x33, 0x34, 0x36, 3, 0x37, 3, 0)
    handle = lib.OSMesaCreateContextAttribs(attrs, None)
    if not handle:
        raise RenderError(f"OSMesa could not make a GL 3.3 core context: {OSMESA_HELP}")
    # Every drawing goes to moderngl's own framebuffers; the context's buffer only has to exist (kept alive).
    buf = (ctypes.c_ubyte * (4 * 4 * 4))()

    def current() -> None:
        if not lib.OSMesaMakeCurrent(handle, buf, 0x1401, 4, 4):
            raise RenderError(f"OSMesa could not make its context current: {OSMESA_HELP}")

    current()
    try:
        moderngl.init_context(_OSMesaLoader(lib, current))
        ctx = moderngl.get_context()
    except Exception as e:  # noqa: BLE001 - moderngl raises plain Exceptions for a context it cannot use
        raise RenderError(f"OSMesa could not start ({str(e).strip().splitlines()[0] if str(e).strip() else e!r}): "
                          f"{OSMESA_HELP}") from None
    ctx.extra = {"platform": "osmesa", "keep": (lib, handle, buf)}
    _CONTEXTS["osmesa"] = ctx
    log.debug("OSMesa context: %s / %s", ctx.info.get("GL_VENDOR"), ctx.info.get("GL_RENDERER"))
    return ctx


def _moderngl():
    try:
        # the GL context is made on first use (EGL or OSMesa)
        import moderngl
    except ImportError as e:
        raise RenderError(f"moderngl is not installed ({e}); pip install moderngl, or use --backend torch") from None
    return moderngl


def _egl_context(torch_device: str | None):
    dev = choose_egl_device(torch_device)
    if dev in _CONTEXTS:
        return _CONTEXTS[dev]
    moderngl = _moderngl()
    if ctypes.util.find_library("EGL") is None and not os.path.exists("/usr/lib/x86_64-linux-gnu/libEGL.so.1"):
        raise RenderError(f"libEGL.so.1 not found: {EGL_HELP}")
    _import_llvm_users_first()
    kw = {"standalone": True, "backend": "egl", "require": 330}
    if dev is not None:
        kw["device_index"] = dev
    try:
        ctx = moderngl.create_context(**kw)
    except Exception as e:  # noqa: BLE001 - glcontext raises plain Exceptions with the EGL error text
        msg = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise RenderError(f"EGL could not start ({msg}): {EGL_HELP}") from None
    ctx.extra = {"platform": "egl"}
    _CONTEXTS[dev] = ctx
    log.debug("EGL context: %s / %s", ctx.info.get("GL_VENDOR"), ctx.info.get("GL_RENDERER"))
    return ctx


def context_info(ctx) -> dict:
    platform = (ctx.extra or {}).get("platform", "egl")
    return {"platform": platform, "vendor": ctx.info.get("GL_VENDOR"), "renderer": ctx.info.get("GL_RENDERER"),
            "version": ctx.info.get("GL_VERSION"), "max_texture_size": int(ctx.info.get("GL_MAX_TEXTURE_SIZE", 0)),
            "egl_device": os.environ.get("ROOMPAINTER_EGL_DEVICE", "default") if platform == "egl" else None}
