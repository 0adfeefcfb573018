"""Ground truth for the antialiasing scenes, computed on the CPU in float64, independently of the GL path: the
scene's continuous image (unlit planes, optionally with a GL_NEAREST texture: exactly what a sample sees) is
evaluated at one jittered point in each of M×M strata of every pixel (M = 64 for the box, 32 for the wider filters:
a 16×16 regular grid was 0.007–0.014 RMS from 8,192 jittered samples, the 64-sample methods' own error), then filtered with the scene's filter as
resolve_pixel's contract says (weights normalised per pixel), its error estimated from two interleaved halves. Under the box filter of radius ½ a flat-coloured scene (the star, the
slanted edge) has an exact truth instead, area sampling (coverage.py: each pixel's covered area by polygon clipping);
the slanted edge also has a closed form (`edge_coverage`), which the tests compare both with.
Results are cached by the digest of what made them (the scene as read, its size included, M, the filters, and the
code of this file, coverage.py, the procedural textures, the camera and the oracle's filter weights)."""

from __future__ import annotations

import hashlib
import inspect
from pathlib import Path

import numpy as np

from framework import camera
from framework.camera import model_matrix, view_projection
from framework.features.antialiasing import coverage
from autograder.assignments.antialiasing.oracle import weight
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


def jittered(scene: Scene, filters: list[tuple[str, float]], m: int, seed: int = 0) -> list[tuple[np.ndarray, float]]:
    """Per (filter, radius): (H, W, 3) resolved as resolve_pixel does (Σ w·c / Σ w, clamped ≥ 0; rows bottom first,
    as GL) from one jittered sample in each of M×M strata of every pixel, and its estimated RMS error: half the RMS
    between the images of the strata of either parity (two interleaved halves of the samples, each an estimate of
    its own). A stratum's jitter is the same in every pixel, so its weights are one number per neighbour (as a
    regular grid's), and one stratum is evaluated at a time for every pixel: memory is a few images, whatever M."""
    w, h = scene.size
    rng = np.random.default_rng(seed)
    textures = [_texture(obj) for obj in scene.objects]
    kinds = [(AA_FILTERS.index(f), r, int(np.floor(r + 0.5))) for f, r in filters]
    reach = max(k[2] for k in kinds)
    acc = np.zeros((len(kinds), 2, h, w, 3))
    total = np.zeros((len(kinds), 2, h, w))
    present = np.pad(np.ones((h, w)), reach)
    py, px = np.mgrid[0:h, 0:w]
    for i in range(m):  # a column of strata at a time: one radiance call for m·H·W points
        sx = (i + rng.random(m)) / m
        sy = (np.arange(m) + rng.random(m)) / m  # stratum (i, j)'s sample in its pixel: (sx[j], sy[j])
        x = (px[None] + sx[:, None, None]).ravel()
        y = (py[None] + sy[:, None, None]).ravel()
        colours = radiance(scene, x, y, textures).reshape(m, h, w, 3)
        pad = np.pad(colours, ((0, 0), (reach, reach), (reach, reach), (0, 0)))
        halves = np.stack([(i + np.arange(m)) % 2 == 0, (i + np.arange(m)) % 2 == 1]).astype(np.float64)  # (2, m)
        for k, (kind, radius, r) in enumerate(kinds):
            for dy in range(-r, r + 1):
                for dx in range(-r, r + 1):
                    wgt = weight(dx + sx - 0.5, dy + sy - 0.5, radius, kind) * halves  # (2, m): each half's weights
                    if not wgt.any():
                        continue
                    rows, cols = slice(reach + dy, reach + dy + h), slice(reach + dx, reach + dx + w)
                    acc[k] += np.tensordot(wgt, pad[:, rows, cols], axes=(1, 0))
                    total[k] += wgt.sum(axis=1)[:, None, None] * present[rows, cols]
    out = []
    for k in range(len(kinds)):
        with np.errstate(invalid="ignore", divide="ignore"):
            whole = np.maximum(acc[k].sum(0) / total[k].sum(0)[..., None], 0.0)
            parts = np.maximum(acc[k] / total[k][..., None], 0.0)
        out.append((np.nan_to_num(whole), float(0.5 * np.sqrt(np.mean(np.nan_to_num(parts[0] - parts[1]) ** 2)))))
    return out


def _digest(scene: Scene, strata: object, *extra) -> str:
    from dataclasses import replace

    # every source the pixels come from: this file, the textures, the area sampler, the camera and the filters'
    # weights (the oracle's `weight`)
    code = "".join(inspect.getsource(m) for m in (inspect.getmodule(_digest), procedural, coverage, camera,
                                                    inspect.getmodule(weight)))
    key = repr((replace(scene, path=Path(scene.path).name, antialiasing=None), strata, *extra))
    return hashlib.blake2b((code + key).encode(), digest_size=12).hexdigest()


M = 64  # jittered strata per axis for the box of radius ½ (one neighbour: 4,096 samples a pixel cost little)
M_WIDE = 32  # for the wider filters, whose 9 to 25 neighbours each sample weighs in


def ground_truth(scene: Scene, filters: list[tuple[str, float]],
                 strata: tuple[int, int] = (M, M_WIDE)) -> list[tuple[np.ndarray, float]]:
    """Per (filter, radius): (H, W, 3) float64, top row first (as `Image.pixels`), the scene's converged image under
    that filter, and its estimated RMS error: exact (area sampling, error 0) for a flat-coloured scene under the box
    of radius ½, else `jittered` at strata[0]² (strata[1]² for the other filters); cached under ~/.cache/texgl/aa_truth
    by the digest of its sources."""
    path = CACHE / f"{_digest(scene, strata, tuple(filters))}.npz"
    if path.is_file():
        with np.load(path) as saved:
            return [(saved[f"rgb{k}"], float(saved[f"error{k}"])) for k in range(len(filters))]
    out: list[tuple[np.ndarray, float] | None] = [None] * len(filters)
    if coverage.applies(scene):
        for k, f in enumerate(filters):
            if f == ("box", 0.5):
                out[k] = (coverage.image(scene), 0.0)
    for m, wide in ((strata[0], False), (strata[1], True)):
        rest = [k for k, o in enumerate(out) if o is None and (filters[k] != ("box", 0.5)) == wide]
        if rest:
            for k, (rgb, error) in zip(rest, jittered(scene, [filters[k] for k in rest], m)):
                out[k] = (rgb[::-1], error)
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez(path, **{f"rgb{k}": o[0] for k, o in enumerate(out)}, **{f"error{k}": o[1] for k, o in enumerate(out)})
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
