"""Level "bwrap": each worker in a bubblewrap box (Debian's `bubblewrap`, the sandbox Flatpak is built on).

New user, mount, PID, network, IPC, UTS and cgroup namespaces (`--unshare-all`), no capabilities, its own
session (no TIOCSTI into the grader's terminal), killed with the grader (`--die-with-parent`), and a root file
system that holds only what the worker needs, read-only: /usr (the interpreter, its stdlib, Mesa, EGL's vendor
files), the Python packages it imports, the part of texgl it runs, and a private tmpfs for /tmp and /dev/shm,
bounded in size. Nothing else is writable: bwrap builds the root (`/`, and with it /opt/texgl and /etc), /dev
and the folders that hide what a bound folder holds as tmpfs of no size, all remounted read-only once built
(2,048 MiB of RAM-backed files went there otherwise, where no cgroup bounds the box). The PID namespace ends
with its first process: every process of the box, setsid daemons included, is gone when the request's box is
killed.
"""

from __future__ import annotations

import functools
import os
import subprocess
from pathlib import Path

TMPFS_BYTES = 64 << 20  # the box's /tmp (the hook files, a few KiB) and /dev/shm; tmpfs pages are memory
BOX_ROOT = "/opt/texgl"  # where the worker's code is, inside the box
READ_ONLY = ("--remount-ro", "/dev", "--remount-ro", "/")  # last: bwrap makes mount points in them until then


def executable() -> str | None:
    for folder in ("/usr/bin", "/bin", "/usr/local/bin"):
        if os.access(f"{folder}/bwrap", os.X_OK):
            return f"{folder}/bwrap"
    return None


def _runtime() -> list[str]:
    """/usr and the top-level links or folders a merged-/usr system (Debian 12, Ubuntu) or an older one has."""
    args = ["--ro-bind", "/usr", "/usr"]
    for top in ("/bin", "/sbin", "/lib", "/lib32", "/lib64"):
        if os.path.islink(top):
            args += ["--symlink", os.readlink(top), top]
        elif os.path.isdir(top):
            args += ["--ro-bind", top, top]
    args += ["--ro-bind-try", "/etc/ld.so.cache", "/etc/ld.so.cache"]
    return args


def command(python: str, module: str, binds: list[tuple[Path, str]], hidden: list[str],
            extra_ro: list[Path]) -> list[str]:
    """The bwrap command line that runs `python -S -B -m module BOX_ROOT` in a box: `binds` (source, place in
    the box) read-only, `hidden` places covered by an empty tmpfs (what a bound folder holds that the worker
    must not see), `extra_ro` folders bound at their own path (the interpreter's prefix, the packages)."""
    bw = executable()
    if bw is None:
        raise OSError("bwrap is not installed")
    args = [bw, "--unshare-all", "--die-with-parent", "--new-session", "--cap-drop", "ALL", *_runtime()]
    # the private /tmp first: a venv or checkout that lives under /tmp (a CI job's) is then bound on top of it
    args += ["--proc", "/proc", "--dev", "/dev", "--size", str(TMPFS_BYTES), "--tmpfs", "/tmp",
             "--size", str(TMPFS_BYTES), "--tmpfs", "/dev/shm"]
    for folder in extra_ro:
        args += ["--ro-bind", str(folder), str(folder)]
    for src, dst in binds:
        args += ["--ro-bind", str(src), dst]
    for dst in hidden:
        args += ["--tmpfs", dst, "--remount-ro", dst]
    args += [*READ_ONLY, "--chdir", "/tmp", "--", python, "-S", "-B", "-m", module, BOX_ROOT]
    return args


@functools.lru_cache(maxsize=None)
def works(uid: int | None) -> str | None:
    """None when a trivial box starts here (as `uid`, when the grader is root), else why not: Docker's default
    seccomp profile and some kernels forbid the namespaces bwrap needs."""
    bw = executable()
    if bw is None:
        return "bwrap is not installed (Debian package bubblewrap)"

    def drop() -> None:
        if uid is not None:
            os.setgroups([])
            os.setgid(uid)
            os.setuid(uid)

    try:
        out = subprocess.run([bw, "--unshare-all", "--die-with-parent", "--cap-drop", "ALL", *_runtime(),
                              "--proc", "/proc", "--dev", "/dev", "--size", str(TMPFS_BYTES), "--tmpfs", "/tmp",
                              *READ_ONLY, "--", "/bin/true"],  # the options real boxes use (--size: bubblewrap ≥ 0.5)
                             capture_output=True, timeout=10, preexec_fn=drop, cwd="/")
    except (OSError, subprocess.TimeoutExpired) as error:
        return f"bwrap did not run: {error}"
    if out.returncode != 0:
        return "bwrap cannot create namespaces here: " + out.stderr.decode(errors="replace").strip()[:300]
    return None
