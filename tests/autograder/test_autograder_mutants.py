"""Mutant suite: typical mistakes applied to a copy of the solutions; each must fail a PUBLIC test, by the input
class the mistake shows on (signed zeros, one ulp around an edge, negatives, one wrap mode, a quadrant), and a
mistake on a whole class costs at least half of the hook's points. A mutant whose mistake the judge knows (the
oracle's `mistakes`) must be named, and one it does not know (NEUTRAL_MUTANTS) must get a neutral hint: no mutant
is ever told another mistake (benchmarks/hint_precision.py). The hints per assignment are printed (pytest -s)."""

from __future__ import annotations

import pytest

from benchmarks.hint_precision import Mutant, wrong_names
from benchmarks.hint_precision import kind as hint_kind
from framework.hooks import SOLUTIONS

import hook_reach  # beside this file

pytestmark = pytest.mark.gl

# The solution's positive modulo of wrap_texel and its tiling expression, which mutants replace whole
REPEAT = ("ivec2 k = max(i, -1 - i);\n"
          "    vec2 size = vec2(n);\n"
          "    ivec2 r = ivec2(uvec2(k) - uvec2(n) * uvec2(floor(vec2(k) / size)));  // k − n·q, exact (wraps) and small\n"
          "    r -= n * ivec2(floor(vec2(r) / size));                                // now in [−n, 2n)\n"
          "    r += n * (ivec2(lessThan(r, ivec2(0))) - ivec2(greaterThanEqual(r, n)));\n"
          "    return ivec2(i.x < 0 ? n.x - 1 - r.x : r.x, i.y < 0 ? n.y - 1 - r.y : r.y);")
# blend_texels' wrap of its two columns and rows
WRAPPED = ("ivec2 lo = wrap == WRAP_REPEAT ? mix(i, n - 1, lessThan(i, ivec2(0))) : i;\n"
           "    ivec2 hi = wrap == WRAP_REPEAT ? mix(i + 1, ivec2(0), greaterThanEqual(i + 1, n)) : i + 1;\n"
           "    lo = clamp(lo, ivec2(0), n - 1);\n"
           "    hi = clamp(hi, ivec2(0), n - 1);")
TILE = "clamp(ivec2(mod(floor(uv * s * size), size)), ivec2(0), n - 1)"

