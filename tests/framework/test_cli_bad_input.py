"""Bad input on the command line, the rest of it (issue 21 §6): each case is one line on stderr naming the
option, file or key and what is allowed, exit 2, no traceback (unless --verbose), and nothing graded or
rendered first. The file descriptors are captured, so what a C library prints (libpng) counts too."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from framework.hooks import ROOT
from framework.textures import write_image

SPHERE = (ROOT / "scenes" / "sphere.toml").read_text()


@pytest.fixture(scope="module")
def inputs(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("bad")
    (root / "notes.txt").write_text("not a submission")
    (root / "class").mkdir()
    (root / "empty.toml").write_text("")
    (root / "camera_only.toml").write_text("[camera]\neye = [0.0, -3.0, 0.0]\n")
    (root / "textures").mkdir()
    write_image(root / "whole.png", np.random.default_rng(0).random((64, 64, 4), np.float32))  # noise: a long IDAT
    whole = (root / "whole.png").read_bytes()
    (root / "truncated.png").write_bytes(whole[: len(whole) // 2])  # cut inside the pixels, where libpng speaks
    for name, image in (("folder_image", "textures"), ("truncated_image", "truncated.png")):
        (root / f"{name}.toml").write_text(SPHERE.replace('procedural = "uv_grid"', f'image = "{image}"'))
    return root


CASES = {  # id → (arguments, with {d} the inputs' folder; words the one line holds)
    "grade --report in /proc": (["grade", "01_mapping", "--report", "/proc/x.html"],
                                "--report: cannot write /proc/x.html: /proc does not take new files"),
    "grade --report a folder": (["grade", "01_mapping", "--report", "{d}/class"],
                                "class is a folder; --report takes a file name"),
    "grade --results under a file": (["grade", "01_mapping", "--results", "{d}/notes.txt/r.json"],
                                     "notes.txt is a file, not a folder"),
    "grade --artifacts a file": (["grade", "01_mapping", "--artifacts", "{d}/notes.txt"],
                                 "--artifacts: {d}/notes.txt is a file; --artifacts takes a folder"),
    "grade --submission a file": (["grade", "01_mapping", "--submission", "{d}/notes.txt"],
                                  "--submission: {d}/notes.txt: neither a folder nor a zip"),
    "grade --submission nowhere": (["grade", "01_mapping", "--submission", "{d}/nowhere"],
                                   "--submission: {d}/nowhere: not found"),
    "grade an unknown assignment": (["grade", "01_mapin"],
                                    'ASSIGNMENT: no assignment "01_mapin" (did you mean "01_mapping"?)'),
    "grade-batch --out a file": (["grade-batch", "{d}/class", "--assignment", "01_mapping", "--out", "{d}/notes.txt"],
                                 "--out: {d}/notes.txt is a file; --out takes a folder"),
    "grade-batch an unknown assignment": (["grade-batch", "{d}/class", "--assignment", "1_mapping", "--out", "{d}/o"],
                                          '--assignment: no assignment "1_mapping" (did you mean "01_mapping"?)'),
    "render an empty scene": (["render", "{d}/empty.toml", "-o", "{d}/x.png"],
                              "empty.toml: objects: none; a scene draws at least one object"),
    "render a scene without objects": (["render", "{d}/camera_only.toml", "-o", "{d}/x.png"],
                                       "camera_only.toml: objects: none"),
    "render a folder as an image": (["render", "{d}/folder_image.toml", "-o", "{d}/x.png"],
                                    'texture.image: "textures" is a folder'),
    "render a truncated PNG": (["render", "{d}/truncated_image.toml", "--size", "8x8", "-o", "{d}/x.png"],
                               "truncated.png: objects[0].material.texture: cannot read pixels"),
    "render -o in /proc": (["render", str(ROOT / "scenes" / "sphere.toml"), "-o", "/proc/x.png"],
                           "-o: cannot write /proc/x.png"),
}


@pytest.mark.parametrize("case", CASES)
def test_bad_input_is_one_line_and_exit_2(inputs, case, cli_in_process, capfd):
    argv, words = CASES[case]
    code = cli_in_process([a.replace("{d}", str(inputs)) for a in argv])
    out, err = capfd.readouterr()
    assert code == 2 and out == "", out  # said before anything is graded or rendered
    assert err.startswith("texgl: error: ") and len(err.strip().splitlines()) == 1, err
    assert words.replace("{d}", str(inputs)) in err and "Traceback" not in err and "libpng" not in err
    assert not (inputs / "x.png").exists() and not (inputs / "o").exists()


def test_verbose_adds_the_traceback(inputs, cli_in_process, capfd):
    assert cli_in_process(["--verbose", "render", str(inputs / "empty.toml"), "-o", str(inputs / "x.png")]) == 2
    err = capfd.readouterr().err
    assert "Traceback" in err and err.strip().splitlines()[-1].startswith("texgl: error: ")
