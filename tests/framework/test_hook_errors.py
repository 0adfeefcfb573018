"""Every GLSL mistake a student can make in a hook file is reported at the student's file and line, in the same
words, by `texgl render --hooks` and by the grader's worker (what `texgl grade`'s tests get); for a sample of the
kinds of message, by `texgl view`'s reload and by a whole grading (the tests' messages, results.json for
Gradescope, the HTML report), which carry those words. Compile only: the scene is 16×16."""

from __future__ import annotations

import html
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from tests.conftest import ROOT
from tests.grading import module_grader

STUB = (ROOT / "assignments" / "01_mapping" / "mapping.glsl").read_text()
LINES = STUB.split("\n")
HEAD = LINES.index("vec2 cylinder_uv(vec3 p) {") + 1  # the stub's first hook: its head, body and closing lines
BODY, CLOSE = HEAD + 2, HEAD + 3
assert LINES[BODY - 1].strip() == "return TEXGL_TODO(vec2(0.0));" and LINES[CLOSE - 1] == "}"


def edit(line: int, new: str) -> str:
    lines = list(LINES)
    lines[line - 1] = new
    return "\n".join(lines)


END = len(STUB.rstrip("\n").split("\n")) + 1  # a line added at the end


# mistake → (hook file text, the line the message names (0: the file, no line), words of the message)
MISTAKES = {
    "extra {": (edit(HEAD, "vec2 cylinder_uv(vec3 p) {{"), HEAD, "this { is never closed"),
    "missing }": (edit(CLOSE, ""), HEAD, "this { is never closed"),
    "missing )": (edit(BODY, "    return TEXGL_TODO(vec2(0.0);"), CLOSE, f"this }} comes where the ( of line {BODY} needs its )"),
    "extra )": (edit(BODY, "    return TEXGL_TODO(vec2(0.0)));"), BODY, f"this ) comes where the {{ of line {HEAD} needs its }}"),
    "unterminated comment": (edit(HEAD + 1, "    /* u from acos"), HEAD + 1, "this /* comment is never closed"),
    "#version": (edit(HEAD + 1, "#version 330"), HEAD + 1, "#version is not allowed"),
    "#extension": (edit(HEAD + 1, "#extension GL_ARB_gpu_shader_fp64 : enable"), HEAD + 1,
                   "#extension is not allowed"),
    "non-ASCII in code": (edit(HEAD + 1, "    float θ = 0.0;"), HEAD + 1, "outside a comment"),
    "redefined framework constant": ("const float PI = 3.14;\n" + STUB, 1, "`PI' redeclared"),
    "redefined framework macro": (edit(HEAD + 1, "#define TEXGL_TODO(v) v"), HEAD + 1, "Redefinition of macro"),
    "redeclared builtin variable": ("vec4 gl_FragCoord;\n" + STUB, 1, "gl_FragCoord"),
    "missing return": (edit(BODY, "    p.x;"), HEAD, "no return statement"),
    "wrong signature": (edit(HEAD, "vec2 cylinder_uv(vec2 p) {"), HEAD,
                        "no matching function for call to `cylinder_uv(vec3)'"),
    "renamed hook": (edit(HEAD, "vec2 cylinder_uv_arccos(vec3 p) {"), 0, "no function with name 'cylinder_uv'"),
    "undeclared identifier": (edit(BODY, "    return q.xy;"), BODY, "`q' undeclared"),
    "type mismatch": (edit(BODY, "    return p;"), BODY, "could not implicitly convert return value to vec2"),
    "missing ; at the end": (STUB.rstrip("\n") + "\nfloat scale = 1.0\n", END, "syntax error"),
    "#define of the framework's name": (STUB.rstrip("\n") + "\n#define main texgl_main\n", END, "lacks `main'"),
}
FRAMEWORK = ("probe_main.glsl", "mapping_hooks.glsl", "hook_support.glsl", "surface_main.glsl", "framework/")
SCENE = (ROOT / "scenes" / "01_mapping" / "cylinder.toml").read_text().replace("size = [384, 384]", "size = [16, 16]")


