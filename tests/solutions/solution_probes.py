"""The probe inputs the solution tests use: grids through the hard spots, and a helper that runs a hook
through the Prober and checks it against its oracle's Expectation, with a message naming the worst rows."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from framework.hookspec import HOOKS
from framework.oracles.expect import Expectation, accepts, describe

ROOT = Path(__file__).resolve().parents[2]
SOLUTIONS = ROOT / "solutions"
ASSIGNMENTS = ROOT / "assignments"
ALTERNATIVES = Path(__file__).resolve().parent / "alternatives"


def hook_file(name: str, base: Path = SOLUTIONS) -> Path:
    spec = HOOKS[name]
    return base / spec.assignment / spec.file


def points() -> np.ndarray:
    """(N, 3) float32-exact points through the mapping hooks' hard spots: the seam (y = ±0, x > 0, and
    y = ±tiny), the far side (x < 0, y = ±0), x = 0 and y = 0 on both sides, the axis and the poles, the
    origin, negative and large coordinates up to 1e4, and a random cloud."""
    rng = np.random.default_rng(3355)
    s = [1.0, 1e-3, 1e-6, 1e-20, 0.37, 2.5, 1e2, 1e4]
    tiny = [0.0, -0.0, 1e-7, -1e-7, 1e-3, -1e-3, 1e-20, -1e-20]
    zs = [-1.0, -0.3, 0.0, -0.0, 0.5, 1.0, 7.0, -1e4, 1e4]
    rows = []
    for r in s:
        for t in tiny:
            for z in zs:
                rows += [(r, t, z), (-r, t, z), (t, r, z), (t, -r, z)]  # seam, far side, x = ±0 (y ≷ 0)
    for z in zs + [1e-30, 3.0]:
        rows += [(0.0, 0.0, z), (-0.0, 0.0, z), (0.0, -0.0, z), (1e-5, 0.0, z), (0.0, 1e-5, -z)]  # axis, poles
    angles = np.linspace(0.0, 2 * np.pi, 73)
    for a in angles:
        for r in (1.0, 1e4):
            rows.append((r * np.cos(a), r * np.sin(a), 0.3 * r))
    cloud = rng.normal(size=(2000, 3)) * rng.choice([1e-3, 1.0, 30.0, 1e4], size=(2000, 1))
    pts = np.concatenate([np.array(rows), cloud, -cloud])
    return pts.astype(np.float32)


def tile_inputs() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(uv, s, n): u·s·n on and beside integers (texel boundaries), negative, and large."""
    rng = np.random.default_rng(7)
    sizes = np.array([[1, 1], [2, 3], [4, 4], [8, 5], [16, 16], [7, 64], [512, 512], [1024, 1024]], float)
    reps = np.array([[1, 1], [4, 4], [2.5, 3], [0.3, 7]], float)
    rows_uv, rows_s, rows_n = [], [], []
    for n in sizes:
        for s in reps:
            k = np.arange(-3 * n[0], 3 * n[0] + 1)[:: max(1, int(n[0]) // 8)]
            exact = k / (s[0] * n[0])  # u·s·n = k, up to float32 rounding of u
            for u in np.concatenate([exact, np.nextafter(exact.astype(np.float32), np.float32(np.inf)),
                                     np.nextafter(exact.astype(np.float32), np.float32(-np.inf)),
                                     exact + 0.5 / (s[0] * n[0])]):
                rows_uv.append((u, -u * 0.7)); rows_s.append(s); rows_n.append(n)
    m = 3000
    uv = rng.uniform(-1, 1, (m, 2)) * rng.choice([1.0, 10.0, 1e3, 1e4], (m, 1))
    uv = np.concatenate([np.array(rows_uv), uv, [[-0.0, 0.0], [0.0, -0.0], [-1e-30, 1e-30]]])
    s = np.concatenate([np.array(rows_s), np.tile(reps, (m // 4, 1)), np.ones((3, 2))])
    n = np.concatenate([np.array(rows_n), sizes[rng.integers(0, len(sizes), m)], [[4, 4]] * 3])
    return uv.astype(np.float32), s.astype(np.float32), n.astype(np.float32)


def texel_image(w: int = 5, h: int = 4, seed: int = 1) -> np.ndarray:
    """A small RGBA image, GL layout, every texel distinct in every channel (so a wrong texel shows)."""
    rng = np.random.default_rng(seed)
    return rng.uniform(0.0, 1.0, (h, w, 4)).astype(np.float32)


def st_inputs(w: int, h: int, boundaries: bool = True, seed: int = 2) -> np.ndarray:
    """(N, 2) st: texel centres, texel boundaries (if asked), in between, outside [0, 1] on both sides
    (wrap), negative, and large (to 1e4)."""
    rng = np.random.default_rng(seed)
    ku = np.arange(-2 * w, 3 * w + 1)
    kv = np.arange(-2 * h, 3 * h + 1)
    rows = []
    fracs = [0.5, 0.25, 0.75, 0.1, 0.9] + ([0.0] if boundaries else [])
    for fu in fracs:
        for fv in fracs:
            uu, vv = np.meshgrid((ku + fu) / w, (kv + fv) / h)
            rows.append(np.stack([uu.ravel(), vv.ravel()], axis=1))
    m = 3000
    cloud = rng.uniform(-1, 1, (m, 2)) * rng.choice([1.0, 3.0, 100.0, 1e4], (m, 1))
    st = np.concatenate(rows + [cloud])
    return st.astype(np.float32)


def run_hook(prober, name: str, args: list[np.ndarray], base: Path = SOLUTIONS, file: Path | None = None,
             texture: np.ndarray | None = None, **kw):
    spec = HOOKS[name]
    return prober.run(file or hook_file(name, base), spec.call, args, texture=texture, **kw)


def check(exp: Expectation, got: np.ndarray, inputs: np.ndarray, what: str, show: int = 5) -> None:
    """Assert every row accepted; else a message with the first failing rows (inputs, got, expected)."""
    ok = accepts(exp, got)
    if ok.all():
        return
    bad = np.flatnonzero(~ok)
    lines = [f"{what}: {len(bad)} of {len(ok)} inputs rejected"]
    for r in bad[:show]:
        lines.append(f"  at {tuple(np.asarray(inputs)[r].tolist())}: {describe(exp, got, r)}")
    raise AssertionError("\n".join(lines))


def excess(exp: Expectation, got: np.ndarray) -> float:
    """Largest |got − value| over non-free components, modulo periods: for reporting margins."""
    k = exp.width
    d = np.asarray(got, np.float64)[:, :k] - exp.value
    for c, p in enumerate(exp.period):
        if p is not None:
            p = np.broadcast_to(np.asarray(p, float), d[:, c].shape)
            d[:, c] -= p * np.round(d[:, c] / p)
    if exp.free is not None:
        d = np.where(exp.free, 0.0, d)
    return float(np.nanmax(np.abs(d)))
