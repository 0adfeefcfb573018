"""The hints' precision on the project's own mutants, per assignment: each mutant (a mistake students make, applied
to a copy of the solution: the mutant suites of tests/) is graded, public tests only, and what the tests of its
hook said is put in one of four kinds:

- named: a hint names its mistake (the judge's name, or a check's message that says the mutant's phrase), and no
  hint the judge named is another mistake;
- neutral: no hint names a mistake (what is wrong and where, and the right formula);
- wrong: the judge named another mistake for it (what this table must keep at 0);
- survived: every test of its hook passed.

A mutant whose mistake is not in the judge's list has no phrase (None, or NEUTRAL in the suites that look for a
phrase in the message): named is impossible, neutral is right.

    .venv/bin/python -m benchmarks.hint_precision [ASSIGNMENT ...]   # the table (a few minutes for all seven)
"""

from __future__ import annotations

import argparse
import importlib
import sys
import tempfile
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable

ROOT = Path(__file__).resolve().parent.parent
KINDS = ("named", "neutral", "wrong", "survived")
NEUTRAL = "no known mistake explains"  # the judge's neutral line: the phrase of a mutant it must not name


@dataclass(frozen=True)
class Mutant:
    assignment: str
    name: str
    says: str | tuple[str, ...] | None  # phrases of the hints that name its mistake (one of them says it: a test of
    # another hook that calls it may name the symptom it sees there); None: not a mistake the judge knows
    tests: tuple[str, ...]  # the names (prefixes) of the tests of its hook; (): every test


@dataclass(frozen=True)
class Suite:
    """One assignment's mutants, graded a group at a time (mutants of different hooks share a submission)."""
    assignment: str
    mutants: dict[str, Mutant]
    groups: list[list[str]]
    write: Callable[[Path, list[str]], Path]  # (folder, mutant names) → the submission's folder


def kind(outcomes, mutant: Mutant, alongside: tuple[Mutant, ...] = ()) -> str:
    """What the tests of the mutant's hook said about it (one of KINDS); `alongside`: the other mutants of its
    submission, whose mistakes its tests may also be told where they share a test."""
    judged = [o for o in outcomes if not mutant.tests or o.nodeid.split("::")[-1].startswith(mutant.tests)]
    failed = [o for o in judged if o.status in ("failed", "error")]
    if not failed:
        return "survived"
    shared = tuple(p for m in alongside if set(m.tests) & set(mutant.tests) for p in _phrases(m.says))
    if wrong_names(failed, _phrases(mutant.says) + shared):
        return "wrong"
    says = _phrases(mutant.says)
    if any(p in h for o in failed for h in o.mistakes for p in says) or \
            any(p in o.message for o in failed for p in says):
        return "named"
    return "neutral"


def _phrases(says: str | tuple[str, ...] | None) -> tuple[str, ...]:
    return () if says is None or says == NEUTRAL else (says,) if isinstance(says, str) else says


def wrong_names(failed: Iterable, says: str | tuple[str, ...] | None) -> list[str]:
    """The mistakes the judge named on these failed outcomes that are not the one made (phrases `says`)."""
    return [h for o in failed for h in o.mistakes if not any(p in h for p in _phrases(says))]


# --- the suites: the mutant tables of tests/, and the edits that make each submission ------------------------------


def _module(path: str):
    """A test module of tests/ by its path (its folder on sys.path: the suites import their helpers beside them)."""
    folder = str(ROOT / Path(path).parent)
    if folder not in sys.path:
        sys.path.insert(0, folder)
    return importlib.import_module(Path(path).stem)


def _files(assignment: str, edits: list[tuple[str, str, str]]) -> dict[str, str]:
    from framework.hooks import SOLUTIONS

    files = {p.name: p.read_text() for p in (SOLUTIONS / assignment).iterdir() if p.suffix in (".glsl", ".py")}
    for file, old, new in edits:
        if old not in files[file]:
            raise ValueError(f"{assignment}/{file}: the mutation no longer applies: {old!r}")
        files[file] = files[file].replace(old, new)
    return files


def _write_files(folder: Path, files: dict[str, str]) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        (folder / name).write_text(text)
    return folder


def suite_01_02(assignment: str) -> Suite:
    m = _module("tests/autograder/test_autograder_mutants.py")
    rows = [r for r in m.MUTANTS + m.NEUTRAL_MUTANTS if r[0] == assignment]
    mutants = {name: Mutant(assignment, name, says, ()) for _, name, _, _, says in rows}
    edits = {name: [(m.FILE[assignment], old, new)] for _, name, old, new, _ in rows}
    return Suite(assignment, mutants, [[n] for n in mutants],  # one per submission: its failures are its own
                 lambda folder, names: _write_files(folder, _files(assignment, [e for n in names for e in edits[n]])))


