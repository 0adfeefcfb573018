"""The directions and images 05_environment's probes use, built from seeds and constants only (pure numpy): a dense
sphere, the cube's edges and corners exactly and one float32 ulp either side, the axes with signed zeros, tiny and
huge lengths, grazing incidence, the sphere map's singular direction R = (0, 0, −1) and its neighbours, and a strip
of six random faces. The tests (autograder/assignments/environment/checks.py) and `texgl stress` share them."""

from __future__ import annotations

import numpy as np

F32 = np.float32


def sphere(n: int = 2000) -> np.ndarray:
    """(n, 3) unit directions spread evenly over the sphere (a Fibonacci lattice)."""
    k = np.arange(n) + 0.5
    z = 1.0 - 2.0 * k / n
    phi = np.pi * (1.0 + 5.0**0.5) * k
    rho = np.sqrt(1.0 - z * z)
    return np.column_stack([rho * np.cos(phi), rho * np.sin(phi), z]).astype(F32)


def _ulp_either_side(p: np.ndarray, axis: int) -> np.ndarray:
    """p with component `axis` moved one float32 ulp up and one down (so a tie is broken both ways)."""
    up, down = p.copy(), p.copy()
    tiny = np.finfo(F32).tiny  # from 0, the smallest normal: the device flushes denormal inputs to zero
    c = p[:, axis]
    up[:, axis] = np.where(c == 0, tiny, np.nextafter(c, F32(np.inf)))
    down[:, axis] = np.where(c == 0, -tiny, np.nextafter(c, F32(-np.inf)))
    return np.concatenate([up, down])


def edges_and_corners(steps: int = 9) -> np.ndarray:
    """The cube's 12 edges (two components tie in magnitude) at `steps` points each, its 8 corners, then each of
    them with one tied component one ulp either side."""
    t = np.linspace(-0.95, 0.95, steps)
    out = []
    for free in range(3):  # the edge runs along axis `free`
        a, b = [c for c in range(3) if c != free]
        for sa in (1.0, -1.0):
            for sb in (1.0, -1.0):
                p = np.zeros((steps, 3))
                p[:, a], p[:, b], p[:, free] = sa, sb, t
                out.append(p)
    corners = np.array([(x, y, z) for x in (1.0, -1.0) for y in (1.0, -1.0) for z in (1.0, -1.0)])
    exact = np.concatenate(out + [corners]).astype(F32) * F32(0.6)
    return np.concatenate([exact] + [_ulp_either_side(exact, c) for c in range(3)])


def axes() -> np.ndarray:
    """The six axes, with signed zeros in the other components, and just off them."""
    out = []
    for axis in range(3):
        for sign in (1.0, -1.0):
            for zeros in ((0.0, 0.0), (-0.0, 0.0), (0.0, -0.0), (-0.0, -0.0), (1e-3, -1e-3)):
                p = [0.0, 0.0, 0.0]
                others = [c for c in range(3) if c != axis]
                p[axis], p[others[0]], p[others[1]] = sign, *zeros
                out.append(p)
    return np.array(out, F32)


LENGTHS = (1e-30, 1e-20, 1e-3, 7.0, 1e20, 1e30)  # the README's 1e-30 … 1e30 (no component is then denormal)


def lengths(d: np.ndarray) -> np.ndarray:
    """d at lengths from 1e-30 to 1e30, the ends of the README's range for cube_face_uv."""
    return np.concatenate([d * F32(s) for s in LENGTHS]).astype(F32)


def face_directions() -> np.ndarray:
    """The cube test's directions: the sphere, its edges and corners, the axes, and other lengths."""
    base = np.concatenate([sphere(1500), edges_and_corners(), axes()])
    return np.concatenate([base, lengths(sphere(120))]).astype(F32)


def back_directions() -> np.ndarray:
    """Unit directions near R = (0, 0, −1), the sphere map's singularity: exactly it, one ulp off in each
    component, and at angles 1e-20 … 0.3 rad from it all around."""
    exact = np.array([[0.0, 0.0, -1.0], [-0.0, 0.0, -1.0], [0.0, -0.0, -1.0]], F32)
    ulp = np.concatenate([_ulp_either_side(exact[:1], c) for c in range(3)])
    angles = np.array([1e-20, 1e-10, 1e-5, 1e-3, 0.05, 0.3])
    phi = np.linspace(0.0, 2 * np.pi, 12, endpoint=False)
    aa, pp = (a.ravel() for a in np.meshgrid(angles, phi))
    ring = np.column_stack([np.sin(aa) * np.cos(pp), np.sin(aa) * np.sin(pp), -np.cos(aa)])
    ring = np.where(np.abs(ring) < 1e-30, 0.0, ring)  # no denormal inputs (the device flushes them)
    return np.concatenate([exact, ulp, ring.astype(F32)])


def reflect_inputs(seed: int = 5) -> tuple[np.ndarray, np.ndarray]:
    """(I, N): random unit normals with incident directions from head-on to grazing (N·I = −1 … −1e-6 and
    slightly past it), of lengths 1 and 1e-3 … 1e3, then 1e-30 and 1e30."""
    rng = np.random.default_rng(seed)
    n = sphere(600)
    t = rng.normal(size=(600, 3))
    t -= np.sum(t * n, axis=1, keepdims=True) * n
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    cos = -np.concatenate([rng.uniform(0.0, 1.0, 450), 10.0 ** -rng.uniform(1, 6, 100), [1.0] * 25,
                           -rng.uniform(0, 0.01, 25)])  # the last: I grazing from behind the surface
    i = cos[:, None] * n + np.sqrt(1 - cos[:, None] ** 2) * t
    scale = np.repeat([1.0, 1e-3, 1e3, 1.0], 150)[:, None]
    # then the ends of "I any length": the first 100 again at 1e-30 and 1e30 (I·N and 2(N·I)N stay finite)
    i = np.concatenate([i * scale, i[:50] * 1e-30, i[50:100] * 1e30])
    return i.astype(F32), np.concatenate([n, n[:100]]).astype(F32)


def strip(w: int = 8, seed: int = 9) -> np.ndarray:
    """(6w, w, 4) six random faces, each with its own brightness (a face read for another shows)."""
    rng = np.random.default_rng(seed)
    faces = rng.uniform(0.0, 1.0, (6, w, w, 4)) * 0.5 + np.arange(6)[:, None, None, None] / 12.0
    return faces.reshape(6 * w, w, 4).astype(F32)
