"""Procedural textures, sRGB conversion and image file reading/writing (framework/textures, framework/colour)."""

from __future__ import annotations

import resource
import struct
import zlib

import numpy as np
import pytest

from framework.colour import linear_to_srgb, srgb_to_linear
from framework.errors import TexglError
from framework.textures import PROCEDURAL, bricks, checker, generate, read_image, uv_grid, write_image, zone_plate


# --- colour ---------------------------------------------------------------------------------------------

def test_srgb_known_values_and_round_trip():
    assert srgb_to_linear(np.float32(0.5)) == pytest.approx(0.21404, abs=1e-5)
    assert srgb_to_linear(np.float32(0.02)) == pytest.approx(0.02 / 12.92)  # linear segment
    v = np.linspace(0, 1, 1001, dtype=np.float32)
    assert srgb_to_linear(v).dtype == np.float32
    np.testing.assert_allclose(linear_to_srgb(srgb_to_linear(v)), v, atol=1e-6)
    np.testing.assert_allclose(srgb_to_linear(linear_to_srgb(v)), v, atol=1e-6)
    assert srgb_to_linear(np.array([-0.5]))[0] == 0 and linear_to_srgb(np.array([-0.5]))[0] == 0


# --- procedural -----------------------------------------------------------------------------------------

@pytest.mark.parametrize("name", list(PROCEDURAL))
def test_procedural_shape_dtype_range_and_determinism(name):
    img = generate(name, size=256)
    assert img.shape == (256, 256, 4) and img.dtype == np.float32
    assert img.min() >= 0 and img.max() <= 1 and np.all(img[..., 3] == 1)
    np.testing.assert_array_equal(img, generate(name, size=256))


def test_generate_rejects_unknown_names_and_params():
    with pytest.raises(ValueError, match=r'"chequer".*did you mean "checker".*allowed: checker, uv_grid'):
        generate("chequer")
    with pytest.raises(ValueError, match=r'"square".*allowed: size, squares, colour_a, colour_b'):
        generate("checker", square=4)
    with pytest.raises(ValueError, match="squares must be a whole number"):
        generate("checker", squares=0)
    with pytest.raises(ValueError, match="colour_a must be three"):
        generate("checker", colour_a=(1, 0))


def test_checker_exact_squares():
    img = checker(size=64, squares=8)
    assert img[..., 0].mean() == 0.5
    assert np.count_nonzero(img[..., 0] == 1) == 64 * 64 // 2
    assert np.all(img[:8, :8, :3] == 1) and np.all(img[:8, 8:16, :3] == 0) and np.all(img[8:16, :8, :3] == 0)
    coloured = checker(size=16, squares=2, colour_a=(0.2, 0.4, 0.6), colour_b=(1, 0, 0))
    np.testing.assert_allclose(coloured[0, 0, :3], (0.2, 0.4, 0.6))
    np.testing.assert_allclose(coloured[0, 8, :3], (1, 0, 0))


def _cell(img, col, row, cells):
    """Pixels of uv_grid cell (col, row), row 0 at the bottom of the array, grid lines trimmed."""
    n = img.shape[0] // cells
    y0 = (cells - 1 - row) * n
    return img[y0 + 2 : y0 + n, col * n + 2 : (col + 1) * n, :3]


def test_uv_grid_cells_have_distinct_colours_and_labels():
    cells = 8
    img = uv_grid(size=512, cells=cells)
    backgrounds = {}
    for col in range(cells):
        for row in range(cells):
            px = _cell(img, col, row, cells).reshape(-1, 3)
            colours, counts = np.unique(px, axis=0, return_counts=True)
            backgrounds[col, row] = colours[counts.argmax()]
            assert len(colours) == 2  # background and label ink
            assert counts.min() > 50  # the label has real ink
    assert len({tuple(c) for c in backgrounds.values()}) == cells * cells
    # Brightness counts up the image: row 0 (v = 0, the bottom) is the darkest in every column.
    for col in range(cells):
        assert all(backgrounds[col, r].max() < backgrounds[col, r + 1].max() for r in range(cells - 1))


