"""Run time against error on the grazing checkerboard plane (scenes/03_prefiltering/plane_trilinear.toml), 512²:
point sampling, 03's nearest-mip, trilinear, RIP map and summed-area table (the solutions' hooks), and GL's own
trilinear and 16× anisotropic, against a supersampled ground truth: the same plane bilinear-sampled (GL_LINEAR)
at `--ss`× the resolution per axis and box-filtered down (ss² samples a pixel; the table also gives the
ground truth's own convergence, ss against ss/2).

    python benchmarks/bench_prefiltering.py [--runs 9] [--ss 16] [--json]

Time: the median steady frame (render + readback, after warm-up; first frames build the prefiltered textures).
Error: over all pixels, linear RGB, RMS and mean |error|, and in 8-bit sRGB steps for reading. Benchmarks
measure; tests never assert timings.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import statistics
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from framework.bench import frame_times  # noqa: E402
from framework.hooks import resolver  # noqa: E402
from framework.renderer import Renderer  # noqa: E402
from framework.scene import load_scene  # noqa: E402

SCENE = ROOT / "scenes" / "03_prefiltering" / "plane_trilinear.toml"
METHODS = [("point (gl_nearest)", "gl_nearest"), ("nearest-mip (03)", "mip_nearest"), ("trilinear (03)", "trilinear"),
           ("RIP map (03)", "rip"), ("SAT (03)", "sat"), ("GL trilinear", "gl_trilinear"),
           ("GL 16× anisotropic", "gl_anisotropic")]


def with_filter(scene, filter_: str, size: tuple[int, int]):
    objects = []
    for obj in scene.objects:
        tex = dataclasses.replace(obj.material.texture, filter=filter_, anisotropy=16.0)
        objects.append(dataclasses.replace(obj, material=dataclasses.replace(obj.material, texture=tex)))
    return dataclasses.replace(scene, objects=tuple(objects), size=size)


def downsample(img: np.ndarray, k: int) -> np.ndarray:
    h, w = img.shape[0] // k, img.shape[1] // k
    return img.reshape(h, k, w, k, -1).mean(axis=(1, 3))


def ground_truth(renderer, scene, size, ss: int) -> tuple[np.ndarray, float, np.ndarray]:
    """The ss²-sample truth, its RMS against the (ss/2)² subset, and the rows where it has converged (row RMS
    against the subset under 1/255, and no sky in the row: near the horizon the checker's frequency grows without bound, and no
    regular grid converges there)."""
    big = renderer.render(with_filter(scene, "gl_linear", (size[0] * ss, size[1] * ss))).pixels[..., :3]
    truth = downsample(big, ss)
    half = downsample(big[::2, ::2], ss // 2) if ss >= 4 else truth  # ss/2 per axis: every other sample
    del big
    rows = np.sqrt(np.mean((truth - half) ** 2, axis=(1, 2))) < 1 / 255
    rows &= (np.abs(truth - np.asarray(scene.background, np.float32)).max(axis=2) > 1e-4).all(axis=1)  # no sky
    return truth, float(np.sqrt(np.mean((truth - half) ** 2))), rows


def time_frames(renderer, scene, runs: int) -> tuple[float, float, np.ndarray]:
    """(first frame ms, median steady frame ms, the first frame's RGB)."""
    first, steady, image = frame_times(renderer, scene, runs, warmup=1)
    return first * 1000, statistics.median(steady) * 1000, image.pixels[..., :3]


def run(runs: int = 9, ss: int = 16, size=(512, 512)) -> dict:
    from framework.platforms import create_context

    context = create_context()
    try:
        scene = load_scene(SCENE)
        renderer = Renderer(context, resolver(solution=True))
        truth, gt_rms, converged = ground_truth(renderer, scene, size, ss)
        rows = []
        for label, f in METHODS:
            first, steady, img = time_frames(Renderer(context, resolver(solution=True)), with_filter(scene, f, size), runs)
            err = img - truth
            rows.append({"method": label, "filter": f, "first_ms": round(first, 1), "frame_ms": round(steady, 2),
                         "rms": float(np.sqrt(np.mean(err ** 2))), "mean_abs": float(np.mean(np.abs(err))),
                         "max_abs": float(np.abs(err).max()),
                         "rms_converged": float(np.sqrt(np.mean(err[converged] ** 2))),
                         "mean_abs_converged": float(np.mean(np.abs(err[converged])))})
        return {"renderer": context.gl.info["GL_RENDERER"], "size": list(size), "supersampling": ss,
                "ground_truth_rms_vs_half": gt_rms, "converged_rows": int(converged.sum()), "runs": runs, "rows": rows}
    finally:
        context.release()


def markdown(result: dict) -> str:
    lines = [f"Grazing checkerboard plane, {result['size'][0]}×{result['size'][1]}, {result['renderer']}; ground truth "
             f"{result['supersampling']}×{result['supersampling']} bilinear samples a pixel (its RMS against "
             f"{result['supersampling'] // 2}² samples: {result['ground_truth_rms_vs_half']:.4f}; converged, row RMS < "
             f"1/255, on {result['converged_rows']} of the plane's rows); median of {result['runs']} frames.", "",
             "| method | frame (ms) | first frame (ms) | RMS, converged rows | mean abs, converged rows | RMS, all | "
             "mean abs, all |",
             "|---|---|---|---|---|---|---|"]
    for r in result["rows"]:
        lines.append(f"| {r['method']} | {r['frame_ms']:.2f} | {r['first_ms']:.0f} | {r['rms_converged']:.4f} | "
                     f"{r['mean_abs_converged']:.4f} | {r['rms']:.4f} | {r['mean_abs']:.4f} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=9)
    parser.add_argument("--ss", type=int, default=16, help="ground truth: samples per pixel per axis (default 16)")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    result = run(args.runs, args.ss)
    print(json.dumps(result, indent=2) if args.json else markdown(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
