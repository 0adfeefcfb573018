"""autograder/recording.py and codec.py: what an oracle returns survives the round trip, arguments are matched within a few
ulps (not bit for bit), and a call the recordings cannot answer or that breaks the oracles' contract says so."""

from __future__ import annotations

import numpy as np
import pytest

from autograder import recording
from autograder.codec import ARG_ULPS, decode, encode, mismatch
from autograder.recording import Recorder, Recordings, ReplayError
from framework import strict_json
from framework.oracles.expect import Expectation


def _round_trip(obj):
    arrays: dict[str, np.ndarray] = {}
    tree = encode(obj, arrays)
    return decode(tree, arrays.__getitem__)


def test_results_survive_the_round_trip():
    n = 40
    exp = Expectation(value=np.linspace(0, 1, 2 * n).reshape(n, 2), low=np.zeros((n, 2)), high=np.ones((n, 2)),
                      period=(1.0, None, np.full(n, 0.5)), free=np.eye(n, 2, dtype=bool),
                      bounds=(np.zeros((n, 2)), np.full((n, 2), 3.0)))
    result = {"exp": exp, "levels": [np.ones((2, 2, 4), np.float32), np.zeros((1, 1, 4), np.float32)],
              "rip": [[np.arange(6.0)], []], "pair": (np.int64(3), np.float32(0.25)), "hint": "the y < 0 branch",
              "none": None, "nan": float("nan"), "flag": True, "small": np.array([np.inf, -0.0, np.nan])}
    back = _round_trip(result)
    assert isinstance(back["exp"], Expectation) and back["exp"].period[1] is None
    assert mismatch(result, back) is None  # every array, number and string as it was
    assert np.signbit(back["small"][1]) and back["pair"][0].dtype == np.int64 and back["pair"][1].dtype == np.float32
    assert type(back["rip"]) is list and type(back["pair"]) is tuple


def test_unrecordable_results_are_refused_by_name():
    from framework.errors import TexglError

    with pytest.raises(TexglError, match="set cannot be recorded"):
        encode({1, 2}, {})
    with pytest.raises(TexglError, match="Python objects"):
        encode(np.array(["a", None], dtype=object), {})


def test_arguments_match_within_a_few_ulps_not_bit_for_bit():
    """A grid one or two ulps away (another CPU's np.sin) replays; one further away does not, and the message
    says where."""
    rng = np.random.default_rng(1)
    grid = rng.normal(size=(200, 3)) * 10.0 ** rng.integers(-30, 30, (200, 3))
    near = np.nextafter(np.nextafter(grid, np.inf), np.inf)  # two ulps up, everywhere
    assert mismatch(grid, near) is None
    assert mismatch(grid.astype(np.float32), np.nextafter(grid.astype(np.float32), np.float32(np.inf))) is None
    far = grid.copy()
    far[7, 2] *= 1 + 4 * ARG_ULPS * np.finfo(np.float64).eps
    assert "[7, 2]" in mismatch(grid, far)
    assert mismatch(np.array([1.0, np.nan, np.inf]), np.array([1.0, np.nan, np.inf])) is None
    assert mismatch(np.array([1.0, np.nan]), np.array([1.0, 0.0])) is not None
    assert mismatch(np.arange(4), np.arange(4) + [0, 0, 1, 0]) is not None  # integers exactly
    assert mismatch((grid, "repeat"), (grid, "clamp")) is not None


def _entry(recorder_arrays, fn, args, result):
    return {"fn": fn, "args": encode((list(args), {}), recorder_arrays), "result": encode(result, recorder_arrays)}


