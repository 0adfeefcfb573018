"""What a reflection costs (05_environment): each mirror scene's frame against the same scene without its
reflections (the mirrors keep their plain material), as shipped (the capture cached: a steady frame only looks up
the environment) and with the capture redone every frame (six faces at the scene's cube size, as when the scene
moves: here a light's intensity changes by 1e-9 a frame, so the capture's content key changes and the picture
does not). Ratios of neighbouring frames (timing.paired)."""

from __future__ import annotations

import dataclasses
import itertools
from pathlib import Path

from framework.bench import timing
from framework.scene import load_scene
from framework.scene.schema import Scene

SCENES = Path(__file__).resolve().parents[3] / "scenes" / "05_environment"
CASES = ("mirror_sphere", "mirror_teapot")


def without_reflections(scene: Scene) -> Scene:
    objects = tuple(dataclasses.replace(o, material=dataclasses.replace(o.material, reflection=None))
                    for o in scene.objects)
    return dataclasses.replace(scene, objects=objects)


def _moving(scene: Scene):
    """Scenes whose first light's intensity differs by 1e-9 each time: every one needs a capture of its own."""
    light = scene.lights[0]
    for k in itertools.count(1):
        yield dataclasses.replace(scene, lights=(dataclasses.replace(light, intensity=light.intensity + 1e-9 * k),
                                                 *scene.lights[1:]))


def measure_case(context, name: str, size: tuple[int, int], runs: int) -> dict:
    from framework.hooks import resolver
    from framework.renderer import Renderer

    shipped = dataclasses.replace(load_scene(SCENES / f"{name}.toml"), size=size)
    bare = without_reflections(shipped)
    moving = _moving(shipped)
    renderers = [Renderer(context, resolver(solution=True)) for _ in range(3)]
    variants = {"reflection, capture cached": lambda: renderers[1].render(shipped),
                "reflection, capture every frame": lambda: renderers[2].render(next(moving))}
    base_s, ratio = timing.paired(lambda: renderers[0].render(bare), variants, context.gl.finish, runs)
    sizes = sorted({o.material.reflection.size for o in shipped.objects if o.material.reflection})
    lookups = sorted({o.material.reflection.lookup for o in shipped.objects if o.material.reflection})
    return {"name": name, "cube": sizes, "lookups": lookups, "bare_ms": round(base_s * 1e3, 3),
            "rows": [{"frame": k, "ratio": round(r.median, 3), "spread": round(r.spread, 3),
                      "ci": [round(r.low, 3), round(r.high, 3)], "pairs": r.pairs} for k, r in ratio.items()]}


def measure(context, size: tuple[int, int], runs: int, names: tuple[str, ...] = CASES) -> list[dict]:
    return [measure_case(context, name, size, runs) for name in names]


def table(rows: list[dict]) -> str:
    out = ["Frame time as a ratio to the same scene without its reflections (± half the interquartile range of "
           "neighbouring pairs).", "", "| scene | cube faces | lookup | ms without | capture cached | capture every frame |",
           "|---|---|---|---:|---:|---:|"]
    for c in rows:
        r = {row["frame"]: row for row in c["rows"]}
        cached, every = r["reflection, capture cached"], r["reflection, capture every frame"]
        out.append(f"| {c['name']} | 6 × {', '.join(f'{s}²' for s in c['cube'])} | {', '.join(c['lookups'])} | "
                   f"{c['bare_ms']:.2f} | {cached['ratio']:.2f} ±{cached['spread']:.2f} | "
                   f"{every['ratio']:.2f} ±{every['spread']:.2f} |")
    return "\n".join(out)


# --- the section `texgl bench` finds here (framework/bench/sections.py) ---------------------------------------
SECTION = "environment"


def run(context, quick: bool, size: tuple[int, int], runs: int, ss: int) -> list[dict]:
    return measure(context, size, runs, CASES[:1] if quick else CASES)


def markdown(rows: list[dict]) -> str:
    return f"### What a reflection costs (05_environment)\n\n{table(rows)}" if rows else ""
