"""What a stress case is and what measuring it gives."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class Group:
    """One class of adversarial inputs of one hook, all inside its contract.

    args: the probe's arguments (framework.probe.Prober.run); shown: (N, m) the inputs as a reader knows them (for
    the worst input); reference: (N, k) float64, the oracle's value; period: per component, the period its error is
    taken modulo (u on the cylinder: 1), or None; free: (N, k) bool, components where any value is right (u on the
    axis); low/high: (N, k) the range every result must be in (the contract's "in range"); unit: (N, k) what an
    error is measured in (1: absolute; |value| for a relative error; a texture's range of values for a sampler, so
    the figure is a weight's error); exact: whether the contract bounds the error here (False: only finite and in
    range are promised); compute: a numpy hook's group, compute(call) → (N, k) results, call(function, *args)
    running the hook folder's file on the CPU (args unused)."""

    hook: str
    label: str
    args: list[np.ndarray]
    shown: np.ndarray
    reference: np.ndarray
    low: np.ndarray
    high: np.ndarray
    period: tuple[float | None, ...] = ()
    free: np.ndarray | None = None
    unit: np.ndarray | float = 1.0
    texture: np.ndarray | None = None
    exact: bool = True
    probe: dict = field(default_factory=dict)
    compute: Callable[[Callable], np.ndarray] | None = None


@dataclass(frozen=True)
class Outcome:
    hook: str
    label: str
    count: int
    exact: bool
    max_error: float  # against float64 in the group's unit, over non-free components (inf: a NaN or Inf)
    worst_input: tuple[float, ...]
    worst_got: tuple[float, ...]
    worst_expected: tuple[float, ...]
    nonfinite: int  # results with a NaN or an Inf
    out_of_range: int  # finite results outside [low, high]
