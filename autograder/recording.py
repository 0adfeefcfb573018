"""Record and replay of the oracles' results, so that the public tests run where the oracles are not shipped.

`texgl references` runs an assignment's PUBLIC tests on the solution's hooks with recording on (in a process of
its own, `python -m autograder.recording`, so that the test modules' import-time calls are made and recorded
too): every call through `autograder.oracles.load(name)` is stored, its arguments and its result, in
the assignment folder's `references/expectations.npz` (the calls as a JSON tree, arrays named by their digest
and each stored once, small ones inline), with `expectations.json` beside it, a readable summary (the sources'
digests, the calls per test, the violations). In the student package, where the assignment folders hold no
oracle, `load(name)` returns a replay object whose functions look the result up.

Keys: a call inside a test is that test's (nodeid's) next recorded call of the same function, in call order
(calls the recording made and this run skips, conditional on a failure, are passed over); a call outside a test
(a test module's constants) is keyed by its call site, file and line. The arguments are
checked against the recorded ones within ARG_ULPS units in the last place, element by element: grids made with
np.sin and np.cos differ by an ulp or two between numpy's SIMD code paths (AVX-512 vs AVX2), never by more
than a few ulps after the few operations a grid composes; a bit-exact digest would fail on another CPU.

The contract (autograder/oracles.py) is checked while recording: a call whose arguments hold the submission's
output (the worker's arrays, tainted here), or whose result differs when it is made twice, is a violation,
recorded anyway (so the solution still replays) and listed in the index's "violations"; `texgl references`
prints them. In replay such a call only matches when the student's output equals the solution's.
"""

from __future__ import annotations

import copy
import dataclasses
import functools
import hashlib
import importlib
import importlib.util
import json
import os
import subprocess
import sys
import tempfile
import types
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pytest

from autograder import assignments
from autograder.codec import ARG_ULPS, decode, encode, mismatch
from framework.errors import TexglError

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
SITES = assignments.HERE  # call sites are named relative to it: "<topic>/tests/test_public.py:12"
NPZ, INDEX = "expectations.npz", "expectations.json"
MODE_ENV = "TEXGL_ORACLES"  # "record": set by the recording process; "replay": replay even beside the oracles
# (`TEXGL_ORACLES=replay texgl grade A` grades here as the student package does)
TREE = "_tree"  # the npz member holding the calls' JSON tree (array members are named by digest)
FORMAT = 1
# `--check` on another machine: a grid one ulp away moves an ill-conditioned oracle (acos near ±1) by about
# √ulp ≈ 1.5e-8; a changed formula moves it by far more, and a changed source shows in the digests anyway.
RESULT_TOL = 1e-6


class ReplayError(AssertionError):
    """An oracle call the recordings cannot answer: the test fails with this message."""


# --- where a call is made -----------------------------------------------------------------------------------


@dataclass
class _State:
    nodeid: str | None = None  # the test running now (set by this module's pytest hooks)
    counts: dict[str, int] = field(default_factory=dict)
    outputs: list[np.ndarray] = field(default_factory=list)  # the worker's arrays in this test (recording)


STATE = _State()


@pytest.hookimpl(wrapper=True)
def pytest_runtest_protocol(item, nextitem):
    """Calls inside a test are keyed by its nodeid: `texgl grade` loads this module as a plugin."""
    STATE.nodeid, STATE.counts, STATE.outputs = item.nodeid, {}, []
    try:
        return (yield)
    finally:
        STATE.nodeid, STATE.outputs = None, []


def _site() -> str:
    """file:line of the first frame outside this module and autograder/oracles.py (a test module's constant)."""
    frame = sys._getframe(1)
    while frame is not None and Path(frame.f_code.co_filename).resolve() in (Path(__file__).resolve(),
                                                                                HERE / "oracles.py"):
        frame = frame.f_back
    path = Path(frame.f_code.co_filename).resolve()
    base = next((b for b in (SITES, ROOT) if path.is_relative_to(b)), None)
    return f"{(path.relative_to(base) if base else path).as_posix()}:{frame.f_lineno}"


