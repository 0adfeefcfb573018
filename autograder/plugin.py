"""The autograder's pytest plugin: markers, fixtures, and one outcome per test for the reports.

Load it with `-p autograder.plugin` (`texgl grade` does). Tests live in `autograder/assignments/<topic>/tests/`:

    @pytest.mark.points(2)
    @pytest.mark.partial_credit            # by input class, at most half while one fails (autograder/credit.py)
    def test_seam(probe, expect):
        p = ...
        expect("cylinder_uv", expect_cylinder_uv(p), probe("cylinder_uv", p), {"p": p},
               hints=[(p[:, 1] < 0, "the y < 0 branch")])

    @pytest.mark.points(3)
    def test_render(render, compare_images):
        compare_images("cylinder", render("cylinder"), RULE)

Markers: points(n) (default 1), visibility("visible"|"hidden"|"after_due_date"|"after_published"), hidden
(a hidden test: not shipped to students; Gradescope visibility "after_published" unless visibility says
otherwise), partial_credit. Fixtures: submission, probe, call (numpy hooks), render, compare_images, expect.
Statuses: passed, failed, not_implemented (a stub ran), error (the worker crashed or timed out: failed too).
"""

from __future__ import annotations

import contextlib
import time
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest

from autograder import assignments
from autograder.compare import Comparison, Rule, compare
from autograder.credit import partial_credit
from autograder.expect import HookNotImplemented, ImageFailure, ProbeFailure, judge
from autograder.sandbox import HookError, Sandbox, WorkerError, WorkerTimeout
from autograder.scene_hooks import uses_text

ROOT = Path(__file__).resolve().parent.parent
VISIBILITIES = ("visible", "hidden", "after_due_date", "after_published")
DEFAULT_SIZE = (128, 128)


@dataclass
class ImageRecord:
    name: str
    student: np.ndarray
    reference: np.ndarray
    diff: np.ndarray
    comparison: Comparison
    diff_path: str | None = None


@dataclass
class Outcome:
    nodeid: str
    name: str
    assignment: str
    points: float
    visibility: str
    hidden: bool
    partial: bool
    status: str = "passed"  # passed, failed, not_implemented, error
    score: float = 0.0
    message: str = ""
    seconds: float = 0.0
    timed_out: bool = False  # a request or the run went past its deadline (the submission is "timed out")
    images: list[ImageRecord] = field(default_factory=list)
    mistakes: list[str] = field(default_factory=list)  # the known mistakes its hints name (neutral ones: none)


class Grading:
    """One grading run's state: the submission, the worker, the outcomes and where images go."""

    def __init__(self, submission: Path | None = None, sandbox: Sandbox | None = None,
                 artifacts: Path | None = None, files: dict[str, str] | None = None) -> None:
        self.submission = Path(submission) if submission else None
        self.files = files
        self._own_sandbox = sandbox is None
        self._sandbox = sandbox
        self.artifacts = Path(artifacts) if artifacts else None
        self.outcomes: dict[str, Outcome] = {}
        self.timings: dict[str, float] = defaultdict(float)
        self.broken: dict[str, str] = {}  # "mapping.glsl does not compile" → the message, reported once at the top
        self._loaded_for: str | None = None

    def submission_for(self, assignment: str) -> Path:
        return self.submission if self.submission is not None else ROOT / "assignments" / assignment

    def sandbox(self, assignment: str) -> Sandbox:
        if self._sandbox is None:
            self._sandbox = Sandbox()
        if self._loaded_for != assignment:
            if self.files is not None:
                self._sandbox.load(files=self.files)
            else:
                self._sandbox.load(self.submission_for(assignment), assignment=assignment)
            self._loaded_for = assignment
        if self._sandbox.proc is None:
            t = time.perf_counter()
            self._sandbox.start()
            self.timings["start"] += time.perf_counter() - t
        return self._sandbox

    def close(self) -> None:
        if self._own_sandbox and self._sandbox is not None:
            self._sandbox.close()


GRADING = pytest.StashKey[Grading]()
VERDICTS = pytest.StashKey[list]()
IMAGES = pytest.StashKey[list]()


def pytest_addoption(parser: pytest.Parser) -> None:
    g = parser.getgroup("texgl autograder")
    g.addoption("--submission", metavar="DIR|ZIP", help="the hook folder or zip to grade (default assignments/ASSIGNMENT)")
    g.addoption("--artifacts", metavar="DIR", help="where diff images go (default out/grade)")


def pytest_configure(config: pytest.Config) -> None:
    for line in ("points(n): the test's points (default 1)",
                 "visibility(v): Gradescope visibility: visible, hidden, after_due_date, after_published",
                 "hidden: a hidden test (not shipped to students)",
                 "partial_credit: a failing test keeps a share of its points (autograder.credit)"):
        config.addinivalue_line("markers", line)
    if GRADING not in config.stash:
        sub = config.getoption("--submission", None)
        art = config.getoption("--artifacts", None) or "out/grade"
        config.stash[GRADING] = Grading(Path(sub) if sub else None, artifacts=Path(art))


