"""Headless OpenGL contexts: EGL surfaceless by default, OSMesa as the fallback (pyrender's platforms/ idea).

`create_context(backend)` returns a moderngl context on OpenGL ≥ 4.5 core. `backend` is "egl", "osmesa" or
"auto" (EGL, then OSMesa); the `TEXGL_BACKEND` environment variable sets the default.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import moderngl

from framework.errors import TexglError

BACKENDS = ("auto", "egl", "osmesa")
REQUIRED_GL = 450  # GLSL 4.50: textureQueryLod, texelFetch, compute shaders on llvmpipe and GPU drivers


class BackendUnavailable(TexglError):
    """A backend could not start; the message names what is missing and the Debian package providing it."""


@dataclass
class Context:
    """A moderngl context and the backend that made it. `release()` frees the GL objects and the context."""

    gl: moderngl.Context
    backend: str
    _keepalive: object = None  # OSMesa's context and buffer must outlive the GL context

    def release(self) -> None:
        self.gl.release()
        if hasattr(self._keepalive, "destroy"):
            self._keepalive.destroy()


def choose_backend(requested: str | None) -> str:
    name = (requested or os.environ.get("TEXGL_BACKEND") or "auto").lower()
    if name not in BACKENDS:
        source = "--backend" if requested else "TEXGL_BACKEND"
        raise TexglError(f'unknown backend "{name}"; allowed: {", ".join(BACKENDS)}', where=source)
    return name


def create_context(requested: str | None = None) -> Context:
    name = choose_backend(requested)
    from framework.platforms import egl, osmesa

    if name == "egl":
        return egl.create()
    if name == "osmesa":
        return osmesa.create()
    try:
        return egl.create()
    except BackendUnavailable as egl_error:
        try:
            return osmesa.create()
        except BackendUnavailable as osmesa_error:
            raise BackendUnavailable(
                "no headless OpenGL backend works here.\n"
                f"  EGL: {egl_error.detail}\n  OSMesa: {osmesa_error.detail}"
            ) from None


def check_version(gl: moderngl.Context, backend: str) -> None:
    if gl.version_code < REQUIRED_GL:
        raise BackendUnavailable(
            f"{backend} gave OpenGL {gl.version_code / 100:.1f} ({gl.info['GL_RENDERER']}); texgl needs 4.5 core. "
            "Install a newer Mesa (Debian: libgl1-mesa-dri) or a GPU driver."
        )
