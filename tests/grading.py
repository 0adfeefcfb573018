"""A fixture factory for the assignments' test folders (grading submissions in one sandbox per test module), and
the judge of a submission of mutants of different hooks (each by the public tests of its own hook's family)."""

from __future__ import annotations

from typing import Callable

import pytest

from benchmarks.hint_precision import wrong_names


def module_grader(assignment: str, name: str):
    """A fixture `name`: name(folder, hidden=True, select=None) → the GradeResult of `assignment`, in one worker per test module
    (each submission's shaders stay compiled in it: llvmpipe's code adds up)."""

    @pytest.fixture(scope="module", name=name)
    def grader(tmp_path_factory):
        from autograder.grade import grade
        from autograder.sandbox import Sandbox

        artifacts = tmp_path_factory.mktemp("artifacts")
        with Sandbox() as sandbox:
            yield lambda folder, hidden=True, select=None: grade(assignment, folder, hidden=hidden, sandbox=sandbox,
                                                                 artifacts=artifacts, select=select)
    return grader


def family_select(tests: tuple[str, ...]) -> str:
    """A -k expression that runs these tests (names, or prefixes of names, with or without parameters) and no
    other family's: a submission of mutants grades only the tests that judge them, the rest would run the
    solution's code."""
    return " or ".join(sorted({t.split("[")[0] for t in tests}))


def judge_mutants(result, names: list[str], tests_of: Callable[[str], tuple[str, ...]],
                  phrase_of: Callable[[str], str], kills: dict[str, bool]) -> list[str]:
    """What is wrong with the hints of a grading of mutants `names` together: each must fail a public test of its
    family (`tests_of(name)`: name prefixes) with a message holding `phrase_of(name)` and name no other mistake.
    Notes each mutant's kill in `kills`."""
    missed = []
    for name in names:
        tests = [o for o in result.outcomes if o.nodeid.split("::")[-1].startswith(tests_of(name))]
        failed = [o for o in tests if o.status in ("failed", "error")]
        phrase = phrase_of(name)
        kills[name] = any(phrase in o.message for o in failed)
        missed += [f"{name!r} was told another mistake: {h}" for h in wrong_names(failed, phrase)]
        if not kills[name]:
            missed.append(f"{name!r}: " + (f"no failing message says {phrase!r}:\n" + "\n".join(o.message[:600] for o in failed)
                                          if failed else "passed every public test of its hook"))
    return missed
