"""OSMesa context through ctypes: Mesa renders into a buffer in memory, with no display and no EGL.

moderngl cannot find OSMesa by itself; it takes a loader whose `load_opengl_function(name)` returns
`OSMesaGetProcAddress(name)`, once a core-profile context is current on a buffer.
"""

from __future__ import annotations

import ctypes
import ctypes.util

import moderngl

from framework.platforms import BackendUnavailable, Context, check_version

# OSMesa attribute names (GL/osmesa.h)
OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, OSMESA_PROFILE, OSMESA_CORE_PROFILE = 0x22, 0x1908, 0x30, 0x33, 0x34
OSMESA_CONTEXT_MAJOR_VERSION, OSMESA_CONTEXT_MINOR_VERSION = 0x36, 0x37
GL_UNSIGNED_BYTE = 0x1401


class _OSMesa:
    """Owns the OSMesa context and the 1×1 buffer it is current on (texgl renders into its own framebuffers)."""

    def __init__(self) -> None:
        path = ctypes.util.find_library("OSMesa")
        if path is None:
            raise BackendUnavailable("libOSMesa.so is not installed. Install the Debian package libosmesa6.")
        lib = ctypes.CDLL(path)
        lib.OSMesaCreateContextAttribs.restype = ctypes.c_void_p
        lib.OSMesaCreateContextAttribs.argtypes = [ctypes.POINTER(ctypes.c_int), ctypes.c_void_p]
        lib.OSMesaMakeCurrent.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_int]
        lib.OSMesaGetProcAddress.restype = ctypes.c_void_p
        lib.OSMesaGetProcAddress.argtypes = [ctypes.c_char_p]
        lib.OSMesaDestroyContext.argtypes = [ctypes.c_void_p]
        attribs = [OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                   OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0]
        self.lib = lib
        self.handle = lib.OSMesaCreateContextAttribs((ctypes.c_int * len(attribs))(*attribs), None)
        if not self.handle:
            raise BackendUnavailable("OSMesaCreateContextAttribs could not create a 4.5 core context.")
        self.buffer = (ctypes.c_ubyte * 4)()
        if not lib.OSMesaMakeCurrent(self.handle, self.buffer, GL_UNSIGNED_BYTE, 1, 1):
            self.destroy()
            raise BackendUnavailable("OSMesaMakeCurrent failed.")

    def load_opengl_function(self, name: str) -> int:
        return self.lib.OSMesaGetProcAddress(name.encode()) or 0

    def release(self) -> None:  # called by moderngl when its context is released
        pass

    def destroy(self) -> None:
        if self.handle:
            self.lib.OSMesaDestroyContext(self.handle)
            self.handle = None


def create() -> Context:
    osmesa = _OSMesa()
    try:
        gl = moderngl.create_context(context=osmesa, require=450)
    except Exception as error:
        osmesa.destroy()
        raise BackendUnavailable(f"moderngl could not use the OSMesa context ({error}).") from None
    check_version(gl, "OSMesa")
    return Context(gl=gl, backend="osmesa", _keepalive=osmesa)
