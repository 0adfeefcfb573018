"""02_reconstruction's probe inputs: wrap_texel's indices around 0 and n and far out to int32's ends, the samplers'
st on texel edges and centres one ulp either side, signed zeros, just below 0 and 1, and the input classes partial
credit counts (the wrap mode; below 0, inside, past n). float32, as the probe passes them."""

from __future__ import annotations

import numpy as np

from autograder.grids import F, JUST_BELOW_ZERO, texture, ulp_either_side  # noqa: F401  (texture: the tests read them here too)


def wrap_indices() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(i, n, mode): indices −2n … 2n for sizes 1, 3, 4, 7, both modes."""
    i, n, m = [], [], []
    for size in (1, 3, 4, 7):
        k = np.arange(-2 * size - 1, 2 * size + 2)
        for mode in (0, 1):
            i.append(np.stack([k, k[::-1]], 1))
            n.append(np.tile([size, size + 1], (len(k), 1)))
            m.append(np.full(len(k), mode))
    return (np.concatenate(i).astype(F), np.concatenate(n).astype(F), np.concatenate(m).astype(F))


def sample_points(w: int = 5, h: int = 4, extent: float = 1.0, seed: int = 3) -> np.ndarray:
    """st on texel centres, texel edges, thirds of texels, outside [0, 1] (negatives too) and random."""
    rng = np.random.default_rng(seed)
    fr = np.array([0.0, 1 / 3, 0.5, 0.75])
    u = np.concatenate([(np.arange(-w - 1, 2 * w + 1) + f) / w for f in fr])
    v = np.concatenate([(np.arange(-h - 1, 2 * h + 1) + f) / h for f in fr])
    rows = [np.stack([u, np.resize(v, u.size)], 1), np.stack([np.resize(u[::-1], v.size), v], 1),
            rng.uniform(-extent, 1 + extent, size=(64, 2))]
    return np.concatenate(rows).astype(F)


def _wrap_blocks(sizes, step: int, indices) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(i, n, mode): for each size, n = (size, size + step), indices(n along the axis) along one axis, the other
    inside, for both axes and modes."""
    i, n, m = [], [], []
    for size in sizes:
        nn = np.array([size, size + step])
        for axis in (0, 1):
            k = indices(nn[axis])
            block = np.empty((k.size, 2))
            block[:, axis] = k
            block[:, 1 - axis] = np.arange(k.size) % nn[1 - axis]
            for mode in (0, 1):
                i.append(block)
                n.append(np.broadcast_to(nn, block.shape))
                m.append(np.full(k.size, mode))
    return np.concatenate(i).astype(F), np.concatenate(n).astype(F), np.concatenate(m).astype(F)


def wrap_cases(sizes=(1, 3, 4, 7)) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(i, n, mode): i from −2n − 1 to 2n + 1 along one axis, the other inside, for both axes, sizes and modes."""
    return _wrap_blocks(sizes, 1, lambda size: np.arange(-2 * size - 1, 2 * size + 2))


# Integers exact in float32 (the probe passes floats), at the ends of "exact for every int": 2²⁴ and past it, where
# a float modulo goes wrong, to int32's ends.
FAR_INDICES = np.array([2**24, -(2**24), 2**24 + 2, -(2**24) - 2, -123456784, 10**9, 2**31 - 128, -(2**31),
                        -(2**31) + 128], dtype=np.float64)


def wrap_far(sizes=(1, 7, 1662, 16384)) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(i, n, mode): FAR_INDICES along each axis (the other inside), for each size, both modes."""
    return _wrap_blocks(sizes, 3, lambda size: FAR_INDICES)


def wrap_classes(i, n, mode) -> np.ndarray:
    """(N,) classes of wrap_texel inputs: the mode, and below 0, inside, at or past n (either axis)."""
    where = np.where((i < 0).any(axis=1), "i < 0", np.where((i >= n).any(axis=1), "i ≥ n", "0 ≤ i < n"))
    where = np.where((np.abs(i.astype(np.float64)) >= 2**24).any(axis=1), np.char.add(where, ", |i| ≥ 2²⁴"), where)
    return np.char.add(np.where(mode == 1, "clamp, ", "repeat, "), where)


def sample_edges(w: int, h: int) -> np.ndarray:
    """st one float32 ulp either side of every texel edge and centre from −1 to 2 (REPEAT's wrap points just
    below 0 and 1 among them), signed zeros: (±0, t), (s, ±0), and just below 0 and 1 by more than an ulp."""
    u = ulp_either_side(np.arange(-w, 2 * w + 1) / w)
    uc = ulp_either_side((np.arange(-w, 2 * w) + 0.5) / w)
    v = ulp_either_side(np.arange(-h, 2 * h + 1) / h)
    vc = ulp_either_side((np.arange(-h, 2 * h) + 0.5) / h)
    zeros = np.array([[0.0, 0.3], [-0.0, 0.3], [0.55, 0.0], [0.55, -0.0], [0.0, -0.0], [-0.0, 0.0], [-0.0, -0.0]])
    below = np.concatenate([JUST_BELOW_ZERO, 1.0 + JUST_BELOW_ZERO])
    zeros = np.concatenate([zeros, np.stack([below, np.full(below.size, 0.3)], 1),
                            np.stack([np.full(below.size, 0.55), below], 1)])
    rows = [np.stack([u, np.resize(vc, u.size)], 1), np.stack([uc, np.resize(v, uc.size)], 1),
            np.stack([np.resize(u[::-1], v.size), v], 1), zeros]
    return np.concatenate(rows).astype(F)


def sample_classes(st: np.ndarray, w: int, h: int, mode: np.ndarray) -> np.ndarray:
    """(N,) classes of sampler inputs: the wrap mode, and inside [0, 1]², below 0, above 1 (either axis);
    signed zeros apart."""
    where = np.where((st < 0).any(axis=1), "st < 0", np.where((st > 1).any(axis=1), "st > 1", "0 ≤ st ≤ 1"))
    where = np.where((st == 0).any(axis=1), "signed zeros", where)
    return np.char.add(np.where(mode == 1, "clamp, ", "repeat, "), where)


def probe_sets() -> dict[str, tuple[list[np.ndarray], np.ndarray | None]]:
    """hook → (args, texture): what `texgl references` records of the solution (probes.npz)."""
    tex, st = texture(), sample_points()
    both = np.concatenate([np.zeros(len(st)), np.ones(len(st))]).astype(np.float32)
    sets = {"wrap_texel": (list(wrap_indices()), None)}
    for hook in ("sample_nearest", "sample_bilinear", "sample_hermite"):
        sets[hook] = ([np.concatenate([st, st]), both], tex)
    return sets
