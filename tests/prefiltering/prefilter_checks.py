"""The 03_prefiltering solution's hooks probed on the GL device and judged by the oracles: '' when a hook is
right, else the message that names its likely mistake (the solution tests and the mutant tests share them)."""

from __future__ import annotations

import numpy as np

from framework.hookspec import HOOKS
from framework.oracles.expect import accepts
from framework.oracles.prefiltering import (diagnose_mip_level, diagnose_sampler, diagnose_sat_box,
                                            diagnose_seamless_gradients, level_probes, mip_lambda_expectation,
                                            quad_inputs, seam_quads, seamless_gradients)
from framework.probe import MAX_WIDTH


def _probe(prober, hook_file, name, args, **kw):
    return prober.run(hook_file, HOOKS[name].call, args, **kw)


def check_mip_level(prober, hook_file) -> str:
    """'' when mip_level is inside GL's legal interval on every probe, else a message naming the mistake."""
    dx, dy, size, bias, max_level = level_probes()
    a0 = np.hstack([dx, dy]).astype(np.float32)
    a1 = np.column_stack([size, bias, max_level]).astype(np.float32)
    result = _probe(prober, hook_file, "mip_level", [a0, a1])
    if not result.implemented:
        return "mip_level is not implemented"
    ok = accepts(mip_lambda_expectation(dx, dy, size, bias, max_level), result.values[:, :1])
    return diagnose_mip_level(dx, dy, size, bias, max_level, result.values[:, 0], ok)


def check_mip_sampler(prober, hook_file, name: str, wrap: int = 0, tol: float = 1e-4) -> str:
    """sample_mip_nearest or sample_trilinear on GL's own pyramid of a random 32×16 image, against the oracle."""
    rng = np.random.default_rng(11)
    img = rng.random((16, 32, 4), dtype=np.float32)
    gl = prober.gl
    tex = gl.texture((32, 16), 4, img.tobytes(), dtype="f4")
    tex.build_mipmaps()
    levels = [np.frombuffer(tex.read(level=k), np.float32).reshape(max(1, 16 >> k), max(1, 32 >> k), 4)
              for k in range(6)]
    tex.release()
    st = rng.uniform(-2, 3, (1500, 2)).astype(np.float32)
    lam = rng.uniform(-1, 6, 1500).astype(np.float32)
    result = _probe(prober, hook_file, name, [st, lam, np.full(1500, wrap, np.float32)], texture=img,
                    texture_mipmaps=True)
    if not result.implemented:
        return f"{name} is not implemented"
    return diagnose_sampler(levels, st.astype(np.float64), lam.astype(np.float64), wrap, result.values, tol, name)


def check_sat_box(prober, hook_file, table: np.ndarray, scale: np.ndarray, image: np.ndarray,
                  tol: float = 1e-4) -> str:
    """sat_box on random boxes of build_sat's (table, scale), against the exact averages of the image."""
    h, w = image.shape[:2]
    rng = np.random.default_rng(12)
    lo = np.column_stack([rng.integers(0, w, 1500), rng.integers(0, h, 1500)])
    hi = np.column_stack([rng.integers(lo[:, 0] + 1, w + 1), rng.integers(lo[:, 1] + 1, h + 1)])
    args = [np.hstack([lo, hi]).astype(np.float32), np.tile(np.asarray(scale, np.float32), (len(lo), 1))]
    result = _probe(prober, hook_file, "sat_box", args, texture=table)
    if not result.implemented:
        return "sat_box is not implemented"
    return diagnose_sat_box(image, lo, hi, result.values, tol)


def check_seamless_gradients(prober, hook_file, seed: int = 21) -> str:
    """seamless_gradients on seam_quads laid out as the prober's 2×2 quads: '' or the first hint's message."""
    uv, _ = quad_inputs(seam_quads(MAX_WIDTH // 2, seed=seed), MAX_WIDTH)
    result = _probe(prober, hook_file, "seamless_gradients", [uv])
    if not result.implemented:
        return "seamless_gradients is not implemented"
    ok = accepts(seamless_gradients(uv, MAX_WIDTH), result.values)
    if ok.all():
        return ""
    mask, text = next(h for h in diagnose_seamless_gradients(uv, MAX_WIDTH, result.values, ok) if h[0].any())
    i = int(np.flatnonzero(mask)[0])
    return f"seamless_gradients: {int((~ok).sum())} of {len(ok)} inputs wrong, e.g. at uv={uv[i].tolist()}: {text}"
