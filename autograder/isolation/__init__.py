"""How a worker process is boxed: the isolation level, the command that starts it, and the cleanup after it.

Levels, strongest first (the results and the report say which one ran):
  "bwrap"         namespaces (bubblewrap, `bwrap.py`), plus a fresh UID when the grader is root;
  "uid-fallback"  no namespaces but the grader is root: a fresh UID, mode bits, kill by UID (`fallback.py`);
  "none"          neither: the worker runs as the grader's own user, with rlimits only, and a warning.
`TEXGL_SANDBOX_LEVEL` = auto (default), bwrap, uid-fallback or none forces one (a level that cannot run here is
an error, not a silent downgrade). `TEXGL_SANDBOX_MIN` = none (default), uid-fallback or bwrap is the weakest
level the grader accepts, and `TEXGL_SANDBOX_STRICT=1` means bwrap: below it, grading stops with the reason
(a grading host that silently drops to a weaker level is what it prevents). Whatever runs short of its level's
full strength (bwrap without a fresh UID, no cgroup) is said in the warnings, which the grade shows.

Two kinds of box: "gl", the prober and renderer (runs no student Python), and "py", the numpy-hook runner
(numpy and the student's file only).
"""

from __future__ import annotations

import ctypes
import os
import resource
import shutil
import signal
import subprocess
import sys
import sysconfig
from dataclasses import dataclass
from pathlib import Path

from autograder.assignments import discover
from autograder.isolation import bwrap, cgroups, fallback

LEVELS = ("bwrap", "uid-fallback", "none")
GRADER_ROOT = Path(__file__).resolve().parent.parent.parent
# What each kind of box needs of texgl (relative to the repository): files, and folders with what to hide in them.
CODE = {  # the GL box renders the assignments' scenes: of their folders it gets the scenes and the hook tables only
    "gl": ["autograder/__init__.py", "autograder/protocol.py", "autograder/worker.py", "framework", "scenes",
           *(f"{a.relative}/{part}" for a in discover() for part in ("scenes", "assignment.toml"))],
    "py": ["autograder/__init__.py", "autograder/protocol.py", "autograder/pyrunner.py", "framework/__init__.py",
           "framework/errors.py", "framework/hooks.py"],
}
HIDDEN = {"gl": ["framework/oracles"], "py": []}
MEMORY = {"gl": 1536 << 20, "py": 1024 << 20}  # RLIMIT_AS: llvmpipe + a 1024² float frame fit in ~400 MB
CPU_LIMIT = 300  # seconds of CPU for a box's whole life (llvmpipe's threads add up)
FILE_LIMIT = 64 << 20
# llvmpipe's code-generation settings pass through: references are checked under other vector widths with them
ENV_KEEP = ("LANG", "LC_ALL", "TEXGL_BACKEND", "LP_NUM_THREADS", "LP_NATIVE_VECTOR_WIDTH", "LP_FORCE_SSE2",
            "LIBGL_ALWAYS_SOFTWARE",
            "MESA_LOADER_DRIVER_OVERRIDE", "EGL_PLATFORM", "GALLIUM_DRIVER")


class IsolationError(Exception):
    """The requested isolation level cannot run here; `where` names the setting that asked for it."""

    def __init__(self, message: str, where: str = "TEXGL_SANDBOX_LEVEL") -> None:
        super().__init__(message)
        self.where = where


def minimum() -> tuple[str, str]:
    """(the weakest level accepted, the setting that says so)."""
    if os.environ.get("TEXGL_SANDBOX_STRICT") == "1":
        return "bwrap", "TEXGL_SANDBOX_STRICT=1"
    wanted = os.environ.get("TEXGL_SANDBOX_MIN", "none") or "none"
    if wanted not in LEVELS:
        raise IsolationError(f"{wanted!r} is not an isolation level; allowed: {', '.join(LEVELS)}", "TEXGL_SANDBOX_MIN")
    return wanted, f"TEXGL_SANDBOX_MIN={wanted}"


