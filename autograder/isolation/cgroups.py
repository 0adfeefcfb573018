"""A memory and a process-count limit for a whole box, where the grader may make cgroups.

RLIMIT_AS bounds one process, and a box is several: bwrap, its init, the worker and llvmpipe's threads; a
cgroup bounds them all together, children included, and lists every process in it, so that the box's end
can kill each one whatever its UID or session. Both hierarchies are handled: the unified one (cgroup v2:
`memory.max`, `pids.max` in one folder) and the older split one (v1: `memory/…/memory.limit_in_bytes`,
`pids/…/pids.max`), as Debian 12 hosts and Docker containers mount one or the other. Where neither is writable
(not root, or a container that mounts them read-only), boxes run without one: `available()` says so, and the
rlimits, the fresh UID and kill-by-UID still hold.
"""

from __future__ import annotations

import itertools
import os
import signal
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path("/sys/fs/cgroup")
TMPFS_ALLOWANCE = 128 << 20  # the box's /tmp and /dev/shm (64 MiB each) are memory, charged to its cgroup
PIDS = {"gl": 32 + 2 * (os.cpu_count() or 1), "py": 8}  # llvmpipe: a thread per core; bwrap: two processes
_counter = itertools.count()


@dataclass(frozen=True)
class Group:
    """One box's cgroup: a folder per hierarchy (one under v2, two under v1)."""

    folders: tuple[Path, ...]

    def join(self) -> None:
        """Move the calling process in (from the box's preexec, as root, before it drops to the box's UID)."""
        for folder in self.folders:
            (folder / "cgroup.procs").write_text(str(os.getpid()))

    def pids(self) -> set[int]:
        found: set[int] = set()
        for folder in self.folders:
            try:
                found |= {int(p) for p in (folder / "cgroup.procs").read_text().split()}
            except OSError:
                pass
        return found

    def kill(self) -> None:
        for pid in self.pids():
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass

    def remove(self, wait: float = 2.0) -> None:
        """Kill what is left and remove the folders (a cgroup can go only once its last process is reaped)."""
        end = time.monotonic() + wait
        for folder in self.folders:
            while folder.exists():
                self.kill()
                try:
                    folder.rmdir()
                except FileNotFoundError:
                    break
                except OSError:
                    if time.monotonic() > end:
                        break
                    time.sleep(0.02)


def _layout() -> tuple[str, tuple[Path, ...]] | None:
    """("v2", (unified,)) or ("v1", (memory, pids)): where this process may make a child cgroup, or None."""
    if os.geteuid() != 0:
        return None
    if (ROOT / "cgroup.controllers").is_file():
        return ("v2", (ROOT,)) if _v2_delegates(ROOT) else None
    v1 = (ROOT / "memory", ROOT / "pids")
    if all((p / "cgroup.procs").is_file() and os.access(p, os.W_OK) for p in v1):
        return "v1", v1
    return None


def _v2_delegates(parent: Path) -> bool:
    """Whether children of `parent` get the memory and pids controllers (enabling them where they are not yet:
    refused in a non-root cgroup that holds processes, v2's "no internal processes" rule)."""
    control = parent / "cgroup.subtree_control"
    try:
        missing = {"memory", "pids"} - set(control.read_text().split())
        if missing:
            control.write_text(" ".join(f"+{c}" for c in sorted(missing)))
        return {"memory", "pids"} <= set(control.read_text().split())
    except OSError:
        return False


def available() -> str | None:
    """The hierarchy boxes get their cgroup in ("v1" or "v2"), or None."""
    layout = _layout()
    return layout[0] if layout else None


def sweep(parent: int) -> int:
    """Kill and remove the boxes' cgroups of the graders `parent` started that are gone (texgl-<pid>-<parent>-<n>
    of a dead pid); how many."""
    layout = _layout()
    if layout is None:
        return 0
    names = {f.name for p in layout[1] for f in p.glob(f"texgl-*-{parent}-*") if f.is_dir()}
    gone = [n for n in names if n.split("-")[1].isdigit() and not Path(f"/proc/{n.split('-')[1]}").exists()]
    for name in gone:
        Group(tuple(parent / name for parent in layout[1] if (parent / name).is_dir())).remove()
    return len(gone)


def create(kind: str, memory: int) -> Group | None:
    """A fresh cgroup for a box of `kind` with `memory` bytes (plus its tmpfs) and PIDS[kind] processes, or None
    where none can be made. Made by the grader before the box starts, removed by `Group.remove` after it."""
    layout = _layout()
    if layout is None:
        return None
    version, parents = layout
    name = f"texgl-{os.getpid()}-{os.getppid()}-{next(_counter)}"
    limit = str(memory + TMPFS_ALLOWANCE)
    folders = tuple(parent / name for parent in parents)
    try:
        for folder in folders:
            folder.mkdir()
        if version == "v2":
            (folders[0] / "memory.max").write_text(limit)
            (folders[0] / "pids.max").write_text(str(PIDS[kind]))
        else:
            (folders[0] / "memory.limit_in_bytes").write_text(limit)
            (folders[1] / "pids.max").write_text(str(PIDS[kind]))
    except OSError:
        Group(folders).remove(wait=0)
        return None
    return Group(folders)