def test_uv_grid_label_reads_a0_upright_in_the_bottom_left_cell():
    a = [".###.", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"]
    zero = [".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###."]
    expected = np.array([[c == "#" for c in ra + "." + rz] for ra, rz in zip(a, zero)])
    cell = _cell(uv_grid(size=1024, cells=8), 0, 0, 8)
    background = cell[0, 0]
    ink = np.any(cell != background, axis=2)
    ys, xs = np.nonzero(ink)
    glyphs = ink[ys.min() : ys.max() + 1, xs.min() : xs.max() + 1]
    scale = glyphs.shape[0] // 7
    np.testing.assert_array_equal(glyphs, np.kron(expected, np.ones((scale, scale), dtype=bool)))


def test_uv_grid_rejects_cells_too_small_for_labels():
    with pytest.raises(ValueError, match="too small for labels"):
        uv_grid(size=64, cells=8)


def test_zone_plate_reaches_nyquist_at_the_edge():
    size = 512
    img = zone_plate(size=size)
    assert img[size // 2, size // 2, 0] == pytest.approx(1, abs=1e-4)  # cos(0) at the centre
    row = img[size // 2 - 1, size // 2 :, 0].astype(np.float64)  # centre to right edge
    peaks = np.count_nonzero((row[1:-1] > row[:-2]) & (row[1:-1] >= row[2:]))
    assert abs(peaks - size / 8) <= 2  # k R^2 / 2pi cycles with k = pi/size, R = size/2
    # At the edge the pattern alternates pixel to pixel: 0.5 cycles per pixel.
    edge = np.diff(row[-8:])
    assert np.all(edge[1:] * edge[:-1] < 0)
    assert zone_plate(size=64, k=0.001).shape == (64, 64, 4)


def test_bricks_running_bond_offset():
    size, rows, cols = 256, 8, 4
    img = bricks(size=size, rows=rows, cols=cols)
    course = size // rows
    joints = [np.nonzero(img[k * course + course // 2, :, 1] > 0.5)[0] for k in range(2)]
    brick_w = size // cols
    assert joints[0].min() == 0 and np.all(joints[0] % brick_w < brick_w // 2)
    np.testing.assert_array_equal(np.sort((joints[1] + brick_w // 2) % size), joints[0])
    # Horizontal joint along the top of each course, bricks coloured elsewhere.
    assert np.all(img[0, :, 1] > 0.5)
    np.testing.assert_allclose(img[course // 2, brick_w // 2, :3], (0.55, 0.18, 0.12))


# --- image files ----------------------------------------------------------------------------------------

def _gradient(h=20, w=30):
    y, x = np.mgrid[0:h, 0:w].astype(np.float32)
    return np.stack([x / (w - 1), y / (h - 1), (x + y) / (w + h - 2), 0.25 + 0.5 * x / (w - 1)], axis=2)


def test_png_round_trip_within_one_step_of_8_bit_srgb(tmp_path):
    img = _gradient()
    write_image(tmp_path / "sub" / "a.png", img)
    back = read_image(tmp_path / "sub" / "a.png")
    assert back.shape == img.shape and back.dtype == np.float32
    np.testing.assert_allclose(linear_to_srgb(back[..., :3]), linear_to_srgb(img[..., :3]), atol=0.5 / 255 + 1e-6)
    np.testing.assert_allclose(back[..., 3], img[..., 3], atol=0.5 / 255 + 1e-6)  # alpha straight, not encoded


def test_exr_round_trip_is_exact(tmp_path):
    img = _gradient() * 3.7  # over 1: linear HDR values survive
    write_image(tmp_path / "a.exr", img)
    np.testing.assert_array_equal(read_image(tmp_path / "a.exr"), img)


def test_tiff_round_trip_is_16_bit(tmp_path):
    img = _gradient()
    write_image(tmp_path / "a.tif", img)
    back = read_image(tmp_path / "a.tif")
    np.testing.assert_allclose(linear_to_srgb(back[..., :3]), linear_to_srgb(img[..., :3]), atol=0.5 / 65535 + 1e-6)
    np.testing.assert_allclose(back[..., 3], img[..., 3], atol=0.5 / 65535 + 1e-6)


def test_jpeg_round_trip_is_close_and_opaque(tmp_path):
    img = _gradient(64, 64)
    write_image(tmp_path / "a.jpg", img)
    back = read_image(tmp_path / "a.jpg")
    assert np.abs(linear_to_srgb(back[..., :3]) - linear_to_srgb(img[..., :3])).mean() < 0.01  # lossy
    assert np.all(back[..., 3] == 1)


def test_linear_png_is_read_back_linear(tmp_path):
    img = _gradient()
    write_image(tmp_path / "n.png", img, encode_srgb=False)
    np.testing.assert_allclose(read_image(tmp_path / "n.png"), img, atol=0.5 / 255 + 1e-6)
    with pytest.raises(TexglError, match="cannot record linear"):
        write_image(tmp_path / "n.jpg", img, encode_srgb=False)


def test_grey_file_becomes_rgba(tmp_path):
    import OpenImageIO as oiio

    grey = np.array([[[0], [128], [255]]], dtype=np.uint8)  # (H, W, 1)
    out = oiio.ImageOutput.create(str(tmp_path / "g.png"))
    out.open(str(tmp_path / "g.png"), oiio.ImageSpec(3, 1, 1, "uint8"))
    out.write_image(grey)
    out.close()
    img = read_image(tmp_path / "g.png")
    assert img.shape == (1, 3, 4)
    np.testing.assert_allclose(img[0, :, 0], srgb_to_linear(grey[0, :, 0] / 255), atol=1e-6)
    assert np.all(img[..., 0] == img[..., 1]) and np.all(img[..., 0] == img[..., 2]) and np.all(img[..., 3] == 1)


def test_bundled_scene_textures_read():
    from pathlib import Path

    folder = Path(__file__).resolve().parents[2] / "scenes" / "textures"
    for name in ("brick.png", "grass.png", "gravel.png", "chelsea.png"):
        img = read_image(folder / name)
        assert img.ndim == 3 and img.shape[2] == 4 and 0 < img[..., :3].mean() < 1


def test_unknown_write_format(tmp_path):
    with pytest.raises(TexglError, match=r'"\.bmp".*allowed: \.png'):
        write_image(tmp_path / "a.bmp", _gradient())


# --- bad input: each raises TexglError naming the file ----------------------------------------------------

def _expect_error(path, match):
    with pytest.raises(TexglError, match=match) as info:
        read_image(path)
    assert info.value.file == str(path.resolve())


def test_missing_file(tmp_path):
    _expect_error(tmp_path / "nope.png", "no such image file")


def test_truncated_png(tmp_path):
    write_image(tmp_path / "full.png", _gradient(64, 64))
    data = (tmp_path / "full.png").read_bytes()
    (tmp_path / "cut.png").write_bytes(data[: len(data) // 2])
    _expect_error(tmp_path / "cut.png", "cannot read")


def test_truncated_jpeg(tmp_path):
    write_image(tmp_path / "full.jpg", _gradient(64, 64))
    data = (tmp_path / "full.jpg").read_bytes()
    (tmp_path / "cut.jpg").write_bytes(data[: len(data) // 2])
    _expect_error(tmp_path / "cut.jpg", "Premature end of JPEG")


def test_text_file_named_png(tmp_path):
    (tmp_path / "notes.png").write_text("these are not pixels\n" * 20)
    _expect_error(tmp_path / "notes.png", "cannot read as an image")


def test_zero_byte_file(tmp_path):
    (tmp_path / "empty.png").write_bytes(b"")
    _expect_error(tmp_path / "empty.png", "cannot read as an image")


def test_directory_is_not_an_image(tmp_path):
    (tmp_path / "dir.png").mkdir()
    _expect_error(tmp_path / "dir.png", "not a file")


def _png_with_header(path, w, h):
    """A valid 2x2 PNG whose IHDR then claims w x h (CRC fixed): the pixels it promises are not there."""
    write_image(path, _gradient(2, 2))
    data = bytearray(path.read_bytes())
    # PNG: 8-byte signature, then the IHDR chunk: length(4) "IHDR"(4) width(4) height(4) ... CRC(4).
    assert data[12:16] == b"IHDR"
    data[16:24] = struct.pack(">II", w, h)
    data[29:33] = struct.pack(">I", zlib.crc32(bytes(data[12:29])))
    path.write_bytes(bytes(data))


def test_oversize_header_refused_before_reading_pixels(tmp_path):
    rss_before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # KiB on Linux
    for w, h in [(100000, 100000), (16385, 16384)]:
        _png_with_header(tmp_path / "huge.png", w, h)
        # OpenImageIO's own sanity checks on the header refuse these at open; texgl's check is the backstop.
        _expect_error(tmp_path / "huge.png", "cannot read as an image|each side must be 1 to 16384")
    assert resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - rss_before < 200 * 1024  # no 4 GiB buffer


def test_pixel_budget_is_checked_from_the_header(tmp_path):
    """Sides GL takes, but 2^26 texels (1 GiB as float32 RGBA): refused by count before any pixel is read."""
    _png_with_header(tmp_path / "wide.png", 16384, 4096)
    _expect_error(tmp_path / "wide.png", r"image is 16384x4096 = 67,108,864 pixels; at most 16,777,216 \(4096x4096")


def test_size_limit_is_checked_from_the_header(tmp_path, monkeypatch):
    from framework.textures import limits

    write_image(tmp_path / "small.png", _gradient(3, 5))
    monkeypatch.setattr(limits, "MAX_SIDE", 4)
    _expect_error(tmp_path / "small.png", "image is 5x3; each side must be 1 to 4 pixels")
