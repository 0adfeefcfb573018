"""Geometry builders: every mesh is well formed, faces outwards, and matches the formulas on the slides."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from framework.errors import TexglError
from framework.geometry import (MAX_VERTICES, build, cube, cylinder, load_obj, plane, teapot, torus, uv_sphere,
                                vertex_count)
from framework.geometry.mesh import Mesh
from framework.geometry.teapot_data import PATCHES, VERTICES

REPO = Path(__file__).resolve().parents[2]


def corners(mesh: Mesh) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    p = mesh.positions.astype(np.float64)
    return p[mesh.indices[:, 0]], p[mesh.indices[:, 1]], p[mesh.indices[:, 2]]


def face_normals(mesh: Mesh) -> np.ndarray:
    """Unnormalised normals implied by the winding (twice the triangle area long)."""
    a, b, c = corners(mesh)
    return np.cross(b - a, c - a)


def area(mesh: Mesh) -> float:
    return float(np.linalg.norm(face_normals(mesh), axis=1).sum() / 2)


def signed_volume(mesh: Mesh) -> float:
    """Divergence theorem: positive for a closed mesh wound counter-clockwise seen from outside."""
    a, b, c = corners(mesh)
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6)


def check_well_formed(mesh: Mesh) -> None:
    assert np.isfinite(mesh.positions).all() and np.isfinite(mesh.normals).all()
    np.testing.assert_allclose(np.linalg.norm(mesh.normals, axis=1), 1.0, atol=1e-5)
    assert mesh.indices.max() < len(mesh.positions)
    # The winding agrees with the vertex normals on every triangle that has an area.
    n = face_normals(mesh)
    solid = np.linalg.norm(n, axis=1) > 1e-9
    vertex_normals = mesh.normals[mesh.indices].mean(axis=1)
    assert (np.einsum("ij,ij->i", n, vertex_normals)[solid] > 0).all()


def angle_u(positions: np.ndarray) -> np.ndarray:
    return np.mod(np.arctan2(positions[:, 1], positions[:, 0]) / (2 * np.pi), 1.0)


def assert_same_u(expected: np.ndarray, actual: np.ndarray) -> None:
    """u compared around the circle, so the duplicated seam column (u = 1 where atan2 gives 0) passes."""
    difference = np.abs(expected - actual)
    assert np.minimum(difference, 1 - difference).max() < 1e-5


# --- primitives -------------------------------------------------------------------------------------------

def test_plane_lies_in_xy_facing_z_with_uv_along_x_and_y() -> None:
    mesh = plane(size=4.0, segments=3)
    check_well_formed(mesh)
    assert len(mesh.positions) == 16 and len(mesh.indices) == 18
    np.testing.assert_array_equal(mesh.positions[:, 2], 0.0)
    np.testing.assert_array_equal(mesh.normals, np.tile([0, 0, 1], (16, 1)))
    assert (face_normals(mesh)[:, 2] > 0).all()
    np.testing.assert_allclose(mesh.uvs, mesh.positions[:, :2] / 4.0 + 0.5, atol=1e-6)
    assert area(mesh) == pytest.approx(16.0)


def test_cube_has_per_face_vertices_normals_and_full_uv_squares() -> None:
    mesh = cube(size=3.0)
    check_well_formed(mesh)
    assert len(mesh.positions) == 24 and len(mesh.indices) == 12
    assert signed_volume(mesh) == pytest.approx(27.0)
    assert area(mesh) == pytest.approx(54.0)
    for face in range(6):
        uvs = mesh.uvs[4 * face: 4 * face + 4]
        assert sorted(map(tuple, uvs.tolist())) == [(0, 0), (0, 1), (1, 0), (1, 1)]
        normal = mesh.normals[4 * face]
        np.testing.assert_allclose(mesh.positions[4 * face: 4 * face + 4] @ normal, 1.5)


def test_sphere_follows_the_slides_parameterisation_with_v_upright() -> None:
    radius = 2.0
    mesh = uv_sphere(radius=radius, segments=64, rings=32)
    check_well_formed(mesh)
    assert len(mesh.positions) == 65 * 33
    assert signed_volume(mesh) == pytest.approx(4 / 3 * math.pi * radius**3, rel=0.01)
    assert area(mesh) == pytest.approx(4 * math.pi * radius**2, rel=0.01)
    np.testing.assert_allclose(mesh.normals, mesh.positions / radius, atol=1e-5)
    assert mesh.uvs.min() == 0.0 and mesh.uvs.max() == 1.0
    p = mesh.positions.astype(np.float64)
    np.testing.assert_allclose(mesh.uvs[:, 1], 1.0 - np.arccos(np.clip(p[:, 2] / radius, -1, 1)) / np.pi, atol=1e-4)
    off_pole = (mesh.uvs[:, 1] > 0) & (mesh.uvs[:, 1] < 1)
    assert_same_u(angle_u(p[off_pole]), mesh.uvs[off_pole, 0])
    north = mesh.uvs[:, 1] == 1  # v = 1 - theta/pi: the north pole is at v = 1
    np.testing.assert_allclose(p[north], np.tile([0, 0, radius], (65, 1)), atol=1e-6)


def test_cylinder_side_follows_the_slides_and_caps_are_planar() -> None:
    radius, height = 1.5, 2.0
    side = cylinder(radius=radius, height=height, segments=128, caps=False)
    check_well_formed(side)
    assert area(side) == pytest.approx(2 * math.pi * radius * height, rel=0.001)
    p = side.positions.astype(np.float64)
    assert_same_u(angle_u(p), side.uvs[:, 0])
    np.testing.assert_allclose(side.uvs[:, 1], (p[:, 2] + 1) / 2, atol=1e-6)  # v = (z+1)/2 for h = 2
    np.testing.assert_allclose(side.normals[:, :2] * radius, p[:, :2], atol=1e-5)

    closed = cylinder(radius=radius, height=height, segments=128)
    check_well_formed(closed)
    assert signed_volume(closed) == pytest.approx(math.pi * radius**2 * height, rel=0.001)
    cap = np.abs(closed.normals[:, 2]) == 1
    q = closed.positions[cap]
    np.testing.assert_allclose(closed.normals[cap, 2], np.sign(q[:, 2]))
    np.testing.assert_allclose(closed.uvs[cap], (q[:, :2] / radius + 1) / 2, atol=1e-6)
    assert 0 <= closed.uvs.min() and closed.uvs.max() <= 1


def test_torus_area_volume_and_uv() -> None:
    major, minor = 2.0, 0.5
    mesh = torus(major=major, minor=minor, segments=96, rings=48)
    check_well_formed(mesh)
    assert area(mesh) == pytest.approx(4 * math.pi**2 * major * minor, rel=0.01)
    assert signed_volume(mesh) == pytest.approx(2 * math.pi**2 * major * minor**2, rel=0.01)
    p = mesh.positions.astype(np.float64)
    assert_same_u(angle_u(p), mesh.uvs[:, 0])
    tube = np.arctan2(p[:, 2], np.hypot(p[:, 0], p[:, 1]) - major) / (2 * np.pi)
    assert_same_u(np.mod(tube, 1.0), mesh.uvs[:, 1])
    assert 0 <= mesh.uvs.min() and mesh.uvs.max() <= 1


@pytest.mark.parametrize(
    ("builder", "params", "message"),
    [
        (uv_sphere, {"segments": 2}, "segments must be an integer >= 3"),
        (uv_sphere, {"rings": 1}, "rings must be an integer >= 2"),
        (uv_sphere, {"radius": 0.0}, "radius must be a positive number"),
        (cylinder, {"segments": 2.5}, "segments must be an integer >= 3"),
        (torus, {"rings": 2}, "rings must be an integer >= 3"),
        (torus, {"major": 1.0, "minor": 1.0}, "minor (1.0) must be smaller than major"),
        (plane, {"segments": 0}, "segments must be an integer >= 1"),
        (cube, {"size": -1.0}, "size must be a positive number"),
        (cube, {"size": "big"}, "size must be a positive number"),
        (teapot, {"resolution": True}, "resolution must be an integer >= 1"),
    ],
)
def test_bad_parameters_are_refused(builder, params, message) -> None:
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        builder(**params)


def test_build_maps_scene_names_to_builders() -> None:
    assert len(build("sphere", segments=8, rings=4).positions) == 9 * 5
    assert len(build("cube").positions) == 24
    with pytest.raises(ValueError, match=r'did you mean "sphere"\?.*allowed: plane, cube, sphere, cylinder, torus'):
        build("spere")


@pytest.mark.parametrize("kind, params", [
    ("plane", {}), ("plane", {"segments": 5}), ("cube", {}), ("sphere", {"segments": 7, "rings": 3}),
    ("cylinder", {"segments": 5}), ("cylinder", {"segments": 5, "caps": False}), ("torus", {"rings": 4}),
    ("teapot", {"resolution": 2}),
])
def test_vertex_count_is_what_the_builder_makes(kind, params) -> None:
    assert vertex_count(kind, **params) == len(build(kind, **params).positions)


def test_build_refuses_a_mesh_over_the_cap_before_allocating() -> None:
    """segments = 100000 was a 74.5 GiB allocation: refused from the count, in no time and no memory."""
    with pytest.raises(ValueError, match=f"3,300,033 vertices; at most {MAX_VERTICES:,}"):
        build("sphere", segments=100000)


# --- teapot -----------------------------------------------------------------------------------------------

def test_teapot_data_is_the_complete_32_patch_set() -> None:
    assert len(PATCHES) == 32 and all(len(patch) == 16 for patch in PATCHES)
    assert len(VERTICES) == 306
    used = {index for patch in PATCHES for index in patch}
    assert used == set(range(1, 307)) - {205, 206, 216, 223}  # the classic file's unused lid points


def test_teapot_data_rotational_parts_repeat_every_quarter_turn() -> None:
    """Rim, body, lid and bottom are each 4 patches, each the previous one turned by 90 degrees about z:
    a typo in any of those 192 control points breaks this."""
    points = np.array(VERTICES)
    for first in (0, 4, 8, 20, 24, 28):
        quarter = [points[np.array(PATCHES[first + k]) - 1] for k in range(4)]
        for turn in (np.array([[0, 1, 0], [-1, 0, 0], [0, 0, 1]]), np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]])):
            if all(np.allclose(quarter[k] @ turn.T, quarter[(k + 1) % 4]) for k in range(4)):
                break
        else:
            pytest.fail(f"patches {first + 1}-{first + 4} are not quarter turns of each other")


@pytest.fixture(scope="module")
def pot() -> Mesh:
    return teapot(resolution=8)


def test_teapot_is_well_formed_and_faces_outwards(pot: Mesh) -> None:
    check_well_formed(pot)
    assert len(pot.positions) == 32 * 81 and len(pot.indices) == 32 * 128
    assert signed_volume(pot) > 20
    # The body, lid and bottom (patches 5-12 and 25-32) are seen from the centroid without folds, so each
    # of their normals points away from it; rim, knob, handle and spout curl back and are tested below.
    centroid = pot.positions.mean(axis=0)
    outward = np.einsum("ij,ij->i", pot.normals, pot.positions - centroid).reshape(32, -1) > 0
    assert outward[4:12].all() and outward[24:32].all()


def winding_number(mesh: Mesh, points: np.ndarray) -> np.ndarray:
    """Sum of the solid angles the triangles subtend at each point over 4pi: about 1 inside, 0 outside."""
    a, b, c = (corner[None] - points[:, None] for corner in corners(mesh))
    la, lb, lc = (np.linalg.norm(x, axis=-1) for x in (a, b, c))

    def dot(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        return np.einsum("qtk,qtk->qt", x, y)

    solid = 2 * np.arctan2(dot(a, np.cross(b, c)), la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la)
    return solid.sum(axis=1) / (4 * np.pi)


def test_teapot_normals_point_out_of_the_solid_everywhere(pot: Mesh) -> None:
    """A small step along the normal leaves the teapot and a step against it enters it, on every part
    (handle and spout included); only vertices at the original's openings are unclear."""
    sample = slice(None, None, 5)
    p, n = pot.positions[sample].astype(np.float64), pot.normals[sample]
    crossing = winding_number(pot, p - 0.02 * n) - winding_number(pot, p + 0.02 * n)
    assert (crossing > 0.5).mean() > 0.95


