"""`texgl serve NAME` in a real browser (Debian's chromium, driven by Playwright): the page loads with the render,
the reference and the difference, the slider wipes between the first two, zoom scales them, the readout shows the
pixel's values, the last `texgl grade`'s failing tests are listed, and saving a hook file renders again.
Also `texgl grade`'s default report and results.json, which the page reads."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from framework.hooks import ASSIGNMENTS, SOLUTIONS
from framework.serve.server import last_grade
from tests.conftest import ROOT

pytestmark = pytest.mark.gl
TEXGL = [sys.executable, "-m", "framework.cli"]
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
MAGENTA = (255, 0, 255)


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> Path:
    """A student's folder: the stub hooks to edit, and a grade of a broken copy run there (out/grade/...)."""
    here = tmp_path_factory.mktemp("serve")
    shutil.copytree(ASSIGNMENTS / "01_mapping", here / "hooks")
    broken = here / "broken"
    shutil.copytree(ASSIGNMENTS / "01_mapping", broken)
    with (broken / "mapping.glsl").open("a") as f:
        f.write("\nvec2 broken_on_purpose(vec3 p) { return p.xy \n")
    graded = subprocess.run([*TEXGL, "grade", "01_mapping", "--submission", str(broken)], cwd=here,
                            capture_output=True, text=True, timeout=180)
    here.joinpath("grade.txt").write_text(graded.stdout + graded.stderr + f"\nexit {graded.returncode}\n")
    return here


def test_grade_writes_its_report_and_results_by_default(folder):
    text = folder.joinpath("grade.txt").read_text()
    assert text.rstrip().endswith("exit 1"), text  # a hook that does not compile fails its tests: exit 1, not 2
    for name in ("report.html", "results.json"):
        assert f"wrote out/grade/01_mapping/{name}" in text
        assert (folder / "out" / "grade" / "01_mapping" / name).is_file()
    grade = last_grade("01_mapping", folder / "out" / "grade")
    # the hook file is refused at its own line (an unclosed brace), in every failing test's message
    assert grade and grade["failing"] and all("mapping.glsl: line 51" in t["output"] for t in grade["failing"])


@pytest.fixture(scope="module")
def server(folder):
    process = subprocess.Popen([*TEXGL, "serve", "sphere", "--hooks", str(folder / "hooks"), "--port", "0"],
                               cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    lines = []
    for line in process.stdout:
        lines.append(line)
        if match := re.search(r"http://127\.0\.0\.1:\d+/", line):
            break
    assert match, "".join(lines)
    yield match.group(0)
    process.terminate()
    process.wait(timeout=30)


@pytest.fixture(scope="module")
def page(server, folder):
    from playwright.sync_api import sync_playwright  # the dev extra (make setup installs it)

    assert Path(CHROMIUM).is_file(), "chromium is missing: the Debian package chromium (make setup installs it)"
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        page = browser.new_page(viewport={"width": 1000, "height": 900})
        page.goto(server)
        yield page
        browser.close()


def _centre(page, selector: str, shots: Path, name: str) -> tuple[int, ...]:
    """The colour at the middle of what the browser shows for `selector` (a screenshot, kept for looking)."""
    import OpenImageIO as oiio

    path = shots / f"{name}.png"
    page.locator(selector).screenshot(path=str(path))
    pixels = oiio.ImageBuf(str(path)).get_pixels(oiio.UINT8)
    h, w = pixels.shape[:2]
    return tuple(int(v) for v in pixels[h // 2, w // 2, :3])


def _wait(predicate, seconds: float = 60) -> bool:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.2)
    return False


def test_the_page_compares_zooms_reads_pixels_and_follows_the_hooks(page, folder, server):
    shots = folder / "screenshots"
    shots.mkdir(exist_ok=True)
    page.wait_for_function("['render', 'reference', 'difference'].every(id => document.getElementById(id).naturalWidth == 128)")
    page.screenshot(path=str(shots / "page.png"), full_page=True)
    # the slider: at 100 the render (the stubs: magenta) fills the stage, at 0 the reference does
    page.locator("#wipe").fill("100")
    assert _centre(page, "#stage", shots, "slider-render") == MAGENTA
    page.locator("#wipe").fill("0")
    assert _centre(page, "#stage", shots, "slider-reference") != MAGENTA
    # zoom: the images scale, texel for square
    page.locator("#zoom").select_option("4")
    assert page.locator("#render").bounding_box()["width"] == 512
    page.locator("#zoom").select_option("2")
    # the readout: the pixel under the cursor, linear and sRGB, of each image
    box = page.locator("#stage").bounding_box()
    page.mouse.move(box["x"] + 128, box["y"] + 128)  # image pixel (64, 64) at 2×
    page.wait_for_function("document.getElementById('readout').textContent.includes('(64, 64)')")
    readout = page.locator("#readout").text_content()
    assert re.search(r"render\s+linear 1\.000 0\.000 1\.000\s+·\s+sRGB 255 0 255", readout), readout
    assert re.search(r"reference\s+linear [\d.]+ [\d.]+ [\d.]+\s+·\s+sRGB \d+ \d+ \d+", readout), readout
    # the last grade's failing tests, read from out/grade/01_mapping/results.json
    grade = page.locator("#grade").text_content()
    assert "The last texgl grade 01_mapping" in grade and "is never closed" in grade, grade
    # saving a hook file renders again: the sphere is textured now
    version = page.locator("#render").get_attribute("data-version")
    shutil.copyfile(SOLUTIONS / "01_mapping" / "mapping.glsl", folder / "hooks" / "mapping.glsl")
    page.wait_for_function(f"document.getElementById('render').dataset.version != '{version}' && "
                           "document.getElementById('render').complete", timeout=60_000)
    page.locator("#wipe").fill("100")
    assert _centre(page, "#stage", shots, "slider-render-saved") != MAGENTA
    page.screenshot(path=str(shots / "page-saved.png"), full_page=True)
    state = json.loads(page.evaluate("fetch('/state.json').then(r => r.text())"))
    assert "magenta" not in state["measures"] and not state["error"]


def test_bad_input_is_one_line_before_anything_listens(capsys):
    from framework.cli import main

    for argv, says in ((["serve", "no_such_scene"], "neither a scene file"), (["serve", "sphere", "--port", "70000"], "--port")):
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert len(err.splitlines()) == 1 and says in err, err
