"""`texgl stress`'s groups on the solutions: the bounds each hook's README states, measured on this device.

Every group is inside its hook's contract, so no result may be NaN, Inf or out of range anywhere; where the
contract bounds the error (Group.exact), it is at most the README's figure (with a margin over what llvmpipe
gives: the GLSL built-ins have "undefined precision", another driver may round differently)."""

from __future__ import annotations

import numpy as np
import pytest

from framework.hooks import SOLUTIONS
from autograder.assignments.prefiltering import stress as prefiltering
from framework.stress import cases, measure
from framework.stress.model import Outcome

F24 = 2.0**-24


@pytest.fixture(scope="module")
def groups() -> dict[str, list]:
    """Every hook's groups, built once (the mip samplers' references take a second)."""
    return {hook: list(build()) for hook, build in cases.BUILDERS.items()}


@pytest.fixture(scope="module")
def outcomes(gl_context, groups) -> list[Outcome]:
    from framework.probe import Prober

    prober = Prober(gl_context.gl)
    return [measure.run(prober, SOLUTIONS, g) for hook_groups in groups.values() for g in hook_groups]


def _texels(label: str) -> int:
    """The larger side of a sampler group's texture, from its label ("1000×1: …")."""
    w, h = label.split(":")[0].split("×")
    return max(int(w), int(h))


def _sat_size(label: str) -> int:
    """W·H of a summed-area group, from its label ("64×64, noise …")."""
    w, h = label.split(",")[0].split("×")
    return int(w) * int(h)


def _within_texels(o: Outcome) -> float:
    """A sampler's weights within 2 ulps of the largest texel coordinate (st wrapped first)."""
    return 2 * _texels(o.label) * F24 + 1e-6


# The README figures: u in turns (llvmpipe's acos is off by up to 1.25e-4 in the oracle's floor, 6.7e-5 here, at
# 4.2e-4 rad from the seam);
# indices exact; the samplers' weights as _within_texels; the SAT's average within 1e-6 of the image's range;
# λ within GLSL's log2 (3 ulps of λ ≤ 29: 1e-5); the SAT's lookups within the README's 2⁻²¹·|average| +
# max|image|·W·H·2⁻⁶¹ (in units of max|image|), its table read exactly within the quantisation; the pyramids derived
# (03's README): the mip chain's level L within L·2⁻²⁴ of max|image|, the RIP map (float64 throughout) 2⁻²⁴; the seam's
# derivatives within 16 ulps of the quad's max(|u|, |v|, 1), the grader's own tolerance.
BOUNDS = {
    "cylinder_uv": lambda o: 1e-4, "sphere_uv": lambda o: 1e-4, "cylinder_uv_atan": lambda o: 1e-5,
    "tile_index": lambda o: 0.0, "wrap_texel": lambda o: 0.0, "sample_nearest": lambda o: 0.0,
    "sample_bilinear": _within_texels, "sample_hermite": _within_texels,
    "sample_sat": lambda o: 1e-6,
    "mip_level": lambda o: 1e-5,
    "sample_mip_nearest": _within_texels, "sample_trilinear": _within_texels, "sample_rip": _within_texels,
    "sat_box": lambda o: 2.0**-21 + _sat_size(o.label) * 2.0**-61,
    "build_sat": lambda o: _sat_size(o.label) * 2.0**-61 + 1e-15,
    "build_mip_pyramid": lambda o: max(1, int(np.log2(_texels(o.label.split(",")[0] + ":")))) * F24,
    "build_rip_map": lambda o: F24,
    "seamless_gradients": lambda o: 16 * 2.0**-23,
    # 04: a unit vector's components (the sheared group's in units of 1/(sin θ cos φ)); p + d·n derived, 3 roundings
    "bump_normal": lambda o: 2e-6, "displace": lambda o: 3 * F24,
    "height_gradients": lambda o: F24,  # relative: the float64 difference rounded once to float32
    # 07_solid: the point within 1e-6 of cond(M)·|p|; turbulence derived: Σ 2⁻ᵏ · the noise's 2e-6 + 16 roundings
    # of a sum ≤ 2.2;
    # octave_limit within 1e-6; marble and wood within 1e-5 for |p| ≤ 4 and 2e-3 to |p| = 1e3 (the phase's
    # rounding: 4 ulps of 8e3); sample_volume derived (07's README): each axis's weight within half an ulp of
    # |u| ≤ 2n (2n·2⁻²⁴), 8 roundings of the blend (the volumes' values have both signs: max|value| ≤ their range).
    "object_point": lambda o: 1e-6, "turbulence": lambda o: 2 * 2e-6 + 16 * 2.2 * F24, "octave_limit": lambda o: 1e-6,
    "marble": lambda o: 1e-5 if "≤ 4" in o.label else 2e-3, "wood": lambda o: 1e-5 if "≤ 4" in o.label else 2e-3,
    "sample_volume": lambda o: 2 * sum(int(n) for n in o.label.split(":")[0].split("×")) * F24 + 8 * F24,
    # 05_environment: R within 1e-6 of |I|; (face, s, t) and the sphere map's (s, t) within 4 ulps of 1 (the face
    # exact, either one at a tie); the sphere map's lookup within 4 ulps of st times the map's width (the texel
    # slope) + 1e-6; the cube's, derived (05's README): 2·w·(4 ulps of st + 1 of st·w − ½) + 3 lerps' roundings
    # (the faces' values have both signs: max|value| ≤ their range)
    "reflect_dir": lambda o: 1e-6, "cube_face_uv": lambda o: 4 * F24, "sphere_map_uv": lambda o: 4 * F24,
    "sample_cube": lambda o: 2 * _texels(o.label) * 5 * F24 + 3 * F24,
    "sample_sphere_map": lambda o: 4 * _texels(o.label) * F24 + 1e-6,
    # 06: the Gaussian's weight steps by exp(−4.5) at its cut (|d| = radius, where one ulp of length(d) picks the side)
    "filter_weight": lambda o: float(np.exp(-4.5)) + 1e-6 if o.label.startswith("gaussian") else 2.5e-7,
    # the regular grid within an ulp of float64 (the jittered and random ones promise only their strata: no bound)
    # resolve_pixel within 2e-6 of max(1, max|colour|) (float32 sums of ≤ 400 weighted samples); adaptive_level exact
    "resolve_pixel": lambda o: 2e-6, "adaptive_level": lambda o: 0.0,
    "regular_pattern": lambda o: 2.0**-52, "jittered_pattern": lambda o: 0.5, "random_pattern": lambda o: 0.5,
}


