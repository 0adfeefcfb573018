"""04_bump's height_gradients under `texgl stress`: 1×1, 1×N, N×1 and odd-sized images, HDR and negative heights,
heights to ±1e30, scales from 1e-30 to 1e20 (|scale·height|·max(W, H) below 1e37: the float32 result's range),
both wrap modes, against autograder/assignments/bump/oracle.py on the same float32 inputs. The error is relative to each
component's float64 value (floored at float32's smallest normal): float32 rounding of the result is 2⁻²⁴."""

from __future__ import annotations

import numpy as np

from autograder.assignments.bump import oracle as bump
from framework.stress.model import Group

F32 = np.float32
TINY = float(np.finfo(F32).tiny)
SHAPES = ((1, 1), (1, 9), (9, 1), (2, 2), (3, 5), (7, 3), (31, 17))  # (H, W)
KINDS = {  # label: (height magnitude, scales): each product's magnitude stays inside float32
    "HDR and negative heights (−4 … 60), scale 1": (60.0, (1.0, -1.0)),
    "heights ±1e30, scales 1e-30 and 1": (1e30, (1e-30, 1.0)),
    "heights −4 … 60, tiny and huge scales (1e-30, 1e20)": (60.0, (1e-30, 1e20)),
}


def _image(h: int, w: int, magnitude: float, seed: int) -> np.ndarray:
    """Distinct heights of both signs, every texel; a constant row/column would hide a wrong neighbour."""
    rng = np.random.default_rng(seed)
    return (rng.uniform(-4.0 / 60.0, 1.0, (h, w)) * magnitude).astype(F32)


def height_gradient_cases() -> list[Group]:
    out = []
    for label, (magnitude, scales) in KINDS.items():
        cases = [(_image(h, w, magnitude, h * 31 + w), F32(s), wrap)
                 for h, w in SHAPES for s in scales for wrap in (bump.WRAPS.index("repeat"), bump.WRAPS.index("clamp"))]

        def compute(call, cases=cases):
            rows = []
            for img, s, wrap in cases:
                got = np.asarray(call("height_gradients", img, s, wrap))
                if got.shape != img.shape + (2,):
                    raise ValueError(f"height_gradients returned shape {got.shape} for a {img.shape} image")
                rows.append(got.reshape(-1, 2))
            return np.concatenate(rows)

        ref = np.concatenate([bump.height_gradients(img, s, wrap).reshape(-1, 2) for img, s, wrap in cases])
        shown = np.concatenate([np.column_stack([np.full(img.size, img.shape[0]), np.full(img.size, img.shape[1]),
                                                 img.ravel(), np.full(img.size, s), np.full(img.size, wrap)])
                                for img, s, wrap in cases]).astype(np.float64)
        big = np.full(ref.shape, np.finfo(F32).max)
        out.append(Group("height_gradients", label, [], shown, ref, -big, big, unit=np.maximum(np.abs(ref), TINY),
                         compute=compute))
    return out
