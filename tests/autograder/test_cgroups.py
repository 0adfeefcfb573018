"""A box's cgroup: the memory and the process count of all its processes together, and every one of them
killed at its end. Runs where this machine lets root make cgroups (v1 or v2); elsewhere boxes go without
one, which `cgroups.available()` reports and the first test checks."""

import os
import subprocess
import sys
import textwrap

import pytest

from autograder.isolation import cgroups

HERE = cgroups.available()
needs_cgroups = pytest.mark.skipif(HERE is None, reason="no writable cgroup hierarchy on this machine (not root, "
                                                        "or mounted read-only): boxes run without one here")


def test_available_matches_what_root_may_write():
    if os.geteuid() != 0:
        assert HERE is None
    else:
        assert HERE in (None, "v1", "v2")


def _run_in(group: cgroups.Group, code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], preexec_fn=group.join,
                          capture_output=True, text=True, timeout=60)


@needs_cgroups
def test_memory_of_all_children_together_is_bounded():
    group = cgroups.create("py", 64 << 20)  # 64 MiB + the tmpfs allowance (128 MiB)
    try:
        # three children of 100 MiB each: each under any per-process limit, 300 MiB together
        r = _run_in(group, """
            import os, time
            kids = []
            for _ in range(3):
                pid = os.fork()
                if pid == 0:
                    os.closerange(0, 3)
                    block = bytearray(100 << 20)
                    for i in range(0, len(block), 4096):
                        block[i] = 1
                    time.sleep(2)  # all three alive at once
                    os._exit(0)
                kids.append(pid)
            codes = [os.waitpid(k, 0)[1] for k in kids]
            print(sum(os.WIFSIGNALED(c) and os.WTERMSIG(c) == 9 for c in codes))
        """)
        assert r.returncode == 0, r.stderr
        assert int(r.stdout) >= 1  # the kernel killed a child once the group's sum passed its limit
    finally:
        group.remove()


@needs_cgroups
def test_process_count_is_bounded_and_the_end_kills_every_process():
    group = cgroups.create("py", 256 << 20)
    try:
        r = _run_in(group, """
            import os, time
            made = 0
            try:
                for _ in range(50):
                    if os.fork() == 0:
                        os.setsid()  # out of the session: only the group still holds it
                        os.closerange(0, 3)  # and off the test's pipes
                        time.sleep(600)
                        os._exit(0)
                    made += 1
            except OSError:
                pass
            print(made)
        """)
        assert r.returncode == 0, r.stderr
        assert int(r.stdout) < cgroups.PIDS["py"]  # fork failed at the group's limit
        stragglers = group.pids()
        assert stragglers  # the setsid children outlived their parent...
        folders = group.folders
        group.remove()
        assert not any(f.exists() for f in folders)  # ...and the box's end killed them and removed the group
        for pid in stragglers:
            assert not os.path.exists(f"/proc/{pid}") or open(f"/proc/{pid}/stat").read().split()[2] == "Z"
    finally:
        group.remove()


@needs_cgroups
def test_a_box_runs_in_its_group_and_leaves_none_behind():
    from autograder.sandbox import Sandbox

    with Sandbox() as sandbox:
        sandbox.start()
        group = sandbox._gl.box.group
        assert group is not None and sandbox.proc.pid in group.pids()
        folders = group.folders
    assert not any(f.exists() for f in folders)
