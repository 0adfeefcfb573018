"""GL resources built lazily from plan entries, cached by content hash for the life of a context.

`built` counts what was actually made (textures, mip pyramids, meshes, programs…): tests assert from it that
a scene pays only for the features it uses.
"""

from __future__ import annotations

import hashlib
from collections import Counter
from pathlib import Path
from typing import Callable

import moderngl
import numpy as np

from framework.errors import TexglError
from framework.geometry import build
from framework.geometry.obj import load_obj
from framework.geometry.tessellate import subdivide
from framework.plan.types import MeshPlan, ProgramPlan, TexturePlan
from framework.shaders.compose import ShaderError, Source, compose
from framework.textures.image_file import read_image
from framework.textures.procedural import generate

HookResolver = Callable[[str], Path]  # "01_mapping/mapping.glsl" → the file to include

_GL_FILTER = {
    "gl_nearest": (moderngl.NEAREST, moderngl.NEAREST),
    "gl_linear": (moderngl.LINEAR, moderngl.LINEAR),
    "gl_trilinear": (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR),
    "gl_anisotropic": (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR),
}


def _stamp(path: Path) -> str:
    """A file's version by content: modification times tick too coarsely (a kernel tick) to tell apart two
    versions the grader's worker writes in quick succession."""
    return hashlib.blake2b(path.read_bytes(), digest_size=16).hexdigest()


def _digest(*parts: bytes | str) -> str:
    h = hashlib.blake2b(digest_size=16)
    for p in parts:
        h.update(p.encode() if isinstance(p, str) else p)
    return h.hexdigest()


def texture_pixels(plan: TexturePlan) -> np.ndarray:
    """The texture's linear RGBA float32 pixels, top row first, from its file or its procedure."""
    if plan.image is None:
        return generate(plan.procedural, **dict(plan.params))
    try:
        return read_image(Path(plan.image))
    except TexglError as error:
        raise TexglError(error.detail, file=error.file, where=plan.where) from None


def mip_debug_levels(plan: TexturePlan) -> list[np.ndarray] | None:
    """The mip_debug texture's pyramid, given outright (GL layout), so the level a sampler chose is visible."""
    if plan.procedural != "mip_debug":
        return None
    from framework.textures.procedural import mip_debug_pyramid

    return [lv[::-1] for lv in mip_debug_pyramid(**dict(plan.params))]


