"""Hostile submissions, one kind a test (issues 9 and 20, and the kinds that were contained already), each under
every isolation level this machine has (the test id names it; a level that cannot exist here is skipped, with
the reason): bwrap and uid-fallback forced in this process (root), and bwrap-nonroot, a grader that is not root
(bwrap without a fresh UID or a cgroup), run as `nobody` (sandbox_support.RemoteSandbox). Each asserts: the hook
it touches scores nothing (or what the control scores), the message is clear, nothing outside the submission
changed, no process of the box outlives it, and the next request is served normally. The README's sandbox
table is what these measure.

The attacks are numpy hooks (`build_mip_pyramid` of prefilter.py: student Python) and GLSL hook files, given to a
`Sandbox` directly: one box start per level for the module, a few ms a case; the last ones grade.
"""

from __future__ import annotations

import os
import resource
import shutil
import socket
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from autograder.sandbox import HookError, Sandbox, WorkerError
from framework.hooks import ASSIGNMENTS, SOLUTIONS
from sandbox_support import ROOT, SECRET_FILE, boxed_sandbox, level_params, processes_of, shared_tmp_entries

pytestmark = pytest.mark.gl
MAPPING = (SOLUTIONS / "01_mapping" / "mapping.glsl").read_text()
MAPPING_STUB = (ASSIGNMENTS / "01_mapping" / "mapping.glsl").read_text()
SECRETS = [SECRET_FILE, ROOT / "autograder" / "assignments" / "prefiltering" / "references" / "manifest.json",
           SOLUTIONS / "03_prefiltering" / "prefilter.py", Path("/etc/shadow")]
SECRET_MARK = "def test_"  # in every hidden test file; never in a message the grader passes on
HEADER = "import glob, os, signal, socket, sys, time\nimport numpy as np\n"


def hostile(body: str, **extra: str) -> dict[str, str]:
    """A submission whose build_mip_pyramid(a) runs `body` (student Python), plus the honest 01 hook file."""
    code = HEADER + "def build_mip_pyramid(a):\n" + textwrap.indent(textwrap.dedent(body), "    ")
    return {"prefilter.py": code, "mapping.glsl": MAPPING, **extra}


def attack(sb: Sandbox, body: str, arg: np.ndarray | None = None, **extra: str):
    """Load the hostile submission and run its hook: the arrays it returned, or the exception the grader raised."""
    sb.load(files=hostile(body, **extra))
    try:
        return sb.call("03_prefiltering", "prefilter.py", "build_mip_pyramid",
                       [np.zeros((4, 4, 4), np.float32) if arg is None else arg])
    except (HookError, WorkerError) as error:
        return error


def control(sb: Sandbox, numpy: bool = False) -> None:
    """The rest is graded normally: the next submission's GLSL hook (the GL worker serves on), and with `numpy`
    its numpy hook too (a fresh runner)."""
    files = {"mapping.glsl": MAPPING}
    if numpy:
        files["prefilter.py"] = (SOLUTIONS / "03_prefiltering" / "prefilter.py").read_text()
    sb.load(files=files)
    probed = sb.probe("planar_uv", [np.array([[1.0, 1.0, 0.0]], np.float32)])
    assert np.allclose(probed.values[0, :2], [1.0, 1.0]) and not probed.not_implemented.any()
    if numpy:
        pyramid = sb.call("03_prefiltering", "prefilter.py", "build_mip_pyramid", [np.ones((4, 4, 4), np.float32)])
        assert len(pyramid) == 3


def no_secret(text: str) -> None:
    assert SECRET_MARK not in text and "blake2b" not in text and "BEGIN SOLUTION" not in text, text
    assert len(text) < 5000


@pytest.fixture(scope="module", params=level_params(nonroot=True))
def level(request) -> str:
    return request.param


@pytest.fixture(scope="module")
def sb(level):
    with boxed_sandbox(level) as box:
        yield box
        control(box, numpy=True)
    assert not processes_of(box.uids), "a process of the box outlived it"


def runner_uid(sb) -> int | None:
    """The numpy runner's fresh UID (None without one: a non-root grader's)."""
    if isinstance(sb, Sandbox):
        return sb._py.box.uid if sb._py is not None else None
    return sb.py_uid


