"""06_antialiasing's pass runners: the accumulation (one pass per sample position, each the scene's draws through a
sub-pixel-offset projection, into its block of the sample store), adaptive supersampling (more passes only where the
student's adaptive_level subdivides, masked by depth), the resolve (the student's resolve_pixel, one fullscreen
pass) and GL's MSAA. Each counts the samples it shaded in `frame.counters["samples shaded"]`."""

from __future__ import annotations

from typing import TYPE_CHECKING

import moderngl
import numpy as np

from framework.features.antialiasing import sampling
from framework.features.antialiasing.store import StoreLayout, header_rows, layout_for
from framework.passes import register

if TYPE_CHECKING:
    from framework.passes.frame import Frame
    from framework.plan.types import PassPlan

RGB = (True, True, True, False)  # the scene's passes write colour; the store's alpha says which grid it is


def _uniforms(program, **values) -> None:
    """Set the uniforms the program uses (a stub's program may have optimised some away)."""
    from framework.passes.frame import set_uniform

    for name, value in values.items():
        set_uniform(program, name, value)


def _store(frame: Frame, layout: StoreLayout, positions: np.ndarray):
    """The store's framebuffer (float32 texture + depth) for this layout, cleared, its header written."""
    gl = frame.gl

    def make():
        tex = gl.texture(layout.size, 4, dtype="f4")
        tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
        return gl.framebuffer(color_attachments=[tex], depth_attachment=gl.depth_renderbuffer(layout.size))

    fbo = frame.resources.cached(("aa_store", layout), make)
    fbo.color_mask = (True, True, True, True)
    fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
    w, _ = layout.size
    fbo.color_attachments[0].write(header_rows(layout, positions).tobytes(), viewport=(0, 0, w, 1 + layout.grids))
    frame.targets["aa_store"] = fbo
    frame.targets["aa_layout"] = layout
    return fbo


def _shade(frame: Frame, fbo, layout: StoreLayout, k: int, offset, grid: int | None) -> None:
    """Sample k at `offset` in the pixel, into its block: of every pixel, its block cleared to the background with
    alpha 1 + grid first; or, grid None, of the pixels a mask prepared (`_masked`)."""
    x, y, w, h = layout.block(k)
    camera = frame.scene.camera
    if grid is not None:
        fbo.color_mask = (True, True, True, True)
        fbo.clear(*frame.scene.background, 1.0 + grid, depth=1.0, viewport=(x, y, w, h))
    fbo.color_mask = RGB
    frame.draw(frame.plan.draws, fbo, (x, y, w, h), sampling.offset_projection(camera, (w, h), offset), camera.eye,
               clear=False)
    fbo.color_mask = (True, True, True, True)


def _todo(frame: Frame) -> None:
    """A pattern hook is a stub: no samples; the resolve paints the frame magenta, as a stub hook renders."""
    frame.targets["aa_todo"] = True


def _masked(frame: Frame, fbo, layout: StoreLayout, k: int, offset, mask, value: int, fill, vao) -> None:
    """Sample k, at `offset`, of the pixels whose `mask` texel (bound on unit 1) is `value` only: their block texels
    get the background and grid `value` at the far depth (fill.glsl), the others depth 0, so the scene's fragments
    there fail the depth test before they are shaded."""
    gl = frame.gl
    x, y, bw, bh = layout.block(k)
    fbo.color_mask = (False, False, False, False)
    fbo.clear(depth=0.0, viewport=(x, y, bw, bh))
    fbo.color_mask = (True, True, True, True)
    fbo.use()
    gl.viewport = (x, y, bw, bh)
    gl.enable(moderngl.DEPTH_TEST)
    gl.depth_func = "1"  # always: fill.glsl writes the far depth where the mask holds `value`
    mask.use(1)
    _uniforms(fill, u_levels=1, u_origin=(x, y), u_level=value, u_background=tuple(frame.scene.background))
    vao.render(moderngl.TRIANGLES, vertices=3)
    gl.depth_func = "<"
    _shade(frame, fbo, layout, k, offset, None)


