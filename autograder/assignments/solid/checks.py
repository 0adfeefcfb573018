"""07_solid's probe inputs (built here, never from a submission) and the checks its public and hidden tests share:
each check runs one hook on its inputs in the worker and judges it against the oracle's expectation, with a class
per input row for partial credit."""

from __future__ import annotations

import numpy as np

from autograder import oracles
from autograder.expect import ProbeFailure
from autograder.grids import ulp_either_side
from framework.scene.schema import MAX_OCTAVES

oracle = oracles.load("solid")
F = np.float32
MODES = {"repeat": 0, "clamp": 1}

TURBULENCE = ("turbulence = Σ_k [w_k(kept)·|noise(2^k p)| + (w_k(octaves) − w_k(kept))·TEXGL_NOISE_ABS_MEAN] / 2^k, "
              "w_k(x) = clamp(x − k, 0, 1)")
LIMIT = "octave_limit = clamp(−log2 w, 0, octaves), w = max(|∂p/∂x|, |∂p/∂y|)"
MARBLE = "marble = ½ + ½ sin(frequency·x + amplitude·turbulence(p, octaves, kept))"
WOOD = "wood = frac(rings·√(x² + y²) + amplitude·turbulence(p, octaves, kept))"
POINT = "object_point = M⁻¹ (x, y, z, 1): back to object space with the inverse model matrix"
VOLUME = ("trilinear: u = p·n − ½, i0 = ⌊u⌋, α = frac(u) per axis, the 8 texels texelFetch(tex, ivec3(i, j, k)) "
          "wrapped, weights products of (1 − α) and α")


def _rng(seed: int) -> np.random.Generator:
    return np.random.default_rng(seed)


# --- turbulence and the procedures --------------------------------------------------------------------------

