"""`texgl bench`'s antialiasing section (06): each pattern, filter and sample count of the solution, adaptive
supersampling and GL's MSAA, on the four analytic scenes, against the CPU ground truth of the same filter
(framework/features/antialiasing/truth.py; the box truth of the flat-coloured star and slanted edge exact, by area
sampling): RMS, max, FLIP, samples
shaded a pixel, ms per frame (medians of interleaved frames); the convergence slopes (log RMS against log samples,
least squares over 4 samples a pixel and more); adaptive against the uniform 4×4 on the checker plane; a log-log
chart. Frames are timed in one process, all methods of a scene interleaved."""

from __future__ import annotations

import dataclasses
import statistics
from pathlib import Path

import numpy as np

from framework.bench import metrics, timing
from framework.bench.truth import RESOLUTION
from framework.scene import load_scene
from framework.scene.schema import Antialiasing

SCENES = Path(__file__).resolve().parents[3] / "scenes" / "06_antialiasing"
CASES = {"checker plane": "checker_plane.toml", "zone plate": "zone_plate.toml", "star of thin lines": "star.toml",
         "slanted edge": "slanted_edge.toml"}
QUICK_CASES = ("checker plane", "zone plate", "slanted edge")
FILTERS = {"box": 0.5, "tent": 1.0, "gaussian": 1.5, "lanczos": 2.0}  # the radius each is benched at
ADAPTIVE = Antialiasing("adaptive", filter="box", radius=0.5, threshold=0.05, levels=(1, 2))


def size(quick: bool) -> tuple[int, int]:
    """The section's render size: every sample is kept (the store), so smaller than the filtering bench's."""
    return (64, 64) if quick else (128, 128)


# The filters, tiles and deeper adaptive levels only where texture detail shows them; the edges' scenes keep the
# box patterns, adaptive (1, 2) and MSAA (the bench's 5-minute budget: their dense truths and 64-pass frames went);
# adaptive's variants (once a level, spread) on the checker plane only, where it is compared with the 4×4
DETAIL = ("checker plane", "zone plate")


def methods(quick: bool, case: str) -> list[tuple[str, Antialiasing | None]]:
    counts = (1, 4, 16) if quick else (1, 4, 16, 64)
    out: list[tuple[str, Antialiasing | None]] = [("1 sample (no antialiasing)", None)]
    for pattern in ("regular", "jittered", "random"):
        out += [(f"{pattern} {n}", Antialiasing(pattern, n, "box", 0.5, seed=7)) for n in counts if n > 1]
    if not quick and case in DETAIL:
        out += [(f"jittered 16, {f}", Antialiasing("jittered", 16, f, r, seed=7)) for f, r in FILTERS.items()
                if f != "box"]
        out.append(("jittered 16, tile 4", Antialiasing("jittered", 16, "box", 0.5, seed=7, tile=4)))
        out.append(("adaptive (1, 3)", dataclasses.replace(ADAPTIVE, levels=(1, 3))))
    out.append(("adaptive (1, 2)", ADAPTIVE))
    if case == "checker plane":  # the adaptive comparison's scene: its variants
        out.append(("adaptive (1, 2), once", dataclasses.replace(ADAPTIVE, recheck=False)))
        out.append(("adaptive (1, 2), spread 1", dataclasses.replace(ADAPTIVE, spread=1, recheck=False)))
    out += [(f"MSAA {n}×", Antialiasing("msaa", n)) for n in ((4,) if quick else (4, 8))]
    return out


def _filter(aa: Antialiasing | None) -> tuple[str, float]:
    """The filter a method is measured against: its own (MSAA and one sample: the box of the pixel)."""
    return (aa.filter, aa.radius) if aa is not None and aa.pattern != "msaa" else ("box", 0.5)


def slanted_edge(scene) -> tuple[np.ndarray, np.ndarray]:
    """The edge of slanted_edge.toml's plane in pixels: a point on it and the normal toward the plane."""
    from framework.camera import model_matrix, view_projection

    obj = scene.objects[0]
    half = float(dict(obj.params)["size"]) / 2
    m = model_matrix(obj.transform)
    w, h = scene.size
    vp = view_projection(scene.camera, w / h)

    def pixel(p):
        c = vp @ (m @ np.array([*p, 0.0, 1.0]))
        return np.array([(c[0] / c[3] + 1) * w / 2, (c[1] / c[3] + 1) * h / 2])

    a, b, inner = pixel((-half, -half)), pixel((-half, half)), pixel((0.0, 0.0))
    t = (b - a) / np.linalg.norm(b - a)
    n = np.array([t[1], -t[0]])
    return a, (n if np.dot(inner - a, n) > 0 else -n)