def _tile_classes(frame: Frame, tile: int):
    """(W, H) float texture: each pixel's class in its tile × tile block, (y mod tile)·tile + (x mod tile)."""
    w, h = frame.size

    def make():
        y, x = np.mgrid[0:h, 0:w]
        tex = frame.gl.texture((w, h), 1, ((y % tile) * tile + x % tile).astype("f4").tobytes(), dtype="f4")
        tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
        return tex

    return frame.resources.cached(("aa_tile_classes", (w, h), tile), make)


@register("aa_accumulate")
def accumulate(frame: Frame, step: PassPlan) -> None:
    """One pass per sample (and per pixel class of a tile, each masked to its pixels): the store's block k holds
    sample k of every pixel, its alpha the class whose positions it took."""
    from framework.features.antialiasing.programs import fill_program

    aa = frame.plan.unit("antialiasing")
    try:
        patterns = sampling.pattern(frame.resources, aa)  # (tile², K, 2)
    except sampling.PatternTodo:
        return _todo(frame)
    classes, count = patterns.shape[:2]
    w, h = frame.size
    layout = layout_for(w, h, count, classes)
    fbo = _store(frame, layout, patterns)
    if classes == 1:
        for k, offset in enumerate(patterns[0]):
            _shade(frame, fbo, layout, k, offset, 0)
    else:
        fill = fill_program(frame)
        vao = frame.gl.vertex_array(fill, [])
        mask = _tile_classes(frame, aa.tile)
        for t in range(classes):
            for k, offset in enumerate(patterns[t]):
                _masked(frame, fbo, layout, k, offset, mask, t, fill, vao)
        vao.release()
    frame.counters["samples shaded"] += w * h * count
    frame.counters["aa passes"] += classes * count


def _spread(picked: np.ndarray, eligible: np.ndarray, spread: int) -> np.ndarray:
    """(H, W) bool: the `picked` pixels (those adaptive_level subdivides now) and the `eligible` ones (still at the
    level) within `spread` steps (left, right, down, up) of one: a regular grid can alias a texture coherently in a
    pixel and its neighbours (every sample of both agreeing), and such pixels border the ones whose samples do
    differ (8 neighbours instead of 4 cost 0.4 % more samples on the checker plane and caught nothing more)."""
    grown = picked.copy()
    for _ in range(spread):
        padded = np.pad(grown, 1)
        grown = np.logical_or.reduce([padded[1 + dy: padded.shape[0] - 1 + dy, 1 + dx: padded.shape[1] - 1 + dx]
                                      for dy, dx in ((0, 0), (-1, 0), (1, 0), (0, -1), (0, 1))])
    return picked | (grown & eligible)


