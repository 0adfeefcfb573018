"""The filters alone, each over every pixel of one full-screen pass on llvmpipe: GL's own (GL_LINEAR, trilinear
at an explicit λ, trilinear with automatic λ) against the solutions' hooks (02's sample_bilinear, 03's
sample_trilinear) and the pieces they are made of (four texelFetch with no wrap; two textureLod): the wall time
of `--draws` passes and a `finish()`, interleaved round by round (order reversed every other round), medians; the
ratio to GL_LINEAR in the same round is what compares across machines. Prints the load average beside it.
(GL timer queries, `ctx.query(time=True)`, do answer on llvmpipe, but time only part of the work there: 0.06 ms
for GL_LINEAR's 512² pass, 20 ms for another's, in steps of ~4 ms: not a measure of the fragment work.)

    python benchmarks/bench_filters.py [--size 512] [--texture 256] [--rounds 15] [--draws 4] [--hooks DIR]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

import moderngl
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from framework.hooks import SOLUTIONS  # noqa: E402
from framework.platforms import create_context  # noqa: E402
from framework.shaders.compose import compose  # noqa: E402

PASS = Path(__file__).resolve().parent / "filter_pass.glsl"
# name → (hook file or None, the filter expression, mipmapped sampler)
FILTERS = {
    "GL_LINEAR": (None, "texture(u_tex, st)", False),
    "4 texelFetch, no wrap": (None, "(texelFetch(u_tex, ivec2(st * 256.0) & 255, 0) + texelFetch(u_tex, "
                              "(ivec2(st * 256.0) + ivec2(1, 0)) & 255, 0) + texelFetch(u_tex, (ivec2(st * 256.0) "
                              "+ ivec2(0, 1)) & 255, 0) + texelFetch(u_tex, (ivec2(st * 256.0) + 1) & 255, 0)) * 0.25",
                              False),
    # what 02's contract forgoes: GL's wrap and GL's texel choice (the hook's wrap argument would be ignored)
    "textureGather, 4 channels": (None, "mat4(textureGather(u_tex, st, 0), textureGather(u_tex, st, 1), "
                                  "textureGather(u_tex, st, 2), textureGather(u_tex, st, 3)) * vec4(0.25)", False),
    "sample_bilinear": ("02_reconstruction/reconstruction.glsl", "sample_bilinear(u_tex, st, WRAP_REPEAT)", False),
    "GL trilinear, textureLod": (None, "textureLod(u_tex, st, lambda)", True),
    "GL trilinear, texture()": (None, "texture(u_tex, st)", True),
    "2 textureLod": (None, "mix(textureLod(u_tex, st, floor(lambda)), textureLod(u_tex, st, floor(lambda) + 1.0), "
                     "fract(lambda))", "nearest"),
    "sample_trilinear": ("03_prefiltering/prefilter.glsl", "sample_trilinear(u_tex, st, lambda, WRAP_REPEAT)", "nearest"),
}


def program(gl, hooks: Path, hook: str | None, expression: str) -> moderngl.Program:
    pieces, search = ["hook_support.glsl"], {"bench/filter_pass.glsl": PASS}
    if hook is not None:
        if hook.startswith("03_"):
            pieces.append("prefilter_support.glsl")
        search["hooks/filter.glsl"] = hooks / hook
        pieces.append("hooks/filter.glsl")
    fragment = compose([*pieces, "bench/filter_pass.glsl"], defines={"TEXGL_FILTER": expression}, search=search)
    return gl.program(vertex_shader=compose(["fullscreen_vertex.glsl"]).text, fragment_shader=fragment.text)


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--size", type=int, default=512, help="the pass's width and height in pixels")
    ap.add_argument("--texture", type=int, default=256, help="the texture's size (a power of two)")
    ap.add_argument("--rounds", type=int, default=15)
    ap.add_argument("--draws", type=int, default=4, help="passes timed together in a round")
    ap.add_argument("--hooks", type=Path, default=SOLUTIONS, help="a folder with ASSIGNMENT/hook files")
    a = ap.parse_args()
    context = create_context()
    gl = context.gl
    rng = np.random.default_rng(1)
    pixels = rng.random((a.texture, a.texture, 4), dtype=np.float32)
    textures = {}
    for mip, filt in ((False, moderngl.LINEAR), (True, moderngl.LINEAR_MIPMAP_LINEAR),
                      ("nearest", moderngl.LINEAR_MIPMAP_NEAREST)):
        tex = gl.texture((a.texture, a.texture), 4, pixels.tobytes(), dtype="f4")
        if mip:
            tex.build_mipmaps()
        tex.filter = (filt, moderngl.LINEAR)
        textures[mip] = tex
    target = gl.framebuffer(color_attachments=[gl.texture((a.size, a.size), 4, dtype="f4")])
    target.use()
    gl.viewport = (0, 0, a.size, a.size)
    # scales: magnified (4 pixels a texel), about 1:1, minified (4 texels a pixel, λ = 2.3)
    scales = {"magnified": (0.25 / a.texture, 1.3), "1:1": (1.0 / a.texture, 0.3), "minified": (4.0 / a.texture, 2.3)}
    runs: dict[tuple[str, str], list[float]] = {}
    passes = {}
    for name, (hook, expression, mip) in FILTERS.items():
        prog = program(gl, a.hooks, hook, expression)
        passes[name] = (prog, gl.vertex_array(prog, []), textures[mip])
    for round_ in range(a.rounds + 2):  # two warm-up rounds (the first draw compiles)
        order = list(passes) if round_ % 2 else list(passes)[::-1]
        for scale_name, (scale, lam) in scales.items():
            for name in order:
                prog, vao, tex = passes[name]
                tex.use(0)
                prog["u_tex"].value = 0
                prog["u_scale"].value = (scale, scale)
                if "u_lambda" in prog:
                    prog["u_lambda"].value = lam
                gl.finish()
                t0 = time.perf_counter()
                for _ in range(a.draws):
                    vao.render(moderngl.TRIANGLES, vertices=3)
                gl.finish()
                if round_ >= 2:
                    runs.setdefault((scale_name, name), []).append((time.perf_counter() - t0) * 1e3 / a.draws)
    load = os.getloadavg()
    print(f"{context.backend}: {gl.info['GL_RENDERER']}, {a.size}² pass, {a.texture}² RGBA32F texture, "
          f"median of {a.rounds} interleaved rounds of {a.draws} passes; load average {load[0]:.2f} {load[1]:.2f} "
          f"{load[2]:.2f} on {os.cpu_count()} cores")
    print(f"\n| filter | " + " | ".join(f"{s} ms (× GL_LINEAR)" for s in scales) + " |")
    print("|---|" + "---|" * len(scales))
    for name in FILTERS:
        cells = []
        for s in scales:
            ratios = [t / b for t, b in zip(runs[(s, name)], runs[(s, "GL_LINEAR")])]
            cells.append(f"{statistics.median(runs[(s, name)]):.2f} ({statistics.median(ratios):.2f}×)")
        print(f"| {name} | " + " | ".join(cells) + " |")
    context.release()
    return 0


if __name__ == "__main__":
    sys.exit(main())
