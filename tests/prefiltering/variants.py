"""Correct variants of the 03_prefiltering solution, written from the README's contracts: each end of every legal
interval (λ from f = max(m_u, m_v) and from f = m_u + m_v, dEQP's bounds; nearest-mip rounding ⌈λ + ½⌉ − 1 and
⌊λ + ½⌋) and other legal arithmetic (½·log2 ρ², the blend written out, the SAT's corners in another order, a
smaller SAT scale, float32 pyramids). Every one must get full marks on every 03 test, probes and renders alike;
the render rules in autograder/rules.py are calibrated from them (and from the mutants in test_mutants.py)."""

from __future__ import annotations

from pathlib import Path

from framework.hooks import SOLUTIONS

SOLUTION_DIR = SOLUTIONS / "03_prefiltering"

RHO = "float rho = max(length(dst_dx * size), length(dst_dy * size));"
AXES = "vec2 ax = abs(dst_dx * size), ay = abs(dst_dy * size);\n    "
NEAREST = "float d = l > 0.5 ? ceil(l + 0.5) - 1.0 : 0.0;"
BLEND = ("return mix(texgl_bilinear_level(pyramid, st, int(d1), wrap), texgl_bilinear_level(pyramid, st, int(d2), "
         "wrap),\n               l - d1);")
RIP_LAMBDA = ("vec2 m = max(abs(dst_dx), abs(dst_dy)) * vec2(size);\n"
              "    vec2 lambda = clamp(log2(m), vec2(0.0), q);")
SAT_SUM = """    uvec4 carry1, carry2, borrow;
    uvec4 lo1 = uaddCarry(texelFetch(sat_lo, dh, 0), texelFetch(sat_lo, gb, 0), carry1);
    uvec4 hi1 = texelFetch(sat_hi, dh, 0) + texelFetch(sat_hi, gb, 0) + carry1;
    uvec4 lo2 = uaddCarry(texelFetch(sat_lo, db, 0), texelFetch(sat_lo, gh, 0), carry2);
    uvec4 hi2 = texelFetch(sat_hi, db, 0) + texelFetch(sat_hi, gh, 0) + carry2;
    uvec4 lo_sum = usubBorrow(lo1, lo2, borrow);
    uvec4 hi_sum = hi1 - hi2 - borrow;
"""
SAT_SUM_PAIRS = """    uvec4 b1, b2, b3;  // (C_dh − C_db) − (C_gh − C_gb): the same sum modulo 2⁶⁴
    uvec4 lo1 = usubBorrow(texelFetch(sat_lo, dh, 0), texelFetch(sat_lo, db, 0), b1);
    uvec4 hi1 = texelFetch(sat_hi, dh, 0) - texelFetch(sat_hi, db, 0) - b1;
    uvec4 lo2 = usubBorrow(texelFetch(sat_lo, gh, 0), texelFetch(sat_lo, gb, 0), b2);
    uvec4 hi2 = texelFetch(sat_hi, gh, 0) - texelFetch(sat_hi, gb, 0) - b2;
    uvec4 lo_sum = usubBorrow(lo1, lo2, b3);
    uvec4 hi_sum = hi1 - hi2 - b3;
"""

