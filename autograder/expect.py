"""Probe verdicts: an oracle's `Expectation` and the worker's values → accepted rows and a message that names
the input, the output, the expected value or range, which component is wrong, and the mistake the output
matches (diagnosis: the expectation's `mistakes`, the known wrong formulas evaluated on the same inputs), or a
neutral hint when it matches none."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from framework.oracles.expect import Expectation, accepts, describe, mistake_matches

MAX_EXAMPLES = 5  # failing inputs shown in a message, one per diagnosed mistake first
MAX_CLASSES = 4  # failing input classes named in a message's first line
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
    """(N,) index of the mistake each rejected row is put down to (−1: none, or accepted), and the named
    mistakes' hints with how many rejected rows each explains, most first.

    A mistake claims only rows where it gives another value than the right formula (elsewhere matching it
    says nothing). Mistakes are ranked by the rejected rows they explain less the accepted rows that
    contradict them (the wrong formula gives another value there and the output was right after all), so the
    formula the submission follows wins over one that agrees with it only on the rejected rows (a missing
    y < 0 branch over a mirrored u); ties keep the oracle's order, most specific first. A hint that explains
    less than MIN_SHARE of the rejected rows is not named."""
    differs = [~mistake_matches(exp, m, exp.value) for m in exp.mistakes]  # where the formula shows
    matches = [mistake_matches(exp, m, values) & d for m, d in zip(exp.mistakes, differs)]  # only there
    score = [int((~ok & hit).sum()) - int((ok & d & ~hit).sum()) for hit, d in zip(matches, differs)]
    which = np.full(len(ok), -1)
    for k in sorted(range(len(exp.mistakes)), key=lambda k: -score[k]):
        which[~ok & (which < 0) & matches[k]] = k
    hints = np.array([m.hint for m in exp.mistakes] + [""])[which]  # which = −1 → ""
    counts: dict[str, int] = {}  # by hint: one mistake may have several formulas (the integer % by GPU)
    for text in hints[which >= 0]:
        counts[text] = counts.get(text, 0) + 1
    weak = [t for t, c in counts.items() if c < MIN_SHARE * max(int((~ok).sum()), 1)]
    which[np.isin(hints, weak)] = -1
    return which, sorted([c for c in counts.items() if c[0] not in weak], key=lambda c: -c[1])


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
    hints_of = np.array([m.hint for m in exp.mistakes] + [""])[which]
    for text, _ in matched:  # one example per diagnosed mistake, then per location hint, then the rest
        order.append(int(np.flatnonzero(hints_of == text)[0]))
    undiagnosed = ~ok & (which < 0)
    for m, _ in masks:
        hit = np.flatnonzero(undiagnosed & m)
        if hit.size:
            order.append(int(hit[0]))
    if undiagnosed.any():
        order.append(int(np.flatnonzero(undiagnosed)[0]))
    def where(i: int) -> str:
        return ", ".join(f"{name}={_fmt(np.asarray(a)[i])}" for name, a in inputs.items())

    seen: set[tuple[str, str]] = set()  # one example per input and hint as shown (a grid may repeat a pole)
    examples = []
    for i in dict.fromkeys(order + [int(i) for i in bad]):
        if (where(i), hint(i)) not in seen and len(examples) < MAX_EXAMPLES:
            seen.add((where(i), hint(i)))
            examples.append(i)
    lines = [f"{hook}: {len(bad)} of {len(ok)} inputs wrong"]
    failing = [c for c in result if c.wrong]
    if failing:
        shown = "; ".join(f"{c.name}: {c.wrong} of {c.rows}" for c in failing[:MAX_CLASSES])
        more = f" and {len(failing) - MAX_CLASSES} more" if len(failing) > MAX_CLASSES else ""
        lines[0] += f" ({len(failing)} of {len(result)} input classes: {shown}{more})"
    if matched:
        top, count = matched[0]
        lines.append(f"  likely mistake ({count} of {len(bad)} wrong inputs match it): {top}")
    for i in examples:
        text = hint(i)
        lines.append(f"  {hook} at {where(i)}: {describe(exp, values, i)}" + (f": {text}" if text else ""))
    return Verdict(ok, "\n".join(lines), result, tuple(t for t, _ in matched))