def assert_at_the_students_line(message: str, mistake: str) -> None:
    text, line, words = MISTAKES[mistake]
    if line:
        assert f"mapping.glsl: line {line}: " in message, message
        assert f"\n    {line:4d} | {text.split(chr(10))[line - 1]}" in message, message  # the student's line, quoted
    else:
        assert "mapping.glsl: " in message, message
    assert words in message, message
    assert not [f for f in FRAMEWORK if f in message], message  # never a framework piece's name or line


@pytest.fixture(scope="module")
def folders(tmp_path_factory) -> dict[str, object]:
    """A hook folder per mistake, and the small scene."""
    root = tmp_path_factory.mktemp("mistakes")
    (root / "cylinder.toml").write_text(SCENE)
    out = {"scene": root / "cylinder.toml"}
    for k, (name, (text, _, _)) in enumerate(MISTAKES.items()):
        (root / f"m{k}").mkdir()
        (root / f"m{k}" / "mapping.glsl").write_text(text)
        out[name] = root / f"m{k}"
    return out


@pytest.mark.parametrize("mistake", MISTAKES)
def test_render_names_the_students_line(cli_in_process, capsys, folders, tmp_path, mistake):
    code = cli_in_process(["render", str(folders["scene"]), "--hooks", str(folders[mistake]),
                           "-o", str(tmp_path / "out.png")])
    err = capsys.readouterr().err
    assert code == 2 and err.startswith("texgl: error: ") and "Traceback" not in err
    assert_at_the_students_line(err, mistake)


VIEW_DRIVER = """
import json, sys
from pathlib import Path
import framework.viewer as viewer
from framework.hooks import resolver
from framework.look import Target
viewer.POLL_SECONDS = 0.0  # every frame looks for a saved file
scene, folders, good = Path(sys.argv[1]), json.loads(sys.argv[2]), Path(sys.argv[3]).read_text()
watched = viewer.watched
for name, folder in folders.items():
    hook = Path(folder) / "mapping.glsl"
    broken = hook.read_text()
    hook.write_text(good)  # the window opens on the stub, then the student saves the mistake
    calls = []
    def saving(*args, hook=hook, broken=broken, calls=calls):
        calls.append(watched(*args))
        if len(calls) == 2:  # the first look after the window showed the stub: the student saves
            hook.write_text(broken)
            return calls[0]
        return calls[-1]
    viewer.watched = saving
    print(f"=== {name}", flush=True)
    viewer.view(Target(scene), resolver(Path(folder)), frames=6)
    print(flush=True)
"""


# `view` prints what `render` raises (the same Renderer.render), so a sample of the kinds of message suffices:
# refused by the check, traced back from the framework's code, at the compiler's own line
SAMPLE = ["#version", "wrong signature", "undeclared identifier"]


