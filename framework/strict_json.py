"""JSON that every parser reads (RFC 8259): the reports texgl writes for other programs (results.json for
Gradescope, class.json, bench.json) hold only finite numbers or null. Python's json writes NaN and ±Infinity
by default, which JavaScript's and Ruby's JSON.parse reject; here a non-finite float becomes null (an image
rule without a hard-fail bound, `hardfail = inf`, reads "no bound"), and allow_nan=False makes a miss an error."""

from __future__ import annotations

import json
import math

import numpy as np


def finite(obj):
    """`obj` with numpy scalars as Python numbers and every NaN or ±inf as None (dicts, lists and tuples walked)."""
    if isinstance(obj, np.generic):
        obj = obj.item()
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: finite(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [finite(v) for v in obj]
    return obj


def dumps(obj, **kwargs) -> str:
    return json.dumps(finite(obj), allow_nan=False, **kwargs)


def _refuse(name: str):
    raise ValueError(f"{name} is not JSON (RFC 8259 has no NaN or Infinity)")


def loads(text: str):
    """A strict reader: NaN, Infinity and -Infinity are errors, as in JavaScript's JSON.parse."""
    return json.loads(text, parse_constant=_refuse)
