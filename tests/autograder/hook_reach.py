"""Which hooks a public test of 01/02 runs, so that mutants of hooks no test runs together can share a grading.

A test runs the hooks it probes (its name: test_<hook>..., or a [<hook>] parameter) or its scene renders through
(autograder/scene_hooks.py), and every hook those call in the graded GLSL file (sphere_uv calls cylinder_uv; the
samplers call wrap_texel, bilinear and Hermite blend_texels). A test that runs none of a submission's mutated
hooks runs the solution's code, and one that runs exactly one of them runs what that mutant alone would: its
outcome is the one a grading of that mutant alone gives.
"""

from __future__ import annotations

import re

from autograder.assignments import get
from autograder.scene_hooks import scene_hooks

DEFINITION = re.compile(r"^[a-z]\w*\s+(\w+)\s*\([^;{]*\)\s*\{", re.MULTILINE)


def functions(glsl: str) -> dict[str, str]:
    """{name: its text, up to the next definition} of a hook file's top-level functions."""
    found = list(DEFINITION.finditer(glsl))
    return {m.group(1): glsl[m.start():(found[k + 1].start() if k + 1 < len(found) else len(glsl))]
            for k, m in enumerate(found)}


def hook_of(glsl: str, old: str) -> str:
    """The function whose text holds `old` (a mutant's edit), in the solution's file."""
    [name] = [n for n, text in functions(glsl).items() if old in text] or [None]
    assert name is not None, f"the edit is in no function of the file: {old!r}"
    return name


def reached(glsl: str, hooks: set[str]) -> set[str]:
    """`hooks` and every function they call, transitively, in this file."""
    bodies = functions(glsl)
    seen, todo = set(), list(hooks)
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        todo += [c for c in bodies if c != name and re.search(rf"\b{c}\s*\(", bodies.get(name, ""))]
    return seen


def called_by_test(assignment: str, test: str, hooks: set[str]) -> set[str]:
    """The hooks a public test calls itself (`test`: its name with parameters, as in the outcome's nodeid)."""
    base, _, params = test.partition("[")
    if base.startswith("test_render"):
        return set(scene_hooks(get(assignment).scenes / f"{params.rstrip(']')}.toml"))
    prefixed = [h for h in hooks if base[len("test_"):].startswith(h)]
    named = set(re.split(r"[\[\]-]", params)) & hooks
    found = ({max(prefixed, key=len)} if prefixed else set()) | named
    assert found, f"{assignment}::{test}: which hook it probes is unknown (hook_reach.py)"
    return found


def runs(assignment: str, glsl: str, test: str) -> set[str]:
    """The functions of `glsl` (the submission's file) a public test runs."""
    return reached(glsl, called_by_test(assignment, test, set(functions(glsl))))


def conflicts(assignment: str, glsl: str, first: str, second: str) -> bool:
    """Whether some test may run both hooks: one calls the other, or a scene renders through both (every scene of
    the assignment, public or hidden); a probe runs one hook (checked on the grading: `alone`)."""
    scenes = sorted(get(assignment).scenes.glob("*.toml"))
    entries = [{first}, {second}, *(set(scene_hooks(s)) for s in scenes)]
    return any({first, second} <= reached(glsl, e) for e in entries)


def groups(assignment: str, glsl: str, edits: dict[str, str]) -> list[list[str]]:
    """{mutant: its edit's old text} → submissions of mutants of hooks no test runs together (first fit)."""
    hook = {name: hook_of(glsl, old) for name, old in edits.items()}
    out: list[list[str]] = []
    for name in edits:
        group = next((g for g in out if not any(conflicts(assignment, glsl, hook[name], hook[m]) for m in g)), None)
        if group is None:
            out.append(group := [])
        group.append(name)
    return out


def alone(assignment: str, glsl: str, mutated: dict[str, str], outcomes: list) -> dict[str, list]:
    """{mutant: the outcomes of the tests that run its hook} on a grading of these mutants together (`mutated`:
    mutant → its hook), after checking that no test ran two of them (`glsl`: the graded file)."""
    picked: dict[str, list] = {name: [] for name in mutated}
    for o in outcomes:
        test = o.nodeid.split("::")[-1]
        ran = runs(assignment, glsl, test)
        mine = [name for name, hook in mutated.items() if hook in ran]
        assert len(mine) <= 1, f"{test} runs the hooks of {mine}: they cannot share a grading (hook_reach.py)"
        for name in mine:
            picked[name].append(o)
    return picked
