"""Run time of each shipped scene (`python benchmarks/bench_scenes.py`).

Per scene, at one size (512² by default): the first frame with a fresh Renderer (shader compiles, texture
reads, mip pyramids: everything built), then the steady frame (median of N renders after warm-up; a render
reads back its pixels, which already waits for the GPU, and `gl.finish()` is called too), and the steady time
as a ratio to a bare quad (an unlit, untextured plane filling the frame) rendered in the same run. Ratios
are what to compare across machines; the milliseconds belong to this machine. The context's start time is
the median over several fresh contexts. Benchmarks measure; tests never assert timings.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import statistics
import time
from pathlib import Path

from framework.bench.timing import frame_times
from framework.scene import load_scene
from framework.scene.load import parse_scene
from framework.scene.presets import UNLIT_PLANE, full_frame

SCENES = Path(__file__).resolve().parents[2] / "scenes"

BARE_QUAD = full_frame(background=(0.0, 0.0, 0.0)) + UNLIT_PLANE


def _ms(seconds: float) -> float:
    return round(seconds * 1000, 3)


def context_start(backend: str | None, fresh: int) -> list[float]:
    from framework.platforms import create_context

    times = []
    for _ in range(fresh):
        t0 = time.perf_counter()
        ctx = create_context(backend)
        ctx.gl.finish()
        times.append(time.perf_counter() - t0)
        ctx.release()
    return times


def time_scene(context, scene, runs: int, warmup: int = 2) -> dict:
    from framework.renderer import Renderer

    renderer = Renderer(context)  # fresh: its first frame compiles and builds everything
    first, steady, _ = frame_times(renderer, scene, runs, warmup)
    return {"first_ms": _ms(first), "steady_ms": _ms(statistics.median(steady)),
            "steady_min_ms": _ms(min(steady)), "built": dict(sorted(renderer.resources.built.items()))}


def run(runs: int = 9, size: tuple[int, int] = (512, 512), backend: str | None = None, fresh_contexts: int = 5,
        scenes: list[Path] | None = None) -> dict:
    from framework.platforms import create_context

    starts = context_start(backend, fresh_contexts)
    context = create_context(backend)
    try:
        bare = parse_scene(BARE_QUAD, SCENES / "bare_quad.toml")
        rows = {"bare quad": time_scene(context, dataclasses.replace(bare, size=size), runs)}
        for path in scenes or sorted(SCENES.glob("*.toml")):
            scene = dataclasses.replace(load_scene(path), size=size)
            rows[path.stem] = time_scene(context, scene, runs)
        base = rows["bare quad"]["steady_ms"]
        for row in rows.values():
            row["ratio"] = round(row["steady_ms"] / base, 2) if base > 0 else None
        return {"backend": context.backend, "renderer": context.gl.info["GL_RENDERER"], "size": list(size),
                "runs": runs, "context_start_ms": _ms(statistics.median(starts)),
                "context_start_all_ms": [_ms(t) for t in starts], "scenes": rows}
    finally:
        context.release()


def markdown(result: dict) -> str:
    w, h = result["size"]
    lines = [f"{result['backend']} ({result['renderer']}), {w}×{h}, median of {result['runs']} steady frames; "
             f"context start {result['context_start_ms']:.1f} ms (median of {len(result['context_start_all_ms'])})",
             "", "| scene | first frame (ms) | steady frame (ms) | × bare quad |", "|---|---:|---:|---:|"]
    for name, row in result["scenes"].items():
        lines.append(f"| {name} | {row['first_ms']:.1f} | {row['steady_ms']:.2f} | {row['ratio']:.2f} |")
    return "\n".join(lines)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--runs", type=int, default=9, help="steady frames per scene (at least 7; default 9)")
    parser.add_argument("--size", default="512x512", metavar="WxH", help="render size (default 512x512)")
    parser.add_argument("--contexts", type=int, default=5, help="fresh contexts timed for the start time")
    parser.add_argument("--json", action="store_true", help="print JSON instead of a markdown table")
    parser.add_argument("scenes", nargs="*", help="scene files (default: every scene in scenes/)")


def main(args: argparse.Namespace, backend: str | None = None) -> int:
    from framework.errors import TexglError
    from framework.scene.load import parse_size

    if args.runs < 7:
        raise TexglError(f"{args.runs}: at least 7 steady frames make a median worth reading", where="--runs")
    if args.contexts < 1:
        raise TexglError(f"{args.contexts}: at least 1", where="--contexts")
    result = run(args.runs, parse_size(args.size), backend, args.contexts,
                 [Path(s) for s in args.scenes] or None)
    print(json.dumps(result, indent=2) if args.json else markdown(result))
    return 0
