"""07_solid's stress groups (`texgl stress`): each hook of solutions/07_solid on adversarial inputs inside its
contract against autograder/assignments/solid/oracle.py on the same float32 inputs: points from 1e-30 to 1e30 (past 2²³ every
float32 point is a lattice point: the noise is 0), octave counts 0 to 16 with any number kept, footprints from 0
to 1e30 and ±inf, model matrices far from the origin and badly scaled, and volumes of 1×1×1, 1×1×N and N×1×1
texels with p one ulp either side of texel edges and far outside [0, 1]³ (up to 1e30)."""

from __future__ import annotations

import numpy as np

from autograder.assignments.solid import oracle as solid
from framework.stress.model import Group

F32 = np.float32
MAGNITUDES = {"|p| ≤ 4": (0.0, 4.0), "|p| 1e2 … 1e6": (1e2, 1e6),
              "|p| 1e7 … 1e30 (lattice points: noise 0)": (1e7, 1e30), "|p| 1e30 … 3e38 (2^k p overflows: noise 0)": (1e30, 3e38)}


def _points(lo: float, hi: float, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    if lo == 0.0:
        return rng.uniform(-hi, hi, (n, 3)).astype(F32)
    mag = 10.0 ** rng.uniform(np.log10(lo), np.log10(hi), (n, 1))
    return (mag * rng.uniform(0.5, 1.0, (n, 3)) * rng.choice([-1.0, 1.0], (n, 3))).astype(F32)


def _octaves(n: int, seed: int) -> np.ndarray:
    """(octaves, kept): 0 to 16 octaves (the loop's bound), kept all, part or none."""
    rng = np.random.default_rng(seed)
    octaves = np.concatenate([rng.uniform(0.0, 16.0, n - 3), [0.0, 16.0, 16.0]])
    kept = octaves * np.where(np.arange(n) % 3 == 0, 1.0, rng.uniform(0.0, 1.0, n))
    return np.stack([octaves, kept], axis=1).astype(F32)


def turbulence_cases(n: int = 600, dense: str = "") -> list[Group]:
    out = []
    for label, (lo, hi) in MAGNITUDES.items():
        label += dense
        p, ok = _points(lo, hi, n, 1 + 100 * bool(dense)), _octaves(n, 2 + 100 * bool(dense))
        ref = solid.turbulence(p.astype(np.float64), ok[:, 0].astype(np.float64), ok[:, 1].astype(np.float64))
        top = 2.0 * 1.1  # Σ 1/2^k · max|noise| (< 1.1)
        out.append(Group("turbulence", label, [p, ok], np.hstack([p, ok]).astype(np.float64), ref[:, None],
                         np.zeros((len(p), 1)), np.full((len(p), 1), top)))
    return out


def _procedure_cases(hook: str, n: int = 600, dense: str = "") -> list[Group]:
    out = []
    for label, (lo, hi) in list(MAGNITUDES.items())[:2]:  # |phase| ≤ 1e6 · 8: sin's argument keeps its fraction
        p = _points(lo, min(hi, 1e3), n, 3 + 100 * bool(dense))
        rng = np.random.default_rng(4 + 100 * bool(dense))
        ok = _octaves(n, 5 + 100 * bool(dense))
        params = np.column_stack([rng.uniform(0.5, 8.0, n), rng.uniform(0.0, 4.0, n), ok]).astype(F32)
        ref = getattr(solid, hook)(p.astype(np.float64), *params.astype(np.float64).T)
        label = label.replace("1e6", "1e3") + dense
        out.append(Group(hook, label, [p, params], np.hstack([p, params]).astype(np.float64), ref[:, None],
                         np.zeros((len(p), 1)), np.ones((len(p), 1)), period=(1.0,) if hook == "wood" else ()))
    if dense:
        return out
    # the contract's edge, |p| to 1e13 (a scene's 1e6 coordinates times its 1e6 scale): the phase keeps no fraction
    # there, only a finite result in range is promised
    p = _points(1e3, 1e13, 600, 10)
    params = np.column_stack([np.random.default_rng(11).uniform(0.5, 8.0, 600), np.full(600, 2.0), _octaves(600, 12)])
    params = params.astype(F32)
    ref = getattr(solid, hook)(p.astype(np.float64), *params.astype(np.float64).T)
    out.append(Group(hook, "|p| 1e3 … 1e13 (range only)", [p, params], np.hstack([p, params]).astype(np.float64),
                     ref[:, None], np.zeros((len(p), 1)), np.ones((len(p), 1)), exact=False))
    return out


def octave_limit_cases(n: int = 400, dense: str = "") -> list[Group]:
    rng = np.random.default_rng(6 + 100 * bool(dense))
    dirs = rng.normal(size=(n, 3))
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    scale = 10.0 ** rng.uniform(-30.0, 30.0, (n, 1))
    dx, dy = (dirs * scale).astype(F32), (dirs[::-1] * scale[::-1] * 0.5).astype(F32)
    special = np.array([0.0, np.finfo(F32).tiny, 1e-30, 1.0, 1e30, np.inf])
    sx = np.array([[a, 0.0, 0.0] for a in special for _ in special], F32)
    sy = np.array([[0.0, b, 0.0] for _ in special for b in special], F32)
    out = []
    classes = {"footprints 1e-30 … 1e30" + dense: (dx, dy)}
    if not dense:
        classes["0, tiny, 1, huge, inf"] = (sx, sy)
    for label, (x, y) in classes.items():
        octaves = np.random.default_rng(7).uniform(0.0, 16.0, len(x)).astype(F32)
        ref = solid.octave_limit(x.astype(np.float64), y.astype(np.float64), octaves.astype(np.float64))
        out.append(Group("octave_limit", label, [x, y, octaves], np.hstack([x, y, octaves[:, None]]).astype(np.float64),
                         ref[:, None], np.zeros((len(x), 1)), octaves[:, None].astype(np.float64)))
    return out


def object_point_cases(n: int = 300, dense: str = "") -> list[Group]:
    """Rigid motions far from the origin and scales from 1e-3 to 1e3 (the error unit: the point's magnitude times
    the matrix's condition number, as an inverse amplifies float32 rounding by it)."""
    rng = np.random.default_rng(8 + 100 * bool(dense))
    out = []
    for label, (t, s) in {"translations to 1e4, scale 1" + dense: (1e4, (1.0, 1.0)),
                          "scales 1e-3 … 1e3" + dense: (10.0, (1e-3, 1e3))}.items():
        models, worlds = [], []
        for _ in range(n):
            m = np.eye(4)
            q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
            m[:3, :3] = q @ np.diag(10.0 ** rng.uniform(np.log10(s[0]), np.log10(s[1]), 3))
            m[:3, 3] = rng.uniform(-t, t, 3)
            models.append(m)
            worlds.append(m @ np.append(rng.uniform(-2, 2, 3), 1.0))
        models, world = np.asarray(models, F32), np.asarray(worlds)[:, :3].astype(F32)
        ref = solid.object_point(world.astype(np.float64), models.astype(np.float64))
        unit = (np.linalg.cond(models.astype(np.float64)) * np.maximum(np.abs(world).max(axis=1), 1.0))[:, None]
        rows = [models[:, r, :] for r in range(3)]
        out.append(Group("object_point", label, [world, *rows], world.astype(np.float64), ref,
                         np.full((len(world), 3), -np.inf), np.full((len(world), 3), np.inf), unit=unit))
    return out


def volume_cases() -> list[Group]:
    out = []
    for w, h, d in ((1, 1, 1), (1, 1, 9), (9, 1, 1), (7, 3, 5), (32, 32, 32), (2048, 1, 1)):  # 32³: agate.npy's size
        vol = np.random.default_rng(w + 10 * h + 100 * d).uniform(-4.0, 60.0, (d, h, w, 4)).astype(F32)
        edges = []
        for axis, n in enumerate((w, h, d)):
            k = np.arange(-2 * n, 2 * n + 1) / n
            e = np.concatenate([k, np.nextafter(k.astype(F32), F32(np.inf)), np.nextafter(k.astype(F32), F32(-np.inf))])
            pts = np.full((len(e), 3), 0.37)
            pts[:, axis] = e
            edges.append(pts)
        far = np.random.default_rng(9).uniform(0.5, 1.0, (60, 3)) * 10.0 ** np.repeat(np.arange(1, 31, 3), 6)[:, None]
        for label, p in {f"{w}×{h}×{d}: texel edges ±1 ulp in [−2, 2]": np.concatenate(edges),
                         f"{w}×{h}×{d}: |p| 10 … 1e30": far * np.where(np.arange(60) % 2, 1.0, -1.0)[:, None]}.items():
            p = np.tile(np.asarray(p, F32), (2, 1))
            wrap = np.repeat([0, 1], len(p) // 2).astype(F32)
            reduced = np.where(wrap[:, None] == 0, np.mod(p.astype(np.float64), 1.0), np.clip(p, -1.0, 2.0))
            ref = np.concatenate([solid.sample_volume(vol, reduced[wrap == m], m) for m in (0, 1)])
            slack = 8 * np.finfo(F32).eps * float(np.abs(vol).max())
            rows = len(p)
            out.append(Group("sample_volume", label, [p, wrap], np.column_stack([p, wrap]).astype(np.float64), ref,
                             np.full((rows, 4), float(vol.min()) - slack), np.full((rows, 4), float(vol.max()) + slack),
                             unit=float(vol.max() - vol.min()), texture=vol))
    return out


# `texgl stress` without --quick (LARGE): the same domains, 50 times the points, for the READMEs' maxima
DENSE = ", 50× the points"
LARGE = {"object_point": lambda: object_point_cases(15_000, DENSE), "turbulence": lambda: turbulence_cases(30_000, DENSE),
         "octave_limit": lambda: octave_limit_cases(20_000, DENSE),
         "marble": lambda: _procedure_cases("marble", 30_000, DENSE), "wood": lambda: _procedure_cases("wood", 30_000, DENSE)}

STRESS = {"object_point": object_point_cases, "turbulence": turbulence_cases, "octave_limit": octave_limit_cases,
            "marble": lambda: _procedure_cases("marble"), "wood": lambda: _procedure_cases("wood"),
            "sample_volume": volume_cases}
