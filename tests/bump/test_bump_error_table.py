"""The bump normal against the exact normal of the displaced surface (the issue's "Must show"): on a plane and on
a unit sphere with analytic heights (autograder/assignments/bump/oracle.py's analytic_fields), the solution's bump_normal on
the GL device and the float64 formula, each against the normal of P + d N with no term dropped. On the plane the
first-order formula is exact (N does not vary): what is left is float32. On the sphere it drops d·∂N/∂u, so the
error grows with the height: about quadratically (the slope times the height)."""

from __future__ import annotations

import numpy as np
import pytest

from framework.hooks import SOLUTIONS
from framework.hookspec import HOOKS
from autograder.assignments.bump import oracle

AMPLITUDES = (0.001, 0.01, 0.03, 0.1)


def _on_device(prober):
    spec = HOOKS["bump_normal"]

    def bump(n, pu, pv, du, dv):
        return prober.run(SOLUTIONS / "04_bump" / "bump.glsl", spec.call, [n, pu, pv, np.stack([du, dv], 1)]).values[:, :3]
    return bump


def _table(rows):
    return {(shape, a): (worst, mean) for shape, a, worst, mean in rows}


def test_the_formula_is_exact_on_the_plane_and_first_order_on_the_sphere():
    t = _table(oracle.bump_error_table(amplitudes=AMPLITUDES))
    assert all(t["plane", a][0] < 1e-9 for a in AMPLITUDES)
    worst = [t["sphere", a][0] for a in AMPLITUDES]
    assert worst[0] < 1e-3  # degrees, for heights 0.1 % of the radius
    assert all(b > a for a, b in zip(worst, worst[1:])), "the error does not grow with the height"
    assert 50 < worst[1] / worst[0] < 200, "not the second order the dropped term d·∂N/∂u predicts"


@pytest.mark.gl
def test_the_solution_on_the_device(prober):
    device = _table(oracle.bump_error_table(_on_device(prober), amplitudes=AMPLITUDES))
    exact = _table(oracle.bump_error_table(amplitudes=AMPLITUDES))
    for (shape, a), (worst, _) in device.items():
        assert worst <= exact[shape, a][0] + 0.01, (shape, a, worst)  # float32 adds at most 0.01°
    print("\n| shape | height amplitude | max error (°), device | mean (°), device | max error (°), float64 |")
    for (shape, a), (worst, mean) in sorted(device.items()):
        print(f"| {shape} | {a:g} | {worst:.3g} | {mean:.3g} | {exact[shape, a][0]:.3g} |")
