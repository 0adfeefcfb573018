"""Ground truths independent of GL, in float64 on the CPU, for the bench's plane scenes (the scene's own camera and
model matrices, framework/camera.py): the checker plane box-filtered over each pixel exactly (each square's
projection is a polygon: its area inside each pixel, framework/bench/coverage.py), and a textured plane's
float64 GL_LINEAR reconstruction (autograder/assignments/reconstruction/oracle.py) box-filtered by jittered supersampling, with
its error estimated from two interleaved halves of its samples."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from framework.bench.coverage import area_inside_pixels
from framework.camera import model_matrix, view_projection
from framework.scene.schema import Scene

BAND = 32  # pixel rows per batch: bounds the memory of the jittered samples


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


@dataclass(frozen=True)
class PlaneView:
    """The plane z = 0 of the scene's one object, seen through its camera: a projection maps the plane to the screen
    by a homography, (x, y, 1)_ndc ∝ A (X, Y, 1)_object with A the rows x, y, w and columns X, Y, 1 of the
    object → clip matrix; its inverse gives each NDC point's plane point, and the z row its depth."""

    to_plane: np.ndarray  # 3×3, NDC (x, y, 1) → object (X, Y, 1), up to scale
    depth: np.ndarray  # 3-vector: z_clip of the object point (X, Y, 1)
    w_row: np.ndarray  # 3-vector: w_clip of it
    side: float
    repeat: np.ndarray

    @classmethod
    def of(cls, scene: Scene, size: tuple[int, int]) -> PlaneView:
        obj = scene.objects[0]
        m = view_projection(scene.camera, size[0] / size[1]) @ model_matrix(obj.transform)
        a = m[np.ix_([0, 1, 3], [0, 1, 3])]
        return cls(np.linalg.inv(a), m[2, [0, 1, 3]], m[3, [0, 1, 3]], float(dict(obj.params).get("size", 2.0)),
                   np.asarray(obj.material.texture.repeat, np.float64))

    def hits(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Texture coordinates st (…, 2) where the rays through NDC (x, y) meet the plane inside it (between GL's
        near and far planes), and that mask."""
        p = np.stack([x, y, np.ones_like(x)], axis=-1) @ self.to_plane.T
        with np.errstate(invalid="ignore", divide="ignore"):
            xy = p[..., :2] / p[..., 2:]
        obj = np.concatenate([xy, np.ones_like(xy[..., :1])], axis=-1)
        w, z = obj @ self.w_row, obj @ self.depth
        uv = xy / self.side + 0.5
        inside = (w > 0) & (np.abs(z) <= w) & (uv >= 0).all(axis=-1) & (uv <= 1).all(axis=-1)
        return uv * self.repeat, inside


def _colours(params: dict) -> tuple[np.ndarray, np.ndarray]:
    return tuple(np.asarray(params.get(k, d), np.float64) for k, d in (("colour_a", (1.0, 1.0, 1.0)),
                                                                    ("colour_b", (0.0, 0.0, 0.0))))


def checker_plane(scene: Scene, size: tuple[int, int]) -> tuple[np.ndarray, float]:
    """(H, W, 3) float64 linear, row 0 at the top: each pixel's exact box filter of the checker plane, and its
    float64 rounding (the largest |Σ areas − 1| over the pixels the plane covers whole). A projection
    maps lines to lines, so each checker square of the plane is a convex polygon on the screen (clipped at GL's
    near plane, z_clip ≥ −w_clip, first); the pixel's value is Σ colour · area(square ∩ pixel) over the squares,
    and the background over the rest (framework/bench/coverage.py: exact up to float64 rounding)."""
    w, h = size
    obj = scene.objects[0]
    params = dict(obj.material.texture.params)
    squares = params.get("squares", 8)
    repeat = np.asarray(obj.material.texture.repeat, np.float64)
    side = dict(obj.params).get("size", 2.0)
    n_s, n_t = (int(round(squares * r)) for r in repeat)  # squares across the plane along s and t
    # square (i, j) spans st [i, i + 1]·half × [j, j + 1]·half; uv = st / repeat, object xy = (uv − ½)·side
    i, j = np.meshgrid(np.arange(n_s), np.arange(n_t), indexing="ij")
    i, j = i.ravel(), j.ravel()
    corner_i = np.stack([i, i + 1, i + 1, i], axis=1) / (squares * repeat[0])
    corner_j = np.stack([j, j, j + 1, j + 1], axis=1) / (squares * repeat[1])
    obj_xy = (np.stack([corner_i, corner_j], axis=-1) - 0.5) * side  # (n, 4, 2), counter-clockwise in uv
    to_clip = view_projection(scene.camera, w / h) @ model_matrix(obj.transform)
    homog = np.concatenate([obj_xy, np.zeros_like(obj_xy[..., :1]), np.ones_like(obj_xy[..., :1])], axis=-1)
    clip = homog @ to_clip.T
    polygon, kept = _clip_near(clip)
    window = np.stack([(polygon[..., 0] / polygon[..., 3] + 1) * 0.5 * w,
                       (polygon[..., 1] / polygon[..., 3] + 1) * 0.5 * h], axis=-1)
    is_b = ((i + j) % 2 == 0)[kept]  # square (0, 0) at st's origin is colour_b (the image's top-left square)
    lo, hi = window.min(axis=1), window.max(axis=1)
    seen = (hi[:, 0] > 0) & (lo[:, 0] < w) & (hi[:, 1] > 0) & (lo[:, 1] < h)  # the rest covers no pixel
    window, is_b = window[seen], is_b[seen]
    plane = area_inside_pixels(window, np.ones(len(window)), size)
    of_b = area_inside_pixels(window[is_b], np.ones(int(is_b.sum())), size)
    a, b = _colours(params)
    colour = np.asarray(obj.material.colour, np.float64)
    rgb = (colour * (of_b[..., None] * b + (plane - of_b)[..., None] * a)
           + (1.0 - plane)[..., None] * np.asarray(scene.background, np.float64))
    xs, ys = np.meshgrid(-1.0 + 2.0 * np.arange(w + 1) / w, -1.0 + 2.0 * np.arange(h + 1) / h)
    _, hit = PlaneView.of(scene, size).hits(xs, ys)  # pixel corners (window rows, y up)
    whole = hit[:-1, :-1] & hit[1:, :-1] & hit[:-1, 1:] & hit[1:, 1:]
    rounding = float(np.abs(plane[whole] - 1.0).max()) if whole.any() else 0.0
    return rgb[::-1], rounding  # window row 0 is the bottom


def _clip_near(clip: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Quads (n, 4, 4) in clip space cut by the near plane z + w ≥ 0 (Sutherland–Hodgman, one plane): (m, 8, 4)
    polygons, each padded by repeating its last vertex, and which of the n quads kept some part."""
    d = clip[..., 2] + clip[..., 3]
    nxt = np.roll(clip, -1, axis=1)
    dn = np.roll(d, -1, axis=1)
    cross = (d >= 0) != (dn >= 0)
    t = np.where(cross, d / np.where(cross, d - dn, 1.0), 0.0)
    inter = clip + t[..., None] * (nxt - clip)
    points = np.stack([clip, inter], axis=2).reshape(len(clip), 8, 4)  # each vertex, then its edge's crossing
    valid = np.stack([d >= 0, cross], axis=2).reshape(len(clip), 8)
    kept = valid.any(axis=1)
    points, valid = points[kept], valid[kept]
    order = np.argsort(~valid, axis=1, kind="stable")  # the valid points first, in order
    points = np.take_along_axis(points, order[..., None], axis=1)
    count = valid.sum(axis=1)
    pad = np.minimum(np.arange(8)[None, :], (count - 1)[:, None])  # repeat the last valid point
    return np.take_along_axis(points, pad[..., None], axis=1), kept


def is_textured_plane(scene: Scene) -> bool:
    """One unlit plane with a procedural texture through the mesh's uv: its image is the texture's float64 GL_LINEAR
    reconstruction (autograder/assignments/reconstruction/oracle.py), seen through the camera, with no GL in the way."""
    if len(scene.objects) != 1:
        return False
    o = scene.objects[0]
    t = o.material.texture
    return (o.shape == "plane" and o.material.shading == "unlit" and t is not None and t.procedural is not None
            and t.mapping == "uv")


def textured_plane(scene: Scene, size: tuple[int, int], n: int, seed: int = 0) -> tuple[np.ndarray, float]:
    """(H, W, 3) float64, row 0 at the top: the box filter of the plane's bilinearly reconstructed texture, from n²
    jittered samples a pixel (one in each stratum), in float64 on the CPU; and its estimated RMS error: half the RMS
    between the means of the strata of either parity (two interleaved halves, each an estimate from n²/2 samples)."""
    from framework.hookspec import WRAP_MODES
    from autograder.assignments.reconstruction.oracle import sample_bilinear
    from framework.textures import procedural

    w, h = size
    obj = scene.objects[0]
    tex = obj.material.texture
    image = procedural.generate(tex.procedural, **dict(tex.params))[::-1].astype(np.float64)  # GL's rows: t up
    colour = np.asarray(obj.material.colour, np.float64)
    background = np.asarray(scene.background, np.float64)
    view = PlaneView.of(scene, size)
    rng = np.random.default_rng(seed)
    sums = np.zeros((2, h, w, 3))
    ii, jj = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    parity = ((ii + jj) % 2).ravel()
    for r0 in range(0, h, BAND):
        r1 = min(h, r0 + BAND)
        rows = np.arange(r0, r1)
        for k, (i, j) in enumerate(zip(ii.ravel(), jj.ravel())):  # one stratum of every pixel at a time
            x = (np.arange(w)[None, :] + (i + rng.random((len(rows), w))) / n)
            y = (rows[:, None] + (j + rng.random((len(rows), w))) / n)  # y down from the top row
            st, inside = view.hits(2.0 * x / w - 1.0, 1.0 - 2.0 * y / h)
            flat, ok = st.reshape(-1, 2), inside.ravel()
            value = np.broadcast_to(background, (len(flat), 3)).copy()
            if ok.any():
                wrap = np.full(int(ok.sum()), WRAP_MODES[tex.wrap])
                value[ok] = colour * sample_bilinear(image, flat[ok], wrap)[:, :3]
            sums[parity[k], r0:r1] += value.reshape(len(rows), w, 3)
    counts = np.bincount(parity, minlength=2)[:, None, None, None]
    halves = sums / counts
    rgb = sums.sum(axis=0) / (n * n)
    return rgb, float(0.5 * np.sqrt(np.mean((halves[0] - halves[1]) ** 2)))
