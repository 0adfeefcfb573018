"""Mutants of the 07_solid solution, one per usual mistake: each must lose points in the PUBLIC tests of its hook,
with a message that names its mistake. Mutants of different hooks share a submission (a probe calls one hook)."""

from __future__ import annotations

import pytest

from benchmarks.hint_precision import NEUTRAL, wrong_names

from solid_files import edited  # beside this file

pytestmark = pytest.mark.gl

FETCH = "sum += w.x * w.y * w.z * texelFetch(tex, j, 0);"
# name: ([(text in the solution, its mutant)], the tests that judge it, a phrase the failing message must contain)
MUTANTS: dict[str, tuple[list[tuple[str, str]], tuple[str, ...], str]] = {
    "turbulence without abs": ([("? abs(texgl_noise(f * p))", "? texgl_noise(f * p)")], ("test_turbulence",),
                               "absolute value is missing"),
    "octaves scaled by 2k instead of 2^k": ([("float f = exp2(float(k));", "float f = max(2.0 * float(k), 1.0);")],
                                            ("test_turbulence",), "not 2k"),
    "texture in world space": ([("return (inverse(model) * vec4(world_pos, 1.0)).xyz;", "return world_pos;")],
                               ("test_object_point", "test_pattern_moves"), "world-space point"),
    "volume indices swapped": ([(FETCH, FETCH.replace("texelFetch(tex, j, 0)", "texelFetch(tex, j.zyx, 0)"))],
                               ("test_sample_volume",), "indices are swapped"),
    "octave limit without the minus": ([("return clamp(-log2(w), 0.0, octaves);", "return clamp(log2(w), 0.0, octaves);")],
                                       ("test_octave_limit",), "−log2 w, not log2 w"),
    "wood around the origin": ([("fract(rings * length(p.xy)", "fract(rings * length(p)")], ("test_procedure[wood]",),
                               "distance to the axis"),
    "marble not remapped": ([("return 0.5 + 0.5 * sin(", "return sin(")], ("test_procedure[marble]",), "[0, 1]"),
    "volume without its z weight": ([(FETCH, FETCH.replace("w.x * w.y * w.z", "w.x * w.y"))], ("test_sample_volume",),
                                    NEUTRAL),  # not in the judge's list: a neutral hint
    "clamped octaves dropped": ([("far * TEXGL_NOISE_ABS_MEAN", "far * 0.0")], ("test_turbulence",), "were dropped"),
    # wrong only at an end of the contract (issue 18): the input class that holds that end is named
    "turbulence capped at 8 octaves": ([("k < TEXGL_MAX_OCTAVES &&", "k < 8 &&")], ("test_turbulence",),
                                       "9 to 16 octaves"),
    "octave limit with w floored at 1e-4": ([("float w = max(length(dpdx), length(dpdy));",
                                              "float w = max(max(length(dpdx), length(dpdy)), 1e-4);")],
                                            ("test_octave_limit",), "up to 16 octaves"),
}
# Submissions: no two mutants of one hook together (both turbulence mutants would meet in test_turbulence), and no
# procedure's mutant with a turbulence one (wood and marble call turbulence: two mistakes in one output).
GROUPS = [["turbulence without abs", "texture in world space", "volume indices swapped", "octave limit without the minus"],
          ["wood around the origin", "marble not remapped"],
          ["octaves scaled by 2k instead of 2^k", "volume without its z weight"], ["clamped octaves dropped"],
          ["turbulence capped at 8 octaves", "octave limit with w floored at 1e-4"]]


def test_groups_cover_every_mutant():
    assert sorted(n for g in GROUPS for n in g) == sorted(MUTANTS)


@pytest.mark.parametrize("names", GROUPS, ids=lambda names: " + ".join(names))
def test_mutants_lose_public_points_with_their_hints(grade_07, tmp_path, names):
    folder = edited(tmp_path / "hooks", [e for n in names for e in MUTANTS[n][0]])
    result = grade_07(folder, hidden=False)
    missed = []
    for name in names:
        _, tests, phrase = MUTANTS[name]
        judged = [o for o in result.outcomes if o.nodeid.split("::")[-1].startswith(tests)]
        failed = [o for o in judged if o.status in ("failed", "error")]
        missed += [f"{name!r} was told another mistake: {h}" for h in wrong_names(failed, phrase)]
        if not any(phrase in o.message for o in failed):
            missed.append(f"{name!r}: " + (f"no failing message says {phrase!r}:\n" + "\n".join(o.message[:600] for o in failed)
                                          if failed else "passed every public test of its hook"))
    assert not missed, "\n".join(missed)
