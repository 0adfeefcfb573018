"""`texgl stress` cases for 06's filter_weight: every filter at its support's edge one float32 ulp either side
(along the axes, the diagonal and an oblique direction), at 0 and around it (sinc(0)), far outside (to 1e30), and
radii from 1e-3 to the largest a scene allows (4). The reference is the float64 oracle on the float32 inputs;
weights are in [−0.25, 1] (Lanczos's lobes: sinc·sinc of each axis ≥ −0.22 · 1)."""

from __future__ import annotations

import numpy as np

from autograder.assignments.antialiasing.oracle import FILTERS, weight
from framework.stress.model import Group

F32 = np.float32
RADII = (1e-3, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.7, 4.0)
DIRECTIONS = ((1.0, 0.0), (0.0, -1.0), (np.sqrt(0.5), np.sqrt(0.5)), (-0.6, 0.8))


def _edge_rows() -> np.ndarray:
    rows = []
    for r in RADII:
        e = F32(r)
        for x in (np.nextafter(e, F32(0)), e, np.nextafter(e, F32(np.inf))):
            for dx, dy in DIRECTIONS:
                rows.append((F32(x * dx), F32(x * dy), r))
    return np.array(rows, np.float64)


def _near_zero_rows() -> np.ndarray:
    tiny = [0.0, -0.0, 1e-30, -1e-20, 1e-8, np.finfo(F32).tiny, 1e-3]
    return np.array([(a, b, r) for a in tiny for b in tiny[::2] for r in RADII], np.float64)


def _far_rows() -> np.ndarray:
    far = [5.0, 1e3, 1e10, 1e20, 1e30, -1e30]
    return np.array([(a, b, r) for a in far for b in (0.0, 0.5, -3e20) for r in RADII], np.float64)


def _inside_rows(n: int = 4000, seed: int = 63) -> np.ndarray:
    """d uniform over the square of half-side r (the support and past it along the diagonal), r uniform in
    [1e-3, 4]: the weights' own float32 error, away from the edge's step."""
    rng = np.random.default_rng(seed)
    r = rng.uniform(1e-3, 4.0, n)
    return np.column_stack([rng.uniform(-1.0, 1.0, (n, 2)) * r[:, None], r])


def filter_cases() -> list[Group]:
    return _groups({"at the support's edge, ± 1 ulp": _edge_rows(), "d at and around 0": _near_zero_rows(),
                    "far outside, |d| 5 … 1e30": _far_rows()}) + filter_inside_cases(4000)


def filter_inside_cases(n: int) -> list[Group]:
    return _groups({f"d inside r, r 1e-3 … 4 ({n:,} points)": _inside_rows(n)})


def _groups(classes: dict[str, np.ndarray]) -> list[Group]:
    out = []
    for label, rows in classes.items():
        for kind, name in enumerate(FILTERS):
            r = rows.astype(F32)
            arg = np.column_stack([r, np.full(len(r), kind)]).astype(F32)
            d = r.astype(np.float64)
            ref = weight(d[:, 0], d[:, 1], d[:, 2], kind)[:, None]
            out.append(Group("filter_weight", f"{name}, {label}", [arg], np.column_stack([d, np.full(len(d), kind)]),
                             ref, np.full((len(r), 1), -0.25), np.full((len(r), 1), 1.0)))
    return out
