"""A hook file's GLSL is read as the compiler reads it (framework/shaders/hook_source.py), and the compiler (Mesa's
llvmpipe) agrees: every source the check accepts compiles with the directives and line numbers the check saw."""

from __future__ import annotations

import re

import pytest

from framework.gpu.resources import compile_program
from framework.shaders.compose import ShaderError, compose
from framework.shaders.hook_source import check, directives

OK = "vec2 planar_uv(vec3 p) { return p.xy; }\n"
SUPPORT = '#include "prefilter_support.glsl"'

# text → (line, words of the message), or None when the check accepts it
CASES = {
    "LF": ("// a\n" + OK, None),
    "CRLF": ("// a\r\n" + OK.replace("\n", "\r\n"), None),
    "bare CR": ("// a\r" + OK, (1, "bare carriage return")),
    "LF CR": ("// a\n\r" + OK, (2, "bare carriage return")),
    "vertical tab": ("// a\n\x0b#version 450\n" + OK, (2, "U+000B (vertical tab)")),
    "form feed": ("// a\n\x0c#version 450\n" + OK, (2, "U+000C (form feed)")),
    "file separator": ("// a\x1c#include \"x\"\n" + OK, (1, "U+001C")),
    "group separator": ("// a\x1d\n" + OK, (1, "U+001D")),
    "record separator": ("// a\x1e\n" + OK, (1, "U+001E")),
    "next line": ("// a\x85#line 1 3\n" + OK, (1, "U+0085 (next line)")),
    "line separator": ("// a\u2028#include \"/etc/passwd\"\n" + OK, (1, "U+2028 (line separator)")),
    "paragraph separator": ("// a\u2029#include \"x\"\n" + OK, (1, "U+2029 (paragraph separator)")),
    "control in a comment": ("// a\x01\n" + OK, (1, "U+0001")),
    "DEL": ("int a\x7f;\n" + OK, (1, "U+007F")),
    "non-ASCII in comments": ("// é, ∂u/∂x\n/* ≤ 1 */\n" + OK, None),
    "non-ASCII in code": ("float é = 1.0;\n" + OK, (1, "U+00E9 (latin small letter e with acute) outside a comment")),
    "#version": ("// a\n#version 450\n" + OK, (2, "#version is not allowed")),
    "# version after spaces and tabs": (" \t# \tversion 460\n" + OK, (1, "#version is not allowed")),
    "#line": (OK + "#line 1 7\n", (2, "#line is not allowed")),
    "#extension": ("#extension GL_ARB_shading_language_include : require\n" + OK, (1, "#extension is not allowed")),
    "directive after a comment": ("/* a */ #version 450\n" + OK, (1, "#version is not allowed")),
    "directive where a block comment ends": ("/* a\n b */ #line 3 4\n" + OK, (2, "#line is not allowed")),
    "directive joined": ("#ver\\\nsion 450\n" + OK, (1, "#version is not allowed")),
    "# joined": ("#\\\nextension GL_foo : enable\n" + OK, (1, "#extension is not allowed")),
    "directive in a block comment": ("/*\n#version 450\n*/\n" + OK, None),
    "directive in a comment joined": ("// a \\\n#version 450\n" + OK, None),
    "support include": (SUPPORT + "\n" + OK, None),
    "# include with spaces": (' #  include\t"prefilter_support.glsl" \n' + OK, None),
    "include of a path": ('#include "../glsl/prefilter_support.glsl"\n' + OK, (1, "#include is not allowed")),
    "include absolute": ('#include "/etc/passwd"\n' + OK, (1, "#include is not allowed")),
    "include not a piece": ('#include "nope_support.glsl"\n' + OK, (1, "#include is not allowed")),
    "include not a support piece": ('#include "probe_main.glsl"\n' + OK, (1, "#include is not allowed")),
    "include and a comment": (SUPPORT + " // why\n" + OK, (1, "#include is not allowed")),
    "include joined": ('#inc\\\nlude "prefilter_support.glsl"\n' + OK, (1, "#include is not allowed")),
    "include name on the next line": ('#include\n"x.glsl"\n' + OK, (1, "#include is not allowed")),
    "include in a comment": ('// #include "x.glsl"\n' + OK, (1, "moderngl's include step")),
    "include in a block comment": ('/*\n  #include "x.glsl"\n*/\n' + OK, (2, "moderngl's include step")),
    "extra {": ("vec2 planar_uv(vec3 p) {{\n    return p.xy;\n}\n", (1, "this { is never closed")),
    "missing }": ("vec2 planar_uv(vec3 p) {\n    return p.xy;\n\nfloat f() { return 1.0; }\n",
                  (1, "this { is never closed")),
    "extra }": ("vec2 planar_uv(vec3 p) {\n    return p.xy;\n}\n}\n", (4, "this } closes nothing")),
    "missing )": ("vec2 planar_uv(vec3 p) {\n    return vec2(p.x, p.y;\n}\n", (3, "this } comes where the ( of line 2 needs its )")),
    "extra )": ("vec2 planar_uv(vec3 p) {\n    return vec2(p.x, p.y));\n}\n", (2, "this ) comes where the { of line 1 needs its }")),
    "missing ]": ("float f(float a[2]) {\n    return a[0;\n}\n" + OK, (3, "this } comes where the [ of line 2 needs its ]")),
    "braces in comments and macros": ("// {\n/* ( */\n#define OPEN {\n" + OK, None),
    "unterminated comment": (OK + "/* a\nb\n", (2, "this /* comment is never closed")),
    "unterminated #if": ("#ifdef X\n" + OK, (1, "this #if is never closed")),
    "#endif alone": (OK + "#endif\n", (2, "#endif without an #if")),
    "#else alone": ("#else\n" + OK, (1, "#else without an #if")),
    "a join at the end": (OK + "// a \\\n", (2, "would join it to the framework's next line")),
    "a join at the end, no line end": (OK + "// a \\", (2, "would join it to the framework's next line")),
    "a join then an empty line": (OK + "// a \\\n\n", None),
    "#if balanced": ("#if 1\n#ifdef X\n#else\n#endif\n#endif\n" + OK, None),
}


