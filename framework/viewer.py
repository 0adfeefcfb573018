"""`texgl view SCENE|NAME`: a glfw window showing a scene, rendered again whenever the scene, a texture or a hook
changes; for a public test's scene (NAME), also its reference image and the difference ×16, as DrawSVG's and
Scotty3D's viewers show theirs.

The window's context renders with the same `Renderer` as the headless path; the image is sRGB-encoded on the
CPU and drawn texel for pixel (zoomed: each texel a square), so what the window shows is what `texgl render`
writes. The title shows the pixel under the cursor, linear and sRGB.
Keys: 1 your render, 2 the reference, 3 the difference ×16, Space or Tab flip between your render and the
reference; + and - (or the mouse wheel) zoom about the cursor, 0 back to 1×; R re-render, S save what the
window shows (out/NAME-view-N.png), Q or Esc quit.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace
from pathlib import Path

import moderngl
import numpy as np

from framework.errors import TexglError
from framework.gpu.resources import compile_program
from framework.look import MODES, Frame, Target, readout, render_frame, srgb8, watched
from framework.platforms import Context
from framework.renderer import Renderer
from framework.shaders.compose import compose
from framework.textures.image_file import write_image

POLL_SECONDS = 0.25
MAX_ZOOM = 64
KEYS = "123 +-0rsq"  # what --keys may press: a character for each key


@dataclass(frozen=True)
class ViewState:
    """What the window shows: which image, at what zoom, from which image point (column, row from the top)."""
    mode: str = "render"
    zoom: int = 1
    origin: tuple[float, float] = (0.0, 0.0)


def zoomed(state: ViewState, zoom: int, cursor: tuple[float, float], size: tuple[int, int]) -> ViewState:
    """`state` at `zoom`, the image point under `cursor` (window pixels from the top-left; the window's centre when
    the cursor is outside it) kept where it is, and the view kept inside the image."""
    zoom = min(max(zoom, 1), MAX_ZOOM)
    if not all(0 <= c < s for c, s in zip(cursor, size)):
        cursor = (size[0] / 2, size[1] / 2)
    point = image_point(state, cursor)
    origin = tuple(min(max(p - c / zoom, 0.0), s - s / zoom) for p, c, s in zip(point, cursor, size))
    return replace(state, zoom=zoom, origin=origin)


def image_point(state: ViewState, cursor: tuple[float, float]) -> tuple[float, float]:
    return state.origin[0] + cursor[0] / state.zoom, state.origin[1] + cursor[1] / state.zoom


def pressed(state: ViewState, key: str, cursor: tuple[float, float], size: tuple[int, int],
            has_reference: bool) -> ViewState:
    """The view after a key (a character of KEYS): the modes need a reference, the flip goes render ↔ reference."""
    if key in "123" and (key == "1" or has_reference):
        return replace(state, mode=MODES[int(key) - 1])
    if key == " " and has_reference:
        return replace(state, mode="reference" if state.mode == "render" else "render")
    if key in "+-":
        return zoomed(state, state.zoom * 2 if key == "+" else state.zoom // 2, cursor, size)
    if key == "0":
        return ViewState(mode=state.mode)
    return state


def _save_screen(gl: moderngl.Context, path: Path) -> None:
    """What the window shows, as it is (already sRGB-encoded): written without encoding again."""
    w, h = gl.screen.size
    raw = np.frombuffer(gl.screen.read(components=4), dtype=np.uint8).reshape(h, w, 4)[::-1]
    write_image(path, raw.astype(np.float32) / 255.0, encode_srgb=False)


def _key_characters() -> dict[int, str]:
    import glfw

    return {glfw.KEY_1: "1", glfw.KEY_KP_1: "1", glfw.KEY_2: "2", glfw.KEY_KP_2: "2", glfw.KEY_3: "3",
            glfw.KEY_KP_3: "3", glfw.KEY_SPACE: " ", glfw.KEY_TAB: " ", glfw.KEY_EQUAL: "+", glfw.KEY_KP_ADD: "+",
            glfw.KEY_MINUS: "-", glfw.KEY_KP_SUBTRACT: "-", glfw.KEY_0: "0", glfw.KEY_KP_0: "0", glfw.KEY_R: "r",
            glfw.KEY_S: "s", glfw.KEY_Q: "q", glfw.KEY_ESCAPE: "q"}


def view(target: Target, hooks, *, frames: int | None = None, screenshot: Path | None = None,
         keys: str = "") -> int:
    """Show `target` until the window closes (or for `frames` frames, after pressing `keys`: for scripts)."""
    import glfw

    from framework.scene import load_scene

    glfw.ERROR_REPORTING = "ignore"  # its warning would come before ours, which says what to do
    if not glfw.init():
        raise TexglError("no window system: texgl view cannot open the display (run it under `xvfb-run -a`, or use "
                         "`texgl serve SCENE` and a browser)")
    glfw.ERROR_REPORTING = "warn"
    try:
        size = load_scene(target.scene).size if target.reference is None else (
            target.reference.shape[1], target.reference.shape[0])
        for hint, value in ((glfw.CONTEXT_VERSION_MAJOR, 4), (glfw.CONTEXT_VERSION_MINOR, 5),
                            (glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE), (glfw.RESIZABLE, False)):
            glfw.window_hint(hint, value)
        window = glfw.create_window(*size, f"texgl — {target.name}", None, None)
        if not window:
            raise TexglError("glfw could not open an OpenGL 4.5 core window here")
        glfw.make_context_current(window)
        gl = moderngl.create_context()
        renderer = Renderer(Context(gl=gl, backend="glfw"), hooks)
        program = compile_program(gl, compose(["fullscreen_vertex.glsl"]), compose(["present.glsl"]))
        quad = gl.vertex_array(program, [])
        textures: dict[str, moderngl.Texture] = {}
        frame = Frame()
        state = ViewState()
        pressed_keys: list[str] = list(keys)
        characters = _key_characters()
        glfw.set_key_callback(window, lambda w, key, sc, action, mods: pressed_keys.append(characters[key])
                              if action == glfw.PRESS and key in characters else None)
        glfw.set_scroll_callback(window, lambda w, dx, dy: pressed_keys.append("+" if dy > 0 else "-") if dy else None)

        def refresh() -> None:
            nonlocal frame
            frame = render_frame(target, renderer)
            if frame.error:
                print(f"texgl: error: {frame.error}")
            else:
                for texture in textures.values():
                    texture.release()
                textures.clear()
                for mode in MODES:
                    if (image := frame.image(mode)) is not None:
                        rgba = np.dstack([srgb8(image), np.full(image.shape[:2], 255, np.uint8)])
                        textures[mode] = gl.texture((image.shape[1], image.shape[0]), 4,
                                                    np.ascontiguousarray(rgba[::-1]).tobytes())
                if frame.measures:
                    print(frame.measures)

        def title() -> str:
            shown = frame.image(state.mode)
            x, y = image_point(state, glfw.get_cursor_pos(window))
            label = "your render" if state.mode == "render" else "the difference ×16" if state.mode == "difference" \
                else "the reference"
            parts = [f"texgl — {target.name}", label + (f" ×{state.zoom} zoom" if state.zoom > 1 else "")]
            if frame.error:
                parts.append("error (see the terminal)")
            elif shown is not None and (values := readout(shown, int(np.floor(x)), int(np.floor(y)))):
                parts.append(values)
            if target.reference is None:
                parts.append("keys 2, 3: texgl view NAME, a public test's scene, has a reference")
            return " — ".join(parts)

        stamps = watched(target.scene, renderer)
        refresh()
        count, saves, polled = 0, 0, time.monotonic()
        while not glfw.window_should_close(window) and (frames is None or count < frames or pressed_keys):
            key = pressed_keys.pop(0) if pressed_keys else ""  # one a frame: S saves what the keys before it showed
            if key == "q":
                glfw.set_window_should_close(window, True)
            elif key == "r":
                refresh()
            elif key:
                state = pressed(state, key, glfw.get_cursor_pos(window), size, target.reference is not None)
            gl.screen.use()
            gl.viewport = (0, 0, *gl.screen.size)
            gl.clear(0.0, 0.0, 0.0, 1.0)
            if state.mode in textures:
                textures[state.mode].use(0)
                program["u_origin"].value = state.origin
                program["u_zoom"].value = float(state.zoom)
                quad.render(moderngl.TRIANGLES, vertices=3)
            glfw.set_window_title(window, title())
            count += 1
            if key == "s":  # before the swap: the back buffer is undefined after it
                saves += 1
                _save_screen(gl, saved := Path("out") / f"{target.name}-view-{saves}.png")
                print(saved)
            if screenshot is not None and frames is not None and count >= frames and not pressed_keys:
                _save_screen(gl, screenshot)
            glfw.swap_buffers(window)
            glfw.wait_events_timeout(POLL_SECONDS) if frames is None else glfw.poll_events()
            if time.monotonic() - polled > POLL_SECONDS:
                polled = time.monotonic()
                now = watched(target.scene, renderer)
                if now != stamps:
                    stamps = now
                    refresh()
        return 0
    finally:
        glfw.terminate()
