"""04_bump's stress groups (`texgl stress`): bump_normal on every kind of frame the probes use, scaled from 1e-12 to
1e11, nearly degenerate (P_u × P_v down to sin 1e-7), sheared frames of both hands, N nearly in the tangent plane;
displace at scales 1e-15 to 1e15; height_gradients in stress_heights.py. References: the float64 oracle (oracle.py)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from autograder.assignments.bump import oracle as bump
from autograder.assignments.bump.stress_heights import height_gradient_cases
from framework.stress.inputs import F32, INF, full
from framework.stress.model import Group


def _bump_group(label: str, inputs: dict[str, np.ndarray], exact: bool = True) -> Group:
    args = [inputs[k].astype(F32) for k in ("N", "P_u", "P_v")] + [np.stack([inputs["d_u"], inputs["d_v"]], 1).astype(F32)]
    shown = np.hstack([a.astype(np.float64) for a in args])
    ref = bump.bump_normal(*args[:3], args[3][:, 0], args[3][:, 1])
    low, high = full(len(ref), 3, -1.0, 1.0)
    return Group("bump_normal", label, args, shown, ref, low, high, exact=exact)


def bump_dense_cases() -> list[Group]:
    """The probes' kinds of frame over 20 seeds, and the sheared frames 50 times denser (`texgl stress`)."""
    rows = [bump.bump_inputs(seed=s)[0] for s in range(100, 120)]
    inputs = {k: np.concatenate([r[k] for r in rows]) for k in rows[0]}
    return [_bump_group("every kind of frame, slopes to ±40, 20 seeds", inputs), _sheared_group(per=2400, seed=10)]


