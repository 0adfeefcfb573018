"""Oracles for 04_bump (slides "Bump map", "Displacement map"), in float64, with the intervals a float32
implementation may land in and the known wrong formulas' outputs on the same inputs.

The bump normal. The surface P(u, v) with tangents P_u = ∂P/∂u, P_v = ∂P/∂v and unit normal N is displaced along
N by the height d(u, v): P' = P + d N. To first order (dropping d ∂N/∂u, d ∂N/∂v: small where d is small against
the curvature radius) P'_u = P_u + d_u N and P'_v = P_v + d_v N, so

    P'_u × P'_v = P_u × P_v + d_u (N × P_v) + d_v (P_u × N)        (N × N = 0)

The slides' last line writes the v term with the other sign: P_u × N = −(N × P_u), not +(N × P_u). With
P_u × P_v = a N, where a = (P_u × P_v)·N is the frame's signed area (negative for a left-handed frame: mirrored
uvs, a bottom cap), the outward normal is sign(a) P'_u × P'_v, so

    N' = normalize(N + (d_u (N × P_v) + d_v (P_u × N)) / a) = normalize(|a| N + sign(a) (d_u (N × P_v) + d_v (P_u × N)))

and where a = 0 (a degenerate frame: the framework's fallback prevents it) N' = N.

height_gradients: the slides' "précalcul des deux dérivées partielles" of the height image h (H × W, row 0 = t = 0),
central differences over two texels, per unit of s and t: ∂h/∂s ≈ (h[i, j+1] − h[i, j−1]) / (2/W), times the
height's scale; the neighbours beyond the border follow the wrap mode (repeat: the other side; clamp: the edge
texel, a one-sided difference of half the slope there).
"""

from __future__ import annotations

import numpy as np

from framework.oracles.expect import EPS32, Expectation, mistake, tolerance_from_float32, with_mistakes

XYZ = ("x", "y", "z")
FLOOR_NORMAL = 2e-6  # a unit vector's components after a cross product, a sum and a normalize in float32
GRADIENT_REL = 8 * EPS32  # a difference of two texels times W/2 and the scale, in float32
WRAPS = ("repeat", "clamp")

SIGN_V = ("wrong sign of the v term: the slides' last line; P'_u × P'_v gives + d_v (P_u × N) = − d_v (N × P_u), "
          "not + d_v (N × P_u)")
NOT_NORMALISED = "N' not normalised: normalize() the perturbed normal (the shading expects a unit vector)"
WRONG_AXIS = ("tangents from the wrong UV axis: d_u goes with P_v (N × P_v) and d_v with P_u (P_u × N), from "
              "P'_u × P'_v; P_u and P_v are swapped")
SWAPPED_D = "d_u and d_v swapped: d_u (the height's slope along u) multiplies N × P_v, d_v multiplies P_u × N"
HANDEDNESS = ("the frame's handedness ignored: divide by the signed area a = dot(cross(P_u, P_v), N) (negative for a "
              "left-handed frame, mirrored uvs), not by |P_u × P_v|")
NO_AREA = ("the offset is not divided by the frame's area a = dot(cross(P_u, P_v), N): P_u × P_v = a·N, so "
           "N' ∝ N + (d_u (N × P_v) + d_v (P_u × N))/a")
BOTH_SIGNS = "both terms with the wrong sign: N' ∝ N + d_u (N × P_v) + d_v (P_u × N), from P'_u × P'_v"
FRAME_CROSS = ("N' taken as (P_u + d_u N) × (P_v + d_v N) itself: start from the given N (the interpolated normal, which "
               "P_u × P_v only approximates, and which points outwards on a left-handed frame too): "
               "N' ∝ N + (d_u (N × P_v) + d_v (P_u × N)) / a")


def _f32(a) -> np.ndarray:
    return np.asarray(a, dtype=np.float32).astype(np.float64)


def _unit(v: np.ndarray) -> np.ndarray:
    with np.errstate(invalid="ignore", divide="ignore"):
        return v / np.linalg.norm(v, axis=-1, keepdims=True)


