"""07_solid in `texgl bench`: every solid filter is a method, and the case scenes are solid scenes the swap reaches."""

from __future__ import annotations

from autograder.assignments.solid import bench as solid
from framework.scene import load_scene
from framework.scene.schema import SOLID_FILTERS


def test_every_solid_filter_is_a_bench_method():
    assert {m.filter for m in solid.SOLID_METHODS} == set(SOLID_FILTERS)
    assert solid.BASE in {m.name for m in solid.SOLID_METHODS}
    assert set(solid.QUICK_SOLID) <= {m.name for m in solid.SOLID_METHODS}


def test_the_filter_swap_reaches_every_solid_material():
    for case in solid.SOLID_CASES:
        scene = load_scene(case.path)
        assert any(o.material.solid for o in scene.objects), case.name
        for method in solid.SOLID_METHODS:
            swapped = solid.with_solid_filter(scene, method, (64, 32))
            assert swapped.size == (64, 32)
            assert all((o.material.solid.filter, o.material.solid.samples) == (method.filter, method.samples)
                       for o in swapped.objects if o.material.solid)