def _context() -> tuple[str, str | None]:
    """("test", nodeid) inside a test, ("site", file:line) outside one."""
    return ("test", STATE.nodeid) if STATE.nodeid is not None else ("site", _site())


def mode() -> str:
    return os.environ.get(MODE_ENV, "")


# --- recording ------------------------------------------------------------------------------------------


class Tainted(np.ndarray):
    """The worker's output while recording: slices and arithmetic keep the mark, so an oracle call on it shows."""


def taint(obj):
    if isinstance(obj, np.ndarray):
        STATE.outputs.append(obj)
        return obj.view(Tainted)
    if isinstance(obj, (list, tuple)):
        return type(obj)(taint(x) for x in obj)
    if dataclasses.is_dataclass(obj):
        return dataclasses.replace(obj, **{f.name: taint(getattr(obj, f.name)) for f in dataclasses.fields(obj)})
    return obj


def _holds_output(obj) -> bool:
    if isinstance(obj, np.ndarray):
        return isinstance(obj, Tainted) or any(np.may_share_memory(obj, o) for o in STATE.outputs)
    if isinstance(obj, (list, tuple)):
        return any(_holds_output(x) for x in obj)
    if isinstance(obj, dict):
        return any(_holds_output(x) for x in obj.values())
    return False


class TaintingSandbox:
    """The recording run's worker: a Sandbox whose answers (the submission's output) are marked."""

    def __init__(self, sandbox) -> None:
        self._sandbox = sandbox

    def __getattr__(self, name):
        return getattr(self._sandbox, name)

    def probe(self, *args, **kwargs):
        return taint(self._sandbox.probe(*args, **kwargs))

    def call(self, *args, **kwargs):
        return taint(self._sandbox.call(*args, **kwargs))


@dataclass
class Recorder:
    arrays: dict[str, np.ndarray] = field(default_factory=dict)
    tests: dict[str, list] = field(default_factory=dict)
    sites: dict[str, list] = field(default_factory=dict)
    constants: dict[str, Any] = field(default_factory=dict)
    functions: dict[str, list[str]] = field(default_factory=dict)
    violations: list[str] = field(default_factory=list)

    def call(self, qualname: str, fn: Callable, args: tuple, kwargs: dict):
        kind, where = _context()
        who = f"{qualname} in {where}"
        if _holds_output((args, kwargs)):
            self._violation(f"{who}: called on the submission's output (the worker's values); in the student "
                            "package it replays only where the output equals the solution's: compare outputs in "
                            "the judge (autograder/expect.py)")
        enc_args = encode((list(args), kwargs), self.arrays)
        twin = copy.deepcopy((args, kwargs))
        result = fn(*args, **kwargs)
        if isinstance(result, types.GeneratorType):
            result = tuple(result)  # recorded (and returned) as the tuple it unpacks to
        enc = encode(result, self.arrays)
        again = fn(*twin[0], **twin[1])
        again = tuple(again) if isinstance(again, types.GeneratorType) else again
        if mismatch(result, again, rel=0.0) is not None:  # equal values (a NaN's payload may follow alignment)
            self._violation(f"{who}: two calls with the same arguments returned different results: an oracle must "
                            "be a pure function of its arguments")
        entry = {"fn": qualname, "args": enc_args, "result": enc}
        (self.tests if kind == "test" else self.sites).setdefault(where, []).append(entry)
        return result

    def constant(self, qualname: str, value) -> None:
        self.constants[qualname] = encode(value, self.arrays)

    def _violation(self, text: str) -> None:
        if text not in self.violations:
            self.violations.append(text)

    def save(self, folder: Path, assignment: str, submission: Path) -> None:
        """The calls (a JSON tree) and the arrays into the npz, compressed; a readable summary beside it."""
        folder.mkdir(parents=True, exist_ok=True)
        head = {"format": FORMAT, "assignment": assignment, "sources": sources(assignment, submission),
                "violations": self.violations}
        tree = {**head, "tests": self.tests, "sites": self.sites, "constants": self.constants,
                "functions": self.functions}
        blob = json.dumps(tree, sort_keys=True, separators=(",", ":")).encode()
        np.savez_compressed(folder / NPZ, **self.arrays, **{TREE: np.frombuffer(blob, np.uint8)})
        summary = {**head, "calls": {k: _runs([c["fn"] for c in v]) for k, v in {**self.tests, **self.sites}.items()}}
        (folder / INDEX).write_text(json.dumps(summary, indent=1, sort_keys=True, ensure_ascii=False) + "\n")