def _reachable(path: Path) -> bool:
    """Whether a user with no rights of its own can reach `path`: o+x on every folder above it, o+r on it."""
    try:
        if not path.stat().st_mode & 0o004:
            return False
        return all(p.stat().st_mode & 0o001 for p in path.parents)
    except OSError:
        return False


def unreachable() -> Path | None:
    """The first thing a box with a fresh UID needs of the host that it could not reach (a pyenv under /root,
    a venv in a mode-700 folder), or None. Its part of texgl is not one: it gets a copy of its own."""
    needed = [Path(sys.executable).resolve(), Path(sys.executable), *_site_packages()]
    return next((p for p in needed if p.exists() and not _reachable(p)), None)


def fresh_uids() -> bool:
    """Whether each box gets a UID of its own: the grader is root and the boxes can reach what they need."""
    return os.geteuid() == 0 and unreachable() is None


def choose() -> tuple[str, list[str]]:
    """(level, warnings) for this machine and environment."""
    wanted = os.environ.get("TEXGL_SANDBOX_LEVEL", "auto") or "auto"
    if wanted not in ("auto", *LEVELS):
        raise IsolationError(f"{wanted!r} is not an isolation level; allowed: auto, {', '.join(LEVELS)}")
    root, uids = os.geteuid() == 0, fresh_uids()
    why_not = bwrap.works(fallback.UID_BASE if uids else None) if wanted in ("auto", "bwrap") else None
    if wanted == "bwrap" and why_not:
        raise IsolationError(f"TEXGL_SANDBOX_LEVEL=bwrap, but {why_not}")
    if wanted == "uid-fallback" and not uids:
        raise IsolationError("TEXGL_SANDBOX_LEVEL=uid-fallback needs the grader to run as root, and other users to "
                             f"reach the interpreter and texgl ({unreachable() or 'not root'})")
    if wanted != "auto":
        level = wanted
    else:
        level = "bwrap" if not why_not else "uid-fallback" if uids else "none"
    least, setting = minimum()
    if LEVELS.index(level) > LEVELS.index(least):
        reason = (f"TEXGL_SANDBOX_LEVEL={wanted} forces it" if wanted != "auto" else why_not
                  or (f"{unreachable()} cannot be reached by other users" if root else "the grader is not root"))
        raise IsolationError(f"isolation level {level} is below the {least} that {setting} asks for: {reason}",
                             setting.split("=")[0])
    warnings = []
    if root and not uids and level != "none":
        warnings.append(f"isolation level {level} without a UID of its own: {unreachable()} cannot be reached by "
                        "other users (install Python and texgl where they can)")
    if not root and level == "bwrap":  # contained, but said: the boxes share the grader's user outside them
        warnings.append(f"isolation level bwrap without a UID of its own: the grader is not root, so the boxes run "
                        f"as its own user (UID {os.geteuid()}) inside their namespaces")
    if level != "none" and cgroups.available() is None:
        warnings.append(f"isolation level {level} without a cgroup (the grader is not root, or the cgroup hierarchy "
                        "is read-only): each process of a box has its memory bounded, not all of them together")
    if level != "bwrap" and why_not:
        warnings.append(f"isolation level {level}: {why_not}")
    if level == "uid-fallback":  # no network namespace without namespaces: said where the grade is read
        warnings.append("isolation level uid-fallback: the network and abstract Unix sockets are not contained "
                        "(no network namespace)")
    if level == "none":
        warnings.append("isolation level none: the student's code runs as the grader's own user, with limits only")
    return level, warnings


PR_SET_PDEATHSIG = 1  # prctl(2): the signal a process gets when the thread that started it ends


