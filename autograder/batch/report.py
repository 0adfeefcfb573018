"""The class report, from the students' records (in key order, so a resumed batch writes the same files as an
uninterrupted one): class.csv (student, name, score per test, total, max, status, failing tests, error),
class.json, and class.html, one self-contained page (no network; a few lines of its own script sort the
students' table by any column): the statuses, the score histogram, the pass rate per test and per hook, the
most common diagnosed mistakes, the similarity pairs, and each student's row with a link to their report.
Scores are shown to DECIMALS places; every name and message from a submission is escaped."""

from __future__ import annotations

import csv
import html
import io
from collections import Counter
from pathlib import Path
from urllib.parse import quote

from autograder.report import write_atomic
from framework.hookspec import HOOKS, PYTHON_HOOKS
from framework import strict_json

from autograder.batch.similarity import MIN_SHARED, THRESHOLD, Signal, groups

BINS = 10
DECIMALS = 2  # of the scores shown (the records keep 4)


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
    writer.writerow(["student", "name", *tests, "total", "max", "status", "failing", "error"])
    for r in records:
        writer.writerow(map(_cell, [r["name"], r.get("display", r["name"]),
                                    *(round(r["tests"][t]["score"], DECIMALS) if t in r["tests"] else "" for t in tests),
                                    round(r["score"], DECIMALS), r["max_score"], r["status"],
                                    " ".join(r.get("failing", [])), r["error"].splitlines()[0] if r["error"] else ""]))
    return buf.getvalue()


def hook_of(test: str) -> str:
    """The hook a test is about, by its name (test_sphere_uv_poles → sphere_uv); longest name first."""
    for hook in sorted([*HOOKS, *PYTHON_HOOKS], key=len, reverse=True):
        if hook in test:
            return hook
    return "(renders)"


def summary(records: list[dict], signal: Signal) -> dict:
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
            "statuses": {k: n for k, n in sorted(Counter(r["status"] for r in records).items())},
            "histogram": histogram, "pass_rate_per_test": per_test,
            "pass_rate_per_hook": {h: sum(v) / len(v) for h, v in sorted(hooks.items())},
            "mistakes": mistakes.most_common(15),
            "similar_pairs": [vars(p) for p in signal.pairs],
            "similar_groups": [vars(g) for g in groups(signal.pairs)],
            "base_copies": signal.base_copies}


CSS = ("body{font-family:sans-serif;margin:2em;max-width:70em}table{border-collapse:collapse}"
       "td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}.bar{background:#4a7;height:1em;display:inline-block}"
       ".error{color:#b00}th[data-sort]{cursor:pointer;user-select:none}th[data-sort]:after{content:' \\2195';color:#999}"
       "td.n{text-align:right;white-space:nowrap}")
# Click a header of the students' table: sort by it (numbers by value), again: the other way.
SORT_JS = ("document.querySelectorAll('table.sortable').forEach(function(t){t.querySelectorAll('th').forEach("
           "function(th,i){th.dataset.sort='';th.onclick=function(){var b=t.tBodies[0],rows=[].slice.call(b.rows),"
           "up=th.dataset.dir!=='up';th.dataset.dir=up?'up':'down';rows.sort(function(x,y){var a=x.cells[i],"
           "c=y.cells[i],p=a.dataset.v,q=c.dataset.v,r=(p!==undefined&&q!==undefined)?(+p)-(+q):"
           "a.textContent.localeCompare(c.textContent);return up?r:-r;});rows.forEach(function(r){b.appendChild(r);});};});});")


def _score(value: float) -> str:
    return f"{round(value, DECIMALS):g}"


def _bar(fraction: float, label: str = "") -> str:
    return f"<span class='bar' style='width:{fraction * 20:.2f}em'></span> {label or f'{100 * fraction:.0f} %'}"


