"""01_mapping's stress groups (`texgl stress`): the cylinder and sphere maps on directions around the axis, the seam
and the poles, with signed zeros, at scales from 1e-30 to 1e30; tile_index on texel and tile boundaries one ulp either
side, below 2²⁴ and up to 1e30. References: the float64 oracle (oracle.py) on the float32 inputs."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from autograder.assignments.mapping import oracle as mapping
from framework.stress.inputs import F32, INF, full
from framework.stress.inputs import ulps as _ulps
from framework.stress.model import Group

SCALES = {"tiny (1e-30 … 1e-20)": [1e-30, 1e-25, 1e-20], "ordinary (1e-3 … 1e3)": [1e-3, 1.0, 1e3],
          "huge (1e20 … 1e30)": [1e20, 1e25, 1e30]}


def _normal(d: np.ndarray) -> np.ndarray:
    """d with the components cos(π/2) leaves at 6e-17 made signed zeros: scaled by 1e-30 they would be denormal."""
    return np.where(np.abs(d) < 1e-6, np.copysign(0.0, d), d)


def _directions() -> np.ndarray:
    """Unit-ish directions: around the axis (the seam at y = ±0 included, and 1e-6 … 1e-2 rad either side of it and
    of the half turn, where acos is ill-conditioned), towards the poles, signed zeros."""
    near = np.concatenate([np.geomspace(1e-6, 1e-2, 25), [4.2e-4]])  # 4.2e-4: issue 22's 6.7e-5 turn
    a = np.concatenate([np.linspace(0.0, 2 * np.pi, 48, endpoint=False), near, 2 * np.pi - near, np.pi + near,
                        np.pi - near])
    theta = np.array([0.0, 1e-3, 0.3, np.pi / 2, 2.0, np.pi - 1e-3, np.pi])
    aa, tt = np.meshgrid(a, theta)
    d = np.stack([np.cos(aa) * np.sin(tt), np.sin(aa) * np.sin(tt), np.cos(tt)], axis=-1).reshape(-1, 3)
    zeros = [(1, 0, 0), (1, -0.0, 0), (-1, 0, 0), (-1, -0.0, 0), (0, 1, 0), (-0.0, 1, 0), (0, -1, 0),
             (-0.0, -1, 0), (1, 1, 0), (1, -1, 0.5), (-1, 1, -0.5), (-1, -1, 1)]
    return np.concatenate([_normal(d), np.array(zeros, float)])


def _mapping_groups(hook: str, oracle: Callable, v_range: tuple[float, float]) -> list[Group]:
    d = _directions()
    out = []
    for label, scales in SCALES.items():
        p = np.concatenate([d * s for s in scales]).astype(F32)
        p64 = p.astype(np.float64)
        axis = (p64[:, 0] == 0) & (p64[:, 1] == 0)  # u is free on the axis (and at the poles)
        low, high = full(len(p), 2, 0.0, 1.0)
        low[:, 1], high[:, 1] = v_range
        free = np.stack([axis, np.zeros_like(axis)], axis=1)
        ref = oracle(p64)
        unit = np.maximum(1.0, np.abs(ref))  # the cylinder's v = (z + 1)/2 grows with z: relative past 1
        out.append(Group(hook, label, [p], p64, ref, low, high, period=(1.0, None), free=free, unit=unit))
    return out


def tile_cases() -> list[Group]:
    """u·s·n on texel and tile boundaries one ulp either side, below 2²⁴ (exact), then past it up to 1e30 (only
    in range is promised there)."""
    ns = np.array([[1, 1], [7, 3], [64, 64], [1662, 1], [1000, 1]], float)
    out = []
    classes = [("|u·s·n| < 2²⁴, boundaries ±1 ulp", np.array([0, 1, 2, 5, 63, 64, 1000, 2**20]), True),
               ("2²⁴ ≤ |u·s·n| ≤ 1e30 (in range only)", np.array([2**24, 2.7e8, 1e12, 1e20, 1e27]), False)]
    for label, k, exact in classes:
        uv, s, n = [], [], []
        for size in ns:
            for rep in (1.0, 3.0):
                for sign in (1, -1):
                    u = _ulps(sign * k / (rep * size[0]))
                    uv.append(np.stack([u, np.full(len(u), 0.5)], axis=1))
                    s.append(np.tile([rep, 1.0], (len(u), 1)))
                    n.append(np.tile(size, (len(u), 1)))
        if not exact:  # issue 12's input, and a product that overflows to ∞
            uv.append(np.array([[164153, 0.5], [1e30, -1e30]]))
            s.append(np.ones((2, 2)))
            n.append(np.array([[1662, 1], [7, 3]]))
        uv, s, n = (np.concatenate(a).astype(F32) for a in (uv, s, n))
        low = np.zeros((len(n), 2))
        t = np.floor((uv * s * n).astype(np.float64))  # the contract: ⌊·⌋ of the float32 product u·s·n
        ref = np.mod(t, n.astype(np.float64))  # exact (fmod) on integers
        out.append(Group("tile_index", label, [uv, s, n], np.hstack([uv, s, n]).astype(np.float64), ref, low,
                         n.astype(np.float64) - 1, exact=exact))
    return out


STRESS = {
    "cylinder_uv": lambda: _mapping_groups("cylinder_uv", mapping.cylinder_uv, (-INF, INF)),
    "cylinder_uv_atan": lambda: _mapping_groups("cylinder_uv_atan", mapping.cylinder_uv_atan, (-INF, INF)),
    "sphere_uv": lambda: _mapping_groups("sphere_uv", mapping.sphere_uv, (0.0, 1.0)),
    "tile_index": tile_cases,
}
