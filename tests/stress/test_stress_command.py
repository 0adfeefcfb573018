"""The measuring and the command of `texgl stress`, on synthetic groups and on one hook."""

from __future__ import annotations

import json

import numpy as np

from framework.stress.measure import outcome
from framework.stress.model import Group


def _group(reference, low=0.0, high=1.0, **kw) -> Group:
    ref = np.asarray(reference, np.float64)
    return Group("cylinder_uv", "synthetic", [ref], ref, ref, np.full(ref.shape, low), np.full(ref.shape, high), **kw)


def test_outcome_counts_nan_inf_and_out_of_range_and_finds_the_worst():
    g = _group([[0.1, 0.2], [0.3, 0.4], [0.5, 0.6], [0.7, 0.8]])
    o = outcome(g, np.array([[0.1, 0.2], [np.nan, 0.4], [0.5, 1.5], [0.7, 0.81]]))
    assert (o.nonfinite, o.out_of_range) == (1, 1)
    assert o.max_error == np.inf and o.worst_input == (0.3, 0.4)


def test_outcome_takes_periods_free_components_and_units():
    g = _group([[0.999, 5.0], [0.2, 0.0]], high=10.0, period=(1.0, None),
               free=np.array([[False, False], [True, False]]), unit=np.array([[1.0, 5.0], [1.0, 1.0]]))
    o = outcome(g, np.array([[0.001, 5.5], [0.9, 0.0]]))  # u across the seam: 0.002; v relative: 0.1; u free
    assert np.isclose(o.max_error, 0.1) and o.worst_input == (0.999, 5.0)


def test_command_prints_a_table_per_hook_and_json(cli_in_process, capsys):
    assert cli_in_process(["stress", "--hook", "wrap_texel", "--hook", "tile_index"]) == 0
    text = capsys.readouterr().out
    assert "### `wrap_texel`" in text and "### `tile_index`" in text and "sample_sat" not in text
    assert "\\|i\\| up to 2³¹" in text  # a | in a label does not split the markdown row
    assert cli_in_process(["stress", "--hook", "wrap_texel", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert {r["hook"] for r in data["results"]} == {"wrap_texel"} and data["device"]
    assert all(r["max_error"] == 0 and r["out_of_range"] == 0 for r in data["results"])


def test_command_refuses_an_unknown_hook_and_a_missing_folder(cli_in_process, capsys, tmp_path):
    assert cli_in_process(["stress", "--hook", "sample_everything"]) == 2
    assert "--hook sample_everything: allowed are cylinder_uv" in capsys.readouterr().err
    assert cli_in_process(["stress", "--hooks", str(tmp_path / "nowhere")]) == 2
    assert "not a folder" in capsys.readouterr().err


def test_command_refuses_a_stub(cli_in_process, capsys):
    from framework.hooks import ASSIGNMENTS

    assert cli_in_process(["stress", "--hooks", str(ASSIGNMENTS), "--hook", "wrap_texel"]) == 2
    assert "wrap_texel is not implemented" in capsys.readouterr().err


def test_command_runs_numpy_hooks_and_refuses_their_stubs(cli_in_process, capsys, tmp_path):
    from framework.hooks import ASSIGNMENTS

    assert cli_in_process(["stress", "--quick", "--hook", "build_mip_pyramid", "--json", "--out", str(tmp_path)]) == 0
    data = json.loads(capsys.readouterr().out)
    assert json.loads((tmp_path / "stress.json").read_text()) == data
    assert "### `build_mip_pyramid`" in (tmp_path / "stress.md").read_text()
    assert {r["label"].split(",")[0] for r in data["results"]} >= {"1×1", "127×1", "3×5"}
    assert all(r["nonfinite"] == 0 and r["out_of_range"] == 0 for r in data["results"])
    assert cli_in_process(["stress", "--hooks", str(ASSIGNMENTS), "--hook", "build_sat"]) == 2
    assert "build_sat is not implemented" in capsys.readouterr().err
