"""Cost of the 02_reconstruction solution hooks against GL's own sampler:
`python benchmarks/bench_reconstruction.py [--runs N] [--size WxH] [--json] [--hooks DIR]`.

One full-screen plane (orthographic, 512² by default), a 36 × 24 texture magnified ~14×, unlit; per filter a
warmed-up Renderer, then rounds in which every filter renders one frame in turn (interleaved, so a slow
moment of a noisy machine hits them all alike); each time is one render with its readback and `gl.finish()`.
Reported: the median per filter, and its ratio to GL's own bilinear (gl_linear) from the same run. The goal
for the hooks is ≤ 1.2× gl_linear. Ratios are what compare across machines; the milliseconds are this one's.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))  # run from a checkout without installing

from framework.scene.presets import UNLIT_PLANE, full_frame  # noqa: E402 (after the path)

FILTERS = ("gl_linear", "bilinear", "hermite", "gl_nearest", "nearest")
SCENE = full_frame(background=(0.0, 0.0, 0.0)) + UNLIT_PLANE + """[objects.material.texture]
image = "textures/chelsea_36x24.png"
filter = "{filter}"
"""


def run(runs: int = 15, size: tuple[int, int] = (512, 512), hooks: Path | None = None,
        backend: str | None = None, warmup: int = 3) -> dict:
    from framework.hooks import resolver
    from framework.platforms import create_context
    from framework.renderer import Renderer
    from framework.scene.load import parse_scene

    context = create_context(backend)
    gl = context.gl
    try:
        where = ROOT / "scenes" / "02_reconstruction" / "bench.toml"  # textures resolve against this folder
        scenes = {f: dataclasses.replace(parse_scene(SCENE.format(filter=f), where), size=size) for f in FILTERS}
        renderers = {f: Renderer(context, resolver(hooks, solution=hooks is None)) for f in FILTERS}
        for f in FILTERS:
            for _ in range(warmup):
                renderers[f].render(scenes[f])
        times: dict[str, list[float]] = {f: [] for f in FILTERS}
        for r in range(runs):
            order = FILTERS if r % 2 == 0 else FILTERS[::-1]
            for f in order:
                gl.finish()
                t0 = time.perf_counter()
                renderers[f].render(scenes[f])
                gl.finish()
                times[f].append(time.perf_counter() - t0)
        base = statistics.median(times["gl_linear"])
        rows = {f: {"median_ms": round(statistics.median(t) * 1e3, 3), "min_ms": round(min(t) * 1e3, 3),
                    "ratio_to_gl_linear": round(statistics.median(t) / base, 3)} for f, t in times.items()}
        return {"backend": context.backend, "renderer": gl.info["GL_RENDERER"], "size": list(size), "runs": runs,
                "hooks": str(hooks) if hooks else "solutions", "filters": rows}
    finally:
        context.release()


def markdown(result: dict) -> str:
    w, h = result["size"]
    lines = [f"{result['backend']} ({result['renderer']}), {w}×{h}, median of {result['runs']} interleaved "
             f"frames, hooks: {result['hooks']}", "", "| filter | frame (ms) | min (ms) | × gl_linear |",
             "|---|---:|---:|---:|"]
    for name, row in result["filters"].items():
        lines.append(f"| {name} | {row['median_ms']:.2f} | {row['min_ms']:.2f} | {row['ratio_to_gl_linear']:.2f} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    from framework.errors import TexglError
    from framework.scene.load import parse_size

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=15, help="interleaved frames per filter (at least 9)")
    parser.add_argument("--size", default="512x512", metavar="WxH")
    parser.add_argument("--hooks", type=Path, help="time the hook files in this folder instead of solutions/")
    parser.add_argument("--backend", choices=("auto", "egl", "osmesa"))
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    try:
        if args.runs < 9:
            raise TexglError(f"{args.runs}: at least 9 frames per filter", where="--runs")
        result = run(args.runs, parse_size(args.size), args.hooks, args.backend)
    except TexglError as error:
        print(f"bench_reconstruction: error: {error}", file=sys.stderr)
        return 2
    print(json.dumps(result, indent=2) if args.json else markdown(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