def test_every_stressed_hook_has_a_bound():
    assert set(BOUNDS) == set(cases.BUILDERS)


def test_no_nan_inf_or_out_of_range_inside_the_contracts(outcomes):
    bad = [f"{o.hook} [{o.label}]: {o.nonfinite} NaN/Inf, {o.out_of_range} out of range, worst at {o.worst_input}"
           for o in outcomes if o.nonfinite or o.out_of_range]
    assert not bad, "\n".join(bad)


def test_errors_within_the_stated_bounds(outcomes):
    bad = [f"{o.hook} [{o.label}]: {o.max_error:.3g} > {BOUNDS[o.hook](o):.3g} at {o.worst_input} → {o.worst_got}, "
           f"float64 {o.worst_expected}" for o in outcomes if o.exact and not o.max_error <= BOUNDS[o.hook](o)]
    assert not bad, "\n".join(bad)


def test_the_reported_defects_are_among_the_cases(groups):
    """The inputs issue 12 found the defects with stay in the groups (so the bounds above cover them)."""
    _shown = lambda hook: np.concatenate([g.shown for g in groups[hook]])  # noqa: E731

    assert any(np.array_equal(r[:2], [164153, 0.5]) and r[4] == 1662 for r in _shown("tile_index"))
    i = _shown("wrap_texel")[:, 0]
    assert (i == 123456792).any() and (i == -123456792).any()
    assert any(r[0] == np.float32(1e6) and r[1] == np.float32(0.3) for r in _shown("sample_sat"))
    scales = np.abs(_shown("cylinder_uv")[:, :2]).max(axis=1)
    assert scales[scales > 0].min() <= 1e-29 and scales.max() >= 1e29
    # 03: the mip samplers in REPEAT at |st| ≈ 5e5 on 64×32 (0.57 of the range before the support's fract)
    for hook in ("sample_mip_nearest", "sample_trilinear"):
        far = [g for g in groups[hook] if g.label.startswith("64×32") and "to 1e6" in g.label]
        assert far and any(((np.abs(g.shown[:, :2]) > 4e5).any(axis=1) & (g.shown[:, 3] == 0)).any() for g in far)


