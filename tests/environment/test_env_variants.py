"""Every legal implementation keeps its points: correct variants written from the README's contracts (ties broken
z first, as some GPUs do; the major axis by max(); GLSL's own sign(); another point of the sphere map's rim; m from
length(); the reflection written with N·I as a scalar first) get full marks on every 05 test, public and hidden,
probes and renders alike. One submission holds them all (each is a different hook or a different line)."""

from __future__ import annotations

import pytest

from tests.environment.env_support import write_hooks

pytestmark = pytest.mark.gl

CUBE = """    vec3 a = abs(R);
    float face, sc, tc, ma;
    if (a.x >= a.y && a.x >= a.z) {"""
VARIANTS = [
    # ties broken z first, then y, then x (GL leaves the choice to the implementation)
    (CUBE, """    vec3 a = abs(R);
    float face, sc, tc, ma;
    if (a.z >= a.x && a.z >= a.y) {
        ma = a.z;
        face = R.z >= 0.0 ? 4.0 : 5.0;
        sc = R.z >= 0.0 ? R.x : -R.x;
        tc = -R.y;
    } else if (a.y >= a.x) {
        ma = a.y;
        face = R.y >= 0.0 ? 2.0 : 3.0;
        sc = R.x;
        tc = R.y >= 0.0 ? R.z : -R.z;
    } else if (true) {"""),
    ("return vec3(face, 0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0));",
     "return vec3(face, vec2(sc, tc) / (2.0 * ma) + 0.5);"),
    ("if (big == 0.0) return vec2(1.0, 0.5);", "if (big == 0.0) return vec2(0.5, 0.0);"),  # another rim point
    ("float m = 2.0 * big * length(q / big);", "vec3 unit = q / big;\n    float m = (big + big) * sqrt(dot(unit, unit));"),
    ("return I - 2.0 * dot(N, I) * N;", "float d = dot(I, N);\n    return I - (d + d) * N;"),
]


def test_correct_variants_get_full_marks(grade_05, tmp_path):
    result = grade_05(write_hooks(tmp_path / "hooks", VARIANTS))
    bad = [f"{o.nodeid.split('::')[-1]}: {o.message[:400]}" for o in result.outcomes if o.status != "passed"]
    for o in result.outcomes:
        for image in o.images:  # the render rule's margin (autograder/rules.py ENVIRONMENT), pytest -s
            print(f"{image.name}: {image.comparison.summary()}")
    assert not bad, "the variants are correct but lost points:\n" + "\n".join(bad)
    assert result.score == result.max_score
