"""The numpy-hook runner: the one process where student Python runs, with numpy and the hook file only.
Started by `autograder.sandbox.Sandbox` in a box (`autograder.isolation`), a fresh one for each submission.

Before it loads any student code it lowers RLIMIT_NPROC to 0: no fork, no thread, so no child can outlive a
request or add its memory to this process's RLIMIT_AS. It returns arrays and nothing else; the grader checks
their dtype, shape and size before it decodes them, and compares them in its own process.

Requests (JSON header + npz payload):
  load  {"files": {name: text}}                             → {"ok": true}
  call  {"file": "prefilter.py", "function": f, "nargs": k, "kwargs": {}}  arg0.. → {"shape", "count"} out0..
  exit
"""

from __future__ import annotations

import os
import resource
import sys
import tempfile
import time
from pathlib import Path


def main() -> int:
    import numpy as np  # noqa: F401 - imported before the limit: numpy's own start-up may need threads

    from autograder.protocol import flatten, serve
    from framework.errors import TexglError
    from framework.hooks import NotImplementedHook, call_python, load_python

    folder = Path(tempfile.mkdtemp(prefix="texgl-hooks-"))
    resource.setrlimit(resource.RLIMIT_NPROC, (0, 0))

    def own(text: str) -> str:
        return text.replace(f"{folder}{os.sep}", "")

    def handle(req: dict, arrays: dict, send, receive) -> None:
        op, t = req.get("op"), time.perf_counter()
        try:
            if op == "load":
                for p in folder.iterdir():
                    p.unlink()
                for name, text in req["files"].items():
                    if "/" in name or "\\" in name or name.startswith(".") or not name.endswith(".py"):
                        continue  # only numpy hook files matter here
                    (folder / name).write_text(text)
                send({"ok": True})
            elif op == "call":
                name = str(req["file"])
                if "/" in name or not name.endswith(".py") or not (folder / name).is_file():
                    raise TexglError(f"no hook file {name!r} was loaded")
                args = [arrays[f"arg{k}"] for k in range(int(req["nargs"]))]
                try:  # a file that does not load is reported once, apart from what its functions do
                    load_python(folder / name)
                except TexglError as error:
                    send({"ok": False, "error": own(str(error)), "kind": "HookLoadError", "file": name})
                    return
                result = call_python(folder / name, str(req["function"]), *args, **dict(req.get("kwargs", {})))
                meta, out = flatten(result)
                send({"ok": True, "seconds": time.perf_counter() - t, **meta}, out)
            else:
                send({"ok": False, "error": f"unknown request {op!r}"})
        except (NotImplementedError, NotImplementedHook) as error:  # a stub
            send({"ok": False, "error": own(str(error)) or "not implemented", "kind": "NotImplementedError"})
        except TexglError as error:
            send({"ok": False, "error": own(str(error)), "kind": type(error).__name__})
        except Exception as error:  # noqa: BLE001 - the student's code may raise anything
            send({"ok": False, "error": own(f"{type(error).__name__}: {error}"), "kind": type(error).__name__})

    serve(handle, {"ok": True, "ready": True, "pid": os.getpid(), "uid": os.getuid()})
    return 0


if __name__ == "__main__":
    code = main()
    sys.stderr.flush()
    os._exit(code)  # no interpreter teardown: the answers are written (unbuffered); the box goes with the process
