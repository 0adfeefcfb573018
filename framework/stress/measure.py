"""Run a Group on the GL device and compare it with its float64 reference."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from framework.errors import TexglError
from framework.hooks import NotImplementedHook, call_python
from framework.hookspec import HOOKS, PYTHON_HOOKS
from framework.probe import Prober
from framework.stress.model import Group, Outcome


def errors(group: Group, got: np.ndarray) -> np.ndarray:
    """(N,) the largest |got − reference| / unit of each row over non-free components, periodic ones modulo
    their period; inf where a result is not finite."""
    k = group.reference.shape[1]
    d = np.asarray(got, np.float64)[:, :k] - group.reference
    for c, p in enumerate(group.period):
        if p is not None:
            d[:, c] -= p * np.round(d[:, c] / p)
    if group.free is not None:
        d = np.where(group.free, 0.0, d)
    return np.where(np.isfinite(d), np.abs(d) / group.unit, np.inf).max(axis=1)


def outcome(group: Group, got: np.ndarray) -> Outcome:
    k = group.reference.shape[1]
    v = np.asarray(got, np.float64)[:, :k]
    finite = np.isfinite(v).all(axis=1)
    outside = finite & ((v < group.low) | (v > group.high)).any(axis=1)
    err = errors(group, got)
    worst = int(np.argmax(err))
    return Outcome(group.hook, group.label, len(v), group.exact, float(err[worst]),
                   tuple(float(x) for x in group.shown[worst]), tuple(float(x) for x in v[worst]),
                   tuple(float(x) for x in group.reference[worst]), int((~finite).sum()), int(outside.sum()))


def run(prober: Prober, hooks_dir: Path, group: Group) -> Outcome:
    if group.compute is not None:
        return _run_python(hooks_dir, group)
    spec = HOOKS[group.hook]
    file = hooks_dir / spec.assignment / spec.file
    if not file.is_file():
        raise TexglError(f"{file}: no such hook file (--hooks: a folder with ASSIGNMENT/{spec.file})")
    got = prober.run(file, spec.call, group.args, texture=group.texture, **group.probe)
    if not got.implemented:
        raise TexglError(f"{file}: {group.hook} is not implemented (it returns TEXGL_TODO)")
    return outcome(group, got.values)


def _run_python(hooks_dir: Path, group: Group) -> Outcome:
    """A numpy hook, in this process (instructors' command: the hook folder is theirs, not a student's)."""
    file = hooks_dir / PYTHON_HOOKS[group.hook]
    if not file.is_file():
        raise TexglError(f"{file}: no such hook file (--hooks: a folder with {PYTHON_HOOKS[group.hook]})")
    try:
        got = group.compute(lambda function, *args: call_python(file, function, *args))
    except NotImplementedHook:
        raise TexglError(f"{file}: {group.hook} is not implemented (it raises NotImplementedError)") from None
    except ValueError as error:  # the hook's result has the wrong shape
        raise TexglError(f"{file}: {error}") from None
    return outcome(group, got)