@pytest.mark.parametrize("text, expected", CASES.values(), ids=CASES.keys())
def test_the_check_refuses_at_the_line(text, expected):
    problem = check(text)
    if expected is None:
        assert problem is None
    else:
        assert problem is not None and (problem.line, expected[1] in problem.message) == (expected[0], True), problem


# Sources the check accepts, and whether it saw `#define TEXGL_SEEN` as a directive: the compiler must agree.
SEEN = {
    "plain": "#define TEXGL_SEEN 1",
    "after spaces and tabs": " \t#  \tdefine TEXGL_SEEN 1",
    "after a comment": "/* a */ #define TEXGL_SEEN 1",
    "where a block comment ends": "/* a\n b */ #define TEXGL_SEEN 1",
    "a joined comment opener": "/\\\n* a */ #define TEXGL_SEEN 1",
    "joined name": "#def\\\nine TEXGL_SEEN 1",
    "joined #": "#\\\ndefine TEXGL_SEEN 1",
    "joined body": "#define TEXGL_SEEN \\\n 1",
    "CRLF": "// a\r\n#define TEXGL_SEEN 1\r\n",
    "joined by a backslash and CRLF": "#def\\\r\nine TEXGL_SEEN 1\r\n",
    "no trigraphs (??/ is not a backslash)": "// a ??/\n#define TEXGL_SEEN 1",
    "after a backslash and a space (no join)": "#define TEXGL_X 1 \\ \n#define TEXGL_SEEN 1",
    "in a block comment": "/* a\n#define TEXGL_SEEN 1\n*/",
    "in a line comment joined": "// a \\\n#define TEXGL_SEEN 1",
    "in a one-line block comment": "/* #define TEXGL_SEEN 1 */",
    "after code": "int texgl_b; /* a\n */ int texgl_c; // #define TEXGL_SEEN 1",
}
TRAILER = "\n#ifndef TEXGL_SEEN\n#error texgl: not seen\n#endif\nout vec4 colour;\nvoid main() { colour = vec4(1.0); }\n"


@pytest.fixture(scope="module")
def build(gl_context, tmp_path_factory):
    """build(text) → None, or the ShaderError of the fragment shader made of `text` as a hook file, then a main."""
    folder = tmp_path_factory.mktemp("hook_source")
    vertex = compose(["fullscreen_vertex.glsl"])

    def run(text: str, end: str = TRAILER) -> ShaderError | None:
        (folder / "x.glsl").write_bytes(text.encode())
        (folder / "end.glsl").write_text(end)
        fragment = compose(["hooks/x.glsl", "hooks/end.glsl"],
                           search={"hooks/x.glsl": folder / "x.glsl", "hooks/end.glsl": folder / "end.glsl"})
        try:
            compile_program(gl_context.gl, vertex, fragment).release()
        except ShaderError as error:
            return error
        return None
    return run