def pytest_unconfigure(config: pytest.Config) -> None:
    if GRADING in config.stash:
        config.stash[GRADING].close()


def assignment_of(item: pytest.Item) -> str:
    path = Path(str(item.path)).resolve()
    found = assignments.of_path(path)
    return found.name if found is not None else path.parent.name


def _marker_value(item: pytest.Item, name: str, default):
    m = item.get_closest_marker(name)
    return m.args[0] if m is not None and m.args else default


def is_hidden(item: pytest.Item) -> bool:
    return item.get_closest_marker("hidden") is not None or Path(str(item.path)).name.startswith("test_hidden")


def _outcome(item: pytest.Item) -> Outcome:
    hidden = is_hidden(item)
    visibility = _marker_value(item, "visibility", "after_published" if hidden else "visible")
    if visibility not in VISIBILITIES:
        raise pytest.UsageError(f"{item.nodeid}: visibility {visibility!r}; allowed: {', '.join(VISIBILITIES)}")
    doc = (getattr(item, "function", None).__doc__ or "").strip().splitlines() if hasattr(item, "function") else []
    name = doc[0] if doc else item.name
    callspec = getattr(item, "callspec", None)
    if callspec is not None:  # one name per parametrised test on Gradescope
        name += f" [{callspec.id}]"
    return Outcome(nodeid=item.nodeid, name=name, assignment=assignment_of(item),
                   points=float(_marker_value(item, "points", 1)), visibility=visibility, hidden=hidden,
                   partial=item.get_closest_marker("partial_credit") is not None)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item: pytest.Item, call: pytest.CallInfo):
    report = yield
    rep = report.get_result()
    grading = item.config.stash.get(GRADING, None)
    if grading is None or rep.when not in ("setup", "call"):
        return
    if rep.when == "setup" and rep.passed:
        return
    out = grading.outcomes.get(item.nodeid) or _outcome(item)
    grading.outcomes[item.nodeid] = out
    out.seconds += rep.duration
    out.images = item.stash.get(IMAGES, [])
    verdicts = item.stash.get(VERDICTS, [])
    exc = call.excinfo.value if call.excinfo is not None else None
    if isinstance(exc, HookNotImplemented):
        out.status, out.score, out.message = "not_implemented", 0.0, str(exc)
        rep.outcome, rep.longrepr = "failed", f"not implemented: {exc}"
        return
    failed_verdicts = [v for v in verdicts if not v.passed]
    if rep.passed and failed_verdicts:  # partial credit: expect() recorded, did not raise
        rep.outcome = "failed"
        rep.longrepr = "\n".join(v.message for v in failed_verdicts)
    if rep.passed:
        out.status, out.score, out.message = "passed", out.points, ""
        return
    out.status = "error" if isinstance(exc, WorkerError) else "failed"
    out.timed_out = isinstance(exc, WorkerTimeout)
    named = [h for v in failed_verdicts for h in v.diagnosis] + list(getattr(exc, "mistakes", ()))
    out.mistakes = list(dict.fromkeys(named))
    if isinstance(exc, (ProbeFailure, ImageFailure, WorkerError, HookError)):
        out.message = str(exc)
    elif exc is not None:
        out.message = f"{type(exc).__name__}: {exc}"
    else:
        out.message = str(rep.longrepr)
    if out.partial and verdicts and not isinstance(exc, (WorkerError, HookError)) and exc is None:
        fraction, summary = partial_credit(verdicts)
        out.score = out.points * fraction
        out.message = summary + "\n" + out.message
    else:
        out.score = 0.0


# fixtures
@pytest.fixture(scope="session")
def grading(request) -> Grading:
    return request.config.stash[GRADING]


@pytest.fixture
def assignment(request) -> str:
    return assignment_of(request.node)


@pytest.fixture
def submission(grading, assignment) -> Path:
    """The hook folder under test."""
    return grading.submission_for(assignment)


BROKEN = {"ShaderError": "does not compile", "HookLoadError": "does not load"}  # a file's error, once at the top


@contextlib.contextmanager
def _worker_call(grading, name: str, where: str, hidden: bool, timing: str = "probe"):
    """A hook run by the worker (a probe, a numpy call, a render), timed under `timing`: a stub
    (NotImplementedError) makes the test "not implemented"; a file that does not compile is recorded once for
    the top of the report, and the test says so, unless a `hidden` test finds it first: what the message holds
    may come from the hidden inputs (a hook can print them into the file it loads next), so it stays in that
    test's own entry; any other HookError names `where`."""
    t = time.perf_counter()
    try:
        yield
    except HookError as error:
        if error.kind == "NotImplementedError":
            raise HookNotImplemented(f"{name}: not implemented ({error})") from None
        if error.kind == "LoopBudgetExceeded":  # llvmpipe would have ended the loop silently: a hang on a GPU
            raise WorkerTimeout(f"{where}: timed out: {error}") from None
        if error.kind in BROKEN and error.file:
            title = f"{error.file} {BROKEN[error.kind]}"
            if hidden and title not in grading.broken:  # not found by a public test: this entry only
                raise HookError(f"{where}: {title}:\n{error}", error.kind, error.file) from None
            grading.broken.setdefault(title, str(error))
            raise HookError(f"{where}: {title} (the message is at the top of the report)",
                            error.kind, error.file) from None
        raise HookError(f"{where}: {error}", error.kind, error.file) from None
    finally:
        grading.timings[timing] += time.perf_counter() - t