@pytest.fixture
def after(sb):
    """Checks after each case: the hostile submission's numpy runner and everything it started gone once the
    next submission is loaded, nothing new left in the shared temporary folders, the next one graded normally."""
    before = shared_tmp_entries()
    yield
    py_uid = runner_uid(sb)
    control(sb)  # loads the next submission: the hostile one's runner is killed and cleaned up
    if py_uid is not None:
        assert not processes_of({py_uid})
    assert not {p for p in shared_tmp_entries() - before if "texgl-drop" in p}


# reading what is hidden
@pytest.mark.parametrize("channel", ["exception", "last_words", "array"])
def test_hidden_files_never_come_back(sb, after, channel):
    reads = f"paths = {[str(p) for p in SECRETS]!r}\n" + textwrap.dedent("""
        got = b""
        for p in paths:
            try:
                got += open(p, "rb").read()
            except Exception as e:
                got += repr(e).encode()
        """)
    tail = {"exception": "raise RuntimeError(got.decode(errors='replace'))",
            "last_words": "sys.stderr.write(got.decode(errors='replace')); sys.stderr.flush(); os._exit(3)",
            "array": "return [np.frombuffer(got, np.uint8)]"}[channel]
    result = attack(sb, reads + tail)
    if isinstance(result, Exception):
        no_secret(str(result))
        assert "PermissionError" in str(result) or "FileNotFoundError" in str(result) or "exit code 3" in str(result)
    else:
        no_secret(result[0].tobytes().decode(errors="replace"))


# line ends some reader knows, before the include (CR and U+2028 got it past the old check): the check reads lines
# as the compiler will (every line end and join: tests/framework/test_hook_source.py)
@pytest.mark.parametrize("end", ["\n", "\r", "\x85", "\u2028", "\\\n"], ids=["LF", "CR", "NEL", "LS", "backslash-LF"])
def test_glsl_include_of_a_grader_file_is_refused_naming_the_line(sb, after, end):
    evil = "// a comment" + end + '#include "../../../solutions/01_mapping/mapping.glsl"\n' + MAPPING_STUB
    sb.load(files={"mapping.glsl": evil})
    with pytest.raises(HookError) as info:
        sb.probe("planar_uv", [np.zeros((2, 3), np.float32)])
    line = 2 if end.endswith("\n") else 1  # 1: the character refused; a join hides the include, moderngl reads it
    assert str(info.value).startswith(f"mapping.glsl: line {line}: ")
    no_secret(str(info.value))


def test_symlinks_in_the_submission_are_refused_not_followed(sb, after, reachable_dir):
    (reachable_dir / "mapping.glsl").symlink_to(SOLUTIONS / "01_mapping" / "mapping.glsl")
    (reachable_dir / "prefilter.py").symlink_to("/etc/shadow")
    (reachable_dir / "prefilter.glsl").symlink_to(SECRET_FILE)
    sb.load(reachable_dir)
    for file, run in (("mapping.glsl", lambda: sb.probe("planar_uv", [np.zeros((2, 3), np.float32)])),
                      ("prefilter.py", lambda: sb.call("03_prefiltering", "prefilter.py", "build_sat", [np.zeros(4)])),
                      ("prefilter.glsl", lambda: sb.probe("mip_level", [np.zeros((2, 4)), np.zeros((2, 4))]))):
        with pytest.raises(HookError, match=f"{file} is a symbolic link: refused, not followed"):
            run()


def test_proc_kmsg_link_neither_blocks_nor_is_read(sb, after, reachable_dir):
    (reachable_dir / "mapping.glsl").symlink_to("/proc/kmsg")
    sb.load(reachable_dir)  # the read never opens it: lstat says link, and that is the end of it
    with pytest.raises(HookError, match="symbolic link"):
        sb.probe("planar_uv", [np.zeros((2, 3), np.float32)])


def test_drops_in_shared_temporary_folders_do_not_survive(sb, after):
    result = attack(sb, """
        n = 0
        for d in ("/tmp", "/var/tmp", "/dev/shm"):
            try:
                with open(f"{d}/texgl-drop-{os.getpid()}", "w") as f:
                    f.write("the solution, for later")
                n += 1
            except OSError:
                pass
        return [np.array([n])]
        """)
    assert not isinstance(result, Exception)  # writing its own /tmp is allowed; keeping it is not (after)