class Resources:
    def __init__(self, gl: moderngl.Context, hooks: HookResolver | None = None,
                 python_hooks: Callable | None = None) -> None:
        self.gl = gl
        self.hooks = hooks
        self.python_hooks = python_hooks  # how numpy hooks run (prefiltered.build's `call`); None: in process
        self.built: Counter[str] = Counter()
        self._cache: dict[tuple, object] = {}
        # What the framework alone makes (programs from its own pieces, no hook file): immutable, and the same for
        # every submission, so a grader's worker keeps them across submissions (release() leaves them).
        self._owned: dict[tuple, object] = {}
        self._composed: dict[tuple, tuple[Source, Source, tuple]] = {}
        # Per-frame shortcuts to the content keys, so a steady frame neither rebuilds a mesh nor re-hashes
        # a texture's pixels: plan (and file version) → mesh data and key; id of cached pixels → digest.
        self._meshes: dict[tuple, tuple] = {}
        self._digests: dict[int, str] = {}

    def release(self) -> None:
        """Free every GL object made so far (a worker that moves on to another submission: its programs, and the
        pyramids its builders made, would otherwise pile up in llvmpipe's memory for the life of the context)."""
        for made in self._cache.values():
            release(made)
        self._cache.clear()
        self._composed.clear()
        self._meshes.clear()
        self._digests.clear()

    def cached(self, key: tuple, make: Callable[[], object], framework_owned: bool = False) -> object:
        """`make()` once per content key for the life of the context; `built[key[0]]` counts the makes (a feature
        unit's resources are cached here too: a capture, a shadow map, a volume…). `framework_owned`: a program
        built from the framework's pieces only, which release() keeps."""
        cache = self._owned if framework_owned else self._cache
        if key not in cache:
            cache[key] = make()
            self.built[key[0]] += 1
        return cache[key]

    # Meshes: vertex and index buffers, keyed by the mesh's content.
    def mesh(self, plan: MeshPlan) -> tuple[moderngl.Buffer, moderngl.Buffer, int]:
        version = (Path(plan.file).stat().st_mtime_ns,) if plan.file else ()
        if (plan, version) not in self._meshes:
            mesh = load_obj(Path(plan.file)) if plan.file else build(plan.shape, **dict(plan.params))
            mesh = subdivide(mesh, plan.tessellation)
            data = mesh.interleaved(plan.attributes)
            self._meshes[plan, version] = (mesh, data, ("mesh", _digest(data.tobytes(), mesh.indices.tobytes())))
        mesh, data, key = self._meshes[plan, version]
        return self.cached(key, lambda: (self.gl.buffer(data.tobytes()), self.gl.buffer(mesh.indices.tobytes()),
                                          mesh.indices.size))

    def vertex_array(self, program: moderngl.Program, plan: MeshPlan) -> moderngl.VertexArray:
        vbo, ibo, _ = self.mesh(plan)
        key = ("vertex_array", id(program), id(vbo))
        layout = vertex_layout(plan.attributes)
        return self.cached(key, lambda: self.gl.vertex_array(
            program, [(vbo, *layout)], index_buffer=ibo, index_element_size=4,
            skip_errors=True))  # a variant may not read every attribute (unlit: no normal)

    # Textures: the pixels are keyed by content; a mip pyramid is a separate, counted build.
    def pixels(self, plan: TexturePlan) -> np.ndarray:
        """Read or generate once per source (a file is known by its path, size and modification time)."""
        if plan.image is None:
            key = ("pixels", plan.procedural, plan.params)
        else:
            stat = Path(plan.image).stat()
            key = ("pixels", plan.image, stat.st_size, stat.st_mtime_ns)
        return self.cached(key, lambda: texture_pixels(plan))

    def _content(self, pixels: np.ndarray) -> str:
        """The pixels' digest, once per cached array (cached for the life of this object: its id is stable)."""
        if id(pixels) not in self._digests:
            self._digests[id(pixels)] = _digest(pixels.tobytes(), str(pixels.shape))
        return self._digests[id(pixels)]

    def texture(self, plan: TexturePlan) -> moderngl.Texture:
        pixels = self.pixels(plan)
        content = self._content(pixels)

        def upload() -> moderngl.Texture:
            h, w = pixels.shape[:2]
            # GL's row 0 is t = 0, the bottom of the image: flip so uv (0,0) is the bottom-left corner.
            tex = self.gl.texture((w, h), 4, np.ascontiguousarray(pixels[::-1]).tobytes(), dtype="f4")
            if plan.mipmaps:
                tex.build_mipmaps()
                self.built["mipmaps"] += 1
                for k, level in list(enumerate(mip_debug_levels(plan) or []))[1:]:  # its own colour per level
                    tex.write(np.ascontiguousarray(level).tobytes(), level=k)
            return tex

        return self.cached(("texture", content, plan.mipmaps), upload)

    def prefiltered(self, plan: TexturePlan):
        """03: the student's pyramid, RIP map or summed-area table for this texture, built by the numpy hook
        `plan.builder` on the linear pixels in GL's layout, uploaded once per content and hook file version."""
        from framework.gpu import prefiltered

        if self.hooks is None:
            raise TexglError(f"this scene needs the hook file {plan.builder}, and no hook folder was given")
        path = self.hooks(plan.builder)
        pixels = self.pixels(plan)
        key = (plan.prefiltered, self._content(pixels), str(path), _stamp(path))
        debug = mip_debug_levels(plan) if plan.prefiltered == "mip_pyramid" else None
        return self.cached(key, lambda: prefiltered.build(self.gl, plan.prefiltered,
                                                           np.ascontiguousarray(pixels[::-1]), path, debug,
                                                           self.python_hooks or prefiltered.call_python))

    def sampler(self, plan: TexturePlan) -> moderngl.Sampler:
        # 02's hook filters read texels with texelFetch: the sampler's state does not reach them. 03's read the
        # pyramid and the atlas by GL's own LINEAR, with the state prefilter_support.glsl assumes.
        if plan.prefiltered:
            from framework.gpu.prefiltered import SAMPLERS

            filt, repeat = SAMPLERS[plan.prefiltered].filter, SAMPLERS[plan.prefiltered].repeat
        else:
            filt = _GL_FILTER.get(plan.filter, (moderngl.NEAREST, moderngl.NEAREST))
            repeat = plan.wrap == "repeat"
        key = ("sampler", filt, repeat, plan.anisotropy)
        return self.cached(key, lambda: self.gl.sampler(filter=filt, repeat_x=repeat, repeat_y=repeat,
                                                         anisotropy=plan.anisotropy))

    def content_digest(self, pixels: np.ndarray) -> str:
        """A cached texture's pixels by content, for a unit's cache keys (what it derives from them)."""
        return self._content(pixels)

    def hook_version(self, hook: str) -> tuple[str, str]:
        """(path, content digest) of a hook file, for the cache key of what it builds."""
        if self.hooks is None:
            raise TexglError(f"this scene needs the hook file {hook}, and no hook folder was given")
        path = self.hooks(hook)
        return str(path), _stamp(path)

    def run_python_hook(self, hook: str, function: str, *args: object) -> object:
        """A student's numpy hook `function` of the file `hook` ("assignment/file"): in the grader's sandbox when
        the grader renders (`python_hooks`), in this process otherwise."""
        from framework.hooks import call_python

        if self.hooks is None:
            raise TexglError(f"this scene needs the hook file {hook}, and no hook folder was given")
        return (self.python_hooks or call_python)(self.hooks(hook), function, *args)

    # Programs: one per distinct composed source.
    def program(self, plan: ProgramPlan) -> moderngl.Program:
        search = {}
        for hook in plan.hooks:
            if self.hooks is None:
                raise TexglError(f"this scene needs the hook file {hook}, and no hook folder was given")
            search[f"hooks/{Path(hook).name}"] = self.hooks(hook)
        vertex, fragment = self._sources(plan, search)
        key = ("program", _digest(vertex.text, fragment.text))
        return self.cached(key, lambda: compile_program(self.gl, vertex, fragment), framework_owned=not plan.hooks)

    def _sources(self, plan: ProgramPlan, search: dict[str, Path]) -> tuple[Source, Source]:
        """The composed sources, again only when a piece's file changed (a student edits a hook between
        frames in `texgl view`); otherwise a steady frame would re-read and re-hash every piece."""
        key = (plan, tuple(sorted(search.items())))
        hit = self._composed.get(key)
        if hit is not None and all(_stamp(f) == stamp for f, stamp in hit[2]):
            return hit[0], hit[1]
        vertex = compose(list(plan.vertex_pieces), defines=dict(plan.defines), search=search)
        fragment = compose(list(plan.pieces), defines=dict(plan.defines), search=search)
        stamps = tuple((f, _stamp(f)) for f in {*vertex.files, *fragment.files})
        self._composed[key] = (vertex, fragment, stamps)
        return vertex, fragment

    def framebuffer(self, size: tuple[int, int]) -> moderngl.Framebuffer:
        key = ("framebuffer", size)
        return self.cached(key, lambda: self.gl.framebuffer(
            color_attachments=[self.gl.renderbuffer(size, 4, dtype="f4")],
            depth_attachment=self.gl.depth_renderbuffer(size)))


