"""Evaluate one GLSL hook on arrays of inputs, on the GL device: one call per texel of a float target.

This is how a hook is checked alone against its oracle: the inputs go up as RGBA32F textures, the hook runs in
`probe_main.glsl` inside the same include step as in a render, and the outputs come back as numpy, with the
flag that says whether the hook is still a stub.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import moderngl
import numpy as np

from framework.gpu.resources import compile_program
from framework.shaders.compose import compose

MAX_WIDTH = 1024  # inputs per row of the probe's target
_FILTERS = {"nearest": (moderngl.NEAREST, moderngl.NEAREST), "linear": (moderngl.LINEAR, moderngl.LINEAR),
            "trilinear": (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)}  # (min, mag)


class LoopBudgetExceeded(Exception):
    """A probed hook ran its loops past their budget (hook_support.glsl): it would hang a GPU."""


@dataclass(frozen=True)
class ProbeResult:
    values: np.ndarray  # (N, 4) float32: the hook's result widened to vec4 (probe_main.glsl's texgl_out)
    not_implemented: np.ndarray  # (N,) bool: the hook returned TEXGL_TODO(...) for this input

    @property
    def implemented(self) -> bool:
        return not bool(self.not_implemented.any())


class Prober:
    """Runs probes on one context; programs are cached by source, targets by size."""

    def __init__(self, gl: moderngl.Context) -> None:
        self.gl = gl
        self._programs: dict[str, moderngl.Program] = {}
        self.compiled = 0

    def release(self) -> None:
        """Free the compiled programs (the next submission's hooks are other programs)."""
        for program in self._programs.values():
            program.release()
        self._programs.clear()

    def _program(self, hook_file: Path, call: str) -> moderngl.Program:
        search = {"hooks/probed.glsl": hook_file}
        vertex = compose(["fullscreen_vertex.glsl"])
        fragment = compose(["hook_support.glsl", "hooks/probed.glsl", "probe_main.glsl"],
                           defines={"TEXGL_PROBE_CALL": call}, search=search)
        key = vertex.text + fragment.text
        if key not in self._programs:
            self._programs[key] = compile_program(self.gl, vertex, fragment)
            self.compiled += 1
        return self._programs[key]

    def run(self, hook_file: Path, call: str, args: list[np.ndarray],
            texture: np.ndarray | list[np.ndarray] | None = None,
            texture_mipmaps: bool = False, texture_filter: str | None = None,
            texture_repeat: bool = True) -> ProbeResult:
        """`call` is GLSL reading argument k as `texgl_arg(k)` (a vec4), e.g. `sphere_uv(texgl_arg(0).xyz)`.

        args: up to 4 arrays of shape (N,) or (N, c≤4), one row per call. texture: an optional (H, W, 4) image
        (row 0 = t = 0 here, as GL stores it) bound as `u_probe_texture`; texture_mipmaps gives it GL's pyramid, read
        as the renderer reads 03's pyramid (framework.gpu.prefiltered.PYRAMID_SAMPLER: LINEAR_MIPMAP_NEAREST);
        texture_filter "nearest", "linear" or "trilinear" (LINEAR_MIPMAP_LINEAR, with mipmaps) sets its filter
        instead (for a call that uses `texture()`; texelFetch ignores it), texture_repeat False makes it
        CLAMP_TO_EDGE instead of REPEAT. An integer `texture` (64-bit: 03's summed-area table,
        build_sat's uint64 table) goes up instead as two RGBA32UI textures, its low and high 32-bit words, bound
        as `u_probe_sat_lo` and `u_probe_sat_hi` (framework.gpu.prefiltered.split_words). A (D, H, W, 4) float
        `texture` (07's volume, [k][j][i] = texel (i, j, k)) goes up as a 3D texture bound as `u_probe_volume`. A
        list of images is a mip pyramid, level 0 first, uploaded level by level as the renderer uploads 03's
        (upload_pyramid).
        """
        gl = self.gl
        rows = [np.asarray(a, dtype=np.float32).reshape(len(a), -1) for a in args]
        n = len(rows[0])
        if n == 0 or any(len(r) != n for r in rows) or len(rows) > 4 or any(r.shape[1] > 4 for r in rows):
            raise ValueError("probe arguments: 1 to 4 arrays of equal length N > 0, each (N,) or (N, ≤4)")
        width = min(n, MAX_WIDTH)
        height = math.ceil(n / width)
        program = self._program(Path(hook_file), call)

        resources = []
        for k, r in enumerate(rows):
            padded = np.zeros((width * height, 4), dtype=np.float32)
            padded[:n, : r.shape[1]] = r
            tex = gl.texture((width, height), 4, padded.tobytes(), dtype="f4")
            tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
            tex.use(k)
            resources.append(tex)
            if f"u_arg{k}" in program:
                program[f"u_arg{k}"].value = k
        pyramid = isinstance(texture, list)
        volume = texture is not None and not pyramid and np.ndim(texture) == 4
        integer = texture is not None and not pyramid and np.asarray(texture).dtype.kind in "iu"
        if integer or "u_probe_sat_lo" in program:  # an inactive-type sampler must not share unit 0 with u_arg0
            from framework.gpu.prefiltered import split_words, upload_words

            table = np.asarray(texture) if integer else np.zeros((1, 1, 4), np.uint64)
            for unit, (name, words) in enumerate(zip(("u_probe_sat_lo", "u_probe_sat_hi"), split_words(table)), 5):
                tex = upload_words(gl, words)
                tex.use(unit)
                resources.append(tex)
                if name in program:
                    program[name].value = unit
        if volume:  # (D, H, W, 4), as 07's u_probe_volume
            vol = np.ascontiguousarray(texture, dtype=np.float32)
            tex = gl.texture3d(vol.shape[2::-1], 4, vol.tobytes(), dtype="f4")
            tex.filter = _FILTERS[texture_filter or "nearest"]
            tex.repeat_x = tex.repeat_y = tex.repeat_z = texture_repeat
            tex.use(7)
            resources.append(tex)
            if "u_probe_volume" in program:
                program["u_probe_volume"].value = 7
        elif pyramid or (texture is not None and not integer):
            if pyramid:
                from framework.gpu.prefiltered import upload_pyramid

                tex = upload_pyramid(gl, texture)
            else:
                img = np.ascontiguousarray(texture, dtype=np.float32)
                tex = gl.texture((img.shape[1], img.shape[0]), 4, img.tobytes(), dtype="f4")
                if texture_mipmaps:  # GL's own pyramid, with the sampler state the renderer gives 03's pyramid
                    from framework.gpu.prefiltered import PYRAMID_SAMPLER

                    tex.build_mipmaps()
                    tex.filter = PYRAMID_SAMPLER.filter
            if texture_filter is not None:
                tex.filter = _FILTERS[texture_filter]
            tex.repeat_x = tex.repeat_y = texture_repeat
            tex.use(4)
            resources.append(tex)
            if "u_probe_texture" in program:
                program["u_probe_texture"].value = 4

        targets = [gl.texture((width, height), 4, dtype="f4") for _ in range(2)]
        fbo = gl.framebuffer(color_attachments=targets)
        vao = gl.vertex_array(program, [])
        try:
            fbo.use()
            gl.viewport = (0, 0, width, height)
            gl.disable(moderngl.DEPTH_TEST)
            fbo.clear(0.0, 0.0, 0.0, 0.0)
            vao.render(moderngl.TRIANGLES, vertices=3)
            out = [np.frombuffer(fbo.read(components=4, dtype="f4", attachment=i), dtype=np.float32)
                   .reshape(-1, 4)[:n].copy() for i in range(2)]
        finally:
            for obj in (vao, fbo, *targets, *resources):
                obj.release()
        over = out[1][:, 1] > 0.5
        if over.any():
            raise LoopBudgetExceeded(f"{int(over.sum())} of {n} calls ran their loops past TEXGL_LOOP_BUDGET "
                                     "iterations (hook_support.glsl): an endless loop?")
        return ProbeResult(values=out[0], not_implemented=out[1][:, 0] > 0.5)