# (assignment, mutant, old text, new text, what a failing message must say)
MUTANTS = [
    # 01: cylinder_uv (arccos form)
    ("01_mapping", "y<0 branch ignored", "p.y >= 0.0 ? a : 1.0 - a", "a", "the y < 0 branch is missing"),
    ("01_mapping", "y<0 branch inverted", "p.y >= 0.0 ? a : 1.0 - a", "p.y < 0.0 ? a : 1.0 - a",
     "u runs the wrong way round"),
    ("01_mapping", "forgotten normalisation (x, not x/r)", "clamp(q.x / r, -1.0, 1.0)", "clamp(p.x, -1.0, 1.0)",
     "forgotten normalisation"),
    ("01_mapping", "axis not guarded (NaN)", "float c = r > 0.0 ? clamp(q.x / r, -1.0, 1.0) : 1.0;",
     "float c = q.x / r;", "not NaN or ±inf"),
    ("01_mapping", "u in half turns (/π)", "float a = acos(c) / (2.0 * PI);", "float a = acos(c) / PI;",
     "half turns"),
    ("01_mapping", "cylinder v = z/2", "return vec2(p.y >= 0.0 ? a : 1.0 - a, (p.z + 1.0) * 0.5);",
     "return vec2(p.y >= 0.0 ? a : 1.0 - a, p.z * 0.5);", "v = z/2"),
    ("01_mapping", "cylinder v = z", "return vec2(p.y >= 0.0 ? a : 1.0 - a, (p.z + 1.0) * 0.5);",
     "return vec2(p.y >= 0.0 ? a : 1.0 - a, p.z);", "v = z:"),
    ("01_mapping", "cylinder v upside down", "return vec2(p.y >= 0.0 ? a : 1.0 - a, (p.z + 1.0) * 0.5);",
     "return vec2(p.y >= 0.0 ? a : 1.0 - a, (1.0 - p.z) * 0.5);", "v upside down"),
    ("01_mapping", "cylinder u and v swapped", "return vec2(p.y >= 0.0 ? a : 1.0 - a, (p.z + 1.0) * 0.5);",
     "return vec2((p.z + 1.0) * 0.5, p.y >= 0.0 ? a : 1.0 - a);", "u and v are swapped"),
    # 01: cylinder_uv_atan
    ("01_mapping", "atan: negative half not moved", "u < 0.0 ? u + 1.0 : u", "u", "add one turn"),
    ("01_mapping", "atan(y/x), half the circle", "atan(p.y, p.x)", "atan(p.y / p.x)", "half the circle"),
    ("01_mapping", "atan(x, y): arguments swapped", "atan(p.y, p.x)", "atan(p.x, p.y)", "takes y first"),
    ("01_mapping", "atan: u in radians", "atan(p.y, p.x) / (2.0 * PI)", "atan(p.y, p.x)", "radians"),
    # 01: sphere_uv
    ("01_mapping", "sphere v = acos(z), not normalised", "atan(length(q.xy), q.z)", "acos(clamp(p.z, -1.0, 1.0))",
     "arccos(z/r)"),
    ("01_mapping", "sphere v upside down", "theta / PI", "1.0 - theta / PI", "v measured from the south pole"),
    ("01_mapping", "sphere v = θ/2π", "theta / PI", "theta / (2.0 * PI)", "θ/2π"),
    ("01_mapping", "sphere v by acos(z/√(x²+y²))", "atan(length(q.xy), q.z)",
     "acos(clamp(p.z / length(p.xy), -1.0, 1.0))", "not √(x² + y²)"),
    ("01_mapping", "sphere u from x/|p|", "return vec2(cylinder_uv(p).x, theta / PI);",
     "float c3 = length(p) > 0.0 ? clamp(p.x / length(p), -1.0, 1.0) : 1.0;\n"
     "    float a3 = acos(c3) / (2.0 * PI);\n    return vec2(p.y >= 0.0 ? a3 : 1.0 - a3, theta / PI);",
     "the distance to the axis"),
    ("01_mapping", "sphere u without the y<0 branch", "return vec2(cylinder_uv(p).x, theta / PI);",
     "float r3 = length(p.xy);\n    float c3 = r3 > 0.0 ? clamp(p.x / r3, -1.0, 1.0) : 1.0;\n"
     "    return vec2(acos(c3) / (2.0 * PI), theta / PI);", "the y < 0 branch is missing"),
    # 01: planar_uv
    ("01_mapping", "planar u and v swapped", "return (p.xy + 1.0) * 0.5;", "return (p.yx + 1.0) * 0.5;",
     "u and v are swapped"),
    ("01_mapping", "planar not remapped", "return (p.xy + 1.0) * 0.5;", "return p.xy;", "u = x, v = y"),
    ("01_mapping", "planar v from z", "return (p.xy + 1.0) * 0.5;", "return (p.xz + 1.0) * 0.5;",
     "a projection along z"),
    ("01_mapping", "planar v upside down", "return (p.xy + 1.0) * 0.5;",
     "return vec2(p.x + 1.0, 1.0 - p.y) * 0.5;", "v upside down"),
    # 01: tile_index
    ("01_mapping", "tiling: C's fmod (trunc) for negatives", TILE,
     "ivec2(floor(uv * s * size - size * trunc(uv * s * size / size)))", "C's fmod"),
    ("01_mapping", "tiling: integer % for negatives", TILE,
     "ivec2(floor(uv * s * size)) % n", "integer %"),
    ("01_mapping", "tiling: s forgotten", "floor(uv * s * size)", "floor(uv * size)", "s is forgotten"),
    ("01_mapping", "tiling: round, not floor", "floor(uv * s * size)", "round(uv * s * size)", "round(u·s·n)"),
    ("01_mapping", "tiling: n_x and n_y swapped", "vec2 size = vec2(n);", "vec2 size = vec2(n.yx);",
     "n_x and n_y swapped"),
    ("01_mapping", "tiling: modulo before floor (rounds up to n)", TILE,
     "ivec2(floor(mod(uv * s * size, size)))", "rounds up to n"),
    ("01_mapping", "tiling: int cast of the modulo (rounds up to n)", TILE,
     "ivec2(mod(uv * s * size, size))", "rounds up to n"),
    # 02: wrap_texel
    ("02_reconstruction", "repeat by integer %", REPEAT, "return i % n;",
     ("integer % is undefined", "wrap_texel's modulo is wrong for negative")),  # the samplers see a wrong repeat
    ("02_reconstruction", "repeat by (i + n) % n", REPEAT, "return (i + n) % n;",
     ("(i + n) % n", "wrap_texel's modulo is wrong for negative")),
    ("02_reconstruction", "repeat by |i| % n", REPEAT, "return abs(i) % n;",
     ("|i| mod n", "wrap_texel's modulo is wrong for negative")),
    ("02_reconstruction", "wrap modes swapped", "if (mode == WRAP_CLAMP)", "if (mode == WRAP_REPEAT)",
     ("wrap modes are swapped", "the wrap mode is the wrong one")),  # the samplers see the other mode
    ("02_reconstruction", "clamp missing", "if (mode == WRAP_CLAMP) return clamp(i, ivec2(0), n - 1);", "",
     ("WRAP_CLAMP repeats here", "the wrap mode is the wrong one")),
    ("02_reconstruction", "repeat clamps", REPEAT,
     "return clamp(i, ivec2(0), n - 1);", ("WRAP_REPEAT clamps here", "the wrap mode is the wrong one")),
    ("02_reconstruction", "clamp one past the edge", "clamp(i, ivec2(0), n - 1)", "clamp(i, ivec2(0), n)",
     "not [0, n]"),
    ("02_reconstruction", "clamp without its lower bound", "clamp(i, ivec2(0), n - 1)", "min(i, n - 1)",
     "lower bound is missing"),
    # 02: sample_nearest
    ("02_reconstruction", "nearest rounds instead of floor", "ivec2(floor(st * vec2(n)))", "ivec2(round(st * vec2(n)))",
     "not round(u)"),
    ("02_reconstruction", "nearest truncates (int cast)", "ivec2(floor(st * vec2(n)))", "ivec2(st * vec2(n))",
     "truncates towards 0"),
    ("02_reconstruction", "nearest with bilinear's −½", "ivec2(floor(st * vec2(n)))",
     "ivec2(floor(st * vec2(n) - 0.5))", "with no −½"),
    ("02_reconstruction", "nearest not wrapped", "wrap_texel(ivec2(floor(st * vec2(n))), n, wrap)",
     "ivec2(floor(st * vec2(n)))", "without wrap_texel"),
    ("02_reconstruction", "nearest: the other wrap mode", "wrap_texel(ivec2(floor(st * vec2(n))), n, wrap)",
     "wrap_texel(ivec2(floor(st * vec2(n))), n, 1 - wrap)", "the wrap mode is the wrong one"),
    ("02_reconstruction", "nearest: rows flipped", "ivec2(floor(st * vec2(n)))",
     "ivec2(floor(vec2(st.x, 1.0 - st.y) * vec2(n)))", "rows are flipped"),
    # 02: blend_texels (bilinear and Hermite)
    ("02_reconstruction", "half a texel off (no −½)", "vec2 u = st * vec2(n) - 0.5;", "vec2 u = st * vec2(n);",
     "half integers"),
    ("02_reconstruction", "bilinear α and β swapped", "mix(mix(c00, c10, a.x), mix(c01, c11, a.x), a.y)",
     "mix(mix(c00, c10, a.y), mix(c01, c11, a.y), a.x)", "α and β swapped"),
    ("02_reconstruction", "bilinear weights reversed", "mix(mix(c00, c10, a.x), mix(c01, c11, a.x), a.y)",
     "mix(mix(c11, c01, a.x), mix(c10, c00, a.x), a.y)", "weights are reversed"),
    ("02_reconstruction", "slides' corner weight (frac u, not u − ½) with floor(u − ½)", "vec2 a = u - corner;",
     "vec2 a = fract(u + 0.5);", "from the texel's corner"),
    ("02_reconstruction", "blend not wrapped", WRAPPED, "ivec2 lo = i, hi = i + 1;",
     ("without wrap_texel", "the index is not wrapped")),
    ("02_reconstruction", "blend: the other wrap mode", "st = wrap == WRAP_REPEAT ? fract(st)",
     "wrap = 1 - wrap;\n    st = wrap == WRAP_REPEAT ? fract(st)", "the wrap mode is the wrong one"),
    ("02_reconstruction", "Hermite weights not eased", "if (hermite) a = a * a * (3.0 - 2.0 * a);", "",
     "Hermite eases the bilinear weights"),
    ("02_reconstruction", "Hermite eased the wrong way", "a * a * (3.0 - 2.0 * a)", "a * (2.0 - a)",
     "Hermite eases"),
    ("02_reconstruction", "Hermite sign flipped", "a * a * (3.0 - 2.0 * a)", "a * a * (2.0 * a - 3.0)",
     "not 2α³ − 3α²"),
    ("02_reconstruction", "Hermite eases α only", "if (hermite) a = a * a * (3.0 - 2.0 * a);",
     "if (hermite) a.x = a.x * a.x * (3.0 - 2.0 * a.x);", "only one is eased"),
]
FILE = {"01_mapping": "mapping.glsl", "02_reconstruction": "reconstruction.glsl"}
# Mistakes students make that are not in the judge's list (or only part of one): killed, with a neutral hint (which
# component is wrong, on which inputs, and the right formula), never another mistake's name. (…, None)
ATAN = "atan(p.y, p.x) / (2.0 * PI)"
NEUTRAL_MUTANTS = [
    ("01_mapping", "atan: a half turn added", ATAN, ATAN + " + 0.5", None),
    ("01_mapping", "atan: a quarter turn not moved (x > 0, y < 0)", "u < 0.0 ? u + 1.0 : u",
     "u < -0.25 ? u + 1.0 : u", None),
    ("01_mapping", "atan: moved by the sign of y (−0 on the left)", "u < 0.0 ? u + 1.0 : u",
     "p.y < 0.0 ? u + 1.0 : u", None),
    ("01_mapping", "cylinder u in [0, ½] (acos/π over the circle mirrored)", "float a = acos(c) / (2.0 * PI);",
     "float a = acos(c) / (4.0 * PI);", None),
    ("01_mapping", "sphere v shifted by a quarter", "theta / PI", "theta / PI + 0.25", None),
    ("01_mapping", "planar shifted, not scaled", "return (p.xy + 1.0) * 0.5;", "return p.xy + 0.5;", None),
    ("01_mapping", "tiling: ceil, not floor", "floor(uv * s * size)", "ceil(uv * s * size)", None),
    ("02_reconstruction", "clamp two inside the edge", "clamp(i, ivec2(0), n - 1)", "clamp(i, ivec2(1), n - 2)", None),
    ("02_reconstruction", "nearest over n − 1 texels", "ivec2(floor(st * vec2(n)))", "ivec2(floor(st * vec2(n - 1)))",
     None),
    ("02_reconstruction", "bilinear weights halved", "vec2 a = u - corner;", "vec2 a = 0.5 * (u - corner);", None),
    ("02_reconstruction", "Hermite quadratic (α²)", "a * a * (3.0 - 2.0 * a)", "a * a", None),
    ("02_reconstruction", "blend truncates (int cast)", "vec2 corner = floor(u);", "vec2 corner = trunc(u);", None),
]