@pytest.fixture(scope="module")
def view_messages(folders) -> dict[str, str]:
    """What `texgl view` prints when the hook file is saved with each mistake of the sample (a window each, one
    process for all, on an Xvfb that picks a free display itself: xvfb-run -a races with another one starting)."""
    server = subprocess.Popen(["Xvfb", "-displayfd", "1", "-screen", "0", "640x480x24", "-nolisten", "tcp"],
                              stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        display = server.stdout.readline().strip()
        names = {name: str(folders[name]) for name in SAMPLE}
        result = subprocess.run([sys.executable, "-c", VIEW_DRIVER, str(folders["scene"]), json.dumps(names),
                                 str(ROOT / "assignments" / "01_mapping" / "mapping.glsl")],
                                cwd=ROOT, capture_output=True, text=True, timeout=300,
                                env={**os.environ, "DISPLAY": f":{display}"})
    finally:
        server.terminate()
        server.wait(timeout=30)
    assert result.returncode == 0, result.stderr[-2000:]
    parts = result.stdout.split("=== ")[1:]
    return {part.split("\n", 1)[0]: part.split("\n", 1)[1] for part in parts}


@pytest.mark.parametrize("mistake", SAMPLE)
def test_view_reload_names_the_students_line(view_messages, mistake):
    message = view_messages[mistake]
    assert message.count("texgl: error: ") == 1, message  # the stub rendered; the saved mistake did not
    assert_at_the_students_line(message, mistake)


@pytest.fixture(scope="module")
def box():
    from autograder.sandbox import Sandbox

    with Sandbox() as sandbox:
        yield sandbox


@pytest.mark.parametrize("mistake", MISTAKES)
def test_the_graders_worker_names_the_students_line(box, mistake):
    """What each of `grade`'s tests gets from the worker, for a hook the test probes."""
    from autograder.sandbox import HookError

    box.load(files={"mapping.glsl": MISTAKES[mistake][0]})
    with pytest.raises(HookError) as info:
        box.probe("cylinder_uv", [np.zeros((2, 3), np.float32)])
    assert info.value.file == "mapping.glsl"
    assert_at_the_students_line(str(info.value), mistake)


grade01 = module_grader("01_mapping", "grade01")


# a grading carries the worker's message two ways: a file refused at reading (each test says why) and a file
# that does not compile (once, at the top); the words are the worker's, tested above for every mistake
@pytest.mark.parametrize("mistake", ["#version", "wrong signature"])
def test_grade_gradescope_and_the_report_name_the_students_line(grade01, folders, tmp_path, mistake):
    from autograder.report import results_json, write_html

    result = grade01(folders[mistake])
    assert result.score == 0 and result.outcomes
    shown = "\n".join([*result.broken.values(), *(o.message for o in result.outcomes)])
    assert_at_the_students_line(shown, mistake)  # the tests' messages (and the top of the report)
    gradescope = json.loads(json.dumps(results_json(result)))
    assert_at_the_students_line("\n".join([gradescope["output"], *(t["output"] for t in gradescope["tests"])]),
                                mistake)
    write_html(result, tmp_path / "report.html")
    assert_at_the_students_line(html.unescape((tmp_path / "report.html").read_text()), mistake)


def test_a_missing_semicolon_before_an_include_is_put_on_its_line(prober, tmp_path):
    """The syntax error is at the support piece's first token: the message names the hook file's line before it."""
    from framework.hookspec import HOOKS
    from framework.shaders.compose import ShaderError

    stub = (ROOT / "assignments" / "03_prefiltering" / "prefilter.glsl").read_text()
    at = stub.index('#include "prefilter_support.glsl"')
    line = stub[:at].count("\n") + 1
    (tmp_path / "prefilter.glsl").write_text(stub[:at] + "float scale = 1.0\n" + stub[at:])
    with pytest.raises(ShaderError) as info:
        prober.run(tmp_path / "prefilter.glsl", HOOKS["mip_level"].call, [np.zeros((2, 4), np.float32)] * 2)
    assert info.value.where == f"line {line}" and f"{line:4d} | float scale = 1.0" in str(info.value)
    assert "prefilter_support.glsl:" not in str(info.value)


def test_a_macro_that_rewrites_the_framework_code_is_named(prober, tmp_path):
    """probe_main.glsl has an `ivec2 p`: the hook file's `#define p` breaks it there, and the message says so."""
    from framework.hookspec import HOOKS
    from framework.shaders.compose import ShaderError

    (tmp_path / "mapping.glsl").write_text(STUB.rstrip("\n") + "\n#define p 0.0\n")
    with pytest.raises(ShaderError) as info:
        prober.run(tmp_path / "mapping.glsl", HOOKS["cylinder_uv"].call, [np.zeros((2, 3), np.float32)])
    assert info.value.where == f"line {END}" and "#define p rewrites the framework's code" in str(info.value)
