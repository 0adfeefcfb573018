"""Every legal implementation keeps its points: the correct variants of variants.py (both ends of GL's legal
interval for λ, both nearest-mip roundings, other legal arithmetic) get full marks on every 03 test, public and
hidden, probes and renders alike."""

from __future__ import annotations

import pytest

import variants  # beside this file

pytestmark = pytest.mark.gl


def test_every_variant_is_in_one_group():
    grouped = [name for group in variants.GROUPS for name in group]
    assert sorted(grouped) == sorted(variants.VARIANTS) and len(set(grouped)) == len(grouped)


@pytest.mark.parametrize("group", variants.GROUPS, ids=[" + ".join(g) for g in variants.GROUPS])
def test_correct_variants_get_full_marks(grade_03, tmp_path, group):
    result = grade_03(variants.write(tmp_path / "hooks", *(variants.VARIANTS[name] for name in group)))
    print(f"{group}: {variants.render_metrics(result)}")  # autograder/rules.py's table (pytest -s)
    bad = [f"{o.nodeid.split('::')[-1]}: {o.message[:400]}" for o in result.outcomes if o.status != "passed"]
    assert not bad, f"{' + '.join(group)}: correct, but lost points:\n" + "\n".join(bad)
    assert result.score == result.max_score