def test_teapot_degenerate_points_get_the_limit_normal(pot: Mesh) -> None:
    top = np.isclose(pot.positions[:, 2], 3.15) & (np.hypot(pot.positions[:, 0], pot.positions[:, 1]) < 1e-6)
    bottom = np.all(np.abs(pot.positions) < 1e-6, axis=1)
    assert top.sum() == 4 * 9 and bottom.sum() == 4 * 9
    np.testing.assert_allclose(pot.normals[top], np.tile([0, 0, 1], (36, 1)), atol=1e-3)
    np.testing.assert_allclose(pot.normals[bottom], np.tile([0, 0, -1], (36, 1)), atol=1e-3)


def test_teapot_bounding_box_and_orientation(pot: Mesh) -> None:
    low, high = pot.positions.min(axis=0), pot.positions.max(axis=0)
    np.testing.assert_allclose(low, [-3.0, -2.0, 0.0], atol=0.01)
    np.testing.assert_allclose(high, [3.43, 2.0, 3.15], atol=0.01)
    assert pot.positions[np.argmax(pot.positions[:, 0]), 2] > 2.3  # +x end is the spout tip, high up


def test_teapot_is_mirror_symmetric_about_y0(pot: Mesh) -> None:
    def keys(positions: np.ndarray, normals: np.ndarray) -> set[tuple[int, ...]]:
        return set(map(tuple, np.round(np.hstack([positions, normals]) * 1000).astype(int).tolist()))

    mirror = np.array([1.0, -1.0, 1.0], dtype=np.float32)
    assert keys(pot.positions, pot.normals) == keys(pot.positions * mirror, pot.normals * mirror)


