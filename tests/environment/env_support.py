"""05_environment's project tests share: the solution's hook file, and that file with edits (mutants, variants)."""

from __future__ import annotations

from pathlib import Path

from framework.hooks import SOLUTIONS

SOLUTION_DIR = SOLUTIONS / "05_environment"
HOOK_FILE = "environment.glsl"


def write_hooks(folder: Path, edits: list[tuple[str, str]]) -> Path:
    """The solution's hook file with `edits` (text in the solution → its replacement) applied, in `folder`."""
    text = (SOLUTION_DIR / HOOK_FILE).read_text()
    for old, new in edits:
        assert text.count(old) == 1, f"not exactly once in the solution: {old!r}"
        text = text.replace(old, new)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / HOOK_FILE).write_text(text)
    return folder
