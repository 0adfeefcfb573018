"""07_solid's part of `texgl bench`: filtering a solid texture, the slides' open problem. Frequency clamping (the
solution's octave_limit), no filter, and supersampling (samples² unclamped points over the pixel's footprint) on
the solid bench scenes, against a ground truth of the unfiltered texture at ss² samples a pixel, box-filtered in
float64 (as framework/bench/truth.py does for the 2D filters): RMS, max, FLIP and median ms per frame."""

from __future__ import annotations

import dataclasses
import statistics
from dataclasses import dataclass
from pathlib import Path

from framework.bench import metrics, pareto, timing
from framework.bench.cases import SCENES, load
from framework.bench.truth import box_down
from framework.scene.schema import Scene


@dataclass(frozen=True)
class SolidMethod:
    name: str
    filter: str  # the scene schema's solid.filter
    samples: int = 1  # supersample: per axis

    @property
    def evaluations(self) -> int:
        """solid_texture calls per pixel."""
        return self.samples ** 2


UNFILTERED = SolidMethod("every octave (no filter)", "none")  # also what the ground truth samples
SOLID_METHODS = (UNFILTERED, SolidMethod("frequency clamping", "clamp"), SolidMethod("supersampling 2²", "supersample", 2),
                 SolidMethod("supersampling 4²", "supersample", 4))
QUICK_SOLID = ("every octave (no filter)", "frequency clamping", "supersampling 2²")
BASE = "frequency clamping"
# The solid cases render at half the bench's size: on llvmpipe a frame of 8-octave noise costs 10 to 100 times a
# texture lookup (150 ms at 512² unfiltered, 2.4 s supersampled 4²), and the truth at 8² samples a pixel more.
SCALE_DOWN = 2


@dataclass(frozen=True)
class SolidCase:
    name: str
    path: Path


SOLID_CASES = (SolidCase("grazing turbulence plane", SCENES / "07_solid" / "plane_turbulence.toml"),
               SolidCase("marble teapot", SCENES / "07_solid" / "marble_teapot.toml"))
QUICK_CASES = SOLID_CASES[:1]


def cases(quick: bool) -> tuple[SolidCase, ...]:
    return QUICK_CASES if quick else SOLID_CASES


def case_size(size: tuple[int, int]) -> tuple[int, int]:
    return max(1, size[0] // SCALE_DOWN), max(1, size[1] // SCALE_DOWN)


def with_solid_filter(scene: Scene, method: SolidMethod, size: tuple[int, int]) -> Scene:
    objects = tuple(dataclasses.replace(o, material=dataclasses.replace(o.material, solid=dataclasses.replace(
        o.material.solid, filter=method.filter, samples=method.samples))) if o.material.solid else o
        for o in scene.objects)
    return dataclasses.replace(scene, objects=objects, size=size)


def measure_case(context, case: SolidCase, size: tuple[int, int], runs: int, ss: int, quick: bool) -> dict:
    from framework.hooks import resolver
    from framework.renderer import Renderer

    methods = [m for m in SOLID_METHODS if not quick or m.name in QUICK_SOLID]
    shipped = load(case, size)
    big = Renderer(context, resolver(solution=True)).render(
        with_solid_filter(shipped, UNFILTERED, (size[0] * ss, size[1] * ss))).pixels[..., :3]
    truth = box_down(big, ss)
    scenes = {m.name: with_solid_filter(shipped, m, size) for m in methods}
    renderers = {m.name: Renderer(context, resolver(solution=True)) for m in methods}
    errors = {n: metrics.error(renderers[n].render(s).pixels[..., :3], truth) for n, s in scenes.items()}
    times = timing.interleaved({n: (lambda n=n: renderers[n].render(scenes[n])) for n in scenes}, context.gl.finish,
                               runs)
    rows = [{"method": m.name, "filter": m.filter, "evaluations": m.evaluations,
             "ms": round(statistics.median(times[m.name]) * 1e3, 3),
             "x_clamping": round(timing.round_ratio(times, m.name, BASE), 3), "rms": errors[m.name].rms,
             "max": errors[m.name].max, "flip": errors[m.name].flip} for m in methods]
    for row, on in zip(rows, pareto.front([(r["ms"], r["rms"]) for r in rows])):
        row["pareto"] = on
    return {"name": case.name, "scene": case.path.relative_to(SCENES.parent).as_posix(), "truth_ss": ss,
            "size": list(size), "methods": rows}


def table(cases: list[dict]) -> str:
    if not cases:
        return ""
    w, h = cases[0].get("size", (0, 0))
    out = [f"Solid textures (07_solid), at {w}×{h}: filtering against a ground truth of the unfiltered texture at "
           f"{cases[0]['truth_ss']}² samples a pixel, box-filtered. ★: on the Pareto front of (ms, RMS); × clamping: the "
           "median, over rounds, of the frame's time over frequency clamping's in the same round."]
    for case in cases:
        out += ["", f"**{case['name']}** (`{case['scene']}`)", "",
                "| method | RMS | max | FLIP | ms per frame | × clamping | solid_texture calls per pixel |",
                "|---|---:|---:|---:|---:|---:|---:|"]
        for r in sorted(case["methods"], key=lambda r: r["rms"]):
            flip = "–" if r["flip"] is None else f"{r['flip']:.3g}"
            out.append(f"| {r['method']}{' ★' if r['pareto'] else ''} | {r['rms']:.4f} | {r['max']:.3f} | {flip} | "
                       f"{r['ms']:.2f} | {r['x_clamping']:.2f} | {r['evaluations']} |")
    return "\n".join(out)


# --- the section `texgl bench` finds here (framework/bench/sections.py) ---------------------------------------
SECTION = "solid"


def run(context, quick: bool, size: tuple[int, int], runs: int, ss: int) -> list[dict]:
    return [measure_case(context, c, case_size(size), runs, ss, quick) for c in cases(quick)]


def markdown(rows: list[dict]) -> str:
    return f"### Filtering solid textures\n\n{table(rows)}" if rows else ""
