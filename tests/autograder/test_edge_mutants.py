"""Mutants wrong only at an end of 02's contract (issue 18): each loses points in the PUBLIC tests of its hook, in
the input class that holds that end. The hint's name is not asserted here (test_autograder_mutants.py does that for
the usual mistakes): these are about the probes reaching the ends. One submission (the mutants edit different
hooks, and the float mod is exact on the samplers' indices). (01's end, mod(x, n) rounding up to n just below a
multiple of n, is test_autograder_mutants.py's "tiling: modulo before floor".)"""

from __future__ import annotations

import pytest

from framework.hooks import SOLUTIONS

pytestmark = pytest.mark.gl

REPEAT = "    ivec2 k = max(i, -1 - i);\n    vec2 size = vec2(n);\n"  # the solution's repeat branch, to its return
NEAREST = "return texelFetch(tex, wrap_texel(ivec2(floor(st * vec2(n))), n, wrap), 0);"

# assignment: (file, [(name, old, new, the test that must lose points, the class its message must name)])
EDGE_MUTANTS = {
    "02_reconstruction": ("reconstruction.glsl", [
        # "exact for every int": a float modulo is exact below 2²⁴ only
        ("repeat by a float mod", REPEAT, "    return ivec2(mod(vec2(i), vec2(n)));\n    ivec2 k = max(i, -1 - i);\n"
         "    vec2 size = vec2(n);\n", "test_wrap_texel", "|i| ≥ 2²⁴"),
        # the README's "just below 0": fract(st) rounds up to 1, and the texel is w − 1, not 0
        ("nearest by fract(st), n wrapped to 0", NEAREST,
         "return texelFetch(tex, wrap_texel(ivec2(floor((wrap == WRAP_REPEAT ? fract(st) : st) * vec2(n))), n, "
         "wrap), 0);", "test_sample_nearest[repeat]", "st=(-1e-30"),
    ]),
}


@pytest.mark.parametrize("assignment", sorted(EDGE_MUTANTS))
def test_edge_mutants_lose_public_points(graded, assignment):
    file, mutants = EDGE_MUTANTS[assignment]
    text = (SOLUTIONS / assignment / file).read_text()
    for name, old, new, *_ in mutants:
        assert text.count(old) == 1, f"{name}: the mutation no longer applies: {old!r}"
        text = text.replace(old, new)
    by = graded(assignment, files={file: text}, hidden=False).by_name()
    missed = [f"{name}: {test} {by[test].status}, {by[test].score}/{by[test].points}: {by[test].message[:400]}"
              for name, _, _, test, says in mutants
              if not (by[test].score < by[test].points and says in by[test].message)]
    assert not missed, "\n".join(missed)
