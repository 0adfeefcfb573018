"""The acceptance model shared by the project's tests and the autograder: an oracle's value and the interval
every correct float32 implementation may land in.

A probe's result is accepted per input row when each component lies in [low, high], compared modulo its
period where it has one (u wraps at 1: at the seam 0 and 1 are the same point), inside `bounds` where the
hook's contract restricts the range (a texel index must be a valid index), and anywhere finite where the
oracle marks the component `free` (u on a cylinder's axis or at a sphere's pole). NaN and ±inf are never
accepted. An expectation also carries `mistakes`: the outputs of known wrong formulas on the same inputs, each
with the interval a float32 implementation of that wrong formula lands in, so that the judge can name the
mistake a rejected output matches (diagnosis, not the input's location). Intervals come from
`tolerance_from_float32`: the spread of the exact formula over float32-sized perturbations of its inputs, so
ill-conditioned spots (acos near ±1, a texel boundary) get a wider interval automatically, as conformance
suites (Khronos dEQP) accept a range where the spec allows one.
"""

from __future__ import annotations

import dataclasses
import itertools
from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np

EPS32 = 2.0**-24  # float32 unit roundoff (half an ulp of 1)
Period = float | np.ndarray | None  # a float, one per row (shape (N,)), or none


@dataclass(frozen=True)
class Mistake:
    """A known wrong formula's output on the expectation's inputs. A component whose interval is (−inf, inf)
    is not compared (the mistake is about the other components); NaN in `value` means the wrong formula
    gives NaN there (an unguarded division), which a NaN output matches."""
    hint: str  # what was done wrong and what is right, in words
    value: np.ndarray  # (N, k) float64
    low: np.ndarray  # (N, k) inclusive
    high: np.ndarray
    periodic: bool = True  # compared modulo the expectation's periods; False for a mistake that is right
    # modulo the period and wrong only by lying outside the bounds (a negative index, atan's negative half)


@dataclass(frozen=True)
class Expectation:
    value: np.ndarray  # (N, k) float64: the oracle's value (for messages)
    low: np.ndarray  # (N, k) accepted interval, inclusive
    high: np.ndarray
    period: tuple[Period, ...] = ()  # per component: compare modulo this, or None (missing = None)
    free: np.ndarray | None = None  # (N, k) bool: any finite value accepted
    bounds: tuple[np.ndarray, np.ndarray] | None = None  # (N, k) each: the got value itself must lie in these
    # (before any periodic comparison), e.g. a texel index in [0, n − 1]; None: no such restriction
    components: tuple[str, ...] = ()  # the components' names for messages ("u", "v"); missing: "component c"
    mistakes: tuple[Mistake, ...] = ()  # known wrong formulas, most specific first

    @property
    def width(self) -> int:
        return self.value.shape[1]


def component_ok(exp: Expectation, got: np.ndarray) -> np.ndarray:
    """(N, k) bool: which components of `got` (N, ≥ k) are accepted."""
    got = np.asarray(got, dtype=np.float64)
    n, k = exp.value.shape
    if got.ndim != 2 or got.shape[0] != n or got.shape[1] < k:
        raise ValueError(f"got has shape {got.shape}, expected ({n}, ≥{k})")
    g = got[:, :k]
    finite = np.isfinite(g)
    low, high = exp.low, exp.high
    ok = np.zeros((n, k), dtype=bool)
    for c in range(k):
        p = exp.period[c] if c < len(exp.period) else None
        gc = g[:, c]
        if p is None:
            shifted = gc
        else:
            p = np.broadcast_to(np.asarray(p, dtype=np.float64), (n,))
            mid = 0.5 * (low[:, c] + high[:, c])
            with np.errstate(invalid="ignore"):
                shifted = gc + p * np.round((mid - gc) / p)
        with np.errstate(invalid="ignore"):
            ok[:, c] = (shifted >= low[:, c]) & (shifted <= high[:, c])
    if exp.bounds is not None:
        lo, hi = exp.bounds
        with np.errstate(invalid="ignore"):
            ok &= (g >= lo) & (g <= hi)
    if exp.free is not None:
        ok |= exp.free
    return ok & finite


