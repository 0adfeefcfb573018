"""The bench's result as markdown: the method table per scene and the feature-cost tables."""

from __future__ import annotations


def _g(x: float | None) -> str:
    return "–" if x is None else f"{x:.3g}"


def method_tables(result: dict) -> str:
    w, h = result["size"]
    out = [f"{result['device']}, {w}×{h}, median of {result['runs']} interleaved frames; ground truth: "
           f"GL_LINEAR at {result['cases'][0]['truth_ss']}² samples a pixel, box-filtered in float64. "
           "★: on the Pareto front of (ms, RMS). × GL_LINEAR: the median, over rounds, of the frame's time over "
           "GL_LINEAR's in the same round."]
    for case in result["cases"]:
        out += ["", f"**{case['name']}** (`{case['scene']}`; the ground truth's own RMS against "
                    f"{case['truth_ss'] // 2}² samples: {case['truth_self_rms']:.3g})", "",
                "| method | by | RMS | max | FLIP | ms per frame | × GL_LINEAR | texels per pixel |",
                "|---|---|---:|---:|---:|---:|---:|---:|"]
        for r in sorted(case["methods"], key=lambda r: r["rms"]):
            star = " ★" if r["pareto"] else ""
            out.append(f"| {r['label']}{star} | {r['owner']} | {r['rms']:.4f} | {r['max']:.3f} | {_g(r['flip'])} | "
                       f"{r['ms']:.2f} | {r['x_gl_linear']:.2f} | ≤ {r['texels']} |")
    return "\n".join(out)


def feature_tables(result: dict) -> str:
    out = ["Frame time as a ratio to the scene as shipped: the median of frames timed in neighbouring pairs (± half "
           "their interquartile range); noise: the shipped plan against itself.", "", "| scene | ms as shipped | noise | unused feature switched on: ratio (image unchanged) |"
           " feature used: ratio |", "|---|---:|---:|---|---|"]
    for c in result["features"]:
        unused = ", ".join(f"{u['feature']} {u['ratio']:.2f} ±{u['spread']:.2f}{'' if u['same_image'] else ' (image changed!)'}"
                           for u in c["unused"]) or "–"
        used = ", ".join(f"{u['feature']} {u['ratio']:.2f} ±{u['spread']:.2f}" for u in c["used"]) or "–"
        out.append(f"| {c['name']} | {c['shipped_ms']:.2f} | ±{c['noise']:.2f} | {unused} | {used} |")
    return "\n".join(out)


def markdown(result: dict) -> str:
    from framework.bench import antialiasing
    from framework.bench.bump_derivatives import table as bump_table
    from framework.bench.solid import table as solid_table

    bump = f"\n\n{bump_table(result['bump'])}" if "bump" in result else ""
    solid = solid_table(result.get("solid", []))  # results written before 07_solid have none
    solid = f"\n\n### Filtering solid textures\n\n{solid}" if solid else ""
    aa = f"\n\n{antialiasing.markdown(result['antialiasing'])}" if "antialiasing" in result else ""
    return f"{method_tables(result)}\n\n### What a feature costs\n\n{feature_tables(result)}{bump}{solid}{aa}"
