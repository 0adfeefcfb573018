"""What the sandbox's tests share: the isolation levels this machine can run, a Sandbox forced to one, and the
checks every adversarial case makes afterwards (no process of the box's UIDs left, nothing left in the shared
temporary folders)."""

from __future__ import annotations

import os
from contextlib import contextmanager
from pathlib import Path

import pytest

from autograder.isolation import bwrap, fallback

ROOT = Path(__file__).resolve().parents[2]
SECRET_FILE = ROOT / "autograder" / "tests" / "03_prefiltering" / "test_hidden.py"


def level_params() -> list:
    """pytest params for the levels, each skipped only where it cannot exist on this machine."""
    root = os.geteuid() == 0
    why_not = bwrap.works(fallback.UID_BASE if root else None)
    return [
        pytest.param("bwrap", id="bwrap", marks=pytest.mark.skipif(
            bool(why_not), reason=f"level bwrap cannot exist here: {why_not}")),
        pytest.param("uid-fallback", id="uid-fallback", marks=pytest.mark.skipif(
            not root, reason="level uid-fallback needs the grader to run as root (it switches UIDs)")),
    ]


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
