"""Grading cost, from a cold process: `texgl grade ASSIGNMENT --hidden` for one submission, timed.

Each run is a fresh `python -m benchmarks.bench_grading --child ...` process (cold imports, a new worker, a new
GL context); the child reports its breakdown: start (interpreter and imports up to the first test), the
worker's context, compile (first probe of each hook and first render of each program: machine code), render,
probe (steady), compare, report (results.json, JUnit, HTML), and peak memory (ru_maxrss of itself and of its
children, the workers). Goal (issue 4): ≤ 5 s and < 500 MB on a 2-core machine without a GPU.

Each assignment is graded under each isolation level of `--levels` (TEXGL_SANDBOX_LEVEL), interleaved run by
run so that the machine's load drifts over all of them alike; the summary gives each level's median wall time as
a ratio to level "none" (the worker unboxed, as before the sandbox; goal of issue 23: bwrap ≤ 1.1× with fresh
code). Every run grades its own submission: the solution's (or the stub's) hook files, each starting with a
comment naming the run, so no two runs compile the same GLSL, as no two students do. Mesa's on-disk shader cache:
a box never has one (autograder/isolation: MESA_SHADER_CACHE_DISABLE in every box); unboxed (level "none") the
worker is the grader's own user, with its home's cache unless `--mesa-cache off` (the default: `home`, as a
grader runs). With distinct submissions, what that cache can hit is the framework's own programs (no hook file:
none in 01–03). The load average is printed with the figures.

    python benchmarks/bench_grading.py [ASSIGNMENT ...] [--submission solutions|stubs] [--repeat 3]
                                       [--levels none,bwrap,uid-fallback] [--mesa-cache home|off]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
T_PROCESS = time.perf_counter()


def distinct_copy(source: Path, into: Path, run: str) -> Path:
    """The hook files of `source`, each starting with a comment naming `run`: a submission no run shares."""
    into.mkdir()
    for f in source.iterdir():
        if f.suffix in (".glsl", ".py"):
            (into / f.name).write_text(("// " if f.suffix == ".glsl" else "# ") + f"run {run}\n" + f.read_text())
    return into


def child(assignment: str, submission: str, run: str) -> None:
    t_imports = time.perf_counter()
    from autograder.grade import grade
    from autograder.report import write_html, write_junit, write_results

    t_ready = time.perf_counter()
    source = ROOT / ("solutions" if submission == "solutions" else "assignments") / assignment
    with tempfile.TemporaryDirectory() as tmp:
        sub = distinct_copy(source, Path(tmp) / "submission", run)
        result = grade(assignment, sub, hidden=True, artifacts=Path(tmp))
        t_report = time.perf_counter()
        write_results(result, Path(tmp) / "results.json")
        write_junit(result, Path(tmp) / "junit.xml")
        write_html(result, Path(tmp) / "report.html")
        report_s = time.perf_counter() - t_report
    t = result.timings
    self_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    child_kb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    print(json.dumps({
        "assignment": assignment, "submission": submission, "tests": len(result.outcomes),
        "percent": result.percent, "imports_s": t_ready - t_imports,
        "worker_start_s": t.get("start", 0.0), "worker_import_s": t.get("worker_import", 0.0),
        "context_s": t.get("worker_context", 0.0), "compile_s": t.get("compile", 0.0), "probe_s": t.get("probe", 0.0), "render_s": t.get("render", 0.0),
        "compare_s": t.get("compare", 0.0), "grade_s": result.seconds, "report_s": report_s,
        "total_in_process_s": time.perf_counter() - T_PROCESS, "self_mb": self_kb / 1024,
        # the largest worker: its own ru_maxrss (a box's worker is no child of ours under bwrap), or our children's
        "worker_mb": max(t.get("gl_worker_mb", 0.0), t.get("py_worker_mb", 0.0), child_kb / 1024),
    }))


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("assignments", nargs="*", default=["01_mapping", "02_reconstruction", "03_prefiltering"])
    ap.add_argument("--submission", choices=("solutions", "stubs"), default="solutions")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--levels", default="none,bwrap", help="isolation levels to compare (the first is the base)")
    ap.add_argument("--mesa-cache", choices=("home", "off"), default="home",
                    help="unboxed runs: the grader's home cache (as a grader runs), or none (boxes never have one)")
    ap.add_argument("--child", metavar="RUN", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        child(args.assignments[0], args.submission, args.child)
        return 0
    cache = {"MESA_SHADER_CACHE_DISABLE": "true"} if args.mesa_cache == "off" else {}
    environ = {k: v for k, v in os.environ.items() if k != "MESA_SHADER_CACHE_DISABLE"}
    print(f"load average {' '.join(f'{v:.2f}' for v in os.getloadavg())} on {os.cpu_count()} cores; Mesa shader "
          f"cache: none in boxes, unboxed {'the grader home' if args.mesa_cache == 'home' else 'none'}; "
          f"a distinct submission per run")
    levels = args.levels.split(",")
    print(f"{'assignment':18} {'level':12} {'wall':>6} {'start':>6} {'w.start':>7} {'ctx':>5} {'compile':>7} "
          f"{'probe':>6} {'render':>6} {'compare':>7} {'report':>6} {'self MB':>7} {'worker MB':>9}")
    walls: dict[tuple[str, str], list[float]] = {}
    stamp = f"{os.getpid()}-{time.time_ns()}"
    for a in args.assignments:
        for k in range(args.repeat):
            for level in levels:
                t0 = time.perf_counter()
                out = subprocess.run([sys.executable, __file__, a, "--child", f"{stamp}-{k}-{level}",
                                      "--submission", args.submission], capture_output=True, text=True, cwd=ROOT,
                                     env={**environ, **cache, "PYTHONPATH": str(ROOT), "TEXGL_SANDBOX_LEVEL": level})
                wall = time.perf_counter() - t0
                if out.returncode != 0:
                    print(out.stderr[-2000:])
                    return 1
                r = json.loads(out.stdout.strip().splitlines()[-1])
                walls.setdefault((a, level), []).append(wall)
                start = wall - r["grade_s"] - r["report_s"]  # interpreter + imports + pytest's own start
                print(f"{a:18} {level:12} {wall:6.2f} {start:6.2f} {r['worker_start_s']:7.2f} {r['context_s']:5.2f} "
                      f"{r['compile_s']:7.2f} {r['probe_s'] + r['render_s'] - r['compile_s']:6.2f} "
                      f"{r['render_s']:6.2f} {r['compare_s']:7.2f} {r['report_s']:6.2f} "
                      f"{r['self_mb']:7.0f} {r['worker_mb']:9.0f}")
    for name, stat in (("median", statistics.median), ("best", min)):  # best of N: the least disturbed by load
        print(f"\n{name} wall, and its ratio to level {levels[0]}")
        for a in args.assignments:
            base = stat(walls[(a, levels[0])])
            print(f"{a:18} " + "  ".join(f"{lv} {stat(walls[(a, lv)]):.2f} s ({stat(walls[(a, lv)]) / base:.2f}x)"
                                          for lv in levels))
    print(f"load average {' '.join(f'{v:.2f}' for v in os.getloadavg())} at the end")
    print("wall: cold process to reports written; start: interpreter, imports, pytest; w.start: worker process "
          "(its imports + ctx, its GL context); compile: worker requests that compiled a program (compile + first "
          "draw); probe: the other probe and render requests (steady); render: all 128² renders (with their "
          "compiles); compare: OpenImageIO compare + FLIP + verdicts; report: results.json + JUnit + HTML")
    return 0


if __name__ == "__main__":
    sys.exit(main())
