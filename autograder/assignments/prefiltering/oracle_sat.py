"""What the 03 checks (autograder/assignments/prefiltering/checks.py) compute from their own inputs that is a hook's reference: the
summed-area table the GLSL probes read (build_sat's contract). Here, with the oracles, so that the student
package does not hold it (its tests replay it). (The vectorised RIP lookup is the oracle's own sample_rip.)"""

from __future__ import annotations

import numpy as np


def grader_table(image: np.ndarray, scale: float = 2.0**24) -> tuple[np.ndarray, np.ndarray]:
    """A summed-area table by build_sat's contract for a small image in [−1, 1] (W·H ≤ 2^20, so every sum fits)."""
    img = np.asarray(image, np.float64)
    h, w, c = img.shape
    table = np.zeros((h + 1, w + 1, c), np.int64)
    table[1:, 1:] = np.rint(img * scale).astype(np.int64).cumsum(axis=0).cumsum(axis=1)
    return table.view(np.uint64), np.full(c, scale, np.float32)
