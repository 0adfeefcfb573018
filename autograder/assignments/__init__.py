"""What grading knows about each assignment, one folder (a Python package) per assignment here; the generic parts
(the plugin, `texgl references`, `texgl stress`, `texgl bench`, `texgl package-student`, the sandbox, Gradescope)
find them with `discover()` and name none of them.

    <topic>/__init__.py    a docstring: the folder is the package autograder.assignments.<topic>
    <topic>/assignment.toml  name = "04_bump" (its folder under solutions/, assignments/ and scenes/), and its hooks:
                           how a probe calls each GLSL hook, each numpy hook's file (read by framework/hookspec.py)
    <topic>/oracle.py      its float64 oracles (more in oracle_<what>.py): `oracles.load("<topic>")`, and
                           `oracles.load("<topic>.<what>")` for oracle_<what>.py. Never shipped to students, never
                           in a box
    <topic>/checks.py      what its tests share: probe inputs, expectations with the usual mistakes (the judge's
                           diagnoses), hints, input classes (any other module beside it is shared the same way)
    <topic>/tests/         test_public.py (shipped to students) and test_hidden.py (not)
    <topic>/scenes/        the scenes its tests render (the GL box reads these, nothing else of the folder)
    <topic>/references/    their reference images, the oracles' recordings (expectations.npz/.json), and the
                           solution's probe values and digests (probes.npz, manifest.json: not shipped)
    <topic>/stress.py      its `texgl stress` groups: STRESS = {hook: build}, and LARGE for the full run's extra
    <topic>/bench.py       its `texgl bench` section: SECTION, measure(context, quick, size, runs), markdown(result)

docs/adding-an-assignment.md walks through a new one.
"""

from __future__ import annotations

import functools
import importlib
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType

from framework.hookspec import assignment_tables

HERE = Path(__file__).resolve().parent
PACKAGE = __name__
ORACLE_GLOB = "oracle*.py"  # a folder's oracles: what the student package and the boxes leave out


@dataclass(frozen=True)
class Assignment:
    name: str  # "04_bump"
    topic: str  # "bump": this folder, and the package autograder.assignments.bump

    @property
    def folder(self) -> Path:
        return HERE / self.topic

    @property
    def relative(self) -> str:
        """The folder relative to the repository (or to any copy of it: the student package, a box)."""
        return f"autograder/assignments/{self.topic}"

    @property
    def tests(self) -> Path:
        return self.folder / "tests"

    @property
    def scenes(self) -> Path:
        return self.folder / "scenes"

    @property
    def references(self) -> Path:
        return self.folder / "references"

    def module(self, name: str) -> ModuleType | None:
        """Its module `name` (e.g. "stress", "bench"), or None where the folder has none (or it cannot be imported
        here: the student package has no oracles, which stress and bench need)."""
        if not (self.folder / f"{name}.py").is_file():
            return None
        return importlib.import_module(f"{PACKAGE}.{self.topic}.{name}")


@functools.lru_cache(maxsize=1)
def discover() -> tuple[Assignment, ...]:
    """Every assignment folder here (one with an assignment.toml), in the order of their names (01_…, 02_…)."""
    return tuple(Assignment(table["name"], folder.name) for folder, table in assignment_tables())


def names() -> list[str]:
    return [a.name for a in discover()]


def find(name: str) -> Assignment | None:
    """The assignment called `name` ("04_bump"), or None."""
    return next((a for a in discover() if a.name == name), None)


def get(name: str) -> Assignment:
    """The assignment called `name`; a KeyError naming the known ones if there is none."""
    if (found := find(name)) is None:
        raise KeyError(f"no assignment {name!r} in autograder/assignments/; known: {', '.join(names())}")
    return found


def of_path(path: Path) -> Assignment | None:
    """The assignment whose folder holds `path` (a test file, a scene), or None."""
    path = Path(path).resolve()
    return next((a for a in discover() if path.is_relative_to(a.folder)), None)


def oracle_module(name: str) -> str:
    """The module behind `oracles.load(name)`: "<topic>" is <topic>/oracle.py, "<topic>.<what>" <topic>/oracle_<what>.py."""
    topic, _, what = name.partition(".")
    return f"{PACKAGE}.{topic}.oracle" + (f"_{what}" if what else "")


def is_oracle_module(module: str) -> bool:
    """Whether `module` (a dotted name) is one of the assignments' oracles."""
    parts = module.split(".")
    return len(parts) == 4 and ".".join(parts[:2]) == PACKAGE and parts[3].startswith("oracle")