def _runs(names: list[str]) -> list[str]:
    """["f", "g ×1200"]: consecutive repeats counted, for the readable summary."""
    out: list[list] = []
    for n in names:
        if out and out[-1][0] == n:
            out[-1][1] += 1
        else:
            out.append([n, 1])
    return [n if k == 1 else f"{n} ×{k}" for n, k in out]


def violations(assignment: str) -> list[str]:
    """The contract violations found when the committed recordings of `assignment` were made."""
    summary = assignments.get(assignment).references / INDEX
    return json.loads(summary.read_text())["violations"] if summary.is_file() else []


def read(folder: Path) -> tuple[dict, Any]:
    """(the tree of calls, the npz) of a recording."""
    npz = np.load(folder / NPZ, allow_pickle=False)
    return json.loads(npz[TREE].tobytes()), npz


RECORDER: Recorder | None = None


def door(name: str):
    """What `autograder.oracles.load(name)` returns: the oracle module behind a recording proxy, or a replay."""
    global RECORDER
    if mode() == "replay" or not _has_module(name):
        return Replay(name)
    module = importlib.import_module(assignments.oracle_module(name))
    if mode() == "record":
        if RECORDER is None:
            RECORDER = Recorder()
        RECORDER.functions[name] = sorted(k for k, v in vars(module).items()
                                          if callable(v) and not k.startswith("_") and not isinstance(v, type))
        return Recording(name, module, RECORDER)
    return module


def _has_module(name: str) -> bool:
    try:
        return importlib.util.find_spec(assignments.oracle_module(name)) is not None
    except ModuleNotFoundError:
        return False


class Recording:
    """The oracle module, every call and constant read recorded."""

    def __init__(self, name: str, module: types.ModuleType, recorder: Recorder) -> None:
        self._name, self._module, self._recorder = name, module, recorder

    def __getattr__(self, attr: str):
        if attr.startswith("_"):  # pytest and inspect ask for dunders: the oracles' API is their public names
            raise AttributeError(attr)
        value = getattr(self._module, attr)
        qualname = f"{self._name}.{attr}"
        if callable(value) and not isinstance(value, type):
            @functools.wraps(value)
            def recorded(*args, **kwargs):
                return self._recorder.call(qualname, value, args, kwargs)
            return recorded
        self._recorder.constant(qualname, value)
        return value


# --- replay ---------------------------------------------------------------------------------------------


@dataclass
class Recordings:
    """Every assignment's recordings (its folder's references/), merged (keys are global)."""
    tests: dict[str, list] = field(default_factory=dict)
    sites: dict[str, list] = field(default_factory=dict)
    constants: dict[str, Any] = field(default_factory=dict)
    functions: dict[str, set] = field(default_factory=dict)
    files: dict[str, Any] = field(default_factory=dict)  # digest → the npz holding it
    cache: dict[str, np.ndarray] = field(default_factory=dict)  # an npz member is decompressed at each read

    @classmethod
    def load(cls, folders: list[Path] | None = None) -> "Recordings":
        """The recordings in `folders` (every assignment's references/ by default)."""
        rec = cls()
        folders = [a.references for a in assignments.discover()] if folders is None else folders
        for npz_file in [f / NPZ for f in folders if (f / NPZ).is_file()]:
            data, npz = read(npz_file.parent)
            for key in npz.files:
                rec.files[key] = npz
            for nodeid, calls in data["tests"].items():
                rec.tests[nodeid] = calls
            for site, calls in data["sites"].items():
                rec.sites.setdefault(site, []).extend(calls)
            rec.constants.update(data["constants"])
            for module, names in data["functions"].items():
                rec.functions.setdefault(module, set()).update(names)
        return rec

    def array(self, key: str) -> np.ndarray:
        if key not in self.cache:
            self.cache[key] = self.files[key][key]
        return self.cache[key]