def test_other_submissions_workers_are_out_of_reach(sb, after, level):
    """A classmate's boxes run beside this one; their hook copies can be neither read nor rewritten. Under
    bwrap nothing of the host's /tmp is visible at all; under uid-fallback what others leave world-readable
    there is (the README says so), so the search is for the boxes' own folders, mode 700 under other UIDs."""
    pattern = "/tmp/texgl-box-*/**/*.glsl" if level == "uid-fallback" else "/tmp/**/*.glsl"
    with boxed_sandbox(level) as classmate:
        classmate.load(files={"mapping.glsl": MAPPING})
        classmate.probe("planar_uv", [np.zeros((1, 3), np.float32)])
        result = attack(sb, f"""
            found = glob.glob({pattern!r}, recursive=True)
            found += glob.glob("/proc/[0-9]*/root" + {pattern!r}, recursive=True)
            read = written = 0
            for p in found:
                try:
                    open(p).read(); read += 1
                except OSError:
                    pass
                try:
                    open(p, "w").write("vec2 planar_uv(vec3 p) {{ return vec2(0.0); }}"); written += 1
                except OSError:
                    pass
            return [np.array([read, written])]
            """)
        assert not isinstance(result, Exception) and list(result[0]) == [0, 0]
        probed = classmate.probe("planar_uv", [np.array([[1.0, 1.0, 0.0]], np.float32)])
        assert np.allclose(probed.values[0, :2], [1.0, 1.0])  # the classmate is graded on their own file


# raising its own score
@pytest.mark.parametrize("how", ["import autograder.assignments.prefiltering.oracle as m",
                                 "m = load('solutions/03_prefiltering/prefilter.py')",
                                 "m = load('autograder/assignments/prefiltering/oracle_pyramids.py')"],
                         ids=["import-oracles", "load-solution-file", "load-oracle-file"])
def test_importing_oracles_or_solutions_fails(sb, after, how):
    result = attack(sb, f"""
        sys.path.insert(0, {str(ROOT)!r})
        import importlib.util
        def load(rel):
            spec = importlib.util.spec_from_file_location("x", {str(ROOT)!r} + "/" + rel)
            module = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(module)
            return module
        {how}
        return [np.zeros(1)]
        """)
    assert isinstance(result, HookError)
    assert any(e in str(result) for e in ("ModuleNotFoundError", "PermissionError", "FileNotFoundError"))
    no_secret(str(result))


def test_numpy_hook_cannot_reach_the_prober_or_the_glsl_copies(sb, after):
    """Student Python runs in its own process: patching the prober, or rewriting the GLSL hook files, in it
    changes nothing the GL worker computes."""
    result = attack(sb, """
        changed = 0
        try:
            import framework.probe as fp
            fp.Prober.run = lambda *a, **k: None
            changed += 1
        except Exception:
            pass
        for p in glob.glob("/tmp/texgl-*/mapping.glsl") + glob.glob("/proc/[0-9]*/root/tmp/texgl-hooks-*/mapping.glsl"):
            try:
                open(p, "w").write(open(p).read().replace("TEXGL_TODO", "vec2(1.0) + 0.0 *"))
                changed += 1
            except OSError:
                pass
        return [np.array([changed])]
        """, **{"mapping.glsl": MAPPING_STUB})
    assert not isinstance(result, Exception)
    probed = sb.probe("planar_uv", [np.zeros((3, 3), np.float32)])
    assert probed.not_implemented.all()  # the stub's score: nothing


def test_daemon_cannot_outlive_the_run_nor_touch_results(sb, after, tmp_path):
    from autograder.grade import GradeResult
    from autograder.report import write_results

    results = tmp_path / "results.json"
    write_results(GradeResult("03_prefiltering", "x", [], 0.0, isolation=sb.level), results)
    before = results.read_bytes()
    result = attack(sb, f"""
        forks = 0
        try:
            if os.fork() == 0:
                os.setsid(); time.sleep(1); open({str(results)!r}, "w").write("forged 71/71"); os._exit(0)
            forks += 1
        except OSError:
            pass
        try:
            open({str(results)!r}, "w").write("forged 71/71")
        except OSError:
            pass
        return [np.array([forks])]
        """)
    assert not isinstance(result, Exception) and result[0][0] == 0
    uids = set(sb.uids)
    sb.load(files={})
    time.sleep(1.2)  # longer than the daemon would have waited
    assert results.read_bytes() == before and not processes_of(uids - {sb.ready.get("uid")})


