"""Mutants of the solution, one per usual mistake and per input class the probes must reach (NaN, ±inf and zero
in each derivative component, the SAT's corners, carries and edges, the seam, odd and thin pyramids): each must
lose points in the PUBLIC tests alone (not one random row, not a hidden test), with a message that names its
mistake. The kill rate is printed (pytest -s)."""

from __future__ import annotations

import pytest

from benchmarks.hint_precision import NEUTRAL
from tests.grading import family_select, judge_mutants

import variants  # beside this file

pytestmark = pytest.mark.gl

G, P = "prefilter.glsl", "prefilter.py"
CLAMP = "return clamp(log2(rho) + bias, 0.0, max_level);"
NAN_FIRST = "if (any(isnan(dst_dx)) || any(isnan(dst_dy))) return max_level;"
RIP_NAN = "lambda = vec2(nan_u ? q.x : lambda.x, nan_v ? q.y : lambda.y);"
GB_TERM = ("uvec4 lo1 = uaddCarry(texelFetch(sat_lo, dh, 0), texelFetch(sat_lo, gb, 0), carry1);\n"
           "    uvec4 hi1 = texelFetch(sat_hi, dh, 0) + texelFetch(sat_hi, gb, 0) + carry1;")
HALF = "vec2 h = 0.5 * (abs(dst_dx) + abs(dst_dy)) * size;"

