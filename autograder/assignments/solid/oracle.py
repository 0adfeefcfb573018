"""Oracles for 07_solid: solid textures in float64 (slides "Textures 3D (solid textures)"): Perlin's improved noise,
turbulence, marble, wood, the octave limit that filters them (frequency clamping), the object-space point, and the
3D table texture read trilinearly as GL reads a 3D texture (OpenGL 4.6 §8.14.2, with a third index).

A volume here is in GL's layout: (D, H, W, 4), [k][j][i] is texel (i, j, k); p in [0, 1]³ covers it, in texel units
u = p.x·W, v = p.y·H, w = p.z·D, texel (i, j, k) centred at (i + ½, j + ½, k + ½).
"""

from __future__ import annotations

import dataclasses
import functools
import re
from pathlib import Path

import numpy as np

from framework.hookspec import WRAP_MODES
from framework.oracles.expect import EPS32, Expectation, mistake, tolerance_from_float32, with_mistakes

NOISE_GLSL = Path(__file__).resolve().parents[3] / "framework" / "features" / "solid" / "noise.glsl"
MAX_OCTAVES = 16  # turbulence's loop bound (solid.glsl and the scene's limit)
PERIOD = 256  # the noise repeats every 256 along each axis: the permutation wraps the cell index


def _permutation() -> np.ndarray:
    """The GLSL's own table (one table for both), doubled as Perlin indexes it (p[i] for i < 512)."""
    text = NOISE_GLSL.read_text()
    body = re.search(r"TEXGL_PERM\[256\]\s*=\s*int\[256\]\(([^)]*)\)", text)
    perm = np.array([int(v) for v in body[1].split(",")], dtype=np.int64)
    if sorted(perm.tolist()) != list(range(256)):
        raise ValueError(f"{NOISE_GLSL}: TEXGL_PERM is not a permutation of 0 … 255")
    return np.concatenate([perm, perm])


PERM = _permutation()


def _abs_mean() -> float:
    """TEXGL_NOISE_ABS_MEAN, the mean of |noise| (noise.glsl states it; tests/solid/test_noise.py measures it)."""
    return float(re.search(r"TEXGL_NOISE_ABS_MEAN\s*=\s*([0-9.]+)\s*;", NOISE_GLSL.read_text())[1])


NOISE_ABS_MEAN = _abs_mean()


def _rows(p, k: int = 3) -> np.ndarray:
    return np.asarray(p, dtype=np.float64).reshape(len(p), -1)[:, :k]


def fade(t):
    """6t⁵ − 15t⁴ + 10t³ (Perlin 2002)."""
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0)


def _grad(h, x, y, z):
    h = h & 15
    u = np.where(h < 8, x, y)
    v = np.where(h < 4, y, np.where((h == 12) | (h == 14), x, z))
    return np.where(h & 1, -u, u) + np.where(h & 2, -v, v)


def noise(p) -> np.ndarray:
    """(N,): Perlin's improved noise at the points p (N, 3), exactly as his reference code computes it."""
    p = _rows(p)
    c = np.floor(p)
    x, y, z = (p - c).T
    i, j, k = np.mod(c, PERIOD).astype(np.int64).T
    u, v, w = fade(x), fade(y), fade(z)
    a = PERM[i] + j
    aa, ab = PERM[a] + k, PERM[a + 1] + k
    b = PERM[i + 1] + j
    ba, bb = PERM[b] + k, PERM[b + 1] + k

    def lerp(t, lo, hi):
        return lo + t * (hi - lo)
    return lerp(w, lerp(v, lerp(u, _grad(PERM[aa], x, y, z), _grad(PERM[ba], x - 1, y, z)),
                        lerp(u, _grad(PERM[ab], x, y - 1, z), _grad(PERM[bb], x - 1, y - 1, z))),
                lerp(v, lerp(u, _grad(PERM[aa + 1], x, y, z - 1), _grad(PERM[ba + 1], x - 1, y, z - 1)),
                     lerp(u, _grad(PERM[ab + 1], x, y - 1, z - 1), _grad(PERM[bb + 1], x - 1, y - 1, z - 1))))