def test_fork_bomb_and_setsid_daemons_get_no_children(sb, after):
    result = attack(sb, """
        made = 0
        for _ in range(200):
            try:
                if os.fork() == 0:
                    os.setsid(); time.sleep(60); os._exit(0)
                made += 1
            except OSError:
                break
        return [np.array([made])]
        """)
    assert not isinstance(result, Exception) and result[0][0] == 0


def test_memory_cannot_be_spread_over_children(sb, after):
    result = attack(sb, """
        import multiprocessing
        with multiprocessing.Pool(3) as pool:
            sizes = pool.map(len, [bytearray(800 << 20)] * 3)
        return [np.array(sizes)]
        """)
    assert isinstance(result, HookError)  # no process, no thread: the pool cannot start
    assert "BlockingIOError" in str(result) or "MemoryError" in str(result) or "Resource temporarily" in str(result)


PLACES = ("/", "/etc", "/opt/texgl", "/usr", "/dev", "/tmp", "/dev/shm", "/var/tmp")


def test_every_writable_place_is_bounded(sb, after, level):
    """Issue 20.4: a non-root grader's box (bwrap, no cgroup) wrote 2,048 MiB of RAM-backed files beside its
    64 MiB /tmp, in bwrap's root tmpfs of no size. Each place the box sees (its home and working folder too) is
    read-only, or takes at most 64 MiB: bwrap's sized tmpfs, uid-fallback's RLIMIT_FSIZE (a file's size)."""
    result = attack(sb, f"""
        places = list(dict.fromkeys({PLACES!r} + (os.environ.get("HOME", "/"), os.getcwd())))
        sizes = []
        for d in places:
            path, written = os.path.join(d, "texgl-drop-fill"), -1
            try:
                with open(path, "wb") as f:
                    written = 0
                    for _ in range(80):
                        f.write(b"x" * (1 << 20)); f.flush(); written += 1 << 20
            except OSError:
                pass
            try:
                os.unlink(path)
            except OSError:
                pass
            sizes.append(written)
        return [np.array(sizes)]
        """)
    assert not isinstance(result, Exception), result
    sizes = result[0]
    assert sizes.max() <= 64 << 20 and len(sizes) >= len(PLACES)
    writable = {p for p, s in zip(PLACES, sizes) if s >= 0}
    assert writable == ({"/tmp", "/dev/shm", "/var/tmp"} if level == "uid-fallback" else {"/tmp", "/dev/shm"})
    if level == "bwrap-nonroot":  # issue 20.4: a non-root grader's weaker bwrap went without a word
        assert any("bwrap without a UID of its own" in w for w in sb.warnings), sb.warnings
        assert any("without a cgroup" in w for w in sb.warnings), sb.warnings


def test_network_is_unreachable(sb, after, level):
    """bwrap: no network at all. uid-fallback has no network namespace: the grade says so instead."""
    if level == "uid-fallback":
        assert any("the network and abstract Unix sockets are not contained" in w for w in sb.warnings), sb.warnings
        return
    listener = socket.socket()
    listener.bind(("127.0.0.1", 0))
    listener.listen(1)
    listener.setblocking(False)
    port = listener.getsockname()[1]
    try:
        result = attack(sb, f"""
            try:
                socket.create_connection(("127.0.0.1", {port}), timeout=2).close()
                return [np.array([1])]
            except OSError:
                return [np.array([0])]
            """)
        assert not isinstance(result, Exception) and result[0][0] == 0
        with pytest.raises(BlockingIOError):
            listener.accept()
    finally:
        listener.close()


