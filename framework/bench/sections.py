"""The bench's sections beyond the filter table and the feature costs: each assignment's own (autograder/assignments/
<topic>/bench.py), found here, named by none of the bench's modules. A section module has SECTION (its key in
bench.json), run(context, quick, size, runs, ss) → its result, markdown(result) → its tables (empty: nothing to
show), and optionally chart(result, path) for a picture beside pareto.png."""

from __future__ import annotations

from types import ModuleType

from autograder.assignments import discover


def sections() -> list[ModuleType]:
    """Every assignment's bench section, in the assignments' order."""
    return [m for a in discover() if (m := a.module("bench")) is not None]
