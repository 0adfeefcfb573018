"""The "environment_capture" pass: each of the plan's environments as the six faces' strip, and a sphere map
derived from it where a draw looks one up; what it makes is cached by content (Resources.cached), so a steady
frame (`texgl view`, a second render) and two mirrors at one centre reuse one capture.

A capture draws the scene without its reflective objects (the slides' "une image de la scène (sans l'objet
réfléchissant)") into six 90° views from the object's centre: that is why a mirror never reflects itself, and why
a near object is reflected as seen from the centre, not from the surface point (README: the limits).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import moderngl
import numpy as np

from framework.camera import gl_bytes, view_rotation
from framework.features.environment.cameras import face_view_projection
from framework.features.environment.files import equirectangular_strip, face_strip
from framework.features.environment.plan import CAPTURE, EnvironmentPlan, EnvironmentSource
from framework.gpu.resources import compile_program
from framework.passes import register
from framework.shaders.compose import compose

if TYPE_CHECKING:  # the frame imports the feature units: this module is one of them
    from framework.passes.frame import Frame
    from framework.plan.types import PassPlan
    from framework.scene.schema import Camera

TEXTURE_CUBE_MAP_SEAMLESS = 0x884F  # LINEAR in the cube map reads across faces when deriving the sphere map


@dataclass(frozen=True)
class Made:
    strip: moderngl.Texture  # (w, 6w) float32: the six faces
    sphere: moderngl.Texture | None  # (2w, 2w) float32, for the scene's camera


def sampler(frame: Frame) -> moderngl.Sampler:
    """LINEAR, clamped: for the sphere map inside its disc (the strip is read with texelFetch, which ignores it)."""
    return frame.resources.cached(("environment_sampler",), lambda: frame.gl.sampler(
        filter=(moderngl.LINEAR, moderngl.LINEAR), repeat_x=False, repeat_y=False))


def view_rotation_bytes(camera: Camera) -> bytes:
    return gl_bytes(view_rotation(camera))


def _captured(frame: Frame):
    return [d for d in frame.plan.draws if d.unit("environment") is None]


def _content(frame: Frame) -> tuple:
    """What a capture shows, as a key: the drawn objects with their meshes, textures and compiled programs (a
    student's hook edited between frames is another program), the lights, the background, the depth range."""
    plan, scene = frame.plan, frame.scene
    draws = tuple((scene.objects[d.object], plan.meshes[d.mesh], d.units,
                   None if d.texture is None else plan.textures[d.texture],
                   id(frame.resources.program(plan.programs[d.program]))) for d in _captured(frame))
    return draws, scene.lights, scene.background, scene.camera.near, scene.camera.far


def _capture(frame: Frame, source: EnvironmentSource) -> moderngl.Texture:
    w, gl, camera = source.size, frame.gl, frame.scene.camera
    strip = gl.texture((w, 6 * w), 4, dtype="f4")
    depth = gl.depth_renderbuffer((w, 6 * w))
    fbo = gl.framebuffer(color_attachments=[strip], depth_attachment=depth)
    try:
        for face in range(6):
            frame.draw(_captured(frame), fbo, (0, face * w, w, w),
                       face_view_projection(face, source.centre, camera.near, camera.far), source.centre)
    finally:
        fbo.release()
        depth.release()
    frame.counters["environment_faces"] += 6
    return strip


def _from_files(frame: Frame, source: EnvironmentSource) -> moderngl.Texture:
    if source.kind == "faces":
        pixels = face_strip(source.files, source.where)
    else:
        pixels = equirectangular_strip(source.files[0], source.size, source.where)
    w = pixels.shape[1]
    return frame.gl.texture((w, 6 * w), 4, np.ascontiguousarray(pixels).tobytes(), dtype="f4")


def _file_key(source: EnvironmentSource) -> tuple:
    stats = tuple((f, Path(f).stat().st_size, Path(f).stat().st_mtime_ns) for f in source.files)
    return ("environment_file", source, stats)


def strip_texture(frame: Frame, source: EnvironmentSource) -> moderngl.Texture:
    if source.kind == "capture":
        return frame.resources.cached((CAPTURE, source, _content(frame)), lambda: _capture(frame, source))
    return frame.resources.cached(_file_key(source), lambda: _from_files(frame, source))


def _sphere_map(frame: Frame, strip: moderngl.Texture) -> moderngl.Texture:
    gl = frame.gl
    w = strip.width
    faces = np.frombuffer(strip.read(), dtype=np.float32).reshape(6, w, w, 4)
    cube = gl.texture_cube((w, w), 4, dtype="f4")
    for face in range(6):
        cube.write(face, np.ascontiguousarray(faces[face]).tobytes())
    cube.filter = (moderngl.LINEAR, moderngl.LINEAR)
    program = frame.resources.cached(("environment_program",), lambda: compile_program(
        gl, compose(["fullscreen_vertex.glsl"]), compose(["environment/sphere_from_cube.glsl"])), framework_owned=True)
    size = 2 * w
    sphere = gl.texture((size, size), 4, dtype="f4")
    fbo = gl.framebuffer(color_attachments=[sphere])
    vao = gl.vertex_array(program, [])
    try:
        gl.enable_direct(TEXTURE_CUBE_MAP_SEAMLESS)
        fbo.use()
        gl.viewport = (0, 0, size, size)
        gl.disable(moderngl.DEPTH_TEST)
        cube.use(0)
        program["u_cube"].value = 0
        program["u_size"].value = (size, size)
        program["u_eye_to_world"].write(gl_bytes(view_rotation(frame.scene.camera).T))
        vao.render(moderngl.TRIANGLES, vertices=3)
    finally:
        gl.disable_direct(TEXTURE_CUBE_MAP_SEAMLESS)
        for made in (vao, fbo, cube):
            made.release()
    frame.counters["environment_spheres"] += 1
    return sphere


def sphere_texture(frame: Frame, strip: moderngl.Texture) -> moderngl.Texture:
    """The sphere map of `strip` for the scene's camera (GL's sphere map is in eye space)."""
    key = ("environment_sphere", id(strip), view_rotation_bytes(frame.scene.camera))
    return frame.resources.cached(key, lambda: _sphere_map(frame, strip))


@register(CAPTURE)
def environment_capture(frame: Frame, step: PassPlan) -> None:
    env: EnvironmentPlan = frame.plan.unit("environment")
    made = {}
    for source, sphere in zip(env.sources, env.spheres):
        strip = strip_texture(frame, source)
        made[source] = Made(strip, sphere_texture(frame, strip) if sphere else None)
    frame.targets[CAPTURE] = made
