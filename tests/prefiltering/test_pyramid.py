"""The solution's mip pyramid and RIP map: against the float64 oracle (float32 precision), GL's own
glGenerateMipmap, and OpenImageIO's mip levels (differences reported), and the slides' 4/3."""

from __future__ import annotations

import numpy as np
import OpenImageIO as oiio
import pytest

from autograder.assignments.prefiltering import oracle
from framework.gpu.prefiltered import level_sizes

SIZES = [(64, 64), (128, 32), (37, 19), (1, 9), (255, 256), (7, 1)]


def image(w: int, h: int, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).random((h, w, 4), dtype=np.float32)


@pytest.mark.parametrize("w,h", SIZES)
def test_pyramid_matches_the_oracle(solution, w, h):
    img = image(w, h)
    got = solution.build_mip_pyramid(img)
    exp = oracle.mip_pyramid(img)
    assert [g.shape[:2][::-1] for g in got] == level_sizes(w, h)
    for k, (g, e) in enumerate(zip(got, exp)):
        assert g.dtype == np.float32
        np.testing.assert_allclose(g, e, rtol=0, atol=4e-7, err_msg=f"level {k} of {w}×{h}")


@pytest.mark.parametrize("w,h", [(37, 19), (255, 256), (33, 65)])
def test_odd_sizes_keep_the_average(solution, w, h):
    """The exact box filter drops no texel: every level has the image's mean."""
    img = image(w, h, 1)
    mean = img.astype(np.float64).mean(axis=(0, 1))
    for k, level in enumerate(solution.build_mip_pyramid(img)):
        np.testing.assert_allclose(level.astype(np.float64).mean(axis=(0, 1)), mean, atol=2e-6, err_msg=f"level {k}")


def test_pyramid_is_four_thirds(solution):
    """Slides: "La texture résulte en 4/3 de sa taille originale"."""
    for n in (64, 256, 1024):
        levels = solution.build_mip_pyramid(np.zeros((n, n, 4), np.float32))
        total = sum(lv.shape[0] * lv.shape[1] for lv in levels)
        assert total / (n * n) == pytest.approx(4 / 3, abs=1 / (n * n))
        assert total / (n * n) < 4 / 3


@pytest.mark.parametrize("w,h", [(32, 16), (37, 19), (1, 4)])
def test_rip_map_matches_the_oracle_and_its_diagonal_is_the_pyramid(solution, w, h):
    img = image(w, h, 2)
    rip = solution.build_rip_map(img)
    exp = oracle.rip_map(img)
    assert len(rip) == len(exp) and all(len(r) == len(e) for r, e in zip(rip, exp))
    for j, row in enumerate(rip):
        for i, level in enumerate(row):
            assert level.shape[:2] == (max(1, h >> j), max(1, w >> i))
            np.testing.assert_allclose(level, exp[j][i], atol=4e-7, err_msg=f"rip[{j}][{i}]")
    pyramid = solution.build_mip_pyramid(img)
    for k in range(min(len(rip), len(rip[0]))):
        np.testing.assert_allclose(rip[k][k], pyramid[k], atol=4e-7)


def gl_levels(gl, img: np.ndarray) -> list[np.ndarray]:
    h, w = img.shape[:2]
    tex = gl.texture((w, h), 4, np.ascontiguousarray(img).tobytes(), dtype="f4")
    tex.build_mipmaps()
    out = [np.frombuffer(tex.read(level=k), np.float32).reshape(sh, sw, 4) for k, (sw, sh) in enumerate(level_sizes(w, h))]
    tex.release()
    return out


def oiio_levels(tmp_path, img: np.ndarray) -> list[np.ndarray]:
    """OpenImageIO's make_texture (maketx) to a tiled, mip-mapped float EXR, read back level by level."""
    h, w = img.shape[:2]
    src = oiio.ImageBuf(oiio.ImageSpec(w, h, 4, oiio.FLOAT))
    src.set_pixels(oiio.ROI(), np.ascontiguousarray(img))
    config = oiio.ImageSpec()
    config.attribute("maketx:filtername", "box")
    config.attribute("maketx:highlightcomp", 0)
    out = str(tmp_path / "mip.exr")
    assert oiio.ImageBufAlgo.make_texture(oiio.MakeTxTexture, src, out, config), oiio.geterror()
    levels, k = [], 0
    while True:
        buf = oiio.ImageBuf(out, 0, k)
        if buf.has_error or buf.spec().width == 0:
            break
        levels.append(buf.get_pixels(oiio.FLOAT))
        k += 1
        if buf.spec().width == 1 and buf.spec().height == 1:
            break
    return levels


@pytest.mark.gl
@pytest.mark.parametrize("w,h", [(256, 256), (128, 32), (37, 19)])
def test_pyramid_against_gl_generate_mipmap(solution, gl_context, w, h, capsys):
    """Power-of-two sizes: identical to llvmpipe's glGenerateMipmap (a 2×2 box) within 1e-6. Odd sizes: the
    spec requires no particular filter; the differences are reported, not asserted."""
    img = image(w, h, 3)
    ours = solution.build_mip_pyramid(img)
    theirs = gl_levels(gl_context.gl, img)
    assert [t.shape for t in theirs] == [o.shape for o in ours]
    diffs = [float(np.abs(o - t).max()) for o, t in zip(ours, theirs)]
    with capsys.disabled():
        print(f"\n  pyramid vs GL generate_mipmap, {w}×{h}: max |diff| per level " + " ".join(f"{d:.2g}" for d in diffs))
    if (w & (w - 1)) == 0 and (h & (h - 1)) == 0:
        assert max(diffs) <= 1e-6


@pytest.mark.parametrize("w,h", [(256, 256), (37, 19)])
def test_pyramid_against_openimageio_maketx(solution, tmp_path, w, h, capsys):
    """OpenImageIO's maketx with a box filter: equal for power-of-two sizes (within float rounding). For odd
    sizes maketx keeps GL's level sizes (⌊n/2⌋) but resamples with its own filter: only reported."""
    img = image(w, h, 4)
    ours = solution.build_mip_pyramid(img)
    theirs = oiio_levels(tmp_path, img)
    report = []
    for k, (o, t) in enumerate(zip(ours, theirs)):
        report.append(f"{k}:{t.shape[1]}×{t.shape[0]}" + (f" {np.abs(o - t).max():.2g}" if o.shape == t.shape else " (size differs)"))
    with capsys.disabled():
        print(f"\n  pyramid vs OIIO maketx box, {w}×{h}: " + ", ".join(report))
    if (w & (w - 1)) == 0 and w == h:
        assert len(theirs) == len(ours)
        for o, t in zip(ours, theirs):
            np.testing.assert_allclose(o, t, atol=1e-6)
