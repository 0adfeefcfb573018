"""Area sampling (the slides' "échantillonnage par zone": a pixel 40 % one colour, 27 % another, 33 % the
background): the exact coverage of each pixel's square by a flat-coloured 2D scene's polygons, in float64 on the
CPU, independently of the GL path. Each object (an unlit, untextured plane) projects to a convex quadrilateral;
Sutherland–Hodgman clips it to the pixel square, and occlusion is painter's, front to back: an object keeps the
part of its clipped polygon that no nearer object covers, measured by inclusion–exclusion over the nearer
polygons' intersections (convex ∩ convex is convex: Sutherland–Hodgman again), pruned at the first empty one.
The pixel is Σ coverage·colour, the background filling the rest: the box filter of radius ½ applied exactly."""

from __future__ import annotations

import numpy as np

from framework.camera import model_matrix, view_projection
from framework.scene.schema import Scene

EMPTY = 1e-15  # an intersection of this area (pixels²) or less is a shared edge or vertex: nothing under it


Polygon = list[tuple[float, float]]  # vertices (x, y) in pixels; plain floats: these are small, numpy's overhead is not


def area(poly: Polygon) -> float:
    """The signed area of a polygon (shoelace): positive counter-clockwise."""
    return 0.5 * sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(poly, poly[1:] + poly[:1]))


def clip(subject: Polygon, clipper: Polygon) -> Polygon:
    """Sutherland–Hodgman: the part of polygon `subject` inside the convex, counter-clockwise `clipper`."""
    out = subject
    for (ax, ay), (bx, by) in zip(clipper, clipper[1:] + clipper[:1]):
        if not out:
            break
        ex, ey = bx - ax, by - ay
        side = [ex * (y - ay) - ey * (x - ax) for x, y in out]  # ≥ 0: on the left of a → b, inside
        kept = []
        for k, (px, py) in enumerate(out):
            (qx, qy), sp, sq = out[k - 1], side[k], side[k - 1]
            if (sp >= 0) != (sq >= 0):  # the edge q → p crosses the clipper's line: keep the crossing
                t = sq / (sq - sp)
                kept.append((qx + (px - qx) * t, qy + (py - qy) * t))
            if sp >= 0:
                kept.append((px, py))
        out = kept
    return out


def counter_clockwise(poly: Polygon) -> Polygon:
    return poly if area(poly) >= 0 else poly[::-1]


def visible_area(poly: Polygon, nearer: list[Polygon]) -> float:
    """area(poly \\ ∪ nearer), every polygon convex and counter-clockwise: inclusion–exclusion,
    Σ over subsets T of the nearer ones of (−1)^|T| area(poly ∩ ⋂T); a subset whose intersection is empty has no
    non-empty superset, so the search stops there (few polygons meet in one pixel)."""
    total = area(poly)

    def down(current: Polygon, start: int, sign: float) -> None:
        nonlocal total
        for k in range(start, len(nearer)):
            inter = clip(current, nearer[k])
            a = area(inter)
            if a > EMPTY:
                total += sign * a
                down(inter, k + 1, -sign)

    down(poly, 0, -1.0)
    return max(total, 0.0)


def pixel_colour(square: Polygon, polygons: list[Polygon], colours: list[np.ndarray],
                 background: np.ndarray) -> np.ndarray:
    """The area-sampled colour of one pixel (its square counter-clockwise, area 1): polygons front first."""
    out = np.zeros(3)
    covered = 0.0
    clipped: list[Polygon] = []
    for poly, colour in zip(polygons, colours):
        inside = clip(poly, square)
        if area(inside) <= EMPTY:
            continue
        share = visible_area(inside, clipped)
        out += share * colour
        covered += share
        clipped.append(inside)
    return out + max(0.0, 1.0 - covered) * background


def applies(scene: Scene) -> bool:
    """Whether area sampling is this scene's exact box filter: unlit, untextured planes (flat colours)."""
    return all(o.shape == "plane" and o.material.shading == "unlit" and o.material.texture is None
               for o in scene.objects)


def projected(scene: Scene) -> tuple[list[Polygon], list[np.ndarray]]:
    """Each plane's window-space quadrilateral (pixels, y up, counter-clockwise) and colour, nearest first (by
    the depth of its centre: the shipped scenes' planes do not cross each other)."""
    w, h = scene.size
    vp = view_projection(scene.camera, w / h)
    found = []
    for obj in scene.objects:
        half = float(dict(obj.params).get("size", 2.0)) / 2
        corners = np.array([[-half, -half, 0, 1], [half, -half, 0, 1], [half, half, 0, 1], [-half, half, 0, 1],
                            [0, 0, 0, 1]], np.float64)
        clip_space = corners @ (vp @ model_matrix(obj.transform)).T
        if (clip_space[:, 3] <= 0).any():
            raise ValueError("area sampling: a plane reaches behind the camera")
        ndc = clip_space[:, :3] / clip_space[:, 3:]
        window = np.column_stack([(ndc[:4, 0] + 1) * w / 2, (ndc[:4, 1] + 1) * h / 2])
        quad = counter_clockwise([(float(x), float(y)) for x, y in window])
        found.append((ndc[4, 2], quad, np.asarray(obj.material.colour, np.float64)))
    found.sort(key=lambda f: f[0])
    return [f[1] for f in found], [f[2] for f in found]


def touches(poly: Polygon, w: int, h: int) -> np.ndarray:
    """(H, W) bool, rows bottom first: the pixels whose square may meet the convex, counter-clockwise `poly` (none
    of the polygon's edges has all four of the square's corners outside it; conservative, cheap)."""
    y, x = np.mgrid[0:h, 0:w].astype(np.float64)
    out = np.ones((h, w), bool)
    for (ax, ay), (bx, by) in zip(poly, poly[1:] + poly[:1]):
        ex, ey = bx - ax, by - ay
        best = ex * (y - ay) - ey * (x - ax) + max(ex, 0.0) - min(ey, 0.0)  # its corner furthest inside
        out &= best >= 0
    return out


def image(scene: Scene) -> np.ndarray:
    """(H, W, 3) float64, top row first (as `Image.pixels`): every pixel's exact box-filtered colour."""
    if not applies(scene):
        raise ValueError("area sampling: flat-coloured scenes only (unlit planes without a texture)")
    w, h = scene.size
    polygons, colours = projected(scene)
    background = np.asarray(scene.background, np.float64)
    out = np.broadcast_to(background, (h, w, 3)).copy()
    touched = [touches(p, w, h) for p in polygons]
    for y, x in zip(*np.nonzero(np.logical_or.reduce(touched))) if touched else ():
        near = [k for k, t in enumerate(touched) if t[y, x]]
        x0, y0 = float(x), float(y)
        square = [(x0, y0), (x0 + 1, y0), (x0 + 1, y0 + 1), (x0, y0 + 1)]
        out[y, x] = pixel_colour(square, [polygons[k] for k in near], [colours[k] for k in near], background)
    return out[::-1]
