"""Every hook's contract in one table: its assignment and file, and how a probe calls it.

Each assignment's folder declares its own hooks (autograder/assignments/<topic>/assignment.toml: `name`, then a
`[[glsl]]` table per GLSL hook and a `[python]` table of numpy hooks); this module reads them all, as data (no
assignment's code runs here, so the GL box reads them too). A GLSL hook is probed by `framework.probe.Prober` with
`call`, in which `texgl_arg(k)` is the k-th argument array (a vec4 per input) and `u_probe_texture` the probe's
texture. The autograder, the project's tests and the benchmarks all read this table, so a hook is described once.
"""

from __future__ import annotations

import functools
import sys
from dataclasses import dataclass
from pathlib import Path

from framework.errors import TexglError

if sys.version_info >= (3, 11):
    import tomllib
else:  # Python 3.10 (Gradescope's Ubuntu 22.04): tomli, which became tomllib, with the same API
    import tomli as tomllib

FOLDERS = Path(__file__).resolve().parents[1] / "autograder" / "assignments"
TABLE = "assignment.toml"


@dataclass(frozen=True)
class HookSpec:
    name: str
    assignment: str
    file: str  # within the assignment's folder
    call: str  # GLSL expression for probe_main.glsl
    args: tuple[str, ...]  # argument meanings, in order (for messages)
    returns: str
    width: int  # components of the result that matter

    @property
    def hook(self) -> str:
        """"assignment/file", as plans and resolvers name it."""
        return f"{self.assignment}/{self.file}"


@functools.lru_cache(maxsize=None)  # read once: the hook table below and autograder.assignments.discover() share it
def assignment_tables(folders: Path = FOLDERS) -> tuple[tuple[Path, dict], ...]:
    """(folder, its assignment.toml) for every assignment folder, in the order of the assignments' names."""
    found = [(path.parent, _read(path)) for path in folders.glob(f"*/{TABLE}")]
    return tuple(sorted(found, key=lambda item: item[1]["name"]))


GLSL_KEYS = {"name": str, "file": str, "call": str, "args": list, "returns": str, "width": int}


def _read(path: Path) -> dict:
    """One folder's table, checked: an instructor's typo is named with its file and key, not met later."""
    try:
        table = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as error:
        raise TexglError(str(error), file=path) from None
    if not isinstance(table.get("name"), str):
        raise TexglError('needs name = "NN_topic", the assignment\'s folder under solutions/', file=path, where="name")
    for k, hook in enumerate(table.get("glsl", [])):
        for key, kind in GLSL_KEYS.items():
            if not isinstance(hook.get(key), kind):
                raise TexglError(f"needs {key} ({kind.__name__}): the keys are {', '.join(GLSL_KEYS)}", file=path,
                                 where=f"glsl[{k}].{key}")
    if not all(isinstance(f, str) for f in table.get("python", {}).values()):
        raise TexglError("each numpy hook is name = \"file.py\"", file=path, where="python")
    return table


_TABLES = assignment_tables()
HOOKS: dict[str, HookSpec] = {
    h["name"]: HookSpec(h["name"], table["name"], h["file"], h["call"], tuple(h["args"]), h["returns"], h["width"])
    for _, table in _TABLES for h in table.get("glsl", [])}
# numpy hooks (run on the CPU by framework.gpu.prefiltered; tests call them directly): name → "assignment/file".
PYTHON_HOOKS: dict[str, str] = {name: f"{table['name']}/{file}" for _, table in _TABLES
                                for name, file in table.get("python", {}).items()}

WRAP_MODES = {"repeat": 0, "clamp": 1}  # hook_support.glsl's WRAP_REPEAT, WRAP_CLAMP