# 03_prefiltering's mutants are in tests/prefiltering/test_mutants.py (public tests alone must kill them).
KILLS: dict[str, list[str]] = {}  # assignment → each mutant's kind of hint
ALL = [(a, name, FILE[a], old, new, says) for a, name, old, new, says in MUTANTS + NEUTRAL_MUTANTS]


PUBLIC_KILL = {"01_mapping", "02_reconstruction"}  # their mistakes must show in the shipped tests


def _mutant_files(assignment: str, file: str, old: str, new: str) -> dict[str, str]:
    """The assignment's hook files, `file` mutated (the other hook files: the solution's)."""
    files = {p.name: p.read_text() for p in (SOLUTIONS / assignment).iterdir() if p.suffix in (".glsl", ".py")}
    return {**files, file: files[file].replace(old, new)}


def _groups(assignment: str) -> list[list[str]]:
    """The mutants of `assignment` in submissions of mutants of hooks no test runs together (hook_reach.py)."""
    glsl = (SOLUTIONS / assignment / FILE[assignment]).read_text()
    return hook_reach.groups(assignment, glsl, {name: old for a, name, _, old, _, _ in ALL if a == assignment})


GROUP = {name: group for a in FILE for group in _groups(a) for name in group}


def _graded_alone(graded, name: str) -> list:
    """The outcomes a grading of mutant `name` alone gives: those of the tests that run its hook, in the grading of
    its group (graded caches it: one grading for the group's mutants, where there was one each)."""
    [(assignment, file)] = {(a, f) for a, n, f, *_ in ALL if n in GROUP[name]}
    edits = {n: (old, new) for a, n, _, old, new, _ in ALL if n in GROUP[name]}
    solution = (SOLUTIONS / assignment / file).read_text()
    files = _mutant_files(assignment, file, "", "")
    for old, new in edits.values():
        assert files[file].count(old) >= 1, f"the mutation no longer applies (or two of a group overlap): {old!r}"
        files[file] = files[file].replace(old, new)
    # where the public tests must kill it, only they run (hidden tests could not count)
    r = graded(assignment, files=files, hidden=assignment not in PUBLIC_KILL)
    mutated = {n: hook_reach.hook_of(solution, old) for n, (old, _) in edits.items()}
    return hook_reach.alone(assignment, files[file], mutated, r.outcomes)[name]


