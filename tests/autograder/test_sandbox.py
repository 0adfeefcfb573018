"""The sandbox's parts: what a submission is (submission.py), what the grader decodes (protocol.py), the levels
(isolation/), the two workers and their limits and deadlines (sandbox.py, channel.py), the reports' atomic
writes. The hostile submissions are in test_adversarial.py."""

from __future__ import annotations

import io
import os
import resource
import stat
import struct
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

from autograder.protocol import MAX_PAYLOAD, ProtocolError, decode_arrays, flatten, unflatten
from autograder.submission import MAX_FILE, check_glsl, from_files, read_submission
from framework.hooks import ASSIGNMENTS, ROOT, SOLUTIONS
from sandbox_support import forced_level, level_params

MAPPING = (SOLUTIONS / "01_mapping" / "mapping.glsl").read_text()


# what a submission is
def test_folder_reader_takes_exact_names_only_and_names_the_rest(tmp_path):
    (tmp_path / "mapping.glsl").write_text(MAPPING)
    (tmp_path / "Mapping.glsl").write_text(MAPPING)
    (tmp_path / "old\\prefilter.glsl").write_text("x")
    (tmp_path / "README.md").write_text("hi")
    (tmp_path / "helpers.py").write_text("x = 1")
    sub = read_submission(tmp_path)
    assert set(sub.files) == {"mapping.glsl"} and not sub.problems
    notes = "\n".join(sub.notes)
    assert "Mapping.glsl: ignored (the mapping.glsl of the top level is the one graded)" in notes
    assert "old\\prefilter.glsl: the file must be named prefilter.glsl" in notes
    assert "helpers.py: not a hook file of any assignment (ignored)" in notes
    assert "README.md" not in notes  # not code: ignored without a word


def test_missing_file_is_missing_with_the_expected_names_never_the_stub(tmp_path):
    (tmp_path / "Mapping.glsl").write_text(MAPPING)
    sub = read_submission(tmp_path)
    reason = sub.reason("mapping.glsl")
    assert "mapping.glsl is missing from the submission (expected for 01_mapping: mapping.glsl)" in reason
    assert reason.endswith("; Mapping.glsl: the file must be named mapping.glsl")
    assert "prefilter.glsl, prefilter.py" in sub.reason("prefilter.py")


