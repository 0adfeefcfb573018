"""`texgl stress`'s groups on the solutions: the bounds each hook's README states, measured on this device.

Every group is inside its hook's contract, so no result may be NaN, Inf or out of range anywhere; where the
contract bounds the error (Group.exact), it is at most the README's figure (with a margin over what llvmpipe
gives: the GLSL built-ins have "undefined precision", another driver may round differently)."""

from __future__ import annotations

import numpy as np
import pytest

from framework.hooks import SOLUTIONS
from framework.stress import cases, measure
from framework.stress.model import Outcome

F24 = 2.0**-24


@pytest.fixture(scope="module")
def outcomes(gl_context) -> list[Outcome]:
    from framework.probe import Prober

    prober = Prober(gl_context.gl)
    return [measure.run(prober, SOLUTIONS, g) for g in cases.groups(list(cases.BUILDERS))]


def _texels(label: str) -> int:
    """The larger side of a sampler group's texture, from its label ("1000×1: …")."""
    w, h = label.split(":")[0].split("×")
    return max(int(w), int(h))


# The README figures: u in turns (llvmpipe's acos is off by up to 1.25e-4 in the oracle's floor, 2.4e-5 here);
# indices exact; bilinear and Hermite weights within 2 ulps of the largest texel coordinate (st wrapped first);
# the SAT's average within 1e-6 of the image's range.
BOUNDS = {
    "cylinder_uv": lambda o: 1e-4, "sphere_uv": lambda o: 1e-4, "cylinder_uv_atan": lambda o: 1e-5,
    "tile_index": lambda o: 0.0, "wrap_texel": lambda o: 0.0, "sample_nearest": lambda o: 0.0,
    "sample_bilinear": lambda o: 2 * _texels(o.label) * F24 + 1e-6,
    "sample_hermite": lambda o: 2 * _texels(o.label) * F24 + 1e-6,
    "sample_sat": lambda o: 1e-6,
    "bump_normal": lambda o: 2e-6, "displace": lambda o: 2 * F24,  # 04: a unit vector's components; p + d·n
    # 07_solid: the point within 1e-6 of cond(M)·|p|; turbulence within 2e-6 (the noise's float32 arithmetic);
    # octave_limit within 1e-6; marble and wood within 1e-5 for |p| ≤ 4 and 2e-3 to |p| = 1e3 (the phase's
    # rounding: 4 ulps of 8e3); sample_volume's weights as bilinear's, 2 ulps of the largest texel coordinate.
    "object_point": lambda o: 1e-6, "turbulence": lambda o: 2e-6, "octave_limit": lambda o: 1e-6,
    "marble": lambda o: 1e-5 if "≤ 4" in o.label else 2e-3, "wood": lambda o: 1e-5 if "≤ 4" in o.label else 2e-3,
    "sample_volume": lambda o: 2 * max(int(n) for n in o.label.split(":")[0].split("×")) * F24 + 1e-6,
    # 06: the Gaussian's weight steps by exp(−4.5) at its cut (|d| = radius, where one ulp of length(d) picks the side)
    "filter_weight": lambda o: float(np.exp(-4.5)) + 1e-6 if o.label.startswith("gaussian") else 2.5e-7,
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


def _shown(hook: str) -> np.ndarray:
    return np.concatenate([g.shown for g in cases.BUILDERS[hook]()])


def test_the_reported_defects_are_among_the_cases():
    """The inputs issue 12 found the defects with stay in the groups (so the bounds above cover them)."""
    assert any(np.array_equal(r[:2], [164153, 0.5]) and r[4] == 1662 for r in _shown("tile_index"))
    i = _shown("wrap_texel")[:, 0]
    assert (i == 123456792).any() and (i == -123456792).any()
    assert any(r[0] == np.float32(1e6) and r[1] == np.float32(0.3) for r in _shown("sample_sat"))
    scales = np.abs(_shown("cylinder_uv")[:, :2]).max(axis=1)
    assert scales[scales > 0].min() <= 1e-29 and scales.max() >= 1e29