@pytest.mark.parametrize("assignment,name,file,old,new,says", ALL, ids=[m[1] for m in ALL])
def test_mutant_is_killed(graded, assignment, name, file, old, new, says):
    assert (SOLUTIONS / assignment / file).read_text().count(old) >= 1, f"the mutation no longer applies: {old!r}"
    outcomes = _graded_alone(graded, name)
    failed = [o for o in outcomes if o.status in ("failed", "error") and not o.hidden]
    assert failed, f"mutant {name!r} survived: every public test passed"
    # a hint names the mistake made or none (benchmarks/hint_precision.py: the table in the READMEs)
    wrong = wrong_names(failed, says)
    assert not wrong, f"mutant {name!r} was told another mistake: {wrong}"
    kind = hint_kind(outcomes, Mutant(assignment, name, says, ()))
    KILLS.setdefault(assignment, []).append(kind)
    if says is None:
        assert kind == "neutral" and any("no known mistake explains" in o.message for o in failed), \
            "\n".join(o.message for o in failed)
    else:  # the judge's name, or a render's message that says it
        assert kind == "named", f"mutant {name!r}: no public test names {says!r}:\n" + \
            "\n".join(o.message for o in failed)


# A mistake on a whole class of valid inputs (issue 8: a quadrant, negative coordinates, one wrap mode, the
# border): the hook's tests keep at most half of their points. (mutant, file, old, new, the hook's tests)
WHOLE_CLASS = [
    ("01_mapping", "atan: a quarter turn not moved (x > 0, y < 0)", "mapping.glsl", "u < 0.0 ? u + 1.0 : u",
     "u < -0.25 ? u + 1.0 : u", ["test_cylinder_uv_atan"]),
    ("01_mapping", "y<0 branch ignored", "mapping.glsl", "p.y >= 0.0 ? a : 1.0 - a", "a",
     ["test_cylinder_uv_circle", "test_cylinder_uv_seam_and_axis", "test_cylinder_uv_large"]),
    ("01_mapping", "tiling: integer % for negatives", "mapping.glsl", TILE,
     "ivec2(floor(uv * s * size)) % n", ["test_tile_index", "test_tile_index_large"]),
    ("02_reconstruction", "clamp missing", "reconstruction.glsl",
     "if (mode == WRAP_CLAMP) return clamp(i, ivec2(0), n - 1);", "", ["test_wrap_texel"]),
    ("02_reconstruction", "blend: clamp repeats", "reconstruction.glsl", "ivec2 i = ivec2(corner);",
     "ivec2 i = ivec2(corner);\n    wrap = WRAP_REPEAT;", ["test_sample_blended[sample_bilinear]"]),
    ("02_reconstruction", "blend not wrapped (the border)", "reconstruction.glsl", WRAPPED,
     "ivec2 lo = i, hi = i + 1;", ["test_sample_blended[sample_hermite]"]),
]


