"""The READMEs a student receives (every .md file `texgl package-student` ships: the handouts, the package's own
README from framework/student_readme/, framework/'s notes) point at nothing the student does not have."""

from __future__ import annotations

import re

import pytest

from framework import student_package
from framework.hooks import ROOT

# what the package leaves out, or what does not run there, and how a README would point at it
ABSENT = {
    "an oracle's file (an assignment folder's oracle*.py)": r"\boracle(?:_\w+)?\.py\b",
    "an instructors' command": r"texgl (?:stress|bench|handout|references|gradescope|package-student|grade-batch)\b",
    "a folder the package leaves out": r"(?<![\w/.])(?:solutions|tests|benchmarks|docs)/",
    "an issue number": r"(?i)\b(?:issues?|tickets?) (?:#|n° ?)?\d+",
    "the hidden tests' contents": r"(?i)\b(?:hidden|cachée?s?) ?:",
    "the references' internals": r"manifest\.json|probes\.npz|RENDER_CODE",
}


def _shipped_readmes() -> dict[str, str]:
    shipped = {rel: src for rel, src in student_package.plan().items() if rel.endswith(".md")}
    sources = {f"solutions/{p.parent.name}/{p.name}": p for p in ROOT.glob("solutions/*/README*.md")}
    return {rel: src.read_text() for rel, src in {**shipped, **sources}.items()}


def absent_references(text: str) -> list[str]:
    """'line N: what (the words)' for each reference to something a student does not have."""
    found = []
    for number, line in enumerate(text.splitlines(), 1):
        for what, pattern in ABSENT.items():
            found += [f"line {number}: {what} ({m.group(0)!r})" for m in re.finditer(pattern, line)]
    return found


@pytest.mark.parametrize("line, what", [
    ("compared with `autograder/assignments/mapping/oracle.py`", "oracle"), ("prefiltering/oracle_sat.py", "oracle"),
    ("measured by `texgl stress --hook x`", "command"),
    ("see `tests/stress/`", "folder"), ("before issue 12's fixes", "issue"), ("radii ½ (hidden: 0.6 to 3.5)", "hidden"),
    ("avant les corrections de l'issue 12", "issue"), ("(cachés : 1×1×1)", "hidden"), ("probes.npz", "internals"),
])
def test_the_check_catches_each_kind(line, what):
    assert absent_references(line), line


def test_the_check_passes_what_students_have():
    allowed = ("`framework/oracles/expect.py` accepts", "autograder/assignments/mapping/tests/test_public.py",
               "autograder/assignments/mapping/checks.py", "`autograder/oracles.py` replays",
               "texgl render sphere --compare", "your final grade also counts hidden tests, which are not here",
               "assignments/01_mapping/", "scenes/01_mapping/sphere.toml", "the float64 oracle")
    assert [absent_references(line) for line in allowed] == [[]] * len(allowed)


def test_shipped_readmes_point_at_nothing_the_student_lacks():
    readmes = _shipped_readmes()
    assert {"README.md", "README.fr.md", "assignments/01_mapping/README.md", "solutions/07_solid/README.fr.md"} <= set(readmes)
    found = {rel: hits for rel, text in readmes.items() if (hits := absent_references(text))}
    assert not found, f"move these to docs/ or say them in the student's terms: {found}"
