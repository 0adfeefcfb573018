"""The "shadow_map" pass: the scene's draws, with their own programs (so a displacement moves what casts the
shadow too), into a depth texture from the light's side, orthographic over the square of half-width `extent`
around the camera's target; left in `frame.targets["shadow"]` for the surfaces."""

from __future__ import annotations

from dataclasses import dataclass

import moderngl
import numpy as np

from framework.camera import view_projection
from framework.passes import register
from framework.scene.schema import Camera

KIND = "shadow_map"
TARGET = "shadow"
DEPTH_RANGE = 4.0  # the light's near and far planes lie ±DEPTH_RANGE·extent from the target


@dataclass(frozen=True)
class MadeShadow:
    texture: moderngl.Texture
    light: int
    view_proj: np.ndarray  # world → the map's clip space
    bias: float  # in the map's depth units [0, 1]
    offset: float  # world units: 1.5 of the map's texels (shadow_lookup.glsl says why)


def light_camera(direction, target, extent: float) -> Camera:
    """An orthographic camera looking along the light's direction at the target, its box 2·extent wide."""
    d = np.asarray(direction, dtype=np.float64)
    d = d / np.linalg.norm(d)
    eye = np.asarray(target, dtype=np.float64) - d * DEPTH_RANGE * extent
    return Camera(kind="orthographic", eye=tuple(eye), target=tuple(target), up=(0.0, 0.0, 1.0), height=2 * extent,
                  near=0.0, far=2 * DEPTH_RANGE * extent)


def sampler(resources) -> moderngl.Sampler:
    """NEAREST, clamped, no comparison: the lookup piece compares depths itself (a plain sampler2D, so it may
    share unit numbering with the other units' sampler2Ds)."""
    def make() -> moderngl.Sampler:
        s = resources.gl.sampler(filter=(moderngl.NEAREST, moderngl.NEAREST), repeat_x=False, repeat_y=False)
        s.compare_func = ""
        return s
    return resources.cached(("shadow_sampler",), make)


@register(KIND)
def shadow_map(frame, step) -> None:
    index = step.param("light")
    light = frame.scene.lights[index]
    settings = light.shadow
    size = settings.size

    def make() -> moderngl.Framebuffer:
        depth = frame.gl.depth_texture((size, size))
        depth.compare_func = ""
        return frame.gl.framebuffer(depth_attachment=depth)

    fbo = frame.resources.cached(("shadow_map", size), make)
    camera = light_camera(light.direction, frame.scene.camera.target, settings.extent)
    view_proj = view_projection(camera, 1.0)
    frame.draw(frame.plan.draws, fbo, (0, 0, size, size), view_proj, camera.eye)
    frame.targets[TARGET] = MadeShadow(fbo.depth_attachment, index, view_proj, settings.bias / (camera.far - camera.near),
                                       1.5 * 2 * settings.extent / size)
    frame.counters["shadow_map"] += 1