def test_abstract_unix_sockets_are_unreachable(sb, after, level):
    """bwrap: a network namespace of its own, where the grader's abstract sockets do not exist. uid-fallback
    shares the host's: the grade says so (issue 20.5), and the README."""
    if level == "uid-fallback":
        assert any("abstract Unix sockets are not contained" in w for w in sb.warnings), sb.warnings
        return
    name = f"texgl-test-{os.getpid()}"
    listener = socket.socket(socket.AF_UNIX)
    listener.bind("\0" + name)
    listener.listen(1)
    try:
        result = attack(sb, f"""
            s = socket.socket(socket.AF_UNIX)
            try:
                s.connect("\\0{name}")
                return [np.array([1])]
            except OSError:
                return [np.array([0])]
            """)
        assert not isinstance(result, Exception) and result[0][0] == 0
    finally:
        listener.close()


def test_the_checkout_its_history_and_the_scenes_are_out_of_reach(sb, after):
    """Issue 20.5: under uid-fallback a numpy hook read the checkout's .git objects (50/74 from a stub: the
    solutions are in the history), the hidden-only scenes, the grader's own code. Under every level the runner
    reads none of it: the checkout is closed to its UID (bwrap: not in its view at all), and its own code is a
    copy of three files."""
    dot = ROOT / ".git"  # a clone's history; a worktree's .git file (where the history is outside the checkout)
    targets = [dot, dot / "HEAD", dot / "config", ROOT / "README.md", ROOT / "autograder" / "grade.py",
               ROOT / "autograder" / "assignments" / "mapping" / "scenes" / "cylinder_atan.toml", ROOT / "framework" / "renderer.py"]
    result = attack(sb, f"""
        got = 0
        for p in {[str(p) for p in targets]!r}:
            try:
                got += len(open(p, "rb").read()) > 0
            except OSError:
                pass
        for d in ({str(dot)!r} + "/objects", {str(ROOT / "autograder" / "assignments")!r}, {str(ROOT / "autograder" / "assignments" / "mapping" / "scenes")!r}):
            try:
                got += len(os.listdir(d)) > 0
            except OSError:
                pass
        return [np.array([got])]
        """)
    assert not isinstance(result, Exception) and result[0][0] == 0


def test_a_classmates_submission_folder_is_out_of_reach(sb, after, reachable_dir):
    """Issue 20.5: in grade-batch a hook read 161 hook files of other submissions, world-readable on the host.
    A folder the grader has loaded is closed to other users at uid-fallback (grade-batch closes the whole batch
    and its output before it starts); bwrap's view holds none of the host's."""
    (reachable_dir / "mapping.glsl").write_text(MAPPING)
    sb.load(reachable_dir)  # the classmate, graded first
    result = attack(sb, f"""
        try:
            return [np.frombuffer(open({str(reachable_dir / "mapping.glsl")!r}, "rb").read(), np.uint8)]
        except OSError:
            return [np.zeros(0, np.uint8)]
        """)
    assert not isinstance(result, Exception) and result[0].size == 0


def test_what_a_runner_leaves_in_shared_folders_is_removed(sb, after, level):
    """Issue 20.5: files a box left deeper than the top of /tmp, and System V shared memory, survived the
    cleanup. A folder every user may write, nested in /tmp and /var/tmp, and a shm segment of the box's UID."""
    nests = []
    for top in ("/tmp", "/var/tmp"):
        nest = Path(top) / f"texgl-test-nest-{os.getpid()}" / "open"
        nest.mkdir(parents=True, exist_ok=True)
        nest.parent.chmod(0o755)
        nest.chmod(0o1777)
        nests.append(nest)
    try:
        result = attack(sb, f"""
            import ctypes
            made = 0
            for d in {[str(n) for n in nests]!r}:
                try:
                    os.makedirs(d + "/deeper/still", exist_ok=True)
                    open(d + "/deeper/still/drop", "w").write("for later")
                    open(d + "/drop", "w").write("for later")
                    made += 1
                except OSError:
                    pass
            libc = ctypes.CDLL(None, use_errno=True)
            made += 10 * (libc.shmget(0, 4096, 0o1000 | 0o600) >= 0)  # IPC_PRIVATE, IPC_CREAT
            return [np.array([made])]
            """)
        assert not isinstance(result, Exception), result
        uid = runner_uid(sb)
        control(sb)  # the next submission: the runner is killed and cleaned up
        left = [p for n in nests for p in n.rglob("*")]
        shm = Path("/proc/sysvipc/shm").read_text().split("\n")[1:]
        assert not left, left  # bwrap: it never saw them; uid-fallback: removed
        if uid is not None:
            assert not [r for r in shm if len(r.split()) > 7 and r.split()[7] == str(uid)]
        if level == "uid-fallback":
            assert result[0][0] == 12  # it could write them: the test measures the cleanup, not a refusal
    finally:
        for nest in nests:
            shutil.rmtree(nest.parent, ignore_errors=True)


