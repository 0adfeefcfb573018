"""Mutants of the 05_environment solution, one per usual mistake: each must lose points in the PUBLIC tests of its
hook alone, with a message that names its mistake (the oracle's mistakes, named by the judge). Mutants of different
hooks share a submission (a probe calls one hook): sample_cube calls cube_face_uv, so the lookup's mutant goes with
no cube mutant (two swaps cancel where they meet, and neither mistake would then explain the lookup's rows). Each
submission's score and render metrics are printed (pytest -s). A mutant the judge does not know gets a neutral hint;
none is told another mistake (two of one hook in a submission may be told each other's)."""

from __future__ import annotations

import pytest

from benchmarks.hint_precision import NEUTRAL, wrong_names

from tests.environment.env_support import write_hooks

pytestmark = pytest.mark.gl

REFLECT = "return I - 2.0 * dot(N, I) * N;"
PLUS_Y = "sc = R.x;\n        tc = R.y >= 0.0 ? R.z : -R.z;"
Q = "vec3 q = vec3(R.xy, R.z + 1.0);"

# name: (family, [(text in the solution, its mutant)], a phrase the failing message must contain)
MUTANTS: dict[str, tuple[str, list[tuple[str, str]], str]] = {
    "reflecting −I": ("reflect", [(REFLECT, "return -I - 2.0 * dot(N, -I) * N;")], "reflecting −I"),
    "reflection without the factor 2": ("reflect", [(REFLECT, "return I - dot(N, I) * N;")], "factor 2 is missing"),
    "reflection with the sign of the normal term flipped": ("reflect", [(REFLECT, "return I + 2.0 * dot(N, I) * N;")],
                                                            "sign of the normal term"),
    "reflection along I instead of N": ("reflect", [(REFLECT, "return I - 2.0 * dot(N, I) * I;")],
                                        NEUTRAL),  # not in the judge's list: a neutral hint
    "faces in the wrong order": ("cube", [("face = R.x >= 0.0 ? 0.0 : 1.0;", "face = R.x >= 0.0 ? 1.0 : 0.0;")],
                                 "faces in the wrong order"),
    "s and t swapped on the ±Y faces": ("cube", [(PLUS_Y, "tc = R.x;\n        sc = R.y >= 0.0 ? R.z : -R.z;")],
                                        "s and t swapped on the "),  # one branch for both: two mistakes named
    "ties falling through strict >": ("cube", [("if (a.x >= a.y && a.x >= a.z) {", "if (a.x > a.y && a.x > a.z) {"),
                                                ("} else if (a.y >= a.z) {", "} else if (a.y > a.x && a.y > a.z) {")],
                                      "a tie fell through"),
    "lookup: s and t swapped": ("lookup", [("return texgl_cube_face(faces, int(f.x), f.yz);",
                                          "return texgl_cube_face(faces, int(f.x), f.zy);")],
                                "s and t swapped in the lookup"),
    "sphere map: m without the + 1": ("sphere", [(Q, "vec3 q = R;")],
                                      "m without the + 1"),
    "sphere map: the singularity not guarded": ("sphere", [("if (big == 0.0) return vec2(1.0, 0.5);", "")],
                                                NEUTRAL),  # NaN where a rim point is asked: no known formula explains it
    # wrong only at an end of the contract (issue 18): the class holding that end is named
    "reflect: I normalised, its length put back": ("reflect", [(REFLECT, "float l = length(I);\n    vec3 J = I / l;\n"
                                                              "    return l * (J - 2.0 * dot(N, J) * N);")],
                                                  "|I| of 1e-30 or 1e30"),
    "cube: |m_a| + 1e-30 against a division by 0": (
        "cube", [("return vec3(face, 0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0));",
                  "ma += 1e-30;\n    return vec3(face, 0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0));")],
        "|R| ≤ 1e-20"),
    "sphere map: the centre, not a rim point, at m = 0": ("sphere", [("if (big == 0.0) return vec2(1.0, 0.5);",
                                                                     "if (big == 0.0) return vec2(0.5);")],
                                                         "back, near the rim"),
}
# Which public tests judge a mutant: those of the hooks it breaks (autograder/assignments/environment/tests's names).
FAMILIES = {"reflect": ("test_reflect_dir",), "cube": ("test_cube_face_uv",), "lookup": ("test_sample_cube",),
            "sphere": ("test_sphere_map_uv",)}
GROUPS = [["reflecting −I", "faces in the wrong order", "sphere map: m without the + 1"],
          ["reflection with the sign of the normal term flipped"],
          ["reflection along I instead of N", "lookup: s and t swapped"],
          ["reflection without the factor 2", "s and t swapped on the ±Y faces", "ties falling through strict >",
           "sphere map: the singularity not guarded"],
          ["reflect: I normalised, its length put back", "cube: |m_a| + 1e-30 against a division by 0",
           "sphere map: the centre, not a rim point, at m = 0"]]


def test_every_mutant_is_in_one_submission():
    assert sorted(n for g in GROUPS for n in g) == sorted(MUTANTS)


@pytest.mark.parametrize("names", GROUPS, ids=lambda names: " + ".join(names))
def test_mutants_lose_public_points_with_their_hints(grade_05, tmp_path, names):
    hooks = write_hooks(tmp_path / "hooks", [edit for name in names for edit in MUTANTS[name][1]])
    result = grade_05(hooks, hidden=False)
    missed = []
    for name in names:
        family, _, phrase = MUTANTS[name]
        failed = [o for o in result.outcomes if o.nodeid.split("::")[-1].startswith(FAMILIES[family])
                  and o.status in ("failed", "error")]
        alike = tuple(MUTANTS[n][2] for n in names if MUTANTS[n][0] == family)  # the group's mutants of this hook
        missed += [f"{name!r} was told another mistake: {h}" for h in wrong_names(failed, alike)]
        if not any(phrase in o.message for o in failed):
            missed.append(f"{name!r}: " + (f"no failing message says {phrase!r}:\n" + "\n".join(o.message[:600]
                                                                                               for o in failed)
                                          if failed else "passed every public test of its hook"))
    print(f"{' + '.join(names)}: {result.score}/{result.max_score}")  # pytest -s, with the renders' metrics
    for o in result.outcomes:
        for image in o.images:
            print(f"  {image.name}: {image.comparison.summary()}")
    assert result.score < result.max_score
    assert not missed, "\n".join(missed)

