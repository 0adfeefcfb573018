"""The unit's fullscreen programs (resolve, adaptive decision, adaptive fill), composed with the student's hook file
and cached by their source in the context's resources."""

from __future__ import annotations

import hashlib

from framework.gpu.resources import compile_program
from framework.shaders.compose import compose

HOOKS = "06_antialiasing/antialiasing.glsl"


def _program(frame, main: str, with_hooks: bool = True):
    resources = frame.resources
    search = {}
    pieces = ["hook_support.glsl"]
    if with_hooks:
        if resources.hooks is None:
            from framework.errors import TexglError
            raise TexglError(f"this scene needs the hook file {HOOKS}, and no hook folder was given")
        search["hooks/antialiasing.glsl"] = resources.hooks(HOOKS)
        pieces.append("hooks/antialiasing.glsl")
    vertex = compose(["fullscreen_vertex.glsl"])
    fragment = compose([*pieces, main], search=search)
    key = ("aa_program", hashlib.blake2b((vertex.text + fragment.text).encode(), digest_size=16).hexdigest())
    return resources.cached(key, lambda: compile_program(frame.gl, vertex, fragment), framework_owned=not with_hooks)


def resolve_program(frame):
    return _program(frame, "antialiasing/resolve.glsl")


def decide_program(frame):
    return _program(frame, "antialiasing/decide.glsl")


def fill_program(frame):
    return _program(frame, "antialiasing/fill.glsl", with_hooks=False)
