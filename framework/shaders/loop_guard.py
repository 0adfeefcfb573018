"""Loop guards for the student's GLSL: every `for` and `while` condition (a do-while's too) is wrapped in
`texgl_loop(...)` (hook_support.glsl), which counts the iterations of one hook invocation and ends its loops
past TEXGL_LOOP_BUDGET, flagging it. Why: Mesa's llvmpipe ends any loop after 65535 iterations without a word
(gallivm's LP_MAX_TGSI_LOOP_ITERATIONS), so an endless loop returns whatever follows it, and a hook that would
hang a GPU scored full marks; the flag makes it "timed out". The rewrite keeps every line where it was (the
compiler's line numbers stay true) and leaves comments alone."""

from __future__ import annotations

import re

_COMMENT = re.compile(r"//[^\n]*|/\*.*?(?:\*/|\Z)", re.S)
_LOOP = re.compile(r"\b(for|while)\s*\(")


def _matching(text: str, open_at: int) -> int | None:
    """The index of the `)` that closes the `(` at `open_at`, or None (the compiler will say why)."""
    depth = 0
    for k in range(open_at, len(text)):
        depth += {"(": 1, ")": -1}.get(text[k], 0)
        if depth == 0:
            return k
    return None


def guard_loops(text: str) -> str:
    masked = _COMMENT.sub(lambda m: re.sub(r"[^\n]", " ", m[0]), text)  # same offsets, no comment
    inserts: list[tuple[int, str]] = []
    for m in _LOOP.finditer(masked):
        start = m.end() - 1
        end = _matching(masked, start)
        if end is None:
            continue
        if m[1] == "while":
            inserts += [(start + 1, "texgl_loop("), (end, ")")]
            continue
        depth, semis = 0, []
        for k in range(start + 1, end):
            depth += {"(": 1, ")": -1}.get(masked[k], 0)
            if masked[k] == ";" and depth == 0:
                semis.append(k)
        if len(semis) != 2:
            continue  # not a for header the compiler accepts: it says so
        a, b = semis
        inserts += ([(a + 1, " texgl_loop(true)")] if not masked[a + 1:b].strip()
                    else [(a + 1, " texgl_loop("), (b, ")")])
    for at, piece in sorted(inserts, reverse=True):
        text = text[:at] + piece + text[at:]
    return text
