"""The GL worker: probes GLSL hooks and renders scenes, and runs no student Python. Started by
`autograder.sandbox.Sandbox`, in a box (`autograder.isolation`), as `python -m autograder.worker ROOT`: ROOT is
where the texgl code and the scenes are (the box's /opt/texgl under bwrap).

It reads requests on stdin and answers on the stdout it was given. It holds one GL context and a folder of its
own (in the box's tmpfs) with the submission's files, sent by the grader in a `load` request with the reason
each missing or refused hook file cannot be used; it never sees references, tests or results.

Requests (JSON header + npz payload):
  load    {"files": {name: text}, "problems": {name: reason}}     → {"ok": true}
  probe   {"hook": name, "nargs": k, "mipmaps": bool}  arg0..arg{k-1}, [texture] → values, not_implemented
  render  {"scene": path relative to ROOT, "size": [w, h]}       → pixels (H, W, 4) float32
  exit
A render whose scene needs a numpy hook (03's builders) asks the grader in the middle of the request:
  → {"need": "call", "file": "prefilter.py", "function": f, "nargs": k} arg0..; the grader has the numpy-hook
  process run it and answers {"ok": true, shape, count} out0.. or {"ok": false, "error", "kind"}.
Errors (a compile error, a bad scene) come back as {"ok": false, "error": text, "kind": class, "file": name}.
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
from pathlib import Path


def main() -> int:
    root = Path(sys.argv[1])
    t0 = time.perf_counter()
    import dataclasses

    import numpy as np

    from autograder.protocol import serve, unflatten
    from framework.errors import TexglError
    from framework.hooks import NotImplementedHook
    from framework.hookspec import HOOKS
    from framework.platforms import create_context
    from framework.probe import Prober
    from framework.renderer import Renderer
    from framework.scene import load_scene

    class SubmissionProblem(TexglError):
        """A hook file the grader could not take from the submission (missing, refused, too large)."""

    class HookLoadError(TexglError):
        """The numpy hook file a render needs does not load (the runner's kind, passed on)."""

    t_import = time.perf_counter() - t0
    ctx = create_context()
    t_context = time.perf_counter() - t0 - t_import
    folder = Path(tempfile.mkdtemp(prefix="texgl-hooks-"))
    prober = Prober(ctx.gl)
    renderers: dict = {}
    problems: dict[str, str] = {}
    channel: dict = {}
    loaded: dict[str, str] = {}  # the submission's files, as last loaded

    def hook_path(name: str) -> Path:
        if name in problems:
            raise SubmissionProblem(problems[name])
        return folder / name

    def resolve(hook: str) -> Path:
        return hook_path(hook.split("/")[1])

    def python_hook(path: Path, function: str, *args):
        """A numpy hook, run by the grader's numpy-hook process (prefiltered.build's `call`)."""
        send, receive = channel["send"], channel["receive"]
        send({"need": "call", "file": Path(path).name, "function": function, "nargs": len(args)},
             {f"arg{k}": np.asarray(a) for k, a in enumerate(args)})
        msg = receive()
        if msg is None:
            raise SystemExit(0)
        answer, arrays = msg
        if answer.get("ok") is not True:
            error = str(answer.get("error", "the numpy hook failed"))
            if answer.get("kind") == "NotImplementedError":
                raise NotImplementedHook(error)
            if answer.get("kind") == "HookLoadError":
                raise HookLoadError(error, file=Path(path).name)
            raise TexglError(error)
        return unflatten(answer, arrays)

    def own(text: str) -> str:
        """Messages name the submission's files, not this worker's copies."""
        return text.replace(f"{folder}{os.sep}", "")

    def handle(req: dict, arrays: dict, send, receive) -> None:
        channel.update(send=send, receive=receive)
        op, t = req.get("op"), time.perf_counter()
        try:
            if op == "load":
                files = dict(req["files"])
                if files != loaded:  # another submission: what the last one compiled and built is of no use now
                    prober.release()  # (the renderer keeps the framework's own programs: no hook file in them)
                    for renderer in renderers.values():
                        renderer.resources.release()
                    loaded.clear()
                    loaded.update(files)
                for p in folder.iterdir():
                    p.unlink()
                problems.clear()
                problems.update({str(k): str(v) for k, v in dict(req.get("problems", {})).items()})
                for name, text in req["files"].items():
                    if "/" in name or "\\" in name or name.startswith("."):
                        raise ValueError(f"bad file name {name!r}")
                    (folder / name).write_text(text)
                send({"ok": True})
            elif op == "probe":
                spec = HOOKS[req["hook"]]
                args = [arrays[f"arg{k}"] for k in range(int(req["nargs"]))]
                before = prober.compiled
                res = prober.run(hook_path(spec.file), spec.call, args, texture=arrays.get("texture"),
                                 texture_mipmaps=bool(req.get("mipmaps")))
                send({"ok": True, "seconds": time.perf_counter() - t, "compiled": prober.compiled - before},
                     {"values": res.values, "not_implemented": res.not_implemented})
            elif op == "render":
                rel = Path(req["scene"])
                if rel.is_absolute() or ".." in rel.parts:
                    raise ValueError(f"bad scene path {rel}")
                scene = load_scene(root / rel)
                if req.get("size"):
                    scene = dataclasses.replace(scene, size=tuple(int(v) for v in req["size"]))
                if "r" not in renderers:
                    renderers["r"] = Renderer(ctx, resolve, python_hook)
                before = renderers["r"].resources.built["program"]
                image = renderers["r"].render(scene)
                send({"ok": True, "seconds": time.perf_counter() - t,
                      "compiled": renderers["r"].resources.built["program"] - before},
                     {"pixels": np.ascontiguousarray(image.pixels, dtype=np.float32)})
            else:
                send({"ok": False, "error": f"unknown request {op!r}"})
        except NotImplementedHook as error:  # a numpy hook a render needs is still a stub
            send({"ok": False, "error": own(str(error)) or "not implemented", "kind": "NotImplementedError"})
        except TexglError as error:
            file = Path(error.file).name if error.file else None
            send({"ok": False, "error": own(str(error)), "kind": type(error).__name__, "file": file})
        except Exception as error:  # noqa: BLE001 - a bad request or a GL failure: the grader says which
            send({"ok": False, "error": own(f"{type(error).__name__}: {error}"), "kind": type(error).__name__})

    serve(handle, {"ok": True, "ready": True, "pid": os.getpid(), "uid": os.getuid(), "import_s": t_import,
                   "context_s": t_context, "backend": ctx.backend})
    return 0


if __name__ == "__main__":
    code = main()
    sys.stderr.flush()
    os._exit(code)  # no teardown of the GL context and the interpreter (0.2–0.4 s): the answers are written, unbuffered
