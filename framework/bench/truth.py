"""Ground truth for a bench scene: the scene point-sampled through GL_LINEAR at `ss`×`ss` samples a pixel on a
regular grid, box-filtered down in float64 (facts.md, "Ground truth"). A regular grid aliases above its own
Nyquist limit (near the checker plane's horizon), so the truth comes with its own convergence: its RMS against
the (ss/2)² subset of its samples, which is as small as an error against it can meaningfully be."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from framework.bench.cases import with_filter


@dataclass(frozen=True)
class Truth:
    rgb: np.ndarray  # (H, W, 3) float64, linear
    ss: int
    self_rms: float  # against the (ss/2)² subset


def box_down(img: np.ndarray, k: int) -> np.ndarray:
    """Mean of each k×k block, in float64."""
    h, w = img.shape[0] // k, img.shape[1] // k
    return img[:h * k, :w * k].reshape(h, k, w, k, -1).mean(axis=(1, 3), dtype=np.float64)


def ground_truth(renderer, scene, size: tuple[int, int], ss: int) -> Truth:
    big = renderer.render(with_filter(scene, "gl_linear", (size[0] * ss, size[1] * ss))).pixels[..., :3]
    rgb = box_down(big, ss)
    half = box_down(big[::2, ::2], ss // 2) if ss >= 2 else rgb
    return Truth(rgb=rgb, ss=ss, self_rms=float(np.sqrt(np.mean((rgb - half) ** 2))))
