"""grade-batch's reading of a class (no GL): untrusted zips (zip-slip and drives refuse the zip, as too many
entries do; links, sizes and misplaced copies are the hook file's problems), Gradescope's export (rows keyed by
submission id, names only shown, collisions), names that are not UTF-8, symlinked submissions; the content
digest; the similarity signal. Every layout, by every way in: test_submission_layouts.py."""

from __future__ import annotations

import os
import stat
import zipfile
from pathlib import Path

import pytest

from autograder import submission
from autograder.batch import discover, similarity, store
from framework.hooks import ASSIGNMENTS, SOLUTIONS


def _zip(path: Path, entries: dict[str, bytes], link: str | None = None) -> Path:
    with zipfile.ZipFile(path, "w") as z:
        for name, data in entries.items():
            z.writestr(name, data)
        if link:
            info = zipfile.ZipInfo(link)
            info.external_attr = (stat.S_IFLNK | 0o777) << 16
            z.writestr(info, "/etc/passwd")
    return path


@pytest.mark.parametrize("entries, words", [
    ({"../mapping.glsl": b"x"}, "outside the archive"),
    ({"/abs/mapping.glsl": b"x"}, "outside the archive"),
    ({"C:/mapping.glsl": b"x"}, "outside the archive"),
    ({f"f{k}.txt": b"" for k in range(submission.MAX_ENTRIES + 1)}, "entries (at most"),
])
def test_hostile_zips_are_error_rows(tmp_path, entries, words):
    (tmp_path / "class").mkdir()
    _zip(tmp_path / "class" / "mallory.zip", entries)
    [entry] = discover.discover(tmp_path / "class", "01_mapping")
    assert entry.folder is None and words in entry.error and entry.error.startswith("mallory.zip")
    assert not (tmp_path / "mapping.glsl").exists() and not list(tmp_path.rglob("*.glsl"))  # nothing extracted


@pytest.mark.parametrize("entries, link, words", [
    ({}, "mapping.glsl", "mapping.glsl is a symbolic link: refused, not followed"),
    ({"mapping.glsl": b"x" * (2 << 20)}, None, "over the 1024 KiB limit"),
    ({"a/mapping.glsl": b"x", "b/mapping.glsl": b"y"}, None, "found a/mapping.glsl: move it to the top level"),
])
def test_a_zips_refused_entries_are_named_as_its_problems(tmp_path, entries, link, words):
    (tmp_path / "class").mkdir()
    _zip(tmp_path / "class" / "mallory.zip", entries, link)
    [entry] = discover.discover(tmp_path / "class", "01_mapping")
    assert entry.error == "" and entry.folder == tmp_path / "class" / "mallory.zip"
    sub = submission.read_submission(entry.folder, "01_mapping")
    assert not sub.files and words in sub.reason("mapping.glsl")


def test_zip_takes_only_hook_files_from_a_wrapping_folder(tmp_path):
    (tmp_path / "class").mkdir()
    text = (SOLUTIONS / "01_mapping" / "mapping.glsl").read_text()
    _zip(tmp_path / "class" / "ann.zip", {"01_mapping/mapping.glsl": text.encode(), "01_mapping/run.sh": b"rm -rf /",
                                           "__MACOSX/01_mapping/mapping.glsl": b"junk"})
    [entry] = discover.discover(tmp_path / "class", "01_mapping")
    sub = submission.read_submission(entry.folder, "01_mapping")
    assert entry.error == "" and sub.files == {"mapping.glsl": text} and not sub.problems


def test_folders_gradescope_names_and_symlinks(tmp_path):
    root = tmp_path / "export"
    (root / "submission_101" / "inner").mkdir(parents=True)
    (root / "submission_102").mkdir()
    (root / "elsewhere").symlink_to(SOLUTIONS / "01_mapping")
    (root / "submission_metadata.yml").write_text(
        "submission_101:\n  :submitters:\n  - :name: Ada Lovelace\n    :email: ada@example.org\n"
        "submission_102:\n  :submitters:\n  - :email: bob@example.org\n")
    entries = {e.name: e for e in discover.discover(root, "01_mapping")}
    assert sorted(entries) == ["elsewhere", "submission_101", "submission_102"]  # keyed by the export's ids
    assert [entries[k].display for k in sorted(entries)] == ["elsewhere", "Ada Lovelace", "bob@example.org"]
    assert entries["submission_101"].folder == root / "submission_101"  # read as `texgl grade` reads it
    assert entries["elsewhere"].folder is None and "symbolic link" in entries["elsewhere"].error


