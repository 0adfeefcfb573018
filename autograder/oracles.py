"""Where the autograder's tests get their expectations: `oracle = oracles.load("mapping")`.

In the instructor's repository this is the assignment folder's float64 oracle module
(autograder/assignments/mapping/oracle.py; "prefiltering.pyramids" is prefiltering/oracle_pyramids.py). Tests must
call it only on inputs they build themselves (grids, seeds, constants), never on the student's output: whatever
depends on the student's values is the judge's (`autograder/expect.py`), so that every oracle result can be
recorded and replayed where the oracles are not shipped (the student package).

`load` returns the module itself in the instructor's repository, a recording proxy while `texgl references`
records (autograder/recording.py), and a replay of the recordings where the folder has no such module (the
student package).
"""

from __future__ import annotations

from autograder import recording


def load(name: str):
    """The oracle module `name` names, or what stands for it (see the module's docstring)."""
    return recording.door(name)
