"""04_bump's bench rows: what a bump map costs a frame, and its two ways of differentiating the heights against
each other. On scenes/04_bump/plane_mortar.toml (the mortar's bevels at a grazing angle, magnified near and
minified far): the frame with `precomputed` (the solution's height_gradients, sampled once) and `on_the_fly`
(four height lookups a pixel), each as a ratio to the same scene without the bump map (timed in neighbouring
pairs), and each one's RMS and max error against the same scene with heights 8× finer (--quick: 4×), differenced on the fly
(a converged bump: finer texels, the same surface)."""

from __future__ import annotations

import dataclasses

import numpy as np

from framework.bench import timing
from framework.bench.cases import SCENES
from framework.scene import load_scene
from framework.scene.schema import Scene

SCENE = SCENES / "04_bump" / "plane_mortar.toml"
FINER = 8
QUICK_FINER = 4  # --quick: the 512² heights at 2048² (4096² took most of the section's 12 s)


def _bumps(scene: Scene, **changes) -> Scene:
    """Every bump table changed (bump=None: removed)."""
    def one(obj):
        bump = obj.material.bump
        if bump is not None:
            bump = None if changes.get("bump", True) is None else dataclasses.replace(bump, **changes)
        return dataclasses.replace(obj, material=dataclasses.replace(obj.material, bump=bump))
    return dataclasses.replace(scene, objects=tuple(one(o) for o in scene.objects))


def _finer(scene: Scene, finer: int) -> Scene:
    def params(bump):
        p = dict(bump.params)
        return tuple(sorted({**p, "size": p["size"] * finer}.items()))
    objects = []
    for obj in scene.objects:
        bump = obj.material.bump
        if bump is not None:
            bump = dataclasses.replace(bump, params=params(bump), derivatives="on_the_fly")
        objects.append(dataclasses.replace(obj, material=dataclasses.replace(obj.material, bump=bump)))
    return dataclasses.replace(scene, objects=tuple(objects))


def measure(context, size: tuple[int, int], runs: int, finer: int = FINER) -> dict:
    from framework.hooks import resolver
    from framework.renderer import Renderer

    shipped = dataclasses.replace(load_scene(SCENE), size=size)
    frames = {"precomputed": _bumps(shipped, derivatives="precomputed"),
              "on_the_fly": _bumps(shipped, derivatives="on_the_fly")}
    plain = _bumps(shipped, bump=None)
    renderers = {k: Renderer(context, resolver(solution=True)) for k in (*frames, "plain", "truth")}
    truth = renderers["truth"].render(_finer(shipped, finer)).pixels[..., :3].astype(np.float64)
    base_s, ratio = timing.paired(lambda: renderers["plain"].render(plain),
                                  {k: (lambda k=k: renderers[k].render(frames[k])) for k in frames},
                                  context.gl.finish, runs)
    rows = []
    for k, scene in frames.items():
        err = renderers[k].render(scene).pixels[..., :3] - truth
        rows.append({"derivatives": k, "ratio": round(ratio[k].median, 3), "spread": round(ratio[k].spread, 3),
                     "ms": round(base_s * ratio[k].median * 1e3, 3), "rms": float(np.sqrt(np.mean(err**2))),
                     "max": float(np.abs(err).max())})
    return {"scene": SCENE.relative_to(SCENES.parent).as_posix(), "plain_ms": round(base_s * 1e3, 3),
            "finer": finer, "rows": rows}


def table(result: dict) -> str:
    out = [f"**Bump map** (`{result['scene']}`; without it {result['plain_ms']:.2f} ms; error against the heights "
           f"{result['finer']}× finer, differenced on the fly)", "",
           "| derivatives | × without the bump | ms per frame | RMS | max |", "|---|---:|---:|---:|---:|"]
    for r in result["rows"]:
        out.append(f"| {r['derivatives']} | {r['ratio']:.2f} ±{r['spread']:.2f} | {r['ms']:.2f} | {r['rms']:.4f} | "
                   f"{r['max']:.3f} |")
    return "\n".join(out)


# --- the section `texgl bench` finds here (framework/bench/sections.py) ---------------------------------------
SECTION = "bump"


def run(context, quick: bool, size: tuple[int, int], runs: int, ss: int) -> dict:
    return measure(context, size, runs, QUICK_FINER if quick else FINER)


markdown = table