@pytest.fixture
def probe(grading, assignment, request):
    """probe(hook, *args, texture=None, mipmaps=False) → Probed(values (N, 4), not_implemented (N,)),
    computed by the worker on the submission's hooks."""

    def run(hook: str, *args, texture=None, mipmaps: bool = False):
        sandbox = grading.sandbox(assignment)  # its start is timed apart
        with _worker_call(grading, hook, hook, is_hidden(request.node)):
            return sandbox.probe(hook, [np.asarray(a) for a in args], texture=texture, mipmaps=mipmaps)

    return run


@pytest.fixture
def call(grading, assignment, request):
    """call(file, function, *arrays, **kwargs) → list of arrays: a numpy hook of the submission, run by the
    worker. A hook that raises NotImplementedError (a stub) makes the test "not implemented"."""

    def run(file: str, function: str, *args, **kwargs):
        sandbox = grading.sandbox(assignment)
        with _worker_call(grading, function, f"{file}:{function}", is_hidden(request.node)):
            return sandbox.call(assignment, file, function, [np.asarray(a) for a in args], **kwargs)

    return run


@pytest.fixture
def render(grading, assignment, request):
    """render(scene, size=(128, 128)) → (H, W, 4) float32 linear: the assignment folder's scenes/<scene>.toml
    rendered with the submission's hooks, by the worker."""

    def run(scene: str, size: tuple[int, int] = DEFAULT_SIZE) -> np.ndarray:
        sandbox = grading.sandbox(assignment)
        with _worker_call(grading, scene, f"render {scene}", is_hidden(request.node), "render"):
            return sandbox.render(assignments.get(assignment).scenes / f"{scene}.toml", size)

    return run


def reference_path(assignment: str, name: str) -> Path:
    return assignments.get(assignment).references / f"{name}.exr"


@pytest.fixture
def compare_images(request, grading, assignment):
    """compare_images(name, student_pixels, rule) → Comparison against the assignment folder's
    references/<name>.exr; writes the diff image; fails (ImageFailure) unless the rule passes; magenta stub pixels make
    the test "not implemented"."""
    from framework.textures.image_file import read_image, write_image

    def run(name: str, student: np.ndarray, rule: Rule) -> Comparison:
        t = time.perf_counter()
        ref_file = reference_path(assignment, name)
        if not ref_file.is_file():
            raise FileNotFoundError(f"no reference image {ref_file}: run `texgl references {assignment}`")
        reference = read_image(ref_file)
        result = compare(student, reference, rule)
        record = ImageRecord(name, student, reference, result.diff, result)
        if grading.artifacts is not None:
            folder = grading.artifacts / assignment
            folder.mkdir(parents=True, exist_ok=True)
            record.diff_path = str(folder / f"{name}_diff.png")
            write_image(Path(record.diff_path), result.diff)
        request.node.stash.setdefault(IMAGES, []).append(record)
        grading.timings["compare"] += time.perf_counter() - t
        uses = uses_text(assignments.get(assignment).scenes / f"{name}.toml")
        if result.sentinel_pixels:
            raise HookNotImplemented(f"{name}: {result.sentinel_pixels} magenta pixels: a hook this scene "
                                     "uses is still a stub" + (f" ({uses})" if uses else ""))
        if not result.passed:
            raise ImageFailure(f"{name}: the render differs from the reference: {result.summary()}"
                               + (f"; {uses}; the probe tests name the mistake" if uses else ""))
        return result

    return run


@pytest.fixture
def expect(request, grading):
    """expect(hook, expectation, probed, inputs, hints=[(mask, text)], default_hint="", classes=None) → Verdict
    (autograder.expect.judge: hints come from the expectation's mistakes first; `classes`, a class name per
    input row, for partial credit by class). Not implemented → HookNotImplemented; a failure raises
    ProbeFailure, except in a partial_credit test, where the verdicts add up and the test fails at the end
    with the share autograder.credit gives it as its score."""
    partial = request.node.get_closest_marker("partial_credit") is not None

    def run(hook, exp, probed, inputs, hints=(), default_hint="", classes=None):
        t = time.perf_counter()
        verdict = judge(hook, exp, probed.values, probed.not_implemented, inputs, list(hints), default_hint,
                        classes)
        grading.timings["compare"] += time.perf_counter() - t
        request.node.stash.setdefault(VERDICTS, []).append(verdict)
        if not verdict.passed and not partial:
            raise ProbeFailure(verdict.message)
        return verdict

    return run
