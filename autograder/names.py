"""Names that come from a submission (its folder, its files, the submitters of an export) as reports show
them: never decoded strictly, so a name that is not UTF-8 can neither crash a report nor pass for another."""

from __future__ import annotations

import re
import unicodedata

_SPACE_OR_PUNCT = re.compile(r"[\s_.\-@+]+")


def shown(name: str | bytes) -> str:
    """`name` with every byte that is not UTF-8 written as \\xNN (a file name Python decoded with
    surrogateescape holds them as lone surrogates, which no UTF-8 writer accepts)."""
    data = name if isinstance(name, bytes) else name.encode("utf-8", "surrogateescape")
    return data.decode("utf-8", "backslashreplace")


def normalised(name: str) -> str:
    """The form two names are compared in: NFKC, case folded, runs of spaces and punctuation as one "_"
    ("Alice  Martin", "alice_martin" and "Alice.Martin" are one person to a reader of the class list)."""
    return _SPACE_OR_PUNCT.sub("_", unicodedata.normalize("NFKC", shown(name)).casefold()).strip("_")
