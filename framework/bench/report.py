"""The bench's result as markdown: the method table per scene and the feature-cost tables."""

from __future__ import annotations

from framework.bench.feature_cost import HALF_WIDTH, verdict


def _g(x: float | None) -> str:
    return "–" if x is None else f"{x:.3g}"


def method_tables(result: dict) -> str:
    w, h = result["size"]
    ss = result["cases"][0]["truth_ss"]
    load = (f", load average {' '.join(map(str, result['load_average']))} on {result['cores']} cores"
            if "load_average" in result else "")
    out = [f"{result['device']}, {w}×{h}{load}, median of {result['runs']} interleaved frames. Ground truth, computed "
           "without the methods it ranks where it can be (framework/bench/truth.py): the checker plane exactly (each "
           "square's area inside each pixel, in float64 on the CPU), the zone plate by jittered supersampling of the "
           "texture's float64 bilinear reconstruction on the CPU; the teapot (a mesh) through GL_LINEAR at "
           f"{ss}² samples a pixel, which is not independent of GL_LINEAR and bilinear. Each table gives its truth's "
           "estimated error; its ★ are resolved only where that truth is independent and its error at most a tenth of "
           "the smallest RMS in the table. ★: on the Pareto front of (ms, RMS). × GL_LINEAR: the median, over rounds, "
           "of the frame's time over GL_LINEAR's in the same round."]
    for case in result["cases"]:
        truth = f"truth: {case['truth_how']}: {case['truth_self_rms']:.2g}"
        if case.get("truth_supersampled_rms") is not None:
            truth += f"; the GL_LINEAR {ss}² truth against it: {case['truth_supersampled_rms']:.3g}"
        truth += "; ★ resolved" if case.get("resolved") else "; **★ unresolved** (the truth cannot rank these)"
        out += ["", f"**{case['name']}** (`{case['scene']}`; {truth})", "",
                "| method | by | RMS | max | FLIP | ms per frame | × GL_LINEAR | texels per pixel |",
                "|---|---|---:|---:|---:|---:|---:|---:|"]
        for r in sorted(case["methods"], key=lambda r: r["rms"]):
            star = " ★" if r["pareto"] else ""
            out.append(f"| {r['label']}{star} | {r['owner']} | {r['rms']:.4f} | {r['max']:.3f} | {_g(r['flip'])} | "
                       f"{r['ms']:.2f} | {r['x_gl_linear']:.2f} | ≤ {r['texels']} |")
    return "\n".join(out)


MARKS = {"within_noise": "", "above": " †", "below": " ‡", "unresolved": " ?"}


def _ratio(row: dict) -> str:
    lo, hi = row["ci"]
    pairs = f", {row['pairs']} pairs" if "pairs" in row else ""  # results written before the stopping rule: none
    return f"{row['ratio']:.2f} [{lo:.2f}, {hi:.2f}{pairs}]"


def _unused(u: dict) -> str:
    marks = MARKS[verdict(u)] + ("" if u["same_image"] else " (image changed!)")
    return f"{u['feature']} {_ratio(u)}{marks}"


def _verdict_summary(result: dict) -> str:
    rows = [u for c in result["features"] for u in c["unused"]]
    counts = {v: sum(verdict(u) == v for u in rows) for v in MARKS}
    stop = result["features"][0].get("stopping", {})
    rule = (f" (from {stop['first']} pairs, {stop['batch']} more at a time, to at most {stop['max_pairs']} pairs or "
            f"{stop['max_seconds']:g} s a scene)" if stop else "")
    return (f"Unused features switched on: {counts['within_noise']} of {len(rows)} within noise of 1 (1 inside an "
            f"interval within ±{HALF_WIDTH * 100:g} % of the ratio, the pairs added until it is{rule}); "
            f"† above 1 (a cost the interval resolves): {counts['above']}; ‡ below 1: {counts['below']}; "
            f"? unresolved (1 inside an interval the cap left wider than ±{HALF_WIDTH * 100:g} %): {counts['unresolved']}.")


def feature_tables(result: dict) -> str:
    out = ["Frame time as a ratio to the scene as shipped: the median of frames timed in neighbouring pairs [its 95 % "
           "bootstrap interval over the pairs, and how many]; as shipped, again: the shipped plan against itself. "
           + ("--quick: the first bench scene only (the full bench: every shipped scene). " if result.get("quick") else "")
           + _verdict_summary(result), "",
           "| scene | ms as shipped | as shipped, again | unused feature switched on: ratio (image unchanged) | "
           "feature used: ratio |", "|---|---:|---|---|---|"]
    for c in result["features"]:
        unused = ", ".join(_unused(u) for u in c["unused"]) or "–"
        used = ", ".join(f"{u['feature']} {_ratio(u)}" for u in c["used"]) or "–"
        again = f"{_ratio(c['again'])}{MARKS[verdict(c['again'])]}"
        out.append(f"| {c['name']} | {c['shipped_ms']:.2f} | {again} | {unused} | {used} |")
    seconds = result.get("seconds")
    if seconds:
        out += ["", f"This run's wall time by section: " + ", ".join(f"{k} {v:.1f} s" for k, v in seconds.items()) +
                f" (total {sum(seconds.values()):.1f} s; load average {' '.join(map(str, result['load_average']))} "
                f"before, {' '.join(map(str, result.get('load_average_after', [])))} after)."]
    return "\n".join(out)


def markdown(result: dict) -> str:
    from framework.bench.sections import sections

    shown = [s.markdown(result[s.SECTION]) for s in sections() if s.SECTION in result]  # the assignments' sections
    features = "".join([feature_tables(result), *(f"\n\n{text}" for text in shown if text)])
    return f"{method_tables(result)}\n\n### What a feature costs\n\n{features}"