# name: (file, [(text in the solution, its replacement)])
VARIANTS: dict[str, tuple[str, list[tuple[str, str]]]] = {
    "λ at the lower end, f = max(m_u, m_v)": ("prefilter.glsl", [
        (RHO, AXES + "float rho = max(max(ax.x, ay.x), max(ax.y, ay.y));")]),
    "λ at the upper end, f = m_u + m_v": ("prefilter.glsl", [
        (RHO, AXES + "float rho = max(ax.x, ay.x) + max(ax.y, ay.y);")]),
    "λ = ½·log2 ρ²": ("prefilter.glsl", [
        (RHO, "float rho2 = max(dot(dst_dx * size, dst_dx * size), dot(dst_dy * size, dst_dy * size));"),
        ("return clamp(log2(rho) + bias, 0.0, max_level);", "return clamp(0.5 * log2(rho2) + bias, 0.0, max_level);")]),
    "nearest-mip d = ⌊λ + ½⌋": ("prefilter.glsl", [(NEAREST, "float d = floor(l + 0.5);")]),
    "nearest-mip d = round(λ)": ("prefilter.glsl", [(NEAREST, "float d = round(l);")]),
    "upper-end λ with ⌊λ + ½⌋": ("prefilter.glsl", [
        (RHO, AXES + "float rho = max(ax.x, ay.x) + max(ax.y, ay.y);"), (NEAREST, "float d = floor(l + 0.5);")]),
    "trilinear blend written out": ("prefilter.glsl", [
        (BLEND, "float f = l - d1;\n    return (1.0 - f) * texgl_bilinear_level(pyramid, st, int(d1), wrap)"
                " + f * texgl_bilinear_level(pyramid, st, int(d2), wrap);")]),
    "RIP λ as the max of the logs": ("prefilter.glsl", [
        (RIP_LAMBDA, "vec2 lambda = clamp(max(log2(abs(dst_dx) * vec2(size)), log2(abs(dst_dy) * vec2(size))),"
                     " vec2(0.0), q);")]),
    "SAT corners subtracted in pairs": ("prefilter.glsl", [(SAT_SUM, SAT_SUM_PAIRS)]),
    "SAT average: / area, then / scale": ("prefilter.glsl", [
        ("texgl_int64_to_float(hi_sum, lo_sum) / scale / float((hi.x - lo.x) * (hi.y - lo.y));",
         "texgl_int64_to_float(hi_sum, lo_sum) / float((hi.x - lo.x) * (hi.y - lo.y)) / scale;")]),
    "build_sat with a smaller scale, 2^(52 − bits − k)": ("prefilter.py", [
        ("e = np.clip(62 - bits - k, -126, 126)", "e = np.clip(52 - bits - k, -126, 126)")]),
    "build_sat sums along x first": ("prefilter.py", [
        ("        np.cumsum(q, axis=0, out=q)\n        np.cumsum(q, axis=1, out=q)\n",
         "        np.cumsum(q, axis=1, out=q)\n        np.cumsum(q, axis=0, out=q)\n")]),
    "pyramid averaged in float32": ("prefilter.py", [
        ("    a = np.asarray(a, dtype=np.float64)\n    n = a.shape[axis]",
         "    a = np.asarray(a, dtype=np.float32)\n    n = a.shape[axis]")]),
}


def apply(file: str, edits: list[tuple[str, str]]) -> str:
    """The solution's `file` with the edits made; each old text must occur once (else the solution changed)."""
    text = (SOLUTION_DIR / file).read_text()
    for old, new in edits:
        if text.count(old) != 1:
            raise AssertionError(f"{file}: the edit no longer applies ({text.count(old)} matches): {old!r}")
        text = text.replace(old, new)
    return text


def write(folder: Path, *variants: tuple[str, list[tuple[str, str]]]) -> Path:
    """A hook folder: the solution's two files with every variant's edits made (variants that edit different
    lines: one grading checks them all, each keeping every point)."""
    folder.mkdir(parents=True, exist_ok=True)
    for name in ("prefilter.glsl", "prefilter.py"):
        edits = [edit for file, file_edits in variants if file == name for edit in file_edits]
        (folder / name).write_text(apply(name, edits))
    return folder


# The variants graded together: within a group no two edit the same lines (grading is the expensive part).
GROUPS: list[tuple[str, ...]] = [
    ("λ at the lower end, f = max(m_u, m_v)", "nearest-mip d = ⌊λ + ½⌋", "trilinear blend written out",
     "RIP λ as the max of the logs", "SAT corners subtracted in pairs", "build_sat with a smaller scale, 2^(52 − bits − k)"),
    ("λ at the upper end, f = m_u + m_v", "nearest-mip d = round(λ)", "SAT average: / area, then / scale",
     "build_sat sums along x first"),
    ("λ = ½·log2 ρ²", "pyramid averaged in float32"),
    ("upper-end λ with ⌊λ + ½⌋",),
]


def render_metrics(result) -> str:
    """Each render's share of pixels over the rule's threshold and its max error, as autograder/rules.py's table
    gives them: 'trilinear_plane 7.81 %, 0.130; …'."""
    cells = sorted((im.name, im.comparison) for o in result.outcomes for im in o.images)
    return "; ".join(f"{name} {c.failpercent:.2f} %, {c.maxerror:.3f}" for name, c in cells)