@pytest.mark.parametrize("kind", ["symlink", "fifo", "folder", "too_large", "not_utf8"])
def test_folder_reader_refuses_what_is_not_a_small_regular_text_file(tmp_path, kind):
    target = tmp_path / "mapping.glsl"
    if kind == "symlink":
        target.symlink_to(SOLUTIONS / "01_mapping" / "mapping.glsl")
        expected = "is a symbolic link: refused, not followed"
    elif kind == "fifo":
        os.mkfifo(target)  # opening it for reading would block forever without O_NONBLOCK
        expected = "is a FIFO"
    elif kind == "folder":
        target.mkdir()
        expected = "is a folder"
    elif kind == "too_large":
        target.write_text("// x\n" * (MAX_FILE // 5 + 10))
        expected = "over the 1024 KiB limit"
    else:
        target.write_bytes(b"\xff\xfe vec2 planar_uv")
        expected = "is not UTF-8 text"
    sub = read_submission(tmp_path)
    assert "mapping.glsl" not in sub.files and expected in sub.reason("mapping.glsl")


@pytest.mark.parametrize("line, directive", [('#include "../../solutions/01_mapping/mapping.glsl"', "include"),
                                             ("  #  version 460", "version"), ("#line 1 7", "line"),
                                             ("#extension GL_ARB_shading_language_include : require", "extension"),
                                             ("#inc\\\nlude \"/etc/passwd\"", "include")])
def test_glsl_directives_are_refused_naming_the_line(line, directive):
    text = "// a hook\n\n" + line + "\nvec2 planar_uv(vec3 p) { return p.xy; }\n"
    assert check_glsl("mapping.glsl", text).startswith(f"mapping.glsl: line 3: #{directive} is not allowed")
    assert "mapping.glsl" not in from_files({"mapping.glsl": text}).files


def test_the_support_pieces_may_be_included_by_name():
    stub = (ASSIGNMENTS / "03_prefiltering" / "prefilter.glsl").read_text()
    assert '#include "prefilter_support.glsl"' in stub and check_glsl("prefilter.glsl", stub) is None
    assert check_glsl("x.glsl", '#include "nope_support.glsl"\n')  # not a piece of the framework


# what the grader decodes
def _zip(members: dict[str, bytes], compress=zipfile.ZIP_STORED) -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compress) as z:
        for name, data in members.items():
            z.writestr(name, data)
    return buf.getvalue()


def _npy(array: np.ndarray) -> bytes:
    buf = io.BytesIO()
    np.save(buf, array)
    return buf.getvalue()


def test_decoder_refuses_bombs_lies_and_objects():
    ok = decode_arrays(_zip({"a.npy": _npy(np.arange(3.0))}))
    assert np.array_equal(ok["a"], [0, 1, 2])
    bomb = _zip({"a.npy": _npy(np.zeros(1 << 22, np.uint8))}, zipfile.ZIP_DEFLATED)  # 4 MiB in ~4 KiB
    with pytest.raises(ProtocolError, match="compressed members are refused"):
        decode_arrays(bomb)
    liar = _npy(np.zeros(4, np.float64)).replace(b"'shape': (4,)", b"'shape': (9,)")
    with pytest.raises(ProtocolError, match="its data is 32 bytes"):
        decode_arrays(_zip({"a.npy": liar}))
    with pytest.raises(ProtocolError, match="not a plain numeric type"):
        decode_arrays(_zip({"a.npy": _npy(np.array(["text"]))}))
    with pytest.raises(ProtocolError, match="bad payload"):
        decode_arrays(b"PK\x03\x04 not a zip")


def test_decoder_bounds_the_total_size_before_reading():
    big = zipfile.ZipInfo("a.npy")
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        z.writestr(big, b"")
    data = bytearray(buf.getvalue())
    # claim a member of MAX_PAYLOAD + 1 bytes in the central directory: refused from the directory alone
    cd = data.rfind(b"PK\x01\x02")
    data[cd + 24:cd + 28] = struct.pack("<I", MAX_PAYLOAD + 1)
    with pytest.raises(ProtocolError):
        decode_arrays(bytes(data))


def test_decoder_measures_the_zip_directory_before_zipfile_reads_it():
    good = _zip({"a.npy": _npy(np.arange(3.0))})
    end = len(good) - 22  # the end record: entries at +10, directory size at +12, its offset at +16
    for field, value, refusal in ((10, struct.pack("<H", 5000), "5000 arrays"),
                                  (12, struct.pack("<L", 1 << 27), "its directory claims"),
                                  (16, struct.pack("<L", 0), "its directory claims")):
        forged = bytearray(good)
        forged[end + field:end + field + len(value)] = value
        with pytest.raises(ProtocolError, match=refusal):
            decode_arrays(bytes(forged))
    with pytest.raises(ProtocolError, match="no zip end record"):
        decode_arrays(good + b"trailing")
    with pytest.raises(ProtocolError, match="not a plain numeric type"):  # 16 bytes an element: over the bound
        decode_arrays(_zip({"a.npy": _npy(np.zeros(2, np.longdouble))}))


def test_counts_are_checked_before_they_drive_a_loop():
    a = np.arange(4.0)
    for meta in ({"shape": "list", "count": 10 ** 15}, {"shape": "rows", "count": 1, "rows": [10 ** 15, -10 ** 15 + 1]},
                 {"shape": "rows", "count": 1, "rows": [0] * 5000 + [1]}):
        with pytest.raises(ProtocolError):
            unflatten(meta, {"out0": a})


def test_the_grader_own_address_space_is_bounded_while_it_grades():
    from autograder.isolation import grader

    before = resource.getrlimit(resource.RLIMIT_AS)
    with grader.bounded() as limit:
        assert limit <= grader.address_space() + grader.HEADROOM
        with pytest.raises(MemoryError):
            bytearray(grader.HEADROOM + (256 << 20))
    assert resource.getrlimit(resource.RLIMIT_AS) == before
    assert len(bytearray(64 << 20)) == 64 << 20


def test_results_flatten_and_unflatten():
    a = np.arange(4.0)
    for value in (a, [a, a[:2]], (a, np.ones(4)), [[a], [a, a]]):
        meta, arrays = flatten(value)
        back = unflatten(meta, arrays)
        assert type(back) is type(value)
    with pytest.raises(ProtocolError):
        unflatten({"shape": "rows", "rows": [5], "count": 1}, {"out0": a})


# the workers
@pytest.fixture(scope="module", params=level_params())
def boxed(request):
    from autograder.sandbox import Sandbox

    with forced_level(request.param):
        with Sandbox(request_timeout=5.0) as sb:
            yield sb


def test_level_is_recorded_and_the_worker_is_someone_else(boxed):
    boxed.load(files={"mapping.glsl": MAPPING})
    assert not boxed.probe("planar_uv", [np.zeros((2, 3), np.float32)]).not_implemented.any()
    assert boxed.ready["level"] == boxed.level and boxed.ready["backend"] in ("egl", "osmesa")  # GL in the box
    if os.geteuid() == 0:  # a fresh UID per box, never root, never another submission's
        assert boxed.ready["uid"] >= 60000 and boxed.ready["uid"] in boxed.uids


def test_numpy_hook_call_shapes_and_stub(boxed):
    from autograder.sandbox import HookError, WorkerError

    code = ("import numpy as np\n"
            "def build_mip_pyramid(a):\n    return [2 * a, a[:1]]\n"
            "def build_sat(a):\n    raise NotImplementedError('build_sat')\n"
            "def build_rip_map(a):\n    return [[a, a[:1]], [a[:2]]]\n"
            "def sneaky(a):\n    return np.array([object()])\n")
    boxed.load(files={"prefilter.py": code})
    out = boxed.call("03_prefiltering", "prefilter.py", "build_mip_pyramid", [np.arange(4.0)])
    assert np.array_equal(out[0], [0, 2, 4, 6]) and len(out) == 2
    rows = boxed.call("03_prefiltering", "prefilter.py", "build_rip_map", [np.arange(4.0)])
    assert [len(r) for r in rows] == [2, 1] and np.array_equal(rows[1][0], [0, 1])
    with pytest.raises(HookError) as info:
        boxed.call("03_prefiltering", "prefilter.py", "build_sat", [np.arange(4.0)])
    assert info.value.kind == "NotImplementedError"
    with pytest.raises(WorkerError, match="malformed"):  # an object array is refused before it is decoded
        boxed.call("03_prefiltering", "prefilter.py", "sneaky", [np.arange(4.0)])


def test_worker_limits(boxed):
    boxed.load(files={"mapping.glsl": MAPPING})
    boxed.probe("planar_uv", [np.zeros((2, 3), np.float32)])
    from autograder.isolation.fallback import children

    box, todo = [], [boxed.proc.pid]  # the GL box: its process and all below it (bwrap's, then the worker)
    while todo:
        box.append(todo.pop())
        todo += children(box[-1])
    limits = {Path(f"/proc/{pid}/limits").read_text() for pid in box}
    assert len(box) >= 1 and all("1610612736" in text for text in limits)  # RLIMIT_AS, 1.5 GiB, for each
    # no Mesa disk cache: one submission's entries could be read by the next one this worker serves
    assert all(b"MESA_SHADER_CACHE_DISABLE=true" in Path(f"/proc/{pid}/environ").read_bytes().split(b"\0")
               for pid in box)


def test_boxes_compile_with_4_wide_vectors_unless_the_graders_environment_sets_a_width(monkeypatch):
    from autograder.isolation import _env

    monkeypatch.delenv("LP_NATIVE_VECTOR_WIDTH", raising=False)
    assert _env({})["LP_NATIVE_VECTOR_WIDTH"] == "128"
    monkeypatch.setenv("LP_NATIVE_VECTOR_WIDTH", "256")  # passed through (ENV_KEEP): the grader's choice wins
    assert _env({})["LP_NATIVE_VECTOR_WIDTH"] == "256"


def test_endless_loop_is_killed_on_the_wall_clock_and_the_next_request_is_served(boxed):
    from autograder.sandbox import WorkerError

    # within the loop budget (30000 iterations, hook_support.glsl: a longer loop is refused at once, as an endless
    # one would be) but slow: ten sines each, on 2^16 inputs
    spin = MAPPING.replace("return (p.xy + 1.0) * 0.5;", "vec2 q = p.xy; for (int k = 0; k < 30000; k++) { "
                           + "q = sin(q * 1.0001); " * 10 + "} return q;")
    boxed.load(files={"mapping.glsl": spin})
    boxed.probe("planar_uv", [np.zeros((1, 3), np.float32)])  # compiles: the long loop runs per input
    started, private = boxed.started, boxed._gl.box.private
    with pytest.raises(WorkerError, match="longer than 5 s"):
        boxed.probe("planar_uv", [np.zeros((1 << 16, 3), np.float32)])
    assert private is None or not private.exists()  # a killed worker's folder goes with it (bwrap: its tmpfs)
    boxed.load(files={"mapping.glsl": MAPPING})
    assert not boxed.probe("planar_uv", [np.zeros((4, 3), np.float32)]).not_implemented.any()
    assert boxed.started == started + 1


def test_render_asks_the_numpy_runner_for_the_builders(boxed):
    """03's renders need build_rip_map: the GL worker asks, the runner computes, the GL worker uploads."""
    from autograder.assignments import get

    boxed.load(SOLUTIONS / "03_prefiltering")
    pixels = boxed.render(get("03_prefiltering").scenes / "rip_plane.toml", (32, 32))
    assert pixels.shape == (32, 32, 4) and np.isfinite(pixels).all() and pixels[..., :3].max() > 0


def test_uid_fallback_closes_the_checkout_but_the_venv(tmp_path):
    """Issue 20.5: a box read the checkout's .git objects (the solutions are in the history). Every entry of the
    checkout is closed to other users but the folders on the way to the venv; the secret folders file by file."""
    from autograder.isolation import fallback

    root = tmp_path / "checkout"
    for rel in ("solutions/01/mapping.glsl", "framework/camera.py", "README.md", ".venv/lib/site/numpy.py",
                ".venv/bin/python", ".git/objects/ab/cdef"):
        (root / rel).parent.mkdir(parents=True, exist_ok=True)
        (root / rel).write_text("x")
    for path in [root, *root.rglob("*")]:
        path.chmod(0o755 if path.is_dir() else 0o644)
    closed = fallback.lock(root, (root / ".venv" / "lib" / "site", root / ".venv"))
    assert {"solutions", ".git", "README.md", "framework"} <= set(closed)
    others = lambda rel: (root / rel).stat().st_mode & 0o077  # noqa: E731
    assert not others("solutions/01/mapping.glsl") and not others(".git") and not others("framework")
    assert others(".venv") and others(".venv/bin/python") and root.stat().st_mode & 0o005  # the way to the venv


def test_reports_are_written_atomically(tmp_path):
    from autograder.grade import GradeResult
    from autograder.report import write_results

    target = tmp_path / "results.json"
    target.symlink_to(tmp_path / "elsewhere.json")  # planted: replaced, never written through
    write_results(GradeResult("01_mapping", "x", [], 0.0, isolation="bwrap"), target)
    assert not target.is_symlink() and not (tmp_path / "elsewhere.json").exists()
    assert '"isolation": "bwrap"' in target.read_text()
    assert [p.name for p in tmp_path.iterdir()] == ["results.json"]


def test_levels_are_checked_and_strict_refuses_anything_below_bwrap(monkeypatch, capsys):
    """Issue 20.6: with TEXGL_SANDBOX_STRICT=1 and no usable bwrap, grading went on at uid-fallback."""
    from autograder.isolation import IsolationError, choose
    from framework.cli import main

    monkeypatch.setenv("TEXGL_SANDBOX_LEVEL", "bogus")
    with pytest.raises(IsolationError, match="allowed: auto, bwrap, uid-fallback, none"):
        choose()
    monkeypatch.setenv("TEXGL_SANDBOX_LEVEL", "none")
    assert choose()[0] == "none" and "runs as the grader's own user" in choose()[1][-1]
    monkeypatch.setenv("TEXGL_SANDBOX_MIN", "uid-fallback")
    with pytest.raises(IsolationError, match="below the uid-fallback that TEXGL_SANDBOX_MIN=uid-fallback asks for"):
        choose()
    levels = ["none"] + (["uid-fallback"] if os.geteuid() == 0 else [])  # what a forced level can be here
    monkeypatch.setenv("TEXGL_SANDBOX_STRICT", "1")  # means bwrap, whatever TEXGL_SANDBOX_MIN says
    for level in levels:
        monkeypatch.setenv("TEXGL_SANDBOX_LEVEL", level)
        with pytest.raises(IsolationError, match=f"isolation level {level} is below the bwrap that TEXGL_SANDBOX_STRICT=1"):
            choose()
        assert main(["info"]) == 2  # texgl info, which setup.sh runs last, stops the build
        assert "TEXGL_SANDBOX_STRICT: isolation level" in capsys.readouterr().err
    monkeypatch.delenv("TEXGL_SANDBOX_STRICT")
    monkeypatch.setenv("TEXGL_SANDBOX_LEVEL", levels[-1])
    # in a process of its own: a second GL context in this one would end the session's (the other tests' renders)
    done = subprocess.run([sys.executable, "-m", "framework.cli", "info"], capture_output=True, text=True,
                          timeout=120, cwd=ROOT)
    assert done.returncode == (0 if levels[-1] == "uid-fallback" else 2), done.stderr
    out = done.stdout
    assert levels[-1] == "none" or "isolation         uid-fallback" in out and "abstract Unix sockets" in out


# what the report says
def test_compile_error_is_reported_once_at_the_submissions_own_line(graded):
    from autograder.grade import table

    line = MAPPING.splitlines().index("    return (p.xy + 1.0) * 0.5;") + 1
    r = graded("01_mapping", files={"mapping.glsl": MAPPING.replace("return (p.xy + 1.0) * 0.5;", "return p.xy +;")})
    assert list(r.broken) == ["mapping.glsl does not compile"]
    message = r.broken["mapping.glsl does not compile"]
    assert f"mapping.glsl:{line}: syntax error" in message and "texgl-hooks" not in message
    failed = [o for o in r.outcomes if o.status != "passed"]
    assert failed and all("mapping.glsl does not compile" in o.message and "syntax error" not in o.message for o in failed)
    text = table(r)
    assert text.startswith("mapping.glsl does not compile:") and text.count("syntax error") == 1


def test_a_python_file_that_does_not_load_is_reported_once(graded):
    glsl = (SOLUTIONS / "03_prefiltering" / "prefilter.glsl").read_text()
    r = graded("03_prefiltering", files={"prefilter.glsl": glsl, "prefilter.py": "def build_sat(a) return a\n"})
    assert list(r.broken) == ["prefilter.py does not load"] and "SyntaxError" in r.broken["prefilter.py does not load"]
    builders = [o for o in r.outcomes if "build_" in o.nodeid]
    assert builders and all("prefilter.py does not load" in o.message for o in builders)


def test_an_empty_submission_is_missing_its_files_not_graded_on_the_stubs(graded, tmp_path):
    r = graded("01_mapping", tmp_path)
    assert r.score == 0 and {o.status for o in r.outcomes} == {"failed"}
    assert all("mapping.glsl is missing from the submission (expected for 01_mapping: mapping.glsl)" in o.message
               for o in r.outcomes)