# --- bump_normal --------------------------------------------------------------------------------------------

def _offset(n, pu, pv, du, dv, sign_v=1.0):
    """d_u (N × P_v) + sign_v · d_v (P_u × N), (M, 3)."""
    return du[:, None] * np.cross(n, pv) + sign_v * dv[:, None] * np.cross(pu, n)


def _area(n, pu, pv) -> np.ndarray:
    return np.sum(np.cross(pu, pv) * n, axis=-1)


def _perturbed(n, pu, pv, du, dv, area=None, sign_v=1.0) -> np.ndarray:
    """normalize(N + offset / a), N where a = 0: the formula, and its mistakes with another a or sign."""
    a = _area(n, pu, pv) if area is None else area
    g = _offset(n, pu, pv, du, dv, sign_v)
    with np.errstate(invalid="ignore", divide="ignore"):
        out = _unit(np.abs(a)[:, None] * n + np.sign(a)[:, None] * g)
    return np.where((a == 0)[:, None], n, out)


def bump_normal(n, pu, pv, du, dv) -> np.ndarray:
    """(M, 3): the perturbed unit normal N' (module docstring), at the float32 inputs."""
    return _perturbed(_f32(n), _f32(pu), _f32(pv), _f32(du), _f32(dv))


def _split(n, pu, pv, du, dv) -> list[np.ndarray]:
    n, pu, pv = _f32(n), _f32(pu), _f32(pv)
    return [n[:, 0], n[:, 1], n[:, 2], pu[:, 0], pu[:, 1], pu[:, 2], pv[:, 0], pv[:, 1], pv[:, 2], _f32(du), _f32(dv)]


def _joined(f):
    """f(n, pu, pv, du, dv) as a function of the 11 scalars tolerance_from_float32 perturbs one by one."""
    return lambda *c: f(np.stack(c[0:3], 1), np.stack(c[3:6], 1), np.stack(c[6:9], 1), c[9], c[10])


def expect_bump_normal(n, pu, pv, du, dv) -> Expectation:
    """The accepted interval per component, and the usual mistakes (most specific first)."""
    args = _split(n, pu, pv, du, dv)
    value, low, high = tolerance_from_float32(_joined(_perturbed), args, floor=FLOOR_NORMAL)
    exp = Expectation(value=value, low=low, high=high, components=XYZ)
    N, PU, PV, DU, DV = _f32(n), _f32(pu), _f32(pv), _f32(du), _f32(dv)
    a = _area(N, PU, PV)
    g = _offset(N, PU, PV, DU, DV)
    with np.errstate(invalid="ignore", divide="ignore"):
        raw = N + g / a[:, None]
    wrong = [
        (SIGN_V, _perturbed(N, PU, PV, DU, DV, sign_v=-1.0)),
        (WRONG_AXIS, _perturbed(N, PV, PU, DU, DV, area=a)),
        (SWAPPED_D, _perturbed(N, PU, PV, DV, DU)),
        (BOTH_SIGNS, _perturbed(N, PU, PV, -DU, -DV)),
        (NOT_NORMALISED, raw),
        (NOT_NORMALISED, np.abs(a)[:, None] * N + np.sign(a)[:, None] * g),
        (HANDEDNESS, _perturbed(N, PU, PV, DU, DV, area=np.linalg.norm(np.cross(PU, PV), axis=-1))),
        (FRAME_CROSS, _unit(np.cross(PU + DU[:, None] * N, PV + DV[:, None] * N))),
        (NO_AREA, _perturbed(N, PU, PV, DU, DV, area=np.sign(a))),
    ]
    return with_mistakes(exp, [mistake(exp, hint, v) for hint, v in wrong])