def _limits(kind: str, uid: int | None, group: cgroups.Group | None):
    libc = ctypes.CDLL(None, use_errno=True)
    grader = os.getpid()

    def apply() -> None:
        if group is not None:  # as root still: the cgroup's files are root's
            group.join()
        resource.setrlimit(resource.RLIMIT_AS, (MEMORY[kind], MEMORY[kind]))
        resource.setrlimit(resource.RLIMIT_CPU, (CPU_LIMIT, CPU_LIMIT + 5))
        resource.setrlimit(resource.RLIMIT_FSIZE, (FILE_LIMIT, FILE_LIMIT))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
        if uid is not None:
            os.setgroups([])
            os.setgid(uid)
            os.setuid(uid)
        # after the UID change, which clears it: a box whose grader dies (a batch worker killed) dies with it
        libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        if os.getppid() != grader:  # it died already
            os._exit(1)

    return apply


def close_to_boxes(level: str, *paths: Path) -> None:
    """At uid-fallback, where a box sees the host's files, close these to other users (go-rwx on each, the
    grader reads them as root): the submission graded, the batch's submissions and its output folder."""
    if level == "uid-fallback":
        for path in paths:
            if Path(path).exists():
                fallback.close(Path(path))


def sweep() -> None:
    """What the boxes of graders this process started (a batch's workers) left when they died: processes,
    files, folders, cgroups. Called at the end of a batch."""
    if os.geteuid() == 0:
        fallback.sweep(os.getpid())
        cgroups.sweep(os.getpid())