def test_a_name_that_collides_after_normalising_is_an_error_for_both_rows(tmp_path):
    root = tmp_path / "export"
    for k in (101, 102, 103):
        (root / f"submission_{k}").mkdir(parents=True)
    (root / "submission_metadata.yml").write_text(
        "submission_101:\n  :submitters:\n  - :name: Alice_Martin\n"
        "submission_102:\n  :submitters:\n  - :name: Alice  Martin\n"  # two spaces: the attacker
        "submission_103:\n  :submitters:\n  - :name: Bob Stone\n")
    (root / "carl").mkdir()  # a folder and a zip of one name: which is the submission?
    _zip(root / "carl.zip", {"mapping.glsl": b"x"})
    entries = {e.name: e for e in discover.discover(root, "01_mapping")}
    assert sorted(entries) == ["carl", "carl.zip", "submission_101", "submission_102", "submission_103"]
    for key in ("carl", "carl.zip", "submission_101", "submission_102"):
        e = entries[key]
        assert e.folder is None and e.status == "name collision" and "name collision" in e.error
    assert "'Alice_Martin' (submission_101)" in entries["submission_102"].error
    assert "'Alice  Martin' (submission_102)" in entries["submission_101"].error
    assert entries["submission_103"].folder == root / "submission_103" and entries["submission_103"].error == ""


def test_names_that_are_not_utf8_are_escaped_never_decoded_strictly(tmp_path):
    root = tmp_path / "class"
    odd = os.fsdecode(b"caf\xe9")  # Latin-1 "café": not UTF-8
    (root / odd).mkdir(parents=True)
    (root / odd / "mapping.glsl").write_text((SOLUTIONS / "01_mapping" / "mapping.glsl").read_text())
    (root / odd / os.fsdecode(b"notes\xff.glsl")).write_text("x")
    [entry] = discover.discover(root, "01_mapping")
    assert entry.name == "caf\\xe9" and entry.name.encode("utf-8")
    sub = submission.read_submission(entry.folder, "01_mapping")
    assert list(sub.files) == ["mapping.glsl"] and any("notes\\xff.glsl" in n for n in sub.notes)
    assert all(n.encode("utf-8") for n in sub.notes)


def test_digest_follows_the_hook_files_only(tmp_path):
    folder = tmp_path / "s"
    folder.mkdir()
    (folder / "mapping.glsl").write_text((SOLUTIONS / "01_mapping" / "mapping.glsl").read_text())
    entry = discover.Entry("s", folder, folder)
    first = store.digest(entry, "01_mapping", False)
    (folder / "notes.txt").write_text("not graded")
    assert store.digest(entry, "01_mapping", False) == first
    assert store.digest(entry, "01_mapping", True) != first
    (folder / "mapping.glsl").write_text((folder / "mapping.glsl").read_text() + "\n// changed\n")
    assert store.digest(entry, "01_mapping", False) != first


