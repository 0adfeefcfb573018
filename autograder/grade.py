"""One grading run: pytest on the assignment folder's tests/ (autograder/assignments/<topic>/) with the plugin, in this process, the
student's hooks in one sandboxed worker; then the table, results.json, JUnit XML and the HTML report."""

from __future__ import annotations

import io
import time
from contextlib import nullcontext, redirect_stderr, redirect_stdout
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from autograder import assignments
from autograder.isolation import grader
from autograder.plugin import GRADING, Grading, Outcome
from autograder.names import shown
from autograder.sandbox import Sandbox, WorkerError
from autograder.status import Status, of_grading
from autograder.submission import expected_files

STATUS_ORDER = {"error": 0, "failed": 1, "not_implemented": 2, "passed": 3}


class SelectionError(ValueError):
    """A `select` expression (pytest's -k) that matches no test of the assignment, or is not an expression."""


@dataclass
class GradeResult:
    assignment: str
    submission: str
    outcomes: list[Outcome]
    seconds: float
    timings: dict[str, float] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    pytest_exit: int = 0
    isolation: str = ""  # the sandbox level the student's code ran under (autograder.isolation)
    broken: dict[str, str] = field(default_factory=dict)  # "mapping.glsl does not compile" → message (once, at the top)
    status: str = "graded"  # autograder.status: graded, does not compile, empty, not a submission, timed out...
    status_reason: str = ""

    @property
    def score(self) -> float:
        return sum(o.score for o in self.outcomes)

    @property
    def max_score(self) -> float:
        return sum(o.points for o in self.outcomes)

    @property
    def percent(self) -> float:
        return 100.0 * self.score / self.max_score if self.max_score else 0.0

    @property
    def all_passed(self) -> bool:
        return bool(self.outcomes) and all(o.status == "passed" for o in self.outcomes)

    def by_name(self) -> dict[str, Outcome]:
        return {o.nodeid.split("::", 1)[-1]: o for o in self.outcomes}


class _Attach:
    """Registers the run's Grading before the plugin's pytest_configure makes its own."""

    def __init__(self, grading: Grading) -> None:
        self.grading = grading
        self.collected = 0
        self.deselected: list[str] = []  # the names -k left out
        self.collected_at = 0.0

    @pytest.hookimpl(tryfirst=True)
    def pytest_configure(self, config):
        config.stash[GRADING] = self.grading

    def pytest_deselected(self, items):
        self.deselected += [getattr(item, "originalname", item.name) for item in items]

    def pytest_collection_finish(self, session):
        self.collected = len(session.items)  # a result with fewer outcomes is not final (interrupted, crashed)
        self.collected_at = time.perf_counter()  # benchmarks: pytest's own start and collection


def _status(assignment: str, folder: Path | None, sb: Sandbox | None, attach: _Attach, outcomes: list[Outcome],
            code: int, broken: dict[str, str]) -> Status:
    expected = expected_files(assignment)
    sub = sb.submission if sb is not None else None
    present = [f for f in expected if sub is not None and (f in sub.files or f in sub.problems)]
    try:
        entries = (sum(not p.name.startswith(".") for p in folder.iterdir()) if folder is not None and folder.is_dir()
                   else 1)  # a zip, or files given as texts
    except OSError:
        entries = 0
    # a hook file refused at reading (its GLSL as the compiler reads it, its size, its kind) cannot run either
    refused = {f"{name} does not load": message for name, message in (sub.problems.items() if sub else ())
               if name in expected}
    return of_grading(expected, present if sub is not None else expected, entries, attach.collected, len(outcomes),
                      code, [o.message for o in outcomes if o.timed_out], {**broken, **refused})


