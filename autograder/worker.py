"""The worker: runs the student's hooks, and nothing else. Started by `autograder.sandbox.Sandbox`.

It reads requests on stdin and answers on the stdout it was given (anything the hooks print goes to stderr).
It holds one GL context, a temporary folder of its own with the submission's files (sent by the grader in a
`load` request), and never sees references, tests or results: it returns raw arrays, and the grader judges.

Requests (JSON header + npz payload):
  load    {"files": {name: text}}                         → {"ok": true}
  probe   {"hook": name, "nargs": k, "mipmaps": bool}      arg0..arg{k-1}, [texture] → values, not_implemented
  render  {"scene": path, "size": [w, h]}                 → pixels (H, W, 4) float32
  call    {"file": "x.py", "function": f, "nargs": k}      arg0..  → out0.. (a numpy hook's array results;
          a list of lists, the RIP map's table, comes flattened with "rows": the length of each row)
  exit
Errors (a compile error, a bad scene) come back as {"ok": false, "error": text}.
"""

from __future__ import annotations

import os
import shutil
import sys
import tempfile
import time
from pathlib import Path


def main() -> int:
    out = os.fdopen(os.dup(1), "wb", buffering=0)  # the answers' channel
    os.dup2(2, 1)  # the hooks' own prints (numpy hooks) go to stderr, never into the protocol
    inp = os.fdopen(0, "rb", buffering=0)
    from autograder.protocol import encode, read_message

    # The grader sends paths of its own tree (scenes, textures): an unprivileged worker must be able to read
    # them, or every render would fail as the student's fault. Exiting here makes the grader say so.
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else None
    if root is not None:
        for needed in (root / "autograder" / "scenes", root / "scenes"):
            try:
                os.listdir(needed)
            except FileNotFoundError:
                pass
            except OSError as error:
                print(f"uid {os.getuid()} cannot read the grader's files ({error})", file=sys.stderr)
                return 3

    t0 = time.perf_counter()
    import dataclasses

    import numpy as np

    from framework.errors import TexglError
    from framework.hooks import ASSIGNMENTS, NotImplementedHook, call_python
    from framework.hookspec import HOOKS
    from framework.platforms import create_context
    from framework.probe import Prober
    from framework.renderer import Renderer
    from framework.scene import load_scene

    t_import = time.perf_counter() - t0
    ctx = create_context()
    t_context = time.perf_counter() - t0 - t_import
    folder = Path(tempfile.mkdtemp(prefix="texgl-worker-"))
    prober = Prober(ctx.gl)
    renderers: dict = {}

    def hook_path(assignment: str, name: str) -> Path:
        mine = folder / name
        return mine if mine.is_file() else ASSIGNMENTS / assignment / name  # a missing file is a stub

    def resolve(hook: str) -> Path:
        assignment, name = hook.split("/")
        return hook_path(assignment, name)

    def send(header: dict, arrays: dict | None = None) -> None:
        out.write(encode(header, arrays))

    send({"ok": True, "ready": True, "pid": os.getpid(), "uid": os.getuid(),
          "import_s": t_import, "context_s": t_context, "backend": ctx.backend})
    try:
        while True:
            msg = read_message(inp)
            if msg is None:
                break
            req, arrays = msg
            op = req.get("op")
            t = time.perf_counter()
            try:
                if op == "exit":
                    break
                if op == "load":
                    for p in folder.iterdir():
                        p.unlink()
                    for name, text in req["files"].items():
                        if "/" in name or "\\" in name or name.startswith("."):
                            raise ValueError(f"bad file name {name!r}")
                        (folder / name).write_text(text)
                    # the renderer stays: its programs are cached by composed source, so new hooks recompile
                    send({"ok": True})
                elif op == "probe":
                    spec = HOOKS[req["hook"]]
                    args = [arrays[f"arg{k}"] for k in range(int(req["nargs"]))]
                    before = prober.compiled
                    res = prober.run(hook_path(spec.assignment, spec.file), spec.call, args,
                                     texture=arrays.get("texture"), texture_mipmaps=bool(req.get("mipmaps")))
                    send({"ok": True, "seconds": time.perf_counter() - t, "compiled": prober.compiled - before},
                         {"values": res.values, "not_implemented": res.not_implemented})
                elif op == "render":
                    scene = load_scene(Path(req["scene"]))
                    if req.get("size"):
                        scene = dataclasses.replace(scene, size=tuple(int(v) for v in req["size"]))
                    if "r" not in renderers:
                        renderers["r"] = Renderer(ctx, resolve)
                    before = renderers["r"].resources.built["program"]
                    image = renderers["r"].render(scene)
                    send({"ok": True, "seconds": time.perf_counter() - t,
                          "compiled": renderers["r"].resources.built["program"] - before},
                         {"pixels": np.ascontiguousarray(image.pixels, dtype=np.float32)})
                elif op == "call":  # a numpy hook: the submission's module, imported fresh after each load
                    name = req["file"]
                    if "/" in name or not name.endswith(".py"):
                        raise ValueError(f"bad hook file {name!r}")
                    path = folder / name
                    if not path.is_file():
                        path = ASSIGNMENTS / req["assignment"] / name
                    result = call_python(path, req["function"], *[arrays[f"arg{k}"] for k in range(int(req["nargs"]))],
                                         **req.get("kwargs", {}))
                    results = list(result) if isinstance(result, (list, tuple)) else [result]
                    head = {"ok": True, "seconds": time.perf_counter() - t}
                    if results and all(isinstance(r, (list, tuple)) for r in results):  # a table (the RIP map)
                        head["rows"] = [len(r) for r in results]
                        results = [x for r in results for x in r]
                    head["count"] = len(results)
                    send(head, {f"out{k}": np.asarray(r) for k, r in enumerate(results)})
                else:
                    send({"ok": False, "error": f"unknown request {op!r}"})
            except TexglError as error:
                send({"ok": False, "error": str(error), "kind": type(error).__name__})
            except (NotImplementedError, NotImplementedHook) as error:  # a numpy hook still a stub
                send({"ok": False, "error": str(error) or "not implemented", "kind": "NotImplementedError"})
            except Exception as error:  # noqa: BLE001 - the student's code may raise anything
                send({"ok": False, "error": f"{type(error).__name__}: {error}", "kind": type(error).__name__})
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
