"""`texgl grade-batch` end to end, as an instructor runs it (a subprocess): a small class of folders and zips
(a solution, the stub, a hook that does not compile, a zipped solution, a zip-slip zip) graded with -j 2;
per-student files, class CSV/JSON/HTML; a rerun grades nothing, a changed submission only, --force all; a batch
SIGKILLed midway and rerun regrades nothing done and ends with the CSV of an uninterrupted run."""

from __future__ import annotations

import csv
import os
import shutil
import signal
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import pytest

from framework import strict_json
from framework.hooks import ASSIGNMENTS, ROOT, SOLUTIONS

pytestmark = pytest.mark.gl
ASSIGNMENT = "01_mapping"
EXTRA = 6  # copies of the solution beyond the six students: enough to kill a batch midway
NAMES = ["alice", "bob", "carol", "dave", "eve", "gina", *(f"s{k:02d}" for k in range(EXTRA))]
TEXGL = [sys.executable, "-m", "framework.cli"]


def _class(root: Path, extra_solutions: int = 0) -> Path:
    root.mkdir()
    shutil.copytree(SOLUTIONS / ASSIGNMENT, root / "alice")
    shutil.copytree(ASSIGNMENTS / ASSIGNMENT, root / "bob")
    (root / "carol").mkdir()
    (root / "carol" / "mapping.glsl").write_text("vec2 sphere_uv(vec3 p) { return p.xy }\n")
    with zipfile.ZipFile(root / "dave.zip", "w") as z:
        z.write(SOLUTIONS / ASSIGNMENT / "mapping.glsl", "dave/mapping.glsl")
    with zipfile.ZipFile(root / "eve.zip", "w") as z:
        z.writestr("../../mapping.glsl", "void main() {}")
    (root / "gina").mkdir()  # a mutant of test_autograder_mutants: "y<0 branch ignored"
    solution = (SOLUTIONS / ASSIGNMENT / "mapping.glsl").read_text()
    assert "p.y >= 0.0 ? a : 1.0 - a" in solution
    (root / "gina" / "mapping.glsl").write_text(solution.replace("p.y >= 0.0 ? a : 1.0 - a", "a"))
    for k in range(extra_solutions):
        shutil.copytree(SOLUTIONS / ASSIGNMENT, root / f"s{k:02d}")
    return root


def _batch(classroom: Path, out: Path, *extra: str, **popen) -> subprocess.CompletedProcess | subprocess.Popen:
    args = [*TEXGL, "grade-batch", str(classroom), "--assignment", ASSIGNMENT, "--out", str(out), "-j", "2", *extra]
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    if popen:
        return subprocess.Popen(args, env=env, cwd=ROOT, **popen)
    return subprocess.run(args, env=env, cwd=ROOT, capture_output=True, text=True, timeout=240)


def _stamps(out: Path) -> dict[str, int]:
    return {p.parent.name: p.stat().st_mtime_ns for p in (out / "students").glob("*/record.json")}


