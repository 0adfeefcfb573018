"""Ground truth for a bench scene: a closed form computed on the CPU without GL where the case has one
(framework/bench/analytic.py: the checker plane), else the scene point-sampled through GL_LINEAR at `ss`×`ss`
samples a pixel on a regular grid, box-filtered down in float64 (facts.md, "Ground truth"). A regular grid aliases
above its own Nyquist limit (near the checker plane's horizon), so either truth comes with its own convergence:
its RMS against the same at (ss/2)², which is as small as an error against it can meaningfully be; a closed form
also gives the supersampled truth's RMS against it (how far GL_LINEAR's truth would have been off)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from framework.bench.cases import with_filter


@dataclass(frozen=True)
class Truth:
    rgb: np.ndarray  # (H, W, 3) float64, linear
    ss: int
    self_rms: float  # against the (ss/2)² subset
    kind: str = "supersampled"  # or "closed form"
    supersampled_rms: float | None = None  # closed form: the supersampled truth's RMS against it


def box_down(img: np.ndarray, k: int) -> np.ndarray:
    """Mean of each k×k block, in float64."""
    h, w = img.shape[0] // k, img.shape[1] // k
    return img[:h * k, :w * k].reshape(h, k, w, k, -1).mean(axis=(1, 3), dtype=np.float64)


def ground_truth(renderer, scene, size: tuple[int, int], ss: int) -> Truth:
    big = renderer.render(with_filter(scene, "gl_linear", (size[0] * ss, size[1] * ss))).pixels[..., :3]
    rgb = box_down(big, ss)
    half = box_down(big[::2, ::2], ss // 2) if ss >= 2 else rgb
    return Truth(rgb=rgb, ss=ss, self_rms=float(np.sqrt(np.mean((rgb - half) ** 2))))


def closed_form_truth(renderer, scene, size: tuple[int, int], ss: int, closed_form: Callable) -> Truth:
    """closed_form(scene, size, ss) → (rgb at ss² sub-cells, at (ss/2)²), both (H, W, 3) float64."""
    rgb, coarse = closed_form(scene, size, ss)
    sampled = ground_truth(renderer, scene, size, ss)
    return Truth(rgb=rgb, ss=ss, self_rms=float(np.sqrt(np.mean((rgb - coarse) ** 2))), kind="closed form",
                 supersampled_rms=float(np.sqrt(np.mean((sampled.rgb - rgb) ** 2))))