def _env(extra: dict[str, str]) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k in ENV_KEEP}
    env.update(PATH="/usr/bin:/bin", PYTHONDONTWRITEBYTECODE="1", OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1")
    # No Mesa shader disk cache in a box: its HOME (bwrap's /tmp, the fallback's folder) lives as long as the
    # box, and a batch's GL worker serves 20 submissions: one could write entries the next one reads (a timing
    # channel at least). A class's submissions are different GLSL and never hit it; the framework's own
    # programs are kept in the worker instead (Resources' framework_owned).
    env["MESA_SHADER_CACHE_DISABLE"] = "true"
    # llvmpipe without LLVM's optimisation passes (a Mesa perf flag, active in release builds): a box compiles
    # every program it runs, each for one 128² render or a few thousand probe inputs, and the passes cost more
    # than they save: 01–07's graded renders 1.8× faster, compile included, with the same pixels (measured,
    # benchmarks/bench_grading.py --llvm-opt)
    env["GALLIVM_PERF"] = os.environ.get("TEXGL_GALLIVM_PERF", "nopt")
    # and with 4-wide (SSE) vectors instead of the 8-wide AVX2 llvmpipe picks on these CPUs: half the code to
    # generate per program (02's four probe programs compiled and drawn in 0.13–0.14 s instead of 0.21–0.28),
    # for renders of 128² and probes of a few thousand inputs; of 41 reference renders and 28 probe sets, one
    # render differs, by one ulp (1.2e-7) in some pixels (benchmarks/bench_grading.py: cold gradings 1.05–1.33×
    # faster). An LP_NATIVE_VECTOR_WIDTH of the grader's own (ENV_KEEP) wins: 256 is llvmpipe's choice here
    env.setdefault("LP_NATIVE_VECTOR_WIDTH", "128")
    env.update(extra)
    return env


def _site_packages() -> list[Path]:
    paths = {Path(sysconfig.get_paths()[k]).resolve() for k in ("purelib", "platlib")}
    return sorted(p for p in paths if p.is_dir())


@dataclass
class Box:
    """One boxed process's recipe: how to start it, and what to clean up after it (call `cleanup`)."""

    level: str
    kind: str
    argv: list[str]
    env: dict[str, str]
    cwd: str
    uid: int | None
    private: Path | None = None  # the grader-made folder the box writes (fallback levels)
    group: cgroups.Group | None = None  # memory and process count of the whole box, where cgroups can be made

    def popen(self, stderr) -> subprocess.Popen:
        return subprocess.Popen(self.argv, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=stderr,
                                cwd=self.cwd, env=self.env, preexec_fn=_limits(self.kind, self.uid, self.group),
                                start_new_session=True)

    def kill(self, proc: subprocess.Popen) -> None:
        """Every process of the box, gone: under bwrap the box's first process (the outer bwrap's child) first,
        which ends its PID namespace and lets the outer bwrap reap it and exit (killed the other way round, it
        would be left a zombie under the host's init); then the process group, and every process of its UID
        (a fresh one: nothing else runs as it)."""
        if proc.poll() is None:
            inner = fallback.children(proc.pid)
            for pid in inner:
                try:
                    os.kill(pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
            try:
                proc.wait(timeout=1.0 if inner else 0)
            except subprocess.TimeoutExpired:
                pass
            try:
                os.killpg(proc.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        proc.wait()
        if self.uid is not None:
            fallback.kill_uid(self.uid)
        if self.group is not None:  # whatever escaped the session and the UID (a box without a fresh UID)
            self.group.kill()

    def cleanup(self) -> None:
        if self.uid is not None and self.level != "bwrap":  # inside bwrap, /tmp was the box's own tmpfs
            fallback.remove_files_of(self.uid)
        if self.private is not None:
            shutil.rmtree(self.private, ignore_errors=True)
            self.private = None
        if self.group is not None:
            self.group.remove()
            self.group = None


def _bwrap_box(kind: str, uid: int | None, code: Path, private: Path | None) -> Box:
    inside = bwrap.BOX_ROOT
    binds = [(code / rel, f"{inside}/{rel}") for rel in CODE[kind] if (code / rel).exists()]
    hidden = [f"{inside}/{rel}" for rel in HIDDEN[kind] if (code / rel).exists()]
    prefix = Path(sys.base_prefix).resolve()
    extra = [] if prefix == Path("/usr") or Path("/usr") in prefix.parents else [prefix]
    if kind == "gl":
        extra += _site_packages()
        pythonpath = ":".join([inside, *map(str, _site_packages())])
    else:  # numpy alone, bound under the box's own site folder
        import numpy

        site = Path(numpy.__file__).resolve().parent.parent
        binds += [(site / name, f"{inside}/site/{name}") for name in ("numpy", "numpy.libs") if (site / name).exists()]
        pythonpath = f"{inside}:{inside}/site"
    python = str(Path(sys.executable).resolve())
    module = "autograder.worker" if kind == "gl" else "autograder.pyrunner"
    argv = bwrap.command(python, module, binds, hidden, extra)
    env = _env({"PYTHONPATH": pythonpath, "HOME": "/tmp", "TMPDIR": "/tmp"})
    return Box("bwrap", kind, argv, env, "/", uid, private)


def _plain_box(level: str, kind: str, uid: int | None, code: Path, private: Path) -> Box:
    module = "autograder.worker" if kind == "gl" else "autograder.pyrunner"
    env = _env({"PYTHONPATH": str(code), "HOME": str(private), "TMPDIR": str(private)})
    return Box(level, kind, [sys.executable, "-B", "-m", module, str(code)], env, str(private), uid, private)


def make_box(level: str, kind: str) -> Box:
    """A box of `kind` ("gl" or "py") at `level`. When the grader is root, with a fresh UID and a private folder
    owned by it, which holds a copy of what the box runs (CODE[kind], less HIDDEN[kind]): bwrap binds it from
    there, uid-fallback runs it there, and neither needs the checkout, which uid-fallback closes to others."""
    uid = fallback.fresh_uid() if level != "none" and fresh_uids() else None
    private, code = None, GRADER_ROOT
    if uid is not None:
        private = fallback.private_dir(uid)
        sources = [(GRADER_ROOT / rel, rel) for rel in CODE[kind] if (GRADER_ROOT / rel).exists()]
        code = fallback.stage(sources, HIDDEN[kind], private)
        fallback.own(code, uid)
    if level == "bwrap":
        box = _bwrap_box(kind, uid, code, private)
    else:
        if level == "uid-fallback":
            fallback.lock(GRADER_ROOT, (Path(sys.prefix).resolve(), *_site_packages()))
        box = _plain_box(level, kind, uid, code, private or fallback.private_dir(None))
    box.group = cgroups.create(kind, MEMORY[kind])
    return box
