"""Runs the student's hooks in a worker process with limits, and checks what comes back.

One `Sandbox` serves a whole grading run (and can serve several submissions, one `load` each): starting a
process, importing numpy and moderngl and making a GL context cost ~0.4 s, so it is done once, not per test.

Limits: address space (RLIMIT_AS), CPU time, file size, no core dumps, and a wall clock per request after
which the whole process group is killed (llvmpipe ends a runaway shader loop only after 65535 iterations, and
a frame can still take minutes). When the grader runs as root (Gradescope, CI containers) the worker drops to
an unprivileged user (`TEXGL_SANDBOX_USER`, default `nobody`); if that user cannot run the interpreter the
worker stays as the current user and `Sandbox.warnings` says so (`TEXGL_SANDBOX_STRICT=1` makes it an error).
The worker gets the submission's file contents, a fresh folder of its own, no references, no tests.
"""

from __future__ import annotations

import os
import select
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from autograder.protocol import ProtocolError, decode_body, decode_lengths, encode

GRADER_ROOT = Path(__file__).resolve().parent.parent  # the scenes the grader asks the worker to render are here

MEMORY_LIMIT = 1536 << 20  # bytes of address space: llvmpipe + numpy + a 1024² float frame fit in ~400 MB
CPU_LIMIT = 300  # seconds of CPU for the worker's whole life (llvmpipe's threads add up)
FILE_LIMIT = 64 << 20  # the worker writes only its copy of the submission
START_TIMEOUT = 30.0
REQUEST_TIMEOUT = 20.0  # one probe or one 128² render takes well under a second on llvmpipe
SUBMISSION_SUFFIXES = (".glsl", ".py")
MAX_FILE = 1 << 20  # a hook file over 1 MiB is not a hook file


class WorkerError(Exception):
    """The worker crashed, timed out, or answered nonsense. The test that asked fails (not the run)."""


class HookError(Exception):
    """The worker ran the request and reports an error in the student's code (a compile error...)."""

    def __init__(self, message: str, kind: str = "") -> None:
        super().__init__(message)
        self.kind = kind


@dataclass
class Probed:
    values: np.ndarray  # (N, 4) float32
    not_implemented: np.ndarray  # (N,) bool


def submission_files(folder: Path) -> dict[str, str]:
    """The hook files of a submission folder (top level, .glsl and .py, at most 1 MiB each)."""
    files = {}
    for path in sorted(folder.iterdir()):
        if path.is_file() and path.suffix in SUBMISSION_SUFFIXES and not path.name.startswith("."):
            if path.stat().st_size > MAX_FILE:
                continue
            files[path.name] = path.read_text(errors="replace")
    return files


def _limits(user: tuple[int, int] | None):
    import resource

    def apply() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
        resource.setrlimit(resource.RLIMIT_CPU, (CPU_LIMIT, CPU_LIMIT + 5))
        resource.setrlimit(resource.RLIMIT_FSIZE, (FILE_LIMIT, FILE_LIMIT))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
        if user is not None:
            uid, gid = user
            os.setgroups([])
            os.setgid(gid)
            os.setuid(uid)

    return apply


def _drop_to() -> tuple[tuple[int, int] | None, str | None]:
    """(uid, gid) to drop to when root, or None, and a warning when dropping is not possible."""
    if os.geteuid() != 0:
        return None, None
    import pwd

    name = os.environ.get("TEXGL_SANDBOX_USER", "nobody")
    if not name:
        return None, "TEXGL_SANDBOX_USER is empty: the worker runs as root"
    try:
        entry = pwd.getpwnam(name)
    except KeyError:
        return None, f"no user {name!r}: the worker runs as root"
    return (entry.pw_uid, entry.pw_gid), None


def _env() -> dict[str, str]:
    keep = ("PATH", "LANG", "LC_ALL", "TEXGL_BACKEND", "LP_NUM_THREADS", "LP_NATIVE_VECTOR_WIDTH", "LP_FORCE_SSE2", "VIRTUAL_ENV", "LIBGL_ALWAYS_SOFTWARE",
            "MESA_LOADER_DRIVER_OVERRIDE", "EGL_PLATFORM", "GALLIUM_DRIVER", "PYTHONPATH")
    env = {k: v for k, v in os.environ.items() if k in keep}
    env["HOME"] = "/tmp"
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    return env


