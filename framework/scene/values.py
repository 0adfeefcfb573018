"""The kinds of value a scene key holds, each read and checked in one place.

A kind's `read(raw)` returns the value as the dataclasses keep it, or raises `Invalid` saying what was found and
what is allowed. NaN, infinities and huge magnitudes are refused by every number, so no key can smuggle one in.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from framework.errors import did_you_mean

# Every number in a scene: world units, degrees, colours, parameters. float32, which the GPU gets, has 24 bits
# of mantissa: beyond 10^6 a world coordinate is coarser than 0.06, and squares of it overflow float32.
MAX_MAGNITUDE = 1e6
_MAGNITUDE_NOTE = " (float32 keeps 7 digits: larger values are not precise enough)"


class Invalid(Exception):
    """A value that does not fit its kind; `suffix` locates the bad part inside the key (`[1]` of a vector)."""

    def __init__(self, message: str, suffix: str = "") -> None:
        super().__init__(message)
        self.message, self.suffix = message, suffix


def type_name(value: Any) -> str:
    return {bool: "a boolean", int: "an integer", float: "a number", str: "a string", list: "an array",
            dict: "a table"}.get(type(value), type(value).__name__)


def shown(value: Any) -> str:
    """A value as a message quotes it, cut short (a scene may hold a megabyte string)."""
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def found(value: Any) -> str:
    return f"{type_name(value)} {shown(value)}"


def _fmt(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else f"{x:g}"


def _not_finite(raw: Any) -> str | None:
    """The message for NaN and ±infinity, which TOML spells nan and inf and which no key accepts."""
    if isinstance(raw, float) and math.isnan(raw):
        return "NaN is not allowed"
    if isinstance(raw, float) and math.isinf(raw):
        return "infinity is not allowed"
    return None


@dataclass(frozen=True)
class Number:
    """A finite number in [low, high]; an open end excludes its bound; `nonzero` excludes 0."""

    low: float = -MAX_MAGNITUDE
    high: float = MAX_MAGNITUDE
    low_open: bool = False
    high_open: bool = False
    nonzero: bool = False
    note: str = ""  # why the range is what it is, for the message

    @property
    def range(self) -> str:
        ends = [f"{_fmt(b)} excluded" for b, is_open in ((self.low, self.low_open), (self.high, self.high_open))
                if is_open]
        if len(ends) == 2:
            ends = ["exclusive"]
        if self.nonzero:
            ends.append("0 excluded")
        return f"between {_fmt(self.low)} and {_fmt(self.high)}" + (f" ({', '.join(ends)})" if ends else "")

    @property
    def allowed(self) -> str:
        return f"a number {self.range}"

    def read(self, raw: Any) -> float:
        bad = _not_finite(raw)
        if bad:
            raise Invalid(f"{bad}; expected {self.allowed}")
        if isinstance(raw, bool) or not isinstance(raw, (int, float)):
            raise Invalid(f"expected {self.allowed}, found {found(raw)}")
        below = raw < self.low or (self.low_open and raw == self.low)
        above = raw > self.high or (self.high_open and raw == self.high)
        if below or above or (self.nonzero and raw == 0):
            note = self.note or (_MAGNITUDE_NOTE if abs(raw) > MAX_MAGNITUDE else "")
            raise Invalid(f"{raw!r}: must be {self.range}{note}")
        return float(raw)


@dataclass(frozen=True)
class Integer:
    """A whole number in [low, high] (TOML integers only: 3.0 is a number, not a count)."""

    low: int
    high: int
    note: str = ""  # why the range is what it is, for the message

    @property
    def range(self) -> str:
        return f"from {self.low} to {self.high}"

    @property
    def allowed(self) -> str:
        return f"an integer {self.range}"

    def read(self, raw: Any) -> int:
        bad = _not_finite(raw)
        if bad:
            raise Invalid(f"{bad}; expected {self.allowed}")
        if isinstance(raw, bool) or not isinstance(raw, int):
            raise Invalid(f"expected {self.allowed}, found {found(raw)}")
        if not self.low <= raw <= self.high:
            raise Invalid(f"{raw!r}: must be {self.range}{self.note}")
        return raw


@dataclass(frozen=True)
class Boolean:
    allowed: str = "true or false"

    def read(self, raw: Any) -> bool:
        if not isinstance(raw, bool):
            raise Invalid(f"expected {self.allowed}, found {found(raw)}")
        return raw


@dataclass(frozen=True)
class Choice:
    """One of a few names."""

    options: tuple[str, ...]

    @property
    def allowed(self) -> str:
        return "one of " + ", ".join(self.options)

    def read(self, raw: Any) -> str:
        if not isinstance(raw, str):
            raise Invalid(f"expected a string ({', '.join(self.options)}), found {found(raw)}")
        if raw not in self.options:
            raise Invalid(f'{shown(raw)} is not allowed; allowed: {", ".join(self.options)}'
                          f"{did_you_mean(raw, self.options)}")
        return raw


@dataclass(frozen=True)
class File:
    """A path relative to the scene file's folder; the loader resolves it and checks the file exists."""

    allowed: str = "a file name (a string)"

    def read(self, raw: Any) -> str:
        if not isinstance(raw, str) or not raw or "\0" in raw:
            raise Invalid(f"expected {self.allowed}, found {found(raw)}")
        return raw


@dataclass(frozen=True)
class Vector:
    """`n` values of one kind, as a tuple; `broadcast` also takes a single value for all n."""

    n: int
    element: Number | Integer
    nonzero: bool = False  # not the zero vector (a direction)
    broadcast: bool = False

    @property
    def allowed(self) -> str:
        kind = "integers" if isinstance(self.element, Integer) else "numbers"
        one = f"{self.element.allowed}, or " if self.broadcast else ""
        return f"{one}an array of {self.n} {kind}, each {self.element.range}"

    def read(self, raw: Any) -> tuple:
        if self.broadcast and not isinstance(raw, list):
            try:
                return (self.element.read(raw),) * self.n
            except Invalid as error:
                raise Invalid(f"{error.message} (or an array of {self.n})") from None
        bad = _not_finite(raw)
        if bad:
            raise Invalid(f"{bad}; expected {self.allowed}")
        if not isinstance(raw, list) or len(raw) != self.n:
            what = f"an array of {len(raw)}" if isinstance(raw, list) else found(raw)
            raise Invalid(f"expected {self.allowed}, found {what}")
        values = []
        for i, item in enumerate(raw):
            try:
                values.append(self.element.read(item))
            except Invalid as error:
                raise Invalid(error.message, f"[{i}]") from None
        if self.nonzero and not any(values):
            raise Invalid("must not be the zero vector")
        return tuple(values)


Kind = Number | Integer | Boolean | Choice | File | Vector
