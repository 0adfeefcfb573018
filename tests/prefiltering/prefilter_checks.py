"""The 03_prefiltering solution's hooks probed on the GL device and judged as the grader judges them (the oracles'
expectations with their mistakes, autograder/expect.py's judge): '' when a hook is right, else the judge's message,
which names the mistake an output matches (the solution tests and the mutant tests share them)."""

from __future__ import annotations

import numpy as np

from autograder.expect import judge
from framework.hookspec import HOOKS
from autograder.assignments.prefiltering import oracle
from framework.probe import MAX_WIDTH


def _probe(prober, hook_file, name, args, **kw):
    return prober.run(hook_file, HOOKS[name].call, args, **kw)


def _verdict(name, exp, result, inputs) -> str:
    if not result.implemented:
        return f"{name} is not implemented"
    v = judge(name, exp, result.values, result.not_implemented, inputs)
    return "" if v.passed else v.message


def check_mip_level(prober, hook_file) -> str:
    """'' when mip_level is inside GL's legal interval on every probe, else a message naming the mistake."""
    dx, dy, size, bias, max_level = oracle.level_probes()
    a0 = np.hstack([dx, dy]).astype(np.float32)
    a1 = np.column_stack([size, bias, max_level]).astype(np.float32)
    result = _probe(prober, hook_file, "mip_level", [a0, a1])
    return _verdict("mip_level", oracle.mip_lambda_expectation(dx, dy, size, bias, max_level), result,
                    {"dst_dx": dx, "dst_dy": dy})


def gl_levels(gl, img: np.ndarray) -> list[np.ndarray]:
    """GL's own pyramid of img (what the probe's texture gets), read back."""
    h, w = img.shape[:2]
    tex = gl.texture((w, h), 4, img.tobytes(), dtype="f4")
    tex.build_mipmaps()
    levels = [np.frombuffer(tex.read(level=k), np.float32).reshape(max(1, h >> k), max(1, w >> k), 4)
              .astype(np.float64) for k in range(int(np.log2(max(w, h))) + 1)]
    tex.release()
    return levels


def check_mip_sampler(prober, hook_file, name: str, wrap: int = 0, tol: float = 1e-4) -> str:
    """sample_mip_nearest or sample_trilinear on GL's own pyramid of a random 32×16 image, against the oracle."""
    rng = np.random.default_rng(11)
    img = rng.random((16, 32, 4), dtype=np.float32)
    st = rng.uniform(-2, 3, (1500, 2)).astype(np.float32)
    lam = rng.uniform(-1, 6, 1500).astype(np.float32)
    result = _probe(prober, hook_file, name, [st, lam, np.full(1500, wrap, np.float32)], texture=img,
                    texture_mipmaps=True)
    exp = oracle.sampler_expectation(gl_levels(prober.gl, img), st.astype(np.float64), lam.astype(np.float64),
                                     np.full(1500, wrap), name, tol)
    return _verdict(name, exp, result, {"st": st, "lambda": lam})


def check_sat_box(prober, hook_file, table: np.ndarray, scale: np.ndarray, image: np.ndarray,
                  tol: float = 1e-4) -> str:
    """sat_box on random boxes of build_sat's (table, scale), against the exact averages of the image."""
    h, w = image.shape[:2]
    rng = np.random.default_rng(12)
    lo = np.column_stack([rng.integers(0, w, 1500), rng.integers(0, h, 1500)])
    hi = np.column_stack([rng.integers(lo[:, 0] + 1, w + 1), rng.integers(lo[:, 1] + 1, h + 1)])
    args = [np.hstack([lo, hi]).astype(np.float32), np.tile(np.asarray(scale, np.float32), (len(lo), 1))]
    result = _probe(prober, hook_file, "sat_box", args, texture=table)
    return _verdict("sat_box", oracle.sat_box_expectation(image, lo, hi, tol, table, scale), result,
                    {"lo": lo, "hi": hi})


def check_seamless_gradients(prober, hook_file, seed: int = 21) -> str:
    """seamless_gradients on seam_quads laid out as the prober's 2×2 quads."""
    uv, _ = oracle.quad_inputs(oracle.seam_quads(MAX_WIDTH // 2, seed=seed), MAX_WIDTH)
    result = _probe(prober, hook_file, "seamless_gradients", [uv])
    return _verdict("seamless_gradients", oracle.seamless_gradients(uv, MAX_WIDTH), result, {"uv": uv})
