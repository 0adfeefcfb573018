"""The bench's result as markdown: the method table per scene and the feature-cost tables."""

from __future__ import annotations

from framework.bench.feature_cost import within_noise


def _g(x: float | None) -> str:
    return "–" if x is None else f"{x:.3g}"


def method_tables(result: dict) -> str:
    w, h = result["size"]
    ss = result["cases"][0]["truth_ss"]
    load = (f", load average {' '.join(map(str, result['load_average']))} on {result['cores']} cores"
            if "load_average" in result else "")
    out = [f"{result['device']}, {w}×{h}{load}, median of {result['runs']} interleaved frames; ground truth: where the "
           f"scene has a closed form (the checker plane), the checker box-filtered exactly over {ss}² sub-cells a "
           "pixel, in float64 on the CPU without GL (framework/bench/analytic.py); elsewhere GL_LINEAR at "
           f"{ss}² samples a pixel, box-filtered in float64. "
           "★: on the Pareto front of (ms, RMS). × GL_LINEAR: the median, over rounds, of the frame's time over "
           "GL_LINEAR's in the same round."]
    for case in result["cases"]:
        if case.get("truth_kind") == "closed form":
            truth = (f"closed-form truth; its own RMS against {ss // 2}² sub-cells: {case['truth_self_rms']:.3g}; "
                     f"the GL_LINEAR {ss}² truth against it: {case['truth_supersampled_rms']:.3g}")
        else:
            truth = f"the ground truth's own RMS against {ss // 2}² samples: {case['truth_self_rms']:.3g}"
        out += ["", f"**{case['name']}** (`{case['scene']}`; {truth})", "",
                "| method | by | RMS | max | FLIP | ms per frame | × GL_LINEAR | texels per pixel |",
                "|---|---|---:|---:|---:|---:|---:|---:|"]
        for r in sorted(case["methods"], key=lambda r: r["rms"]):
            star = " ★" if r["pareto"] else ""
            out.append(f"| {r['label']}{star} | {r['owner']} | {r['rms']:.4f} | {r['max']:.3f} | {_g(r['flip'])} | "
                       f"{r['ms']:.2f} | {r['x_gl_linear']:.2f} | ≤ {r['texels']} |")
    return "\n".join(out)


def _unused(u: dict, noise: float) -> str:
    marks = ("" if within_noise(u, noise) else " †") + ("" if u["same_image"] else " (image changed!)")
    return f"{u['feature']} {u['ratio']:.2f} ±{u['spread']:.2f}{marks}"


def _noise_summary(result: dict) -> str:
    rows = [(u, c["noise"]) for c in result["features"] for u in c["unused"]]
    above = sum(not within_noise(u, noise) for u, noise in rows)
    return (f"Unused features switched on: {len(rows) - above} of {len(rows)} within noise of 1 (|ratio − 1| ≤ the "
            "noise)" + (f"; † marks the {above} above it." if above else "."))


def feature_tables(result: dict) -> str:
    out = ["Frame time as a ratio to the scene as shipped: the median of frames timed in neighbouring pairs (± half "
           "their interquartile range); noise: the shipped plan against itself. " + _noise_summary(result), "",
           "| scene | ms as shipped | noise | unused feature switched on: ratio (image unchanged) | feature used: ratio |",
           "|---|---:|---:|---|---|"]
    for c in result["features"]:
        unused = ", ".join(_unused(u, c["noise"]) for u in c["unused"]) or "–"
        used = ", ".join(f"{u['feature']} {u['ratio']:.2f} ±{u['spread']:.2f}" for u in c["used"]) or "–"
        out.append(f"| {c['name']} | {c['shipped_ms']:.2f} | ±{c['noise']:.2f} | {unused} | {used} |")
    return "\n".join(out)


def markdown(result: dict) -> str:
    from framework.bench import antialiasing
    from framework.bench.bump_derivatives import table as bump_table
    from framework.bench.environment import table as environment_table
    from framework.bench.solid import table as solid_table

    bump = f"\n\n{bump_table(result['bump'])}" if "bump" in result else ""
    solid = solid_table(result.get("solid", []))  # results written before 07_solid have none
    solid = f"\n\n### Filtering solid textures\n\n{solid}" if solid else ""
    aa = f"\n\n{antialiasing.markdown(result['antialiasing'])}" if "antialiasing" in result else ""
    environment = f"\n\n### What a reflection costs (05_environment)\n\n{environment_table(result['environment'])}" \
        if result.get("environment") else ""  # results written before 05_environment have none
    features = f"{feature_tables(result)}{bump}{solid}{environment}{aa}"
    return f"{method_tables(result)}\n\n### What a feature costs\n\n{features}"