@functools.cache
def recordings() -> Recordings:
    return Recordings.load()


def _stale(where: str) -> str:
    topic = where.split("/", 1)[0]
    name = next((a.name for a in assignments.discover() if a.topic == topic), topic)
    return (f"the recorded expectations (autograder/assignments/{topic}/references/{NPZ}) do not match this test: "
            f"they are out of date (`texgl references {name}` in the instructor's repository), or the test calls the "
            "oracle on your hook's output, which only the instructor's repository can judge: tell your instructor")


class Replay:
    """An oracle module's stand-in where it is not shipped: each call answered from the recordings."""

    def __init__(self, name: str) -> None:
        self._name = name

    def __getattr__(self, attr: str):
        if attr.startswith("_"):
            raise AttributeError(attr)
        qualname = f"{self._name}.{attr}"
        rec = recordings()
        if qualname in rec.constants:
            return decode(rec.constants[qualname], rec.array)
        if attr not in rec.functions.get(self._name, ()):
            raise AttributeError(f"oracle {qualname} was not recorded (autograder/assignments/*/references/{NPZ})")
        return functools.partial(replay_call, qualname)


def replay_call(qualname: str, *args, **kwargs):
    rec = recordings()
    kind, where = _context()
    live = (list(args), kwargs)
    if kind == "test":
        # the next recorded call of this function: a call the recording run made and this run skips (one on the
        # output, made only when a hook fails) is passed over, so the calls after it still replay
        k = STATE.counts.get(where, 0)
        calls = rec.tests.get(where, [])
        j = next((j for j in range(k, len(calls)) if calls[j]["fn"] == qualname), None)
        if j is None:
            raise ReplayError(f"oracle {qualname}: no recording for it after call {k} of {where} "
                              f"({len(calls)} recorded): {_stale(where)}")
        STATE.counts[where] = j + 1
        problem = mismatch(decode(calls[j]["args"], rec.array), live, "argument")
        if problem:
            raise ReplayError(f"oracle {qualname}, call {j + 1} of {where}: {problem} (beyond {ARG_ULPS} ulps): "
                              f"{_stale(where)}")
        return decode(calls[j]["result"], rec.array)
    for entry in rec.sites.get(where, []):  # a site may run more than once (a loop, a re-import)
        if entry["fn"] == qualname and mismatch(decode(entry["args"], rec.array), live) is None:
            return decode(entry["result"], rec.array)
    raise ReplayError(f"oracle {qualname} at {where}: no recording with these arguments: {_stale(where)}")


# --- the recording run ----------------------------------------------------------------------------------


def sources(assignment: str, submission: Path) -> dict[str, str]:
    """Digests of what a recording is made from (in the recording process, after the run): the public tests and
    the grids, every module that holds an oracle (the tests, their helpers), the oracle modules imported, the
    hook files."""
    used = {Path(m.__file__).resolve() for m in list(sys.modules.values())
            if getattr(m, "__file__", None) and (assignments.is_oracle_module(m.__name__)
                                                 or any(isinstance(v, Recording) for v in vars(m).values()))}
    folder = assignments.get(assignment).folder
    files = sorted(used | {folder / "tests" / "test_public.py", folder / "grids.py", HERE / "grids.py"}
                   | {p.resolve() for p in Path(submission).iterdir() if p.suffix in (".glsl", ".py")})
    return {(p.relative_to(ROOT) if p.is_relative_to(ROOT) else p).as_posix():
            hashlib.blake2b(p.read_bytes(), digest_size=16).hexdigest() for p in files if p.is_file()}


