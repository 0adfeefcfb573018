"""Edits of the 04_bump solution: correct variants (other legal arithmetic, from the README's contracts) that must
keep full marks, and what test_bump_mutants.py's mutants share (apply, write, render_metrics)."""

from __future__ import annotations

from pathlib import Path

from framework.hooks import SOLUTIONS

SOLUTION_DIR = SOLUTIONS / "04_bump"
FILES = ("bump.glsl", "bump.py", "displace.glsl")

RESULT = ("    vec3 o = abs(offset);\n"
          "    float s = max(abs(a), max(max(o.x, o.y), o.z));  // scaled first: |a| N flushes to 0 for |a| < 2⁻¹²⁶\n"
          "    vec3 n = (abs(a) / s) * N + sign(a) * (offset / s);\n    vec3 m = abs(n);\n"
          "    return normalize(n / max(max(m.x, m.y), m.z));")
OFFSET = "vec3 offset = d_u * cross(N, P_v) + d_v * cross(P_u, N);"
NEIGHBOURS = """        if int(wrap) == WRAP_REPEAT:
            ahead, behind = np.roll(h, -1, axis=axis), np.roll(h, 1, axis=axis)
        else:
            i = np.arange(n)
            ahead = np.take(h, np.minimum(i + 1, n - 1), axis=axis)
            behind = np.take(h, np.maximum(i - 1, 0), axis=axis)
"""
PADDED = """        pad = [(0, 0), (0, 0)]
        pad[axis] = (1, 1)
        padded = np.pad(h, pad, mode="wrap" if int(wrap) == WRAP_REPEAT else "edge")
        ahead = np.take(padded, np.arange(2, n + 2), axis=axis)
        behind = np.take(padded, np.arange(0, n), axis=axis)
"""

# One submission: a variant of each file (they do not meet: each test calls one hook, the renders use all three).
VARIANTS: dict[str, tuple[str, list[tuple[str, str]]]] = {
    # dividing by a is legal, normalize() squaring 1e30 is not: the largest component first (the README's rule)
    "bump_normal as N + offset / a, over its largest component, then normalize": (
        "bump.glsl", [(RESULT, "    vec3 q = N + offset / a;\n    vec3 m = abs(q);\n"
                               "    return normalize(q / max(m.x, max(m.y, m.z)));")]),
    "height_gradients with np.pad (wrap / edge)": ("bump.py", [(NEIGHBOURS, PADDED)]),
    "displace written d·n + p": ("displace.glsl", [("return p + d * n;", "return d * n + p;")]),
}


def apply(file: str, edits: list[tuple[str, str]]) -> str:
    """The solution's `file` with the edits made; each old text must occur once (else the solution changed)."""
    text = (SOLUTION_DIR / file).read_text()
    for old, new in edits:
        if text.count(old) != 1:
            raise AssertionError(f"{file}: the edit no longer applies ({text.count(old)} matches): {old!r}")
        text = text.replace(old, new)
    return text


def write(folder: Path, edits: dict[str, list[tuple[str, str]]]) -> Path:
    """A hook folder: the solution's three files, each edited by its entry of `edits`."""
    folder.mkdir(parents=True, exist_ok=True)
    for name in FILES:
        (folder / name).write_text(apply(name, edits.get(name, [])))
    return folder


def render_metrics(result) -> str:
    """Each render's share of pixels over the rule's threshold and its max error (autograder/rules.py's terms)."""
    cells = sorted((im.name, im.comparison) for o in result.outcomes for im in o.images)
    return "; ".join(f"{name} {c.failpercent:.2f} %, {c.maxerror:.3f}" for name, c in cells)
