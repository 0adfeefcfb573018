"""`texgl bench`: every method against its ground truth on the bench scenes, and what each feature costs; a table
on stdout, and under `--out DIR` bench.json, bench.md and pareto.png (matplotlib, the optional extra `chart`).
`--update-readmes` writes the tables and the chart into the READMEs' marked blocks (framework/bench/readmes.py).
Benchmarks measure; tests never assert timings."""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Callable
from pathlib import Path

from framework import strict_json
from framework.bench import feature_cost, method_table, readmes, report
from framework.bench.cases import CASES
from framework.bench.methods import METHODS, QUICK_METHODS
from framework.bench.sections import sections
from framework.errors import TexglError

# (runs, ground-truth samples per axis, methods): on a quiet 2-core machine the full bench took 415 s (226 s of it the
# antialiasing truths, cached after), --quick 32 s
FULL = (9, 8, METHODS)
QUICK = (5, 4, tuple(m for m in METHODS if m.filter in QUICK_METHODS))


def run(quick: bool, size: tuple[int, int], backend: str | None, runs: int | None = None) -> dict:
    from framework.platforms import create_context

    default_runs, ss, methods = QUICK if quick else FULL
    runs = runs or default_runs
    context = create_context(backend)
    try:
        info = context.gl.info
        load = os.getloadavg()  # before: the figures are read beside the machine's load (it may be shared)
        result = {"device": f"{context.backend}: {info['GL_RENDERER']}", "renderer": info["GL_RENDERER"],
                  "load_average": [round(v, 2) for v in load], "cores": os.cpu_count(),
                  "backend": context.backend, "size": list(size), "runs": runs, "quick": quick}
        measures: dict[str, Callable[[], object]] = {
            "cases": lambda: [method_table.measure_case(context, c, methods, size, runs, ss) for c in CASES],
            "features": lambda: [feature_cost.measure_case(context, c, size, runs, quick)
                                 for c in (CASES[:1] if quick else feature_cost.feature_cases())],
            **{s.SECTION: (lambda s=s: s.run(context, quick, size, runs, ss)) for s in sections()}}
        seconds = {}
        for name, measure in measures.items():  # each section's wall time, to see where a run's time goes
            t0 = time.perf_counter()
            result[name] = measure()
            seconds[name] = round(time.perf_counter() - t0, 1)
        result["seconds"] = seconds
        result["load_average_after"] = [round(v, 2) for v in os.getloadavg()]
        return result
    finally:
        context.release()


def write_chart(result: dict, path: Path) -> str | None:
    """The chart, or why not."""
    try:
        from framework.bench import pareto

        pareto.chart(result, path)
        for s in sections():
            if hasattr(s, "chart") and s.SECTION in result:
                s.chart(result[s.SECTION], path.with_name(f"{s.SECTION}.png"))
    except ImportError:
        return "no chart: matplotlib is missing (pip install 'texgl[chart]')"
    return None


def main(args: argparse.Namespace, backend: str | None = None) -> int:
    from framework.scene.load import parse_size

    if args.runs is not None and args.runs < 5:
        raise TexglError(f"{args.runs}: at least 5 frames make a median worth reading", where="--runs")
    if args.out is not None and args.out.exists() and not args.out.is_dir():
        raise TexglError(f"{args.out}: a file; --out takes a folder (made if missing)", where="--out")
    result = run(args.quick, parse_size(args.size), backend, args.runs)
    text = report.markdown(result)
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "bench.json").write_text(strict_json.dumps(result, indent=2) + "\n")
        (args.out / "bench.md").write_text(text + "\n")
        if (why := write_chart(result, args.out / "pareto.png")) is not None:
            print(why)
    if args.update_readmes:
        if (why := write_chart(result, readmes.CHART)) is not None:
            raise TexglError(why, where="--update-readmes")
        readmes.JSON.write_text(strict_json.dumps(result, indent=2) + "\n")
        for path in readmes.update(text):
            print(f"updated {path}")
    print(strict_json.dumps(result, indent=2) if args.json else text)
    return 0
