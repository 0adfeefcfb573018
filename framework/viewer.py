"""`texgl view`: a glfw window showing a scene, rendered again whenever the scene, a texture or a hook changes.

The window's context renders with the same `Renderer` as the headless path; the image is sRGB-encoded on
the CPU and drawn texel for pixel, so what the window shows is what `texgl render` writes.
Keys: R re-render, S save a screenshot into out/, Q or Esc quit.
"""

from __future__ import annotations

import time
from pathlib import Path

import moderngl
import numpy as np

from framework.errors import TexglError
from framework.gpu.resources import compile_program
from framework.image import Image
from framework.platforms import Context
from framework.renderer import Renderer
from framework.shaders.compose import compose
from framework.textures.image_file import write_image

POLL_SECONDS = 0.25


def _watched(scene_path: Path, renderer: Renderer) -> dict[Path, int]:
    """Files whose change calls for a new frame: the scene, its images, the hook files it includes."""
    from framework.plan import make_plan
    from framework.scene import load_scene

    files = {scene_path}
    try:
        plan = make_plan(load_scene(scene_path))
        files |= {Path(t.image) for t in plan.textures if t.image}
        files |= {Path(m.file) for m in plan.meshes if m.file}
        if renderer.resources.hooks:
            files |= {renderer.resources.hooks(h) for p in plan.programs for h in p.hooks}
    except TexglError:
        pass  # a broken scene is shown as an error; the scene file itself is still watched
    return {f: f.stat().st_mtime_ns for f in files if f.exists()}


def _save_screen(gl: moderngl.Context, path: Path) -> None:
    """What the window shows, as it is (already sRGB-encoded): written without encoding again."""
    w, h = gl.screen.size
    raw = np.frombuffer(gl.screen.read(components=4), dtype=np.uint8).reshape(h, w, 4)[::-1]
    write_image(path, raw.astype(np.float32) / 255.0, encode_srgb=False)


def view(scene_path: Path, hooks, *, frames: int | None = None, screenshot: Path | None = None) -> int:
    import glfw

    from framework.scene import load_scene

    glfw.ERROR_REPORTING = "ignore"  # its warning would come before ours, which says what to do
    if not glfw.init():
        raise TexglError("no window system: texgl view cannot open the display (run it under `xvfb-run -a`, or use "
                         "`texgl serve SCENE` and a browser)")
    glfw.ERROR_REPORTING = "warn"
    try:
        size = load_scene(scene_path).size
        for hint, value in ((glfw.CONTEXT_VERSION_MAJOR, 4), (glfw.CONTEXT_VERSION_MINOR, 5),
                            (glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE), (glfw.RESIZABLE, False)):
            glfw.window_hint(hint, value)
        window = glfw.create_window(*size, f"texgl — {scene_path.name}", None, None)
        if not window:
            raise TexglError("glfw could not open an OpenGL 4.5 core window here")
        glfw.make_context_current(window)
        gl = moderngl.create_context()
        renderer = Renderer(Context(gl=gl, backend="glfw"), hooks)
        program = compile_program(gl, compose(["fullscreen_vertex.glsl"]), compose(["present.glsl"]))
        quad = gl.vertex_array(program, [])
        shown: moderngl.Texture | None = None
        last: Image | None = None
        keys: list[int] = []
        glfw.set_key_callback(window, lambda w, key, sc, action, mods: keys.append(key) if action == glfw.PRESS else None)

        def refresh() -> None:
            nonlocal shown, last
            try:
                last = renderer.render(load_scene(scene_path))
            except TexglError as error:
                print(f"texgl: error: {error}")
                glfw.set_window_title(window, f"texgl — {scene_path.name} — error (see the terminal)")
                return
            from framework.colour import linear_to_srgb

            encoded = np.round(linear_to_srgb(np.clip(last.pixels, 0, 1)) * 255).astype(np.uint8)
            if shown is not None:
                shown.release()
            h, w = encoded.shape[:2]
            shown = gl.texture((w, h), 4, np.ascontiguousarray(encoded[::-1]).tobytes())
            glfw.set_window_title(window, f"texgl — {scene_path.name}")

        stamps = _watched(scene_path, renderer)
        refresh()
        count, polled = 0, time.monotonic()
        while not glfw.window_should_close(window) and (frames is None or count < frames):
            gl.screen.use()
            gl.viewport = (0, 0, *gl.screen.size)
            gl.clear(0.0, 0.0, 0.0, 1.0)
            if shown is not None:
                shown.use(0)
                quad.render(moderngl.TRIANGLES, vertices=3)
            count += 1
            if screenshot is not None and frames is not None and count == frames:
                _save_screen(gl, screenshot)  # before the swap: the back buffer is undefined after it
            glfw.swap_buffers(window)
            glfw.wait_events_timeout(POLL_SECONDS) if frames is None else glfw.poll_events()
            for key in keys:
                if key in (glfw.KEY_ESCAPE, glfw.KEY_Q):
                    glfw.set_window_should_close(window, True)
                elif key == glfw.KEY_R:
                    refresh()
                elif key == glfw.KEY_S and last is not None:
                    print(last.save(Path("out") / f"{scene_path.stem}-view.png"))
            keys.clear()
            if time.monotonic() - polled > POLL_SECONDS:
                polled = time.monotonic()
                now = _watched(scene_path, renderer)
                if now != stamps:
                    stamps = now
                    refresh()
        return 0
    finally:
        glfw.terminate()