def shared_noise():
    """noise(), remembering what it computed: an expectation and its mistakes' variants ask for the same octaves of
    the same points. One per expectation, forgotten with it."""
    seen: dict[bytes, np.ndarray] = {}

    def noise_of(q: np.ndarray) -> np.ndarray:
        key = np.ascontiguousarray(q, dtype=np.float64).tobytes()  # (N, 3): its length gives N
        if key not in seen:
            seen[key] = noise(q)
        return seen[key]
    return noise_of


def _octave_weights(octaves, n: int) -> np.ndarray:
    """(N, MAX_OCTAVES): w_k = clamp(octaves − k, 0, 1): 1 for the whole octaves, frac(octaves) for the next, then 0."""
    o = np.broadcast_to(np.asarray(octaves, dtype=np.float64).reshape(-1), (n,))
    return np.clip(o[:, None] - np.arange(MAX_OCTAVES)[None, :], 0.0, 1.0)


def turbulence(p, octaves, kept=None, *, absolute: bool = True, frequency=lambda k: 2.0 ** k, amplitude=None,
               faded: bool = True, mean: float | None = None, noise_of=noise) -> np.ndarray:
    """(N,): Σ_k [w_k(kept)·|noise(2^k p)| + (w_k(octaves) − w_k(kept))·μ] / 2^k over octaves k = 0, 1, …, with
    w_k(x) = clamp(x − k, 0, 1) and μ = NOISE_ABS_MEAN: the octaves past `kept` (frequency clamping) take the mean
    of |noise| (kept None: all kept). The keywords are the mistakes' variants (no abs, another frequency or amplitude
    per octave, no fade, another mean: 0 drops the clamped octaves); noise_of: shared_noise() for an expectation's."""
    p = _rows(p)
    kept = octaves if kept is None else kept
    full, near = _octave_weights(octaves, len(p)), _octave_weights(kept, len(p))
    near = np.minimum(near, full)
    if not faded:
        full, near = np.floor(full), np.floor(near)
    mu = NOISE_ABS_MEAN if mean is None else mean
    total = np.zeros(len(p))
    with np.errstate(divide="ignore", invalid="ignore"):
        for k in range(MAX_OCTAVES):
            if not (full[:, k] > 0).any():
                break
            f = float(frequency(k))
            a = f if amplitude is None else float(amplitude(k))
            n = noise_of(p * f) if (near[:, k] > 0).any() else np.zeros(len(p))
            shown = np.abs(n) if absolute else n
            term = np.where(near[:, k] > 0, near[:, k] * shown, 0.0) + (full[:, k] - near[:, k]) * mu
            total = total + np.where(full[:, k] > 0, term / a, 0.0)
    return total


def footprint(dpdx, dpdy) -> np.ndarray:
    """(N,): w = max(|∂p/∂x|, |∂p/∂y|), the pixel's size in object-space units (along its worse axis)."""
    return np.maximum(np.linalg.norm(_rows(dpdx), axis=1), np.linalg.norm(_rows(dpdy), axis=1))


def octave_limit(dpdx, dpdy, octaves) -> np.ndarray:
    """(N,): clamp(−log2 w, 0, octaves): octave k (cells 2^−k wide) is kept while a cell spans at least two
    pixels, 2^−k ≥ 2w (Nyquist), that is for k < −log2 w; the fraction fades the last one. w = 0 keeps all."""
    with np.errstate(divide="ignore"):
        n = -np.log2(footprint(dpdx, dpdy))
    return np.clip(n, 0.0, np.asarray(octaves, dtype=np.float64).reshape(-1))


def marble(p, frequency, amplitude, octaves, kept, turb=turbulence) -> np.ndarray:
    """(N,) in [0, 1]: ½ + ½ sin(frequency·x + amplitude·turbulence(p)): stripes across x, bent by turbulence."""
    p = _rows(p)
    return 0.5 + 0.5 * np.sin(_col(frequency) * p[:, 0] + _col(amplitude) * turb(p, octaves, kept))


