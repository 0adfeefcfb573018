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

    python benchmarks/bench_batch.py [--count 60] [--jobs 2] [--assignment 01_mapping] [--json]
"""

from __future__ import annotations

import argparse
import json
import os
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

from framework.hooks import ASSIGNMENTS, SOLUTIONS  # noqa: E402
from tests.autograder.test_autograder_mutants import FILE, MUTANTS  # noqa: E402

PARTS = ("start", "worker_context", "compile", "probe", "render", "compare", "report")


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


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--count", type=int, default=60)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--assignment", default="01_mapping", choices=sorted(FILE))
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        classroom, out = Path(tmp) / "class", Path(tmp) / "out"
        classroom.mkdir()
        made = make_class(classroom, a.assignment, a.count)
        load_before = os.getloadavg()
        t = time.perf_counter()
        subprocess.run([sys.executable, "-m", "framework.cli", "grade-batch", str(classroom), "--assignment",
                        a.assignment, "--out", str(out), "-j", str(a.jobs)], check=True, cwd=ROOT,
                       env={**os.environ, "PYTHONPATH": str(ROOT)}, stdout=subprocess.DEVNULL)
        wall = time.perf_counter() - t
        records = [json.loads(p.read_text()) for p in (out / "students").glob("*/record.json")]
    graded = [r for r in records if r["status"] == "graded"]
    result = {
        "assignment": a.assignment, "submissions": len(records), "kinds": made, "jobs": a.jobs,
        "error_rows": len(records) - len(graded), "wall_s": round(wall, 2),
        "per_minute": round(60 * len(records) / wall, 1),
        "peak_mb": {"batch_worker": round(max(r["batch_worker_mb"] for r in records), 1),
                    "gl_worker": round(max(r["timings"].get("gl_worker_mb", 0) for r in graded), 1),
                    "py_worker": round(max(r["timings"].get("py_worker_mb", 0) for r in graded), 1)},
        "mean_s": {p: round(statistics.fmean(r["timings"].get(p, 0.0) for r in graded), 4) for p in PARTS},
        "mean_submission_s": round(statistics.fmean(r["seconds"] for r in records), 4),
        "load_average": {"before": [round(v, 2) for v in load_before], "after": [round(v, 2) for v in os.getloadavg()],
                         "cores": os.cpu_count()},
    }
    if a.json:
        print(json.dumps(result, indent=1))
        return
    print(f"{result['submissions']} submissions ({result['error_rows']} error rows) of {a.assignment}, -j {a.jobs}: "
          f"{result['wall_s']} s, {result['per_minute']} per minute (goal ≥ 90 quiet, ≥ 60 under load 3); load "
          f"average {' '.join(map(str, result['load_average']['before']))} before, "
          f"{' '.join(map(str, result['load_average']['after']))} after, {result['load_average']['cores']} cores")
    print(f"peak MB: {result['peak_mb']} (goal: each worker < 500)")
    print("mean per graded submission (s): " + ", ".join(f"{k} {v}" for k, v in result["mean_s"].items())
          + f"; whole unit {result['mean_submission_s']}")


if __name__ == "__main__":
    main()