def beyond_nyquist(size: tuple[int, int], cycles: float) -> np.ndarray:
    """(H, W) bool: the zone plate's pixels whose local frequency exceeds `cycles` a pixel. zone_plate.toml: 2048
    texels on the image's width, k = π/4096, so at ρ pixels from the centre k·r/π = ρ·(2048/w)²/4096 cycles."""
    w, h = size
    y, x = np.mgrid[0:h, 0:w]
    rho = np.hypot(x + 0.5 - w / 2, y + 0.5 - h / 2)
    return rho * (2048 / w) ** 2 / 4096 > cycles


def slope(counts: list[int], rms: list[float]) -> float:
    """d log RMS / d log N, least squares."""
    return float(np.polyfit(np.log(counts), np.log(rms), 1)[0])


def measure(context, quick: bool, size: tuple[int, int], runs: int) -> dict:
    from framework.features.antialiasing import truth as truths
    from framework.hooks import resolver
    from framework.renderer import Renderer

    renderer = Renderer(context, resolver(solution=True))
    strata = (32, 16) if quick else (truths.M, truths.M_WIDE)  # --quick: a quarter of the samples
    cases, adaptive = [], []
    for name in (QUICK_CASES if quick else CASES):
        base = dataclasses.replace(load_scene(SCENES / CASES[name]), size=size)
        wanted = sorted({_filter(aa) for _, aa in methods(quick, name)})
        truth_of = dict(zip(wanted, truths.ground_truth(base, wanted, strata)))  # (rgb, its estimated error)
        rows, frames, images = [], {}, {}
        for label, aa in methods(quick, name):
            if aa is not None and aa.pattern == "msaa" and context.gl.info.get("GL_MAX_SAMPLES", 0) < aa.samples:
                continue
            scene = dataclasses.replace(base, antialiasing=aa)
            image = renderer.render(scene)
            truth, truth_error = truth_of[_filter(aa)]
            err = metrics.error(image.pixels[..., :3], truth)
            shaded = image.metadata.get("counters", {}).get("samples shaded", size[0] * size[1])
            rows.append({"method": label, "pattern": aa.pattern if aa else "none",
                         "filter": aa.filter if aa and aa.pattern != "msaa" else "box",
                         "rms": err.rms, "max": err.max, "flip": err.flip, "truth_error": truth_error,
                         "spp": shaded / (size[0] * size[1]), "tile": aa.tile if aa else 1})
            if name == "zone plate":  # where even the 8×8 grid undersamples: 4 cycles a pixel and more
                high = beyond_nyquist(size, 4.0)
                rows[-1]["rms_beyond_nyquist"] = float(np.sqrt(np.mean((image.pixels[..., :3] - truth)[high] ** 2)))
            frames[label] = (lambda s=scene: renderer.render(s))
            if name == "checker plane" and label in COMPARED:
                images[label] = image.pixels[..., :3]
        times = timing.interleaved(frames, context.gl.finish, runs)
        for row in rows:
            row["ms"] = 1000 * statistics.median(times[row["method"]])
        box_error = truth_of[("box", 0.5)][1]
        box_rms = [r["rms"] for r in rows if r["filter"] == "box"]
        cases.append({"name": name, "scene": f"scenes/06_antialiasing/{CASES[name]}", "rows": rows,
                      "slopes": _slopes(rows), "truth_error": max(e for _, e in truth_of.values()),
                      "resolved": RESOLUTION * box_error <= min(box_rms)})
        if name == "zone plate":
            cases[-1]["slopes_beyond_nyquist"] = _slopes(rows, "rms_beyond_nyquist")
        if name == "checker plane":
            spp = {r["method"]: r["spp"] for r in rows}
            adaptive = [against_uniform({k: (v, spp[k]) for k, v in images.items()}, *truth_of[("box", 0.5)], size)]
    if not quick:  # the adaptive comparison at twice the size too: there the horizon's squares alias most
        adaptive.append(_adaptive_at(renderer, ADAPTIVE_SIZE, strata[0]))
    return {"size": list(size), "runs": runs, "cases": cases, "adaptive": adaptive, "strata": list(strata)}


def _slopes(rows: list[dict], key: str = "rms") -> dict[str, float]:
    out = {}
    for pattern in ("regular", "jittered", "random"):
        pts = [(r["spp"], r[key]) for r in rows
               if r["pattern"] == pattern and r["filter"] == "box" and r["tile"] == 1 and r["spp"] >= 4]
        if len(pts) >= 2 and all(e > 0 for _, e in pts):
            out[pattern] = slope([p for p, _ in pts], [e for _, e in pts])
    return out