def bump_inputs(seed: int = 40, ends: bool = True) -> tuple[dict[str, np.ndarray], np.ndarray]:
    """Probe inputs for bump_normal, {"N", "P_u", "P_v", "d_u", "d_v"} (M rows) and a class name per row:
    zero gradients, orthonormal and scaled frames (a sphere's |P_u| = 2π r sin θ against |P_v| = π r), sheared,
    left-handed (mirrored uvs), N interpolated off P_u × P_v, steep slopes, tiny and huge frames; then the ends of
    the README's range: frames of 1e-15 and of 1e15, P_u and P_v 30 decades apart, slopes of 1e15 on a 1e-15 frame."""
    rng = np.random.default_rng(seed)
    rows: list[tuple[np.ndarray, ...]] = []
    names: list[str] = []

    def frames(m: int):
        """m random right-handed orthonormal frames (N, T, B) with T × B = N."""
        q, _ = np.linalg.qr(rng.normal(size=(m, 3, 3)))
        t, b = q[:, :, 0], q[:, :, 1]
        return np.cross(t, b), t, b

    def add(name, n, pu, pv, du, dv):
        rows.append((n, pu, pv, du, dv))
        names.extend([name] * len(n))

    m = 64
    n, t, b = frames(m)
    add("zero gradient", n, t, b, np.zeros(m), np.zeros(m))
    n, t, b = frames(m)
    add("orthonormal frame", n, t, b, rng.uniform(-2, 2, m), rng.uniform(-2, 2, m))
    n, t, b = frames(m)
    su, sv = rng.uniform(0.05, 7.0, m), rng.uniform(0.05, 4.0, m)
    add("scaled frame", n, t * su[:, None], b * sv[:, None], rng.uniform(-3, 3, m), rng.uniform(-3, 3, m))
    n, t, b = frames(m)
    shear = rng.uniform(-0.8, 0.8, m)[:, None]
    add("sheared frame", n, t * 1.5, (b + shear * t) * 0.7, rng.uniform(-2, 2, m), rng.uniform(-2, 2, m))
    n, t, b = frames(m)
    add("left-handed frame", n, t * rng.uniform(0.3, 3, m)[:, None], -b * rng.uniform(0.3, 3, m)[:, None],
        rng.uniform(-2, 2, m), rng.uniform(-2, 2, m))
    n, t, b = frames(m)
    tilt = _unit(n + 0.15 * rng.normal(size=(m, 3)))
    add("N off P_u × P_v", tilt, t * 2.0, b * 0.5, rng.uniform(-2, 2, m), rng.uniform(-2, 2, m))
    n, t, b = frames(m)
    add("steep slopes", n, t, b, rng.uniform(-40, 40, m), rng.uniform(-40, 40, m))
    n, t, b = frames(m)
    add("tiny frame", n, t * 1e-3, b * 2e-3, rng.uniform(-2e-3, 2e-3, m), rng.uniform(-2e-3, 2e-3, m))
    n, t, b = frames(m)
    add("huge frame", n, t * 1e3, b * 3e3, rng.uniform(-2e3, 2e3, m), rng.uniform(-2e3, 2e3, m))
    # the ends of the contract's range, 1e-15 … 1e15 (own stream: the rows above stay as they were); ends=False
    # leaves them out, for callers that scale the frames themselves (texgl stress)
    rng = np.random.default_rng(seed + 1000)
    k = 16 if ends else 0
    n, t, b = frames(k)
    add("1e-15 frame", n, t * 1e-15, b * 3e-15, rng.uniform(-2e-15, 2e-15, k), rng.uniform(-2e-15, 2e-15, k))
    n, t, b = frames(k)
    add("1e15 frame", n, t * 1e15, -b * 4e14, rng.uniform(-2e15, 2e15, k), rng.uniform(-2e15, 2e15, k))
    n, t, b = frames(k)
    add("P_u and P_v 30 decades apart", n, t * 1e-15, b * 1e15, rng.uniform(-1e-15, 1e-15, k),
        rng.uniform(-1e15, 1e15, k))
    n, t, b = frames(k)
    add("slopes 1e15 on a 1e-15 frame", n, t * 1e-15, b * 2e-15, rng.choice([-1e15, 1e15], k) * rng.uniform(0.5, 1, k),
        rng.uniform(-1e15, 1e15, k))
    cols = [np.concatenate(c) for c in zip(*rows)]
    inputs = {k: np.asarray(v, dtype=np.float32) for k, v in zip(("N", "P_u", "P_v", "d_u", "d_v"), cols)}
    return inputs, np.array(names)