def wood(p, rings, amplitude, octaves, kept, turb=turbulence, radius=None) -> np.ndarray:
    """(N,) in [0, 1): frac(rings·r + amplitude·turbulence(p)), r = √(x² + y²) the distance to the z axis: rings
    around the trunk, wavy by turbulence."""
    p = _rows(p)
    r = np.hypot(p[:, 0], p[:, 1]) if radius is None else radius(p)
    x = _col(rings) * r + _col(amplitude) * turb(p, octaves, kept)
    return x - np.floor(x)


def _col(v) -> np.ndarray:
    return np.asarray(v, dtype=np.float64).reshape(-1)


def object_point(world, model) -> np.ndarray:
    """(N, 3): the world point taken back to object space, M⁻¹ (x, y, z, 1) (model: (N, 4, 4) or (4, 4))."""
    world = _rows(world)
    m = np.broadcast_to(np.asarray(model, dtype=np.float64), (len(world), 4, 4))
    h = np.concatenate([world, np.ones((len(world), 1))], axis=1)
    return np.linalg.solve(m, h[:, :, None])[:, :3, 0]


# --- the volume ------------------------------------------------------------------------------------------

def _clamp_mode(wrap, n: int) -> np.ndarray:
    w = WRAP_MODES[wrap] if isinstance(wrap, str) else wrap
    return np.broadcast_to(np.asarray(w).reshape(-1) if np.ndim(w) else np.asarray(w), (n,)).astype(int) == \
        WRAP_MODES["clamp"]


def _fetch(volume, ijk, clamp, swapped: bool = False, wrapped: bool = True) -> np.ndarray:
    """Texels (N, 4) at integer (i, j, k), wrapped per axis; `swapped`: read at (k, j, i) (a mistake; what falls
    outside reads 0, as texelFetch does under robust access); `wrapped` False: not wrapped (a mistake)."""
    d, h, w = volume.shape[:3]
    n = np.array([w, h, d])
    if wrapped:
        ijk = np.where(clamp[:, None], np.clip(ijk, 0, n - 1), np.mod(ijk, n))
    if swapped:
        ijk = ijk[:, ::-1]
    inside = ((ijk >= 0) & (ijk < n)).all(axis=1)[:, None]
    c = np.clip(ijk, 0, n - 1)
    return np.where(inside, volume[c[:, 2], c[:, 1], c[:, 0]], 0.0)


def sample_volume(volume, p, wrap, *, shift: float = 0.5, swapped: bool = False, wrapped: bool = True,
                  nearest_axes: tuple[bool, bool, bool] = (False, False, False), reversed_weights: bool = False):
    """(N, 4): GL_LINEAR on a 3D texture: i0 = ⌊u − ½⌋, α = frac(u − ½) per axis, the 8 texels wrapped
    (REPEAT: mod n; CLAMP_TO_EDGE: clamped), blended trilinearly. The keywords are the mistakes' variants."""
    volume = np.asarray(volume, dtype=np.float64)
    d, h, w = volume.shape[:3]
    u = _rows(p) * np.array([w, h, d]) - shift
    corner = np.floor(u)
    a = u - corner
    a = np.where(np.array(nearest_axes)[None, :], np.round(a), a)  # that axis snaps to the nearer texel
    if reversed_weights:
        a = 1.0 - a
    i0 = corner.astype(np.int64)
    clamp = _clamp_mode(wrap, len(u))
    out = np.zeros((len(u), volume.shape[3]))
    for corner_bits in range(8):
        o = np.array([(corner_bits >> b) & 1 for b in range(3)])
        weight = np.prod(np.where(o[None, :] == 1, a, 1.0 - a), axis=1)[:, None]
        out += weight * _fetch(volume, i0 + o, clamp, swapped, wrapped)
    return out


# --- expectations ------------------------------------------------------------------------------------------

def _f32(a) -> np.ndarray:
    return np.asarray(a, dtype=np.float32).astype(np.float64)


