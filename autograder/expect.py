"""Probe verdicts: an oracle's `Expectation` and the worker's values → accepted rows and a message that names
the input, the output, the expected value or range, and a hint tied to the hook."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from framework.oracles.expect import Expectation, accepts, describe

MAX_EXAMPLES = 5  # failing inputs shown in a message, one per hint first


class HookNotImplemented(Exception):
    """The hook is still a stub (TEXGL_TODO, magenta, NotImplementedError): reported apart from "failed"."""


class ProbeFailure(AssertionError):
    pass


class ImageFailure(AssertionError):
    pass


@dataclass(frozen=True)
class Verdict:
    accepted: np.ndarray  # (N,) bool
    message: str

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


def judge(hook: str, exp: Expectation, values: np.ndarray, not_implemented: np.ndarray,
          inputs: dict[str, np.ndarray], hints: list[tuple[np.ndarray, str]] = (),
          default_hint: str = "") -> Verdict:
    """Raises HookNotImplemented when any input hit a stub; otherwise a verdict (never raises on failure)."""
    if np.asarray(not_implemented).any():
        n = int(np.asarray(not_implemented).sum())
        raise HookNotImplemented(f"{hook}: not implemented (the stub's TEXGL_TODO ran for {n} of "
                                 f"{len(not_implemented)} inputs)")
    ok = accepts(exp, values)
    if ok.all():
        return Verdict(ok, f"{hook}: all {len(ok)} inputs accepted")
    bad = np.flatnonzero(~ok)
    order: list[tuple[int, str]] = []
    seen: set[int] = set()
    for mask, text in hints:  # the first failing input of each hint, in the hints' order
        hit = np.flatnonzero(~ok & np.asarray(mask, dtype=bool))
        if hit.size and len(order) < MAX_EXAMPLES:
            order.append((int(hit[0]), text))
            seen.add(int(hit[0]))
    unhinted = np.ones(len(ok), dtype=bool)
    for mask, _ in hints:
        unhinted &= ~np.asarray(mask, dtype=bool)
    if default_hint:  # one input that no hint covers, with the default hint, before more of the same
        hit = np.flatnonzero(~ok & unhinted)
        if hit.size and int(hit[0]) not in seen:
            order.append((int(hit[0]), default_hint))
            seen.add(int(hit[0]))
    for i in bad:
        if len(order) >= MAX_EXAMPLES:
            break
        if int(i) not in seen:
            text = next((t for m, t in hints if np.asarray(m, dtype=bool)[i]), default_hint)
            order.append((int(i), text))
            seen.add(int(i))
    lines = [f"{hook}: {len(bad)} of {len(ok)} inputs wrong"]
    for i, text in order:
        where = ", ".join(f"{name}={_fmt(np.asarray(a)[i])}" for name, a in inputs.items())
        line = f"  {hook} at {where}: {describe(exp, values, i)}"
        lines.append(line + (f": {text}" if text else ""))
    return Verdict(ok, "\n".join(lines))
