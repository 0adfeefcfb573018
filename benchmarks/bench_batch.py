"""A class graded by `texgl grade-batch -j 2`: throughput (submissions per minute), peak memory per batch worker
(its own ru_maxrss and its GL and numpy workers'), and the per-submission cost broken down (start, context,
compile, probe, render, compare, report: the means of the students' records).

The class is generated: copies of the solution, correct variants (renamed, recommented), the stub, the mutants of
tests/autograder/test_autograder_mutants.py, and hostile kinds (a hook that does not compile, a file over the
size limit, a symlinked hook, a zip-slip zip, a zipped solution). Every submission is distinct: its hook file
starts with a comment naming it, so that no two are the same GLSL (as in a real class: a shader cache would
otherwise measure its own hits). Goal (issue 23): ≥ 90 submissions a minute for 01_mapping on a quiet 2-core
machine, ≥ 60 under load 3, each worker under 500 MB. The load average is printed beside the figures (before
and after): the machine may be shared.

    python benchmarks/bench_batch.py [--count 60] [--jobs 2] [--assignment 01_mapping] [--executor local|dask|both]
                                     [--against CHECKOUT] [--repeat 1] [--json]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "autograder"))  # the mutants' module imports its helpers beside it, as pytest does

from framework.hooks import ASSIGNMENTS, SOLUTIONS  # noqa: E402
from tests.autograder.test_autograder_mutants import FILE, MUTANTS  # noqa: E402

PARTS = ("start", "collect", "worker_context", "compile", "probe", "render", "compare", "report")


def _kinds(assignment: str) -> list:
    """(name, writer(folder_or_zip_path)) for each kind of submission, cycled to make the class."""
    file = FILE[assignment]
    solution = (SOLUTIONS / assignment / file).read_text()
    stub = (ASSIGNMENTS / assignment / file).read_text()

    def text(t):
        return lambda path: (path.mkdir(), (path / file).write_text(f"// {path.name}\n{t}"))

    def zipped(entries):
        def write(path):
            with zipfile.ZipFile(path.with_suffix(".zip"), "w") as z:
                for name, data in entries.items():
                    z.writestr(name, f"// {path.name}\n{data}")
        return write

    def symlink(path):
        path.mkdir()
        (path / file).symlink_to("/etc/passwd")

    kinds = [("solution", text(solution)), ("variant", text("// mine\n" + solution.replace("    ", "\t"))),
             ("stub", text(stub)), ("broken", text(solution + "\nvec2 unfinished( {\n")),
             ("huge", text(solution + "//" + "x" * (2 << 20))), ("symlink", symlink),
             ("zipslip", zipped({f"../{file}": solution})), ("zipped", zipped({f"me/{file}": solution}))]
    kinds += [(f"mutant{k}", text(solution.replace(old, new))) for k, (a, _, old, new, _) in enumerate(MUTANTS)
              if a == assignment]
    return kinds


def make_class(root: Path, assignment: str, count: int) -> dict[str, int]:
    kinds, made = _kinds(assignment), {}
    for k in range(count):
        name, write = kinds[k % len(kinds)]
        write(root / f"{k:03d}_{name}")
        made[name.rstrip("0123456789")] = made.get(name.rstrip("0123456789"), 0) + 1
    return made


def run_batch(classroom: Path, out: Path, assignment: str, jobs: int, executor: str, root: Path) -> dict:
    """One `texgl grade-batch` of `classroom` by the code in `root` (this checkout or another), timed."""
    load_before = os.getloadavg()
    cpu_before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "framework.cli", "grade-batch", str(classroom), "--assignment",
                           assignment, "--out", str(out), "-j", str(jobs), "--executor", executor], cwd=root,
                          env={**os.environ, "PYTHONPATH": str(root)}, stdout=subprocess.DEVNULL,
                          stderr=subprocess.PIPE, text=True)  # the progress bar and Dask's log: shown on failure
    wall = time.perf_counter() - t
    cpu_after = resource.getrusage(resource.RUSAGE_CHILDREN)  # the batch, its workers and their boxes (all reaped)
    cpu = (cpu_after.ru_utime - cpu_before.ru_utime) + (cpu_after.ru_stime - cpu_before.ru_stime)
    if done.returncode != 0:
        raise SystemExit(f"grade-batch ({executor}, {root}) exited {done.returncode}:\n{done.stderr[-3000:]}")
    records = [json.loads(p.read_text()) for p in (out / "students").glob("*/record.json")]
    graded = [r for r in records if r["status"] == "graded"]
    return {
        "assignment": assignment, "submissions": len(records), "jobs": jobs, "executor": executor,
        "code": str(root), "error_rows": len(records) - len(graded), "wall_s": round(wall, 2),
        "per_minute": round(60 * len(records) / wall, 1),
        # CPU seconds (user + system) per submission of the processes reaped under grade-batch: its own and its
        # batch workers'; a bwrap box's are not counted (its processes are reaped inside its PID namespace)
        "cpu_s_per_submission": round(cpu / len(records), 3),
        "peak_mb": {"batch_worker": round(max(r["batch_worker_mb"] for r in records), 1),
                    "gl_worker": round(max(r["timings"].get("gl_worker_mb", 0) for r in graded), 1),
                    "py_worker": round(max(r["timings"].get("py_worker_mb", 0) for r in graded), 1)},
        "mean_s": {p: round(statistics.fmean(r["timings"].get(p, 0.0) for r in graded), 4) for p in PARTS},
        "mean_submission_s": round(statistics.fmean(r["seconds"] for r in records), 4),
        "load_average": {"before": [round(v, 2) for v in load_before], "after": [round(v, 2) for v in os.getloadavg()],
                         "cores": os.cpu_count()},
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--count", type=int, default=60)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--assignment", default="01_mapping", choices=sorted(FILE))
    ap.add_argument("--executor", default="local", help="local, dask, or both (interleaved, one class)")
    ap.add_argument("--against", metavar="CHECKOUT", type=Path,
                    help="another checkout of texgl (a clone of main): the same class graded by its code too, "
                         "interleaved, for ratios measured in the same period")
    ap.add_argument("--repeat", type=int, default=1, help="rounds, each variant once a round (ABBA order)")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    executors = ["local", "dask"] if a.executor == "both" else [a.executor]
    roots = [("this", ROOT)] + ([("against", a.against.resolve())] if a.against else [])
    variants = [(label, root, ex) for ex in executors for label, root in roots]
    results: dict[tuple[str, str], list[dict]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        classroom = Path(tmp) / "class"
        classroom.mkdir()
        made = make_class(classroom, a.assignment, a.count)
        print(f"class: {a.count} distinct submissions of {a.assignment} ({made}); -j {a.jobs}")
        for k in range(a.repeat):
            for n, (label, root, ex) in enumerate(variants if k % 2 == 0 else variants[::-1]):
                r = run_batch(classroom, Path(tmp) / f"out{k}-{n}", a.assignment, a.jobs, ex, root)
                results.setdefault((label, ex), []).append(r)
                if a.json:
                    print(json.dumps({**r, "kinds": made, "label": label}, indent=1))
                    continue
                load = r["load_average"]
                print(f"{label:7} {ex:5}: {r['submissions']} submissions ({r['error_rows']} error rows) in "
                      f"{r['wall_s']} s, {r['per_minute']} per minute; load average "
                      f"{' '.join(map(str, load['before']))} before, {' '.join(map(str, load['after']))} after, "
                      f"{load['cores']} cores")
                print(f"        CPU {r['cpu_s_per_submission']} s a submission (grade-batch and its batch workers; "
                      "a bwrap box's own CPU is not counted)")
                print(f"        peak MB: {r['peak_mb']}; mean per graded submission (s): "
                      + ", ".join(f"{p} {v}" for p, v in r["mean_s"].items())
                      + f"; whole unit {r['mean_submission_s']}")
    if a.json:
        return
    base = statistics.median(r["wall_s"] for r in results[(variants[0][0], variants[0][2])])
    print(f"\nmedian wall, and its ratio to {variants[0][0]} {variants[0][2]} (goals: ≥ 90 a minute quiet, ≥ 60 "
          "under load 3; dask within 1.2× of local)")
    cpu_base = statistics.median(r["cpu_s_per_submission"] for r in results[(variants[0][0], variants[0][2])])
    for label, _, ex in variants:
        wall = statistics.median(r["wall_s"] for r in results[(label, ex)])
        cpu = statistics.median(r["cpu_s_per_submission"] for r in results[(label, ex)])
        print(f"{label:7} {ex:5} {wall:7.2f} s  {60 * a.count / wall:6.1f} a minute  ({wall / base:.2f}x);  grader "
              f"CPU {cpu:.3f} s a submission ({cpu / cpu_base:.2f}x)")


if __name__ == "__main__":
    main()
