"""What the sandbox's tests share: the isolation levels this machine can run, a Sandbox forced to one, and the
checks every adversarial case makes afterwards (no process of the box's UIDs left, nothing left in the shared
temporary folders)."""

from __future__ import annotations

import os
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest

from autograder.isolation import bwrap, fallback

ROOT = Path(__file__).resolve().parents[2]
SECRET_FILE = ROOT / "autograder" / "assignments" / "prefiltering" / "tests" / "test_hidden.py"


def level_params(nonroot: bool = False) -> list:
    """pytest params for the levels, each skipped only where it cannot exist on this machine; with `nonroot`,
    also "bwrap-nonroot": a grader that is not root (bwrap, no fresh UID, no cgroup), run as `nobody`."""
    root = os.geteuid() == 0
    why_not = bwrap.works(fallback.UID_BASE if root else None)
    params = [
        pytest.param("bwrap", id="bwrap", marks=pytest.mark.skipif(
            bool(why_not), reason=f"level bwrap cannot exist here: {why_not}")),
        pytest.param("uid-fallback", id="uid-fallback", marks=pytest.mark.skipif(
            not root, reason="level uid-fallback needs the grader to run as root (it switches UIDs)")),
    ]
    if nonroot:
        other = nonroot_bwrap_why_not()
        params.append(pytest.param("bwrap-nonroot", id="bwrap-nonroot", marks=pytest.mark.skipif(
            bool(other), reason=f"a non-root grader at level bwrap cannot be run here: {other}")))
    return params


@contextmanager
def boxed_sandbox(level: str, request_timeout: float = 5.0, run_timeout: float = 300.0):
    """A Sandbox at `level`: forced in this process, or "bwrap-nonroot", a RemoteSandbox run as `nobody`."""
    from autograder.sandbox import Sandbox

    if level == "bwrap-nonroot":
        with RemoteSandbox(request_timeout, run_timeout) as box:
            yield box
        return
    with forced_level(level), Sandbox(request_timeout=request_timeout, run_timeout=run_timeout) as box:
        yield box


@contextmanager
def forced_level(level: str):
    old = os.environ.get("TEXGL_SANDBOX_LEVEL")
    os.environ["TEXGL_SANDBOX_LEVEL"] = level
    try:
        yield
    finally:
        if old is None:
            del os.environ["TEXGL_SANDBOX_LEVEL"]
        else:
            os.environ["TEXGL_SANDBOX_LEVEL"] = old


def processes_of(uids: set[int]) -> list[int]:
    """Live processes of these UIDs (zombies excluded: they run nothing), in one pass over /proc."""
    found = []
    for pid in os.listdir("/proc"):
        st = fallback.status(pid) if pid.isdigit() else None
        if st is not None and st[0] in uids and st[1] != "Z":
            found.append(int(pid))
    return found


def shared_tmp_entries() -> set[str]:
    out = set()
    for folder in fallback.SHARED_TMP:
        try:
            out |= {os.path.join(folder, n) for n in os.listdir(folder)}
        except OSError:
            pass
    return out


NOBODY = 65534


def nonroot_bwrap_why_not() -> str | None:
    """Why the grader cannot be run here as another user at level bwrap (None when it can): the tests must run as
    root to switch to `nobody`, who must reach the interpreter and texgl, and bwrap must work without root."""
    from autograder.isolation import unreachable

    if os.geteuid() != 0:
        return "the tests do not run as root: they cannot run a grader as another user"
    if unreachable() is not None:
        return f"{unreachable()} cannot be reached by other users"
    return bwrap.works(NOBODY)


def _grader_copy() -> Path:
    """The grader's code, where `nobody` can read it (the uid-fallback tests close the checkout to other users):
    autograder/ and framework/ without what is secret, the scenes, and the server."""
    import shutil
    import tempfile

    copy = Path(tempfile.mkdtemp(prefix="texgl-test-grader-"))
    skip = shutil.ignore_patterns("tests", "references", "oracles", "__pycache__")
    for rel in ("autograder", "framework", "scenes"):
        shutil.copytree(ROOT / rel, copy / rel, ignore=skip)
    shutil.copy(Path(__file__).parent / "remote_sandbox.py", copy)
    for path in [copy, *copy.rglob("*")]:
        path.chmod(0o755 if path.is_dir() else 0o644)
    return copy


class RemoteSandbox:
    """The Sandbox's methods the adversarial tests use, served by a grader running as `nobody`
    (remote_sandbox.py): level bwrap without a fresh UID or a cgroup, as a non-root grader has it."""

    def __init__(self, request_timeout: float = 5.0, run_timeout: float = 300.0) -> None:
        import subprocess
        import sys

        from autograder.protocol import read_message

        self.copy = _grader_copy()
        env = {k: v for k, v in os.environ.items() if k.startswith(("LANG", "LC_", "TEXGL_", "LP_", "MESA", "EGL"))}
        env.update(PATH="/usr/bin:/bin", HOME="/tmp", PYTHONPATH=str(self.copy))
        env.pop("TEXGL_SANDBOX_LEVEL", None)
        self.proc = subprocess.Popen([sys.executable, "-B", str(self.copy / "remote_sandbox.py"),
                                      str(request_timeout), str(run_timeout)], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, env=env, cwd="/", user=NOBODY, group=NOBODY,
                                     extra_groups=[])
        self._read = lambda: read_message(self.proc.stdout)
        self._state(self._read()[0])

    def _state(self, header: dict) -> None:
        self.level, self.warnings, self.uids = header["level"], header["warnings"], set(header["uids"])
        self.ready, self.peak_kb, self.compile_s = header["ready"], header["peak_kb"], header["compile_s"]
        self.py_uid = header["py_uid"]

    def _ask(self, header: dict, arrays: dict | None = None):
        from autograder.protocol import encode
        from autograder.sandbox import HookError, WorkerError

        self.proc.stdin.write(encode(header, arrays))
        self.proc.stdin.flush()
        answer, out = self._read()
        self._state(answer)
        if answer["ok"] is not True:
            error = HookError if answer["type"] == "HookError" else WorkerError
            raise error(answer["error"], answer["kind"], answer["file"]) if error is HookError else error(answer["error"])
        return answer, out

    def load(self, folder: Path | None = None, files: dict[str, str] | None = None) -> None:
        self._ask({"op": "load", "folder": str(folder) if folder else None, "files": files})

    def call(self, assignment: str, file: str, function: str, args: list) -> list:
        from autograder.protocol import unflatten

        meta, out = self._ask({"op": "call", "assignment": assignment, "file": file, "function": function,
                               "nargs": len(args)}, {f"arg{k}": np.asarray(a) for k, a in enumerate(args)})
        return unflatten(meta, out)

    def probe(self, hook: str, args: list):
        from autograder.sandbox import Probed

        _, out = self._ask({"op": "probe", "hook": hook, "nargs": len(args)},
                           {f"arg{k}": np.asarray(a, np.float32) for k, a in enumerate(args)})
        return Probed(out["values"], out["not_implemented"])

    def close(self) -> None:
        import shutil

        if self.proc.poll() is None:
            from autograder.protocol import encode

            self.proc.stdin.write(encode({"op": "exit"}))
            self.proc.stdin.close()
            self.proc.wait(timeout=10)
        shutil.rmtree(self.copy, ignore_errors=True)

    def __enter__(self) -> "RemoteSandbox":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
