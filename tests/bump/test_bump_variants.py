"""Every legal implementation keeps its points: the correct variants of bump_variants.py get full marks on every
04 test, public and hidden, probes and renders alike (one submission holds a variant of each hook file)."""

from __future__ import annotations

import pytest

import bump_variants as variants  # beside this file

pytestmark = pytest.mark.gl


def test_correct_variants_get_full_marks(grade_04, tmp_path):
    edits: dict[str, list[tuple[str, str]]] = {}
    for file, changes in variants.VARIANTS.values():
        edits.setdefault(file, []).extend(changes)
    result = grade_04(variants.write(tmp_path / "hooks", edits))
    print(f"variants: {variants.render_metrics(result)}")
    bad = [f"{o.nodeid.split('::')[-1]}: {o.message[:400]}" for o in result.outcomes if o.status != "passed"]
    assert not bad, f"{', '.join(variants.VARIANTS)} are correct but lost points:\n" + "\n".join(bad)
    assert result.score == result.max_score
