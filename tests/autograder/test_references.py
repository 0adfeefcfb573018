"""The references' check: stale when a source changed (by digest), current when fresh renders and probe values
are within the stated tolerance of the recorded ones, whatever machine recorded them; and it catches a real
change: an edited source, a pixel or a probe value beyond the tolerance."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from autograder import references
from autograder.assignments import get
from autograder.references import TOLERANCE, Tolerance
from framework.hooks import ROOT

EPS = float(np.finfo(np.float32).eps)


# --- the tolerance (pure) ------------------------------------------------------------------------------------

def test_tolerance_accepts_a_few_ulps_relative_and_absolute():
    recorded = np.array([0.0, 1e-3, 0.5, 1.0, 1024.0, np.nan, np.inf, -np.inf], np.float32)
    fresh = recorded.astype(np.float64) + [4 * EPS, -4 * EPS, 4 * EPS, -4 * EPS, 4 * 1024 * EPS, 0, 0, 0]
    assert TOLERANCE.differences(recorded, fresh) is None


@pytest.mark.parametrize("index, value", [(0, 5 * EPS), (2, 0.5 + 6 * EPS), (4, 1000.0 + 0.1), (5, 0.0),
                                          (0, np.nan), (6, -np.inf), (6, 1e30)])
def test_tolerance_rejects_beyond_the_bound_nan_and_infinities(index, value):
    recorded = np.array([0.0, 1e-3, 0.5, 1.0, 1000.0, np.nan, np.inf], np.float32)
    fresh = recorded.astype(np.float64)
    fresh[index] = value
    assert TOLERANCE.differences(recorded, fresh).startswith("1 of 7 values differ by more than 4 float32 ulps")


def test_tolerance_names_a_shape_change_and_is_sized_by_ulps():
    assert TOLERANCE.differences(np.zeros((2, 2)), np.zeros((2, 3))) == "shape (2, 3), recorded (2, 2)"
    assert Tolerance(ulps=8).differences(np.ones(3), np.ones(3) + 6 * EPS) is None
    assert Tolerance(ulps=2).differences(np.ones(3), np.ones(3) + 3 * EPS) is not None


# --- stale: the sources ---------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def repo_copy(tmp_path_factory):
    """The part of the repository 01_mapping's references are made from, copied: to edit without harm."""
    root = tmp_path_factory.mktemp("repo")
    ignore = shutil.ignore_patterns("__pycache__")
    for rel in ("framework", "solutions/01_mapping", "autograder/assignments/mapping/scenes"):
        shutil.copytree(ROOT / rel, root / rel, ignore=ignore)
    shutil.copy(ROOT / "autograder/assignments/mapping/assignment.toml", root / "autograder/assignments/mapping")
    return root


def test_a_copy_of_the_sources_has_the_same_digests(repo_copy):
    assert references.sources("01_mapping", repo_copy) == references.sources("01_mapping")
    assert references.stale(references.sources("01_mapping"), references.sources("01_mapping", repo_copy)) == []


@pytest.mark.parametrize("rel", ["framework/shaders/glsl/lighting.glsl", "framework/renderer.py",
                                 "framework/geometry/primitives.py", "framework/textures/procedural.py",
                                 "solutions/01_mapping/mapping.glsl"])
def test_an_edited_source_is_stale(repo_copy, rel):
    assert references.stale(*_before_after(repo_copy, rel, lambda text: text + "\n")) == [f"{rel} changed"]


SPHERE = "autograder/assignments/mapping/scenes/sphere.toml"


@pytest.mark.parametrize("rel, edit, changed", [
    (SPHERE, lambda t: t.replace("fov = 38", "fov = 38.5"), [SPHERE]),
    (SPHERE, lambda t: t + "# a comment\n", []),
    ("framework/scene/load.py", lambda t: t + "# a reworded message\n", []),
])
def test_a_scene_is_stale_when_what_it_means_changes(repo_copy, rel, edit, changed):
    """Scenes are digested as read: a value counts, a comment or the loader's text does not (framework/scene/
    is not in RENDER_CODE)."""
    assert references.stale(*_before_after(repo_copy, rel, edit)) == [f"{c} changed" for c in changed]


def test_a_changed_schema_default_makes_every_scene_stale(repo_copy, monkeypatch):
    from framework.scene import schema

    before = references.sources("01_mapping", repo_copy)
    far = schema.Camera.__dataclass_fields__["far"]  # the loader fills in a missing key from its field's default
    assert far.default == 100.0
    monkeypatch.setattr(far, "default", 50.0)
    scenes = sorted(p.name for p in (repo_copy / "autograder" / "assignments" / "mapping" / "scenes").glob("*.toml"))
    assert len(scenes) >= 5 and references.stale(before, references.sources("01_mapping", repo_copy)) == [
        f"autograder/assignments/mapping/scenes/{n} changed" for n in scenes]


def _before_after(root, rel, edit):
    before = references.sources("01_mapping", root)
    path = root / rel
    text = path.read_text()
    assert edit(text) != text
    try:
        path.write_text(edit(text))
        return before, references.sources("01_mapping", root)
    finally:
        path.write_text(text)