@register("aa_adaptive")
def adaptive(frame: Frame, step: PassPlan) -> None:
    """Level `min` everywhere; then, level by level, the pixels adaptive_level subdivides get the next grid. With
    `recheck`, the pixels still at a level are decided again once their neighbours have finer samples (the border
    samples texgl_aa_grid_sample reads are then at other positions: a texture a regular grid saw in phase in a pixel
    and its neighbours shows there), until none more subdivides."""
    from framework.features.antialiasing.programs import decide_program, fill_program

    aa = frame.plan.unit("antialiasing")
    low, high = aa.levels
    w, h = frame.size
    try:
        grids = [sampling.grid(frame.resources, level) for level in range(high + 1)]
    except sampling.PatternTodo:
        return _todo(frame)
    layout = StoreLayout(w, h, 1 << high, high + 1)
    padded = np.zeros((high + 1, 4 ** high, 2))
    for level, g in enumerate(grids):
        padded[level, : len(g)] = g
    fbo = _store(frame, layout, padded)
    for k, offset in enumerate(grids[low]):
        _shade(frame, fbo, layout, k, offset, low)
    frame.counters["samples shaded"] += w * h * len(grids[low])
    frame.counters["aa passes"] += len(grids[low])
    gl = frame.gl
    levels = frame.resources.cached(("aa_levels", (w, h)), lambda: gl.framebuffer(
        color_attachments=[gl.texture((w, h), 1, dtype="f4")]))
    decide, fill = decide_program(frame), fill_program(frame)
    vao_decide, vao_fill = gl.vertex_array(decide, []), gl.vertex_array(fill, [])
    store = fbo.color_attachments[0]
    current = np.full((h, w), low)  # each pixel's level
    for level in range(low, high):
        total = 0
        while True:  # with recheck, until no pixel left at `level` differs from its neighbours' newer samples
            levels.use()
            gl.viewport = (0, 0, w, h)
            gl.disable(moderngl.DEPTH_TEST)
            store.use(0)
            _uniforms(decide, u_samples=0, u_level=level, u_max_level=high, u_threshold=aa.threshold)
            vao_decide.render(moderngl.TRIANGLES, vertices=3)
            chosen = np.frombuffer(levels.read(components=1, dtype="f4"), np.float32)
            if (chosen < 0).any():  # adaptive_level is a stub: no subdivision (the resolve shows it)
                break
            still = current == level
            new = _spread((np.rint(chosen).reshape(h, w) == level + 1) & still, still, aa.spread)
            levels.color_attachments[0].write(np.where(new, level + 1, -1).astype(np.float32).tobytes())
            refined = int(new.sum())
            if refined == 0:
                break
            current[new] = level + 1
            total += refined
            for k, offset in enumerate(grids[level + 1]):
                _masked(frame, fbo, layout, k, offset, levels.color_attachments[0], level + 1, fill, vao_fill)
            frame.counters["samples shaded"] += refined * len(grids[level + 1])
            frame.counters["aa passes"] += len(grids[level + 1])
            frame.counters[f"aa refining rounds at level {level}"] += 1
            if not aa.recheck:
                break
        frame.counters[f"aa pixels at level {level + 1}"] = total
        if total == 0:
            break
    vao_decide.release()
    vao_fill.release()


@register("aa_resolve")
def resolve(frame: Frame, step: PassPlan) -> None:
    from framework.features.antialiasing.programs import resolve_program
    from framework.passes.core import colour_target
    from framework.scene.schema import AA_FILTERS

    aa = frame.plan.unit("antialiasing")
    gl = frame.gl
    target = colour_target(frame)
    if frame.targets.get("aa_todo"):
        target.clear(1.0, 0.0, 1.0, 1.0)  # hook_support.glsl's TEXGL_SENTINEL
        return
    program = resolve_program(frame)
    target.use()
    w, h = frame.size
    gl.viewport = (0, 0, w, h)
    gl.disable(moderngl.DEPTH_TEST)
    frame.targets["aa_store"].color_attachments[0].use(0)
    _uniforms(program, u_samples=0, u_radius=aa.radius, u_filter=AA_FILTERS.index(aa.filter))
    vao = gl.vertex_array(program, [])
    vao.render(moderngl.TRIANGLES, vertices=3)
    vao.release()


@register("aa_msaa")
def msaa(frame: Frame, step: PassPlan) -> None:
    """GL's multisampling (the peer): the scene into a multisampled target, resolved by GL into the colour target."""
    from framework.errors import TexglError
    from framework.passes.core import colour_target

    gl = frame.gl
    samples = int(step.param("samples"))
    most = gl.info.get("GL_MAX_SAMPLES", 0)
    if samples > most:
        raise TexglError(f"{samples} samples: this context's multisampling goes to {most}", where="antialiasing.samples")
    w, h = frame.size
    fbo = frame.resources.cached(("aa_msaa", (w, h), samples), lambda: gl.framebuffer(
        color_attachments=[gl.renderbuffer((w, h), 4, samples=samples, dtype="f4")],
        depth_attachment=gl.depth_renderbuffer((w, h), samples=samples)))
    camera = frame.scene.camera
    frame.draw(frame.plan.draws, fbo, (0, 0, w, h), sampling.offset_projection(camera, (w, h), (0.5, 0.5)),
               camera.eye)
    gl.copy_framebuffer(colour_target(frame), fbo)
    frame.counters["samples shaded"] += w * h * samples  # coverage samples; MSAA shades once per pixel and primitive
