"""Tangent frames (framework/geometry/tangents.py): every shape's analytic P_u, P_v against differences of its own
positions along u and v, the per-vertex frames of an OBJ-like mesh against the analytic ones, the fallback where a
frame degenerates (poles, zero-area and UV-less triangles), handedness, and subdivision for displacement."""

from __future__ import annotations

import numpy as np
import pytest

from framework.geometry import build
from framework.geometry.tangents import complete, degenerate, from_triangles
from framework.geometry.tessellate import subdivide

GRIDS = {"plane": ({"segments": 8}, 8), "sphere": ({"segments": 32, "rings": 16}, 32),
         "torus": ({"segments": 64, "rings": 64}, 64)}


def _grid(mesh, cols):
    """(rows+1, cols+1, k) views of a grid mesh's positions, uvs and tangents."""
    n = len(mesh.positions) // (cols + 1)
    return (mesh.positions.reshape(n, cols + 1, 3).astype(np.float64), mesh.uvs.reshape(n, cols + 1, 2),
            mesh.tangents.reshape(n, cols + 1, 6).astype(np.float64))


@pytest.mark.parametrize("shape", list(GRIDS))
def test_analytic_frames_are_the_position_derivatives(shape):
    params, cols = GRIDS[shape]
    p, uv, t = _grid(build(shape, **params), cols)
    du = uv[1:-1, 2:, 0] - uv[1:-1, :-2, 0]
    dv = uv[2:, 1:-1, 1] - uv[:-2, 1:-1, 1]
    fd_u = (p[1:-1, 2:] - p[1:-1, :-2]) / du[..., None]
    fd_v = (p[2:, 1:-1] - p[:-2, 1:-1]) / dv[..., None]
    pu, pv = t[1:-1, 1:-1, :3], t[1:-1, 1:-1, 3:]
    scale = np.linalg.norm(pu, axis=-1).max()
    # central differences of a smooth surface: O(h²) relative, h = 1/32 → well under 1 %
    assert np.abs(fd_u - pu).max() < 0.01 * scale, "P_u is not ∂P/∂u"
    assert np.abs(fd_v - pv).max() < 0.01 * np.linalg.norm(pv, axis=-1).max(), "P_v is not ∂P/∂v"


@pytest.mark.parametrize("shape,params", [("plane", {}), ("cube", {}), ("sphere", {}), ("torus", {}),
                                          ("cylinder", {"caps": False}), ("teapot", {"resolution": 4})])
def test_frames_are_right_handed_and_tangent(shape, params):
    """P_u × P_v points along the normal (outwards) and both lie in the tangent plane, on every vertex."""
    mesh = build(shape, **params)
    t = mesh.tangents.astype(np.float64)
    pu, pv, n = t[:, :3], t[:, 3:], mesh.normals.astype(np.float64)
    cross = np.cross(pu, pv)
    cos = np.sum(cross * n, axis=1) / np.linalg.norm(cross, axis=1)
    assert cos.min() > 0.99, f"{shape}: a frame is not right-handed along the normal (min cos {cos.min():.3f})"
    assert not degenerate(n, pu, pv).any()


def test_bottom_cap_is_left_handed():
    """The cylinder's bottom cap keeps its planar uv's frame (P_u × P_v = +z against the normal −z): left-handed,
    stated, and what bump_normal's signed area is for."""
    mesh = build("cylinder", segments=8)
    t = mesh.tangents.astype(np.float64)
    bottom = mesh.normals[:, 2] < -0.5
    assert (np.sum(np.cross(t[bottom, :3], t[bottom, 3:]) * mesh.normals[bottom], axis=1) < 0).all()


def test_sphere_poles_get_the_fallback_frame():
    mesh = build("sphere", segments=16, rings=8)
    t = mesh.tangents.astype(np.float64)
    pole = np.abs(mesh.normals[:, 2]) > 1 - 1e-6
    pu, pv, n = t[pole, :3], t[pole, 3:], mesh.normals[pole].astype(np.float64)
    assert pole.sum() == 2 * 17
    assert np.isfinite(t).all()
    np.testing.assert_allclose(np.linalg.norm(pu, axis=1), np.pi, rtol=1e-6)  # the length of the meridian's P_v
    np.testing.assert_allclose(np.sum(pu * n, axis=1), 0, atol=1e-6)
    np.testing.assert_allclose(np.sum(np.cross(pu, pv) * n, axis=1), np.pi**2, rtol=1e-5)  # right-handed, square


def test_per_vertex_frames_match_the_analytic_ones():
    """from_triangles (as an OBJ's frames are made) on the sphere's own triangles: within the grid's O(h) of the
    analytic frame away from the poles and the seam (where the mesh's columns are not welded anyway)."""
    mesh = build("sphere", segments=48, rings=24)
    frames = from_triangles(mesh.positions, mesh.normals, mesh.uvs, mesh.indices).astype(np.float64)
    t = mesh.tangents.astype(np.float64)
    inside = (np.abs(mesh.normals[:, 2]) < 0.9) & (mesh.uvs[:, 0] > 0) & (mesh.uvs[:, 0] < 1)
    for a, b, name in ((frames[:, :3], t[:, :3], "P_u"), (frames[:, 3:], t[:, 3:], "P_v")):
        err = np.linalg.norm(a - b, axis=1)[inside] / np.linalg.norm(b, axis=1)[inside]
        assert np.median(err) < 0.01 and err.max() < 0.05, f"{name}: {err.max():.3g}"