# adaptive (1, 2) rechecked, decided once a level, spread without recheck, and levels (1, 3), against the 4×4
COMPARED = ("regular 16", "adaptive (1, 2)", "adaptive (1, 2), once", "adaptive (1, 2), spread 1", "adaptive (1, 3)")
ADAPTIVE_SIZE = (256, 256)
PRINTED = 5e-5  # half the last digit of a ratio as the table prints it (4 decimals)


def against_uniform(images: dict[str, tuple[np.ndarray, float]], truth: np.ndarray, truth_error: float,
                    size: tuple[int, int]) -> dict:
    """Adaptive against the uniform 4×4 (regular 16) on the checker plane, from (rgb, samples a pixel) per method:
    error and samples ratios, the pixels unlike the 4×4, and how far the truth's error can move each error ratio.
    Truth off by e (RMS ε): a method's measured mean squared error is its true one − 2·mean(d·e) + mean(e²), so
    two methods' difference moves by 2·mean((a − u)·e), at most 2·RMS(a − u)·ε (Cauchy–Schwarz): a ratio
    r = RMS_a / RMS_u by at most RMS(a − u)·ε / (r·RMS_u²) (to first order: RMS_u itself moves by at most ε). A ratio's distance from 1 is resolved where it is at
    least RESOLUTION times that, or that is under the ratio's last printed digit (PRINTED); the table, where ε is
    at most a tenth of its least RMS (as the other tables)."""
    uniform, uniform_spp = images["regular 16"]
    rms_u = float(np.sqrt(np.mean((uniform - truth) ** 2)))
    rows = []
    for method in COMPARED[1:]:
        if method not in images:
            continue
        rgb, spp = images[method]
        rms = float(np.sqrt(np.mean((rgb - truth) ** 2)))
        r = rms / rms_u
        moved = float(np.sqrt(np.mean((rgb - uniform) ** 2))) * truth_error / (r * rms_u ** 2)
        rows.append({"method": method, "rms": rms, "rms_ratio": r, "ratio_bound": moved,
                     "ratio_resolved": moved <= max(abs(r - 1) / RESOLUTION, PRINTED), "samples_ratio": spp / uniform_spp,
                     "adaptive_spp": spp, "threshold": ADAPTIVE.threshold,
                     "unlike": int((~np.isclose(rgb, uniform, atol=1e-6).all(axis=-1)).sum())})
    least = min([rms_u, *(r["rms"] for r in rows)])
    return {"size": list(size), "uniform_rms": rms_u, "truth_error": truth_error,
            "resolved": RESOLUTION * truth_error <= least, "rows": rows}


def _adaptive_at(renderer, size: tuple[int, int], m: int) -> dict:
    """The comparison at `size` (the checker plane's box truth at m² strata: cached, minutes the first time)."""
    from framework.features.antialiasing import truth as truths

    base = dataclasses.replace(load_scene(SCENES / CASES["checker plane"]), size=size)
    (truth, error), = truths.ground_truth(base, [("box", 0.5)], (m, truths.M_WIDE))
    by_label = dict(methods(False, "checker plane"))
    images = {}
    for label in COMPARED:
        image = renderer.render(dataclasses.replace(base, antialiasing=by_label[label]))
        shaded = image.metadata.get("counters", {}).get("samples shaded", size[0] * size[1])
        images[label] = (image.pixels[..., :3], shaded / (size[0] * size[1]))
    return against_uniform(images, truth, error, size)


def _g(x) -> str:
    return "—" if x is None else f"{x:.3g}"