def record_here(assignment: str, folder: Path, submission: Path) -> list[str]:
    """In the recording process: grade the public tests on `submission`, save the recordings into `folder`;
    returns the violations. The submission must pass every public test (the recordings would be a failing
    run's otherwise)."""
    from autograder.grade import grade
    from autograder.sandbox import Sandbox

    if mode() != "record":
        raise RuntimeError(f"record_here needs {MODE_ENV}=record before the tests are imported")
    with Sandbox() as sandbox:
        result = grade(assignment, submission, sandbox=TaintingSandbox(sandbox), artifacts=None)
    failed = [o.nodeid for o in result.outcomes if o.status != "passed"]
    if failed or not result.outcomes:
        raise TexglError(f"{submission} fails public tests of {assignment}, so nothing was recorded: "
                         f"{', '.join(failed) or 'no tests ran'}")
    recorder = RECORDER or Recorder()
    recorder.save(folder, assignment, submission)
    return recorder.violations


def record(assignment: str, folder: Path, submission: Path) -> list[str]:
    """Run the recording process; the recordings land in `folder`. Returns the contract violations."""
    env = {**os.environ, MODE_ENV: "record", "PYTHONPATH": os.pathsep.join(
        [str(ROOT)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])}
    r = subprocess.run([sys.executable, "-m", "autograder.recording", assignment, str(folder), str(submission)],
                       cwd=ROOT, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        raise TexglError(f"recording the oracles of {assignment} failed: {(r.stderr or r.stdout).strip()[-2000:]}")
    return json.loads((folder / INDEX).read_text(encoding="utf-8"))["violations"]


def compare(stored: Path, fresh: Path) -> list[str]:
    """Differences between two recordings of one assignment (empty when `stored` is current): the same calls,
    arguments and results within ARG_ULPS ulps (another CPU may differ by an ulp)."""
    if not (stored / NPZ).is_file():
        return [f"{stored / NPZ}: missing: run `texgl references {stored.name}`"]
    problems = []
    (old, old_npz), (new, new_npz) = read(stored), read(fresh)
    arrays = {stored: old_npz, fresh: new_npz}
    if old.get("format") != FORMAT:
        return [f"{stored / NPZ}: format {old.get('format')}, this texgl writes {FORMAT}"]
    changed = sorted(k for k in old["sources"].keys() | new["sources"].keys()
                     if old["sources"].get(k) != new["sources"].get(k))
    if changed:
        problems.append(f"{stored / NPZ}: made from other sources ({', '.join(changed)} changed since)")
    for section in ("tests", "sites"):
        if old[section].keys() != new[section].keys():
            gone = sorted(old[section].keys() - new[section].keys())
            added = sorted(new[section].keys() - old[section].keys())
            problems.append(f"{stored / NPZ}: {section} recorded for {gone[:3]} but not now, {added[:3]} now only")
            continue
        for key, calls in new[section].items():
            was = old[section][key]
            if [c["fn"] for c in was] != [c["fn"] for c in calls]:
                problems.append(f"{stored / NPZ}: {key} calls {[c['fn'] for c in calls]}, recorded "
                                f"{[c['fn'] for c in was]}")
                continue
            for k, (a, b) in enumerate(zip(was, calls)):
                for part in ("args", "result"):
                    tol = {} if part == "args" else {"rel": RESULT_TOL, "atol": RESULT_TOL}
                    m = mismatch(decode(a[part], arrays[stored].__getitem__),
                                 decode(b[part], arrays[fresh].__getitem__), part, **tol)
                    if m:
                        problems.append(f"{stored / NPZ}: {key}, call {k + 1} ({a['fn']}): {m}")
    return problems


def check(assignment: str, submission: Path) -> list[str]:
    """Record afresh into a temporary folder and compare with the committed recordings."""
    with tempfile.TemporaryDirectory(prefix="texgl-recording-") as tmp:
        try:
            record(assignment, Path(tmp), submission)
        except TexglError as error:
            return [str(error)]
        return compare(assignments.get(assignment).references, Path(tmp))


if __name__ == "__main__":  # the module the tests' door uses, not this __main__ copy of it
    from autograder import recording

    recording.record_here(sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3]))
