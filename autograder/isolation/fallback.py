"""Level "uid-fallback": where namespaces are forbidden (a Docker container's default seccomp profile) and the
grader is root, the line is held with plain Unix rights.

- every box runs as a fresh UID (60000 + n, no passwd entry needed), so no two submissions share a user, and
  that user owns nothing but its private folder, which holds a copy of the code it runs (`stage`);
- the grader's checkout is closed to other users by mode bits (`lock`): every entry of it but the chain of
  folders to the interpreter's venv (`.git` included), and the secret folders (tests, references, solutions,
  oracles) file by file; the grader closes the submissions and
  output folders too (`close`), and results are written where only root can write;
- the numpy runner lowers RLIMIT_NPROC to 0 before it loads the student's file (no fork, no thread), so there
  are no children to hold memory beside it; a box dies with the grader (PR_SET_PDEATHSIG);
- at the end every process of that UID is killed (kill(-1) from that UID: all of them, in one call), its
  folder is removed, and so is whatever it left in a folder every user may write (/tmp, /var/tmp, /dev/shm,
  /run/lock, at any depth other users can reach) and its System V IPC objects; `sweep` does the same for the
  boxes of the graders a batch started that died before they could (a batch worker killed mid-run).
What it cannot stop: network access and abstract Unix sockets (no network namespace), shared folders
filling within the run (each file is bounded by RLIMIT_FSIZE, and removed after it), and whatever else on the
host other users may read (a git worktree's history lies where its `.git` file says: grade from a clone).
"""

from __future__ import annotations

import functools
import itertools
import os
import shutil
import signal
import stat
import subprocess
import tempfile
import time
from pathlib import Path

UID_BASE = 60000
UID_SPAN = 5000
SECRET = ("solutions", "framework/oracles", "autograder/assignments")  # the last: oracles, tests, references
SHARED_TMP = ("/tmp", "/var/tmp", "/dev/shm", "/run/lock")  # where every user may write
PREFIX = "texgl-box-"  # a box's private folder: texgl-box-<grader pid>-<its parent's pid>-<random>
MAX_DEPTH = 8  # of the walk for what a box left in the shared folders
IPC = {"shm": "-m", "msg": "-q", "sem": "-s"}  # /proc/sysvipc/<kind> → ipcrm's option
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


def close(path: Path) -> None:
    """Make `path` (a folder or a file) unreachable to other users: go-rwx on it, not on what it holds."""
    st = os.lstat(path)
    if not stat.S_ISLNK(st.st_mode):
        os.chmod(path, stat.S_IMODE(st.st_mode) & ~0o077)


@functools.lru_cache(maxsize=None)  # once per grader process and root
def lock(root: Path, keep: tuple[Path, ...] = ()) -> tuple[str, ...]:
    """Close the checkout `root` to other users: its secret folders file by file, and every other entry at the
    top of the folders it holds (`.git` with them), but the folders on the way to `keep` (the interpreter's
    venv, where it lies in the checkout) and what they hold. The entries closed. (A git worktree's history is
    in the folder its `.git` file names, outside the checkout: not the grader's to change.)"""
    done = []
    for rel in SECRET:
        top = root / rel
        if not top.exists():
            continue
        for path in [top, *top.rglob("*")]:
            close(path)
        done.append(rel)
    on_the_way = {p for k in keep if k.is_relative_to(root) for p in [k, *k.parents] if p.is_relative_to(root)}

    def walk(folder: Path) -> None:
        for entry in sorted(folder.iterdir()):
            if entry in on_the_way and entry.is_dir() and not entry.is_symlink():
                if entry not in keep:
                    walk(entry)
            elif not any(entry.is_relative_to(k) for k in keep):
                close(entry)
                done.append(entry.relative_to(root).as_posix())

    walk(root)
    return tuple(dict.fromkeys(done))


def stage(sources: list[tuple[Path, str]], hidden: list[str], into: Path) -> Path:
    """Copy what a box runs (`sources`: a file or folder, and its path relative to the copy) into `into`/code,
    without `hidden` (relative paths): the box reads that copy, never the checkout. Times are kept, so that
    the byte code copied with the sources stays valid (a GL worker compiles none at its start)."""
    code = into / "code"
    for src, rel in sources:
        dst = code / rel
        dst.parent.mkdir(parents=True, exist_ok=True)
        if src.is_dir():
            shutil.copytree(src, dst, symlinks=True)
        else:
            shutil.copy2(src, dst)
    for rel in hidden:
        shutil.rmtree(code / rel, ignore_errors=True)
    return code


def private_dir(uid: int | None) -> Path:
    """The one folder the box may write (its TMPDIR and HOME), mode 700, owned by its UID."""
    folder = Path(tempfile.mkdtemp(prefix=f"{PREFIX}{os.getpid()}-{os.getppid()}-"))
    if uid is not None:
        os.chown(folder, uid, uid)
    return folder


def own(folder: Path, uid: int) -> None:
    """Give `folder` and what it holds to `uid` (a staged copy the box reads: others cannot)."""
    for path in [folder, *folder.rglob("*")]:
        os.lchown(path, uid, uid)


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
    """Remove what `uid` left in the shared folders, at any depth it could reach (folders other users may
    enter: o+x), and its System V IPC objects."""
    for folder in folders:
        _remove_in(folder, uid, MAX_DEPTH)
    for kind, option in IPC.items():
        try:
            rows = Path(f"/proc/sysvipc/{kind}").read_text().splitlines()[1:]
        except OSError:
            continue
        # columns: key, id, perms, ..., then uid: 8th for shm, 8th for msg, 5th for sem (proc(5))
        col = 4 if kind == "sem" else 7
        ids = [r.split()[1] for r in rows if len(r.split()) > col and r.split()[col] == str(uid)]
        for ident in ids:
            subprocess.run(["ipcrm", option, ident], capture_output=True, check=False)


def _remove_in(folder: str, uid: int, depth: int) -> None:
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return
    for entry in entries:
        try:
            st = entry.stat(follow_symlinks=False)
        except OSError:
            continue
        if st.st_uid == uid:
            if stat.S_ISDIR(st.st_mode):
                shutil.rmtree(entry.path, ignore_errors=True)  # rmtree never follows symlinks
            else:
                os.unlink(entry.path)
        elif stat.S_ISDIR(st.st_mode) and st.st_mode & 0o001 and depth > 0:
            _remove_in(entry.path, uid, depth - 1)


def _dead(pid: int) -> bool:
    st = status(str(pid))
    return st is None or st[1] == "Z"


def sweep(parent: int) -> list[int]:
    """Clean up after the graders `parent` started (a batch's workers) that died before their boxes' cleanup:
    for each private folder of one that is gone, kill every process of its UID, remove what that UID left and
    the folder. The UIDs swept."""
    swept = []
    for folder in Path(tempfile.gettempdir()).glob(f"{PREFIX}*-{parent}-*"):
        pid = folder.name[len(PREFIX):].split("-", 1)[0]
        try:
            st = folder.lstat()
        except OSError:
            continue
        if not pid.isdigit() or not _dead(int(pid)) or not stat.S_ISDIR(st.st_mode) or st.st_uid < UID_BASE:
            continue
        kill_uid(st.st_uid)
        remove_files_of(st.st_uid)
        shutil.rmtree(folder, ignore_errors=True)
        swept.append(st.st_uid)
    return swept
