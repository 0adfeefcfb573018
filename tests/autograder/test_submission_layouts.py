"""One reader for a submission (autograder.submission.read_submission), by every way in: each layout a student
uploads (flat, wrapped in its folder, zipped either way, a zip inside the upload folder, the student repository,
near misses) read by the reader itself, by grade-batch's discover, digest and similarity, by `texgl render
--hooks` and `view --hooks`, and graded once by `texgl grade --submission` (a zip of the wrapping folder).
Gradescope's run_autograder is graded on an upload wrapped in its folder in test_gradescope_zip.py."""

from __future__ import annotations

import json
import zipfile
from pathlib import Path

import pytest

from autograder.batch import discover, similarity, store
from autograder.submission import SubmissionError, read_submission
from framework.hooks import ASSIGNMENTS, ROOT, SOLUTIONS

MAPPING = (SOLUTIONS / "01_mapping" / "mapping.glsl").read_text()
SCENE = ROOT / "scenes" / "01_mapping" / "sphere.toml"


def _zip(path: Path, entries: dict[str, str]) -> Path:
    with zipfile.ZipFile(path, "w") as z:
        for name, text in entries.items():
            z.writestr(name, text)
    return path


def _tree(root: Path, entries: dict[str, str]) -> Path:
    root.mkdir(parents=True)
    for name, text in entries.items():
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(text)
    return root


# layout → (entries, zipped, where the hook file is read from, the near miss said when it is not)
GOOD = {
    "flat": ({"mapping.glsl": MAPPING, "README.md": "notes"}, False, ""),
    "wrapped": ({"01_mapping/mapping.glsl": MAPPING, ".DS_Store": "", "__MACOSX/x": ""}, False, "01_mapping/"),
    "zip": ({"mapping.glsl": MAPPING}, True, ""),
    "zip_wrapped": ({"my work/mapping.glsl": MAPPING, "__MACOSX/my work/mapping.glsl": "junk"}, True, "my work/"),
    "repository": ({"README.md": "", "Makefile": "", "assignments/01_mapping/mapping.glsl": MAPPING,
                    "assignments/02_reconstruction/reconstruction.glsl": "x"}, False, "assignments/01_mapping/"),
    "named_folder": ({"notes.txt": "", "01_mapping/mapping.glsl": MAPPING}, False, "01_mapping/"),
}
NEAR = {
    "too_deep": ({"README.md": "", "work/old/mapping.glsl": MAPPING}, False,
                 "found work/old/mapping.glsl: move it to the top level"),
    "case": ({"Mapping.GLSL": MAPPING}, False, "Mapping.GLSL: the file must be named mapping.glsl"),
    "extension": ({"mapping.glsl.txt": MAPPING}, True, "mapping.glsl.txt: the file must be named mapping.glsl"),
    "deep_and_case": ({"a/b/MAPPING.glsl": MAPPING, "c.txt": ""}, True,
                      "found a/b/MAPPING.glsl: move it to the top level and name it mapping.glsl"),
    "empty": ({}, False, None),
}


@pytest.fixture(scope="module")
def uploads(tmp_path_factory) -> dict[str, Path]:
    """Every layout, as a folder or zip of its own, side by side as a class of submissions."""
    root = tmp_path_factory.mktemp("uploads") / "class"
    root.mkdir()
    out = {}
    for name, (entries, zipped, _) in {**GOOD, **NEAR}.items():
        out[name] = _zip(root / f"{name}.zip", entries) if zipped else _tree(root / name, entries)
    (root / "zip_in_folder").mkdir()
    _zip(root / "zip_in_folder" / "submission.zip", {"01_mapping/mapping.glsl": MAPPING})
    out["zip_in_folder"] = root / "zip_in_folder"
    return out


@pytest.mark.parametrize("layout", [*GOOD, "zip_in_folder"])
def test_the_reader_takes_the_hook_file_of_each_layout(uploads, layout):
    sub = read_submission(uploads[layout], "01_mapping")
    assert sub.files == {"mapping.glsl": MAPPING} and not sub.problems and sub.reason("mapping.glsl") is None
    where = GOOD.get(layout, (None, None, "01_mapping/"))[2]
    assert (f"the hook files are taken from {where}" in "\n".join(sub.notes)) == bool(where)
    if uploads[layout].is_dir() and layout != "zip_in_folder":  # render --hooks reads the files where they are
        assert sub.folder == uploads[layout] / where


@pytest.mark.parametrize("layout", NEAR)
def test_a_misplaced_or_misnamed_hook_file_is_said_and_not_used(uploads, layout):
    sub = read_submission(uploads[layout], "01_mapping")
    reason = sub.reason("mapping.glsl")
    assert not sub.files and reason.startswith("mapping.glsl is missing from the submission (expected for "
                                               "01_mapping: mapping.glsl)")
    said = NEAR[layout][2]
    assert reason.endswith(f"; {said}") if said else ";" not in reason


