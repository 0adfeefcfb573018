"""Mutants of the 04_bump solution, one per usual mistake: each loses points in the PUBLIC tests of its hook, with
a message that names it (the judge's diagnosis from the oracle's mistakes). The kill rate is printed (pytest -s)."""

from __future__ import annotations

import pytest

from benchmarks.hint_precision import NEUTRAL, wrong_names

import bump_variants as variants  # beside this file

pytestmark = pytest.mark.gl

G, P, D = "bump.glsl", "bump.py", "displace.glsl"
OFFSET = variants.OFFSET
SPACING = "slopes.append((ahead - behind) * (n / 2.0) * float(scale))"

# name: (file, [(text in the solution, its mutant)], a phrase the failing message must contain, the tests it fails)
MUTANTS: dict[str, tuple[str, list[tuple[str, str]], str, str]] = {
    "wrong sign of the v term (the slides')": (G, [(OFFSET, "vec3 offset = d_u * cross(N, P_v) + d_v * cross(N, P_u);")],
                                               "wrong sign of the v term", "test_bump_normal"),
    "N' not normalised": (G, [(variants.RESULT, "    return N + offset / a;")], "not normalised", "test_bump_normal"),
    "tangents from the wrong UV axis": (G, [(OFFSET, "vec3 offset = d_u * cross(N, P_u) + d_v * cross(P_v, N);")],
                                        "wrong UV axis", "test_bump_normal"),
    # |P_u × P_v| by length(): also squares to 0 or ∞ on the contract's 1e-15 and 1e15 frames, a second mistake, so
    # no one known mistake explains its wrong inputs: neutral
    "the frame's handedness ignored": (G, [("float a = dot(cross(P_u, P_v), N);", "float a = length(cross(P_u, P_v));")],
                                       NEUTRAL, "test_bump_normal"),
    "heights differentiated without the texel spacing": (P, [(SPACING, SPACING.replace("(n / 2.0)", "0.5"))],
                                                         "without the texel spacing", "test_height_gradients"),
    "central difference over one texel's spacing": (P, [(SPACING, SPACING.replace("(n / 2.0)", "n"))],
                                                    "over one texel's spacing", "test_height_gradients"),
    # wrong only at the ends of the contract's range (issue 18): normalize() squares 1e-30 to 0 and 1e30 to ∞
    "N' normalised without scaling it first": (G, [(variants.RESULT, "    vec3 n = abs(a) * N + sign(a) * offset;\n"
                                                                     "    return normalize(n);")],
                                               "1e-15 frame", "test_bump_normal"),
    "the border always wrapped": (P, [("if int(wrap) == WRAP_REPEAT:", "if True:")], "the border wrapped as",
                                  "test_height_gradients"),
    "displaced inwards": (D, [("return p + d * n;", "return p - d * n;")], "inwards", "test_displace"),
    "displaced by half the height": (D, [("return p + d * n;", "return p + 0.5 * d * n;")], NEUTRAL, "test_displace"),
    # (not in the judge's list: a neutral hint)
}


def groups() -> list[list[str]]:
    """Submissions of at most one mutant per hook file: the k-th mutant of each file in submission k."""
    by_file: dict[str, list[str]] = {}
    for name, (file, *_) in MUTANTS.items():
        by_file.setdefault(file, []).append(name)
    return [[names[k] for names in by_file.values() if k < len(names)] for k in range(max(map(len, by_file.values())))]


KILLS: dict[str, bool] = {}


@pytest.mark.parametrize("names", groups(), ids=lambda names: " + ".join(names))
def test_mutants_lose_public_points_with_their_hints(grade_04, tmp_path, names):
    edits: dict[str, list[tuple[str, str]]] = {}
    for name in names:
        file, changes, *_ = MUTANTS[name]
        edits.setdefault(file, []).extend(changes)
    result = grade_04(variants.write(tmp_path, edits), hidden=False)
    print(f"{' + '.join(names)}: {variants.render_metrics(result)}")
    missed = []
    for name in names:
        _, _, phrase, tests = MUTANTS[name]
        failed = [o for o in result.outcomes if o.nodeid.split("::")[-1].startswith(tests)
                  and o.status in ("failed", "error")]
        KILLS[name] = any(phrase in o.message for o in failed)
        missed += [f"{name!r} was told another mistake: {h}" for h in wrong_names(failed, phrase)]
        if not KILLS[name]:
            missed.append(f"{name!r}: " + (f"no failing message says {phrase!r}:\n" + "\n".join(o.message[:600] for o in failed)
                                          if failed else f"passed every public {tests}"))
    assert not missed, "\n".join(missed)


def test_kill_rate_printed():
    """Runs after the mutants (file order)."""
    print(f"\n04_bump public kill rate: {sum(KILLS.values())}/{len(KILLS)}")
