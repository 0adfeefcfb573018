"""01_mapping's hooks against their float64 oracles, through the Prober, on grids through the seam, the
poles, the axis, x = 0 and y = 0 on both sides, negative and large coordinates, and texel boundaries.
The same probes run on alternative correct implementations (alternatives/), so the tolerances are shown
to accept correct formulas other than the solution's."""

from __future__ import annotations

import numpy as np
import pytest
from solution_probes import ALTERNATIVES, check, hook_file, points, run_hook, tile_inputs

from autograder.assignments.mapping import oracle

pytestmark = pytest.mark.gl

FILES = {"solution": hook_file("cylinder_uv")} | {p.stem: p for p in sorted(ALTERNATIVES.glob("mapping_*.glsl"))}
MAPPINGS = ["cylinder_uv", "cylinder_uv_atan", "sphere_uv", "planar_uv"]


@pytest.mark.parametrize("source", FILES)
@pytest.mark.parametrize("name", MAPPINGS)
def test_mapping_matches_its_oracle(prober, source, name):
    p = points()
    res = run_hook(prober, name, [p], file=FILES[source])
    assert res.implemented
    exp = getattr(oracle, f"expect_{name}")(p)
    check(exp, res.values, p, f"{source}: {name}")


@pytest.mark.parametrize("source", FILES)
def test_tile_index_matches_its_oracle(prober, source):
    uv, s, n = tile_inputs()
    res = run_hook(prober, "tile_index", [uv, s, n], file=FILES[source])
    check(oracle.expect_tile_index(uv, s, n), res.values, np.concatenate([uv, s, n], axis=1), f"{source}: tile_index")


def test_the_oracles_know_the_hard_spots():
    """The values the slides give, exactly, where an implementation goes wrong."""
    p = np.array([[1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0], [1, -1e-7, 0], [0, 0, 1], [0, 0, -1]], float)
    u = oracle.cylinder_uv(p)[:, 0]
    np.testing.assert_allclose(u[:4], [0.0, 0.25, 0.5, 0.75])
    assert u[4] > 0.99  # just below the seam on the y < 0 side: u ≈ 1
    np.testing.assert_allclose(oracle.sphere_uv(p)[5:, 1], [0.0, 1.0])  # north pole v = 0, south v = 1
    exp = oracle.expect_sphere_uv(p)
    assert exp.free[5:, 0].all() and not exp.free[:5, 0].any()  # u free at the poles only
    idx = oracle.tile_index(np.array([[-0.5 / 4, 0.0]]), np.ones((1, 2)), np.array([[4, 4]]))
    np.testing.assert_array_equal(idx, [[3, 0]])  # −0.5 mod 4 = 3.5 → 3 (the slide's positive modulo)


def test_the_acceptance_rejects_real_mistakes():
    """The tolerances are tight enough to catch the errors students make."""
    from framework.oracles.expect import accepts

    p = np.array([[0.0, -1.0, 0.3], [0.5, -0.5, 0.0], [1e4, 1e3, 0.0]])
    exp = oracle.expect_cylinder_uv(p)
    right = oracle.cylinder_uv(p)
    wrong_branch = right.copy()
    wrong_branch[:, 0] = 1.0 - right[:, 0]  # y < 0 branch forgotten
    assert accepts(exp, right).all()
    assert not accepts(exp, wrong_branch).any()
    assert not accepts(exp, np.full_like(right, np.nan)).any()
    uv, s, n = np.array([[-0.1, 0.3]]), np.ones((1, 2)), np.array([[10, 10]])
    fmod_like = np.array([[-1.0, 3.0]])  # C's fmod: follows the sign of x
    assert not accepts(oracle.expect_tile_index(uv, s, n), fmod_like).any()
    assert accepts(oracle.expect_tile_index(uv, s, n), np.array([[9.0, 3.0]])).all()


def test_expectation_contract():
    """The acceptance model the autograder shares: periods, free components, bounds, NaN."""
    from framework.oracles.expect import Expectation, accepts, tolerance_from_float32

    exp = oracle.expect_sphere_uv(np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]]))
    assert accepts(exp, np.array([[0.37, 0.0], [1.0, 0.5]])).all()  # u free at the pole; u = 1 ≡ 0 at the seam
    assert not accepts(exp, np.array([[np.nan, 0.0], [np.inf, 0.5]])).any()  # never NaN or inf, free or not
    assert not accepts(exp, np.array([[0.0, 0.0], [2.0, 0.5]]))[1]  # u = 2 is ≡ 0 but outside [0, 1]
    # the interval widens by itself where acos is ill-conditioned (c near 1), not elsewhere
    c = np.array([1.0 - 1e-7, 0.3])
    _, lo, hi = tolerance_from_float32(lambda c_: np.arccos(np.clip(c_, -1, 1)), [c], floor=0.0)
    assert (hi - lo)[0, 0] > 100 * (hi - lo)[1, 0]
    e = Expectation(value=np.zeros((1, 1)), low=np.full((1, 1), -0.1), high=np.full((1, 1), 0.1), period=(1.0,))
    assert accepts(e, np.array([[0.95]])).all() and not accepts(e, np.array([[0.5]])).any()