def test_what_is_no_submission_at_all_is_one_error(tmp_path):
    (tmp_path / "mapping.glsl").write_text(MAPPING)
    (tmp_path / "notes.txt").write_text("x")
    (tmp_path / "bad.zip").write_bytes(b"PK\x03\x04 not really")
    for path, words in ((tmp_path / "none", "not found"), (tmp_path / "notes.txt", "neither a folder nor a zip"),
                        (tmp_path / "mapping.glsl", "a hook file; a submission is the folder that holds it"),
                        (tmp_path / "bad.zip", "not a readable zip")):
        with pytest.raises(SubmissionError, match=words):
            read_submission(path, "01_mapping")


def test_grade_batch_reads_each_layout_as_grade_does(uploads):
    root = uploads["flat"].parent
    entries = {e.name: e for e in discover.discover(root, "01_mapping")}
    assert sorted(entries) == sorted(uploads) and all(e.error == "" for e in entries.values())
    for name, entry in entries.items():  # the digest follows the files as read, whatever the layout
        assert entry.folder == uploads[name]
        graded = read_submission(entry.folder, "01_mapping").files
        assert (store.digest(entry, "01_mapping", False) == store.digest(entries["flat"], "01_mapping", False)) \
            == (graded == {"mapping.glsl": MAPPING})
    good = {n: entries[n].folder for n in (*GOOD, "zip_in_folder")}
    signal = similarity.compare(good, ["mapping.glsl"], {"mapping.glsl": {"solution": MAPPING}})
    assert signal.base_copies == {"mapping.glsl": {"solution": sorted(good)}}  # the same file, found in every layout


@pytest.mark.parametrize("layout", ["wrapped", "zip_wrapped", "repository", "zip_in_folder"])
def test_render_hooks_renders_each_layout(uploads, layout, cli_in_process, tmp_path, capsys):
    out = tmp_path / "x.png"
    code = cli_in_process(["render", str(SCENE), "--hooks", str(uploads[layout]), "--size", "8x8", "-o", str(out)])
    assert code == 0 and out.is_file(), capsys.readouterr().err
    assert "note: the hook files are taken from" in capsys.readouterr().err


@pytest.mark.parametrize("command", ["render", "view"])
@pytest.mark.parametrize("layout", NEAR)
def test_render_and_view_hooks_name_the_missing_file_exit_2(uploads, layout, command, cli_in_process, tmp_path,
                                                            capsys):
    extra = ["--size", "8x8", "-o", str(tmp_path / "x.png")] if command == "render" else ["--frames", "1"]
    code = cli_in_process([command, str(SCENE), "--hooks", str(uploads[layout]), *extra])
    err = capsys.readouterr().err
    assert code == 2 and len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert "the scene needs 01_mapping/mapping.glsl, and mapping.glsl is missing" in err
    assert (NEAR[layout][2] or "(expected for 01_mapping: mapping.glsl)") in err
    assert not (tmp_path / "x.png").exists()


def test_render_hooks_takes_another_assignments_files_from_assignments_and_says_so(tmp_path, cli_in_process,
                                                                                   capsys):
    """03's seam scene needs 01's mapping.glsl too: a folder of 03's files takes it from assignments/, said."""
    hooks = _tree(tmp_path / "mine", {n: (ASSIGNMENTS / "03_prefiltering" / n).read_text()
                                      for n in ("prefilter.glsl", "prefilter.py")})
    scene = ROOT / "scenes" / "03_prefiltering" / "seam.toml"
    code = cli_in_process(["render", str(scene), "--hooks", str(hooks), "--size", "8x8", "-o", str(tmp_path / "x.png")])
    err = capsys.readouterr().err
    assert code == 0 and f"01_mapping/mapping.glsl is taken from assignments/ ({hooks} has no file of 01_mapping)" in err
    (hooks / "prefilter.py").unlink()  # but a file of an assignment the folder has files of must be there
    code = cli_in_process(["render", str(scene), "--hooks", str(hooks), "--size", "8x8", "-o", str(tmp_path / "x.png")])
    assert code == 2 and "needs 03_prefiltering/prefilter.py, and prefilter.py is missing" in capsys.readouterr().err


@pytest.mark.gl
def test_grade_submission_grades_a_zip_of_the_wrapping_folder(uploads, tmp_path, capsys):
    from framework.cli import main

    results = tmp_path / "results.json"
    code = main(["grade", "01_mapping", "--submission", str(uploads["zip_wrapped"]), "--results", str(results),
                 "--artifacts", str(tmp_path / "images")])
    out = capsys.readouterr().out
    graded = json.loads(results.read_text())
    assert code == 0 and graded["score"] == sum(t["max_score"] for t in graded["tests"]) > 0, out
    assert "warning: submission: the hook files are taken from my work/" in out


def test_render_hooks_with_no_hook_file_at_all_is_refused_whatever_the_scene(uploads, cli_in_process, tmp_path,
                                                                             capsys):
    """06's scenes name no hook file in their plan (their units call patterns.py at render time): a --hooks
    folder without any hook file is still no hook folder."""
    scene = ROOT / "scenes" / "06_antialiasing" / "star.toml"
    assert cli_in_process(["render", str(scene), "--hooks", str(uploads["empty"]), "-o", str(tmp_path / "x.png")]) == 2
    assert "--hooks: holds no hook file (expected one of: antialiasing.glsl" in capsys.readouterr().err
