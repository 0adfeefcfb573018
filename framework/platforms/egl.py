"""EGL surfaceless context: no display, no window; Mesa's llvmpipe without a GPU, the GPU's driver with one."""

from __future__ import annotations

import moderngl

from framework.platforms import BackendUnavailable, Context, check_version


def create() -> Context:
    try:
        gl = moderngl.create_context(standalone=True, backend="egl", require=450)
    except Exception as error:  # glcontext raises plain Exceptions whose text names the failing EGL call
        raise BackendUnavailable(
            f"EGL could not create an OpenGL 4.5 core context ({error}). "
            "Install the Debian packages libegl1 and libgl1-mesa-dri (Mesa's EGL and llvmpipe), "
            "or try --backend osmesa."
        ) from None
    check_version(gl, "EGL")
    return Context(gl=gl, backend="egl")