def test_a_texture_file_a_scene_reads_is_a_source(repo_copy):
    scenes = repo_copy / "autograder" / "assignments" / "mapping" / "scenes"
    shutil.copy(ROOT / "scenes" / "textures" / "brick.png", scenes / "brick.png")
    text = (scenes / "planar.toml").read_text().replace('procedural = "uv_grid"\nparams = { size = 256, cells = 8 }',
                                                        'image = "brick.png"')
    (scenes / "with_image.toml").write_text(text)
    try:
        before = references.sources("01_mapping", repo_copy)
        assert {"autograder/assignments/mapping/scenes/with_image.toml", "autograder/assignments/mapping/scenes/brick.png"} <= set(before)
        (scenes / "brick.png").write_bytes((scenes / "brick.png").read_bytes() + b"\0")
        after = references.sources("01_mapping", repo_copy)
    finally:
        (scenes / "with_image.toml").unlink()
        (scenes / "brick.png").unlink()
    assert references.stale(before, after) == ["autograder/assignments/mapping/scenes/brick.png changed"]
    assert references.stale(after, references.sources("01_mapping", repo_copy)) == [
        "autograder/assignments/mapping/scenes/brick.png is gone", "autograder/assignments/mapping/scenes/with_image.toml is gone"]


# --- current: the recorded pixels and values ------------------------------------------------------------------

@pytest.fixture(scope="module", autouse=True)
def recorded_once():
    """The oracles' fresh recording, made once for this module's checks: `check` records the committed solution
    afresh and compares with the committed recordings, whatever folder it checks, so every check here makes the
    same one (a grading in a process of its own, the most of a check's time); the folders the tests vary are
    checked in full each time."""
    from functools import cache

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(references.recording, "check", cache(references.recording.check))
        yield


@pytest.fixture(scope="module")
def fresh_references(sandbox, tmp_path_factory):
    """01_mapping's references written on this machine, now: `check` expects no difference at all from them."""
    folder = tmp_path_factory.mktemp("references") / "01_mapping"
    written = references.write("01_mapping", sandbox, folder)
    scenes = {p.stem for p in get("01_mapping").scenes.glob("*.toml")}
    assert {p.name for p in written} == {f"{n}.exr" for n in scenes} | {
        "probes.npz", references.recording.NPZ, references.recording.INDEX}
    return folder


@pytest.fixture
def copy_of(fresh_references, tmp_path):
    folder = tmp_path / "01_mapping"
    shutil.copytree(fresh_references, folder)
    return folder


def test_written_references_check_clean(sandbox, fresh_references):
    manifest = json.loads((fresh_references / "manifest.json").read_text())
    assert manifest["format"] == references.FORMAT and manifest["sources"] == references.sources("01_mapping")
    assert references.check("01_mapping", sandbox, fresh_references) == []


def test_an_ulp_off_passes_and_beyond_the_tolerance_differs(sandbox, copy_of):
    from framework.textures.image_file import read_image, write_image

    pixels = read_image(copy_of / "sphere.exr")
    write_image(copy_of / "sphere.exr", np.nextafter(pixels, np.float32(2)))  # another machine: one ulp up
    assert references.check("01_mapping", sandbox, copy_of) == []
    pixels[64, 64, 1] += 1e-5
    write_image(copy_of / "sphere.exr", pixels)
    assert references.check("01_mapping", sandbox, copy_of) == [
        f"{copy_of / 'sphere.exr'}: differs from a fresh render: 1 of 65536 values differ by more than 4 float32 "
        "ulps (max 1e-05)"]


def test_a_changed_probe_value_or_input_differs(sandbox, copy_of):
    with np.load(copy_of / "probes.npz") as npz:
        probes = {k: npz[k] for k in npz.files}
    values, inputs = probes["sphere_uv.values"].copy(), probes["planar_uv.arg0"].copy()
    probes["sphere_uv.values"][3, 0] += 1e-4
    probes["planar_uv.arg0"][5, 1] += 1e-3
    np.savez_compressed(copy_of / "probes.npz", **probes)
    problems = references.check("01_mapping", sandbox, copy_of)
    path = copy_of / "probes.npz"
    assert problems[0] == (f"{path}: sphere_uv.values, the solution's, differ from the recorded ones: 1 of "
                           f"{values.size} values differ by more than 4 float32 ulps (max 0.0001)")
    assert problems[1].startswith(f"{path}: planar_uv.arg0, the recorded input, is not what the assignment's grids.py builds now: 1 of "
                                  f"{inputs.size} values")
    assert problems[2].startswith(f"{path}: planar_uv.values, the solution's, differ from the recorded ones")
    assert len(problems) == 3


def test_a_changed_source_digest_or_an_old_manifest_is_reported(sandbox, copy_of):
    manifest = json.loads((copy_of / "manifest.json").read_text())
    manifest["sources"]["framework/shaders/glsl/lighting.glsl"] = "0" * 32
    (copy_of / "manifest.json").write_text(json.dumps(manifest))
    assert references.check("01_mapping", sandbox, copy_of) == [
        f"{copy_of}: stale, made before framework/shaders/glsl/lighting.glsl changed: run `texgl references "
        "01_mapping`"]
    (copy_of / "manifest.json").write_text(json.dumps({**manifest, "format": 1}))
    [problem] = references.check("01_mapping", sandbox, copy_of)
    assert "written by another version of `texgl references` (format 1, this one reads 2)" in problem


def test_a_missing_image_is_reported(sandbox, copy_of):
    (copy_of / "tiling.exr").unlink()
    assert references.check("01_mapping", sandbox, copy_of) == [
        f"{copy_of / 'tiling.exr'}: missing: run `texgl references 01_mapping`"]
