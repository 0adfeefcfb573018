"""A displaced object's shading normal is the displaced surface's own (framework/features/bump/displace_vertex.glsl),
read back per vertex from the plan's own vertex stage (transform feedback), with the analytic height field
`bumps` (h = sin²(π c s)·sin²(π c t)) on a plane and a unit sphere, against the exact normal of P + d·N
(autograder/assignments/bump/oracle.py's displaced_normal, no term dropped): it differs from the undisplaced normal, on the
sphere from the first-order formula too (bump_normal's), and a displace that moves inwards tilts it the other way
(the normal comes from the student's hook); where the displaced differences degenerate, the undisplaced normal
stands in."""

from __future__ import annotations

import numpy as np
import pytest

from framework.gpu.resources import vertex_layout
from framework.hooks import SOLUTIONS, resolver
from autograder.assignments.bump import oracle
from framework.features import plan_scene
from framework.renderer import Renderer
from framework.scene import load_scene
from framework.shaders.compose import compose

pytestmark = pytest.mark.gl

COUNT, SCALE, REPEAT, TEXELS = 2, 0.14, (2.0, 1.0), 256  # bump_vs_displacement's heights, at half its count
SHAPES = {"plane": 'shape = "plane"\nparams = { size = 2.0, segments = 12 }\n[objects.material.bump]\ntessellation = 2',
          # tessellation 1: every vertex on the sphere itself, whose exact displaced normal the oracle knows
          "sphere": 'shape = "sphere"\nparams = { segments = 64, rings = 32 }\n[objects.material.bump]'}
SCENE = """
size = [16, 16]
[camera]
eye = [0.0, -3.0, 3.0]
[[lights]]
direction = [0.0, 0.0, -1.0]
[[objects]]
{shape}
procedural = "bumps"
params = {{ size = {texels}, count = {count} }}
scale = {scale}
repeat = [{repeat[0]}, {repeat[1]}]
displace = true
"""
# Central differences of the bilinear heights one texel either side against the analytic slopes, on llvmpipe:
# measured 0.020° at most on the plane (mean 0.011°, 1,536 vertices), 0.015° on the sphere (mean 0.0073°, 1,885);
# the first-order formula is 1.7° off on the sphere, and the normals lean up to 37° from the undisplaced ones.
TOLERANCE_DEGREES = 0.05


