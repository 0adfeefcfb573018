"""Mutants of the solution: each classic mistake fails the probes with a message that points at it."""

from __future__ import annotations

import numpy as np
import pytest

from framework.hooks import SOLUTIONS

import prefilter_checks as checks  # beside this file

pytestmark = pytest.mark.gl

SOLUTION = SOLUTIONS / "03_prefiltering" / "prefilter.glsl"

# name: (text in the solution, its mutant, which check, a phrase the message must contain)
MUTANTS = {
    "level off by one": ("float d = l > 0.5 ? ceil(l + 0.5) - 1.0 : 0.0;", "float d = ceil(l + 0.5);",
                         "nearest", "off by one"),
    "trilinear level off by one": ("float l = clamp(lambda, 0.0, q);\n    float d1", "float l = clamp(lambda + 1.0, 0.0, q);\n    float d1",
                                   "trilinear", "off by one"),
    "trilinear without the blend": ("float d2 = min(d1 + 1.0, q);", "float d2 = d1;", "trilinear", "blend levels"),
    "log of ρ² taken as log of ρ": ("float rho = max(length(dst_dx * size), length(dst_dy * size));",
                                   "float rho = max(dot(dst_dx * size, dst_dx * size), dot(dst_dy * size, dst_dy * size));",
                                   "level", "log2(ρ²)"),
    "missing clamp": ("return clamp(log2(rho) + bias, 0.0, max_level);", "return log2(rho) + bias;", "level", "clamp"),
    "missing clamp (finite only)": ("return clamp(log2(rho) + bias, 0.0, max_level);",
                                    "return min(log2(rho) + bias, max_level);", "level", "clamp is missing"),
    "NaN not handled": ("if (any(isnan(dst_dx)) || any(isnan(dst_dy))) return max_level;", "", "level", "isnan"),
    "corner off by one texel": ("ivec2 dh = hi,", "hi -= ivec2(1);\n    ivec2 dh = hi,",
                                "sat", "off by one texel"),
    "area not divided": (" / scale / float((hi.x - lo.x) * (hi.y - lo.y));", " / scale;", "sat", "divide by the area"),
    "seam: the larger fwidth": ("fwidth(u1) <= fwidth(u2) ? d1 : d2", "fwidth(u1) > fwidth(u2) ? d1 : d2", "seam",
                                "larger fwidth"),
}


def run_check(prober, hook_file, which: str, solution) -> str:
    if which == "level":
        return checks.check_mip_level(prober, hook_file)
    if which in ("nearest", "trilinear"):
        return checks.check_mip_sampler(prober, hook_file, "sample_mip_nearest" if which == "nearest" else "sample_trilinear")
    if which == "seam":
        return checks.check_seamless_gradients(prober, hook_file)
    img = np.random.default_rng(3).random((40, 48, 4), dtype=np.float32)
    table, scale = solution.build_sat(img)
    return checks.check_sat_box(prober, hook_file, table, scale, img)


@pytest.mark.parametrize("which", ["level", "nearest", "trilinear", "sat", "seam"])
def test_the_solution_passes_every_check(prober, solution, which):
    assert run_check(prober, SOLUTION, which, solution) == ""


@pytest.mark.parametrize("name", list(MUTANTS))
def test_mutant_fails_with_a_pointed_message(prober, solution, tmp_path, name):
    old, new, which, phrase = MUTANTS[name]
    text = SOLUTION.read_text()
    assert text.count(old) == 1, f"the solution changed: update the mutant {name!r}"
    mutant = tmp_path / "prefilter.glsl"
    mutant.write_text(text.replace(old, new))
    message = run_check(prober, mutant, which, solution)
    print(f"{name}: {message}")
    assert message, f"the mutant {name!r} passed"
    assert phrase in message, f"{name!r}: the message does not say {phrase!r}: {message}"
