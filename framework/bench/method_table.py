"""Every method on every bench scene, against the scene's ground truth: error (RMS, max, FLIP), median ms per
frame, texels fetched per pixel, and whether the method is on the scene's Pareto front of (ms, RMS)."""

from __future__ import annotations

import statistics

from framework.bench import metrics, pareto, timing
from framework.bench.cases import SCENES, Case, load, with_filter
from framework.bench.methods import Method
from framework.bench.truth import ground_truth, resolved


BASE = "gl_linear"  # every method's time is also given as a ratio to GL's bilinear, which every GL has


def measure_case(context, case: Case, methods: tuple[Method, ...], size: tuple[int, int], runs: int,
                 ss: int) -> dict:
    from framework.hooks import resolver
    from framework.renderer import Renderer

    shipped = load(case, size)
    truth_renderer = Renderer(context, resolver(solution=True))
    truth = ground_truth(truth_renderer, shipped, size, ss)
    scenes = {m.filter: with_filter(shipped, m.filter, size) for m in methods}
    renderers = {m.filter: Renderer(context, resolver(solution=True)) for m in methods}
    errors = {f: metrics.error(renderers[f].render(s).pixels[..., :3], truth.rgb) for f, s in scenes.items()}
    times = timing.interleaved({f: (lambda f=f: renderers[f].render(scenes[f])) for f in scenes}, context.gl.finish,
                            runs)
    rows = [{"method": m.filter, "label": m.label, "owner": m.owner, "texels": m.texels,
             "ms": round(statistics.median(times[m.filter]) * 1e3, 3),
             "x_gl_linear": round(timing.round_ratio(times, m.filter, BASE), 3), "rms": errors[m.filter].rms, "max": errors[m.filter].max,
             "flip": errors[m.filter].flip} for m in methods]
    for row, on in zip(rows, pareto.front([(r["ms"], r["rms"]) for r in rows])):
        row["pareto"] = on
    return {"name": case.name, "scene": case.path.relative_to(SCENES.parent).as_posix(),
            "truth_ss": truth.ss, "truth_self_rms": truth.error, "truth_kind": truth.kind, "truth_how": truth.how,
            "truth_supersampled_rms": truth.supersampled_rms,
            "resolved": resolved(truth, [r["rms"] for r in rows]), "methods": rows}