def test_similarity_sees_through_renames_and_comments_not_stubs(tmp_path):
    text = (SOLUTIONS / "01_mapping" / "mapping.glsl").read_text()
    renamed = "// my own work\n" + text.replace("uv", "coords").replace("    ", "\t")
    other = "\n".join(line for line in text.splitlines() if "return" not in line)[: len(text) // 3]
    stub = (ASSIGNMENTS / "01_mapping" / "mapping.glsl").read_text()
    for name, t in {"a": text, "b": renamed, "c": other, "d": stub, "e": stub}.items():
        (tmp_path / name).mkdir()
        (tmp_path / name / "mapping.glsl").write_text(t)
    signal = similarity.compare({n: tmp_path / n for n in "abcde"}, ["mapping.glsl"], {"mapping.glsl": {"stub": stub}})
    assert [(p.a, p.b) for p in signal.pairs] == [("a", "b")] and signal.pairs[0].similarity >= similarity.THRESHOLD
    assert signal.base_copies == {"mapping.glsl": {"stub": ["d", "e"]}}


@pytest.mark.parametrize("extra, where", [
    (["-j", "0"], "-j"), (["--timeout", "0"], "--timeout"), (["--scheduler", "tcp://x:1"], "--scheduler")])
def test_bad_options_are_one_message_and_exit_2(tmp_path, capsys, extra, where):
    from framework.cli import main

    (tmp_path / "class").mkdir()
    code = main(["grade-batch", str(tmp_path / "class"), "--assignment", "01_mapping", "--out", str(tmp_path / "o"),
                 *extra])
    err = capsys.readouterr().err
    assert code == 2 and where in err and "Traceback" not in err


def test_missing_folder_and_unknown_assignment_exit_2(tmp_path, capsys):
    from framework.cli import main

    assert main(["grade-batch", str(tmp_path / "none"), "--assignment", "01_mapping", "--out", str(tmp_path)]) == 2
    assert "SUBMISSIONS" in capsys.readouterr().err
    assert main(["grade-batch", str(tmp_path), "--assignment", "04_nope", "--out", str(tmp_path)]) == 2
    assert "no assignment" in capsys.readouterr().err


def test_csv_cells_cannot_become_formulas():
    from autograder.batch import report

    row = {"name": "@SUM(A1)", "tests": {}, "score": 0.0, "max_score": 0.0, "status": "grader error",
           "error": "=HYPERLINK(\"http://evil\")"}
    line = report.class_csv([row]).splitlines()[1]
    assert line.startswith("'@SUM(A1),'@SUM(A1),") and line.endswith(",grader error,,\"'=HYPERLINK(\"\"http://evil\"\")\"")


def test_similar_pairs_group_into_linked_students():
    P = similarity.Pair
    pairs = [P("m.glsl", "a", "b", 1.0), P("m.glsl", "b", "c", 0.85), P("m.glsl", "x", "y", 0.9),
             P("p.py", "a", "b", 0.95)]
    got = [(g.file, g.students, g.lowest) for g in similarity.groups(pairs)]
    assert got == [("m.glsl", ["a", "b", "c"], 0.85), ("m.glsl", ["x", "y"], 0.9), ("p.py", ["a", "b"], 0.95)]


def test_the_class_mistakes_are_the_judges_names_recorded_per_test(monkeypatch, tmp_path):
    """A record's mistakes are the hints the judge named for each failed test (Outcome.mistakes), never words
    found in a message: a neutral hint counts for nothing, even where it quotes a mistake."""
    from autograder.batch import run
    from autograder.grade import GradeResult
    from autograder.plugin import Outcome

    def outcome(name, status, message, mistakes):
        return Outcome(f"t.py::{name}", name, "01_mapping", 1.0, "visible", False, False, status, 0.0, message,
                       mistakes=mistakes)

    outcomes = [outcome("test_atan", "failed", "  likely mistake (9 of 9 wrong inputs match it): a half turn",
                        ["atan(x, y): GLSL's atan takes y first"]),
                outcome("test_planar", "failed", "  no known mistake explains them; likely mistake: quoted", []),
                outcome("test_tile", "passed", "", [])]
    monkeypatch.setattr("autograder.grade.grade", lambda *a, **k: GradeResult("01_mapping", "s", outcomes, 0.1))
    monkeypatch.setattr(run, "_sandbox", lambda: type("S", (), {"compile_s": 0.0, "run_timeout": 0})())
    job = run.Job(name="ann", folder=str(tmp_path), error="", digest="d", assignment="01_mapping", hidden=True,
                  out=str(tmp_path / "out"), timeout=10.0)
    assert run.grade_one(job)["mistakes"] == [["test_atan", "atan(x, y): GLSL's atan takes y first"]]