@pytest.mark.parametrize("text", SEEN.values(), ids=SEEN.keys())
def test_the_compiler_sees_the_directives_the_check_sees(build, text):
    assert check(text) is None
    seen = any(re.match(r"#[ \t]*define[ \t]+TEXGL_SEEN\b", line) for _, line in directives(text))
    error = build(text)
    assert (error is None) == seen, error
    if error is not None:
        assert "not seen" in str(error)


# Sources the check accepts with an error at a known line: the compiler puts it at the same line.
AT_LINE = {
    "LF": ("int a = 1;\nint b = 2;\nint c = 3 +;\n", 3),
    "CRLF": ("int a = 1;\r\nint b = 2;\r\nint c = 3 +;\r\n", 3),
    "after a join": ("int a = 1; \\\nint b = 2;\nint c = 3 +;\n", 3),
    "after a block comment": ("int a = 1;\n/* a\nb */\nint c = 3 +;\n", 4),
    # Mesa reports an error on a line that a join or a block comment continues at the line it began on: the
    # message names that line and quotes the lines it spans
    "joined": ("int a = 1;\nint c = \\\n 3 +;\n", 2),
    "where a block comment ends": ("int a = 1;\n/* a\nb */ int c = 3 +;\n", 2),
    "after a comment joined": ("// a \\\nb\nint c = 3 +;\n", 3),
    "after a support include": (SUPPORT + "\nint a = 1;\nint c = 3 +;\n", 3),
}


@pytest.mark.parametrize("text, line", AT_LINE.values(), ids=AT_LINE.keys())
def test_the_compiler_numbers_lines_as_the_check(build, text, line):
    assert check(text) is None
    error = build(text, end="out vec4 colour;\nvoid main() { colour = vec4(1.0); }\n")
    assert error is not None and error.where == f"line {line}" and str(error.file).endswith("x.glsl"), error
    quote = str(error).partition(f"\n    {line:4d} | ")[2]
    assert "3 +;" in quote, error  # the student's lines from that one on, quoted


def test_the_composer_resolves_only_framework_pieces_by_name(tmp_path):
    (tmp_path / "top.glsl").write_text("// a framework-like piece\n")
    for name in ["../shaders/glsl/probe_main.glsl", "/etc/passwd", "Probe_Main.glsl", "bump/../../hooks.py",
                 "./probe_main.glsl", "a/b/c.glsl"]:
        with pytest.raises(ShaderError, match="not the name of a shader piece"):
            compose([name])
    for name in ["nope.glsl", "glsl/probe_main.glsl"]:  # the second is looked for in framework/features/ only
        with pytest.raises(ShaderError, match="no such shader piece"):
            compose([name])


def test_the_composer_checks_every_hook_file(tmp_path):
    """The composer, not only the submission reader: `render --hooks` and `view` get the same refusal."""
    hook = tmp_path / "mapping.glsl"
    hook.write_bytes(b"// a\r#include \"../../solutions/01_mapping/mapping.glsl\"\n" + OK.encode())
    with pytest.raises(ShaderError) as info:
        compose(["hook_support.glsl", "hooks/mapping.glsl"], search={"hooks/mapping.glsl": hook})
    assert info.value.file == str(hook.resolve()) and info.value.where == "line 1" and "carriage return" in str(info.value)


def test_a_message_quotes_only_the_hook_files_lines(tmp_path):
    """An error the log places in a framework piece, or in a source-string number the program does not have,
    is put on the hook file without quoting any line that is not the student's."""
    hook = tmp_path / "x.glsl"
    hook.write_text("// the student's\nfloat f() { return 1.0; }\n")
    source = compose(["hook_support.glsl", "hooks/x.glsl"], search={"hooks/x.glsl": hook})
    support = (source.files[0].read_text().split("\n"))
    for log in ["0:3(1): error: something", "0:7(1): preprocessor error: something", "9:3(1): error: something",
                "error: unresolved reference to function `g'"]:
        error = source.explain(log, "fragment")
        assert error.file == str(hook.resolve()) and " | " not in str(error), str(error)
        assert not any(line.strip() and line in str(error) for line in support if len(line) > 12), str(error)


def test_a_quoted_line_shows_a_refused_character_escaped(tmp_path):
    hook = tmp_path / "mapping.glsl"
    hook.write_text("// a\u2028#include \"x\"\n" + OK)
    with pytest.raises(ShaderError) as info:
        compose(["hooks/mapping.glsl"], search={"hooks/mapping.glsl": hook})
    assert "\n       1 | // a\\u2028#include" in str(info.value) and "\u2028" not in str(info.value)