def suite_03() -> Suite:
    m = _module("tests/prefiltering/test_mutants.py")
    mutants = {n: Mutant("03_prefiltering", n, says, m.FAMILIES[m.family(n)]) for n, (_, _, says) in m.MUTANTS.items()}
    return Suite("03_prefiltering", mutants, m.groups(), lambda folder, names: _write_files(
        folder, {file: m.variants.apply(file, changes) for file, changes in m.combined(names).items()}))


def suite_04() -> Suite:
    m = _module("tests/bump/test_bump_mutants.py")
    mutants = {n: Mutant("04_bump", n, says, (tests,)) for n, (_, _, says, tests) in m.MUTANTS.items()}

    def write(folder: Path, names: list[str]) -> Path:
        edits: dict[str, list[tuple[str, str]]] = {}
        for name in names:
            edits.setdefault(m.MUTANTS[name][0], []).extend(m.MUTANTS[name][1])
        return m.variants.write(folder, edits)
    return Suite("04_bump", mutants, m.groups(), write)


def suite_05() -> Suite:
    m = _module("tests/environment/test_env_mutants.py")
    mutants = {n: Mutant("05_environment", n, says, m.FAMILIES[family]) for n, (family, _, says) in m.MUTANTS.items()}
    return Suite("05_environment", mutants, m.GROUPS, lambda folder, names: m.write_hooks(
        folder, [e for n in names for e in m.MUTANTS[n][1]]))


def suite_06() -> Suite:
    v = _module("tests/antialiasing/aa_variants.py")
    mutants = {n: Mutant("06_antialiasing", n, says, v.FAMILIES[v.family(n)]) for n, (_, _, says) in v.MUTANTS.items()}
    return Suite("06_antialiasing", mutants, v.groups(v.MUTANTS),
                 lambda folder, names: v.write(folder, v.edits_of(v.MUTANTS, names)))


def suite_07() -> Suite:
    m = _module("tests/solid/test_solid_mutants.py")
    mutants = {n: Mutant("07_solid", n, says, tests) for n, (_, tests, says) in m.MUTANTS.items()}
    return Suite("07_solid", mutants, m.GROUPS, lambda folder, names: m.edited(
        folder, [e for n in names for e in m.MUTANTS[n][0]]))


SUITES: dict[str, Callable[[], Suite]] = {
    "01_mapping": lambda: suite_01_02("01_mapping"), "02_reconstruction": lambda: suite_01_02("02_reconstruction"),
    "03_prefiltering": suite_03, "04_bump": suite_04, "05_environment": suite_05, "06_antialiasing": suite_06,
    "07_solid": suite_07}


def measure(suite: Suite, sandbox, scratch: Path) -> dict[str, str]:
    """{mutant: kind} for every mutant of the suite, one grading per group."""
    from autograder.grade import grade

    kinds = {}
    for k, names in enumerate(suite.groups):
        folder = suite.write(scratch / f"{suite.assignment}_{k}", names)
        result = grade(suite.assignment, folder, hidden=False, sandbox=sandbox, artifacts=scratch / "artifacts")
        kinds.update({n: kind(result.outcomes, suite.mutants[n], tuple(suite.mutants[m] for m in names if m != n))
                      for n in names})
    return kinds


def table(counts: dict[str, Counter]) -> str:
    rows = ["| assignment | mutants | named right | neutral | named wrong | survived |", "|---|---:|---:|---:|---:|---:|"]
    for assignment, c in counts.items():
        rows.append(f"| {assignment} | {sum(c.values())} | {c['named']} | {c['neutral']} | {c['wrong']} | "
                    f"{c['survived']} |")
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("assignments", nargs="*", metavar="ASSIGNMENT", help=f"default: all ({', '.join(SUITES)})")
    parser.add_argument("--verbose", action="store_true", help="each mutant's kind")
    args = parser.parse_args(argv)
    unknown = [a for a in args.assignments if a not in SUITES]
    if unknown:
        parser.error(f"no mutant suite for {', '.join(unknown)}; allowed: {', '.join(SUITES)}")
    from autograder.sandbox import Sandbox

    counts: dict[str, Counter] = {}
    with Sandbox() as sandbox, tempfile.TemporaryDirectory(prefix="texgl-hints-") as tmp:
        for assignment in args.assignments or list(SUITES):
            kinds = measure(SUITES[assignment](), sandbox, Path(tmp))
            counts[assignment] = Counter(kinds.values())
            if args.verbose:
                for name, k in kinds.items():
                    print(f"{assignment}: {k:8} {name}", file=sys.stderr)
    print(table(counts))
    return 1 if any(c["wrong"] for c in counts.values()) else 0


if __name__ == "__main__":
    sys.exit(main())
