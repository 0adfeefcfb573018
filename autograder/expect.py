"""Probe verdicts: an oracle's `Expectation` and the worker's values → accepted rows and a message that names
the input, the output, the expected value or range, which component is wrong, and the mistake made when the
output follows one (diagnose: the expectation's `mistakes`, the known wrong formulas evaluated on the same inputs,
named only when one explains the wrong rows), else a neutral hint: which components are wrong, on which input
classes, and the right formula."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from framework.oracles.expect import (Expectation, accepts, component_name, component_ok, describe,
                                     mistake_matches)

MAX_EXAMPLES = 5  # failing inputs shown in a message, one per diagnosed mistake first
MAX_CLASSES = 4  # failing input classes named in a message's first line
# When the judge names a mistake (diagnose): it explains at least COVER of the wrong inputs it bears on (three
# quarters: the rest may be a second mistake's, or inputs where the wrong formula's float64 model and a float32
# implementation of it part, a clamp at level 0), the submission was right on at most CONTRADICT of the inputs where
# it predicts a wrong value (a tenth: float32 ties, denormals flushed to zero), and no other known mistake fits as
# well. Measured on the project's mutants: benchmarks/hint_precision.py.
COVER = 0.75
CONTRADICT = 0.1


class HookNotImplemented(Exception):
    """The hook is still a stub (TEXGL_TODO, magenta, NotImplementedError): reported apart from "failed"."""


class ProbeFailure(AssertionError):
    """A probe's failure; `mistakes`: the known mistakes its message names (the judge's, or a statistical test's),
    none when its hint is neutral. The class report counts these, not words found in the message."""

    def __init__(self, message: str, mistakes: tuple[str, ...] = ()) -> None:
        super().__init__(message)
        self.mistakes = tuple(mistakes)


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
    diagnosis: tuple[str, ...] = ()  # the mistakes diagnose named (none: a neutral hint), most rows first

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


@dataclass(frozen=True)
class Diagnosis:
    """Which known mistake, if any, the judge puts the rejected rows down to."""
    which: np.ndarray  # (N,) index into exp.mistakes of the mistake each rejected row is put down to; −1: none
    named: tuple[tuple[str, int], ...]  # the named mistakes' hints with how many wrong rows each explains, most first
    wrong: np.ndarray  # (N, k) bool: the rejected components
    unexplained: np.ndarray  # (N,) bool: rejected rows no named mistake explains
    free_nonfinite: np.ndarray  # (N,) bool: rejected rows wrong only by NaN or ±inf where any finite value is right


def _constrained(exp: Expectation) -> np.ndarray:
    """(N, k) bool: the components whose expected answer says something (not free, not an unbounded interval)."""
    c = ~(np.isneginf(exp.low) & np.isposinf(exp.high))
    return c & ~exp.free if exp.free is not None else c


@dataclass(frozen=True)
class _Fit:
    mistake: int  # index into exp.mistakes
    fit: int  # wrong rows explained less right rows contradicted
    explained: np.ndarray  # (N,) bool
    concerned: np.ndarray  # (N,) bool: the wrong rows on the components it compares
    compared: np.ndarray  # (k,) bool


def diagnose(exp: Expectation, values: np.ndarray, ok: np.ndarray) -> Diagnosis:
    """Names a known mistake (exp.mistakes) only when it is the one the submission made, as far as these inputs
    tell (a wrong name sends a student to fix code that is right: a neutral hint misleads less):

    - a mistake bears on the components it compares, and says something only on rows where one of them is
      constrained (not free) and it predicts a wrong value there (its value is not accepted): it *shows* there;
    - it *explains* a wrong row where it shows and the output matches it;
    - it is a candidate when it explains at least COVER of the wrong rows it bears on (those where a compared
      component is wrong, leaving out the rows wrong only by a NaN or ±inf where any finite value is right: no
      formula is told apart there, the message says so apart), and where it shows the submission was right on
      at most CONTRADICT of the rows (the wrong formula predicts an error the submission did not make), counting
      only rows where its own interval excludes the right value (where float32 may round either way, being right
      does not contradict it) and leaving out rows where it is undefined (a NaN interval);
    - a candidate is named unless another candidate with another hint, bearing on a common component, fits as
      well (fit: the wrong rows explained less the right rows contradicted; equal fits: the inputs cannot tell
      them apart, neutral);
    - failing a single one, mistakes that are each consistent as above and explain disjoint sets of wrong rows
      are named together when they explain at least COVER of the wrong rows between them and no other mistake
      explains any one's rows as well (s and t swapped on the +Y face and on the −Y face).

    Several formulas may share one hint (the integer % as each GPU computes it): each is judged alone, and they
    do not make each other ambiguous."""
    values = np.asarray(values, dtype=np.float64)
    n, k = exp.value.shape
    wrong_c = ~component_ok(exp, values) & ~ok[:, None]
    constrained = _constrained(exp)
    free_nonfinite = ~ok & ~(wrong_c & constrained).any(axis=1)  # no formula is told apart there
    fits: list[_Fit] = []  # the consistent mistakes
    for j, m in enumerate(exp.mistakes):
        compared = ~(np.isneginf(m.low) & np.isposinf(m.high))  # (N, k)
        undefined = (np.isnan(m.low) | np.isnan(m.high)) & ~np.isnan(m.value)  # (a NaN value: it gives NaN there)
        bears = compared & constrained & ~undefined
        if not bears.any():
            continue
        predicted_ok = component_ok(exp, np.where(bears, m.value, exp.value))  # m's value, where it bears
        shows = (bears & ~predicted_ok).any(axis=1)
        matches = mistake_matches(exp, m, values)
        concerned = ~ok & ~free_nonfinite & (wrong_c & compared).any(axis=1)  # wrong rows on m's components
        explained = concerned & shows & matches
        right_here = (component_ok(exp, values) | ~bears).all(axis=1)
        certain = shows & ~mistake_matches(exp, m, exp.value)  # where the mistake cannot give the right value
        contradicted = certain & right_here & ~matches
        if not explained.any() or contradicted.sum() > CONTRADICT * max(int(certain.sum()), 1):
            continue
        fits.append(_Fit(j, int(explained.sum()) - int(contradicted.sum()), explained, concerned,
                         compared.any(axis=0)))
    hint_of = [m.hint for m in exp.mistakes]

    def rivalled(f: _Fit, rows: np.ndarray) -> bool:  # another mistake explains these rows as well
        return any(hint_of[g.mistake] != hint_of[f.mistake] and (g.compared & f.compared).any()
                   and int((g.explained & rows).sum()) >= int(rows.sum()) and g.fit >= f.fit for g in fits if g is not f)

    singles = [f for f in fits if f.explained.sum() >= COVER * f.concerned.sum()]
    named = [(f.mistake, f.fit, f.explained) for f in singles
             if all(g.fit < f.fit for g in singles if hint_of[g.mistake] != hint_of[f.mistake]
                    and (g.compared & f.compared).any())]
    if not named:  # several mistakes, each on its own rows (two faces swapped, one axis each): together
        wrong_rows = ~ok & ~free_nonfinite
        covered = np.zeros(n, bool)
        for f in sorted(fits, key=lambda f: -int(f.explained.sum())):
            if (f.explained & covered).any() or rivalled(f, f.explained):
                continue
            named.append((f.mistake, f.fit, f.explained))
            covered |= f.explained
        if len(named) < 2 or covered.sum() < COVER * wrong_rows.sum():
            named = []
    which = np.full(n, -1)
    for j, _, rows in sorted(named, key=lambda t: -t[1]):
        which[rows & (which < 0)] = j
    counts: dict[str, int] = {}
    for j in which[which >= 0]:
        counts[hint_of[j]] = counts.get(hint_of[j], 0) + 1
    return Diagnosis(which, tuple(sorted(counts.items(), key=lambda c: -c[1])), wrong_c,
                     ~ok & (which < 0) & ~free_nonfinite, free_nonfinite)


FREE_NONFINITE = "any finite value is right here, not NaN or ±inf: guard the operation that gives it"


def _free_line(exp: Expectation, d: Diagnosis) -> str:
    rows = d.free_nonfinite
    names = [component_name(exp, c) for c in range(exp.width) if d.wrong[rows, c].any()]
    return f"{_words(names)} not finite on {int(rows.sum())} inputs where {FREE_NONFINITE}"


def _words(names: list[str]) -> str:
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def _neutral(exp: Expectation, d: Diagnosis, labels) -> str:
    """'no known mistake explains them (12 wrong inputs): wrong u on 12, v on 3; in y < 0 (12)' for the wrong rows
    that no named mistake explains (neutral: which components, which input classes)."""
    rows = d.unexplained
    parts = [f"{component_name(exp, c)} on {int((d.wrong[rows, c]).sum())}" for c in range(exp.width)
             if d.wrong[rows, c].any()]
    text = (f"no known mistake explains {'these' if d.named else 'them'} ({int(rows.sum())} wrong inputs)"
            + (": wrong " + ", ".join(parts) if exp.width > 1 and parts else ""))
    if labels is not None:
        where = {}
        for c in np.asarray(labels).astype(str)[rows]:
            where[c] = where.get(c, 0) + 1
        text += "; in " + ", ".join(f"{c} ({w})" for c, w in list(where.items())[:MAX_CLASSES])
        if len(where) > MAX_CLASSES:
            text += f" and {len(where) - MAX_CLASSES} more classes"
    return text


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

    A rejected row gets the hint of the mistake `diagnose` names for it; failing that, the text of the first
    `hints` mask that covers it (a location hint: what the contract says for that class of inputs), else
    `default_hint` (neutral: the right formula). Rows no named mistake explains get a neutral line saying which
    components are wrong and in which input classes. `classes`: (N,) a class name per row, for partial credit
    by class."""
    if np.asarray(not_implemented).any():
        n = int(np.asarray(not_implemented).sum())
        raise HookNotImplemented(f"{hook}: not implemented (the stub's TEXGL_TODO ran for {n} of "
                                 f"{len(not_implemented)} inputs)")
    values = np.asarray(values)
    ok = accepts(exp, values)
    result = _classes(classes, ok)
    if ok.all():
        return Verdict(ok, f"{hook}: all {len(ok)} inputs accepted", result)
    found = diagnose(exp, values, ok)
    which, matched = found.which, found.named
    masks = [(np.asarray(m, dtype=bool), t) for m, t in hints]

    def hint(i: int) -> str:
        if which[i] >= 0:
            return exp.mistakes[which[i]].hint
        if found.free_nonfinite[i]:
            return FREE_NONFINITE
        return next((t for m, t in masks if m[i]), default_hint)

    bad = np.flatnonzero(~ok)
    order: list[int] = []
    hints_of = np.array([m.hint for m in exp.mistakes] + [""])[which]
    for text, _ in matched:  # one example per diagnosed mistake, then per location hint, then the rest
        order.append(int(np.flatnonzero(hints_of == text)[0]))
    undiagnosed = ~ok & (which < 0) & ~found.free_nonfinite
    if found.free_nonfinite.any():
        order.append(int(np.flatnonzero(found.free_nonfinite)[0]))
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
    for text, count in matched:
        lines.append(f"  likely mistake ({count} of {len(bad)} wrong inputs match it): {text}")
    if found.unexplained.any():
        lines.append("  " + _neutral(exp, found, classes))
    if found.free_nonfinite.any():
        lines.append("  " + _free_line(exp, found))
    for i in examples:
        text = hint(i)
        lines.append(f"  {hook} at {where(i)}: {describe(exp, values, i)}" + (f": {text}" if text else ""))
    return Verdict(ok, "\n".join(lines), result, tuple(t for t, _ in matched))
