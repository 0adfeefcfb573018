"""cube_face_uv against GL's own samplerCube (a third, independent peer beside the oracle), on a dense sphere of
directions with the cube's edges and corners exactly and one ulp either side: where the major axis is clear the
same face, and the same texel of a 16² face unless s·16 or t·16 is within float32 rounding of a texel edge (the
seam rule: either texel is legal there); at a tie (an edge or a corner) GL may pick any of the tied faces and so
may the hook, each at the texel that holds the direction on its own face."""

from __future__ import annotations

from pathlib import Path

import moderngl
import numpy as np
import pytest

from autograder.assignments.environment import directions as grids
from framework.gpu.resources import compile_program
from framework.hookspec import HOOKS
from autograder.assignments.environment import oracle
from framework.shaders.compose import compose

pytestmark = pytest.mark.gl

PEER = Path(__file__).parent / "gl_cube.glsl"
W = 16  # texels per face side
EDGE = 4 * 2.0**-24 * W  # s·W this close to an integer: either texel


def _gl_texels(gl: moderngl.Context, R: np.ndarray) -> np.ndarray:
    """(N, 3) (face, i, j) that GL's samplerCube reads, NEAREST, at each direction."""
    cube = gl.texture_cube((W, W), 4, dtype="f4")
    j, i = np.mgrid[0:W, 0:W]
    for face in range(6):
        texels = np.stack([np.full((W, W), face), i, j, np.ones((W, W))], axis=-1).astype(np.float32)
        cube.write(face, texels.tobytes())  # row j = t's j-th texel (GL's first row is t = 0)
    cube.filter = (moderngl.NEAREST, moderngl.NEAREST)
    width = 1024
    height = -(-len(R) // width)
    rows = np.zeros((width * height, 4), np.float32)
    rows[:len(R), :3] = R
    args = gl.texture((width, height), 4, rows.tobytes(), dtype="f4")
    args.filter = (moderngl.NEAREST, moderngl.NEAREST)
    target = gl.texture((width, height), 4, dtype="f4")
    fbo = gl.framebuffer(color_attachments=[target])
    program = compile_program(gl, compose(["fullscreen_vertex.glsl"]),
                              compose(["gl_cube.glsl"], search={"gl_cube.glsl": PEER}))
    vao = gl.vertex_array(program, [])
    try:
        args.use(0)
        cube.use(1)
        program["u_directions"].value = 0
        program["u_peer_cube"].value = 1
        fbo.use()
        gl.viewport = (0, 0, width, height)
        gl.disable(moderngl.DEPTH_TEST)
        vao.render(moderngl.TRIANGLES, vertices=3)
        out = np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32).reshape(-1, 4)[:len(R), :3]
    finally:
        for made in (vao, program, fbo, target, args, cube):
            made.release()
    return out.astype(np.int64)


def _legal_texel(R: np.ndarray, face: np.ndarray, texel: np.ndarray) -> np.ndarray:
    """(N,) bool: `texel` (i, j) holds direction R on `face`, either neighbour where s·W rounds to an integer."""
    st = oracle.face_st(R, face) * W
    ok = np.ones(len(R), bool)
    for c in range(2):
        x = st[:, c]
        lo, hi = np.clip(np.floor(x - EDGE), 0, W - 1), np.clip(np.floor(x + EDGE), 0, W - 1)
        ok &= (texel[:, c] >= lo) & (texel[:, c] <= hi)
    return ok


def test_cube_face_uv_matches_gl_samplercube(gl_context, prober, glsl):
    R = np.concatenate([grids.sphere(6000), grids.edges_and_corners(steps=15), grids.axes()]).astype(np.float32)
    got = prober.run(glsl, HOOKS["cube_face_uv"].call, [R]).values[:, :3].astype(np.float64)
    gl = _gl_texels(gl_context.gl, R)
    allowed = oracle.major_faces(R)
    tie = allowed.sum(axis=1) > 1
    rows = np.arange(len(R))
    hook_face = got[:, 0].astype(np.int64)
    hook_texel = np.clip(np.floor(got[:, 1:] * W), 0, W - 1).astype(np.int64)

    # GL itself: a tied face at a tie, the major axis's face elsewhere, the direction's texel on it
    assert allowed[rows, gl[:, 0]].all(), "GL picked a face that is not the major axis's"
    assert _legal_texel(R, gl[:, 0], gl[:, 1:]).all()
    # the hook: the same face as GL where the axis is clear; the texel GL reads, within the seam rule
    clear = ~tie
    wrong_face = clear & (hook_face != gl[:, 0])
    assert not wrong_face.any(), f"{wrong_face.sum()} directions on another face than GL's, e.g. R = {R[wrong_face][0]}"
    same = clear & (np.abs(hook_texel - gl[:, 1:]) <= 1).all(axis=1) & _legal_texel(R, hook_face, hook_texel)
    assert same[clear].all(), f"texels differ from GL's at R = {R[clear & ~same][:3]}"
    exact = clear & (hook_texel == gl[:, 1:]).all(axis=1)
    assert exact[clear].mean() > 0.99  # off by one only at texel edges
    # at a tie: a tied face, at the direction's texel on it
    assert allowed[rows[tie], hook_face[tie]].all()
    assert _legal_texel(R[tie], hook_face[tie], hook_texel[tie]).all()
    assert tie.sum() >= 12 * 15 + 8  # the exact edges and corners were probed


def test_the_peer_sees_faces_in_the_wrong_order(gl_context, prober, tmp_path):
    """The comparison can fail: −X written as face 0 and +X as 1 disagrees with GL on every x-major direction."""
    from tests.environment.env_support import write_hooks

    hooks = write_hooks(tmp_path, [("face = R.x >= 0.0 ? 0.0 : 1.0;", "face = R.x >= 0.0 ? 1.0 : 0.0;")])
    R = grids.sphere(600)
    got = prober.run(hooks / "environment.glsl", HOOKS["cube_face_uv"].call, [R]).values
    gl = _gl_texels(gl_context.gl, R)
    x_major = np.abs(R[:, 0]) > np.abs(R[:, 1:]).max(axis=1)
    assert (got[x_major, 0] != gl[x_major, 0]).all() and (got[~x_major, 0] == gl[~x_major, 0]).all()
