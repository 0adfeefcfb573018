"""07_solid in scenes: [objects.material.solid]'s errors (one message naming the file and the key, exit 2), the
volume files (.npy and slices) and their errors, and the plan: a solid scene gets the unit's define, piece, hook
and data, a scene without one none of them, and a volume is read and uploaded once for the objects sharing it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import OpenImageIO as oiio
import pytest

from framework.errors import TexglError
from framework.features.solid.volume import read_volume
from framework.features import plan_scene
from framework.scene import load_scene

CUBE = """
size = [32, 32]
[[objects]]
shape = "cube"
[objects.material]
shading = "unlit"
"""


def solid_scene(write_scene, solid: str, extra: str = "", objects: int = 1):
    return write_scene((CUBE + "[objects.material.solid]\n" + solid + extra) + (CUBE.split("size = [32, 32]")[1]
                       + "[objects.material.solid]\n" + solid) * (objects - 1))


@pytest.mark.parametrize("solid,extra,where,phrase", [
    ('procedure = "marble"\n', '[objects.material.texture]\nprocedural = "checker"\n', "objects[0].material.solid",
     "not both"),
    ('procedure = "volume"\n', "", "objects[0].material.solid.volume", "give both or neither"),
    ('procedure = "wood"\nvolume = "v.npy"\n', "", "objects[0].material.solid.volume", "give both or neither"),
    ('procedure = "granite"\n', "", "objects[0].material.solid.procedure", "turbulence"),
    ("octaves = 17\n", "", "objects[0].material.solid.octaves", "16"),
    ('filter = "mip"\n', "", "objects[0].material.solid.filter", "supersample"),
], ids=["texture and solid", "volume without file", "file without volume", "unknown procedure", "octaves",
        "filter"])
def test_bad_solid_tables_are_refused_by_key(write_scene, tmp_path, solid, extra, where, phrase):
    np.save(tmp_path / "v.npy", np.zeros((2, 2, 2), np.float32))
    with pytest.raises(TexglError) as caught:
        load_scene(solid_scene(write_scene, solid, extra))
    assert caught.value.where == where and phrase in caught.value.detail, str(caught.value)


def _slices(path, pages: list[np.ndarray]) -> None:
    out = oiio.ImageOutput.create(str(path))
    spec = oiio.ImageSpec(pages[0].shape[1], pages[0].shape[0], pages[0].shape[2], "float")
    spec.attribute("oiio:ColorSpace", "lin_rec709_scene")
    out.open(str(path), spec)
    for k, page in enumerate(pages):
        if k:
            out.open(str(path), oiio.ImageSpec(page.shape[1], page.shape[0], page.shape[2], "float"), "AppendSubimage")
        out.write_image(np.ascontiguousarray(page, np.float32))
    out.close()


def test_volumes_read_in_gl_layout(tmp_path):
    grey = np.arange(24, dtype=np.float32).reshape(2, 3, 4) / 24  # (D, H, W)
    np.save(tmp_path / "grey.npy", grey)
    vol = read_volume(tmp_path / "grey.npy")
    assert vol.shape == (2, 3, 4, 4) and np.array_equal(vol[..., 0], grey) and (vol[..., 3] == 1).all()
    np.save(tmp_path / "bytes.npy", np.full((1, 1, 2, 3), 255, np.uint8))
    assert (read_volume(tmp_path / "bytes.npy") == 1).all()
    pages = [np.random.default_rng(k).uniform(0, 1, (3, 4, 3)) for k in range(5)]
    _slices(tmp_path / "slices.tif", pages)
    vol = read_volume(tmp_path / "slices.tif")
    assert vol.shape == (5, 3, 4, 4)
    assert np.allclose(vol[2, 0, :, :3], pages[2][-1])  # GL's row 0 is the page's bottom row


@pytest.mark.parametrize("make,phrase", [
    (lambda p: np.save(p, np.array([object()]), allow_pickle=True), "Python objects"),
    (lambda p: np.save(p, np.zeros((2, 2), np.float32)), "(D, H, W)"),
    (lambda p: np.save(p, np.full((1, 1, 1), np.nan, np.float32)), "NaN"),
    (lambda p: np.save(p, np.zeros((1, 1, 3000), np.uint8)), "1 to 2048"),
    (lambda p: np.save(p, np.zeros((1, 1, 1), np.int64)), "uint16"),
    (lambda p: p.write_text("not an array"), "not a .npy file"),
], ids=["pickle", "2D", "NaN", "too wide", "int64", "text"])
def test_bad_volume_files_are_refused(tmp_path, make, phrase):
    path = tmp_path / "bad.npy"
    make(path)
    with pytest.raises(TexglError) as caught:
        read_volume(path)
    assert phrase in caught.value.detail and Path(caught.value.file) == path.resolve()


def test_slices_of_different_sizes_are_refused(tmp_path):
    _slices(tmp_path / "s.tif", [np.zeros((2, 2, 3)), np.zeros((3, 2, 3))])
    with pytest.raises(TexglError, match="the slices differ in size"):
        read_volume(tmp_path / "s.tif")


def test_a_bad_volume_is_one_message_and_exit_2(write_scene, tmp_path, cli_in_process, capsys):
    np.save(tmp_path / "v.npy", np.zeros((2, 2), np.float32))
    scene = solid_scene(write_scene, 'procedure = "volume"\nvolume = "v.npy"\n')
    assert cli_in_process(["render", str(scene), "-o", str(tmp_path / "o.png"), "--solution"]) == 2
    err = capsys.readouterr().err
    assert "v.npy" in err and "objects[0].material.solid.volume" in err and "Traceback" not in err


def test_the_plan_has_the_unit_only_where_a_material_is_solid(write_scene):
    plain = plan_scene(load_scene(write_scene(CUBE)))
    solid = plan_scene(load_scene(solid_scene(write_scene, 'procedure = "wood"\nfilter = "supersample"\nsamples = 3\n')))
    assert not any("solid" in f for f in plain.features) and all(d.unit("solid") is None for d in plain.draws)
    assert all("solid/solid_albedo.glsl" not in p.pieces and "07_solid/solid.glsl" not in p.hooks for p in plain.programs)
    (program,) = solid.programs
    assert "solid/solid_albedo.glsl" in program.pieces and program.hooks == ("07_solid/solid.glsl",)
    assert ("TEXGL_SOLID_SUPERSAMPLE", "1") in program.defines and ("TEXGL_SOLID_SAMPLES", "3") in program.defines
    assert {"solid", "solid:wood", "solid_filter:supersample"} <= set(solid.features)
    assert [p.kind for p in solid.passes] == ["surfaces", "readback"]  # no pass of its own


def test_a_volume_is_uploaded_once_for_the_objects_sharing_it(write_scene, tmp_path, gl_context):
    from framework.hooks import resolver
    from framework.renderer import Renderer

    np.save(tmp_path / "v.npy", np.random.default_rng(0).uniform(0, 1, (3, 3, 3, 3)).astype(np.float32))
    scene = load_scene(solid_scene(write_scene, 'procedure = "volume"\nvolume = "v.npy"\n', objects=2))
    renderer = Renderer(gl_context, resolver(solution=True))
    image = renderer.render(scene)
    built = renderer.resources.built
    assert built["solid_volume"] == 1 and built["solid_volume_none"] == 0
    assert image.pixels[..., :3].max() > 0