def test_teapot_is_closed_except_for_its_known_openings(pot: Mesh) -> None:
    """Welding the patch seams leaves only the original's openings: the gap between lid and rim, the spout
    tip, and the ends of spout and handle where they meet the body."""
    _, weld = np.unique(np.round(pot.positions * 1e4).astype(np.int64), axis=0, return_inverse=True)
    tris = weld.ravel()[pot.indices]
    tris = tris[(tris[:, 0] != tris[:, 1]) & (tris[:, 1] != tris[:, 2]) & (tris[:, 2] != tris[:, 0])]
    edges = np.sort(np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]]), axis=1)
    unique, count = np.unique(edges, axis=0, return_counts=True)
    assert count.max() == 2
    border = unique[count == 1]
    where = np.zeros((weld.max() + 1, 3))
    where[weld.ravel()] = pot.positions
    x, y, z = ((where[border[:, 0]] + where[border[:, 1]]) / 2).T
    r = np.hypot(x, y)
    at_rim_or_lid = np.isclose(z, 2.4, atol=1e-3) & (r > 1.29) & (r < 1.41)
    spout_tip = np.isclose(z, 2.4, atol=1e-3) & (x > 2.69) & (x < 3.31)
    spout_base = np.isclose(x, 1.7, atol=1e-3)
    handle_ends = ((x > -1.61) & (x < -1.49)) | ((x > -2.01) & (x < -1.89))
    assert (at_rim_or_lid | spout_tip | spout_base | handle_ends).all()
    assert len(border) == 16 * 8