def grade(assignment: str, submission: Path | None = None, hidden: bool = False, sandbox: Sandbox | None = None,
          artifacts: Path | None = None, files: dict[str, str] | None = None, quiet: bool = True,
          select: str | None = None) -> GradeResult:
    """Grade `submission` (a folder or zip; the assignment's own hooks when None, or `files`: name → text) with the
    public tests, and the hidden ones when `hidden`. `select`, a pytest -k expression over the tests' names, runs
    those alone: a student's check of the hooks at hand, whose score is theirs only (the result's warnings say so)."""
    t0 = time.perf_counter()
    folder = assignments.get(assignment).tests
    hidden_file = folder / "test_hidden.py"
    paths = [str(folder / "test_public.py")] + ([str(hidden_file)] if hidden and hidden_file.is_file() else [])
    own = sandbox is None
    started = sandbox.started if sandbox is not None else 0  # GL workers it had started before this grading
    if own:  # its GL worker starts now, while pytest starts and collects; a Sandbox that cannot be made here is
        try:  # made by the first test instead, which then reports why
            sandbox = Sandbox()
            sandbox.spawn()
        except WorkerError:
            sandbox = None
    grading = Grading(submission, sandbox=sandbox, artifacts=artifacts, files=files)
    # the plugins a grading needs are named: no scan of the installed packages' entry points for others (0.1–0.25 s
    # of a cold grading's start, measured), none of which (xdist, timeout, randomly) a grading uses. Nor pytest's
    # unraisable-exception plugin: its cleanup runs gc.collect() over the whole process, whose cost grows with the
    # caller's heap (a batch worker's, a test session's: 0.65 s a grading beside 1.5 M objects, 0.05 s cold)
    args = [*paths, "-p", "autograder.plugin", "-p", "autograder.recording", "-p", "no:cacheprovider", "--import-mode=importlib",
            "-c", str(assignments.HERE / "pytest.ini"), "--rootdir", str(assignments.HERE), "-q", "--no-header",
            "-p", "no:randomly", "-p", "no:unraisableexception", "--disable-plugin-autoload",
            *(["-k", select] if select is not None else [])]
    buf = io.StringIO()
    attach = _Attach(grading)
    with grader.bounded(), (redirect_stdout(buf) if quiet else nullcontext()), \
            (redirect_stderr(buf) if quiet else nullcontext()):  # pytest says a usage error on stderr
        code = pytest.main(args, plugins=[attach])
    grading.close()
    sb = grading._sandbox
    if own and sandbox is not None:
        sandbox.close()
    if sb is not None and sb.ready:
        if sb.started > started and "waited_s" in sb.ready:  # a worker spawned for it: what the grader waited
            grading.timings.setdefault("start", sb.ready["waited_s"])
            grading.timings["worker_ready"] = sb.ready["start_s"]  # spawned to ready: bwrap, Python, imports, context
        grading.timings.setdefault("worker_import", sb.ready.get("import_s", 0.0))
        grading.timings.setdefault("worker_context", sb.ready.get("context_s", 0.0))
        grading.timings["compile"] = sb.compile_s
        for kind, kb in sb.peak_kb.items():  # MB, the workers' own account (benchmarks)
            grading.timings[f"{kind}_worker_mb"] = kb / 1024
    if attach.collected_at:
        grading.timings["collect"] = attach.collected_at - t0
    outcomes = sorted(grading.outcomes.values(), key=lambda o: o.nodeid)
    if select is not None and not outcomes and code == pytest.ExitCode.NO_TESTS_COLLECTED:
        raise SelectionError(f"{select!r} matches no test of {assignment}; its tests: "
                             f"{', '.join(dict.fromkeys(attach.deselected))}")
    if select is not None and not outcomes and code == pytest.ExitCode.USAGE_ERROR:  # pytest's words, on stderr
        said = [line for line in buf.getvalue().splitlines() if "-k" in line]
        raise SelectionError(said[-1].removeprefix("ERROR: ") if said else f"{select!r} is not a pytest -k expression")
    if code not in (0, 1) and not outcomes:  # collection or usage error: show pytest's words
        raise RuntimeError(f"pytest could not run the tests of {assignment} (exit {code}):\n{buf.getvalue()[-3000:]}")
    warnings = list(sb.warnings) if sb else []
    if select is not None:
        warnings.append(f"-k {select!r}: {attach.collected} of {attach.collected + len(attach.deselected)} tests ran; the "
                        "score is theirs alone, not the grade")
    if sb is not None and sb.submission is not None:
        warnings += [f"submission: {note}" for note in sb.submission.notes]
    if hidden and not hidden_file.is_file():  # the student package ships the public tests only
        warnings.append(f"no hidden tests for {assignment} here ({hidden_file.name} is not shipped to students): "
                        "the public tests only")
    folder = None if files is not None else grading.submission_for(assignment)
    status = _status(assignment, folder, sb, attach, outcomes, int(code), grading.broken)
    return GradeResult(assignment, shown(str(grading.submission_for(assignment))), outcomes,
                       time.perf_counter() - t0, dict(grading.timings), warnings, int(code), sb.level if sb else "",
                       dict(grading.broken), status.status, status.reason)


def table(result: GradeResult) -> str:
    label = {"passed": "passed", "failed": "FAILED", "not_implemented": "not implemented", "error": "ERROR"}
    rows = [f"{title}:\n{message}\n" for title, message in result.broken.items()]
    rows.append(f"{'test':62} {'status':16} {'score':>9}")
    for o in result.outcomes:
        name = o.nodeid.split("::", 1)[-1] + (" (hidden)" if o.hidden else "")
        rows.append(f"{name[:62]:62} {label[o.status]:16} {o.score:4.3g}/{o.points:<4g}")
    rows.append(f"{result.assignment}: {result.score:.4g} / {result.max_score:g} ({result.percent:.1f} %) "
                f"for {result.submission} in {result.seconds:.2f} s (isolation: {result.isolation or 'not started'})")
    rows.append(f"status: {result.status}" + (f" ({result.status_reason})" if result.status_reason else ""))
    for w in result.warnings:
        rows.append(f"warning: {w}")
    failed = [o for o in result.outcomes if o.status in ("failed", "error")]
    for o in failed:
        rows.append(f"\n{o.nodeid.split('::', 1)[-1]}: {o.message}")
    return "\n".join(rows)