@pytest.fixture(scope="module")
def batch(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("batch")
    classroom, out = _class(tmp / "class", extra_solutions=EXTRA), tmp / "out"
    done = _batch(classroom, out)
    assert done.returncode == 0, done.stdout + done.stderr
    return classroom, out, done


def _rows(out: Path) -> dict[str, dict]:
    with open(out / "class.csv", newline="") as f:
        return {r["student"]: r for r in csv.DictReader(f)}


def test_class_rows_scores_and_error_rows(batch):
    _, out, done = batch
    rows = _rows(out)
    assert sorted(rows) == NAMES
    assert rows["alice"]["total"] == rows["alice"]["max"] == rows["dave"]["total"] and float(rows["alice"]["max"]) > 0
    assert float(rows["bob"]["total"]) == 0 and float(rows["carol"]["total"]) == 0
    assert rows["carol"]["status"] == "graded" and rows["eve"]["status"] == "error"
    assert "outside the archive" in rows["eve"]["error"]
    assert not (out.parent / "mapping.glsl").exists() and not (out / "mapping.glsl").exists()
    assert 0 < float(rows["gina"]["total"]) < float(rows["gina"]["max"])
    assert "12 to grade" in done.stdout and "12/12 [" in done.stderr  # tqdm's bar (count, elapsed, rate)


def test_per_student_files_and_class_report(batch):
    _, out, _ = batch
    for name in ("alice", "bob", "carol", "dave"):
        results = strict_json.loads((out / "students" / name / "results.json").read_text())
        assert results["tests"] and (out / "students" / name / "report.html").is_file()
    assert any((out / "students" / "bob" / "images").rglob("*.png")), "the diff images"
    summary = strict_json.loads((out / "class.json").read_text())["summary"]
    assert summary["students"] == 12 and summary["errors"] == 1 and sum(summary["histogram"]) == 12
    assert summary["pass_rate_per_hook"]["planar_uv"] == pytest.approx(9 / 11)  # all graded but bob and carol
    assert [n for m, n in summary["mistakes"] if "the y < 0 branch is missing" in m] == [1]  # gina's, diagnosed
    assert [g["students"] for g in summary["similar_groups"]] == [["alice", "dave", "gina", *NAMES[6:]]]
    page = (out / "class.html").read_text()
    for name in ("alice", "bob", "carol", "dave"):
        assert f"href='students/{name}/report.html'" in page
    assert "<script" not in page and "http" not in page.replace("http-equiv", "")  # self-contained


def test_rerun_grades_only_what_changed_and_force_regrades_all(batch, tmp_path):
    classroom, out, _ = batch
    work = tmp_path / "out"
    shutil.copytree(out, work)
    before = _stamps(work)
    again = _batch(classroom, work)
    assert again.returncode == 0 and "12 already graded, 0 to grade" in again.stdout
    assert _stamps(work) == before
    moved = tmp_path / "class"  # four of the class, to keep --force cheap
    for name in ("alice", "bob", "carol", "eve.zip"):
        (shutil.copytree if (classroom / name).is_dir() else shutil.copy)(classroom / name, moved / name)
    (moved / "bob" / "mapping.glsl").write_text((SOLUTIONS / ASSIGNMENT / "mapping.glsl").read_text())
    (moved / "alice" / "notes.txt").write_text("not a hook file: no regrade")
    changed = _batch(moved, work)
    after = _stamps(work)
    assert "3 already graded, 1 to grade" in changed.stdout
    assert sorted(n for n in before if after[n] != before[n]) == ["bob"]
    assert _rows(work)["bob"]["total"] == _rows(work)["alice"]["total"]
    forced = _batch(moved, work, "--force")
    assert "0 already graded, 4 to grade" in forced.stdout
    assert sorted(n for n in after if _stamps(work)[n] != after[n]) == ["alice", "bob", "carol", "eve"]
    assert sorted(_rows(work)) == ["alice", "bob", "carol", "eve"]


def test_sigkill_midway_then_rerun_loses_and_repeats_nothing(batch, tmp_path):
    classroom, whole, _ = batch
    out = tmp_path / "killed"
    proc = _batch(classroom, out, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.monotonic() + 120
    while len(_stamps(out) if (out / "students").is_dir() else {}) < 3 and proc.poll() is None:
        assert time.monotonic() < deadline, "the batch graded nothing in 120 s"
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)  # the batch and its workers at once, as a reboot would
    proc.wait()
    done_before = _stamps(out)
    assert 3 <= len(done_before) < len(NAMES), "killed midway"
    rerun = _batch(classroom, out)
    assert rerun.returncode == 0, rerun.stderr
    assert f"{len(done_before)} already graded, {len(NAMES) - len(done_before)} to grade" in rerun.stdout
    after = _stamps(out)
    assert {n: after[n] for n in done_before} == done_before and sorted(after) == NAMES
    assert not list((out / "students").glob(".tmp.*"))
    assert (out / "class.csv").read_text() == (whole / "class.csv").read_text()


def test_dask_local_cluster_gives_the_csv_of_the_local_pool(batch, tmp_path):
    pytest.importorskip("dask.distributed", reason="the dask extra is not installed (pip install -e '.[dask]')")
    classroom, out, _ = batch
    done = _batch(classroom, tmp_path / "dask", "--executor", "dask")
    assert done.returncode == 0, done.stdout + done.stderr
    assert "(dask)" in done.stdout
    assert (tmp_path / "dask" / "class.csv").read_text() == (out / "class.csv").read_text()