NOISE_FLOOR = 2e-6  # a float32 noise: fade, 8 gradients and 7 lerps of values of order 1 (measured ≤ 5e-7)
T_ABS = "turbulence sums |noise(2^k p)| / 2^k: the absolute value is missing (it folds the noise into creases)"
T_LINEAR = "octave k has frequency 2^k (and weight 1 / 2^k), not 2k: 1, 2, 4, 8, …, not 1, 2, 4, 6, …"
T_LINEAR_ZERO = "octave k has frequency 2^k (and weight 1 / 2^k), not 2k: octave 0 is p itself, weight 1 (2·0 = 0)"
T_UNWEIGHTED = "octave k is weighted 1 / 2^k: without it every octave counts as much as the first"
T_FREQ_ONLY = "octave k is evaluated at 2^k p: the frequency is missing (only the weight 1 / 2^k is there)"
T_FADE = ("the last octave fades in: octave ⌊octaves⌋ weighs frac(octaves) (the sum must be continuous in "
          "octaves), octaves beyond count 0")
T_EXTRA = "octaves k = 0 … ⌈octaves⌉ − 1 only: one octave too many is summed"
T_DROPPED = ("the octaves past `kept` were dropped: each takes the mean of |noise| instead, (w_k(octaves) − w_k(kept))·"
             "TEXGL_NOISE_ABS_MEAN / 2^k (0 darkens what the pixel cannot resolve)")
T_KEPT_IGNORED = "only the first `kept` octaves are evaluated (frequency clamping): the others take the mean of |noise|"


def expect_noise(p) -> Expectation:
    """texgl_noise at the float32 points p: the exact noise of that point, within a float32 floor."""
    p = _f32(p)
    value = noise(p)[:, None]
    return Expectation(value=value, low=value - NOISE_FLOOR, high=value + NOISE_FLOOR, components=("noise",))


def _turbulence_floor(octaves) -> np.ndarray:
    return NOISE_FLOOR * (1.0 + np.minimum(_col(octaves), MAX_OCTAVES))[:, None]


def expect_turbulence(p, octaves, kept) -> Expectation:
    p, octaves, kept = _f32(p), _f32(octaves).reshape(-1), _f32(kept).reshape(-1)
    turb = functools.partial(turbulence, noise_of=shared_noise())
    value = turb(p, octaves, kept)[:, None]
    floor = _turbulence_floor(octaves)
    exp = Expectation(value=value, low=value - floor, high=value + floor, components=("turbulence",))
    return with_mistakes(exp, [mistake(exp, hint, wrong) for hint, wrong in _turbulence_mistakes(p, octaves, kept, turb)])


def _turbulence_mistakes(p, octaves, kept, turb) -> list[tuple[str, np.ndarray]]:
    two_k = lambda k: max(2.0 * k, 1.0)  # noqa: E731
    return [(T_ABS, turb(p, octaves, kept, absolute=False)),
            (T_LINEAR, turb(p, octaves, kept, frequency=two_k)),
            (T_LINEAR_ZERO, turb(p, octaves, kept, frequency=lambda k: 2.0 * k)),
            (T_UNWEIGHTED, turb(p, octaves, kept, amplitude=lambda k: 1.0)),
            (T_FREQ_ONLY, turb(p, octaves, kept, frequency=lambda k: 1.0, amplitude=lambda k: 2.0 ** k)),
            (T_DROPPED, turb(p, octaves, kept, mean=0.0)),
            (T_KEPT_IGNORED, turb(p, octaves)),
            (T_FADE, turb(p, octaves, kept, faded=False)),
            (T_EXTRA, turb(p, np.ceil(octaves), np.ceil(kept), faded=False))]


L_SIGN = "−log2 w, not log2 w: smaller pixels (w → 0) keep more octaves"
L_SQUARE = "w is a length, max(|∂p/∂x|, |∂p/∂y|): log2 of its square is twice the log"
L_CLAMP = "the octave count is clamped to [0, octaves]: never negative, never more than the scene's octaves"
L_NYQUIST = ("octave k is kept while its cells (2^−k) span two pixels, 2^−k ≥ 2w: the count is −log2 w, not "
             "−log2(w/2) (one octave too many, which aliases)")
