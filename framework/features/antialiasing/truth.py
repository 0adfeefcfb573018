"""Ground truth for the antialiasing scenes, computed on the CPU in float64, independently of the GL path: the
scene's continuous image (unlit planes, optionally with a GL_NEAREST texture: exactly what a sample sees) is
evaluated on a dense regular grid of M×M points a pixel, then filtered with the scene's filter as resolve_pixel's
contract says (weights normalised per pixel). Under the box filter of radius ½ a flat-coloured scene (the star, the
slanted edge) has an exact truth instead, area sampling (coverage.py: each pixel's covered area by polygon clipping);
the slanted edge also has a closed form (`edge_coverage`), which the tests compare both with.
Results are cached by the digest of what made them (the scene as read, M, this file's, coverage.py's and the
procedural textures' code)."""

from __future__ import annotations

import hashlib
import inspect
from pathlib import Path

import numpy as np

from framework.camera import model_matrix, view_projection
from framework.features.antialiasing import coverage
from framework.oracles.antialiasing import weight
from framework.scene.schema import AA_FILTERS, Scene
from framework.textures import procedural

CACHE = Path.home() / ".cache" / "texgl" / "aa_truth"


def _texture(obj) -> np.ndarray | None:
    tex = obj.material.texture
    if tex is None:
        return None
    if tex.procedural is None or tex.filter != "gl_nearest":
        raise ValueError("ground truth: a procedural texture under gl_nearest only (what a sample sees exactly)")
    return procedural.generate(tex.procedural, **dict(tex.params))[::-1].astype(np.float64)  # GL's rows: t up


def radiance(scene: Scene, x: np.ndarray, y: np.ndarray, textures: list) -> np.ndarray:
    """(N, 3): the scene's colour at window points (x, y) (pixels, y up), float64: the nearest plane's unlit colour
    × its texture's texel (GL_NEAREST), or the background. `textures`: each object's texels (`_texture`), made once
    by the caller for all its rows (a 2048² zone plate takes a good part of a second to generate)."""
    for obj in scene.objects:
        if obj.shape != "plane" or obj.material.shading != "unlit":
            raise ValueError("ground truth: unlit planes only")
    w, h = scene.size
    inv = np.linalg.inv(view_projection(scene.camera, w / h))
    ndc = np.stack([2 * x / w - 1, 2 * y / h - 1], -1)
    near = np.concatenate([ndc, -np.ones((len(x), 1)), np.ones((len(x), 1))], 1) @ inv.T
    far = np.concatenate([ndc, np.ones((len(x), 1)), np.ones((len(x), 1))], 1) @ inv.T
    o, d = near[:, :3] / near[:, 3:], far[:, :3] / far[:, 3:]
    d = d - o
    out = np.broadcast_to(np.asarray(scene.background, np.float64), (len(x), 3)).copy()
    best = np.full(len(x), np.inf)
    for obj, texels in zip(scene.objects, textures):
        m_inv = np.linalg.inv(model_matrix(obj.transform))
        oo = o @ m_inv[:3, :3].T + m_inv[:3, 3]
        dd = d @ m_inv[:3, :3].T
        with np.errstate(divide="ignore", invalid="ignore"):
            t = -oo[:, 2] / dd[:, 2]
        p = oo + t[:, None] * dd
        size = float(dict(obj.params).get("size", 2.0))
        hit = (t >= 0) & (t <= 1) & (np.abs(p[:, 0]) <= size / 2) & (np.abs(p[:, 1]) <= size / 2) & (t < best)
        colour = np.broadcast_to(np.asarray(obj.material.colour, np.float64), (len(x), 3)).copy()
        if texels is not None:
            th, tw = texels.shape[:2]
            rep = obj.material.texture.repeat
            u = (p[:, 0] / size + 0.5) * rep[0]
            v = (p[:, 1] / size + 0.5) * rep[1]
            i = np.mod(np.floor(np.nan_to_num(u) * tw), tw).astype(int)
            j = np.mod(np.floor(np.nan_to_num(v) * th), th).astype(int)
            colour *= texels[j, i, :3]
        out[hit] = colour[hit]
        best = np.where(hit, t, best)
    return out


def dense(scene: Scene, m: int) -> np.ndarray:
    """(H, W, M, M, 3): the radiance at the M×M stratum centres of every pixel (rows bottom first, as GL)."""
    w, h = scene.size
    a = (np.arange(m) + 0.5) / m
    out = np.empty((h, w, m, m, 3))
    textures = [_texture(obj) for obj in scene.objects]
    for row in range(h):  # a row at a time: bounded memory
        px, sy, sx = np.meshgrid(np.arange(w), a, a, indexing="ij")
        x = (px + sx).ravel()
        y = (row + sy).ravel()
        out[row] = radiance(scene, x, y, textures).reshape(w, m, m, 3)
    return out


