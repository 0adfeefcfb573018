"""Level "uid-fallback": where namespaces are forbidden (a Docker container's default seccomp profile) and the
grader is root, the line is held with plain Unix rights.

- every box runs as a fresh UID (60000 + n, no passwd entry needed), so no two submissions share a user, and
  that user owns nothing but its private folder;
- the grader's own files (tests, references, solutions, oracles) are made unreadable to other users by mode
  bits (`lock`), and results are written where only root can write;
- the numpy runner lowers RLIMIT_NPROC to 0 before it loads the student's file (no fork, no thread), so there
  are no children to hold memory beside it;
- at the end every process of that UID is killed (kill(-1) from that UID: all of them, in one call) and its
  folder and any file it left in /tmp, /var/tmp and /dev/shm are removed.
What it cannot stop: network access (no network namespace), and /tmp filling within the run (each file is
bounded by RLIMIT_FSIZE and removed after it).
"""

from __future__ import annotations

import functools
import itertools
import os
import shutil
import signal
import stat
import tempfile
import time
from pathlib import Path

UID_BASE = 60000
UID_SPAN = 5000
SECRET = ("solutions", "framework/oracles", "autograder/tests", "autograder/references")
SHARED_TMP = ("/tmp", "/var/tmp", "/dev/shm")
_counter = itertools.count()


def status(pid: str) -> tuple[int, str, int] | None:
    """(uid, state, parent) of a process, None when it is gone."""
    try:
        uid = os.stat(f"/proc/{pid}").st_uid
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except (OSError, IndexError):
        return None
    return uid, fields[0], int(fields[1])


def processes(uid: int) -> list[int]:
    """The live processes of `uid` (a zombie runs nothing and holds nothing: not counted)."""
    found = []
    for pid in os.listdir("/proc"):
        if pid.isdigit():
            st = status(pid)
            if st is not None and st[0] == uid and st[1] != "Z":
                found.append(int(pid))
    return found


def _uid_alive(uid: int) -> bool:
    return bool(processes(uid))


def children(pid: int) -> list[int]:
    out = []
    for p in os.listdir("/proc"):
        if p.isdigit():
            st = status(p)
            if st is not None and st[2] == pid:
                out.append(int(p))
    return out


def fresh_uid() -> int:
    """A UID no running process has, from this process's own slice of the range (several graders may share
    a host)."""
    for _ in range(UID_SPAN):
        uid = UID_BASE + (os.getpid() * 64 + next(_counter)) % UID_SPAN
        if not _uid_alive(uid):
            return uid
    raise OSError("no free UID in the sandbox's range")


@functools.lru_cache(maxsize=None)  # once per grader process and root
def lock(root: Path) -> tuple[str, ...]:
    """Make the grader's secret folders under `root` unreadable to other users (go-rwx); the folders locked."""
    done = []
    for rel in SECRET:
        top = root / rel
        if not top.exists():
            continue
        for path in [top, *top.rglob("*")]:
            st = path.lstat()
            if not stat.S_ISLNK(st.st_mode):
                os.chmod(path, stat.S_IMODE(st.st_mode) & ~0o077)
        done.append(rel)
    return tuple(done)


def private_dir(uid: int | None) -> Path:
    """The one folder the box may write (its TMPDIR and HOME), mode 700, owned by its UID."""
    folder = Path(tempfile.mkdtemp(prefix="texgl-box-"))
    if uid is not None:
        os.chown(folder, uid, uid)
    return folder


def kill_uid(uid: int) -> None:
    """SIGKILL every process of `uid`: a child that becomes `uid` and calls kill(-1), which reaches every
    process that user may signal, i.e. all of its own, forks and setsid daemons included, at once."""
    for _ in range(3):  # a fork racing the kill may survive one round
        pid = os.fork()
        if pid == 0:
            try:
                os.setgroups([])
                os.setgid(uid)
                os.setuid(uid)
                os.kill(-1, signal.SIGKILL)  # Linux spares the caller itself
            finally:
                os._exit(0)
        os.waitpid(pid, 0)
        if not _uid_alive(uid):
            return
        time.sleep(0.01)


def remove_files_of(uid: int, folders: tuple[str, ...] = SHARED_TMP) -> None:
    """Remove what `uid` left at the top of the shared temporary folders."""
    for folder in folders:
        try:
            names = os.listdir(folder)
        except OSError:
            continue
        for name in names:
            path = os.path.join(folder, name)
            try:
                st = os.lstat(path)
            except OSError:
                continue
            if st.st_uid != uid:
                continue
            if stat.S_ISDIR(st.st_mode):
                shutil.rmtree(path, ignore_errors=True)  # rmtree never follows symlinks
            else:
                os.unlink(path)
