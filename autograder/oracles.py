"""Where the autograder's tests get their expectations: `oracle = oracles.load("mapping")`.

In the instructor's repository this is `framework.oracles.<name>`, the float64 oracles. Tests must call it
only on inputs they build themselves (grids, seeds, constants), never on the student's output: whatever
depends on the student's values is the judge's (`autograder/expect.py`), so that every oracle result can be
recorded and replayed where the oracles are not shipped (the student package).
"""

from __future__ import annotations

import importlib
from types import ModuleType


def load(name: str) -> ModuleType:
    return importlib.import_module(f"framework.oracles.{name}")