@pytest.mark.parametrize("assignment,name,file,old,new,tests", WHOLE_CLASS, ids=[m[1] for m in WHOLE_CLASS])
def test_whole_class_mistake_loses_half(graded, assignment, name, file, old, new, tests):
    text = (SOLUTIONS / assignment / file).read_text()
    assert text.count(old) >= 1, f"the mutation no longer applies: {old!r}"
    by = graded(assignment, files={file: text.replace(old, new)}).by_name()
    score, points = sum(by[t].score for t in tests), sum(by[t].points for t in tests)
    assert any(by[t].status == "failed" for t in tests)
    assert score <= 0.5 * points, [(t, by[t].score, by[t].points, by[t].message[:300]) for t in tests]


def test_kill_rate_printed():
    """Runs after the mutants (file order): the hints per assignment (named right, neutral, named wrong)."""
    for assignment, kinds in sorted(KILLS.items()):
        print(f"\n{assignment}: {len(kinds)} mutants killed: {kinds.count('named')} named, "
              f"{kinds.count('neutral')} neutral, {kinds.count('wrong')} named wrong")


def _graded_mutant(graded, name: str):
    """The outcomes of the grading test_mutant_is_killed made (graded caches it), by test name: one more worker's
    worth of programs per mutant otherwise, in the session's one GL worker."""
    return {o.nodeid.split("::", 1)[-1]: o for o in _graded_alone(graded, name)}


def test_the_south_sphere_render_sees_the_y_negative_branch(graded):
    """sphere.toml sees mostly y ≥ 0 (the missing branch failed 0.97 % of its pixels, 0.5 % allowed)."""
    by = _graded_mutant(graded, "sphere u without the y<0 branch")
    assert by["test_render_curved[sphere_south]"].status == "failed"


def test_a_render_failure_names_the_hooks_of_its_scene(graded):
    by = _graded_mutant(graded, "planar u and v swapped")
    assert by["test_render_flat[planar]"].status == "failed"
    assert "the scene renders through planar_uv" in by["test_render_flat[planar]"].message
    by = _graded_mutant(graded, "Hermite weights not eased")
    assert "the scene renders through sample_hermite, blend_texels, wrap_texel" in \
        by["test_render_smooth[hermite_repeat]"].message


@pytest.mark.parametrize("assignment", sorted(FILE))
def test_gradescope_names_are_unique(graded, assignment):
    names = [o.name for o in graded(assignment, SOLUTIONS / assignment).outcomes]
    assert len(names) == len(set(names)), sorted(n for n in names if names.count(n) > 1)