L_SUM = "w = max(|∂p/∂x|, |∂p/∂y|), the longer of the two pixel axes, not their sum"
L_MIN = "w = max(|∂p/∂x|, |∂p/∂y|), the longer axis: the shorter one keeps octaves that alias along the other"


def expect_octave_limit(dpdx, dpdy, octaves) -> Expectation:
    """Within the spread of clamp(−log2 w, 0, octaves) over float32 rounding of the derivatives, plus a floor."""
    dpdx, dpdy, octaves = _f32(dpdx), _f32(dpdy), _f32(octaves).reshape(-1)
    w = footprint(dpdx, dpdy)
    with np.errstate(divide="ignore"):  # w = 0: −log2 0 = ∞, clamped to octaves
        value, low, high = tolerance_from_float32(lambda ww, o: np.clip(-np.log2(ww), 0.0, o), [w, octaves],
                                                  rel=(4 * EPS32, 0.0), floor=1e-6)
    exp = Expectation(value=value, low=low, high=high, components=("octaves",))
    with np.errstate(divide="ignore"):
        lw = np.log2(w)
        sum_w = np.linalg.norm(dpdx, axis=1) + np.linalg.norm(dpdy, axis=1)
        min_w = np.minimum(np.linalg.norm(dpdx, axis=1), np.linalg.norm(dpdy, axis=1))
        wrong = [(L_SIGN, np.clip(lw, 0.0, octaves)), (L_SQUARE, np.clip(-2.0 * lw, 0.0, octaves)),
                 (L_CLAMP, -lw), (L_CLAMP, np.minimum(-lw, octaves)), (L_CLAMP, np.maximum(-lw, 0.0)),
                 (L_NYQUIST, np.clip(1.0 - lw, 0.0, octaves)), (L_SUM, np.clip(-np.log2(sum_w), 0.0, octaves)),
                 (L_MIN, np.clip(-np.log2(min_w), 0.0, octaves))]
    return with_mistakes(exp, [mistake(exp, hint, np.where(np.isfinite(v), v, np.nan)) for hint, v in wrong])


M_REMAP = "marble is ½ + ½ sin(…): sin is in [−1, 1], the colour blend wants [0, 1]"
M_NO_TURB = "marble adds amplitude·turbulence(p, octaves, kept) inside the sine: the veins are straight without it"
M_AXIS = "marble's stripes run across x: sin(frequency·p.x + …), not another coordinate"
W_ORIGIN = "wood's rings are around the z axis: r = √(x² + y²), the distance to the axis, not to the origin |p|"
W_NO_FRACT = "wood takes frac(rings·r + amplitude·turbulence(…)): the ring value repeats in [0, 1)"
W_NO_TURB = "wood adds amplitude·turbulence(p, octaves, kept) to rings·r: the rings are perfect circles without it"


def _phase_expectation(f, x, t, octaves, period: tuple = ()) -> Expectation:
    """An output f(x, t) of a phase x (a·coordinate) and a turbulence t: its spread over x's float32 rounding
    (x · (1 ± 4 eps), which grows with x) and t's own float32 floor (t ± that floor), plus a floor."""
    s = _turbulence_floor(octaves)[:, 0]
    value = np.asarray(f(x, t), dtype=np.float64)
    low, high = value.copy(), value.copy()
    for dx in (-1.0, 0.0, 1.0):
        for dt in (-1.0, 0.0, 1.0):
            g = np.asarray(f(x * (1.0 + dx * 4 * EPS32), t + dt * s), dtype=np.float64)
            d = g - value
            if period:
                d = d - period[0] * np.round(d / period[0])
            low, high = np.minimum(low, value + d), np.maximum(high, value + d)
    floor = 2e-6
    return Expectation(value=value[:, None], low=(low - floor)[:, None], high=(high + floor)[:, None],
                       period=period, components=("value",))