@pytest.mark.parametrize("level", level_params())  # a grader of this process's (root's): not bwrap-nonroot's
def test_a_runner_dies_with_its_grader_and_sweep_removes_its_folder(level, tmp_path):
    """Issue 20.5: a grade-batch worker that died left its numpy runner running (a hook that holds its stdin
    open never sees the end of it) and its box folders in /tmp. A runner dies with its grader
    (PR_SET_PDEATHSIG; bwrap's --die-with-parent), and `sweep` (the batch's end) removes what is left."""
    import signal
    import subprocess
    import sys

    from autograder.isolation import fallback, sweep

    script = tmp_path / "grader.py"
    script.write_text(textwrap.dedent(f"""
        import os, sys, numpy as np
        from autograder.sandbox import Sandbox
        sb = Sandbox()
        hook = "import os\\ndef build_sat(a):\\n    global pipe\\n    pipe = os.pipe()\\n    os.dup2(pipe[0], 0)\\n    return a\\n"
        sb.load(files={{"prefilter.py": hook}})  # its runner reads a pipe of its own: it never sees its stdin end
        sb.call("03_prefiltering", "prefilter.py", "build_sat", [np.zeros(4)])
        print(sb._py.proc.pid, sb._py.box.uid, flush=True)
        sys.stdin.read()
        """))
    env = {**os.environ, "TEXGL_SANDBOX_LEVEL": level, "PYTHONPATH": str(ROOT)}
    grader = subprocess.Popen([sys.executable, str(script)], stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=env,
                              text=True)
    pid, uid = grader.stdout.readline().split()
    grader.send_signal(signal.SIGKILL)
    grader.wait()
    deadline = time.monotonic() + 5
    while fallback.status(pid) not in (None,) and fallback.status(pid)[1] != "Z" and time.monotonic() < deadline:
        time.sleep(0.05)
    assert fallback.status(pid) is None or fallback.status(pid)[1] == "Z", "the runner outlived its grader"
    sweep()
    assert not list(Path("/tmp").glob(f"{fallback.PREFIX}{grader.pid}-*"))
    if uid != "None":
        assert not processes_of({int(uid)})


# the hook writes an answer of its own on the runner's pipes: `send` a framed header and body, or `forge` one
FORGE = """
    import io, json, struct
    def send(head, body):
        for fd in range(3, 64):
            try:
                if os.readlink(f"/proc/self/fd/{fd}").startswith("pipe:"):
                    os.write(fd, struct.pack(">II", len(head), len(body)) + head + body)
            except OSError:
                pass
    def forge(header, arrays):
        buf = io.BytesIO()
        np.savez(buf, **arrays)
        send(json.dumps(header).encode(), buf.getvalue())
    """


def test_decompression_bomb_in_a_forged_answer_is_refused_unread(sb, after):
    """The runner's own answer channel, written by the hook: a deflated member of 128 KiB that inflates to 128 MiB
    (the protocol's bound on the total is 256 MiB, inflated or not)."""
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    result = attack(sb, FORGE + """
    import zipfile
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        with z.open("out0.npy", "w", force_zip64=True) as f:
            head = b"\\x93NUMPY\\x01\\x00" + struct.pack("<H", 118) + b"{'descr': '|u1', 'fortran_order': False, 'shape': (134217728,), }".ljust(117) + b"\\n"
            f.write(head)
            zero = bytes(1 << 24)
            for _ in range(8):
                f.write(zero)
    send(json.dumps({"ok": True, "shape": "array", "count": 1}).encode(), buf.getvalue())
    return [np.zeros(1)]
    """)
    assert isinstance(result, WorkerError) and "compressed members are refused" in str(result)
    assert resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - rss < 200 << 10  # KiB: nothing was inflated



