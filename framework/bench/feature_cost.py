"""What a feature costs. Unused: each bench scene as shipped against the same plan (framework/plan/) with one
feature it does not use switched on, and the image checked unchanged; the ratio should be 1, and the shipped plan
against itself (two renderers, same plan) shows what a ratio of no cost at all reads as. Used: the scene with one feature switched on
that changes the image (lighting, a LOD bias, seamless derivatives), as a ratio to the shipped scene.

A feature unit (framework/features/) adds its own entries: to UNUSED a toggle that switches it on in a plan without
changing the image (its pieces linked, its resource built, its pass run unread), to USED a scene change that uses
it. `verdict` is what the tables print, read off each ratio's bootstrap interval: the unused features (and the
shipped plan against itself) get pairs in batches until their interval is within ±5 % or a cap is reached
(`stopping`), so "within noise" means a cost under about 5 %, and a ratio the cap left wider says unresolved."""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from framework.bench import timing
from framework.bench.cases import CASES, SCENES, Case, load
from framework.features.bump.unit import BUMP_HOOKS
from framework.features.solid.unit import SOLID_HOOKS
from framework.features.environment import ENVIRONMENT_HOOKS
from framework.features.texture import MAPPING_HOOKS, PREFILTER_HOOKS, RECONSTRUCTION_HOOKS
from framework.features import plan_scene
from framework.plan import RenderPlan
from framework.scene.schema import LOD_FILTERS, PREFILTERED, Bump, Scene


def _mipmaps(plan: RenderPlan) -> RenderPlan | None:
    """A mip pyramid built for every texture GL samples without one."""
    textures = tuple(dataclasses.replace(t, mipmaps=True) if not t.mipmaps and not t.prefiltered else t
                     for t in plan.textures)
    return dataclasses.replace(plan, textures=textures) if textures != plan.textures else None


def _lod_bias_variant(plan: RenderPlan) -> RenderPlan | None:
    """The LOD-bias shader variant (its uniform left at 0) for every GL-sampled program without it."""
    programs = tuple(dataclasses.replace(p, defines=tuple(sorted((*p.defines, ("TEXGL_LOD_BIAS", "1")))))
                     if "sample_gl.glsl" in p.pieces and ("TEXGL_LOD_BIAS", "1") not in p.defines else p
                     for p in plan.programs)
    return dataclasses.replace(plan, programs=programs) if programs != plan.programs else None


def _linked(hook: str) -> Callable[[RenderPlan], RenderPlan | None]:
    """The hook file compiled into every program that does not include it, and never called."""
    piece = f"hooks/{Path(hook).name}"

    def toggle(plan: RenderPlan) -> RenderPlan | None:
        programs = tuple(p if hook in p.hooks else dataclasses.replace(
            p, pieces=(*p.pieces[:-1], piece, p.pieces[-1]), hooks=(*p.hooks, hook)) for p in plan.programs)
        return dataclasses.replace(plan, programs=programs) if programs != plan.programs else None
    return toggle


def _tangents(plan: RenderPlan) -> RenderPlan | None:
    """Every mesh with its tangent attribute uploaded and read by the vertex stage (TEXGL_TANGENTS), unused."""
    if all("tangents" in m.attributes for m in plan.meshes):
        return None
    meshes = tuple(dataclasses.replace(m, attributes=tuple(sorted({*m.attributes, "tangents"}))) for m in plan.meshes)
    programs = tuple(dataclasses.replace(p, defines=tuple(sorted({*p.defines, ("TEXGL_TANGENTS", "1")})))
                     for p in plan.programs)
    return dataclasses.replace(plan, meshes=meshes, programs=programs)


UNUSED: dict[str, Callable[[RenderPlan], RenderPlan | None]] = {
    "mip pyramid built": _mipmaps,
    "LOD-bias variant": _lod_bias_variant,
    "01 hooks linked": _linked(MAPPING_HOOKS),
    "02 hooks linked": _linked(RECONSTRUCTION_HOOKS),
    "03 hooks linked": _linked(PREFILTER_HOOKS),
    "tangent attribute": _tangents,
    "04 hooks linked": _linked(BUMP_HOOKS),
    "07 hooks linked": _linked(SOLID_HOOKS),
    "05 hooks linked": _linked(ENVIRONMENT_HOOKS),
}


def _textures(scene: Scene, **changes) -> Scene:
    objects = tuple(dataclasses.replace(o, material=dataclasses.replace(
        o.material, texture=dataclasses.replace(o.material.texture, **changes) if o.material.texture else None))
        for o in scene.objects)
    return dataclasses.replace(scene, objects=objects)


def _shading(shading: str) -> Callable[[Scene], Scene | None]:
    def change(scene: Scene) -> Scene | None:
        if all(o.material.shading == shading for o in scene.objects):
            return None
        objects = tuple(dataclasses.replace(o, material=dataclasses.replace(o.material, shading=shading))
                        for o in scene.objects)
        return dataclasses.replace(scene, objects=objects)
    return change