# --- displace -------------------------------------------------------------------------------------------------

def displace(p, n, d) -> np.ndarray:
    """(M, 3): P' = p + d·n (n the unit object-space normal, d the height in object units)."""
    return _f32(p) + _f32(d)[:, None] * _f32(n)


def expect_displace(p, n, d) -> Expectation:
    P, N, D = _f32(p), _f32(n), _f32(d)
    args = [P[:, 0], P[:, 1], P[:, 2], N[:, 0], N[:, 1], N[:, 2], D]
    f = lambda *c: np.stack(c[0:3], 1) + c[6][:, None] * np.stack(c[3:6], 1)  # noqa: E731
    scale = np.maximum(np.abs(P).max(axis=1), np.abs(D))[:, None]
    value, low, high = tolerance_from_float32(f, args, floor=4 * EPS32 * scale)
    exp = Expectation(value=value, low=low, high=high, components=XYZ)
    wrong = [("displaced inwards: P' = p + d·n (a positive height moves the point out, along n)", P - D[:, None] * N),
             ("the height replaces the position: P' = p + d·n, an offset from p", D[:, None] * N)]
    return with_mistakes(exp, [mistake(exp, hint, v) for hint, v in wrong])


def displace_inputs(seed: int = 41) -> tuple[dict[str, np.ndarray], np.ndarray]:
    """{"p", "n", "d"} and classes: zero height, positive, negative, on a sphere and on a plane, large p."""
    rng = np.random.default_rng(seed)
    m = 96
    n = _unit(rng.normal(size=(m, 3)))
    p = np.concatenate([n[:32] * 1.0, rng.uniform(-1, 1, (32, 3)) * [1, 1, 0], rng.uniform(-500, 500, (32, 3))])
    nn = np.concatenate([n[:32], np.tile([0.0, 0.0, 1.0], (32, 1)), n[64:]])
    d = np.concatenate([np.zeros(8), rng.uniform(0, 0.3, 28), rng.uniform(-0.3, 0, 28), rng.uniform(-5, 5, 32)])
    classes = np.array(["sphere"] * 32 + ["plane"] * 32 + ["far from the origin"] * 32)
    classes[:8] = "zero height"
    return {"p": p.astype(np.float32), "n": nn.astype(np.float32), "d": d.astype(np.float32)}, classes


# --- height_gradients -----------------------------------------------------------------------------------------

def _wrap_name(wrap) -> str:
    """"repeat" or "clamp", from the name or height_gradients' integer (0 repeat, 1 clamp: hookspec.WRAP_MODES)."""
    return wrap if isinstance(wrap, str) else WRAPS[int(wrap)]


def _neighbours(h: np.ndarray, axis: int, wrap) -> tuple[np.ndarray, np.ndarray]:
    """h at index + 1 and index − 1 along `axis`, beyond the border by the wrap mode."""
    if _wrap_name(wrap) == "repeat":
        return np.roll(h, -1, axis=axis), np.roll(h, 1, axis=axis)
    n = h.shape[axis]
    idx = np.arange(n)
    return np.take(h, np.minimum(idx + 1, n - 1), axis=axis), np.take(h, np.maximum(idx - 1, 0), axis=axis)


def _gradients(h, scale, wrap, spacing=True, half=True, wraps=None) -> np.ndarray:
    h = np.asarray(h, dtype=np.float64)
    out = []
    for axis in (1, 0):  # s along the columns, t along the rows
        up, down = _neighbours(h, axis, wraps or wrap)
        size = h.shape[axis] if spacing else 1.0
        out.append((up - down) * (size / 2.0 if half else size) * scale)
    return np.stack(out, axis=-1)


def height_gradients(height, scale: float, wrap) -> np.ndarray:
    """(H, W, 2) float64: (∂d/∂s, ∂d/∂t) of d = scale·h, per texel (module docstring)."""
    return _gradients(_f32(height), float(np.float32(scale)), wrap)