def test_per_vertex_frames_swapped_uv_axes_are_caught():
    """The mistake 'tangents from the wrong UV axis' (u and v exchanged) gives P_u and P_v exchanged: the frame
    comparison above tells it apart by far."""
    mesh = build("plane", segments=4)
    frames = from_triangles(mesh.positions, mesh.normals, mesh.uvs[:, ::-1].copy(), mesh.indices)
    np.testing.assert_allclose(frames[:, :3], mesh.tangents[:, 3:], atol=1e-5)
    assert np.abs(frames[:, :3] - mesh.tangents[:, :3]).max() > 1.0


def test_degenerate_triangles_get_the_fallback():
    """UV-less triangles (all uvs 0) and zero-area ones leave their vertices without a frame: the fallback is an
    orthogonal right-handed frame around the normal, finite, never zero."""
    positions = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 2, 0], [2, 2, 0], [2, 2, 0]], np.float32)
    normals = np.tile(np.float32([0, 0, 1]), (6, 1))
    uvs = np.zeros((6, 2), np.float32)
    tris = np.array([[0, 1, 2], [3, 4, 5]], np.uint32)
    frames = from_triangles(positions, normals, uvs, tris).astype(np.float64)
    pu, pv = frames[:, :3], frames[:, 3:]
    assert np.isfinite(frames).all()
    np.testing.assert_allclose(np.sum(np.cross(pu, pv) * normals, axis=1), 1.0, rtol=1e-6)
    np.testing.assert_allclose(np.sum(pu * pv, axis=1), 0.0, atol=1e-7)


def test_complete_keeps_good_frames_and_replaces_bad_ones():
    n = np.array([[0, 0, 1.0]] * 4)
    pu = np.array([[2.0, 0, 0], [0, 0, 0], [1.0, 0, 0], [np.nan, 0, 0]])
    pv = np.array([[0, 3.0, 0], [0, 2.0, 0], [1.0, 1e-9, 0], [0, 1.0, 0]])
    out = complete(n, pu, pv).astype(np.float64)
    np.testing.assert_array_equal(out[0], [2, 0, 0, 0, 3, 0])
    assert degenerate(n, pu, pv).tolist() == [False, True, True, True]
    assert np.isfinite(out).all() and not degenerate(n, out[:, :3], out[:, 3:]).any()


def test_subdivision_is_crack_free_and_interpolates():
    """Two triangles sharing an edge (a, b), in opposite directions, at awkward coordinates: the points each puts on
    that edge are the same floats, so displaced vertices cannot open a crack there."""
    from framework.geometry.mesh import Mesh

    rng = np.random.default_rng(5)
    p = rng.uniform(-3, 3, (4, 3)).astype(np.float32)
    n = np.tile(np.float32([0, 0, 1]), (4, 1))
    mesh = Mesh(positions=p, normals=n, uvs=rng.uniform(0, 1, (4, 2)).astype(np.float32),
                indices=np.array([[0, 1, 2], [1, 0, 3]], np.uint32), tangents=np.tile(np.float32([1, 0, 0, 0, 1, 0]), (4, 1)))
    fine = subdivide(mesh, 5)
    assert len(fine.indices) == 2 * 25
    half = len(fine.positions) // 2
    on_edge = []
    for part in (fine.positions[:half], fine.positions[half:]):
        d = np.cross(part.astype(np.float64) - p[0], p[1].astype(np.float64) - p[0])
        on_edge.append({tuple(q) for q, dist in zip(part, np.linalg.norm(d, axis=1)) if dist < 1e-4})
    assert len(on_edge[0]) == 6 and on_edge[0] == on_edge[1], "the shared edge's points differ (a crack)"
    np.testing.assert_allclose(np.linalg.norm(fine.normals, axis=1), 1.0, rtol=1e-6)
    assert fine.tangents.shape == (len(fine.positions), 6)
    assert subdivide(mesh, 1) is mesh
    with pytest.raises(ValueError, match="tessellation"):
        subdivide(mesh, 0)


def test_normal_derivatives_on_the_unit_sphere_are_its_tangents():
    """On the unit sphere N = P, so ∂N/∂u = P_u and ∂N/∂v = P_v: the mesh's interpolated normal's derivatives, from
    its triangles, against the analytic frame off the poles; after subdivision every copy of a point (the
    triangles keep their own) gets the same derivatives, so the displaced normals do not jump between triangles."""
    mesh = build("sphere", segments=64, rings=32)
    d = mesh.attribute("normal_derivatives").astype(np.float64)
    frame = mesh.tangents.astype(np.float64)
    rows = (mesh.uvs[:, 1] > 0.1) & (mesh.uvs[:, 1] < 0.9)
    seam = (mesh.uvs[:, 0] == 0) | (mesh.uvs[:, 0] == 1)  # its two copies' uvs differ: one-sided differences
    error = np.linalg.norm(d - frame, axis=-1) / np.linalg.norm(frame, axis=-1)
    assert error[rows & ~seam].max() < 0.01, "N_u, N_v are not the normal's derivatives"  # measured 0.38 %
    assert error[rows & seam].max() < 0.1  # measured 6.0 %: half the 1/64 turn a one-sided difference lags
    assert np.abs(np.sum(d[:, :3] * mesh.normals, axis=-1)).max() < 1e-5, "N_u is not tangent"
    fine = subdivide(mesh, 3)
    fd = fine.attribute("normal_derivatives")
    key = np.hstack([fine.positions, fine.uvs])
    _, copies = np.unique(key, axis=0, return_inverse=True)
    copies = copies.ravel()
    first = np.full(copies.max() + 1, -1)
    first[copies[::-1]] = np.arange(len(copies))[::-1]  # the first vertex of each point
    assert (np.bincount(copies) > 1).sum() > 1000  # the triangles' shared points are there
    np.testing.assert_array_equal(fd, fd[first[copies]])
