"""Headless OpenGL contexts for the renderer: EGL first, OSMesa as the fallback.

Every renderer API takes a ``moderngl.Context``; this module only makes one when nobody else
(the editor's QOpenGLWidget) provides it. ``SHAZZAM_GL=egl|osmesa|native`` forces a back end.
On Windows and macOS, where neither EGL nor OSMesa is usual, the platform's own standalone
context (WGL, CGL: moderngl's default) comes first; on Linux it is the last resort (GLX needs
an X display).

EGL goes through glcontext (moderngl's standalone context). glcontext has no OSMesa back end,
so OSMesa is driven through ctypes: a core-profile context made current on a small client-side
buffer (we never draw to it: every render goes to our own framebuffers), and moderngl loads its
GL entry points through ``OSMesaGetProcAddress``.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys

import moderngl

BACKENDS = ("egl", "osmesa", "native")


def default_order(platform: str = sys.platform) -> tuple[str, ...]:
    """The back ends to try, best first, on a platform (`sys.platform`'s spelling)."""
    if platform.startswith(("win", "darwin")):
        return ("native", "egl", "osmesa")
    return BACKENDS
_GL_VERSION = 330
_MISSING_HELP = (
    "no headless OpenGL 3.3 context could be created; it needs Mesa's libEGL.so.1 and libGL.so.1 "
    "(Debian/Ubuntu packages libegl1 libgl1) or libOSMesa.so (package libosmesa6)"
)

# OSMesa's constants (GL/osmesa.h).
_OSMESA_FORMAT = 0x22
_OSMESA_RGBA = 0x1908
_OSMESA_DEPTH_BITS = 0x30
_OSMESA_STENCIL_BITS = 0x31
_OSMESA_ACCUM_BITS = 0x32
_OSMESA_PROFILE = 0x33
_OSMESA_CORE_PROFILE = 0x34
_OSMESA_CONTEXT_MAJOR_VERSION = 0x36
_OSMESA_CONTEXT_MINOR_VERSION = 0x37
_GL_UNSIGNED_BYTE = 0x1401


class ContextError(RuntimeError):
    """No OpenGL context could be made; the message says what is missing."""


def create_context(prefer: str | None = None) -> moderngl.Context:
    """A headless OpenGL 3.3+ core context: ``prefer`` (or ``$SHAZZAM_GL``) forces a back end,
    otherwise EGL with OSMesa as the fallback. Raises ContextError naming what is missing."""
    forced = prefer or os.environ.get("SHAZZAM_GL") or None
    if forced is not None and forced not in BACKENDS:
        raise ContextError(f"unknown OpenGL back end {forced!r} (SHAZZAM_GL must be one of {', '.join(BACKENDS)})")
    order = (forced,) if forced else default_order()
    makers = {"egl": _egl_context, "osmesa": _osmesa_context, "native": _native_context}
    failures: list[str] = []
    for name in order:
        try:
            return makers[name]()
        except Exception as exc:  # each back end fails in its own way (OSError, moderngl.Error, ...)
            failures.append(f"{name}: {exc}")
    raise ContextError(f"{_MISSING_HELP}. Tried {'; '.join(failures)}")


def backend_of(ctx: moderngl.Context) -> str:
    """'egl', 'osmesa', 'native', or 'external' for a context this module did not make."""
    extra = ctx.extra if isinstance(ctx.extra, dict) else {}
    return extra.get("shazzam_gl", "external")


def _egl_context() -> moderngl.Context:
    if ctypes.util.find_library("EGL") is None:
        raise ContextError("libEGL.so.1 not found (package libegl1)")
    ctx = moderngl.create_standalone_context(require=_GL_VERSION, backend="egl")
    ctx.extra = {"shazzam_gl": "egl"}
    return ctx


def _native_context() -> moderngl.Context:
    ctx = moderngl.create_standalone_context(require=_GL_VERSION)
    ctx.extra = {"shazzam_gl": "native"}
    return ctx


class _OSMesaLoader:
    """What moderngl asks of a context loader: GL entry points, plus enter/exit/release hooks."""

    def __init__(self) -> None:
        path = ctypes.util.find_library("OSMesa") or "libOSMesa.so.8"
        try:
            lib = ctypes.CDLL(path)
        except OSError as exc:
            raise ContextError("libOSMesa.so not found (package libosmesa6)") from exc
        lib.OSMesaCreateContextAttribs.restype = ctypes.c_void_p
        lib.OSMesaCreateContextAttribs.argtypes = [ctypes.POINTER(ctypes.c_int), ctypes.c_void_p]
        lib.OSMesaMakeCurrent.restype = ctypes.c_ubyte
        lib.OSMesaMakeCurrent.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_int]
        lib.OSMesaGetProcAddress.restype = ctypes.c_void_p
        lib.OSMesaGetProcAddress.argtypes = [ctypes.c_char_p]
        lib.OSMesaDestroyContext.argtypes = [ctypes.c_void_p]
        attribs = [
            _OSMESA_FORMAT, _OSMESA_RGBA,
            _OSMESA_DEPTH_BITS, 0, _OSMESA_STENCIL_BITS, 0, _OSMESA_ACCUM_BITS, 0,
            _OSMESA_PROFILE, _OSMESA_CORE_PROFILE,
            _OSMESA_CONTEXT_MAJOR_VERSION, 3, _OSMESA_CONTEXT_MINOR_VERSION, 3,
            0,
        ]  # fmt: skip
        handle = lib.OSMesaCreateContextAttribs((ctypes.c_int * len(attribs))(*attribs), None)
        if not handle:
            raise ContextError("OSMesaCreateContextAttribs gave no OpenGL 3.3 core context")
        self._lib = lib
        self._handle: int | None = handle
        # A 1x1 colour buffer keeps OSMesa happy; all real drawing targets our own framebuffers.
        self._buffer = (ctypes.c_ubyte * 4)()
        self.__enter__()

    def load_opengl_function(self, name: str) -> int:
        return self._lib.OSMesaGetProcAddress(name.encode()) or 0

    def __enter__(self) -> None:
        if self._handle and not self._lib.OSMesaMakeCurrent(self._handle, self._buffer, _GL_UNSIGNED_BYTE, 1, 1):
            raise ContextError("OSMesaMakeCurrent failed")

    def __exit__(self, *args: object) -> None:
        return None

    def release(self) -> None:
        if self._handle:
            self._lib.OSMesaDestroyContext(self._handle)
            self._handle = None


def _osmesa_context() -> moderngl.Context:
    loader = _OSMesaLoader()
    moderngl.init_context(loader=loader)
    ctx = moderngl.get_context()
    if ctx.version_code < _GL_VERSION:
        raise ContextError(f"OSMesa gives OpenGL {ctx.version_code}, 330 is needed")
    # The loader owns the OSMesa context and its buffer: keep it alive as long as the context.
    ctx.extra = {"shazzam_gl": "osmesa", "loader": loader}
    return ctx