# Vertex attributes beyond position | normal | uv (Mesh.interleaved's order): their format and names.
ATTRIBUTES = {"tangents": ("3f 3f", ("in_tangent_u", "in_tangent_v")),
              "normal_derivatives": ("3f 3f", ("in_normal_u", "in_normal_v"))}


def vertex_layout(attributes: tuple[str, ...]) -> tuple[str, ...]:
    """The vertex array's format and attribute names for a mesh with these extra attributes."""
    formats, names = ["3f 3f 2f"], ["in_position", "in_normal", "in_uv"]
    for a in attributes:
        formats.append(ATTRIBUTES[a][0])
        names.extend(ATTRIBUTES[a][1])
    return (" ".join(formats), *names)


def release(made: object) -> None:
    """Release a GL object, or each one a cached entry holds (a tuple of buffers, a prefiltered resource)."""
    if isinstance(made, (tuple, list)):
        for part in made:
            release(part)
    elif hasattr(made, "release"):
        made.release()
    elif hasattr(made, "__dataclass_fields__"):
        for name in made.__dataclass_fields__:
            release(getattr(made, name))


def compile_program(gl: moderngl.Context, vertex: Source, fragment: Source) -> moderngl.Program:
    try:
        return gl.program(vertex_shader=vertex.text, fragment_shader=fragment.text)
    except moderngl.Error as error:
        log = str(error)
        if "vertex_shader" in log.split("=====")[0]:
            raise vertex.explain(log, "vertex") from None
        raise fragment.explain(log, "fragment") from None


__all__ = ["Resources", "ShaderError", "texture_pixels"]