def similar_text(s: dict) -> str:
    copies = "; ".join(f"{html.escape(f)}: " + ", ".join(f"{len(v)} equal to the {k}" for k, v in c.items())
                       for f, c in s["base_copies"].items())
    return ("<p>A signal for a person to look at, never a score. Comments, whitespace and names are normalised "
            "away; code that matches the solution or the handout's stub is left out, and a 5-token run weighs by "
            "how rare it is in the class (one most of the class shares weighs nothing). Listed: students linked "
            f"by pairs at {THRESHOLD:g} or more (weighted Jaccard, over at least {MIN_SHARED} shared runs), with "
            f"the lowest linking similarity; the pairs are in class.json.{' Handed in as given: ' + copies + '.' if copies else ''}</p>")


def class_html(assignment: str, records: list[dict], s: dict, engine: dict | None = None) -> str:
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
        f"<tr><td><a href='students/{e(quote(r['name']))}/report.html'>{e(r['name'])}</a></td>"
        f"<td>{e(r.get('display', r['name']))}</td>"
        f"<td class='n' data-v='{r['score']:.4f}'>{_score(r['score'])} / {r['max_score']:g}</td>"
        f"<td class='n' data-v='{_percent(r):.2f}'>{_percent(r):.0f} %</td>"
        f"<td class='{'' if r['status'] == 'graded' else 'error'}'>{e(r['status'])}</td>"
        f"<td>{_failing(r)}</td><td>{e(r['error'].splitlines()[0][:200] if r['error'] else '')}</td></tr>"
        for r in records)
    statuses = ", ".join(f"{n} {e(k)}" for k, n in s["statuses"].items())
    who = (f" Graded by {engine['workers']} worker(s) ({e(engine['executor'])}) in this run."
           if engine and engine.get("workers") else "")
    return (f"<!doctype html><html lang='en'><meta charset='utf-8'><title>texgl class · {e(assignment)}</title>"
            f"<style>{CSS}</style><body><h1>texgl class report · {e(assignment)}</h1>"
            f"<p>{s['students']} submissions: {statuses or 'none'}.{who}</p>"
            f"<h2>Scores</h2><table>{hist}</table><h2>Pass rate per test</h2><table>{tests}</table>"
            f"<h2>Pass rate per hook</h2><table>{hooks}</table>"
            "<h2>Most common diagnosed mistakes</h2><p>Students whose failures the judge put down to each mistake: the names its per-test hints gave (a neutral hint counts for none)."
            f"</p><table><tr><th>students</th><th>mistake</th></tr>{mistakes}</table>"
            f"<h2>Similar hook files</h2>{similar_text(s)}<table><tr><th>file</th><th>students</th>"
            f"<th>who</th><th>lowest</th></tr>{pairs}</table>"
            "<h2>Students</h2><p>Click a column's header to sort by it.</p><table class='sortable'><thead><tr>"
            "<th>student</th><th>name</th><th>score</th><th>%</th><th>status</th><th>failing tests</th>"
            f"<th>reason</th></tr></thead><tbody>{rows}</tbody></table><script>{SORT_JS}</script>"
            "</body></html>")


def _failing(r: dict) -> str:
    failing = r.get("failing", [])
    if failing and len(failing) == len(r["tests"]):
        return f"all {len(failing)}"
    return html.escape(", ".join(failing))


def _percent(r: dict) -> float:
    return 100 * r["score"] / r["max_score"] if r["max_score"] else 0.0


def write_class(out: Path, assignment: str, records: list[dict], signal: Signal,
                engine: dict | None = None) -> None:
    """`engine`: this run's executor and worker count, for the page's header only (class.csv and class.json
    stay the same whichever engine graded the class)."""
    records = sorted(records, key=lambda r: r["name"])
    s = summary(records, signal)
    write_atomic(out / "class.csv", class_csv(records).encode())
    slim = [{k: v for k, v in r.items() if k not in ("traceback",)} for r in records]
    write_atomic(out / "class.json", (strict_json.dumps({"assignment": assignment, "summary": s, "students": slim},
                                                 indent=1, sort_keys=True) + "\n").encode())
    write_atomic(out / "class.html", class_html(assignment, records, s, engine).encode())
