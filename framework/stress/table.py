"""The stress results as text (one table per hook) and as JSON."""

from __future__ import annotations

import dataclasses
import itertools

from framework.stress.model import Outcome


def _g(x: float) -> str:
    return f"{x:.3g}"


def _row(o: Outcome) -> str:
    bound = _g(o.max_error) if o.exact else f"({_g(o.max_error)})"
    worst = ", ".join(_g(x) for x in o.worst_input)
    got = ", ".join(_g(x) for x in o.worst_got)
    exp = ", ".join(_g(x) for x in o.worst_expected)
    label = o.label.replace("|", "\\|")  # a | would end the markdown cell
    return (f"| {label} | {o.count} | {bound} | ({worst}) → ({got}), float64 ({exp}) | {o.nonfinite} "
            f"| {o.out_of_range} |")


def text(outcomes: list[Outcome], device: str) -> str:
    """Markdown tables, one per hook; an error in parentheses is outside the contract's bound (in range only)."""
    out = [f"device: {device}", "",
           "max error: against float64; absolute (u in turns, texel indices, λ in levels), relative past 1 for the",
           "cylinder's v, in units of the texture's range of values for the samplers (a weight's error), of max|image|",
           "for the summed-area table and the numpy pyramids, of the quad's max(|u|, |v|, 1) for seamless_gradients;",
           "(in parentheses): no bound is promised there, only finite and in range.", ""]
    for hook, rows in itertools.groupby(outcomes, key=lambda o: o.hook):
        out += [f"### `{hook}`", "", "| inputs | n | max error | worst input → result | NaN/Inf | out of range |",
                "|---|---|---|---|---|---|"]
        out += [_row(o) for o in rows] + [""]
    return "\n".join(out)


def as_json(outcomes: list[Outcome], device: str) -> dict:
    return {"device": device, "results": [dataclasses.asdict(o) for o in outcomes]}
