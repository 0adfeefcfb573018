"""What the 03 checks (autograder/prefiltering.py) compute from their own inputs, and each a hook's reference:
the RIP lookup vectorised over the inputs, and the summed-area table the GLSL probes read (build_sat's
contract). Here, with the oracles, so that the student package holds neither (its tests replay them)."""

from __future__ import annotations

import numpy as np

from framework.oracles.prefiltering import bilinear_level, rip_levels


def sample_rip(rip, st, dx, dy, wrap: int) -> np.ndarray:
    """sample_rip, vectorised over the inputs (every level sampled at every st, then gathered)."""
    qu, qv = len(rip[0]) - 1, len(rip) - 1
    h, w = rip[0][0].shape[:2]
    lam = rip_levels(dx, dy, np.array([w, h], np.float64), np.array([qu, qv], np.float64))
    iu, iv = np.floor(lam[:, 0]).astype(int), np.floor(lam[:, 1]).astype(int)
    fu, fv = (lam[:, 0] - iu)[:, None], (lam[:, 1] - iv)[:, None]
    s = np.stack([np.stack([bilinear_level(lv, st, wrap) for lv in row]) for row in rip])  # (qv+1, qu+1, N, c)
    n = np.arange(len(st))

    def at(i, j):
        return s[np.minimum(j, qv), np.minimum(i, qu), n]

    return ((1 - fv) * ((1 - fu) * at(iu, iv) + fu * at(iu + 1, iv))
            + fv * ((1 - fu) * at(iu, iv + 1) + fu * at(iu + 1, iv + 1)))


def grader_table(image: np.ndarray, scale: float = 2.0**24) -> tuple[np.ndarray, np.ndarray]:
    """A summed-area table by build_sat's contract for a small image in [−1, 1] (W·H ≤ 2^20, so every sum fits)."""
    img = np.asarray(image, np.float64)
    h, w, c = img.shape
    table = np.zeros((h + 1, w + 1, c), np.int64)
    table[1:, 1:] = np.rint(img * scale).astype(np.int64).cumsum(axis=0).cumsum(axis=1)
    return table.view(np.uint64), np.full(c, scale, np.float32)