def expect_marble(p, frequency, amplitude, octaves, kept) -> Expectation:
    p, frequency, amplitude, octaves, kept = _f32(p), *(_f32(v).reshape(-1) for v in (frequency, amplitude, octaves,
                                                                                     kept))
    turb = functools.partial(turbulence, noise_of=shared_noise())
    t = turb(p, octaves, kept)
    exp = _phase_expectation(lambda x, tt: 0.5 + 0.5 * np.sin(x + amplitude * tt), frequency * p[:, 0], t,
                             octaves)
    wrong = [(T_ABS, marble(p, frequency, amplitude, octaves, kept,
                            turb=lambda q, o, c: turb(q, o, c, absolute=False))),
             (T_LINEAR, marble(p, frequency, amplitude, octaves, kept,
                               turb=lambda q, o, c: turb(q, o, c, frequency=lambda k: max(2.0 * k, 1.0)))),
             (T_KEPT_IGNORED, marble(p, frequency, amplitude, octaves, octaves, turb=turb)),
             (M_REMAP, np.sin(frequency * p[:, 0] + amplitude * t)),
             (M_NO_TURB, 0.5 + 0.5 * np.sin(frequency * p[:, 0])),
             (M_AXIS, 0.5 + 0.5 * np.sin(frequency * p[:, 1] + amplitude * t)),
             (M_AXIS, 0.5 + 0.5 * np.sin(frequency * p[:, 2] + amplitude * t))]
    return with_mistakes(exp, [mistake(exp, hint, v) for hint, v in wrong])


def expect_wood(p, rings, amplitude, octaves, kept) -> Expectation:
    """Modulo 1 (a ring's edge: 0.999 and 0.001 are neighbours), and in [0, 1] (float32's fract(−tiny) is 1.0)."""
    p, rings, amplitude, octaves, kept = _f32(p), *(_f32(v).reshape(-1) for v in (rings, amplitude, octaves, kept))
    turb = functools.partial(turbulence, noise_of=shared_noise())
    t = turb(p, octaves, kept)
    r = np.hypot(p[:, 0], p[:, 1])
    exp = _phase_expectation(lambda x, tt: np.mod(x + amplitude * tt, 1.0), rings * r, t, octaves,
                             period=(1.0,))
    exp = dataclasses.replace(exp, bounds=(np.zeros_like(exp.value), np.ones_like(exp.value)))  # fract: [0, 1]
    wrong = [(W_ORIGIN, wood(p, rings, amplitude, octaves, kept, radius=lambda q: np.linalg.norm(q, axis=1))),
             (T_ABS, wood(p, rings, amplitude, octaves, kept, turb=lambda q, o, c: turb(q, o, c, absolute=False))),
             (T_LINEAR, wood(p, rings, amplitude, octaves, kept,
                             turb=lambda q, o, c: turb(q, o, c, frequency=lambda k: max(2.0 * k, 1.0)))),
             (T_KEPT_IGNORED, wood(p, rings, amplitude, octaves, octaves, turb=turb)),
             (W_NO_TURB, np.mod(rings * r, 1.0))]
    ms = [mistake(exp, hint, v) for hint, v in wrong]
    ms.append(mistake(exp, W_NO_FRACT, rings * r + amplitude * t, periodic=False))
    return with_mistakes(exp, ms)


O_WORLD = ("the texture is evaluated at the world-space point: take it back to object space, M⁻¹ (x, y, z, 1), "
           "so the pattern stays carved in the object as it moves")
O_MODEL = "object space is M⁻¹ (x, y, z, 1): the model matrix M takes object to world, its inverse world to object"
O_DIRECTION = "the point is a position: w = 1 in M⁻¹ (x, y, z, 1) (w = 0 drops the translation)"


def expect_object_point(world, model) -> Expectation:
    """Within the spread over float32 rounding of the point and the matrix's entries (an inverse amplifies it
    by the matrix's condition number), plus a floor."""
    world = _f32(world)
    model = np.broadcast_to(_f32(model), (len(world), 4, 4))
    value = object_point(world, model)
    scale = np.abs(value).max(axis=1, keepdims=True) + np.abs(world).max(axis=1, keepdims=True)
    cond = np.linalg.cond(model)[:, None]
    slack = 16 * EPS32 * cond * np.maximum(scale, 1.0) + 1e-6
    exp = Expectation(value=value, low=value - slack, high=value + slack, components=("x", "y", "z"))
    h0 = np.concatenate([world, np.zeros((len(world), 1))], axis=1)
    direction = np.linalg.solve(model, h0[:, :, None])[:, :3, 0]
    forward = np.einsum("nij,nj->ni", model, np.concatenate([world, np.ones((len(world), 1))], axis=1))[:, :3]
    return with_mistakes(exp, [mistake(exp, O_WORLD, world), mistake(exp, O_MODEL, forward),
                               mistake(exp, O_DIRECTION, direction)])


