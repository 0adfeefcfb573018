"""`texgl serve SCENE|NAME`: what `texgl view` shows, on a local web page, for students with no display (SSH to a
lab machine, Codespaces, JupyterHub).

The main thread renders (headless, as `texgl render`) and renders again when the scene, a texture or a hook file
is saved (mtimes polled); a stdlib HTTP server in a thread serves page.html and what the page asks for:
/state.json (the frame's version, the grader's measures, an error, the failing tests of the last `texgl grade`:
out/grade/ASSIGNMENT/results.json, under the current folder), /image/MODE.png (render, reference, difference:
sRGB PNGs, as `texgl render` writes them) and /pixel?x=X&y=Y (each image's pixel, linear and sRGB).
It binds the loopback address unless told otherwise: the page shows the student's work to whoever reaches it.
"""

from __future__ import annotations

import json
import tempfile
import threading
import time
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import parse_qs, urlsplit

from framework.errors import TexglError
from framework.look import MODES, Frame, Target, pixel_values, render_frame, watched
from framework.textures.image_file import write_image

PAGE = Path(__file__).with_name("page.html")
POLL_SECONDS = 0.25
GRADE_RESULTS = Path("out") / "grade"  # texgl grade's default: out/grade/ASSIGNMENT/results.json
FAILED = ("failed",)  # Gradescope's status of a failed (or not implemented) test in results.json


@dataclass
class Shown:
    """The latest frame and its PNGs; the HTTP thread reads it, the render loop replaces it (under the lock)."""
    target: Target
    frame: Frame = field(default_factory=Frame)
    pngs: dict[str, bytes] = field(default_factory=dict)
    version: int = 0
    lock: threading.Lock = field(default_factory=threading.Lock)

    def replace(self, frame: Frame) -> None:
        pngs = _pngs(frame) if not frame.error else {}
        with self.lock:
            self.frame = frame
            if pngs:
                self.pngs = pngs
            self.version += 1


def _pngs(frame: Frame) -> dict[str, bytes]:
    with tempfile.TemporaryDirectory(prefix="texgl-serve-") as folder:
        out = {}
        for mode in MODES:
            if (image := frame.image(mode)) is not None:
                path = Path(folder) / f"{mode}.png"
                write_image(path, image)
                out[mode] = path.read_bytes()
        return out


def last_grade(assignment: str, results: Path = GRADE_RESULTS) -> dict | None:
    """The failing tests of the last `texgl grade ASSIGNMENT` run here (its results.json), or None."""
    path = results / assignment / "results.json"
    try:
        data = json.loads(path.read_text())
        tests = data["tests"]
        failing = [{"name": str(t.get("name", "")), "output": str(t.get("output", ""))[:4000]}
                   for t in tests if t.get("status") in FAILED]
        return {"file": path.as_posix(), "modified": time.strftime("%H:%M:%S", time.localtime(path.stat().st_mtime)),
                "score": data.get("score"), "max_score": sum(float(t.get("max_score", 0)) for t in tests),
                "summary": str(data.get("output", ""))[:4000], "failing": failing}
    except (OSError, ValueError, KeyError, TypeError):
        return None  # not graded yet here, or a file that is not texgl grade's


def state(shown: Shown) -> dict:
    with shown.lock:
        frame, version = shown.frame, shown.version
    target = shown.target
    image = frame.render if frame.render is not None else target.reference
    scene = target.scene.resolve()
    shown_path = scene.relative_to(Path.cwd()) if scene.is_relative_to(Path.cwd()) else scene
    return {"name": target.name, "scene": shown_path.as_posix(), "assignment": target.assignment,
            "version": version, "has_reference": target.reference is not None, "measures": frame.measures,
            "error": frame.error, "size": None if image is None else [image.shape[1], image.shape[0]],
            "images": sorted(shown.pngs), "grade": last_grade(target.assignment)}


def pixel(shown: Shown, x: int, y: int) -> dict:
    with shown.lock:
        frame = shown.frame
    return {mode: pixel_values(image, x, y) for mode in MODES if (image := frame.image(mode)) is not None}


def handler(shown: Shown) -> type[BaseHTTPRequestHandler]:
    class Handler(BaseHTTPRequestHandler):
        def do_GET(self) -> None:  # noqa: N802 (http.server's name)
            url = urlsplit(self.path)
            query = parse_qs(url.query)
            if url.path == "/":
                self._send(200, "text/html; charset=utf-8", PAGE.read_bytes())
            elif url.path == "/state.json":
                self._json(state(shown))
            elif url.path.startswith("/image/") and url.path.endswith(".png"):
                with shown.lock:
                    png = shown.pngs.get(url.path[len("/image/"):-len(".png")])
                self._send(200, "image/png", png) if png else self._send(404, "text/plain", b"no such image")
            elif url.path == "/pixel":
                try:
                    x, y = int(query["x"][0]), int(query["y"][0])
                except (KeyError, ValueError):
                    return self._send(400, "text/plain", b"/pixel?x=COLUMN&y=ROW")
                self._json(pixel(shown, x, y))
            else:
                self._send(404, "text/plain", b"not found")

        def _json(self, data: dict) -> None:
            self._send(200, "application/json", json.dumps(data).encode())

        def _send(self, code: int, kind: str, body: bytes) -> None:
            self.send_response(code)
            self.send_header("Content-Type", kind)
            self.send_header("Content-Length", str(len(body)))
            self.send_header("Cache-Control", "no-store")
            self.end_headers()
            self.wfile.write(body)

        def log_message(self, format: str, *args) -> None:  # noqa: A002 (http.server's signature)
            pass  # the terminal shows renders and errors, not every request

    return Handler


def serve(target: Target, renderer, *, host: str = "127.0.0.1", port: int = 8765) -> int:
    """Serve until Ctrl-C; the address is printed first (port 0: any free port)."""
    shown = Shown(target)
    try:
        server = ThreadingHTTPServer((host, port), handler(shown))
    except OSError as error:
        raise TexglError(f"cannot listen on {host}:{port}: {error.strerror or error}; give another --port "
                         "(0: any free one)", where="--port") from None
    server.daemon_threads = True
    thread = threading.Thread(target=server.serve_forever, name="texgl-serve", daemon=True)
    try:
        shown.replace(render_frame(target, renderer))
        _report(shown.frame)
        thread.start()
        print(f"texgl serve: http://{host}:{server.server_address[1]}/  ({target.name}; it renders again when you "
              "save a hook file; Ctrl-C stops)", flush=True)
        stamps = watched(target.scene, renderer)
        while True:
            time.sleep(POLL_SECONDS)
            if (now := watched(target.scene, renderer)) != stamps:
                stamps = now
                shown.replace(render_frame(target, renderer))
                _report(shown.frame)
    except KeyboardInterrupt:
        return 0
    finally:
        server.shutdown() if thread.is_alive() else None
        server.server_close()


def _report(frame: Frame) -> None:
    print(f"texgl: error: {frame.error}" if frame.error else frame.measures or "rendered", flush=True)
