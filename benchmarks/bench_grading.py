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
    """One cold grading, in the order `texgl grade` takes (autograder/cli.py): where the code has Sandbox.spawn,
    the GL worker is spawned before pytest is imported. Prints its split as JSON."""
    stamps = {}
    t = time.perf_counter()
    import numpy  # noqa: F401 - each of the grader's heavy imports, timed in the order the grader makes them

    stamps["numpy"] = time.perf_counter() - t
    t = time.perf_counter()
    from autograder.sandbox import Sandbox

    stamps["sandbox_module"] = time.perf_counter() - t
    t_spawn = time.perf_counter()
    sandbox = Sandbox()
    if hasattr(sandbox, "spawn"):
        sandbox.spawn()
    stamps["spawn"] = time.perf_counter() - t_spawn
    for name, module in (("pytest", "pytest"), ("OpenImageIO", "OpenImageIO"), ("grader_modules", "autograder.grade"),
                         ("report_module", "autograder.report")):
        t = time.perf_counter()
        __import__(module)
        stamps[name] = time.perf_counter() - t
    from autograder.grade import grade
    from autograder.report import write_html, write_junit, write_results

    source = ROOT / ("solutions" if submission == "solutions" else "assignments") / assignment
    with tempfile.TemporaryDirectory() as tmp:
        sub = distinct_copy(source, Path(tmp) / "submission", run)
        result = grade(assignment, sub, hidden=True, sandbox=sandbox, artifacts=Path(tmp))
        t = time.perf_counter()
        sandbox.close()
        stamps["close"] = time.perf_counter() - t
        t_report = time.perf_counter()
        write_results(result, Path(tmp) / "results.json")
        write_junit(result, Path(tmp) / "junit.xml")
        write_html(result, Path(tmp) / "report.html")
        report_s = time.perf_counter() - t_report
    t = result.timings
    requests = getattr(sandbox, "requests", [])  # (what, seconds, programs): the worker's own account
    compiling = [(w, s, c) for w, s, c in requests if c]
    self_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    child_kb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    ready = sandbox.ready
    print(json.dumps({
        "assignment": assignment, "submission": submission, "tests": len(result.outcomes),
        "percent": result.percent, **{f"{k}_s": v for k, v in stamps.items()},
        "collect_s": t.get("collect", 0.0), "waited_s": t.get("start", 0.0),
        "worker_ready_s": ready.get("start_s", 0.0), "worker_import_s": ready.get("import_s", 0.0),
        "context_s": ready.get("context_s", 0.0), "compile_s": t.get("compile", 0.0),
        "programs": sum(c for *_, c in compiling),
        "probe_programs": sum(c for w, _, c in compiling if w.startswith("probe")),
        "render_programs": sum(c for w, _, c in compiling if w.startswith("render")),
        "probe_s": t.get("probe", 0.0), "render_s": t.get("render", 0.0),
        "compare_s": t.get("compare", 0.0), "grade_s": result.seconds, "report_s": report_s,
        "total_in_process_s": time.perf_counter() - T_PROCESS, "self_mb": self_kb / 1024,
        # the largest worker: its own ru_maxrss (a box's worker is no child of ours under bwrap), or our children's
        "worker_mb": max(t.get("gl_worker_mb", 0.0), t.get("py_worker_mb", 0.0), child_kb / 1024),
    }))


def _columns(r: dict, wall: float) -> str:
    imports = r["numpy_s"] + r["sandbox_module_s"] + r["pytest_s"] + r["OpenImageIO_s"] + r["grader_modules_s"]
    python = wall - r["total_in_process_s"]  # the interpreter's start and site, before the script's first line
    steady = r["probe_s"] + r["render_s"] - r["compile_s"]
    return (f"{wall:6.2f} {python:6.2f} {imports:7.2f} {r['pytest_s']:6.2f} {r['OpenImageIO_s']:5.2f} "
            f"{r['spawn_s']:5.2f} {r['collect_s']:7.2f} {r['waited_s']:6.2f} {r['worker_ready_s']:7.2f} "
            f"{r['worker_import_s']:5.2f} {r['context_s']:4.2f} {r['compile_s']:7.2f} "
            f"{r['probe_programs']:>2}+{r['render_programs']:<2} {steady:6.2f} {r['compare_s']:7.2f} "
            f"{r['close_s']:5.2f} {r['report_s']:6.2f} {r['self_mb']:5.0f} {r['worker_mb']:6.0f} {r['percent']:5.1f}")


