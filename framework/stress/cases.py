"""The adversarial inputs of each hook, grouped by what makes them hard, each group inside the hook's contract
(solutions/*/README.md): tiny and huge coordinates (1e-30 to 1e30), seams, poles, the axis, signed zeros,
texel and tile boundaries one ulp either side, 1×1 and 1×N textures, HDR and negative images, zero, denormal,
huge, infinite and NaN derivatives. The references are the float64 oracles (framework/oracles/) on the float32
inputs; where a hook is periodic in st (REPEAT) or constant past the edge (CLAMP), the oracle gets st reduced
exactly first (np.mod is exact), since float64 cannot hold s·w − ½ for s = 1e30 either."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator

import numpy as np

from framework.features.antialiasing.stress import filter_cases, filter_inside_cases
from autograder.assignments.bump import oracle as bump
from autograder.assignments.mapping import oracle as mapping
from autograder.assignments.reconstruction import oracle as reconstruction
from framework.stress import environment, heights, patterns, prefiltering, resolve, solid
from framework.stress.inputs import F32, INF
from framework.stress.inputs import reduced as _reduced
from framework.stress.inputs import texture as _texture
from framework.stress.inputs import ulps as _ulps
from framework.stress.inputs import value_range as _value_range
from framework.stress.model import Group

SCALES = {"tiny (1e-30 … 1e-20)": [1e-30, 1e-25, 1e-20], "ordinary (1e-3 … 1e3)": [1e-3, 1.0, 1e3],
          "huge (1e20 … 1e30)": [1e20, 1e25, 1e30]}


def _normal(d: np.ndarray) -> np.ndarray:
    """d with the components cos(π/2) leaves at 6e-17 made signed zeros: scaled by 1e-30 they would be denormal."""
    return np.where(np.abs(d) < 1e-6, np.copysign(0.0, d), d)


def _full(n: int, k: int, lo: float, hi: float) -> tuple[np.ndarray, np.ndarray]:
    return np.full((n, k), lo), np.full((n, k), hi)


# --- 01_mapping --------------------------------------------------------------------------------------------

def _directions() -> np.ndarray:
    """Unit-ish directions: around the axis (the seam at y = ±0 included, and 1e-6 … 1e-2 rad either side of it and
    of the half turn, where acos is ill-conditioned), towards the poles, signed zeros."""
    near = np.concatenate([np.geomspace(1e-6, 1e-2, 25), [4.2e-4]])  # 4.2e-4: issue 22's 6.7e-5 turn
    a = np.concatenate([np.linspace(0.0, 2 * np.pi, 48, endpoint=False), near, 2 * np.pi - near, np.pi + near,
                        np.pi - near])
    theta = np.array([0.0, 1e-3, 0.3, np.pi / 2, 2.0, np.pi - 1e-3, np.pi])
    aa, tt = np.meshgrid(a, theta)
    d = np.stack([np.cos(aa) * np.sin(tt), np.sin(aa) * np.sin(tt), np.cos(tt)], axis=-1).reshape(-1, 3)
    zeros = [(1, 0, 0), (1, -0.0, 0), (-1, 0, 0), (-1, -0.0, 0), (0, 1, 0), (-0.0, 1, 0), (0, -1, 0),
             (-0.0, -1, 0), (1, 1, 0), (1, -1, 0.5), (-1, 1, -0.5), (-1, -1, 1)]
    return np.concatenate([_normal(d), np.array(zeros, float)])


def _mapping_groups(hook: str, oracle: Callable, v_range: tuple[float, float]) -> list[Group]:
    d = _directions()
    out = []
    for label, scales in SCALES.items():
        p = np.concatenate([d * s for s in scales]).astype(F32)
        p64 = p.astype(np.float64)
        axis = (p64[:, 0] == 0) & (p64[:, 1] == 0)  # u is free on the axis (and at the poles)
        low, high = _full(len(p), 2, 0.0, 1.0)
        low[:, 1], high[:, 1] = v_range
        free = np.stack([axis, np.zeros_like(axis)], axis=1)
        ref = oracle(p64)
        unit = np.maximum(1.0, np.abs(ref))  # the cylinder's v = (z + 1)/2 grows with z: relative past 1
        out.append(Group(hook, label, [p], p64, ref, low, high, period=(1.0, None), free=free, unit=unit))
    return out


def tile_cases() -> list[Group]:
    """u·s·n on texel and tile boundaries one ulp either side, below 2²⁴ (exact), then past it up to 1e30 (only
    in range is promised there)."""
    ns = np.array([[1, 1], [7, 3], [64, 64], [1662, 1], [1000, 1]], float)
    out = []
    classes = [("|u·s·n| < 2²⁴, boundaries ±1 ulp", np.array([0, 1, 2, 5, 63, 64, 1000, 2**20]), True),
               ("2²⁴ ≤ |u·s·n| ≤ 1e30 (in range only)", np.array([2**24, 2.7e8, 1e12, 1e20, 1e27]), False)]
    for label, k, exact in classes:
        uv, s, n = [], [], []
        for size in ns:
            for rep in (1.0, 3.0):
                for sign in (1, -1):
                    u = _ulps(sign * k / (rep * size[0]))
                    uv.append(np.stack([u, np.full(len(u), 0.5)], axis=1))
                    s.append(np.tile([rep, 1.0], (len(u), 1)))
                    n.append(np.tile(size, (len(u), 1)))
        if not exact:  # issue 12's input, and a product that overflows to ∞
            uv.append(np.array([[164153, 0.5], [1e30, -1e30]]))
            s.append(np.ones((2, 2)))
            n.append(np.array([[1662, 1], [7, 3]]))
        uv, s, n = (np.concatenate(a).astype(F32) for a in (uv, s, n))
        low = np.zeros((len(n), 2))
        t = np.floor((uv * s * n).astype(np.float64))  # the contract: ⌊·⌋ of the float32 product u·s·n
        ref = np.mod(t, n.astype(np.float64))  # exact (fmod) on integers
        out.append(Group("tile_index", label, [uv, s, n], np.hstack([uv, s, n]).astype(np.float64), ref, low,
                         n.astype(np.float64) - 1, exact=exact))
    return out


# --- 02_reconstruction -------------------------------------------------------------------------------------

def wrap_cases() -> list[Group]:
    """Float32-exact integers (the probe passes i as a float): around 0 and n, around 2²⁴, up to ±2³¹."""
    ns = [1, 2, 7, 64, 1000, 8192]
    groups = {"|i| ≤ 3n": lambda n: np.arange(-3 * n, 3 * n + 1, max(1, n // 16)),
              "|i| around 2²⁴": lambda n: 2**24 + np.arange(-4, 5) * 2,
              "|i| up to 2³¹ (123456792, …)": lambda n: np.array([123456792, 987654336, 2**31 - 128])}
    out = []
    for label, make in groups.items():
        rows = []
        for n in ns:
            for mode in (0, 1):
                for i in make(n):
                    rows += [(i, -i, n, n, mode), (-i, i, n, 7, mode)]
        r = np.array(rows, np.float64)
        i, n, mode = r[:, 0:2].astype(F32), r[:, 2:4].astype(F32), r[:, 4].astype(F32)
        ref = reconstruction.wrap_texel(i.astype(np.int64), n.astype(np.int64), mode.astype(np.int64))
        out.append(Group("wrap_texel", label, [i, n, mode], r, ref.astype(np.float64),
                         np.zeros((len(r), 2)), n.astype(np.float64) - 1))
    return out






def _st_groups(w: int, h: int, huge: bool) -> dict[str, np.ndarray]:
    ku, kv = np.arange(-3 * w, 3 * w + 1, max(1, w // 8)), np.arange(-3 * h, 3 * h + 1, max(1, h // 8))
    edges = []
    for f in (0.0, 0.5, 0.25):  # texel boundaries, centres, between
        uu, vv = np.meshgrid((ku + f) / w, (kv + f) / h)
        edges.append(np.stack([_ulps(uu.ravel()), _ulps(vv.ravel())], axis=1))
    rng = np.random.default_rng(w * 31 + h)
    far = rng.uniform(-1, 1, (400, 2)) * rng.choice([1e2, 1e4, 1e6], (400, 1))
    groups = {"st in [−3, 3], texel edges and centres ±1 ulp": np.concatenate(edges),
              "|st| to 1e6": far}
    if huge:
        groups["|st| 1e7 … 1e30"] = np.array([[s * a, s * b] for s in (1e7, 1e10, 1e20, 1e30)
                                              for a, b in ((1, 0.3), (-1, 0.7), (0.37, -2.5))])
    return groups


def _texel_centres(st: np.ndarray, w: int, h: int) -> np.ndarray:
    """The centre of the texel that float32's st·n falls in: GL_NEAREST's contract is ⌊s·w⌋ of the float32
    product, which rounds to the boundary one ulp below it."""
    n = np.array([w, h], F32)
    return (np.floor(st.astype(F32) * n).astype(np.float64) + 0.5) / n




def sampler_cases(hook: str, oracle: Callable, huge: bool = True, nearest: bool = False) -> list[Group]:
    out = []
    for w, h in ((1, 1), (7, 1), (1000, 1), (5, 4)):
        img = _texture(w, h, w + h)
        for label, st in _st_groups(w, h, huge).items():
            st = np.tile(st.astype(F32), (2, 1))
            wrap = np.repeat([0, 1], len(st) // 2).astype(F32)
            at = _texel_centres(st, w, h) if nearest else st
            ref = oracle(img.astype(np.float64), _reduced(at, wrap), wrap.astype(np.int64))
            low, high, unit = _value_range(img, len(st))
            shown = np.column_stack([st, wrap]).astype(np.float64)
            out.append(Group(hook, f"{w}×{h}: {label}", [st, wrap], shown, ref, low, high, unit=unit, texture=img))
    return out


# --- 04_bump ----------------------------------------------------------------------------------------------

def _bump_group(label: str, inputs: dict[str, np.ndarray], exact: bool = True) -> Group:
    args = [inputs[k].astype(F32) for k in ("N", "P_u", "P_v")] + [np.stack([inputs["d_u"], inputs["d_v"]], 1).astype(F32)]
    shown = np.hstack([a.astype(np.float64) for a in args])
    ref = bump.bump_normal(*args[:3], args[3][:, 0], args[3][:, 1])
    low, high = _full(len(ref), 3, -1.0, 1.0)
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
        low, high = _full(len(p), 3, -INF, INF)
        unit = np.maximum(np.abs(p).max(axis=1), np.abs(d))[:, None].astype(np.float64)  # relative to the inputs
        out.append(Group("displace", label, [p, n, d], np.column_stack([p, n, d]).astype(np.float64), ref, low, high,
                         unit=unit))
    return out


BUILDERS: dict[str, Callable[[], Iterable[Group]]] = {
    "cylinder_uv": lambda: _mapping_groups("cylinder_uv", mapping.cylinder_uv, (-INF, INF)),
    "cylinder_uv_atan": lambda: _mapping_groups("cylinder_uv_atan", mapping.cylinder_uv_atan, (-INF, INF)),
    "sphere_uv": lambda: _mapping_groups("sphere_uv", mapping.sphere_uv, (0.0, 1.0)),
    "tile_index": tile_cases,
    "wrap_texel": wrap_cases,
    "sample_nearest": lambda: sampler_cases("sample_nearest", reconstruction.sample_nearest, huge=False,
                                            nearest=True),
    "sample_bilinear": lambda: sampler_cases("sample_bilinear", reconstruction.sample_bilinear),
    "sample_hermite": lambda: sampler_cases("sample_hermite", reconstruction.sample_hermite),
    # 03_prefiltering (framework/stress/prefiltering.py)
    "mip_level": prefiltering.mip_level_cases,
    "sample_mip_nearest": lambda: prefiltering.mip_sampler_cases("sample_mip_nearest"),
    "sample_trilinear": lambda: prefiltering.mip_sampler_cases("sample_trilinear"),
    "sample_rip": prefiltering.rip_cases,
    "sat_box": prefiltering.sat_box_cases,
    "sample_sat": prefiltering.sample_sat_cases,
    "seamless_gradients": prefiltering.seamless_cases,
    "build_mip_pyramid": lambda: prefiltering.pyramid_cases("build_mip_pyramid"),
    "build_rip_map": lambda: prefiltering.pyramid_cases("build_rip_map"),
    "build_sat": prefiltering.build_sat_cases,
    # 04_bump
    "bump_normal": bump_cases,
    "displace": displace_cases,
    "height_gradients": heights.height_gradient_cases,  # framework/stress/heights.py
    **solid.BUILDERS,  # 07_solid (framework/stress/solid.py)
    # 05_environment
    "reflect_dir": environment.reflect_cases,
    "cube_face_uv": environment.cube_cases,
    "sphere_map_uv": environment.sphere_cases,
    "sample_cube": environment.lookup_cases,
    "sample_sphere_map": environment.sphere_lookup_cases,
    "filter_weight": filter_cases,  # 06_antialiasing
    "regular_pattern": lambda: patterns.pattern_cases("regular_pattern"),  # framework/stress/patterns.py
    "jittered_pattern": lambda: patterns.pattern_cases("jittered_pattern"),
    "random_pattern": lambda: patterns.pattern_cases("random_pattern"),
    "resolve_pixel": resolve.resolve_cases,  # framework/stress/resolve.py
    "adaptive_level": resolve.adaptive_cases,
}

# Groups too big for the tests (GiBs, minutes): `texgl stress` runs them after BUILDERS' groups of the same hook
# unless --quick. The summed-area table's precision claim is measured here, up to 8192².
LARGE: dict[str, Callable[[], Iterable[Group]]] = {
    "sat_box": lambda: prefiltering.sat_box_cases((4096, 8192)),
    "build_sat": lambda: prefiltering.build_sat_cases((4096, 8192)),
    # the READMEs' maxima: the tests' domains with 20 to 50 times the points
    "bump_normal": bump_dense_cases,
    "filter_weight": lambda: filter_inside_cases(200_000),
    "reflect_dir": environment.reflect_dense_cases,
    "sphere_map_uv": environment.sphere_dense_cases,
    "sample_sphere_map": environment.sphere_lookup_dense_cases,
    "resolve_pixel": resolve.resolve_dense_cases,
    **solid.LARGE,
}


def groups(names: list[str], large: bool = False) -> Iterator[Group]:
    """The groups of the named hooks (BUILDERS' keys), with LARGE's when `large`; built one hook at a time (the
    large ones hold GiBs)."""
    for name in names:
        yield from BUILDERS[name]()
        if large and name in LARGE:
            yield from LARGE[name]()
