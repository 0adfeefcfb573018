"""A displaced object's shading normal is the displaced surface's own (framework/features/bump/displace_vertex.glsl):
read back per vertex from the plan's own vertex stage (transform feedback), on a plane displaced by the analytic
height field `bumps` (h = sin²(π c s)·sin²(π c t)), against the exact normal of P + d·N; it differs from the
undisplaced normal, and a displace that moves inwards tilts it the other way (the normal comes from the hook)."""

from __future__ import annotations

import numpy as np
import pytest

from framework.gpu.resources import vertex_layout
from framework.hooks import SOLUTIONS, resolver
from framework.plan import make_plan
from framework.renderer import Renderer
from framework.scene import load_scene
from framework.shaders.compose import compose

pytestmark = pytest.mark.gl

SIZE, COUNT, SCALE, REPEAT, TEXELS = 2.0, 2, 0.08, (2.0, 1.0), 256
SCENE = f"""
size = [16, 16]
[camera]
eye = [0.0, -3.0, 3.0]
[[lights]]
direction = [0.0, 0.0, -1.0]
[[objects]]
shape = "plane"
params = {{ size = {SIZE}, segments = 12 }}
[objects.material.bump]
procedural = "bumps"
params = {{ size = {TEXELS}, count = {COUNT} }}
scale = {SCALE}
repeat = [{REPEAT[0]}, {REPEAT[1]}]
displace = true
tessellation = 2
"""
# The central differences of the bilinear heights one texel either side against the analytic slope: measured
# 0.015° at most (mean 0.0066°) on llvmpipe over 1,728 vertices; the displaced normals lean up to 23.5° from +z.
TOLERANCE_DEGREES = 0.05


def exact_normals(uv: np.ndarray) -> np.ndarray:
    """The unit normal of the plane P(u, v) = ((u − ½) SIZE, (v − ½) SIZE, 0) displaced by d = SCALE·h(u rs, v rt):
    (P_u + d_u z) × (P_v + d_v z) ∝ (−d_u / SIZE, −d_v / SIZE, 1)."""
    s, t = uv[:, 0] * REPEAT[0], uv[:, 1] * REPEAT[1]
    a, b = np.sin(np.pi * COUNT * s) ** 2, np.sin(np.pi * COUNT * t) ** 2
    da = np.pi * COUNT * np.sin(2 * np.pi * COUNT * s) * REPEAT[0]  # ∂a/∂u
    db = np.pi * COUNT * np.sin(2 * np.pi * COUNT * t) * REPEAT[1]
    n = np.stack([-SCALE * da * b / SIZE, -SCALE * a * db / SIZE, np.ones_like(s)], -1)
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def angles(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.sum(a * b, axis=-1)))


def vertex_outputs(gl_context, scene, hooks) -> tuple[np.ndarray, np.ndarray]:
    """(v_displaced_normal, v_uv) per vertex of the scene's first draw, from its own composed vertex stage with the
    unit's uniforms (as BumpMap.bind sets them)."""
    renderer = Renderer(gl_context, resolver(hooks, solution=True))
    plan = make_plan(scene)
    draw = plan.draws[0]
    program_plan, mesh_plan = plan.programs[draw.program], plan.meshes[draw.mesh]
    search = {f"hooks/{h.split('/')[1]}": renderer.resources.hooks(h) for h in program_plan.hooks}
    source = compose(list(program_plan.vertex_pieces), defines=dict(program_plan.defines), search=search)
    gl = renderer.gl
    program = gl.program(vertex_shader=source.text, varyings=["v_displaced_normal", "v_uv"])
    data = draw.unit("bump")
    tplan = plan.textures[data.height]
    renderer.resources.texture(tplan).use(0)
    renderer.resources.sampler(tplan).use(0)
    program["u_height"].value = 0
    program["u_bump_scale"].value = data.scale
    program["u_bump_repeat"].value = data.repeat
    vbo, _, _ = renderer.resources.mesh(mesh_plan)
    vertices = vbo.size // (4 * 14)  # position, normal, uv, P_u, P_v
    out = gl.buffer(reserve=vertices * 5 * 4)
    vao = gl.vertex_array(program, [(vbo, *vertex_layout(mesh_plan.attributes))], skip_errors=True)
    renderer.resources.framebuffer((1, 1)).use()  # a surfaceless context has no default framebuffer to bind
    vao.transform(out, mode=gl.POINTS, vertices=vertices)
    result = np.frombuffer(out.read(), np.float32).reshape(vertices, 5)
    for made in (vao, out, program):
        made.release()
    return result[:, :3].astype(np.float64), result[:, 3:].astype(np.float64)


@pytest.fixture(scope="module")
def plane(tmp_path_factory):
    path = tmp_path_factory.mktemp("displaced") / "plane.toml"
    path.write_text(SCENE)
    return load_scene(path)


def test_the_displaced_plane_shades_with_its_exact_normal(gl_context, plane):
    normals, uv = vertex_outputs(gl_context, plane, None)
    error = angles(normals, exact_normals(uv))
    lean = angles(normals, np.array([0.0, 0.0, 1.0]))
    print(f"\ndisplaced plane: {len(uv)} vertices, error max {error.max():.3g}° mean {error.mean():.3g}°, "
          f"lean from +z up to {lean.max():.3g}°")
    assert error.max() <= TOLERANCE_DEGREES
    assert np.allclose(np.linalg.norm(normals, axis=-1), 1.0, atol=1e-5)
    assert np.median(lean) > 5.0, "the shading normal is the undisplaced one"


def test_a_displace_moving_inwards_tilts_the_normal_the_other_way(gl_context, plane, tmp_path):
    solution = (SOLUTIONS / "04_bump" / "displace.glsl").read_text()
    (tmp_path / "displace.glsl").write_text(solution.replace("return p + d * n;", "return p - d * n;"))
    inwards, uv = vertex_outputs(gl_context, plane, tmp_path)
    exact = exact_normals(uv)
    mirrored = exact * np.array([-1.0, -1.0, 1.0])  # the normal of P − d·N
    leaning = angles(exact, np.array([0.0, 0.0, 1.0])) > 5.0
    assert angles(inwards, mirrored)[leaning].max() <= TOLERANCE_DEGREES
    assert angles(inwards, exact)[leaning].min() > 10.0