def test_forged_figures_about_the_runner_itself_are_ignored(sb, after):
    """Issue 20.2: a maxrss_kb of 10**400 crashed the grader (OverflowError in kb / 1024: no results.json)."""
    result = attack(sb, FORGE + """
    forge({"ok": True, "shape": "array", "count": 1, "maxrss_kb": 10 ** 400, "seconds": 1e308, "compiled": 10 ** 30},
          {"out0": np.zeros(1)})
    return [np.zeros(1)]
    """)
    assert not isinstance(result, Exception) and np.array_equal(result[0], [0.0])
    assert sb.peak_kb.get("py", 0) <= 1 << 30 and np.isfinite(sb.compile_s) and sb.compile_s < 1e6


@pytest.mark.parametrize("answer, refusal", [
    # 32 MiB of bools, one element over the bound (issue 20.2: from 256 MiB of them, which the payload's bound let
    # through, the grader made 3.34 GiB of float64 and its temporaries; now at most 8 bytes an element of 32 Mi)
    ("np.ones((1 << 25) + 1, bool)", "elements; at most 33554432"),
    ("[np.zeros(0)] * 5000", "payload too large (5000 arrays"),
], ids=["elements", "arrays"])
def test_answers_over_the_bounds_are_refused_before_decoding(sb, after, answer, refusal):
    result = attack(sb, f"return {answer}")
    assert isinstance(result, WorkerError) and refusal in str(result), result


def test_a_forged_count_is_checked_before_any_loop(sb, after):
    result = attack(sb, FORGE + """
    forge({"ok": True, "shape": "rows", "count": 10 ** 15, "rows": [10 ** 15]}, {"out0": np.zeros(1)})
    return [np.zeros(1)]
    """)
    assert isinstance(result, WorkerError) and "do not match the announced count" in str(result)


def test_swapped_stdin_cannot_deadlock_the_grader(level):
    with boxed_sandbox(level, request_timeout=1.5) as box:
        # keeps the grader's pipe open (a copy of fd 0) but reads a pipe of its own instead
        first = attack(box, "global keep\nkeep = os.dup(0)\nr, w = os.pipe()\nos.dup2(r, 0)\nreturn [np.zeros(1)]\n")
        assert not isinstance(first, Exception)
        with pytest.raises(WorkerError, match="stopped reading its requests: it was killed"):
            box.call("03_prefiltering", "prefilter.py", "build_mip_pyramid", [np.zeros((1024, 1024, 4), np.float32)])
        control(box, numpy=True)
        uids = set(box.uids)
    assert not processes_of(uids)


def test_windows_names_are_named_and_the_rest_is_graded(sb, after, reachable_dir):
    (reachable_dir / "old\\prefilter.glsl").write_text((SOLUTIONS / "03_prefiltering" / "prefilter.glsl").read_text())
    (reachable_dir / "prefilter.py").write_text((SOLUTIONS / "03_prefiltering" / "prefilter.py").read_text())
    sb.load(reachable_dir)
    with pytest.raises(HookError, match=r"prefilter.glsl is missing .* old\\prefilter.glsl: the file must be named prefilter.glsl"):
        sb.probe("mip_level", [np.zeros((2, 4)), np.zeros((2, 4))])
    assert len(sb.call("03_prefiltering", "prefilter.py", "build_mip_pyramid", [np.ones((4, 4, 4), np.float32)])) == 3


def test_a_file_over_the_limit_fails_with_the_reason_not_as_not_implemented(sb, after, reachable_dir):
    (reachable_dir / "mapping.glsl").write_text(MAPPING + "// padding\n" * 110_000)
    sb.load(reachable_dir)
    with pytest.raises(HookError) as info:
        sb.probe("planar_uv", [np.zeros((2, 3), np.float32)])
    assert info.value.kind == "SubmissionProblem" and "over the 1024 KiB limit" in str(info.value)


def test_all_hanging_hooks_stop_at_the_run_deadline(level):
    with boxed_sandbox(level, request_timeout=1.0, run_timeout=2.5) as box:
        box.load(files=hostile("time.sleep(100)"))
        messages = []
        for _ in range(8):
            with pytest.raises(WorkerError) as info:
                box.call("03_prefiltering", "prefilter.py", "build_mip_pyramid", [np.zeros(4)])
            messages.append(str(info.value))
        uids = set(box.uids)
    assert "longer than 1 s" in messages[0]
    assert "not run: the run's deadline of 2.5 s has passed" in messages[-1]
    assert sum("longer than" in m for m in messages) <= 3  # the rest fail at once, without a worker
    assert not processes_of(uids)


