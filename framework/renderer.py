"""Carries out a `RenderPlan`: the surfaces pass into a float32 framebuffer, then readback into an `Image`.

The renderer holds the context's GL state; everything it draws comes from the plan and the scene.
"""

from __future__ import annotations

import numpy as np
import moderngl

from framework.camera import gl_bytes, model_matrix, normal_matrix, view_projection
from framework.gpu.resources import HookResolver, Resources
from framework.image import Image
from framework.plan import RenderPlan, make_plan
from framework.platforms import Context
from framework.scene.schema import Light, Scene

MAX_LIGHTS = 8  # lighting.glsl's TEXGL_MAX_LIGHTS


def _set(program: moderngl.Program, name: str, value: object) -> None:
    """Set a uniform the variant uses; a variant without it (optimised away, or another feature's) skips it."""
    if name in program:
        uniform = program[name]
        if isinstance(value, bytes):
            uniform.write(value)
        else:
            uniform.value = value


def _light_uniforms(lights: tuple[Light, ...]) -> dict[str, object]:
    kinds = np.zeros(MAX_LIGHTS, dtype="i4")
    vecs = np.zeros((MAX_LIGHTS, 3), dtype="f4")
    colours = np.zeros((MAX_LIGHTS, 3), dtype="f4")
    for i, light in enumerate(lights[:MAX_LIGHTS]):
        kinds[i] = 0 if light.kind == "directional" else 1
        vecs[i] = light.direction if light.kind == "directional" else light.position
        colours[i] = np.asarray(light.colour) * light.intensity
    return {"u_light_count": min(len(lights), MAX_LIGHTS), "u_light_kind": kinds.tobytes(),
            "u_light_vec": vecs.tobytes(), "u_light_colour": colours.tobytes()}


class Renderer:
    def __init__(self, context: Context, hooks: HookResolver | None = None, python_hooks=None) -> None:
        self.context = context
        self.gl = context.gl
        self.resources = Resources(self.gl, hooks, python_hooks)

    def render(self, scene: Scene, plan: RenderPlan | None = None) -> Image:
        plan = plan or make_plan(scene)
        w, h = plan.size
        gl = self.gl
        fbo = self.resources.framebuffer((w, h))
        fbo.use()
        gl.viewport = (0, 0, w, h)
        gl.enable(moderngl.DEPTH_TEST)
        gl.disable(moderngl.CULL_FACE)
        fbo.clear(*scene.background, 1.0, depth=1.0)
        frame = {"u_view_proj": gl_bytes(view_projection(scene.camera, w / h)),
                 "u_camera_pos": tuple(float(c) for c in scene.camera.eye), **_light_uniforms(scene.lights)}

        for draw in plan.draws:
            obj = scene.objects[draw.object]
            mat = obj.material
            program = self.resources.program(plan.programs[draw.program])
            model = model_matrix(obj.transform)
            uniforms = {**frame, "u_model": gl_bytes(model), "u_normal_matrix": gl_bytes(normal_matrix(model)),
                        "u_base_colour": mat.colour, "u_ambient": mat.ambient, "u_specular": mat.specular,
                        "u_shininess": mat.shininess}
            if draw.texture is not None:
                tplan = plan.textures[draw.texture]
                if tplan.prefiltered:  # 03: what the student's numpy hook built (prefiltered.py says how it is read)
                    pre = self.resources.prefiltered(tplan)
                    pre.texture.use(0)
                    if pre.texture_hi is not None:  # the summed-area table: low words on unit 0, high on 1
                        pre.texture_hi.use(1)
                        uniforms.update(u_sat_lo=0, u_sat_hi=1)
                    uniforms.update(u_base_size=pre.base_size, u_max_level=float(pre.max_level),
                                    u_sat_scale=pre.scale, u_prefilter_todo=pre.todo)
                else:
                    self.resources.texture(tplan).use(0)
                self.resources.sampler(tplan).use(0)
                uniforms.update(u_texture=0, u_repeat=mat.texture.repeat, u_lod_bias=mat.texture.lod_bias)
            for name, value in uniforms.items():
                _set(program, name, value)
            self.resources.vertex_array(program, plan.meshes[draw.mesh]).render(moderngl.TRIANGLES)

        gl.clear_samplers(0, 1)  # a bound sampler object overrides texture state for whoever draws next
        raw = bytearray(w * h * 16)
        fbo.read_into(raw, components=4, dtype="f4")
        pixels = np.frombuffer(raw, dtype=np.float32).reshape(h, w, 4)[::-1]  # GL's row 0 is the bottom
        return Image(pixels, {"scene": plan.scene, "backend": self.context.backend,
                              "renderer": gl.info["GL_RENDERER"], "features": list(plan.features)})
