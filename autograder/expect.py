"""Probe verdicts: an oracle's `Expectation` and the worker's values → accepted rows and a message that names
the input, the output, the expected value or range, which component is wrong, and the mistake the output
matches (diagnosis: the expectation's `mistakes`, the known wrong formulas evaluated on the same inputs), or a
neutral hint when it matches none."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from framework.oracles.expect import Expectation, accepts, describe, mistake_matches

MAX_EXAMPLES = 5  # failing inputs shown in a message, one per diagnosed mistake first
MIN_SHARE = 0.25  # a mistake is named when it explains this share of the wrong inputs: fewer is coincidence
# (a wrong formula agrees with another one here and there), and a neutral hint misleads less


class HookNotImplemented(Exception):
    """The hook is still a stub (TEXGL_TODO, magenta, NotImplementedError): reported apart from "failed"."""


class ProbeFailure(AssertionError):
    pass


class ImageFailure(AssertionError):
    pass


@dataclass(frozen=True)
class ClassResult:
    """One input class of a probe (e.g. "y < 0", "signed zeros", "clamp"): how many rows, how many wrong."""
    name: str
    rows: int
    wrong: int


@dataclass(frozen=True)
class Verdict:
    accepted: np.ndarray  # (N,) bool
    message: str
    classes: tuple[ClassResult, ...] = ()
    diagnosis: tuple[str, ...] = ()  # the hints of the mistakes that matched rejected rows, most rows first

    @property
    def fraction(self) -> float:
        return float(self.accepted.mean()) if self.accepted.size else 1.0

    @property
    def passed(self) -> bool:
        return bool(self.accepted.all())


def _fmt(v) -> str:
    v = np.atleast_1d(np.asarray(v))
    if v.size == 1:
        return v.item() if isinstance(v.item(), str) else f"{v.item():.7g}"
    return "(" + ", ".join(f"{x:.7g}" for x in v) + ")"


def diagnose(exp: Expectation, values: np.ndarray, ok: np.ndarray) -> tuple[np.ndarray, list[tuple[str, int]]]:
    """(N,) index of the mistake each rejected row is put down to (−1: none, or accepted), and the matched
    mistakes' hints with how many rejected rows each explains, most first.

    A mistake claims only rows where it gives another value than the right formula (elsewhere it agrees
    with the right value, so matching it there says nothing). Mistakes are ranked by the rejected rows they explain less the accepted rows that contradict them (rows
    where the wrong formula gives another value and the output was right after all), so the formula the
    submission follows wins over one that agrees with it only on the rejected rows (a missing y < 0 branch
    over a mirrored u); ties keep the oracle's order, most specific first."""
    differs = [~mistake_matches(exp, m, exp.value) for m in exp.mistakes]  # where the formula shows
    matches = [mistake_matches(exp, m, values) & d for m, d in zip(exp.mistakes, differs)]  # only there
    score = [int((~ok & hit).sum()) - int((ok & d & ~hit).sum()) for hit, d in zip(matches, differs)]
    which = np.full(len(ok), -1)
    for k in sorted(range(len(exp.mistakes)), key=lambda k: -score[k]):
        which[~ok & (which < 0) & matches[k]] = k
    wrong = max(int((~ok).sum()), 1)
    for k in range(len(exp.mistakes)):
        if (which == k).sum() < MIN_SHARE * wrong:
            which[which == k] = -1
    counts: dict[str, int] = {}  # by hint: one mistake may have several formulas (the integer % by GPU)
    for k, m in enumerate(exp.mistakes):
        counts[m.hint] = counts.get(m.hint, 0) + int((which == k).sum())
    return which, sorted([c for c in counts.items() if c[1]], key=lambda c: -c[1])


def _classes(classes, ok: np.ndarray) -> tuple[ClassResult, ...]:
    if classes is None:
        return ()
    labels = np.asarray(classes).astype(str)
    if labels.shape != ok.shape:
        raise ValueError(f"classes has shape {labels.shape}, expected {ok.shape}")
    names = list(dict.fromkeys(labels.tolist()))  # in order of first appearance
    return tuple(ClassResult(c, int((labels == c).sum()), int((~ok & (labels == c)).sum())) for c in names)


def judge(hook: str, exp: Expectation, values: np.ndarray, not_implemented: np.ndarray,
          inputs: dict[str, np.ndarray], hints: list[tuple[np.ndarray, str]] = (),
          default_hint: str = "", classes: np.ndarray | None = None) -> Verdict:
    """Raises HookNotImplemented when any input hit a stub; otherwise a verdict (never raises on failure).

    A rejected row gets the hint of the first of `exp.mistakes` its output matches; failing that, the text of
    the first `hints` mask that covers it (a location hint, for tests without mistakes), else `default_hint`
    (neutral). `classes`: (N,) a class name per row, for partial credit by class."""
    if np.asarray(not_implemented).any():
        n = int(np.asarray(not_implemented).sum())
        raise HookNotImplemented(f"{hook}: not implemented (the stub's TEXGL_TODO ran for {n} of "
                                 f"{len(not_implemented)} inputs)")
    values = np.asarray(values)
    ok = accepts(exp, values)
    result = _classes(classes, ok)
    if ok.all():
        return Verdict(ok, f"{hook}: all {len(ok)} inputs accepted", result)
    which, matched = diagnose(exp, values, ok)
    masks = [(np.asarray(m, dtype=bool), t) for m, t in hints]

    def hint(i: int) -> str:
        if which[i] >= 0:
            return exp.mistakes[which[i]].hint
        return next((t for m, t in masks if m[i]), default_hint)

    bad = np.flatnonzero(~ok)
    order: list[int] = []
    hints_of = np.array([m.hint for m in exp.mistakes] + [""])[which]  # which = −1 → ""
    for text, _ in matched:  # one example per diagnosed mistake, then per location hint, then the rest
        order.append(int(np.flatnonzero(hints_of == text)[0]))
    undiagnosed = ~ok & (which < 0)
    for m, _ in masks:
        hit = np.flatnonzero(undiagnosed & m)
        if hit.size:
            order.append(int(hit[0]))
    if undiagnosed.any():
        order.append(int(np.flatnonzero(undiagnosed)[0]))
    order = list(dict.fromkeys(order + [int(i) for i in bad]))[:MAX_EXAMPLES]
    lines = [f"{hook}: {len(bad)} of {len(ok)} inputs wrong"]
    failing = [c for c in result if c.wrong]
    if failing:
        lines[0] += " (in " + ", ".join(f"{c.name}: {c.wrong} of {c.rows}" for c in failing) + ")"
    if matched:
        top, count = matched[0]
        lines.append(f"  likely mistake ({count} of {len(bad)} wrong inputs match it): {top}")
    for i in order:
        where = ", ".join(f"{name}={_fmt(np.asarray(a)[i])}" for name, a in inputs.items())
        text = hint(i)
        lines.append(f"  {hook} at {where}: {describe(exp, values, i)}" + (f": {text}" if text else ""))
    return Verdict(ok, "\n".join(lines), result, tuple(t for t, _ in matched))
