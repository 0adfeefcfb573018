"""What the 04_bump tests share: expectations from the oracle (`oracles.load("bump")`) on inputs the tests build,
carrying the usual mistakes' outputs (the v term's sign, N' not normalised, P_u and P_v swapped, the frame's
handedness, the texel spacing, the wrap mode…) so that the judge names the one a rejected output matches; and the
numpy hook height_gradients, run in the worker, judged row by row (one row per texel) the same way."""

from __future__ import annotations

import numpy as np

from autograder import oracles
from autograder.expect import ProbeFailure
from autograder.sandbox import Probed
from framework.hookspec import WRAP_MODES

oracle = oracles.load("bump")

BUMP_HINT = ("N' = normalize(N + (d_u (N × P_v) + d_v (P_u × N)) / a), a = dot(cross(P_u, P_v), N): from "
             "P'_u × P'_v with P' = P + d N")
DISPLACE_HINT = "P' = p + d·n"
GRADIENT_HINT = ("∂d/∂s ≈ scale·(h[i, j+1] − h[i, j−1])·W/2 and ∂d/∂t ≈ scale·(h[i+1, j] − h[i−1, j])·H/2, the "
                 "neighbours beyond the border by the wrap mode")


def check_bump_normal(probe, expect, inputs: dict[str, np.ndarray], classes: np.ndarray):
    n, pu, pv, du, dv = (inputs[k] for k in ("N", "P_u", "P_v", "d_u", "d_v"))
    exp = oracle.expect_bump_normal(n, pu, pv, du, dv)
    probed = probe("bump_normal", n, pu, pv, np.stack([du, dv], axis=1))
    return expect("bump_normal", exp, probed, inputs, default_hint=BUMP_HINT, classes=classes)


def check_displace(probe, expect, inputs: dict[str, np.ndarray], classes: np.ndarray):
    p, n, d = inputs["p"], inputs["n"], inputs["d"]
    return expect("displace", oracle.expect_displace(p, n, d), probe("displace", p, n, d), inputs,
                  default_hint=DISPLACE_HINT, classes=classes)


def check_height_gradients(call, expect, name: str, height: np.ndarray, scale: float, wrap: str):
    """height_gradients(height, scale, wrap) in the worker: its shape, then each texel against the oracle."""
    h = np.asarray(height, dtype=np.float32)
    out = call("bump.py", "height_gradients", h, np.float32(scale), np.int32(WRAP_MODES[wrap]))[0]
    rows, cols = h.shape
    if np.shape(out) != (rows, cols, 2):
        raise ProbeFailure(f"height_gradients on the {name} image ({cols}×{rows}, {wrap}): the result has shape "
                           f"{np.shape(out)}, expected {(rows, cols, 2)}: (∂d/∂s, ∂d/∂t) per texel, on the last axis")
    exp = oracle.expect_height_gradients(h, scale, wrap)
    j, i = np.meshgrid(np.arange(cols), np.arange(rows))
    texel = {"texel (j, i)": np.stack([j.ravel(), i.ravel()], axis=1)}
    border = (j == 0) | (j == cols - 1) | (i == 0) | (i == rows - 1)
    classes = np.where(border.ravel(), f"{name}, border", f"{name}, inside")
    values = np.zeros((rows * cols, 4), np.float32)
    values[:, :2] = np.asarray(out, dtype=np.float64).reshape(-1, 2)
    return expect(f"height_gradients ({name}, {wrap})", exp, Probed(values, np.zeros(rows * cols, bool)), texel,
                  default_hint=GRADIENT_HINT, classes=classes)
