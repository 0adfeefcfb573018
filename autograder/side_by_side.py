"""`texgl render SCENE --compare`: a render of a public test's scene beside its reference image, and their diff.

The scenes with a reference are those of an assignment folder's scenes/ that the public tests render (their
reference images, its references/NAME.exr, ship with the student package). SCENE names one:
`NAME`, `ASSIGNMENT/NAME` (where two assignments have a NAME) or the scene file's path. It is rendered at the
reference's size; the PNG holds, left to right, the render, the reference and |render − reference| × 16 (the
grader's diff image), each under a label row saying which it is. The numbers printed are the grader's
measures; whether they pass is the public test's rule (`texgl grade` judges).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from autograder.compare import DIFF_SCALE, Rule, compare
from autograder.assignments import discover
from framework.errors import TexglError

GAP = 4  # pixels of background between the three panels
PIXEL_STEP = 1 / 255  # a pixel "differs" when a channel differs by more than one 8-bit step


def scenes_with_references() -> dict[str, tuple[Path, Path]]:
    """"ASSIGNMENT/NAME" → (scene file, reference image), for every scene that has both."""
    return {f"{a.name}/{scene.stem}": (scene, a.references / f"{scene.stem}.exr")
            for a in discover() for scene in sorted(a.scenes.glob("*.toml"))
            if (a.references / f"{scene.stem}.exr").is_file()}


def find(name: str) -> tuple[Path, Path]:
    """(scene file, reference image) for SCENE as the command line gives it."""
    known = scenes_with_references()
    path = Path(name)
    if path.suffix == ".toml":
        found = [v for v in known.values() if v[0].resolve() == path.resolve()]
        if found:
            return found[0]
    elif name in known:
        return known[name]
    else:
        matches = [k for k in known if k.split("/", 1)[1] == name]
        if len(matches) == 1:
            return known[matches[0]]
        if matches:
            raise TexglError(f'"{name}" is a scene of {" and ".join(m.split("/")[0] for m in matches)}: '
                             f'give {" or ".join(matches)}', where="--compare")
    raise TexglError(f'"{name}" has no reference image: --compare takes a scene of the public tests, by name '
                     f'(autograder/assignments/*/scenes/): {", ".join(known) or "none here"}', where="--compare")


LABEL_HEIGHT = 20  # pixels of the label row above the panels
LABEL_COLOUR = (1.0, 1.0, 1.0, 1.0)
LABELS = ("render", "reference", f"difference ×{DIFF_SCALE:g}")


def label(text: str, width: int) -> np.ndarray:
    """`text` in white on black, LABEL_HEIGHT × width, linear RGBA (OpenImageIO's render_text, with the font its
    wheel ships); shortened with '…' until it fits."""
    import OpenImageIO as oiio

    size = LABEL_HEIGHT - 6
    for shown in [text, *(text[:n] + "…" for n in range(len(text) - 1, 0, -1))]:
        box = oiio.ImageBufAlgo.text_size(shown, size)
        if box.width <= width - 4 or len(shown) <= 2:
            break
    buf = oiio.ImageBuf(oiio.ImageSpec(width, LABEL_HEIGHT, 4, oiio.FLOAT))
    oiio.ImageBufAlgo.fill(buf, (0.0, 0.0, 0.0, 1.0))
    if not oiio.ImageBufAlgo.render_text(buf, 3, LABEL_HEIGHT - 5, shown, size, textcolor=LABEL_COLOUR):
        raise TexglError(f"could not draw the label {text!r}: {buf.geterror() or oiio.geterror()}")
    pixels = np.asarray(buf.get_pixels(oiio.FLOAT), np.float32).reshape(LABEL_HEIGHT, width, 4)
    pixels[..., 3] = 1.0
    return pixels


def panels(render: np.ndarray, reference: np.ndarray, diff: np.ndarray) -> np.ndarray:
    """The three images side by side, GAP pixels of black between them, each under its label."""
    h = render.shape[0]
    gap = np.zeros((h + LABEL_HEIGHT, GAP, 4), np.float32)
    gap[..., 3] = 1.0
    row = []
    for name, image in zip(LABELS, (render, reference, diff)):
        row += [np.concatenate([label(name, image.shape[1]), image.astype(np.float32)], axis=0), gap]
    return np.concatenate(row[:-1], axis=1)


def side_by_side(render: np.ndarray, reference: np.ndarray) -> tuple[np.ndarray, str]:
    """(the three panels, a line of the grader's measures)."""
    difference, text = measure(render, reference)
    return panels(render, reference, difference), text


def measure(render: np.ndarray, reference: np.ndarray) -> tuple[np.ndarray, str]:
    """(the grader's diff image, |render − reference| × 16; a line of its measures)."""
    result = compare(render, reference, Rule(failthresh=PIXEL_STEP, failpercent=100.0))
    text = (f"{result.nfail} of {result.npixels} pixels differ by more than 1/255 ({result.failpercent:.3g} %), "
            f"max error {result.maxerror:.3g} at ({result.maxx}, {result.maxy}), mean {result.meanerror:.3g}")
    if result.sentinel_pixels:
        text += f"; {result.sentinel_pixels} magenta pixels: a hook this scene uses is not written yet"
    return result.diff, text