HEADER = (f"{'wall':>6} {'python':>6} {'imports':>7} {'pytest':>6} {'OIIO':>5} {'spawn':>5} {'collect':>7} "
          f"{'waited':>6} {'w.ready':>7} {'w.imp':>5} {'ctx':>4} {'compile':>7} {'progs':>5} {'steady':>6} "
          f"{'compare':>7} {'close':>5} {'report':>6} {'MB':>5} {'w.MB':>6} {'%':>5}")
LEGEND = """wall: cold process to reports written; python: the interpreter's own start; imports: the grader's (numpy,
the sandbox module, pytest, OpenImageIO, the grading modules; pytest and OIIO also shown alone); spawn: the box
started (the GL worker spawned, not waited for, where the code has Sandbox.spawn); collect: grade() to pytest's
collection done (its configuration, plugins and the test modules' imports); waited: the grader waiting for the GL
worker to be ready; w.ready: the GL worker's spawn to ready (bwrap, its Python, w.imp its imports, ctx its EGL
context); compile: the worker's requests that compiled programs (GLSL to llvmpipe machine code, first draw
included), progs: programs compiled for probes + renders; steady: the other probe and render requests; compare:
OpenImageIO + FLIP + the judge's verdicts; close: the workers' exit; report: results.json + JUnit + HTML; MB: the
grader's peak RSS, w.MB the largest worker's; %: the score (the solutions must have 100)"""


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("assignments", nargs="*", default=["01_mapping", "02_reconstruction", "03_prefiltering"])
    ap.add_argument("--submission", choices=("solutions", "stubs"), default="solutions")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--levels", default="none,bwrap", help="isolation levels to compare (the first is the base)")
    ap.add_argument("--against", metavar="CHECKOUT", type=Path,
                    help="another checkout of texgl (a clone of main) graded the same way, interleaved run by run: "
                         "its figures and the ratios to it, measured in the same period")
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
    roots = [("this", ROOT)] + ([("against", args.against.resolve())] if args.against else [])
    variants = [(label, root, level) for level in args.levels.split(",") for label, root in roots]
    print(f"{'assignment':18} {'code':7} {'level':6} {HEADER} {'cpu':>5} {'load':>5}")
    walls: dict[tuple[str, str, str], list[float]] = {}
    cpus: dict[tuple[str, str, str], list[float]] = {}
    stamp = f"{os.getpid()}-{time.time_ns()}"
    for a in args.assignments:
        for k in range(args.repeat):
            for label, root, level in (variants if k % 2 == 0 else variants[::-1]):  # ABBA: drift falls on both
                cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
                t0 = time.perf_counter()
                out = subprocess.run([sys.executable, __file__, a, "--child", f"{stamp}-{k}-{level}-{label}",
                                      "--submission", args.submission], capture_output=True, text=True, cwd=root,
                                     env={**environ, **cache, "PYTHONPATH": str(root), "TEXGL_SANDBOX_LEVEL": level})
                wall = time.perf_counter() - t0
                cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)  # the grading (its boxes only when unboxed)
                cpu = cpu1.ru_utime - cpu0.ru_utime + cpu1.ru_stime - cpu0.ru_stime
                if out.returncode != 0:
                    print(out.stderr[-2000:])
                    return 1
                r = json.loads(out.stdout.strip().splitlines()[-1])
                walls.setdefault((a, label, level), []).append(wall)
                cpus.setdefault((a, label, level), []).append(cpu)
                print(f"{a:18} {label:7} {level:6} {_columns(r, wall)} {cpu:5.2f} {os.getloadavg()[0]:5.2f}")
    base_label, _, base_level = variants[0]
    for name, stat in (("median", statistics.median), ("best", min)):  # best of N: the least disturbed by load
        print(f"\n{name} wall, and its ratio to {base_label} {base_level}")
        for a in args.assignments:
            base = stat(walls[(a, base_label, base_level)])
            print(f"{a:18} " + "  ".join(f"{label} {level} {stat(walls[(a, label, level)]):.2f} s "
                                          f"({stat(walls[(a, label, level)]) / base:.2f}x)"
                                          for label, _, level in variants))
    print(f"\nmedian CPU seconds (user + system; under bwrap the grader's only), and its ratio to {base_label} "
          f"{base_level}")
    for a in args.assignments:
        base = statistics.median(cpus[(a, base_label, base_level)])
        print(f"{a:18} " + "  ".join(f"{label} {level} {statistics.median(cpus[(a, label, level)]):.2f} s "
                                      f"({statistics.median(cpus[(a, label, level)]) / base:.2f}x)"
                                      for label, _, level in variants))
    print(f"load average {' '.join(f'{v:.2f}' for v in os.getloadavg())} at the end")
    print(LEGEND + "; cpu: CPU seconds (user + system) of the processes reaped under the run: the grader's, and the "
          "workers' only when unboxed (a bwrap box's processes are reaped inside its PID namespace, not counted)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
