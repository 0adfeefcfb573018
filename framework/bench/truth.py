"""Ground truth for a bench scene, with its own estimated error. Computed without the methods it ranks where it can
be (framework/bench/analytic.py, float64 on the CPU): the checker plane exactly (polygon areas), a textured plane
by jittered supersampling of the texture's float64 bilinear reconstruction; else (the teapot: a mesh, no CPU
rasterizer here) the scene point-sampled through GL_LINEAR at `ss`×`ss` samples a pixel on a regular grid,
box-filtered in float64, which is neither independent of GL_LINEAR and `bilinear` nor free of aliasing (its error
is estimated against the same at (ss/2)²). A ranking is resolved where the truth is independent and its error is at
most a tenth of the smallest error it ranks (`resolved`); the bench says so beside each table."""

from __future__ import annotations

import dataclasses
import hashlib
import inspect
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from framework.bench import analytic
from framework.bench.cases import with_filter

CACHE = Path.home() / ".cache" / "texgl" / "bench_truth"

RESOLUTION = 10  # a truth resolves errors this many times its own


@dataclass(frozen=True)
class Truth:
    rgb: np.ndarray  # (H, W, 3) float64, linear
    ss: int
    error: float  # its estimated RMS error
    kind: str  # "exact", "float64 supersampled" or "GL_LINEAR supersampled"
    how: str  # how `error` was estimated, for the table
    independent: bool  # computed without GL (and so without the methods it ranks)
    supersampled_rms: float | None = None  # the GL_LINEAR ss² truth's RMS against it (what that truth was off by)


def box_down(img: np.ndarray, k: int) -> np.ndarray:
    """Mean of each k×k block, in float64."""
    h, w = img.shape[0] // k, img.shape[1] // k
    return img[:h * k, :w * k].reshape(h, k, w, k, -1).mean(axis=(1, 3), dtype=np.float64)


def gl_truth(renderer, scene, size: tuple[int, int], ss: int) -> Truth:
    big = renderer.render(with_filter(scene, "gl_linear", (size[0] * ss, size[1] * ss))).pixels[..., :3]
    rgb = box_down(big, ss)
    half = box_down(big[::2, ::2], ss // 2) if ss >= 2 else rgb
    return Truth(rgb=rgb, ss=ss, error=float(np.sqrt(np.mean((rgb - half) ** 2))), kind="GL_LINEAR supersampled",
                 how=f"GL_LINEAR at {ss}² samples a pixel; its RMS against {ss // 2}²", independent=False)


def ground_truth(renderer, scene, size: tuple[int, int], ss: int) -> Truth:
    """The scene's truth: exact, else float64 on the CPU, else GL_LINEAR's (see the module's docstring)."""
    if analytic.is_checker_plane(scene):
        rgb, rounding = analytic.checker_plane(scene, size)
        truth = Truth(rgb=rgb, ss=ss, error=rounding, kind="exact", independent=True,
                      how="exact, polygon areas in float64; its rounding: max |Σ areas − 1| over covered pixels")
    elif analytic.is_textured_plane(scene):
        n = 2 * ss
        rgb, error = textured_plane(scene, size, n)
        truth = Truth(rgb=rgb, ss=n, error=error, kind="float64 supersampled", independent=True,
                      how=f"float64 bilinear at {n}² jittered samples a pixel; half the RMS between its two halves")
    else:
        return gl_truth(renderer, scene, size, ss)
    sampled = gl_truth(renderer, scene, size, ss)
    return Truth(**{**truth.__dict__, "supersampled_rms": float(np.sqrt(np.mean((sampled.rgb - truth.rgb) ** 2)))})


def _digest(scene, size: tuple[int, int], n: int) -> str:
    """Of what a textured plane's truth depends on: the scene as read, its size, n, and the code of analytic.py,
    the oracle's bilinear, the procedural textures and the camera (the seed is analytic.py's default)."""
    from framework import camera
    from autograder.assignments.reconstruction import oracle as reconstruction
    from framework.textures import procedural

    code = "".join(inspect.getsource(m) for m in (analytic, reconstruction, procedural, camera))
    key = repr((dataclasses.replace(scene, path=Path(scene.path).name), size, n))
    return hashlib.blake2b((code + key).encode(), digest_size=12).hexdigest()


def textured_plane(scene, size: tuple[int, int], n: int) -> tuple[np.ndarray, float]:
    """analytic.textured_plane, cached under ~/.cache/texgl/bench_truth by `_digest` (the 512² zone plate's at 8²
    samples a pixel took 24 s of a --quick run at load 9)."""
    path = CACHE / f"{_digest(scene, size, n)}.npz"
    if path.is_file():
        with np.load(path) as saved:
            return saved["rgb"], float(saved["error"])
    rgb, error = analytic.textured_plane(scene, size, n)
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_suffix(f".{os.getpid()}.npz")  # whole or absent: another bench may read it meanwhile
    np.savez(partial, rgb=rgb, error=error)
    os.replace(partial, path)
    return rgb, error


def resolved(truth: Truth, errors: list[float]) -> bool:
    """Whether the truth can rank these RMS errors: independent of them, and RESOLUTION times below the least."""
    return truth.independent and RESOLUTION * truth.error <= min(errors)