def component_name(exp: Expectation, c: int) -> str:
    return exp.components[c] if c < len(exp.components) else f"component {c}"


def _period(exp: Expectation, c: int) -> Period:
    return exp.period[c] if c < len(exp.period) else None


def mistake(exp: Expectation, hint: str, value: np.ndarray, compared: Sequence[int] | None = None,
            periodic: bool = True) -> Mistake:
    """A wrong formula's `value` (N, k), accepted with the same slack as the right one (the expectation's
    interval, moved onto the wrong value: a float32 implementation of the wrong formula rounds as one of the
    right one does); `compared`: the components the mistake is about (None: all), the others match anything."""
    value = np.asarray(value, dtype=np.float64).reshape(exp.value.shape)
    below = np.where(np.isfinite(exp.low), exp.value - exp.low, 0.0)
    above = np.where(np.isfinite(exp.high), exp.high - exp.value, 0.0)
    low, high = value - below, value + above
    if compared is not None:
        ignored = np.array([c not in compared for c in range(exp.width)])
        low = np.where(ignored, -np.inf, low)
        high = np.where(ignored, np.inf, high)
    return Mistake(hint=hint, value=value, low=low, high=high, periodic=periodic)


def unsigned_rem(i, n):
    """GLSL's integer % on a negative operand, as llvmpipe computes it: the remainder of i as a 32-bit
    unsigned integer (undefined in GLSL; C's fmod is the other common result)."""
    i = np.asarray(i, dtype=np.float64)
    return np.mod(np.where(i < 0, i + 2.0**32, i), n)


def mistake_matches(exp: Expectation, m: Mistake, got: np.ndarray) -> np.ndarray:
    """(N,) bool: the rows where `got` is what the wrong formula gives (compared modulo the expectation's
    periods; NaN matches a NaN of the formula; an uncompared component matches anything)."""
    g = np.asarray(got, dtype=np.float64)[:, : exp.width]
    n, k = exp.value.shape
    ok = np.ones((n, k), dtype=bool)
    for c in range(k):
        p = _period(exp, c) if m.periodic else None
        gc, lo, hi = g[:, c], m.low[:, c], m.high[:, c]
        anything = np.isneginf(lo) & np.isposinf(hi)
        if p is not None:
            p = np.broadcast_to(np.asarray(p, dtype=np.float64), (n,))
            with np.errstate(invalid="ignore"):  # −inf + inf: an uncompared component
                mid = np.where(np.isfinite(lo + hi), 0.5 * (lo + hi), 0.0)
                gc = gc + p * np.round((mid - gc) / p)
        with np.errstate(invalid="ignore"):
            inside = (gc >= lo) & (gc <= hi)
        ok[:, c] = anything | inside | (np.isnan(m.value[:, c]) & np.isnan(g[:, c]))
    return ok.all(axis=1)


def accepts(exp: Expectation, got: np.ndarray) -> np.ndarray:
    """(N,) bool: the rows of `got` (N, ≥ k float) accepted by `exp`. NaN and ±inf are never accepted."""
    return component_ok(exp, got).all(axis=1)


def _wrapped(d: np.ndarray, period: Period) -> np.ndarray:
    if period is None:
        return d
    p = np.asarray(period, dtype=np.float64)
    return d - p * np.round(d / p)