# --- OBJ --------------------------------------------------------------------------------------------------

def write(tmp_path: Path, text: str | bytes, name: str = "model.obj") -> Path:
    path = tmp_path / name
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    return path


def to_obj(mesh: Mesh) -> str:
    lines = [f"v {x!r} {y!r} {z!r}" for x, y, z in mesh.positions.tolist()]
    lines += [f"vt {u!r} {v!r}" for u, v in mesh.uvs.tolist()]
    lines += [f"vn {x!r} {y!r} {z!r}" for x, y, z in mesh.normals.tolist()]
    lines += ["f " + " ".join(f"{i + 1}/{i + 1}/{i + 1}" for i in tri) for tri in mesh.indices.tolist()]
    return "# written by the test\nmtllib cube.mtl\no cube\ng faces\ns 1\nusemtl steel\n" + "\n".join(lines) + "\n"


def test_obj_round_trips_a_cube(tmp_path: Path) -> None:
    original = cube()
    loaded = load_obj(write(tmp_path, to_obj(original)))
    for name in ("positions", "normals", "uvs", "indices"):
        np.testing.assert_array_equal(getattr(loaded, name), getattr(original, name))


def test_obj_polygons_relative_indices_and_computed_normals(tmp_path: Path) -> None:
    text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf -4/-4 -3/-3 -2/-2 -1/-1\n"
    mesh = load_obj(write(tmp_path, text))
    assert mesh.indices.tolist() == [[0, 1, 2], [0, 2, 3]]
    np.testing.assert_array_equal(mesh.normals, np.tile([0, 0, 1], (4, 1)))
    np.testing.assert_array_equal(mesh.uvs, mesh.positions[:, :2])