class Sandbox:
    def __init__(self, request_timeout: float = REQUEST_TIMEOUT) -> None:
        self.request_timeout = request_timeout
        self.proc: subprocess.Popen | None = None
        self.warnings: list[str] = []
        self.ready: dict = {}
        self.started = 0
        self.compile_s = 0.0  # the worker's own account, for benchmarks only (never for verdicts)
        self._files: dict[str, str] | None = None
        self._log = tempfile.TemporaryFile()  # the worker's stderr, opened by the grader, written through the fd
        self._user, warning = _drop_to()
        if warning:
            if os.environ.get("TEXGL_SANDBOX_STRICT") == "1":
                raise WorkerError(warning)
            self.warnings.append(warning)

    # process
    def start(self) -> None:
        self.close()
        t0 = time.perf_counter()
        try:
            self._spawn()
            self.ready = self._receive(START_TIMEOUT, "start")[0]
        except (OSError, WorkerError) as error:
            if self._user is None:
                raise WorkerError(f"the worker did not start: {error}") from None
            # that user cannot reach the interpreter or the project (a pyenv under /root, mode 700, say)
            warning = (f"the worker could not run as user {os.environ.get('TEXGL_SANDBOX_USER', 'nobody')!r} "
                       f"({error}); it runs as the current user: install Python and texgl where that user "
                       "can read them")
            if os.environ.get("TEXGL_SANDBOX_STRICT") == "1":
                raise WorkerError(warning) from None
            self.warnings.append(warning)
            self._user = None
            self.close()
            self._spawn()
            self.ready = self._receive(START_TIMEOUT, "start")[0]
        self.started += 1
        self.ready["start_s"] = time.perf_counter() - t0
        if self._files is not None:
            self._request({"op": "load", "files": self._files}, {}, "load")

    def close(self) -> None:
        proc, self.proc = self.proc, None
        if proc is None:
            return
        try:
            if proc.poll() is None:
                proc.stdin.write(encode({"op": "exit"}))
                proc.stdin.flush()
                proc.wait(timeout=2)
        except (OSError, subprocess.TimeoutExpired):
            pass
        self._kill(proc)

    def _kill(self, proc: subprocess.Popen) -> None:
        if proc.poll() is None:
            try:
                os.killpg(proc.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            proc.wait()
        for f in (proc.stdin, proc.stdout):
            try:
                f.close()
            except OSError:
                pass

    def __enter__(self) -> "Sandbox":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
        self._log.close()

    def log_tail(self, n: int = 1500) -> str:
        self._log.seek(0, os.SEEK_END)
        size = self._log.tell()
        self._log.seek(max(0, size - n))
        return self._log.read().decode(errors="replace")

    def _spawn(self) -> None:
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "autograder.worker", str(GRADER_ROOT)], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
            stderr=self._log, cwd="/", env=_env(), preexec_fn=_limits(self._user), start_new_session=True)

    # messages
    def _read_exact(self, fd: int, n: int, deadline: float, what: str) -> bytes:
        chunks, got = [], 0
        while got < n:
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError
            ready, _, _ = select.select([fd], [], [], left)
            if not ready:
                raise TimeoutError
            chunk = os.read(fd, min(n - got, 1 << 20))
            if not chunk:
                raise WorkerError(f"the worker died during {what}" + self._exit_reason())
            chunks.append(chunk)
            got += len(chunk)
        return b"".join(chunks)

    def _exit_reason(self) -> str:
        if self.proc is None:
            return ""
        try:
            code = self.proc.wait(timeout=1)
        except subprocess.TimeoutExpired:
            return ""
        reason = {-signal.SIGXCPU: " (CPU time limit)", -signal.SIGKILL: " (killed)",
                  -signal.SIGSEGV: " (segmentation fault)"}.get(code, f" (exit code {code})")
        tail = self.log_tail(400).strip()
        return reason + (f"; its last words: {tail}" if tail else "")

    def _receive(self, timeout: float, what: str) -> tuple[dict, dict[str, np.ndarray]]:
        fd = self.proc.stdout.fileno()
        deadline = time.monotonic() + timeout
        try:
            n_head, n_body = decode_lengths(self._read_exact(fd, 8, deadline, what))
            head = self._read_exact(fd, n_head, deadline, what)
            body = self._read_exact(fd, n_body, deadline, what) if n_body else b""
            return decode_body(head, body)
        except TimeoutError:
            proc, self.proc = self.proc, None
            self._kill(proc)
            raise WorkerError(f"{what} took longer than {timeout:g} s: the worker was killed "
                              "(an endless loop in a hook?)") from None
        except ProtocolError as error:
            proc, self.proc = self.proc, None
            self._kill(proc)
            raise WorkerError(f"the worker's answer to {what} was malformed: {error}") from None

    def _request(self, header: dict, arrays: dict, what: str) -> tuple[dict, dict[str, np.ndarray]]:
        if self.proc is None or self.proc.poll() is not None:
            self.start()
        try:
            self.proc.stdin.write(encode(header, arrays))
            self.proc.stdin.flush()
        except (BrokenPipeError, OSError):
            raise WorkerError(f"the worker died before {what}" + self._exit_reason()) from None
        answer, out = self._receive(self.request_timeout, what)
        if isinstance(answer.get("compiled"), int) and answer["compiled"] > 0 and isinstance(answer.get("seconds"), float):
            self.compile_s += answer["seconds"]  # requests that compiled a program: compile + first draw
        if answer.get("ok") is not True:
            raise HookError(str(answer.get("error", "unknown error"))[:4000], str(answer.get("kind", "")))
        return answer, out

    # requests
    def load(self, folder: Path | None = None, files: dict[str, str] | None = None) -> None:
        """Give the worker a submission: a folder's hook files, or the files themselves."""
        self._files = dict(files if files is not None else submission_files(Path(folder)))
        if self.proc is not None and self.proc.poll() is None:
            self._request({"op": "load", "files": self._files}, {}, "load")

    def probe(self, hook: str, args: list[np.ndarray], texture: np.ndarray | None = None,
              mipmaps: bool = False) -> Probed:
        n = len(args[0])
        arrays = {f"arg{k}": np.asarray(a, dtype=np.float32) for k, a in enumerate(args)}
        if texture is not None:  # an integer texture (03's uint64 summed-area table) keeps its type: the prober
            texture = np.asarray(texture)  # uploads it as two RGBA32UI textures, u_probe_sat_lo / u_probe_sat_hi
            arrays["texture"] = texture if texture.dtype.kind in "iu" else texture.astype(np.float32)
        _, out = self._request({"op": "probe", "hook": hook, "nargs": len(args), "mipmaps": mipmaps}, arrays,
                               f"probe {hook}")
        values, flags = out.get("values"), out.get("not_implemented")
        if (not isinstance(values, np.ndarray) or values.shape != (n, 4) or values.dtype != np.float32
                or not isinstance(flags, np.ndarray) or flags.shape != (n,) or flags.dtype != np.bool_):
            raise WorkerError(f"probe {hook}: the worker's arrays have the wrong shape or type")
        return Probed(values, flags)

    def call(self, assignment: str, file: str, function: str, args: list[np.ndarray], **kwargs) -> list[np.ndarray]:
        """A numpy hook (`function` in the submission's `file`, else the stub's) on arrays; its array results.
        Only numeric arrays come back (allow_pickle=False): the caller checks shapes against its oracle. A
        list of lists (build_rip_map's table) comes back as a list of lists of arrays."""
        arrays = {f"arg{k}": np.asarray(a) for k, a in enumerate(args)}
        answer, out = self._request({"op": "call", "assignment": assignment, "file": file, "function": function,
                                     "nargs": len(args), "kwargs": kwargs}, arrays, f"{file}:{function}")
        count = answer.get("count")
        if not isinstance(count, int) or sorted(out) != sorted(f"out{k}" for k in range(count)):
            raise WorkerError(f"{file}:{function}: the worker's answer is malformed")
        if any(a.dtype == object or a.dtype.kind not in "biuf" for a in out.values()):
            raise WorkerError(f"{file}:{function}: returned something other than numeric arrays")
        flat = [out[f"out{k}"] for k in range(count)]
        rows = answer.get("rows")
        if rows is None:
            return flat
        if (not isinstance(rows, list) or not all(isinstance(r, int) and r >= 0 for r in rows)
                or sum(rows) != count):
            raise WorkerError(f"{file}:{function}: the worker's answer is malformed")
        starts = np.concatenate([[0], np.cumsum(rows)]).astype(int)
        return [flat[a:b] for a, b in zip(starts[:-1], starts[1:])]

    def render(self, scene: Path, size: tuple[int, int]) -> np.ndarray:
        _, out = self._request({"op": "render", "scene": str(Path(scene).resolve()), "size": list(size)}, {},
                               f"render {Path(scene).name}")
        pixels = out.get("pixels")
        w, h = size
        if not isinstance(pixels, np.ndarray) or pixels.shape != (h, w, 4) or pixels.dtype != np.float32:
            raise WorkerError(f"render {Path(scene).name}: the worker's image has the wrong shape or type")
        return pixels