def filtered(samples: np.ndarray, filt: str, radius: float) -> np.ndarray:
    """(H, W, 3): the dense samples (H, W, M, M, 3) resolved as resolve_pixel does (Σ w·c / Σ w, clamped ≥ 0)."""
    h, w, m = samples.shape[:3]
    kind = AA_FILTERS.index(filt)
    reach = int(np.floor(radius + 0.5))
    a = (np.arange(m) + 0.5) / m - 0.5
    pad = np.pad(samples, ((reach, reach), (reach, reach), (0, 0), (0, 0), (0, 0)))
    present = np.pad(np.ones((h, w)), reach)
    total = np.zeros((h, w))
    acc = np.zeros((h, w, 3))
    for dy in range(-reach, reach + 1):
        for dx in range(-reach, reach + 1):
            sy, sx = np.meshgrid(dy + a, dx + a, indexing="ij")
            k = weight(sx, sy, radius, kind)  # (M, M): the weights of that neighbour's samples
            block = pad[reach + dy: reach + dy + h, reach + dx: reach + dx + w]
            acc += np.einsum("yxabc,ab->yxc", block, k)
            total += present[reach + dy: reach + dy + h, reach + dx: reach + dx + w] * k.sum()
    return np.maximum(acc / total[..., None], 0.0)


def _digest(scene: Scene, m: int, *extra) -> str:
    from dataclasses import replace

    code = inspect.getsource(inspect.getmodule(_digest)) + inspect.getsource(procedural) + inspect.getsource(coverage)
    key = repr((replace(scene, path=Path(scene.path).name, antialiasing=None), m, *extra))
    return hashlib.blake2b((code + key).encode(), digest_size=12).hexdigest()


_DENSE: dict[str, np.ndarray] = {}  # the last scene's dense samples: its filters' truths share them


def ground_truth(scene: Scene, filt: str = "box", radius: float = 0.5, m: int = 16) -> np.ndarray:
    """(H, W, 3) float64, top row first (as `Image.pixels`): the scene's converged image under this filter, from
    M×M samples a pixel, or exact (area sampling) for a flat-coloured scene under the box of radius ½; cached under
    ~/.cache/texgl/aa_truth by the digest of its sources."""
    path = CACHE / f"{_digest(scene, m, filt, radius)}.npy"
    if path.is_file():
        return np.load(path)
    if filt == "box" and radius == 0.5 and coverage.applies(scene):
        out = coverage.image(scene)
        path.parent.mkdir(parents=True, exist_ok=True)
        np.save(path, out)
        return out
    key = _digest(scene, m)
    if key not in _DENSE:
        _DENSE.clear()
        _DENSE[key] = dense(scene, m)
    out = filtered(_DENSE[key], filt, radius)[::-1]
    path.parent.mkdir(parents=True, exist_ok=True)
    np.save(path, out)
    return out


def edge_coverage(p0: np.ndarray, normal: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """(H, W), top row first: the area of each pixel on the side n·(x − p0) ≥ 0 of a straight edge (pixels, y up),
    in closed form: the integral over the pixel's x of the clipped height, piecewise linear (exact quadrature:
    the integrand is linear between its kinks, the points where the edge crosses the pixel's top or bottom)."""
    w, h = size
    nx, ny = float(normal[0]), float(normal[1])
    out = np.empty((h, w))
    ys, xs = np.mgrid[0:h, 0:w]
    c = nx * p0[0] + ny * p0[1]  # inside where nx·x + ny·y ≥ c

    def height(x, y0):  # the length of [y0, y0 + 1] inside at abscissa x (ny ≠ 0)
        y_edge = (c - nx * x) / ny
        lo, hi = (y_edge, np.inf) if ny > 0 else (-np.inf, y_edge)
        return np.clip(np.minimum(hi, y0 + 1) - np.maximum(lo, y0), 0.0, 1.0)

    x0, y0 = xs.astype(np.float64), ys.astype(np.float64)
    knots = [np.zeros_like(x0), np.ones_like(x0)]
    for yy in (y0, y0 + 1):  # where the edge crosses y = yy, within the pixel
        knots.append(np.clip((c - ny * yy) / nx - x0, 0.0, 1.0) if nx != 0 else np.zeros_like(x0))
    k = np.sort(np.stack(knots), axis=0)
    area = np.zeros_like(x0)
    for a, b in zip(k[:-1], k[1:]):  # trapezoids between knots: exact for a piecewise-linear integrand
        area += 0.5 * (b - a) * (height(x0 + a, y0) + height(x0 + b, y0))
    out[:] = area
    return out[::-1]
