"""One frame being rendered: what every pass reads (scene, plan, resources) and what passes leave for later
ones (`targets`), and `draw`, the one place that draws a plan's objects: the surfaces pass calls it with the
scene's camera, a capture or a jittered pass with another camera or projection."""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Protocol

import moderngl
import numpy as np

from framework.camera import gl_bytes, model_matrix, normal_matrix
from framework.gpu.resources import Resources
from framework.plan.types import DrawPlan, RenderPlan
from framework.scene.schema import MAX_LIGHTS, Light, Object, Scene


class BindUnit(Protocol):
    """The render side of a feature unit (framework/features/base.py): what it binds for one draw. The frame is
    given the units by name (the renderer passes them) and imports none of them, so imports run one way."""

    def bind(self, frame: Frame, draw: DrawPlan, obj: Object, binder: Binder) -> None: ...


def set_uniform(program: moderngl.Program, name: str, value: object) -> None:
    """Set a uniform the variant uses; a variant without it (optimised away, or another feature's) skips it."""
    if name in program:
        uniform = program[name]
        if isinstance(value, bytes):
            uniform.write(value)
        else:
            uniform.value = value


def light_uniforms(lights: tuple[Light, ...]) -> dict[str, object]:
    kinds = np.zeros(MAX_LIGHTS, dtype="i4")
    vecs = np.zeros((MAX_LIGHTS, 3), dtype="f4")
    colours = np.zeros((MAX_LIGHTS, 3), dtype="f4")
    for i, light in enumerate(lights[:MAX_LIGHTS]):
        kinds[i] = 0 if light.kind == "directional" else 1
        vecs[i] = light.direction if light.kind == "directional" else light.position
        colours[i] = np.asarray(light.colour) * light.intensity
    return {"u_light_count": min(len(lights), MAX_LIGHTS), "u_light_kind": kinds.tobytes(),
            "u_light_vec": vecs.tobytes(), "u_light_colour": colours.tobytes()}


@dataclass
class Binder:
    """What one draw binds: textures on consecutive units (with their sampler objects), and uniforms."""

    uniforms: dict[str, object] = field(default_factory=dict)
    units: int = 0  # texture units taken so far
    sampled: list[int] = field(default_factory=list)  # units with a sampler object bound

    def texture(self, name: str, texture: moderngl.Texture | moderngl.TextureCube | moderngl.Texture3D,
                sampler: moderngl.Sampler | None = None) -> int:
        """Bind `texture` (and `sampler`) to the next free unit, and the sampler uniform `name` to it."""
        unit = self.units
        self.units += 1
        texture.use(unit)
        if sampler is not None:
            sampler.use(unit)
            self.sampled.append(unit)
        self.uniforms[name] = unit
        return unit

    def set(self, **uniforms: object) -> None:
        self.uniforms.update(uniforms)


@dataclass
class Frame:
    gl: moderngl.Context
    resources: Resources
    scene: Scene
    plan: RenderPlan
    units: Mapping[str, BindUnit] = field(default_factory=dict)  # every unit a draw of the plan names
    targets: dict[str, object] = field(default_factory=dict)
    counters: Counter[str] = field(default_factory=Counter)

    @property
    def size(self) -> tuple[int, int]:
        return self.plan.size

    def draw(self, draws: Iterable[DrawPlan], target: moderngl.Framebuffer, viewport: tuple[int, int, int, int],
             view_proj: np.ndarray, eye: tuple[float, float, float], *, clear: bool = True,
             uniforms: dict[str, object] | None = None) -> None:
        """Draw `draws` into `target` as seen through `view_proj` from `eye`, each with its unit's bindings."""
        gl, scene = self.gl, self.scene
        target.use()
        gl.viewport = viewport
        gl.enable(moderngl.DEPTH_TEST)
        gl.disable(moderngl.CULL_FACE)
        if clear:
            target.clear(*scene.background, 1.0, depth=1.0, viewport=viewport)
        common = {"u_view_proj": gl_bytes(view_proj), "u_camera_pos": tuple(float(c) for c in eye),
                  **light_uniforms(scene.lights), **(uniforms or {})}
        sampled: set[int] = set()
        for draw in draws:
            obj = scene.objects[draw.object]
            mat = obj.material
            program = self.resources.program(self.plan.programs[draw.program])
            model = model_matrix(obj.transform)
            binder = Binder({**common, "u_model": gl_bytes(model), "u_normal_matrix": gl_bytes(normal_matrix(model)),
                             "u_base_colour": mat.colour, "u_ambient": mat.ambient, "u_specular": mat.specular,
                             "u_shininess": mat.shininess})
            for name, _ in draw.units:
                self.units[name].bind(self, draw, obj, binder)
            for name, value in binder.uniforms.items():
                set_uniform(program, name, value)
            sampled.update(binder.sampled)
            self.resources.vertex_array(program, self.plan.meshes[draw.mesh]).render(moderngl.TRIANGLES)
        if sampled:  # a bound sampler object overrides texture state for whoever draws next
            gl.clear_samplers(0, max(sampled) + 1)
