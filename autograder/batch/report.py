"""The class report, from the students' records (in name order, so a resumed batch writes the same files as an
uninterrupted one): class.csv (student, score per test, total, status), class.json, and class.html, one
self-contained page: the score histogram, the pass rate per test and per hook, the most common diagnosed
mistakes, the similarity pairs, and a link to each student's report."""

from __future__ import annotations

import csv
import html
import io
import json
from collections import Counter
from pathlib import Path

from autograder.report import write_atomic
from framework.hookspec import HOOKS, PYTHON_HOOKS

from autograder.batch.similarity import Pair, groups

BINS = 10


def test_names(records: list[dict]) -> list[str]:
    return sorted({t for r in records for t in r["tests"]})


def _cell(value):
    """A text cell a spreadsheet would run as a formula (=, +, -, @ first) is quoted: names and messages come
    from the students' files."""
    return "'" + value if isinstance(value, str) and value[:1] in ("=", "+", "-", "@", "\t", "\r") else value


def class_csv(records: list[dict]) -> str:
    tests = test_names(records)
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(["student", *tests, "total", "max", "status", "error"])
    for r in records:
        writer.writerow(map(_cell, [r["name"], *(r["tests"][t]["score"] if t in r["tests"] else "" for t in tests),
                                    r["score"], r["max_score"], r["status"],
                                    r["error"].splitlines()[0] if r["error"] else ""]))
    return buf.getvalue()


def hook_of(test: str) -> str:
    """The hook a test is about, by its name (test_sphere_uv_poles → sphere_uv); longest name first."""
    for hook in sorted([*HOOKS, *PYTHON_HOOKS], key=len, reverse=True):
        if hook in test:
            return hook
    return "(renders)"


def summary(records: list[dict], pairs: list[Pair]) -> dict:
    tests = test_names(records)
    graded = [r for r in records if r["status"] == "graded"]
    per_test = {t: sum(r["tests"].get(t, {}).get("status") == "passed" for r in graded) / max(len(graded), 1)
                for t in tests}
    hooks: dict[str, list[float]] = {}
    for t, rate in per_test.items():
        hooks.setdefault(hook_of(t), []).append(rate)
    percents = [100 * r["score"] / r["max_score"] if r["max_score"] else 0.0 for r in records]
    histogram = [0] * BINS
    for p in percents:
        histogram[min(int(p // (100 / BINS)), BINS - 1)] += 1
    mistakes = Counter(m for r in graded for m in {m for _, m in r["mistakes"]})  # students per mistake
    return {"students": len(records), "graded": len(graded), "errors": len(records) - len(graded),
            "histogram": histogram, "pass_rate_per_test": per_test,
            "pass_rate_per_hook": {h: sum(v) / len(v) for h, v in sorted(hooks.items())},
            "mistakes": mistakes.most_common(15),
            "similar_pairs": [vars(p) for p in pairs],
            "similar_groups": [vars(g) for g in groups(pairs)]}


CSS = ("body{font-family:sans-serif;margin:2em;max-width:70em}table{border-collapse:collapse}"
       "td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}.bar{background:#4a7;height:1em;display:inline-block}"
       ".error{color:#b00}")


def _bar(fraction: float, label: str = "") -> str:
    return f"<span class='bar' style='width:{fraction * 20:.2f}em'></span> {label or f'{100 * fraction:.0f} %'}"


def class_html(assignment: str, records: list[dict], s: dict) -> str:
    e = html.escape
    top = max(s["histogram"] + [1])
    hist = "".join(f"<tr><td>{k * 100 // BINS}–{(k + 1) * 100 // BINS} %</td><td>{_bar(n / top, str(n))}</td></tr>" for k, n in enumerate(s["histogram"]))
    tests = "".join(f"<tr><td>{e(t)}</td><td>{_bar(r)}</td></tr>" for t, r in s["pass_rate_per_test"].items())
    hooks = "".join(f"<tr><td>{e(h)}</td><td>{_bar(r)}</td></tr>" for h, r in s["pass_rate_per_hook"].items())
    mistakes = "".join(f"<tr><td>{n}</td><td>{e(m)}</td></tr>" for m, n in s["mistakes"]) or "<tr><td>none</td></tr>"
    pairs = "".join(f"<tr><td>{e(g['file'])}</td><td>{len(g['students'])}</td><td>{e(', '.join(g['students']))}</td>"
                    f"<td>{g['lowest']:.3f}</td></tr>" for g in s["similar_groups"]) \
        or "<tr><td colspan=4>none over the threshold</td></tr>"
    rows = "".join(
        f"<tr><td><a href='students/{e(r['name'])}/report.html'>{e(r['name'])}</a></td>"
        f"<td>{r['score']:g} / {r['max_score']:g}</td>"
        f"<td class='{'error' if r['status'] == 'error' else ''}'>{e(r['status'])} {e(r['error'][:200])}</td></tr>"
        for r in records)
    return (f"<!doctype html><html lang='en'><meta charset='utf-8'><title>texgl class · {e(assignment)}</title>"
            f"<style>{CSS}</style><body><h1>texgl class report · {e(assignment)}</h1>"
            f"<p>{s['students']} submissions: {s['graded']} graded, {s['errors']} error rows.</p>"
            f"<h2>Scores</h2><table>{hist}</table><h2>Pass rate per test</h2><table>{tests}</table>"
            f"<h2>Pass rate per hook</h2><table>{hooks}</table>"
            "<h2>Most common diagnosed mistakes</h2><p>Students whose failures the judge put down to each mistake: the names its per-test hints gave (a neutral hint counts for none)."
            f"</p><table><tr><th>students</th><th>mistake</th></tr>{mistakes}</table>"
            "<h2>Similar hook files</h2><p>A signal for a person to look at (comments, whitespace and names "
            f"normalised away), never a score: students linked by pairs over the threshold, with the lowest "
            f"linking similarity; the pairs are in class.json.</p><table><tr><th>file</th><th>students</th>"
            f"<th>who</th><th>lowest</th></tr>{pairs}</table>"
            f"<h2>Students</h2><table><tr><th>student</th><th>score</th><th>status</th></tr>{rows}</table>"
            "</body></html>")


def write_class(out: Path, assignment: str, records: list[dict], pairs: list[Pair]) -> None:
    records = sorted(records, key=lambda r: r["name"])
    s = summary(records, pairs)
    write_atomic(out / "class.csv", class_csv(records).encode())
    slim = [{k: v for k, v in r.items() if k not in ("traceback",)} for r in records]
    write_atomic(out / "class.json", (json.dumps({"assignment": assignment, "summary": s, "students": slim},
                                                 indent=1, sort_keys=True) + "\n").encode())
    write_atomic(out / "class.html", class_html(assignment, records, s).encode())
