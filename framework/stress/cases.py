"""The adversarial inputs of each hook, grouped by what makes them hard, each group inside the hook's contract
(solutions/*/README.md): tiny and huge coordinates (1e-30 to 1e30), seams, poles, the axis, signed zeros,
texel and tile boundaries one ulp either side, 1×1 and 1×N textures, HDR and negative images, zero, denormal,
huge, infinite and NaN derivatives. Each assignment's folder builds its own (autograder/assignments/<topic>/
stress.py: STRESS, and LARGE for the full run); the references are its float64 oracles on the float32 inputs;
where a hook is periodic in st (REPEAT) or constant past the edge (CLAMP), the oracle gets st reduced exactly first
(np.mod is exact), since float64 cannot hold s·w − ½ for s = 1e30 either."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator

from autograder.assignments import discover
from framework.stress.model import Group

Builders = dict[str, Callable[[], Iterable[Group]]]


def _collect(name: str) -> Builders:
    found: Builders = {}
    for assignment in discover():
        module = assignment.module("stress")
        found |= getattr(module, name, {}) if module is not None else {}
    return found


BUILDERS: Builders = _collect("STRESS")  # every stressed hook, in the assignments' order
# Groups too big for the tests (GiBs, minutes): `texgl stress` runs them after BUILDERS' groups of the same hook
# unless --quick (the summed-area table up to 8192², the READMEs' maxima on 20 to 50 times the tests' points).
LARGE: Builders = _collect("LARGE")


def groups(names: list[str], large: bool = False) -> Iterator[Group]:
    """The groups of the named hooks (BUILDERS' keys), with LARGE's when `large`; built one hook at a time (the
    large ones hold GiBs)."""
    for name in names:
        yield from BUILDERS[name]()
        if large and name in LARGE:
            yield from LARGE[name]()
