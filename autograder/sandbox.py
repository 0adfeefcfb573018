"""Runs the student's hooks in boxed worker processes, and checks what comes back.

Two processes, never one: the GL worker (`worker.py`: prober and renderer, no student Python) and the
numpy-hook runner (`pyrunner.py`: numpy and the student's .py file). A render that needs a numpy hook (03's
builders) asks the grader, which has the runner compute it and hands the checked arrays back, so student
Python can neither patch the prober nor rewrite the GLSL hooks the GL worker holds. Each runs in a box
(`autograder.isolation`: bubblewrap, else a fresh UID, else limits only; `level` says which).

One `Sandbox` serves a whole grading run and can serve several submissions, one `load` each: the GL worker
(~0.4 s to start: imports and a GL context) is kept, the numpy runner is started afresh for each submission.
Deadlines: one per request (`request_timeout`) on the pipe in both directions, and one for the whole run
(`run_timeout`, from `load`; TEXGL_RUN_TIMEOUT): after it every request fails at once with the reason.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from autograder.channel import Channel, WorkerError, WorkerTimeout
from autograder.isolation import GRADER_ROOT, IsolationError, choose, close_to_boxes, make_box
from autograder.protocol import ProtocolError, unflatten
from autograder.submission import EXPECTED, Submission, from_files, read_submission
from framework.hookspec import HOOKS, PYTHON_HOOKS

__all__ = ["GRADER_ROOT", "HookError", "Probed", "Sandbox", "WorkerError", "WorkerTimeout"]

START_TIMEOUT = 30.0
REQUEST_TIMEOUT = 20.0  # one probe or one 128² render takes well under a second on llvmpipe
RUN_TIMEOUT = float(os.environ.get("TEXGL_RUN_TIMEOUT", "300"))  # a whole submission: about 10 s when healthy
# the numpy hooks a render may ask for, by file: {"prefilter.py": {"build_mip_pyramid", ...}}
BUILDERS = {f: {name for name, hook in PYTHON_HOOKS.items() if hook.endswith("/" + f)}
            for f in {hook.split("/")[1] for hook in PYTHON_HOOKS.values()}}


MAX_RSS_KB = 1 << 30  # 1 TiB, in KiB: no box's peak is more
REQUEST_LIMIT = 3600.0  # seconds: no request's own account of its time is more (the deadlines are far shorter)


def _count(value, most: int) -> bool:
    """A plain int (not a bool) in [0, most]."""
    return type(value) is int and 0 <= value <= most


class HookError(Exception):
    """The worker ran the request and reports an error in the student's code (a compile error...), or a hook
    file could not be taken from the submission. `file` names the hook file when known."""

    def __init__(self, message: str, kind: str = "", file: str | None = None) -> None:
        super().__init__(message)
        self.kind = kind
        self.file = file


@dataclass
class Probed:
    values: np.ndarray  # (N, 4) float32
    not_implemented: np.ndarray  # (N,) bool


class Sandbox:
    def __init__(self, request_timeout: float = REQUEST_TIMEOUT, run_timeout: float = RUN_TIMEOUT) -> None:
        self.request_timeout = request_timeout
        self.run_timeout = run_timeout
        try:
            self.level, self.warnings = choose()
        except IsolationError as error:
            raise WorkerError(str(error)) from None
        self.ready: dict = {}
        self.started = 0
        self.compile_s = 0.0  # the worker's own account, for benchmarks only (never for verdicts)
        self.submission: Submission | None = None
        self._gl: Channel | None = None
        self._py: Channel | None = None
        self._py_loaded = False
        self._spawned: float | None = None  # when spawn() started a GL worker whose ready message is not read yet
        self._run_end = time.monotonic() + run_timeout
        self.uids: set[int] = set()  # the UIDs its boxes ran as (fresh ones when the grader is root)
        self.peak_kb: dict[str, int] = {}  # each kind of worker's own account of its peak RSS (benchmarks only)
        self.requests: list[tuple[str, float, int]] = []  # (what, the worker's seconds, programs compiled): benchmarks

    # processes
    @property
    def proc(self):
        """The GL worker's process (None when it is not running)."""
        return self._gl.proc if self._gl is not None else None

    def _spawn(self, kind: str) -> Channel:
        box = make_box(self.level, kind)
        if box.uid is not None:
            self.uids.add(box.uid)
        return Channel(box)

    def _ready(self, channel: Channel, kind: str) -> Channel:
        """The worker's ready message, or WorkerError (the channel closed)."""
        deadline = time.monotonic() + START_TIMEOUT
        try:
            ready, _ = channel.receive(deadline, f"the {kind} worker's start", f"{START_TIMEOUT:g} s")
        except WorkerError as error:
            channel.close()
            raise WorkerError(f"the worker did not start ({self.level}): {error}") from None
        if ready.get("ready") is not True:
            channel.close()
            raise WorkerError("the worker did not start: it did not say it was ready")
        if kind == "gl":
            self.ready = {**ready, "level": self.level}
            self.started += 1
        return channel

    def spawn(self) -> None:
        """Start the GL worker's process and return at once: its imports and GL context (0.4–0.9 s) then overlap
        the grader's own start (pytest's imports and collection); the first request waits for it to be ready."""
        if self._gl is not None:
            self._gl.close()
        self._spawned = time.perf_counter()
        self._gl = self._spawn("gl")

    def _await_gl(self) -> None:
        if self._spawned is not None:
            t, self._spawned = self._spawned, None
            waited = time.perf_counter()
            self._gl = self._ready(self._gl, "gl")
            self.ready["start_s"] = time.perf_counter() - t
            self.ready["waited_s"] = time.perf_counter() - waited  # what the grader did not overlap
            if self.submission is not None:
                self._ask(self._gl, self._load_message(), {}, "load")

    def start(self) -> None:
        """(Re)start the GL worker and give it the current submission."""
        self.spawn()
        self._await_gl()

    def _gl_channel(self) -> Channel:
        self._await_gl()
        if self._gl is None or not self._gl.alive:
            self.start()
        return self._gl

    def _py_channel(self) -> Channel:
        if self._py is None or not self._py.alive:
            if self._py is not None:
                self._py.close()
            self._py = self._ready(self._spawn("py"), "py")
            self._py_loaded = False
        if not self._py_loaded:
            self._ask(self._py, {"op": "load", "files": self.submission.files if self.submission else {}}, {}, "load")
            self._py_loaded = True
        return self._py

    def close(self) -> None:
        for channel in (self._gl, self._py):
            if channel is not None:
                channel.close()
        self._gl = self._py = self._spawned = None

    def __enter__(self) -> "Sandbox":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # messages
    def _deadline(self, what: str) -> tuple[float, str]:
        now = time.monotonic()
        if now >= self._run_end:
            raise WorkerTimeout(f"{what}: not run: the run's deadline of {self.run_timeout:g} s has passed "
                              "(hooks that hang?)")
        if now + self.request_timeout <= self._run_end:
            return now + self.request_timeout, f"{self.request_timeout:g} s"
        return self._run_end, f"the run's deadline of {self.run_timeout:g} s"

    def _ask(self, channel: Channel, header: dict, arrays: dict, what: str) -> tuple[dict, dict[str, np.ndarray]]:
        deadline, limit = self._deadline(what)
        channel.send(header, arrays, deadline, what)
        while True:
            answer, out = channel.receive(deadline, what, limit)
            if channel is self._gl and answer.get("need") == "call":  # a render needs a numpy hook
                channel.send(*self._forward(answer, out), deadline, what)
                continue
            break
        self._account(channel.box.kind, answer, what)
        if answer.get("ok") is not True:
            file = answer.get("file")
            file = file if isinstance(file, str) and 0 < len(file) <= 100 and "/" not in file else None  # a name
            raise HookError(str(answer.get("error", "unknown error"))[:4000], str(answer.get("kind", ""))[:100], file)
        return answer, out

    def _account(self, kind: str, answer: dict, what: str) -> None:
        """The worker's own figures (benchmarks only), taken only where they are plausible: a box controls
        every byte of its answer, and a forged 10**400 would crash the arithmetic made with it."""
        kb, compiled, seconds = answer.get("maxrss_kb"), answer.get("compiled"), answer.get("seconds")
        if _count(kb, MAX_RSS_KB):
            self.peak_kb[kind] = max(self.peak_kb.get(kind, 0), kb)
        if isinstance(seconds, float) and 0 <= seconds <= REQUEST_LIMIT:
            programs = compiled if _count(compiled, 1 << 20) else 0
            self.requests.append((what, seconds, programs))
            if programs > 0:
                self.compile_s += seconds  # requests that compiled a program: compile + first draw

    def _forward(self, need: dict, arrays: dict) -> tuple[dict, dict]:
        """The GL worker's request for a numpy hook, run by the numpy runner; the answer it gets back."""
        file, function, nargs = need.get("file"), need.get("function"), need.get("nargs")
        if not isinstance(file, str) or function not in BUILDERS.get(file, ()) or not _count(nargs, 4):
            return {"ok": False, "error": "the grader runs only the assignment's numpy hooks"}, {}
        try:
            meta, out = self._call_raw(file, function, [arrays.get(f"arg{k}") for k in range(nargs)], {})
        except HookError as error:
            return {"ok": False, "error": str(error), "kind": error.kind}, {}
        except WorkerError as error:
            return {"ok": False, "error": f"{file}:{function}: {error}", "kind": "WorkerError"}, {}
        return {"ok": True, **meta}, out

    # requests
    def load(self, folder: Path | None = None, files: dict[str, str] | None = None,
             assignment: str | None = None) -> None:
        """Give the workers a submission: the hook files of a folder or zip (read by `submission.read_submission`,
        for `assignment` when known), or the files themselves. A new submission is a new run: its deadline starts
        now, and a fresh numpy runner."""
        if files is None:
            close_to_boxes(self.level, Path(folder))  # at uid-fallback, no box reads it but through the grader
        self.submission = from_files(files) if files is not None else read_submission(Path(folder), assignment)
        self._run_end = time.monotonic() + self.run_timeout
        if self._py is not None:
            self._py.close()
            self._py = None
        if self._gl is not None and self._spawned is None and self._gl.alive:  # a spawned one gets it once ready
            self._ask(self._gl, self._load_message(), {}, "load")

    def _load_message(self) -> dict:
        sub = self.submission
        return {"op": "load", "files": sub.files,
                "problems": {name: sub.reason(name) for name in EXPECTED if name not in sub.files}}

    def _refuse(self, file: str) -> None:
        reason = self.submission.reason(file) if self.submission is not None else f"{file}: no submission loaded"
        if reason:
            raise HookError(reason, "SubmissionProblem", file)

    def probe(self, hook: str, args: list[np.ndarray], texture: np.ndarray | None = None,
              mipmaps: bool = False) -> Probed:
        self._refuse(HOOKS[hook].file)
        n = len(args[0])
        arrays = {f"arg{k}": np.asarray(a, dtype=np.float32) for k, a in enumerate(args)}
        if texture is not None:  # an integer texture (03's uint64 summed-area table) keeps its type: the prober
            texture = np.asarray(texture)  # uploads it as two RGBA32UI textures, u_probe_sat_lo / u_probe_sat_hi
            arrays["texture"] = texture if texture.dtype.kind in "iu" else texture.astype(np.float32)
        _, out = self._ask(self._gl_channel(), {"op": "probe", "hook": hook, "nargs": len(args), "mipmaps": mipmaps},
                           arrays, f"probe {hook}")
        values, flags = out.get("values"), out.get("not_implemented")
        if (not isinstance(values, np.ndarray) or values.shape != (n, 4) or values.dtype != np.float32
                or not isinstance(flags, np.ndarray) or flags.shape != (n,) or flags.dtype != np.bool_):
            raise WorkerError(f"probe {hook}: the worker's arrays have the wrong shape or type")
        return Probed(values, flags)

    def _call_raw(self, file: str, function: str, args: list, kwargs: dict) -> tuple[dict, dict[str, np.ndarray]]:
        self._refuse(file)
        arrays = {f"arg{k}": np.asarray(a) for k, a in enumerate(args)}
        answer, out = self._ask(self._py_channel(), {"op": "call", "file": file, "function": function,
                                                     "nargs": len(args), "kwargs": kwargs}, arrays, f"{file}:{function}")
        meta = {k: answer.get(k) for k in ("shape", "count", "rows") if k in answer}
        try:
            unflatten(meta, out)
        except ProtocolError as error:
            raise WorkerError(f"{file}:{function}: the worker's answer is malformed ({error})") from None
        return meta, out

    def call(self, assignment: str, file: str, function: str, args: list[np.ndarray], **kwargs) -> list:
        """A numpy hook (`function` in the submission's `file`) on arrays, run by the numpy runner: its array
        results, as a list; a list of lists (build_rip_map's table) as a list of lists of arrays. Only plain
        numeric arrays come back (protocol.py checks them): the caller checks shapes against its oracle."""
        meta, out = self._call_raw(file, function, args, kwargs)
        result = unflatten(meta, out)
        return [result] if meta["shape"] == "array" else list(result)

    def render(self, scene: Path, size: tuple[int, int]) -> np.ndarray:
        path = Path(scene).resolve()
        try:
            rel = path.relative_to(GRADER_ROOT)
        except ValueError:
            raise WorkerError(f"render {path}: the worker renders the grader's scenes only") from None
        _, out = self._ask(self._gl_channel(), {"op": "render", "scene": str(rel), "size": list(size)}, {},
                           f"render {path.name}")
        pixels = out.get("pixels")
        w, h = size
        if not isinstance(pixels, np.ndarray) or pixels.shape != (h, w, 4) or pixels.dtype != np.float32:
            raise WorkerError(f"render {path.name}: the worker's image has the wrong shape or type")
        return pixels