def _bumped(derivatives: str) -> Callable[[Scene], Scene | None]:
    """A bump map (the procedure bumps) on every object that has none."""
    def change(scene: Scene) -> Scene | None:
        if all(o.material.bump is not None for o in scene.objects):
            return None
        bump = Bump(procedural="bumps", params=(("count", 8), ("size", 256)), scale=0.02, derivatives=derivatives)
        objects = tuple(o if o.material.bump else dataclasses.replace(o, material=dataclasses.replace(o.material, bump=bump))
                        for o in scene.objects)
        return dataclasses.replace(scene, objects=objects)
    return change


def _filters(scene: Scene) -> set[str]:
    return {o.material.texture.filter for o in scene.objects if o.material.texture}


USED: dict[str, Callable[[Scene], Scene | None]] = {
    "unlit": _shading("unlit"),
    "Lambert lighting": _shading("lambert"),
    "Phong lighting": _shading("phong"),
    "LOD bias 1": lambda s: _textures(s, lod_bias=1.0) if _filters(s) <= set(LOD_FILTERS) else None,
    "seamless derivatives": lambda s: _textures(s, derivatives="tarini") if _filters(s) <= set(PREFILTERED) else None,
    "bump map (precomputed)": _bumped("precomputed"),
    "bump map (on the fly)": _bumped("on_the_fly"),
}


PAIRS_PER_RUN = 3  # the first pairs per method run: the ratios are small, the noise is what limits them
HALF_WIDTH = 0.05  # an unused feature's ratio is settled when its interval is within ±5 % of its median
# Pairs added to an unsettled ratio at a time, the most pairs it gets, and the cap on one scene's timing (s): the
# full bench's and --quick's (whose 60 s budget leaves the features section about 10 s)
FULL_STOP = {"batch": 9, "max_pairs": 108, "max_seconds": 20.0}
QUICK_STOP = {"batch": 6, "max_pairs": 30, "max_seconds": 4.0}
AGAIN = "as shipped, again"  # the shipped plan against itself: what no feature at all reads as


def stopping(runs: int, quick: bool) -> timing.Stopping:
    return timing.Stopping(PAIRS_PER_RUN * runs, half_width=HALF_WIDTH, **(QUICK_STOP if quick else FULL_STOP))


def verdict(row: dict, half_width: float = HALF_WIDTH) -> str:
    """What a ratio's 95 % interval [low, high] tells: "above" 1 or "below" 1 (the interval excludes it: a cost
    or a saving the pairs resolve, however wide), "within_noise" (1 inside an interval within ±half_width of the
    median: any cost is under about that), else "unresolved" (1 inside a wider interval: the pairs cannot say)."""
    low, high = row["ci"]
    if low > 1.0:
        return "above"
    if high < 1.0:
        return "below"
    return "within_noise" if max(high - row["ratio"], row["ratio"] - low) <= half_width * row["ratio"] else "unresolved"


def feature_cases() -> tuple[Case, ...]:
    """The bench scenes, then every other shipped scene of scenes/."""
    known = {c.path for c in CASES}
    return CASES + tuple(Case(p.stem, p) for p in sorted(SCENES.glob("*.toml")) if p not in known)


def measure_case(context, case: Case, size: tuple[int, int], runs: int, quick: bool = False) -> dict:
    from framework.hooks import resolver
    from framework.renderer import Renderer

    shipped = load(case, size)
    plan = plan_scene(shipped)
    unused = {name: variant for name, toggle in UNUSED.items() if (variant := toggle(plan)) is not None}
    used = {name: scene for name, change in USED.items() if (scene := change(shipped)) is not None}
    frames = {AGAIN: (shipped, plan), **{k: (shipped, v) for k, v in unused.items()},
              **{k: (s, plan_scene(s)) for k, s in used.items()}}
    base = Renderer(context, resolver(solution=True))
    renderers = {k: Renderer(context, resolver(solution=True)) for k in frames}
    reference = base.render(shipped, plan).pixels
    same = {k: bool(np.array_equal(renderers[k].render(*frames[k]).pixels, reference)) for k in unused}
    stop = stopping(runs, quick)
    t0 = time.perf_counter()
    base_s, ratio = timing.paired(lambda: base.render(shipped, plan),
                                  {k: (lambda k=k: renderers[k].render(*frames[k])) for k in frames},
                                  context.gl.finish, stop, settle={AGAIN, *unused})

    def row(k: str) -> dict:
        r = ratio[k]
        return {"feature": k, "ratio": round(r.median, 3), "spread": round(r.spread, 3),
                "ci": [round(r.low, 3), round(r.high, 3)], "pairs": r.pairs}

    return {"name": case.name, "shipped_ms": round(base_s * 1e3, 3), "features": list(plan.features),
            "seconds": round(time.perf_counter() - t0, 1), "again": row(AGAIN),
            "stopping": dataclasses.asdict(stop),
            "unused": [{**row(k), "same_image": same[k]} for k in unused],
            "used": [row(k) for k in used]}
