"""What autograder/recording.py stores: oracle results and arguments as JSON trees (arrays apart, by digest), and
how a live value is matched against a recorded one (floats within a few ulps, the rest exactly)."""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import importlib
from typing import Callable

import numpy as np

from autograder.assignments import is_oracle_module
from framework.errors import TexglError

ARG_ULPS = 8  # see recording.py's docstring: another CPU's grids differ by an ulp or two
INLINE = 16  # arrays of at most this many elements are written into the JSON tree itself
SHIPPED = ("framework.oracles.expect",)  # the acceptance model: shipped, unlike the assignments' oracles


def _digest(a: np.ndarray) -> str:
    h = hashlib.blake2b(digest_size=12)
    h.update(f"{a.dtype.str}{a.shape}".encode())
    h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


def _class_path(obj) -> str:
    cls = type(obj)
    if is_oracle_module(cls.__module__):
        raise TexglError(f"{cls.__module__}.{cls.__qualname__} is not shipped to students: define the dataclasses "
                         f"oracles return in {', '.join(SHIPPED)}")
    return f"{cls.__module__}:{cls.__qualname__}"


def encode(obj, arrays: dict[str, np.ndarray]):
    """A JSON tree for obj; arrays larger than INLINE go into `arrays` under their digest."""
    if obj is None or isinstance(obj, (bool, str)):
        return obj
    if isinstance(obj, (int, float)) and not isinstance(obj, np.generic):
        return obj  # JSON keeps 1 and 1.0 apart, and writes NaN and ±inf (Python's json reads them back)
    if isinstance(obj, np.generic):
        if obj.dtype.kind not in "biuf":
            raise TexglError(f"a numpy {obj.dtype} scalar cannot be recorded")
        return {"scalar": obj.dtype.str, "data": obj.item()}
    if isinstance(obj, np.ndarray):
        a = np.asarray(obj)  # a tainted view is stored as the plain array
        if a.dtype.hasobject:
            raise TexglError(f"an array of Python objects ({a.dtype}) cannot be recorded: use numbers or strings")
        if a.size <= INLINE and a.dtype.kind in "biuf":
            return {"array": a.dtype.str, "shape": list(a.shape), "data": [x.item() for x in a.ravel()]}
        key = _digest(a)
        arrays.setdefault(key, a.copy())
        return {"ref": key}
    if isinstance(obj, tuple):
        return {"tuple": [encode(x, arrays) for x in obj]}
    if isinstance(obj, list):
        return {"list": [encode(x, arrays) for x in obj]}
    if isinstance(obj, dict):
        if not all(isinstance(k, str) for k in obj):
            raise TexglError("a dict with keys other than strings cannot be recorded")
        return {"dict": {k: encode(v, arrays) for k, v in obj.items()}}
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return {"dataclass": _class_path(obj),
                "fields": {f.name: encode(getattr(obj, f.name), arrays) for f in dataclasses.fields(obj)}}
    raise TexglError(f"a {type(obj).__name__} cannot be recorded: oracles return arrays, numbers, strings, None, "
                     "tuples, lists, dicts of them or dataclasses")


def decode(tree, arrays: Callable[[str], np.ndarray]):
    if tree is None or isinstance(tree, (bool, str, int, float)):
        return tree
    if "scalar" in tree:
        return np.dtype(tree["scalar"]).type(tree["data"])
    if "array" in tree:
        return np.array(tree["data"], dtype=np.dtype(tree["array"])).reshape(tree["shape"])
    if "ref" in tree:
        return arrays(tree["ref"]).copy()
    if "tuple" in tree:
        return tuple(decode(x, arrays) for x in tree["tuple"])
    if "list" in tree:
        return [decode(x, arrays) for x in tree["list"]]
    if "dict" in tree:
        return {k: decode(v, arrays) for k, v in tree["dict"].items()}
    module, _, name = tree["dataclass"].partition(":")
    cls = functools.reduce(getattr, name.split("."), importlib.import_module(module))
    return cls(**{k: decode(v, arrays) for k, v in tree["fields"].items()})


def mismatch(recorded, live, where: str = "", rel: float | None = None, atol: float = 0.0) -> str | None:
    """Where `live` differs from `recorded` (floats: beyond |r − g| ≤ rel·max(|r|, |g|) + atol, rel ARG_ULPS ulps
    of the recorded dtype by default; the rest: at all); None where it does not."""
    sub = functools.partial(mismatch, rel=rel, atol=atol)
    if isinstance(recorded, (tuple, list)):
        if not isinstance(live, (tuple, list)) or len(live) != len(recorded):
            return f"{where or 'the value'}: a sequence of {len(recorded)} expected"
        return next((m for i, (r, g) in enumerate(zip(recorded, live)) if (m := sub(r, g, f"{where}[{i}]"))), None)
    if isinstance(recorded, dict):
        if not isinstance(live, dict) or live.keys() != recorded.keys():
            return f"{where or 'the value'}: keys {sorted(recorded)} expected"
        return next((m for k in recorded if (m := sub(recorded[k], live[k], f"{where}[{k!r}]"))), None)
    if dataclasses.is_dataclass(recorded):
        return sub(dataclasses.asdict(recorded), dataclasses.asdict(live) if dataclasses.is_dataclass(live) else None,
                   where)
    if isinstance(recorded, str) or recorded is None or isinstance(live, str) or live is None:
        return None if recorded == live else f"{where or 'the value'}: {live!r}, recorded {recorded!r}"
    r, g = np.asarray(recorded), np.asarray(live)
    if r.shape != g.shape:
        return f"{where or 'the value'}: shape {g.shape}, recorded {r.shape}"
    if r.dtype.kind != "f" or g.dtype.kind not in "fiu":
        return None if np.array_equal(r, g) else f"{where or 'the value'}: {_first_difference(r, g)}"
    g = g.astype(r.dtype)
    same = (r == g) | (np.isnan(r) & np.isnan(g))
    with np.errstate(invalid="ignore", over="ignore"):
        tol = (ARG_ULPS * np.finfo(r.dtype).eps if rel is None else rel) * np.maximum(np.abs(r), np.abs(g)) + atol
        close = np.abs(r - g) <= tol
    bad = ~(same | close)
    return f"{where or 'the value'}: {_first_difference(r, g, bad)}" if bad.any() else None


def _first_difference(r: np.ndarray, g: np.ndarray, bad: np.ndarray | None = None) -> str:
    bad = (r != g) if bad is None else bad
    i = np.unravel_index(int(np.flatnonzero(np.ravel(bad))[0]), r.shape) if r.ndim else ()
    return f"{g[i]!r} at {list(map(int, i))}, recorded {r[i]!r}"