def bumps(u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(d, ∂d/∂u, ∂d/∂v) of d = SCALE·h(u·repeat_s, v·repeat_t), h the `bumps` procedure."""
    s, t = np.pi * COUNT * u * REPEAT[0], np.pi * COUNT * v * REPEAT[1]
    a, b = np.sin(s) ** 2, np.sin(t) ** 2
    da, db = np.pi * COUNT * REPEAT[0] * np.sin(2 * s), np.pi * COUNT * REPEAT[1] * np.sin(2 * t)
    return SCALE * a * b, SCALE * da * b, SCALE * a * db


def vertex_outputs(gl_context, scene, hooks) -> tuple[np.ndarray, np.ndarray]:
    """(v_displaced_normal, v_uv) per vertex of the scene's first draw, from its own composed vertex stage with the
    unit's uniforms (as BumpMap.bind sets them)."""
    renderer = Renderer(gl_context, resolver(hooks, solution=True))
    plan = plan_scene(scene)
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
    for name, value in {"u_height": 0, "u_bump_scale": data.scale, "u_bump_repeat": data.repeat}.items():
        if name in program:  # a displace that ignores d leaves them out
            program[name].value = value
    vbo, _, _ = renderer.resources.mesh(mesh_plan)
    layout = vertex_layout(mesh_plan.attributes)
    vertices = vbo.size // (4 * sum(int(f[:-1]) for f in layout[0].split()))
    out = gl.buffer(reserve=vertices * 5 * 4)
    vao = gl.vertex_array(program, [(vbo, *layout)], skip_errors=True)
    renderer.resources.framebuffer((1, 1)).use()  # a surfaceless context has no default framebuffer to bind
    vao.transform(out, mode=gl.POINTS, vertices=vertices)
    result = np.frombuffer(out.read(), np.float32).reshape(vertices, 5)
    for made in (vao, out, program):
        made.release()
    return result[:, :3].astype(np.float64), result[:, 3:].astype(np.float64)


def load(tmp_path, shape: str):
    path = tmp_path / f"{shape}.toml"
    path.write_text(SCENE.format(shape=SHAPES[shape], texels=TEXELS, count=COUNT, scale=SCALE, repeat=REPEAT))
    return load_scene(path)


def exact(shape: str, uv: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The displaced surface's exact unit normal, the undisplaced one and the first-order formula's, per vertex."""
    surface = oracle.analytic_fields(SCALE)[shape][0]
    u, v = uv[:, 0], uv[:, 1]
    _, pu, pv, n, _, _ = surface(u, v)
    _, du, dv = bumps(u, v)
    return oracle.displaced_normal(surface, bumps, u, v), np.array(n), oracle.bump_normal(n, pu, pv, du, dv)


@pytest.mark.parametrize("shape", SHAPES)
def test_the_displaced_surface_shades_with_its_exact_normal(gl_context, tmp_path, shape):
    normals, uv = vertex_outputs(gl_context, load(tmp_path, shape), None)
    inside = (uv[:, 1] > 0.05) & (uv[:, 1] < 0.95)  # off the sphere's poles, whose frames are the fallback
    normals, uv = normals[inside], uv[inside]
    displaced, undisplaced, first_order = exact(shape, uv)
    error = oracle.angle_degrees(normals, displaced)
    lean = oracle.angle_degrees(normals, undisplaced)
    first_order_error = oracle.angle_degrees(first_order, displaced)
    print(f"\ndisplaced {shape}: {len(uv)} vertices, error max {error.max():.3g}° mean {error.mean():.3g}°, "
          f"lean up to {lean.max():.3g}°, first-order formula off by {first_order_error.max():.3g}°")
    assert error.max() <= TOLERANCE_DEGREES
    assert np.allclose(np.linalg.norm(normals, axis=-1), 1.0, atol=1e-5)
    assert np.median(lean) > 5.0, "the shading normal is the undisplaced one"
    if shape == "sphere":  # the term d·∂N/∂u that bump_normal drops is there
        assert first_order_error.max() > 20 * TOLERANCE_DEGREES


def test_a_displace_moving_inwards_tilts_the_normal_the_other_way(gl_context, tmp_path):
    solution = (SOLUTIONS / "04_bump" / "displace.glsl").read_text()
    (tmp_path / "displace.glsl").write_text(solution.replace("return p + d * n;", "return p - d * n;"))
    inwards, uv = vertex_outputs(gl_context, load(tmp_path, "plane"), tmp_path)
    displaced, undisplaced, _ = exact("plane", uv)
    mirrored = displaced * np.array([-1.0, -1.0, 1.0])  # the normal of P − d·N
    leaning = oracle.angle_degrees(displaced, undisplaced) > 5.0
    assert oracle.angle_degrees(inwards, mirrored)[leaning].max() <= TOLERANCE_DEGREES
    assert oracle.angle_degrees(inwards, displaced)[leaning].min() > 10.0


def test_where_the_displaced_differences_degenerate_the_undisplaced_normal_stands_in(gl_context, tmp_path):
    """A displace that collapses the surface to a point leaves no differences: the fallback is n, finite."""
    solution = (SOLUTIONS / "04_bump" / "displace.glsl").read_text()
    (tmp_path / "displace.glsl").write_text(solution.replace("return p + d * n;", "return vec3(0.0);"))
    normals, uv = vertex_outputs(gl_context, load(tmp_path, "sphere"), tmp_path)
    _, undisplaced, _ = exact("sphere", uv)
    assert np.isfinite(normals).all()
    assert oracle.angle_degrees(normals, undisplaced).max() < 0.01
