"""02_reconstruction's stress groups (`texgl stress`): wrap_texel on float32-exact integers around 0 and n, around
2²⁴ and up to ±2³¹; the samplers on 1×1, 7×1, 1000×1 and 5×4 textures of HDR and negative values, at texel edges and
centres one ulp either side and at |st| up to 1e30, both wrap modes. References: the float64 oracle (oracle.py)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from autograder.assignments.reconstruction import oracle as reconstruction
from framework.stress.inputs import F32
from framework.stress.inputs import reduced as _reduced
from framework.stress.inputs import texture as _texture
from framework.stress.inputs import ulps as _ulps
from framework.stress.inputs import value_range as _value_range
from framework.stress.model import Group


def wrap_cases() -> list[Group]:
    """Float32-exact integers (the probe passes i as a float): around 0 and n, around 2²⁴, up to ±2³¹."""
    ns = [1, 2, 7, 64, 1000, 8192]
    groups = {"|i| ≤ 3n": lambda n: np.arange(-3 * n, 3 * n + 1, max(1, n // 16)),
              "|i| around 2²⁴": lambda n: 2**24 + np.arange(-4, 5) * 2,
              "|i| up to 2³¹ (123456792, …)": lambda n: np.array([123456792, 987654336, 2**31 - 128])}
    out = []
    for label, make in groups.items():
        rows = []
        for n in ns:
            for mode in (0, 1):
                for i in make(n):
                    rows += [(i, -i, n, n, mode), (-i, i, n, 7, mode)]
        r = np.array(rows, np.float64)
        i, n, mode = r[:, 0:2].astype(F32), r[:, 2:4].astype(F32), r[:, 4].astype(F32)
        ref = reconstruction.wrap_texel(i.astype(np.int64), n.astype(np.int64), mode.astype(np.int64))
        out.append(Group("wrap_texel", label, [i, n, mode], r, ref.astype(np.float64),
                         np.zeros((len(r), 2)), n.astype(np.float64) - 1))
    return out


def _st_groups(w: int, h: int, huge: bool) -> dict[str, np.ndarray]:
    ku, kv = np.arange(-3 * w, 3 * w + 1, max(1, w // 8)), np.arange(-3 * h, 3 * h + 1, max(1, h // 8))
    edges = []
    for f in (0.0, 0.5, 0.25):  # texel boundaries, centres, between
        uu, vv = np.meshgrid((ku + f) / w, (kv + f) / h)
        edges.append(np.stack([_ulps(uu.ravel()), _ulps(vv.ravel())], axis=1))
    rng = np.random.default_rng(w * 31 + h)
    far = rng.uniform(-1, 1, (400, 2)) * rng.choice([1e2, 1e4, 1e6], (400, 1))
    groups = {"st in [−3, 3], texel edges and centres ±1 ulp": np.concatenate(edges),
              "|st| to 1e6": far}
    if huge:
        groups["|st| 1e7 … 1e30"] = np.array([[s * a, s * b] for s in (1e7, 1e10, 1e20, 1e30)
                                              for a, b in ((1, 0.3), (-1, 0.7), (0.37, -2.5))])
    return groups


def _texel_centres(st: np.ndarray, w: int, h: int) -> np.ndarray:
    """The centre of the texel that float32's st·n falls in: GL_NEAREST's contract is ⌊s·w⌋ of the float32
    product, which rounds to the boundary one ulp below it."""
    n = np.array([w, h], F32)
    return (np.floor(st.astype(F32) * n).astype(np.float64) + 0.5) / n


def sampler_cases(hook: str, oracle: Callable, huge: bool = True, nearest: bool = False) -> list[Group]:
    out = []
    for w, h in ((1, 1), (7, 1), (1000, 1), (5, 4)):
        img = _texture(w, h, w + h)
        for label, st in _st_groups(w, h, huge).items():
            st = np.tile(st.astype(F32), (2, 1))
            wrap = np.repeat([0, 1], len(st) // 2).astype(F32)
            at = _texel_centres(st, w, h) if nearest else st
            ref = oracle(img.astype(np.float64), _reduced(at, wrap), wrap.astype(np.int64))
            low, high, unit = _value_range(img, len(st))
            shown = np.column_stack([st, wrap]).astype(np.float64)
            out.append(Group(hook, f"{w}×{h}: {label}", [st, wrap], shown, ref, low, high, unit=unit, texture=img))
    return out


STRESS = {
    "wrap_texel": wrap_cases,
    "sample_nearest": lambda: sampler_cases("sample_nearest", reconstruction.sample_nearest, huge=False,
                                            nearest=True),
    "sample_bilinear": lambda: sampler_cases("sample_bilinear", reconstruction.sample_bilinear),
    "sample_hermite": lambda: sampler_cases("sample_hermite", reconstruction.sample_hermite),
}