# name: (file, [(text in the solution, its mutant)], a phrase the failing message must contain)
MUTANTS: dict[str, tuple[str, list[tuple[str, str]], str]] = {
    # mip_level
    "λ off by one level": (G, [(CLAMP, "return clamp(log2(rho) + bias + 1.0, 0.0, max_level);")], "off by +1 level"),
    # a mistake the judge does not know: a neutral hint (which inputs, the right formula), no other mistake's name
    "λ halved (log2 √ρ)": (G, [(CLAMP, "return clamp(0.5 * log2(rho) + bias, 0.0, max_level);")], NEUTRAL),
    "log of ρ² taken as log of ρ": (G, [(variants.RHO, "float rho = max(dot(dst_dx * size, dst_dx * size), "
                                                        "dot(dst_dy * size, dst_dy * size));")], "log2(ρ²)"),
    "missing clamp": (G, [(CLAMP, "return log2(rho) + bias;")], "the clamp is missing"),
    "clamp below only": (G, [(CLAMP, "return max(log2(rho) + bias, 0.0);")], "missing above"),
    "clamp above only": (G, [(CLAMP, "return min(log2(rho) + bias, max_level);")], "missing below"),
    "bias not added": (G, [(CLAMP, "return clamp(log2(rho), 0.0, max_level);")], "bias is not added"),
    "bias after the clamp": (G, [(CLAMP, "return clamp(log2(rho), 0.0, max_level) + bias;")], "after the clamp"),
    "NaN not handled": (G, [(NAN_FIRST, "")], "isnan"),
    "NaN tested after max()": (G, [(NAN_FIRST, ""), (CLAMP, "float l = clamp(log2(rho) + bias, 0.0, max_level);\n"
                                                   "    return isnan(l) ? max_level : l;")], "test isnan on dst_dx"),
    "NaN tested on dst_dx only": (G, [(NAN_FIRST, "if (any(isnan(dst_dx))) return max_level;")], "isnan"),
    "ρ from the x derivatives only": (G, [(variants.RHO, "float rho = length(dst_dx * size);")], "GL accepts any λ"),
    "derivatives not scaled to texels": (G, [(variants.RHO, "float rho = max(length(dst_dx), length(dst_dy));")],
                                         "GL accepts any λ"),
    # the mip samplers
    "nearest-mip level off by one": (G, [(variants.NEAREST, "float d = ceil(l + 0.5);")], "off by one"),
    # ⌊λ⌋ is λ − 1 only where frac λ ≥ ½ (the judge's "level λ − 1" would be contradicted on the rest): neutral
    "nearest-mip ⌊λ⌋": (G, [(variants.NEAREST, "float d = floor(l);")], NEUTRAL),
    "trilinear level off by one": (G, [("float l = clamp(lambda, 0.0, q);\n    float d1",
                                        "float l = clamp(lambda + 1.0, 0.0, q);\n    float d1")], "off by one"),
    "trilinear without the blend": (G, [("float d2 = min(d1 + 1.0, q);", "float d2 = d1;")], "blend levels"),
    # RIP
    "RIP: NaN tested after max()": (G, [(RIP_NAN, "lambda = vec2(isnan(lambda.x) ? q.x : lambda.x, "
                                                  "isnan(lambda.y) ? q.y : lambda.y);")], NEUTRAL),
    # (its oracle formula explains 6 of the 9 wrong inputs, under three quarters: neutral)
    "RIP: u and v levels swapped": (G, [("vec2 m = max(abs(dst_dx), abs(dst_dy)) * vec2(size);",
                                         "vec2 m = max(abs(dst_dx), abs(dst_dy)).yx * vec2(size);")], "swapped"),
    "RIP: λ from the sum of the derivatives": (G, [("vec2 m = max(abs(dst_dx), abs(dst_dy)) * vec2(size);",
                                                    "vec2 m = (abs(dst_dx) + abs(dst_dy)) * vec2(size);")],
                                               "λ_u = log2 max"),
    # sat_box
    "SAT corner off by one texel": (G, [("ivec2 dh = hi,", "hi -= ivec2(1);\n    ivec2 dh = hi,")], "off by one texel"),
    "SAT area not divided": (G, [(" / scale / float((hi.x - lo.x) * (hi.y - lo.y));", " / scale;")],
                             "divide by the area"),
    "SAT corner term C_gb missing": (G, [(GB_TERM, "uvec4 lo1 = texelFetch(sat_lo, dh, 0);\n    carry1 = uvec4(0u);\n"
                                                   "    uvec4 hi1 = texelFetch(sat_hi, dh, 0);")], "corner term is missing"),
    "SAT carries dropped": (G, [("texelFetch(sat_hi, gb, 0) + carry1;", "texelFetch(sat_hi, gb, 0);"),
                                ("texelFetch(sat_hi, gh, 0) + carry2;", "texelFetch(sat_hi, gh, 0);"),
                                ("uvec4 hi_sum = hi1 - hi2 - borrow;", "uvec4 hi_sum = hi1 - hi2;")],
                            "carries and borrows"),
    # sample_sat
    "SAT half-sizes not halved": (G, [(HALF, "vec2 h = (abs(dst_dx) + abs(dst_dy)) * size;")], "not halved"),
    "SAT half-sizes from max()": (G, [(HALF, "vec2 h = 0.5 * max(abs(dst_dx), abs(dst_dy)) * size;")], "the max of"),
    "SAT corners not snapped": (G, [("vec2 lo_f = floor(c - h + 0.5);", "vec2 lo_f = floor(c - h);"),
                                    ("clamp(floor(c + h + 0.5),", "clamp(floor(c + h),")], "not snapped"),
    "SAT repeat without the split": (G, [("if (wrap == WRAP_CLAMP) {", "if (wrap == WRAP_CLAMP || true) {")],
                                     "WRAP_REPEAT"),
    "SAT clamp wrapped around": (G, [("if (wrap == WRAP_CLAMP) {", "if (wrap == -1) {")], "WRAP_CLAMP"),
    "SAT NaN derivatives not handled": (G, [("h = vec2(isnan(h.x) ? 0.0 : h.x, isnan(h.y) ? 0.0 : h.y);", "")],
                                        "NaN → 0"),
    # the seam
    "seam: the larger fwidth": (G, [("fwidth(u1) <= fwidth(u2) ? d1 : d2", "fwidth(u1) > fwidth(u2) ? d1 : d2")],
                                "larger fwidth"),
    "seam: u picked by dFdx alone": (G, [("fwidth(u1) <= fwidth(u2) ? d1 : d2", "abs(d1.x) <= abs(d2.x) ? d1 : d2")],
                                     "fwidth = |dFdx| + |dFdy|"),
    "seam: uv's own derivatives kept": (G, [("vec2 du = fwidth(u1) <= fwidth(u2) ? d1 : d2;",
                                              "vec2 du = vec2(dFdx(uv.x), dFdy(uv.x));")],
                                        NEUTRAL),  # its oracle formula explains 68 % of the wrong inputs: neutral
    "seam: derivatives swapped": (G, [("duv_dx = vec2(du.x, dv.x);\n    duv_dy = vec2(du.y, dv.y);",
                                       "duv_dy = vec2(du.x, dv.x);\n    duv_dx = vec2(du.y, dv.y);")], "swapped"),
    # the numpy builders
    "pyramid: the odd row dropped": (P, [("    if n == 2 * m:  # even: the mean of each pair\n",
                                          "    if n % 2 == 1 and n > 1:\n        a = np.take(a, np.arange(n - 1), "
                                          "axis=axis)\n        n = n - 1\n    if n == 2 * m:  # even: the mean of "
                                          "each pair\n")], "the odd last row or column is dropped"),
    "pyramid averages sRGB-encoded values": (P, [(
        "levels.append(halve_axis(halve_axis(levels[-1], 1), 0).astype(np.float32))",
        "levels.append((halve_axis(halve_axis(levels[-1] ** (1 / 2.2), 1), 0) ** 2.2).astype(np.float32))")],
        "sRGB-encoded"),
    "pyramid stops when one axis is 1": (P, [("while levels[-1].shape[0] > 1 or levels[-1].shape[1] > 1:",
                                              "while levels[-1].shape[0] > 1 and levels[-1].shape[1] > 1:")],
                                         "the longer axis goes on"),
    "RIP map: rip[i][j] for rip[j][i]": (P, [("return [[level.astype(np.float32) for level in row] for row in rip]",
                                              "return [[row[i].astype(np.float32) for row in rip] "
                                              "for i in range(len(rip[0]))]")], "build_rip_map"),
    "build_sat: scale two bits too large": (P, [("e = np.clip(62 - bits - k, -126, 126)",
                                                 "e = np.clip(64 - bits - k, -126, 126)")], "no box sum overflows"),
    "build_sat: scale from the largest value, not |value|": (P, [(
        "biggest = np.abs(image).max(axis=(0, 1))", "biggest = image.max(axis=(0, 1))")], "no box sum overflows"),
    "build_sat: sums along one axis only": (P, [("        np.cumsum(q, axis=1, out=q)\n", "")],
                                            "cumulative sums along both axes"),
}

