"""The grader on 06_antialiasing: every correct variant at full marks (public and hidden); every mutant loses
points in the PUBLIC tests of its hook, with a message naming its mistake. The kill rate is printed (pytest -s)."""

from __future__ import annotations

import pytest

from tests.grading import family_select, judge_mutants

import aa_variants as v  # beside this file

pytestmark = pytest.mark.gl


def test_solution_full_and_stubs_zero(grade_06):
    from framework.hooks import ASSIGNMENTS

    full = grade_06(v.SOLUTION_DIR)
    assert full.score == full.max_score, [o.message[:300] for o in full.outcomes if o.status != "passed"]
    stubs = grade_06(ASSIGNMENTS / "06_antialiasing", hidden=False)
    assert stubs.score == 0
    assert {o.status for o in stubs.outcomes} == {"not_implemented"}


def test_the_variant_groups_hold_every_variant_once():
    assert sorted(n for g in v.VARIANT_GROUPS for n in g) == sorted(v.VARIANTS)


@pytest.mark.parametrize("names", v.VARIANT_GROUPS, ids=lambda names: " + ".join(names))
def test_correct_variants_get_full_marks(grade_06, tmp_path, names):
    result = grade_06(v.write(tmp_path / "hooks", v.edits_of(v.VARIANTS, names)))
    bad = [f"{o.nodeid.split('::')[-1]}: {o.message[:400]}" for o in result.outcomes if o.status != "passed"]
    assert not bad, f"{names!r} are correct but lost points:\n" + "\n".join(bad)


KILLS: dict[str, bool] = {}


@pytest.mark.parametrize("names", v.groups(v.MUTANTS), ids=lambda names: " + ".join(names))
def test_mutants_lose_public_points_with_their_hints(grade_06, tmp_path, names):
    result = grade_06(v.write(tmp_path / "hooks", v.edits_of(v.MUTANTS, names)), hidden=False,
                      select=family_select(sum((v.FAMILIES[v.family(n)] for n in names), ())))
    missed = judge_mutants(result, names, lambda n: v.FAMILIES[v.family(n)], lambda n: v.MUTANTS[n][2], KILLS)
    assert not missed, "\n".join(missed)


def test_kill_rate_printed():
    """Runs after the mutants (file order)."""
    print(f"\n06_antialiasing public kill rate: {sum(KILLS.values())}/{len(KILLS)}")