def _kept(rng: np.random.Generator, octaves: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """kept for each octaves: all kept (a third), some clamped away (a third, fractional), none kept; and the class."""
    n = len(octaves)
    which = np.arange(n) % 3
    kept = np.where(which == 0, octaves, np.where(which == 1, rng.uniform(0.0, 1.0, n) * octaves, 0.0))
    return kept, np.array(["all octaves kept", "some clamped", "all clamped"])[which]


def turbulence_inputs(seed: int = 1, extent: float = 4.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(p, (octaves, kept), classes): whole and fractional octave counts, none, far points, lattice points, each
    with every octave kept, some clamped away or all of them."""
    rng = _rng(seed)
    p = rng.uniform(-extent, extent, (1500, 3))
    octaves = np.concatenate([rng.integers(1, 9, 600), rng.uniform(0.0, 8.0, 600), np.zeros(30),
                              rng.uniform(0.0, 1.0, 60), rng.integers(4, 9, 210)]).astype(float)
    counts = np.repeat(["whole octaves", "fractional octaves", "no octave", "under one octave", "whole octaves"],
                       [600, 600, 30, 60, 210])
    far = rng.uniform(100.0, 1000.0, (210, 3)) * rng.choice([-1.0, 1.0], (210, 3))
    lattice = rng.integers(-20, 20, (60, 3)).astype(float)
    p = np.concatenate([p, far, lattice])
    octaves = np.concatenate([octaves, rng.uniform(1.0, 6.0, 210), np.full(60, 5.0)])
    counts = np.concatenate([counts, np.repeat(["far points", "lattice points"], [210, 60])])
    kept, clamping = _kept(rng, octaves)
    top_p, top_ok = _top_octaves(_rng(seed + 1000))
    return (np.concatenate([p, top_p]).astype(F), np.concatenate([np.stack([octaves, kept], axis=1), top_ok]).astype(F),
            np.concatenate([np.char.add(np.char.add(counts, ", "), clamping), np.full(len(top_p), "9 to 16 octaves")]))


def _top_octaves(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """(p, (octaves, kept)) at the top of the contract's range (TEXGL_MAX_OCTAVES = 16, the scene's limit): 16
    octaves with 16, 15.5, 9 and 0 kept, and octave counts from 8 to 16 with every octave kept."""
    p = rng.uniform(-4.0, 4.0, (160, 3))
    ok = np.concatenate([np.column_stack([np.full(80, MAX_OCTAVES), np.repeat([16.0, 15.5, 9.0, 0.0], 20)]),
                         np.repeat(rng.uniform(8.0, 16.0, 40), 2).reshape(-1, 2),
                         np.repeat(np.arange(9.0, 17.0).repeat(5), 2).reshape(-1, 2)])
    return p, ok


def check_turbulence(probe, expect, p, octaves_kept, classes=None):
    expect("turbulence", oracle.expect_turbulence(p, octaves_kept[:, 0], octaves_kept[:, 1]),
           probe("turbulence", p, octaves_kept), {"p": p, "(octaves, kept)": octaves_kept}, default_hint=TURBULENCE,
           classes=classes)


def procedure_inputs(seed: int = 2, n: int = 900) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(p, (frequency, amplitude, octaves, kept), classes): with turbulence, without it (amplitude 0), fractional
    octaves; each with every octave kept, some clamped away or all of them."""
    rng = _rng(seed)
    p = rng.uniform(-2.0, 2.0, (n, 3))
    params = np.stack([rng.uniform(0.5, 8.0, n), rng.uniform(0.2, 4.0, n), rng.integers(1, 8, n)], axis=1)
    third = n // 3
    params[:third, 1] = 0.0
    params[third:2 * third, 2] = rng.uniform(0.0, 7.0, third)
    kept, clamping = _kept(rng, params[:, 2])
    kinds = np.repeat(["amplitude 0", "fractional octaves", "whole octaves"], [third, third, n - 2 * third])
    return (p.astype(F), np.concatenate([params, kept[:, None]], axis=1).astype(F),
            np.char.add(np.char.add(kinds, ", "), clamping))


def check_procedure(probe, expect, hook: str, p, params, classes=None):
    exp = getattr(oracle, f"expect_{hook}")(p, *params.T)
    names = "(rings, amplitude, octaves, kept)" if hook == "wood" else "(frequency, amplitude, octaves, kept)"
    expect(hook, exp, probe(hook, p, params), {"p": p, names: params},
           default_hint=MARBLE if hook == "marble" else WOOD, classes=classes)


# --- frequency clamping ------------------------------------------------------------------------------------

def limit_inputs(seed: int = 3) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(dpdx, dpdy, octaves, classes): footprints from 1e-5 to 10 object units, x or y the longer, one of them
    zero, both zero (w = 0: every octave), and footprints at powers of two (octave boundaries)."""
    rng = _rng(seed)
    n = 1200
    dx = rng.normal(size=(n, 3)) / np.sqrt(3.0) * 10.0 ** rng.uniform(-5.0, 1.0, (n, 1))
    dy = rng.normal(size=(n, 3)) / np.sqrt(3.0) * 10.0 ** rng.uniform(-5.0, 1.0, (n, 1))
    octaves = rng.uniform(0.0, 12.0, n)
    w = np.maximum(np.linalg.norm(dx, axis=1), np.linalg.norm(dy, axis=1))
    lim = -np.log2(w)
    classes = np.where(lim <= 0, "footprint above a cell", np.where(lim >= octaves, "all octaves kept", "clamped"))
    k = rng.integers(-2, 12, 200)
    axis = rng.normal(size=(200, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    pow_dx = axis * 2.0 ** -k[:, None]
    pow_dy = pow_dx[:, ::-1] * rng.uniform(0.0, 0.9, (200, 1))  # shorter: the x axis is w
    one_zero = rng.normal(size=(100, 3)) * 0.01
    rows_dx = np.concatenate([dx, pow_dx, one_zero, np.zeros((50, 3)), np.zeros((50, 3))])
    rows_dy = np.concatenate([dy, pow_dy, np.zeros((100, 3)), one_zero[:50], np.zeros((50, 3))])
    octaves = np.concatenate([octaves, np.full(200, 10.0), rng.uniform(1.0, 9.0, 200)])
    classes = np.concatenate([classes, np.repeat(["powers of two", "a zero derivative", "zero derivatives"],
                                                 [200, 150, 50])])
    # the ends: octaves up to 16 (the scene's limit) with w = 2^-k exactly (k = 12 … 20: below, at and past 16),
    # and w from 1e-30 (every octave) to 1e30 (none)
    ks = np.arange(12.0, 21.0)
    w_top = np.concatenate([2.0 ** -ks, [1e-30, 1e-20, 1e20, 1e30]])
    top_dx = np.zeros((len(w_top), 3))
    top_dx[:, 0] = w_top
    top_dy = top_dx[:, ::-1] * 0.5
    top_octaves = np.concatenate([np.full(len(w_top), float(MAX_OCTAVES)), np.full(len(w_top), 15.5)])
    rows_dx = np.concatenate([rows_dx, top_dx, -top_dy])
    rows_dy = np.concatenate([rows_dy, top_dy, top_dx])
    octaves = np.concatenate([octaves, top_octaves])
    classes = np.concatenate([classes, np.full(2 * len(w_top), "up to 16 octaves, w from 1e-30 to 1e30")])
    return rows_dx.astype(F), rows_dy.astype(F), octaves.astype(F), classes


def check_limit(probe, expect, dpdx, dpdy, octaves, classes=None):
    expect("octave_limit", oracle.expect_octave_limit(dpdx, dpdy, octaves), probe("octave_limit", dpdx, dpdy, octaves),
           {"dpdx": dpdx, "dpdy": dpdy, "octaves": octaves}, default_hint=LIMIT, classes=classes)


# --- object space ------------------------------------------------------------------------------------------

def _rotation(angles) -> np.ndarray:
    ax, ay, az = np.radians(angles)
    rx = np.array([[1, 0, 0], [0, np.cos(ax), -np.sin(ax)], [0, np.sin(ax), np.cos(ax)]])
    ry = np.array([[np.cos(ay), 0, np.sin(ay)], [0, 1, 0], [-np.sin(ay), 0, np.cos(ay)]])
    rz = np.array([[np.cos(az), -np.sin(az), 0], [np.sin(az), np.cos(az), 0], [0, 0, 1]])
    return rz @ ry @ rx


def model_matrix(translate, angles, scale) -> np.ndarray:
    m = np.eye(4)
    m[:3, :3] = _rotation(angles) @ np.diag(np.broadcast_to(scale, 3))
    m[:3, 3] = translate
    return m


def model_inputs(seed: int = 4, per: int = 60) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(world points, models (N, 4, 4), classes): identity, translations, rotations, scales, all of them."""
    rng = _rng(seed)
    kinds = {"identity": lambda: model_matrix((0, 0, 0), (0, 0, 0), 1.0),
             "translation": lambda: model_matrix(rng.uniform(-5, 5, 3), (0, 0, 0), 1.0),
             "rotation": lambda: model_matrix((0, 0, 0), rng.uniform(-180, 180, 3), 1.0),
             "scale": lambda: model_matrix((0, 0, 0), (0, 0, 0), rng.uniform(0.3, 3.0, 3)),
             "translation, rotation and scale": lambda: model_matrix(rng.uniform(-5, 5, 3), rng.uniform(-180, 180, 3),
                                                                     rng.uniform(0.3, 3.0, 3))}
    models, classes = [], []
    for name, make in kinds.items():
        for _ in range(per):
            models.append(make())
            classes.append(name)
    models = np.asarray(models).astype(F)
    world = rng.uniform(-4.0, 4.0, (len(models), 3)).astype(F)
    return world, models, np.asarray(classes)


def check_object_point(probe, expect, world, models, classes=None):
    rows = [models[:, r, :] for r in range(3)]
    expect("object_point", oracle.expect_object_point(world, models), probe("object_point", world, *rows),
           {"world_pos": world, "model row 0": rows[0], "model row 1": rows[1], "model row 2": rows[2]},
           default_hint=POINT, classes=classes)


# --- the volume ----------------------------------------------------------------------------------------------

def volume(w: int, h: int, d: int, seed: int = 0) -> np.ndarray:
    """A (D, H, W, 4) volume of distinct values, alpha included."""
    return _rng(seed).uniform(0.0, 1.0, (d, h, w, 4)).astype(F)


def volume_points(w: int, h: int, d: int, seed: int = 5) -> np.ndarray:
    """p inside and outside [0, 1]³, one float32 ulp either side of texel edges and centres along each axis (the
    others random), and signed zeros."""
    rng = _rng(seed)
    inside = rng.uniform(0.0, 1.0, (400, 3))
    outside = rng.uniform(-1.5, 2.5, (300, 3))
    rows = [inside, outside]
    for axis, n in enumerate((w, h, d)):
        edges = ulp_either_side(np.concatenate([np.arange(-1, n + 2) / n, (np.arange(-1, n + 1) + 0.5) / n]))
        pts = rng.uniform(0.0, 1.0, (len(edges), 3))
        pts[:, axis] = edges
        rows.append(pts)
    zeros = np.array([[0.0, 0.4, 0.6], [-0.0, 0.4, 0.6], [0.3, -0.0, 0.6], [0.3, 0.4, -0.0], [-0.0, -0.0, -0.0]])
    rows.append(zeros)
    return np.concatenate(rows).astype(F)


def volume_classes(p: np.ndarray, mode: np.ndarray) -> np.ndarray:
    where = np.where(((p < 0) | (p > 1)).any(axis=1), "outside [0, 1]³", "inside [0, 1]³")
    return np.char.add(np.where(mode == MODES["clamp"], "clamp, ", "repeat, "), where)


def check_volume(probe, expect, vol, p, wrap: int, classes=None):
    mode = np.full(len(p), wrap, F)
    expect("sample_volume", oracle.expect_sample_volume(vol, p, wrap), probe("sample_volume", p, mode, texture=vol),
           {"p": p, "wrap": mode}, default_hint=VOLUME, classes=classes)


# --- the object moves, the pattern moves with it ----------------------------------------------------------------

MOVED = ("the pattern slid over the object when it moved: the texture is evaluated at the world-space point; "
         "object_point must take it back to object space (M⁻¹ (x, y, z, 1)), so the pattern stays carved in the object")
MOVED_TOLERANCE = 0.01  # mean |difference|: the same object seen the same way from a moved frame differs by rounding


def check_moved(still: np.ndarray, moved: np.ndarray) -> None:
    """Fails (ProbeFailure, naming the mistake) unless the two renders, the object and the camera moved together, agree."""
    diff = float(np.abs(still[..., :3].astype(np.float64) - moved[..., :3]).mean())
    if diff > MOVED_TOLERANCE:
        raise ProbeFailure(f"object_a and object_b differ by {diff:.4f} on average (at most {MOVED_TOLERANCE}): "
                           + MOVED)
