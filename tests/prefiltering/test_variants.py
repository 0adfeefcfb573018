"""Every legal implementation keeps its points: the correct variants of variants.py (both ends of GL's legal
interval for λ, both nearest-mip roundings, other legal arithmetic) get full marks on every 03 test, public and
hidden, probes and renders alike."""

from __future__ import annotations

import pytest

import variants  # beside this file

pytestmark = pytest.mark.gl


@pytest.mark.parametrize("name", list(variants.VARIANTS))
def test_correct_variant_gets_full_marks(grade_03, tmp_path, name):
    file, edits = variants.VARIANTS[name]
    result = grade_03(variants.write(tmp_path / "hooks", file, edits))
    print(f"{name}: {variants.render_metrics(result)}")  # autograder/rules.py's table (pytest -s)
    bad = [f"{o.nodeid.split('::')[-1]}: {o.message[:400]}" for o in result.outcomes if o.status != "passed"]
    assert not bad, f"{name!r} is correct but lost points:\n" + "\n".join(bad)
    assert result.score == result.max_score
