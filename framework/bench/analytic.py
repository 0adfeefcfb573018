"""A ground truth independent of GL where the texture has a closed form: the checker on a plane, box-filtered over
each pixel exactly in float64 on the CPU (no GL, no texture, no sampler).

Each pixel is cut into `cells`² sub-cells; the rays through the sub-cells' corners meet the plane (the scene's own
camera and model matrices, framework/camera.py), which gives each sub-cell's texture coordinates; the checker's
average over the sub-cell's st box is exact: the checker is ½(1 ± f(s)·f(t)) with f the square wave ±1 of the
squares' parity, and ∫f is a triangle wave, so the box's average is (ΔF_s/Δs)·(ΔF_t/Δt). The pixel is the mean of
its sub-cells (a sub-cell's st footprint taken as its bounding box: at 8² sub-cells a pixel's quadrilateral is
close to a rectangle in st). Where the plane ends or the ray misses it, the background. The truth's own convergence
is its RMS against the same at (cells/2)², as for the supersampled one (truth.py)."""

from __future__ import annotations

import numpy as np

from framework.camera import model_matrix, view_projection
from framework.scene.schema import Scene

BAND = 32  # pixel rows per batch: bounds the memory of the sub-cell lattice


def is_checker_plane(scene: Scene) -> bool:
    """The scene this closed form holds for: unlit planes textured with a checker of an even number of squares
    dividing its size, through the mesh's uv."""
    def ok(o) -> bool:
        t = o.material.texture
        p = dict(t.params) if t is not None else {}
        squares = p.get("squares", 8)
        return (o.shape == "plane" and o.material.shading == "unlit" and t is not None and t.procedural == "checker"
                and t.mapping == "uv" and squares % 2 == 0 and p.get("size", 512) % squares == 0)
    return len(scene.objects) == 1 and ok(scene.objects[0])


def _triangle(x: np.ndarray, half: float) -> np.ndarray:
    """∫₀ˣ f, f = +1 on [2kh, (2k+1)h), −1 on the other half periods (h = `half`)."""
    m = np.mod(x / half, 2.0)
    return half * np.where(m < 1.0, m, 2.0 - m)


def _square_mean(x0: np.ndarray, x1: np.ndarray, half: float) -> np.ndarray:
    """The mean of f over [x0, x1] (f itself where the interval is a point)."""
    width = x1 - x0
    point = np.where(np.mod(0.5 * (x0 + x1) / half, 2.0) < 1.0, 1.0, -1.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = (_triangle(x1, half) - _triangle(x0, half)) / width
    return np.where(width > 1e-12 * half, mean, point)


def _hits(scene: Scene, size: tuple[int, int], x: np.ndarray, y: np.ndarray):
    """Texture coordinates st (…, 2) where the rays through NDC (x, y) meet the plane inside it, and that mask."""
    obj = scene.objects[0]
    inv_vp = np.linalg.inv(view_projection(scene.camera, size[0] / size[1]))
    to_object = np.linalg.inv(model_matrix(obj.transform)) @ inv_vp
    ndc = lambda z: np.stack([x, y, np.full_like(x, z), np.ones_like(x)], axis=-1)  # noqa: E731
    near, far = ndc(-1.0) @ to_object.T, ndc(1.0) @ to_object.T
    near, far = near[..., :3] / near[..., 3:], far[..., :3] / far[..., 3:]
    d = far - near
    with np.errstate(invalid="ignore", divide="ignore"):
        t = -near[..., 2] / d[..., 2]  # the plane z = 0; t in [0, 1] between the near and far planes
    hit = near + t[..., None] * d
    side = dict(obj.params).get("size", 2.0)
    uv = hit[..., :2] / side + 0.5
    inside = (t >= 0) & (t <= 1) & (uv >= 0).all(axis=-1) & (uv <= 1).all(axis=-1)
    return uv * np.asarray(obj.material.texture.repeat), inside


def checker_plane(scene: Scene, size: tuple[int, int], cells: int = 8) -> tuple[np.ndarray, np.ndarray]:
    """(H, W, 3) float64 linear, row 0 at the top as a render's pixels: at `cells`² and at (cells/2)² sub-cells."""
    w, h = size
    obj = scene.objects[0]
    tex = obj.material.texture
    params = dict(tex.params)
    half = 1.0 / params.get("squares", 8)  # one square, in st (the texture covers [0, 1))
    a, b = (np.asarray(params.get(k, d), np.float64) for k, d in (("colour_a", (1.0, 1.0, 1.0)),
                                                                 ("colour_b", (0.0, 0.0, 0.0))))
    colour = np.asarray(obj.material.colour, np.float64)
    background = np.asarray(scene.background, np.float64)
    out = [np.zeros((h, w, 3)), np.zeros((h, w, 3))]
    xs = -1.0 + 2.0 * np.arange(w * cells + 1) / (w * cells)
    for r0 in range(0, h, BAND):
        r1 = min(h, r0 + BAND)
        ys = 1.0 - 2.0 * np.arange(r0 * cells, r1 * cells + 1) / (h * cells)  # image row 0 is the top
        st, inside = _hits(scene, size, *np.meshgrid(xs, ys))
        for k, step in enumerate((1, 2)):  # every lattice line, then every other: (cells/2)² sub-cells
            s, ok = st[::step, ::step], inside[::step, ::step]
            corners = [s[:-1, :-1], s[1:, :-1], s[:-1, 1:], s[1:, 1:]]
            lo, hi = np.minimum.reduce(corners), np.maximum.reduce(corners)
            g = _square_mean(lo[..., 0], hi[..., 0], half) * _square_mean(lo[..., 1], hi[..., 1], half)
            # the texture's cell (0, 0) at st's origin is colour_b: the image's top-left square, flipped to t = 0
            texel = (0.5 * (1 + g))[..., None] * b + (0.5 * (1 - g))[..., None] * a
            cover = (ok[:-1, :-1] & ok[1:, :-1] & ok[:-1, 1:] & ok[1:, 1:])[..., None]
            value = np.where(cover, colour * texel, background)
            n = cells // step
            out[k][r0:r1] = value.reshape(r1 - r0, n, w, n, 3).mean(axis=(1, 3))
    return out[0], out[1]
