"""The sample store: every sample of an image laid out in one float texture, as antialiasing_support.glsl reads it.

Row 0, texel 0: (W, H, n, L). Rows 1 … L: the position grids (row 1 + ℓ, texel k: sample k's (x, y) in [0, 1)² in
grid ℓ). Then an n×n mosaic of W×H blocks: block k = (k mod n, k div n) holds sample k of every pixel, rgb, and
alpha 1 + ℓ, the grid of its position (0: no sample k there). A pass of the accumulation renders straight into its
block (a viewport), so no copy is made; `store_array` builds the same layout on the CPU for probes and tests.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class StoreLayout:
    width: int
    height: int
    n: int  # the mosaic is n×n blocks: up to n² samples a pixel
    grids: int  # L, the position rows

    @property
    def size(self) -> tuple[int, int]:
        """The texture's (width, height) in texels."""
        return self.width * self.n, self.height * self.n + 1 + self.grids

    def block(self, k: int) -> tuple[int, int, int, int]:
        """Sample k's viewport (x, y, w, h) in the texture (GL's y up, row 0 at the bottom)."""
        return ((k % self.n) * self.width, (k // self.n) * self.height + 1 + self.grids, self.width, self.height)


def layout_for(width: int, height: int, count: int, grids: int = 1) -> StoreLayout:
    return StoreLayout(width, height, max(1, math.ceil(math.sqrt(count))), grids)


def header_rows(layout: StoreLayout, positions: np.ndarray) -> np.ndarray:
    """(1 + L, width, 4) float32: the header and the position rows (positions (L, K, 2))."""
    w, _ = layout.size
    rows = np.zeros((1 + layout.grids, w, 4), np.float32)
    rows[0, 0] = (layout.width, layout.height, layout.n, layout.grids)
    positions = np.asarray(positions, np.float64)
    rows[1:1 + len(positions), : positions.shape[1], :2] = positions
    return rows


def store_array(colours: np.ndarray, grids: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """The store's texels (rows bottom first, as GL holds them), from colours (H, W, K, 3), grids (H, W, K) (−1:
    no sample) and positions (L, K, 2): the layout the oracle's arrays describe (autograder/assignments/antialiasing/oracle.py)."""
    h, w, k = np.shape(grids)
    layout = layout_for(w, h, k, len(positions))
    tw, th = layout.size
    out = np.zeros((th, tw, 4), np.float32)
    out[: 1 + layout.grids] = header_rows(layout, positions)
    for s in range(k):
        x, y, _, _ = layout.block(s)
        out[y:y + h, x:x + w, :3] = np.asarray(colours)[:, :, s]
        out[y:y + h, x:x + w, 3] = np.asarray(grids)[:, :, s] + 1
    return out
