"""A Sandbox run by another user than the tests' (root's): the grader as a non-root instructor or CI job runs
it, at level bwrap with no fresh UID and no cgroup. `RemoteSandbox` (sandbox_support.py) starts this file as
`nobody` and forwards the Sandbox's methods to it in the protocol's frames: a JSON header and arrays.

    {"op": "load", "folder": path | null, "files": {name: text} | null}       → {"ok": true, state}
    {"op": "call", "assignment", "file", "function", "nargs"}  arg0..         → {"ok": true, meta} out0..
    {"op": "probe", "hook", "nargs"}  arg0..                                  → {"ok": true} values, not_implemented
    {"op": "exit"}
An error comes back as {"ok": false, "type": "HookError" | "WorkerError", "error": text, "kind": text}; every
answer carries the Sandbox's state (level, warnings, uids, ready, peak_kb, compile_s, py_uid).
"""

from __future__ import annotations

import sys
from pathlib import Path


def main() -> int:
    from autograder.protocol import flatten, serve
    from autograder.sandbox import HookError, Sandbox, WorkerError

    sb = Sandbox(request_timeout=float(sys.argv[1]), run_timeout=float(sys.argv[2]))

    def state() -> dict:
        return {"level": sb.level, "warnings": sb.warnings, "uids": sorted(sb.uids), "peak_kb": sb.peak_kb,
                "compile_s": sb.compile_s, "ready": {k: v for k, v in sb.ready.items() if k in ("uid", "level")},
                "py_uid": sb._py.box.uid if sb._py is not None else None}

    def handle(req: dict, arrays: dict, send, receive) -> None:
        args = [arrays[f"arg{k}"] for k in range(int(req.get("nargs", 0)))]
        try:
            if req["op"] == "load":
                sb.load(Path(req["folder"]) if req.get("folder") else None, files=req.get("files"))
                send({"ok": True, **state()})
            elif req["op"] == "call":
                meta, out = flatten(sb.call(req["assignment"], req["file"], req["function"], args))
                send({"ok": True, **meta, **state()}, out)
            else:
                probed = sb.probe(req["hook"], args)
                send({"ok": True, **state()}, {"values": probed.values, "not_implemented": probed.not_implemented})
        except (HookError, WorkerError) as error:
            send({"ok": False, "type": type(error).__name__, "error": str(error), "kind": getattr(error, "kind", ""),
                  "file": getattr(error, "file", None), **state()})

    try:
        serve(handle, {"ok": True, **state()})
    finally:
        sb.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