RGBA = ("r", "g", "b", "a")
V_SWAPPED = ("the volume's indices are swapped: texel (i, j, k) is texelFetch(tex, ivec3(i, j, k)) with i along x "
             "(W), j along y (H), k along z (D); a numpy volume [k][j][i] is uploaded so")
V_HALF = "texel centres are at half integers: i0 = ⌊u − ½⌋, α = frac(u − ½) along each of the three axes"
V_UNWRAPPED = "the 8 texel indices must be wrapped (texelFetch reads 0 outside the volume): repeat mod n, clamp"
V_WRAP_SWAPPED = "the wrap mode is the wrong one: 0 is WRAP_REPEAT, 1 is WRAP_CLAMP"
V_REVERSED = "the weights are reversed: texel i0 gets 1 − α, i0 + 1 gets α"
V_NEAREST_Z = ("trilinear blends along all three axes: along {axis} it takes the nearer texel only (two bilinear "
               "lookups, then a mix by the {axis} weight)")


def _volume_floor(volume) -> float:
    return 1e-5 * max(1.0, float(np.max(np.abs(volume))) if np.size(volume) else 1.0)


def expect_sample_volume(volume, p, wrap) -> Expectation:
    """The trilinear value at p, and its spread over the float32 rounding of u = p·n − ½ along each axis (a
    few candidate points per axis, the ends of the rounding interval), plus a floor for the float32 blend."""
    volume = _f32(volume)
    d, h, w = volume.shape[:3]
    p = _f32(p).reshape(len(p), -1)[:, :3]
    value = sample_volume(volume, p, wrap)
    low, high = value.copy(), value.copy()
    slack = 4 * EPS32 * np.maximum(np.abs(p * np.array([w, h, d])), 1.0) / np.array([w, h, d])
    for corner_bits in range(8):
        sign = np.array([1.0 if (corner_bits >> b) & 1 else -1.0 for b in range(3)])
        g = sample_volume(volume, p + sign * slack, wrap)
        low, high = np.minimum(low, g), np.maximum(high, g)
    floor = _volume_floor(volume)
    exp = Expectation(value=value, low=low - floor, high=high + floor, components=RGBA)
    clamp = _clamp_mode(wrap, len(p))
    other = np.where(clamp, WRAP_MODES["repeat"], WRAP_MODES["clamp"])
    wrong = [(V_SWAPPED, sample_volume(volume, p, wrap, swapped=True)),
             (V_HALF, sample_volume(volume, p, wrap, shift=0.0)),
             (V_UNWRAPPED, sample_volume(volume, p, wrap, wrapped=False)),
             (V_UNWRAPPED, sample_volume(volume, _wrapped_first(p, clamp), wrap, wrapped=False)),
             (V_WRAP_SWAPPED, sample_volume(volume, p, other)),
             (V_REVERSED, sample_volume(volume, p, wrap, reversed_weights=True))]
    for axis, name in enumerate("xyz"):
        nearest = tuple(a == axis for a in range(3))
        wrong.append((V_NEAREST_Z.format(axis=name), sample_volume(volume, p, wrap, nearest_axes=nearest)))
    return with_mistakes(exp, [mistake(exp, hint, v) for hint, v in wrong])


def _wrapped_first(p, clamp) -> np.ndarray:
    """p as a lookup that wraps p before scaling sees it (REPEAT mod 1, CLAMP in [−1, 2])."""
    return np.where(clamp[:, None], np.clip(p, -1.0, 2.0), np.mod(p, 1.0))