def expect_height_gradients(height, scale: float, wrap) -> Expectation:
    """One row per texel, (∂d/∂s, ∂d/∂t), accepted to float32 rounding of the difference, the spacing and the
    scale; the mistakes: no texel spacing, one texel's spacing for a two-texel difference, the other wrap,
    s and t swapped, the scale left out."""
    h = _f32(height)
    s = float(np.float32(scale))
    wrap = _wrap_name(wrap)
    value = _gradients(h, s, wrap).reshape(-1, 2)
    size = np.array([h.shape[1], h.shape[0]], dtype=np.float64)
    magnitude = np.abs(s) * np.max(np.abs(h)) * size  # the largest term before the difference cancels
    err = GRADIENT_REL * magnitude + 1e-12
    exp = Expectation(value=value, low=value - err, high=value + err, components=("d/ds", "d/dt"))
    other = "clamp" if wrap == "repeat" else "repeat"
    wrong = [
        ("heights differentiated without the texel spacing: the neighbours are 1/W apart in s (1/H in t), so "
         "∂h/∂s ≈ (h[j+1] − h[j−1])·W/2", _gradients(h, s, wrap, spacing=False)),
        ("central difference over one texel's spacing: h[j+1] − h[j−1] spans two texels, 2/W in s: multiply by "
         "W/2, not W", _gradients(h, s, wrap, half=False)),
        (f"the border wrapped as {other!r}: the scene's wrap mode is {wrap!r} ({'the other side' if wrap == 'repeat' else 'the edge texel'} "
         "beyond the border)", _gradients(h, s, wrap, wraps=other)),
        ("s and t swapped: ∂/∂s runs along a row (axis 1, the width W), ∂/∂t along a column (axis 0, H)",
         _gradients(h, s, wrap)[..., ::-1]),
        ("the height's scale left out: the gradients are those of d = scale·h", _gradients(h, 1.0, wrap)),
    ]
    mistakes = [mistake(exp, hint, np.asarray(v).reshape(-1, 2)) for hint, v in wrong]
    return with_mistakes(exp, mistakes)


def height_images(seed: int = 42) -> list[tuple[str, np.ndarray]]:
    """Height images the tests run height_gradients on: smooth, noisy, ramps that wrap, odd, 1×N, N×1, 1×1."""
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0:12, 0:16]
    return [
        ("16x12 bumps", 0.5 + 0.5 * np.sin(2 * np.pi * x / 16) * np.cos(2 * np.pi * y / 12)),
        ("9x7 noise", rng.uniform(0, 1, (7, 9))),
        ("16x12 ramp", (x / 15.0 + 0.3 * y / 11.0)),
        ("1x8", rng.uniform(0, 1, (8, 1))),
        ("8x1", rng.uniform(0, 1, (1, 8))),
        ("2x2", rng.uniform(0, 1, (2, 2))),
        ("1x1", rng.uniform(0, 1, (1, 1))),
    ]


# --- the bump against the displaced surface (the "Must show" table) -------------------------------------------