def bump_cases() -> list[Group]:
    """The probes' frames (every kind, slopes to ±40); the same scaled by 1e-12 … 1e11 (inside the contract's range,
    |P| from 1e-15 to 3e14: the result is scale-free); near-degenerate frames, P_v turned towards P_u until
    sin(angle) = 1e-7 (only a finite unit result is promised: the surface folds there); zero and huge slopes."""
    out = [_bump_group("every kind of frame, slopes to ±40, and the ends 1e-15 … 1e15", bump.bump_inputs(seed=7)[0])]
    inputs, _ = bump.bump_inputs(seed=7, ends=False)  # scaled below: the ends would leave the range
    scaled = {k: np.concatenate([v * s if k != "N" else v for s in (1e-12, 1e-6, 1e6, 1e11)]) for k, v in inputs.items()}
    out.append(_bump_group("frames and slopes scaled 1e-12 … 1e11 (|P| 1e-15 … 3e14)", scaled))
    n = len(inputs["N"])
    sines = np.repeat([1e-3, 1e-5, 1e-7], (n + 2) // 3)[:n]
    pu = inputs["P_u"].astype(np.float64)
    pv = inputs["P_v"].astype(np.float64)
    unit_u = pu / np.linalg.norm(pu, axis=1, keepdims=True)
    folded = unit_u * np.linalg.norm(pv, axis=1, keepdims=True) + sines[:, None] * pv
    out.append(_bump_group("P_u × P_v nearly 0 (sin 1e-3 … 1e-7)", {**inputs, "P_v": folded}, exact=False))
    out.append(_bump_group("N nearly in the tangent plane: a = N·(P_u × P_v) down to 1e-38", _in_plane_normals()))
    out.append(_sheared_group())
    slopes = np.repeat([0.0, 1e6, -1e10], (n + 2) // 3)[:n]
    out.append(_bump_group("slopes 0, 1e6, −1e10", {**inputs, "d_u": slopes, "d_v": -0.5 * slopes}, exact=False))
    return out


def _sheared_group(per: int = 48, seed: int = 9) -> Group:
    """Frames of both hands with sin θ (θ between P_u and P_v) from 1e-3 to 1 and N tilted from P_u × P_v by 0 to
    80°, |P| 0.1 … 10, slopes to ±40: the offset is divided by a = |P_u × P_v| cos φ, so float32's error grows as
    1/(sin θ cos φ); the error is measured in that unit (max error · sin θ cos φ)."""
    rng = np.random.default_rng(seed)
    sines = np.repeat(np.geomspace(1e-3, 1.0, 7), per)
    m = len(sines)
    q, _ = np.linalg.qr(rng.normal(size=(m, 3, 3)))
    t, b, normal = q[:, :, 0], q[:, :, 1], q[:, :, 2]
    theta = np.arcsin(sines) * rng.choice([1.0, -1.0], m)  # P_v on either side of P_u: both hands
    pu = t * 10.0 ** rng.uniform(-1, 1, (m, 1))
    pv = (np.cos(theta)[:, None] * t + np.sin(theta)[:, None] * b) * 10.0 ** rng.uniform(-1, 1, (m, 1))
    phi = np.radians(rng.uniform(0.0, 80.0, m))
    side = rng.normal(size=(m, 3))
    side -= np.sum(side * normal, axis=1, keepdims=True) * normal
    side /= np.linalg.norm(side, axis=1, keepdims=True)
    n = np.cos(phi)[:, None] * normal + np.sin(phi)[:, None] * side
    inputs = {"N": n, "P_u": pu, "P_v": pv, "d_u": rng.uniform(-40, 40, m), "d_v": rng.uniform(-40, 40, m)}
    g = _bump_group("sheared and left-handed frames, sin θ 1e-3 … 1, N tilted 0 … 80° (error · sin θ cos φ)", inputs)
    unit = 1.0 / (sines * np.cos(phi))[:, None]
    return Group(g.hook, g.label, g.args, g.shown, g.reference, g.low, g.high, unit=np.broadcast_to(unit, g.reference.shape))


def _in_plane_normals() -> dict[str, np.ndarray]:
    """Unit frames (orthonormal and sheared, both hands) with N turned into their tangent plane until
    a = N·(P_u × P_v) is 1e-10 … 1.4e-38, normal in float32 (|a| N flushed to the zero vector before the scaling:
    N = (√½, √½, 1.4e-38) on the unit frame gave NaN; where float32's a itself flushes to 0 the contract's a = 0 → N
    applies); slopes 0 and ±1."""
    rows = {k: [] for k in ("N", "P_u", "P_v", "d_u", "d_v")}
    frames = (((1, 0, 0), (0, 1, 0), 1.4e-38), ((1, 0, 0), (0.6, 0.8, 0), 2e-38), ((0, 1, 0), (1, 0, 0), 1.4e-38))
    for pu, pv, smallest in frames:
        for a in (1e-10, 1e-30, 1e-37, smallest, -smallest):
            for phi in (0.25 * np.pi, 1.0, 2.5):
                for du, dv in ((0.0, 0.0), (1.0, -1.0), (1e-3, 0.0)):
                    rows["N"].append((np.cos(phi), np.sin(phi), a))
                    rows["P_u"].append(pu)
                    rows["P_v"].append(pv)
                    rows["d_u"].append(du)
                    rows["d_v"].append(dv)
    return {k: np.array(v, np.float64) for k, v in rows.items()}


def displace_cases() -> list[Group]:
    """Heights of both signs, points on a sphere, a plane and far out, at scales 1e-15 … 1e15."""
    inputs, _ = bump.displace_inputs(seed=8)
    out = []
    for label, s in {"ordinary (1e-3 … 1e3)": (1e-3, 1.0, 1e3), "tiny and huge (1e-15, 1e15)": (1e-15, 1e15)}.items():
        p = np.concatenate([inputs["p"] * k for k in s]).astype(F32)
        n = np.tile(inputs["n"], (len(s), 1)).astype(F32)
        d = np.concatenate([inputs["d"] * k for k in s]).astype(F32)
        ref = bump.displace(p, n, d)
        low, high = full(len(p), 3, -INF, INF)
        unit = np.maximum(np.abs(p).max(axis=1), np.abs(d))[:, None].astype(np.float64)  # relative to the inputs
        out.append(Group("displace", label, [p, n, d], np.column_stack([p, n, d]).astype(np.float64), ref, low, high,
                         unit=unit))
    return out


STRESS = {"bump_normal": bump_cases, "displace": displace_cases, "height_gradients": height_gradient_cases}
LARGE = {"bump_normal": bump_dense_cases}  # the README's maximum: the tests' domain, 50 times the points