def markdown(section: dict) -> str:
    w, h = section["size"]
    out = [f"### Antialiasing (06)\n\n{w}×{h}, median of {section['runs']} interleaved frames; ground truth: the "
           f"scene evaluated on the CPU in float64 at one jittered sample in each of {section['strata'][0]}² strata a "
           f"pixel ({section['strata'][1]}² for the filters wider than the box) and filtered "
           "like resolve_pixel, its error estimated from two interleaved halves of the samples (the box truth of the "
           "flat-coloured star and slanted edge: each pixel's exact covered area, by polygon clipping). Each method "
           "against the truth of its own filter; spp: samples shaded a pixel (MSAA: coverage samples, shaded once a "
           "pixel). The ranking and slopes are resolved where the box truth's error is at most a tenth of the least "
           "box RMS."]
    for case in section["cases"]:
        resolved = "resolved" if case.get("resolved") else "**unresolved**: the truth's error is above a tenth of it"
        out.append(f"\n**{case['name']}** (`{case['scene']}`; the truth's estimated RMS error: "
                   f"{case.get('truth_error', 0.0):.2g}; {resolved})\n")
        out.append("| method | filter | RMS | max | FLIP | spp | ms per frame |\n|---|---|---:|---:|---:|---:|---:|")
        for r in case["rows"]:
            out.append(f"| {r['method']} | {r['filter']} | {r['rms']:.4f} | {r['max']:.3f} | {_g(r['flip'])} | "
                       f"{r['spp']:.2f} | {r['ms']:.2f} |")
        if case["slopes"]:
            out.append("\nconvergence, d log RMS / d log spp: " + ", ".join(
                f"{p} {s:.2f}" for p, s in case["slopes"].items()))
        if case.get("slopes_beyond_nyquist"):
            shown = "; ".join(f"{r['method']} {r['rms_beyond_nyquist']:.4f}" for r in case["rows"]
                              if r["pattern"] in ("regular", "jittered") and r["filter"] == "box" and r["tile"] == 1)
            out.append("\nbeyond 4 cycles a pixel (the corners, past the 8×8 grid's Nyquist limit): RMS " + shown +
                       "; slopes " + ", ".join(f"{p} {s:.2f}" for p, s in case["slopes_beyond_nyquist"].items()))
    for table in section.get("adaptive") or ():
        out.append(_adaptive_table(table))
    return "\n".join(out)


def _adaptive_table(table: dict) -> str:
    if "rows" not in table:  # results written before the comparison had its own truth: one row a dict
        return ""
    w, h = table["size"]
    resolved = "resolved" if table["resolved"] else "**unresolved**: the truth's error is above a tenth of the least RMS"
    out = [f"\n**Adaptive against the uniform 4×4** (regular 16) on the checker plane, {w}×{h}, threshold "
           f"{ADAPTIVE.threshold} (the box truth's estimated RMS error {table['truth_error']:.2g}; {resolved}; the "
           f"4×4's RMS {table['uniform_rms']:.4f}; ± how far the truth's error can move the ratio, and ? where that is "
           "over a tenth of the ratio's distance from 1 and over its last printed digit)\n",
           "| method | RMS ÷ the 4×4's | samples ÷ the 4×4's | spp | pixels unlike the 4×4 |", "|---|---:|---:|---:|---:|"]
    for r in table["rows"]:
        mark = "" if r["ratio_resolved"] else " ?"
        out.append(f"| {r['method']} | {r['rms_ratio']:.4f} ±{r['ratio_bound']:.1g}{mark} | {r['samples_ratio']:.3f} | "
                   f"{r['adaptive_spp']:.2f} | {r['unlike']} |")
    return "\n".join(out)


def chart(section: dict, path: Path) -> None:
    """RMS against samples a pixel, log-log, a panel per scene (matplotlib)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cases = section["cases"]
    fig, axes = plt.subplots(1, len(cases), figsize=(4 * len(cases), 3.4), squeeze=False)
    for ax, case in zip(axes[0], cases):
        for pattern, style in (("regular", "o-"), ("jittered", "s-"), ("random", "^-")):
            pts = sorted((r["spp"], r["rms"]) for r in case["rows"] if r["filter"] == "box" and r["tile"] == 1
                         and (r["pattern"] == pattern or r["pattern"] == "none"))
            ax.loglog(*zip(*pts), style, label=pattern)
        for r in case["rows"]:
            if r["pattern"] in ("adaptive", "msaa") and r["filter"] == "box":
                ax.loglog(r["spp"], r["rms"], "k*" if r["pattern"] == "adaptive" else "kx")
                # the variants of adaptive (1, 2) sit beside it: "once" labelled on the left, "spread 1" under
                m = r["method"]
                dx, dy, ha = (-3, 3, "right") if m.endswith("once") else ((3, -9, "left") if m.endswith("spread 1")
                                                                        else (3, 3, "left"))
                ax.annotate(m, (r["spp"], r["rms"]), xytext=(dx, dy), textcoords="offset points", fontsize=7, ha=ha)
        ax.set_title(case["name"])
        ax.set_xlabel("samples a pixel")
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].set_ylabel("RMS against the ground truth")
    axes[0][0].legend()
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


# --- the section `texgl bench` finds here (framework/bench/sections.py) ---------------------------------------
SECTION = "antialiasing"


def run(context, quick: bool, frame_size: tuple[int, int], runs: int, ss: int) -> dict:
    return measure(context, quick, size(quick), 3)  # at its own sizes, 3 frames a method