# Which tests judge a mutant: those of the hook it breaks (autograder/assignments/prefiltering/tests's names). Mutants of
# different hooks go into one submission (a probe calls one hook, so they do not meet there), a dozen gradings
# for the lot; sat_box and sample_sat share a family (sample_sat calls sat_box), so do the pyramid and the RIP
# map (both halve with halve_axis).
FAMILIES = {"mip_level": ("test_mip_level",), "nearest-mip": ("test_sample_mip_nearest", "test_mip_samplers_non_square[sample_mip_nearest]"),
            "trilinear": ("test_sample_trilinear", "test_mip_samplers_non_square[sample_trilinear]"),
            "RIP:": ("test_sample_rip",), "SAT": ("test_sat_box", "test_sample_sat"), "seam": ("test_seamless",),
            "pyramid": ("test_build_mip_pyramid", "test_mip_pyramid", "test_build_rip_map"),
            "RIP map": ("test_build_mip_pyramid", "test_mip_pyramid", "test_build_rip_map"),
            "build_sat": ("test_build_sat",)}


def family(name: str) -> str:
    return next((f for f in FAMILIES if name.startswith(f) and f != "mip_level"), "mip_level")


def _family_key(name: str) -> str:
    f = family(name)
    return "pyramid" if f == "RIP map" else f


def groups() -> list[list[str]]:
    """Submissions of at most one mutant per family: the k-th mutant of every family in submission k."""
    by_family: dict[str, list[str]] = {}
    for name in MUTANTS:
        by_family.setdefault(_family_key(name), []).append(name)
    return [[names[k] for names in by_family.values() if k < len(names)]
            for k in range(max(len(v) for v in by_family.values()))]


def combined(names: list[str]) -> dict[str, list[tuple[str, str]]]:
    """Each hook file's edits for these mutants together."""
    edits: dict[str, list[tuple[str, str]]] = {G: [], P: []}
    for name in names:
        file, changes, _ = MUTANTS[name]
        edits[file] += changes
    return edits


KILLS: dict[str, bool] = {}


@pytest.mark.parametrize("names", groups(), ids=lambda names: " + ".join(names))
def test_mutants_lose_public_points_with_their_hints(grade_03, tmp_path, names):
    for file, changes in combined(names).items():
        (tmp_path / file).write_text(variants.apply(file, changes))
    result = grade_03(tmp_path, hidden=False, select=family_select(sum((FAMILIES[family(n)] for n in names), ())))
    print(f"{' + '.join(names)}: {variants.render_metrics(result)}")  # autograder/rules.py's table (pytest -s)
    missed = judge_mutants(result, names, lambda n: FAMILIES[family(n)], lambda n: MUTANTS[n][2], KILLS)
    assert not missed, "\n".join(missed)


def test_kill_rate_printed():
    """Runs after the mutants (file order)."""
    print(f"\n03_prefiltering public kill rate: {sum(KILLS.values())}/{len(KILLS)}")