def test_replay_answers_in_call_order_and_names_function_and_test_when_it_cannot(tmp_path, monkeypatch):
    arrays: dict[str, np.ndarray] = {}
    p = np.linspace(-1, 1, 30).reshape(10, 3)
    nodeid = "01_mapping/test_public.py::test_sphere_uv"
    recorder = Recorder(arrays=arrays)
    recorder.tests = {nodeid: [_entry(arrays, "mapping.expect_sphere_uv", [p], "first"),
                               _entry(arrays, "mapping.diagnose", [p], "only when it fails"),
                               _entry(arrays, "mapping.expect_sphere_uv", [2 * p], "second")]}
    recorder.functions = {"mapping": ["diagnose", "expect_sphere_uv"]}
    recorder.save(tmp_path / "01_mapping", "01_mapping", tmp_path)
    monkeypatch.setattr(recording, "recordings", lambda: Recordings.load([tmp_path / "01_mapping"]))
    monkeypatch.setattr(recording.STATE, "nodeid", nodeid)
    monkeypatch.setattr(recording.STATE, "counts", {})
    oracle = recording.Replay("mapping")
    assert oracle.expect_sphere_uv(np.nextafter(p, 2.0)) == "first"  # an ulp away: the same input
    assert oracle.expect_sphere_uv(2 * p) == "second"  # the conditional call in between is passed over
    with pytest.raises(ReplayError, match=r"mapping.expect_sphere_uv: no recording .*test_sphere_uv"):
        oracle.expect_sphere_uv(p)
    monkeypatch.setattr(recording.STATE, "counts", {})
    with pytest.raises(ReplayError, match=r"mapping.expect_sphere_uv, call 1 of .*test_sphere_uv: argument"):
        oracle.expect_sphere_uv(p + 0.5)
    with pytest.raises(AttributeError, match="mapping.planar_uv was not recorded"):
        oracle.planar_uv


def test_recording_flags_calls_on_the_submissions_output_and_impure_oracles(monkeypatch):
    recorder = Recorder()
    monkeypatch.setattr(recording.STATE, "nodeid", "03_prefiltering/test_public.py::test_build_sat")
    monkeypatch.setattr(recording.STATE, "outputs", [])
    grid = np.linspace(0, 1, 8)
    out = recording.taint(np.ones(8))  # what the worker returned
    assert recorder.call("prefiltering.f", lambda a: a * 2, (grid,), {}) is not None
    assert not recorder.violations  # the test's own input
    recorder.call("prefiltering.f", lambda a: a * 2, (out[2:5] + 1,), {})
    recorder.call("prefiltering.g", lambda a: a.sum(), (np.asarray(out),), {})  # a plain view of it
    counter = iter(range(10))
    recorder.call("prefiltering.h", lambda a: next(counter), (grid,), {})
    assert [v.split(": ")[0] for v in recorder.violations] == [
        "prefiltering.f in 03_prefiltering/test_public.py::test_build_sat",
        "prefiltering.g in 03_prefiltering/test_public.py::test_build_sat",
        "prefiltering.h in 03_prefiltering/test_public.py::test_build_sat"]
    assert "submission's output" in recorder.violations[0] and "pure function" in recorder.violations[2]


@pytest.mark.parametrize("assignment", ["01_mapping", "02_reconstruction"])
def test_committed_recordings_keep_the_contract(assignment):
    """01 and 02 call their oracles on the tests' own inputs only (03's diagnoses are being moved into the judge:
    `texgl references` lists them)."""
    assert recording.violations(assignment) == []


@pytest.mark.gl
def test_grading_here_with_replay_forced_answers_the_public_tests_only(tmp_path):
    """TEXGL_ORACLES=replay: this repository grades as the student package does, from the committed recordings:
    the solution's public tests pass; the hidden tests, never recorded, fail naming the oracle and the test."""
    import json
    import os
    import subprocess
    import sys

    from framework.hooks import ROOT, SOLUTIONS

    env = {**os.environ, recording.MODE_ENV: "replay", "PYTHONPATH": str(ROOT)}
    r = subprocess.run([sys.executable, "-m", "framework.cli", "grade", "01_mapping", "--hidden", "--submission",
                        str(SOLUTIONS / "01_mapping"), "--results", str(tmp_path / "r.json"), "--artifacts",
                        str(tmp_path)], cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 1, r.stdout + r.stderr
    tests = strict_json.loads((tmp_path / "r.json").read_text())["tests"]
    hidden = [t for t in tests if t["visibility"] != "visible"]
    public = [t for t in tests if t["visibility"] == "visible"]
    assert public and all(t["score"] == t["max_score"] for t in public)
    probes = [t for t in hidden if "render" not in t["name"]]
    assert probes and all(t["score"] == 0 and "mapping.expect_" in t["output"] and "no recording" in t["output"]
                          and "test_hidden.py::" in t["output"] for t in probes), probes