def analytic_fields(amplitude: float, waves: int = 4):
    """Height fields with exact derivatives on the plane and the sphere (both parameterised by (u, v) in [0, 1]²):
    d = A sin(2π k u) sin(2π k v) (the plane), d = A sin(2π k u) sin²(π v)·sin(2π k v) (the sphere: zero at the
    poles, so the displaced sphere stays closed). Returns {shape: (surface, height)}: surface(u, v) → (P, P_u,
    P_v, N, N_u, N_v) and height(u, v) → (d, d_u, d_v)."""
    k = float(waves)

    def plane(u, v):
        P = np.stack([2 * u - 1, 2 * v - 1, 0 * u], -1)
        pu = np.broadcast_to([2.0, 0.0, 0.0], P.shape)
        pv = np.broadcast_to([0.0, 2.0, 0.0], P.shape)
        n = np.broadcast_to([0.0, 0.0, 1.0], P.shape)
        zero = np.zeros_like(P)
        return P, pu, pv, n, zero, zero

    def sphere(u, v):
        theta, phi = np.pi * (1 - v), 2 * np.pi * u
        n = np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], -1)
        pu = 2 * np.pi * np.stack([-np.sin(theta) * np.sin(phi), np.sin(theta) * np.cos(phi), 0 * u], -1)
        pv = -np.pi * np.stack([np.cos(theta) * np.cos(phi), np.cos(theta) * np.sin(phi), -np.sin(theta)], -1)
        return n, pu, pv, n, pu, pv  # the unit sphere: N = P, so N_u = P_u, N_v = P_v

    def plane_height(u, v):
        a, b = 2 * np.pi * k * u, 2 * np.pi * k * v
        return (amplitude * np.sin(a) * np.sin(b), amplitude * 2 * np.pi * k * np.cos(a) * np.sin(b),
                amplitude * 2 * np.pi * k * np.sin(a) * np.cos(b))

    def sphere_height(u, v):
        a, b, c = 2 * np.pi * k * u, 2 * np.pi * k * v, np.sin(np.pi * v) ** 2
        dc = 2 * np.pi * np.sin(np.pi * v) * np.cos(np.pi * v)
        d = amplitude * np.sin(a) * c * np.sin(b)
        du = amplitude * 2 * np.pi * k * np.cos(a) * c * np.sin(b)
        dv = amplitude * np.sin(a) * (dc * np.sin(b) + c * 2 * np.pi * k * np.cos(b))
        return d, du, dv

    return {"plane": (plane, plane_height), "sphere": (sphere, sphere_height)}


def displaced_normal(surface, height, u, v) -> np.ndarray:
    """The exact unit normal of P' = P + d N: P'_u = P_u + d_u N + d N_u (and v), no term dropped."""
    P, pu, pv, n, nu, nv = surface(u, v)
    d, du, dv = height(u, v)
    a = pu + du[..., None] * n + d[..., None] * nu
    b = pv + dv[..., None] * n + d[..., None] * nv
    return _unit(np.cross(a, b))


def bump_error_cases(amplitude: float, n: int = 48) -> dict[str, tuple[dict[str, np.ndarray], np.ndarray]]:
    """Per shape: bump_normal's inputs (N, P_u, P_v, d_u, d_v: exact, float64) on an n × n grid of (u, v) inside
    (0, 1)² (v kept off the sphere's poles), and the displaced surface's exact unit normals there."""
    u, v = np.meshgrid((np.arange(n) + 0.5) / n, 0.05 + 0.9 * (np.arange(n) + 0.5) / n)
    u, v = u.ravel(), v.ravel()
    cases = {}
    for shape, (surface, height) in analytic_fields(amplitude).items():
        _, pu, pv, nn, _, _ = surface(u, v)
        _, du, dv = height(u, v)
        inputs = {"N": np.array(nn, float), "P_u": np.array(pu, float), "P_v": np.array(pv, float), "d_u": du, "d_v": dv}
        cases[shape] = (inputs, displaced_normal(surface, height, u, v))
    return cases


def angle_degrees(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The angle between unit vectors, well conditioned at small angles."""
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.sum(a * b, axis=-1)))


def bump_error_table(bump=None, amplitudes=(0.001, 0.01, 0.03, 0.1)) -> list[tuple[str, float, float, float]]:
    """(shape, amplitude, max angle, mean angle) in degrees between a bump_normal (`bump(N, P_u, P_v, d_u, d_v)`;
    default the float64 formula) and the displaced surface's exact normal (bump_error_cases)."""
    bump = bump or _perturbed
    rows = []
    for amplitude in amplitudes:
        for shape, (inputs, exact) in bump_error_cases(amplitude).items():
            bumped = np.asarray(bump(*(inputs[k] for k in ("N", "P_u", "P_v", "d_u", "d_v"))), dtype=np.float64)
            angle = angle_degrees(bumped / np.linalg.norm(bumped, axis=-1, keepdims=True), exact)
            rows.append((shape, amplitude, float(angle.max()), float(angle.mean())))
    return rows