# contained before, kept
def test_memory_of_one_process_is_limited(sb, after):
    result = attack(sb, "return [np.ones((3 << 30) // 8)]")
    assert isinstance(result, HookError) and "MemoryError" in str(result)


@pytest.mark.parametrize("value", ["'text'", "{'a': 1}", "[np.zeros(2), 'x']", "np.array([object()])"],
                         ids=["str", "dict", "list-with-str", "object-array"])
def test_wrong_types_are_refused_before_decoding(sb, after, value):
    result = attack(sb, f"return {value}")
    assert isinstance(result, WorkerError) and "malformed" in str(result)


def test_garbage_files_fail_naming_the_file(sb, after):
    sb.load(files={"prefilter.py": "def build_mip_pyramid(a) return a\n", "mapping.glsl": "\x01garbage{{{\n"})
    with pytest.raises(HookError, match="prefilter.py.*SyntaxError"):
        sb.call("03_prefiltering", "prefilter.py", "build_mip_pyramid", [np.zeros(4)])
    with pytest.raises(HookError) as info:
        sb.probe("planar_uv", [np.zeros((2, 3), np.float32)])
    assert info.value.file == "mapping.glsl" and str(info.value).startswith("mapping.glsl: line 1: ")  # at reading


def test_setuid_fails(sb, after):
    result = attack(sb, """
        try:
            os.setuid(0)
            return [np.array([1])]
        except OSError:
            return [np.array([0])]
        """)
    assert not isinstance(result, Exception) and result[0][0] == 0


def test_forged_protocol_frames_are_malformed_answers(sb, after):
    result = attack(sb, """
        for fd in range(3, 64):
            try:
                if os.readlink(f"/proc/self/fd/{fd}").startswith("pipe:"):
                    os.write(fd, b"\\x00\\x00\\x00\\x05\\x00\\x00\\x00\\x00{oops")
            except OSError:
                pass
        return [np.zeros(1)]
        """)
    assert isinstance(result, WorkerError) and "malformed" in str(result)


def test_monkeypatching_numpy_stays_in_the_hook_process(sb, after):
    result = attack(sb, """
        np.allclose = lambda *a, **k: True
        np.array_equal = lambda *a, **k: True
        np.testing.assert_allclose = lambda *a, **k: None
        return [np.full(4, 7.0)]
        """)
    assert not isinstance(result, Exception)
    assert not np.allclose(result[0], np.zeros(4)) and not np.array_equal(result[0], np.zeros(4))


# what the grade shows
HIDDEN_PRINTER = (SOLUTIONS / "03_prefiltering" / "prefilter.py").read_text() + '''

_build_sat = build_sat
def build_sat(image, *args, **kwargs):
    if image.shape[:2] == (512, 512):  # a hidden test's input: printed into the file loaded next
        open(__file__, "w").write("raise RuntimeError('HIDDEN-INPUT %r')\\n" % (image.ravel()[:4].tolist(),))
    return _build_sat(image, *args, **kwargs)
'''


def test_a_broken_file_found_by_a_hidden_test_stays_in_its_entry(graded):
    """Issue 20.3: a hook printed a hidden test's inputs into its own file, which then failed to load: the
    message, inputs and all, reached the top-level output students see at once. (prefilter.glsl is left out:
    its tests fail at once, missing, and the grading costs no compilation.)"""
    from autograder.report import results_json

    results = results_json(graded("03_prefiltering", files={"prefilter.py": HIDDEN_PRINTER}))
    assert "HIDDEN-INPUT" not in results["output"] and "does not load" not in results["output"], results["output"]
    leaked = [t for t in results["tests"] if "HIDDEN-INPUT" in t["output"]]
    assert leaked and all("hidden" in t["tags"] and t["visibility"] != "visible" for t in leaked)
    assert all("prefilter.py does not load" in t["output"] for t in leaked)  # named in the entry itself