def tolerance_from_float32(f: Callable[..., np.ndarray], args: Sequence[np.ndarray],
                           rel: float | Sequence[float] = 4 * EPS32,
                           floor: float | np.ndarray = 1e-6, period: Sequence[Period] = (),
                           out_rel: float = 4 * EPS32) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(value, low, high), each (N, k): f at `args`, and its spread over the inputs perturbed by factors
    1 − rel, 1, 1 + rel (`rel` one for all arguments, or one per argument; every combination for up to 5
    arguments, each alone beyond), widened by `out_rel` of the value's magnitude (the rounding of the result
    itself) and by an absolute `floor`.

    f takes float64 arrays (N,) and returns (N,) or (N, k); it must accept inputs slightly outside its
    domain (clamp inside it, as an implementation must). Pass intermediate quantities as arguments of their
    own (c = x/r for acos(c)) so that their rounding is perturbed too: that is what widens the interval
    where the formula is ill-conditioned. Components with a period are spread modulo it.
    """
    args = [np.asarray(a, dtype=np.float64) for a in args]
    n = len(args[0])

    def call(xs):
        r = np.asarray(f(*xs), dtype=np.float64)
        return r.reshape(n, -1)

    value = call(args)
    k = value.shape[1]
    per = [period[c] if c < len(period) else None for c in range(k)]
    rels = [float(rel)] * len(args) if np.ndim(rel) == 0 else [float(r) for r in rel]
    if len(rels) != len(args):
        raise ValueError("rel: one value, or one per argument")
    steps = (-1.0, 0.0, 1.0)
    m = len(args)
    if m <= 5:
        combos = list(itertools.product(steps, repeat=m))
    else:
        combos = [tuple(d if j == i else 0.0 for j in range(m)) for i in range(m) for d in (-1.0, 1.0)]
    lo = np.zeros_like(value)
    hi = np.zeros_like(value)
    for combo in combos:
        g = call([a * (1.0 + d * r) for a, d, r in zip(args, combo, rels)])
        for c in range(k):
            d = _wrapped(g[:, c] - value[:, c], per[c])
            d = np.where(np.isfinite(d), d, 0.0)
            lo[:, c] = np.minimum(lo[:, c], d)
            hi[:, c] = np.maximum(hi[:, c], d)
    widen = out_rel * np.abs(value) + np.asarray(floor, dtype=np.float64)  # floor: scalar, (k,) or (N, 1|k)
    return value, value + lo - widen, value + hi + widen


def _words(names: list[str]) -> str:
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def with_mistakes(exp: Expectation, mistakes: Sequence[Mistake]) -> Expectation:
    return dataclasses.replace(exp, mistakes=tuple(mistakes))


def wrong_components(exp: Expectation, got: np.ndarray, row: int) -> str:
    """'u is wrong, v is right' for one row (names from `components`)."""
    if exp.width == 1:
        return ""
    ok = component_ok(exp, got)[row]
    wrong = [component_name(exp, c) for c in range(exp.width) if not ok[c]]
    right = [component_name(exp, c) for c in range(exp.width) if ok[c]]
    if not wrong:
        return ""
    text = _words(wrong) + (" are" if len(wrong) > 1 else " is") + " wrong"
    if right:
        text += ", " + _words(right) + (" are" if len(right) > 1 else " is") + " right"
    return text


def describe(exp: Expectation, got: np.ndarray, row: int) -> str:
    """'got (a, b), expected (c, d) (accepted … , u modulo 1): u is wrong, v is right' for one row."""
    fmt = lambda v: "(" + ", ".join(f"{x:.7g}" for x in v) + ")"  # noqa: E731
    k = exp.width
    text = f"got {fmt(np.asarray(got)[row, :k])}, expected {fmt(exp.value[row])}"
    text += f" (accepted {fmt(exp.low[row])} … {fmt(exp.high[row])}"
    periodic = []
    for c in range(k):
        p = _period(exp, c)
        if p is not None:
            pv = float(np.broadcast_to(np.asarray(p, dtype=np.float64), (len(exp.value),))[row])
            periodic.append(f"{component_name(exp, c)} modulo {pv:g}")
    if periodic:
        text += ", " + " and ".join(periodic)
    if exp.free is not None and exp.free[row].any():
        text += "; " + " and ".join(component_name(exp, c) for c in range(k) if exp.free[row, c]) + \
            " free: any finite value"
    text += ")"
    which = wrong_components(exp, got, row)
    return text + (": " + which if which else "")