def test_obj_shared_positions_dedupe_and_missing_uvs_are_zero(tmp_path: Path) -> None:
    text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 -2\nf 1//1 3//1 2//1\nf 1 2 4\nf 1 2 4\n"
    mesh = load_obj(write(tmp_path, text))
    assert len(mesh.positions) == 6  # corners 1//1 3//1 2//1, then 1 2 4 (no normal) once for two faces
    np.testing.assert_array_equal(mesh.uvs, 0.0)
    np.testing.assert_allclose(mesh.normals[0], [0, 0, -1])  # given normals are normalised
    # Computed normals sum every face at the position (here 1 3 2 once, 1 2 4 twice), weighted by area.
    np.testing.assert_allclose(mesh.normals[4], np.array([0, -2, -1]) / math.sqrt(5), atol=1e-6)


def test_obj_tetrahedron_model_is_valid_and_closed() -> None:
    mesh = load_obj(REPO / "scenes" / "models" / "tetrahedron.obj")
    check_well_formed(mesh)
    assert len(mesh.positions) == 12 and len(mesh.indices) == 4
    assert signed_volume(mesh) == pytest.approx(8 / 3)
    normals = face_normals(mesh)
    np.testing.assert_allclose(normals / np.linalg.norm(normals, axis=1, keepdims=True),
                               mesh.normals[mesh.indices[:, 0]], atol=1e-5)


@pytest.mark.parametrize(
    ("text", "line", "message"),
    [
        ("v 0 0 0\n" * 8 + "f 1 2 12\n", 9, "face index 12 out of range: the file has 8 vertices (v) so far"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", 4, "face index -4 out of range: the file has 3 vertices"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n", 4, "out of range: the file has 0 texture coordinates (vt)"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//2 3//1\n", 5, "the file has 1 normals (vn)"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", 4, "face index 0 is not allowed"),
        ("v 0 0 0\nv 1 zero 0\n", 2, "malformed number 'zero' in a 'v' statement"),
        ("v 0 0 nan\n", 1, "is not finite"),
        ("v 0 0 0\nv 0 -2e19 0\n", 2, "'-2e19' in a 'v' statement: magnitude above 1e+06"),
        ("v 0 0\n", 1, "'v' needs at least 3 numbers, found 2"),
        ("v 0 0 0\nv 1 0 0\nf 1 2\n", 3, "a face needs at least 3 vertices, found 2"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", 4, "malformed face index 'x'"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3/1/1/1\n", 4, "malformed face corner '3/1/1/1'"),
        ("# only points\nv 0 0 0\nv 1 0 0\n", 3, "the file has no faces (f)"),
        (b"v 0 0 0\n# caf\xe9\n", 2, "not UTF-8 text"),
    ],
)
def test_obj_bad_input_names_the_line_and_the_problem(tmp_path: Path, text, line, message) -> None:
    path = write(tmp_path, text)
    with pytest.raises(TexglError) as caught:
        load_obj(path)
    assert caught.value.file == str(path)
    assert caught.value.where == f"line {line}"
    assert message in caught.value.detail


def test_obj_unreadable_file(tmp_path: Path) -> None:
    with pytest.raises(TexglError, match="cannot read the file") as caught:
        load_obj(tmp_path / "missing.obj")
    assert caught.value.file == str(tmp_path / "missing.obj")


def test_obj_size_cap(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import framework.geometry.obj as obj

    monkeypatch.setattr(obj, "MAX_ELEMENTS", 3)
    with pytest.raises(TexglError, match="more than 3 vertices") as caught:
        load_obj(write(tmp_path, "v 0 0 0\n" * 4))
    assert caught.value.where == "line 4"
    with pytest.raises(TexglError, match="more than 3 triangles"):
        load_obj(write(tmp_path, "v 0 0 0\n" * 3 + "f 1 2 3 1 2 3\n"))
