"""`texgl grade-batch` end to end, as an instructor runs it (a subprocess): a small class of folders and zips
(a solution, the stub, a hook that does not compile, a zipped solution, a zip-slip zip, an empty folder, a
folder without hook files) graded with -j 2; each one's status; per-student files, class CSV/JSON/HTML; a
rerun grades nothing, a changed submission only, --force all; a batch stopped by SIGINT to its process group,
by SIGTERM to it alone and by a double Ctrl-C, and rerun, regrades nothing done and ends with the CSV of an
uninterrupted run."""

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
EXTRA = 4  # copies of the solution beyond the eight students: enough to kill a batch midway
NAMES = ["alice", "bob", "carol", "dave", "eve", "fay", "gina", "hal", *(f"s{k:02d}" for k in range(EXTRA))]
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
    (root / "fay").mkdir()  # empty
    (root / "hal").mkdir()  # not a submission: no hook file
    (root / "hal" / "report.pdf").write_bytes(b"%PDF-1.4")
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
    statuses = {n: r["status"] for n, r in rows.items()}
    assert statuses == {**{n: "graded" for n in NAMES}, "carol": "does not compile", "eve": "not a submission",
                        "fay": "empty", "hal": "not a submission"}
    assert "outside the archive" in rows["eve"]["error"] and "mapping.glsl does not compile" in rows["carol"]["error"]
    assert "none of the expected files (mapping.glsl)" in rows["hal"]["error"] and rows["alice"]["error"] == ""
    assert rows["alice"]["failing"] == "" and "test_planar_uv" in rows["bob"]["failing"].split()
    assert rows["gina"]["failing"] and "test_planar_uv" not in rows["gina"]["failing"].split()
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
    assert summary["students"] == 12 and summary["errors"] == 4 and sum(summary["histogram"]) == 12
    assert summary["statuses"] == {"does not compile": 1, "empty": 1, "graded": 8, "not a submission": 2}
    assert summary["pass_rate_per_hook"]["planar_uv"] == pytest.approx(7 / 8)  # the graded ones but bob
    assert [n for m, n in summary["mistakes"] if "the y < 0 branch is missing" in m] == [1]  # gina's, diagnosed
    # the solution's copies (a zip's too) are no pair: code that matches the solution is left out
    assert summary["similar_groups"] == [] and summary["base_copies"] == {
        "mapping.glsl": {"solution": ["alice", "dave", *NAMES[8:]], "stub": ["bob"]}}
    page = (out / "class.html").read_text()
    for name in ("alice", "bob", "carol", "dave"):
        assert f"href='students/{name}/report.html'" in page
    assert "<script src" not in page and "http" not in page.replace("http-equiv", "")  # self-contained
    assert "Graded by 2 worker(s) (local)" in page and "does not compile" in page
    student = strict_json.loads((out / "students" / "carol" / "results.json").read_text())
    assert student["extra_data"]["status"] == "does not compile" and "status: does not compile" in student["output"]
    assert "Status: <b>empty</b>" in (out / "students" / "fay" / "report.html").read_text()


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


def _wait_for(out: Path, records: int, proc: subprocess.Popen) -> None:
    deadline = time.monotonic() + 120
    while len(_stamps(out) if (out / "students").is_dir() else {}) < records and proc.poll() is None:
        assert time.monotonic() < deadline, f"the batch graded fewer than {records} in 120 s"
        time.sleep(0.05)


def _group_gone(pgid: int) -> bool:
    deadline = time.monotonic() + 10
    while str(pgid) in subprocess.run(["ps", "-eo", "pgid="], capture_output=True, text=True).stdout.split():
        if time.monotonic() > deadline:
            return False
        time.sleep(0.1)
    return True


def _stop(classroom: Path, out: Path, after: int, sig: int, group: bool,
          twice: bool = False) -> tuple[int, str, dict[str, int]]:
    """Start a batch, send `sig` once `after` students are done (to its process group or to it alone; `twice`:
    again at once, as an impatient Ctrl-C)."""
    proc = _batch(classroom, out, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    _wait_for(out, after, proc)
    for _ in range(1 + twice):
        (os.killpg if group else os.kill)(proc.pid, sig)
        time.sleep(0.05)
    _, err = proc.communicate(timeout=30)
    assert _group_gone(proc.pid), "the workers (in the batch's process group) were left running"
    return proc.returncode, err, _stamps(out)


STOPPED = ["alice", "bob", "carol", "dave", "fay", "gina", "s00", "s01"]  # eight of the class: cheaper, same kinds


def test_stopped_batches_resume_to_the_csv_of_an_uninterrupted_one(batch, tmp_path):
    """Ctrl-C at the terminal (SIGINT to the group: the batch and its workers) at about a third, then SIGTERM
    to the main process alone (a cancelled CI job, Slurm's limit), then Ctrl-C twice (the second exits at once,
    its workers killed as by a reboot): each leaves only finished records, and the rerun grades the rest and
    ends with the CSV of an uninterrupted run."""
    whole_class, whole, _ = batch
    classroom = tmp_path / "class"
    for name in STOPPED:
        source = whole_class / name if (whole_class / name).is_dir() else whole_class / f"{name}.zip"
        (shutil.copytree if source.is_dir() else shutil.copy)(source, classroom / source.name)
    out = tmp_path / "stopped"
    code, err, first = _stop(classroom, out, 3, signal.SIGINT, group=True)
    assert code == 130 and "stopped by SIGINT" in err and 3 <= len(first) < len(STOPPED), err
    assert sorted(_rows(out)) == sorted(first), "the class files hold the finished records"
    code, err, second = _stop(classroom, out, len(first) + 2, signal.SIGTERM, group=False)
    assert code == 143 and "stopped by SIGTERM" in err and len(second) < len(STOPPED), err
    code, err, third = _stop(classroom, out, len(second) + 1, signal.SIGINT, group=True, twice=True)
    assert code == 130 and "stopped by" not in err and len(third) < len(STOPPED), err  # at once: workers killed
    for before, after in ((first, second), (second, third)):
        assert {n: after[n] for n in before} == before, "a finished record is never graded again"
    rerun = _batch(classroom, out)
    assert rerun.returncode == 0, rerun.stderr
    assert f"{len(third)} already graded, {len(STOPPED) - len(third)} to grade" in rerun.stdout
    assert not list((out / "students").glob(".tmp.*"))
    header, *lines = (whole / "class.csv").read_text().splitlines(keepends=True)
    assert (out / "class.csv").read_text() == header + "".join(l for l in lines if l.split(",")[0] in STOPPED)


def test_dask_local_cluster_gives_the_csv_of_the_local_pool(batch, tmp_path):
    pytest.importorskip("dask.distributed", reason="the dask extra is not installed (pip install -e '.[dask]')")
    classroom, out, _ = batch
    done = _batch(classroom, tmp_path / "dask", "--executor", "dask")
    assert done.returncode == 0, done.stdout + done.stderr
    assert "with 2 worker(s) (dask)" in done.stdout  # the cluster's own count
    assert "Graded by 2 worker(s) (dask)" in (tmp_path / "dask" / "class.html").read_text()
    assert (tmp_path / "dask" / "class.csv").read_text() == (out / "class.csv").read_text()