def test_the_sat_bound_holds_on_a_larger_table(gl_context):
    """The summed-area table's precision claim on 512² (the command measures 4096² and 8192²), every image kind."""
    from framework.probe import Prober

    prober = Prober(gl_context.gl)
    outcomes = [measure.run(prober, SOLUTIONS, g) for g in prefiltering.sat_box_cases((512,))]
    assert len(outcomes) == 5 and all(o.nonfinite == o.out_of_range == 0 for o in outcomes)
    assert max(o.max_error for o in outcomes) <= 2.0**-21 + 512 * 512 * 2.0**-61


def test_the_edge_inputs_of_04_and_06_are_among_the_cases(groups):
    """height_gradients on 1×1, 1×N and N×1, heights to 1e30, scales 1e-30 and 1e20, both wraps; the patterns for
    n = 1 … 16 with seeds 0 and 2³¹−1; resolve_pixel with a sample one ulp either side of a support's edge."""
    shown = np.concatenate([g.shown for g in groups["height_gradients"]])  # (H, W, height, scale, wrap)
    sizes = {(int(h), int(w)) for h, w in shown[:, :2]}
    assert {(1, 1), (1, 9), (9, 1)} <= sizes and np.abs(shown[:, 2]).max() >= 1e29
    assert {np.float32(1e-30), np.float32(1e20)} <= set(shown[:, 3].astype(np.float32)) and set(shown[:, 4]) == {0, 1}
    for hook in ("regular_pattern", "jittered_pattern", "random_pattern"):
        p = np.concatenate([g.shown for g in groups[hook]])  # (n, pixels, seed)
        assert set(p[:, 0]) == set(range(1, 17)) and set(p[:, 2]) == {0, 2**31 - 1}
    edge = {g.label: g.texture[1:4, 0, 0] for g in groups["resolve_pixel"] if "edge" in g.label}  # the store's x
    half, below_one = np.float32(0.5), np.nextafter(np.float32(1), np.float32(0))
    assert list(edge["samples at the support's edge ± 1 ulp, radius 1.0"]) == [half, half + 2**-24, half - 2**-25]
    assert list(edge["samples at the support's edge ± 1 ulp, radius 0.5"]) == [0, 2**-126, below_one]


def test_issue_22s_inputs_are_among_the_cases(groups):
    """The inputs issue 22 found NaN, Inf or out-of-disc results and loose bounds with stay in the groups."""
    _shown = lambda hook: np.concatenate([g.shown for g in groups[hook]])  # noqa: E731
    f32 = np.float32
    n = _shown("bump_normal")[:, :3].astype(f32)
    assert (np.all(n == f32([np.sqrt(0.5), np.sqrt(0.5), 1.4e-38]), axis=1)).any()
    r = _shown("sphere_map_uv")[:, :3].astype(f32)
    assert (np.all(r == f32([1.05e-19, 1.2e-19, -1.0]), axis=1)).any()
    assert np.abs(_shown("cube_face_uv")[:, :3]).max(axis=1).min() <= np.finfo(f32).tiny
    assert np.linalg.norm(_shown("reflect_dir")[:, :3], axis=1).max() >= 0.99e38
    assert np.abs(_shown("turbulence")[:, :3]).max() >= 1e38
    colours = [g.texture for g in groups["resolve_pixel"] if "1e30" in g.label]
    assert colours and np.nanmax(np.abs(colours[0])) >= 0.99e30
    assert any(g.label.startswith("128×128") for g in groups["sample_cube"])
    assert any(g.label.startswith("32×32×32") for g in groups["sample_volume"])
    seam = _shown("cylinder_uv")
    angle = np.abs(np.arctan2(seam[:, 1], seam[:, 0]))
    assert ((angle > 4.1e-4) & (angle < 4.3e-4)).any()  # 6.7e-5 turn at (1, −4.2e-4, 0.85) in issue 22
