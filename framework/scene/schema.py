"""What a scene is, as frozen dataclasses, and what each key of a scene file may hold.

Each field that a scene file sets says so in its metadata: `key` (the TOML name, the field's own by default) with
the `kind` of value it holds (framework/scene/values.py), a `table` or an array of `tables` (with their `limit`)
of a nested dataclass, or the `params` of the shape or procedure named by the field `of`. `load.py` reads a file
by walking these fields, so every key is checked by its kind, and the tests walk them to try bad values on each.

Conventions: right-handed world, z up by default; colours are linear RGB; angles in degrees in files.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from framework.hookspec import HOOKS
from framework.scene.params import PROCEDURAL_PARAMS, SHAPE_PARAMS
from framework.scene.values import Boolean, Choice, File, Integer, Kind, Number, Vector

Vec3 = tuple[float, float, float]

SHAPES = tuple(SHAPE_PARAMS)
PROCEDURES = tuple(PROCEDURAL_PARAMS)
SHADINGS = ("unlit", "lambert", "phong")
LIGHTS = ("directional", "point")
CAMERAS = ("perspective", "orthographic")
# Where texture coordinates come from. "uv" is the mesh's own; the others are the slides' intermediate
# functions ("fonction intermédiaire"), computed per fragment from the object-space position by hooks.
MAPPINGS = ("uv", "planar", "cylinder", "cylinder_atan", "sphere")
# How the texture is reconstructed. gl_* use GL's own sampler; the others run an assignment's hooks:
# tiling (01_mapping's tile_index), nearest, bilinear and hermite (02_reconstruction); mip_nearest, trilinear,
# rip and sat (03_prefiltering: the numpy hooks build the prefiltered texture, the GLSL hooks sample it).
FILTERS = ("gl_nearest", "gl_linear", "gl_trilinear", "gl_anisotropic", "tiling", "nearest", "bilinear", "hermite",
           "mip_nearest", "trilinear", "rip", "sat")
GL_FILTERS = tuple(f for f in FILTERS if f.startswith("gl_"))
MIP_FILTERS = ("gl_trilinear", "gl_anisotropic")
WRAPS = ("repeat", "clamp")
# 03_prefiltering: the prefiltered resource each of its filters samples (built only when some material uses it)
PREFILTERED = {"mip_nearest": "mip_pyramid", "trilinear": "mip_pyramid", "rip": "rip_map", "sat": "sat"}
# Where a prefiltered filter's st derivatives come from: dFdx/dFdy ("auto"), or 03's seamless_gradients
# (Tarini's two u's: "tarini"), which removes the seam's line of the coarsest level.
DERIVATIVES = ("auto", "tarini")
# The filters whose level of detail a bias shifts: those that pick mip levels from λ.
LOD_FILTERS = ("gl_trilinear", "gl_anisotropic", "mip_nearest", "trilinear")
MAX_LOD_BIAS = 16.0  # GL's MAX_TEXTURE_LOD_BIAS is at least 2; llvmpipe and GPU drivers give 16 or more
ASSIGNMENTS = tuple(sorted({hook.assignment for hook in HOOKS.values()}))

MAX_SIDE = 8192  # pixels per side of a render: a float32 RGBA target of 8192² is already 1 GiB
MAX_LIGHTS = 8  # lighting.glsl's TEXGL_MAX_LIGHTS
MAX_OBJECTS = 256

# Kinds that several keys share.
RENDER_SIZE = Vector(2, Integer(1, MAX_SIDE))
POINT = Vector(3, Number())
DIRECTION = Vector(3, Number(), nonzero=True)
COLOUR = Vector(3, Number(0))  # linear RGB, may exceed 1 (HDR)
POSITIVE = Number(0, low_open=True)
NON_NEGATIVE = Number(0)


REQUIRED = object()  # a key with no default: the file must give it


def key(default: Any, kind: Kind, name: str | None = None) -> Any:
    """A key holding one value of `kind` (`name`: the TOML key, when it is not the field's name)."""
    metadata = {"kind": kind, "key": name}
    return field(metadata=metadata) if default is REQUIRED else field(default=default, metadata=metadata)


def table(cls: type, *, optional: bool = False) -> Any:
    """A nested table read as `cls`; absent, `cls()`, or None when `optional`."""
    if optional:
        return field(default=None, metadata={"table": cls})
    return field(default_factory=cls, metadata={"table": cls})


def tables(cls: type, limit: int, default: tuple = ()) -> Any:
    """An array of tables ([[name]]) read as `cls`, at most `limit` of them."""
    return field(default=default, metadata={"tables": cls, "limit": limit})


def params(of: str, owners: dict) -> Any:
    """The `params` table of the shape or procedure that the field `of` names: `owners` maps each name to its
    parameters (params.py's SHAPE_PARAMS, PROCEDURAL_PARAMS)."""
    return field(default=(), metadata={"params": owners, "of": of})


@dataclass(frozen=True)
class Camera:
    kind: str = key("perspective", Choice(CAMERAS), "type")
    eye: Vec3 = key((0.0, -4.0, 2.0), POINT)
    target: Vec3 = key((0.0, 0.0, 0.0), POINT)
    up: Vec3 = key((0.0, 0.0, 1.0), DIRECTION)
    fov: float = key(45.0, Number(0, 180, low_open=True, high_open=True))  # vertical, degrees (perspective)
    height: float = key(2.0, POSITIVE)  # visible height in world units (orthographic)
    near: float = key(0.1, POSITIVE)
    far: float = key(100.0, POSITIVE)


@dataclass(frozen=True)
class Shadow:
    """04_bump: a directional light's shadow map (framework/features/shadow/): an orthographic depth image of the
    square of half-width `extent` around the camera's target, seen along the light."""

    size: int = key(1024, Integer(16, 4096))  # texels per side
    extent: float = key(4.0, POSITIVE)  # world units
    bias: float = key(0.02, NON_NEGATIVE)  # world units a surface must lie beyond the map's depth to be shadowed


@dataclass(frozen=True)
class Light:
    kind: str = key("directional", Choice(LIGHTS), "type")
    direction: Vec3 = key((-0.4, -0.6, -1.0), DIRECTION)  # directional: the way the light travels
    position: Vec3 = key((0.0, 0.0, 5.0), POINT)  # point
    colour: Vec3 = key((1.0, 1.0, 1.0), COLOUR)
    intensity: float = key(1.0, NON_NEGATIVE)
    shadow: Shadow | None = table(Shadow, optional=True)  # directional lights only


@dataclass(frozen=True)
class Texture:
    """An image file or a procedural image, how it is mapped onto the surface, and how it is filtered."""

    image: Path | None = key(None, File())  # resolved against the scene file's folder
    procedural: str | None = key(None, Choice(PROCEDURES))
    params: tuple[tuple[str, object], ...] = params("procedural", PROCEDURAL_PARAMS)  # sorted by name
    mapping: str = key("uv", Choice(MAPPINGS))
    repeat: tuple[float, float] = key((1.0, 1.0), Vector(2, POSITIVE))  # tiling: the slides' s, per axis
    filter: str = key("gl_linear", Choice(FILTERS))
    wrap: str = key("repeat", Choice(WRAPS))
    anisotropy: float = key(16.0, Number(1, 16))  # gl_anisotropic only
    derivatives: str = key("auto", Choice(DERIVATIVES))  # 03's filters only
    # added to λ (GL 4.6 §8.14.1's bias), for the filters that minify through mip levels
    lod_bias: float = key(0.0, Number(-MAX_LOD_BIAS, MAX_LOD_BIAS))

    @property
    def uses_hooks(self) -> bool:
        return self.mapping != "uv" or self.filter not in GL_FILTERS


# 04_bump: how a bump map's height derivatives come (the slides' two ways): the numpy hook height_gradients
# computes them once ("précalcul") into a texture, or the fragment stage differences the heights per pixel.
BUMP_DERIVATIVES = ("precomputed", "on_the_fly")
BUMP_MAPPINGS = ("uv",)  # the mesh's own uv: the only one the tangent frames (P_u, P_v) are the derivatives along
MAX_TESSELLATION = 32  # triangles cut into at most 32² for displacement (the scene's vertex cap applies too)


@dataclass(frozen=True)
class Bump:
    """04_bump: a height field on the surface, d = scale × the image's value (its red channel, linear), in object
    units along the normal: a bump map perturbs the normal only; with `displace` the vertices move too."""

    image: Path | None = key(None, File())
    procedural: str | None = key(None, Choice(PROCEDURES))
    params: tuple[tuple[str, object], ...] = params("procedural", PROCEDURAL_PARAMS)
    scale: float = key(0.05, Number(-10, 10))  # negative: dents
    mapping: str = key("uv", Choice(BUMP_MAPPINGS))
    repeat: tuple[float, float] = key((1.0, 1.0), Vector(2, POSITIVE))
    wrap: str = key("repeat", Choice(WRAPS))
    derivatives: str = key("precomputed", Choice(BUMP_DERIVATIVES))
    displace: bool = key(False, Boolean())
    tessellation: int = key(1, Integer(1, MAX_TESSELLATION))  # each triangle cut into tessellation² (displace)
# 07_solid: a solid texture, the colour as a function of the object-space point (slides "Textures 3D"): a procedure
# on the framework's noise, or a 3D table (a volume file); it replaces a 2D texture's albedo.
SOLID_PROCEDURES = ("turbulence", "marble", "wood", "volume")  # solid_support.glsl's SOLID_* numbers, in order
# clamp: the solution's frequency clamping (octave_limit); none: every octave; supersample: samples² unclamped
# points spread over the pixel's footprint (the brute-force filter clamping is measured against)
SOLID_FILTERS = ("clamp", "none", "supersample")
MAX_OCTAVES = 16  # solid_support.glsl's TEXGL_MAX_OCTAVES


@dataclass(frozen=True)
class Solid:
    procedure: str = key("marble", Choice(SOLID_PROCEDURES))
    scale: Vec3 = key((1.0, 1.0, 1.0), Vector(3, POSITIVE, broadcast=True))  # the point is scaled by this first
    octaves: float = key(6.0, Number(0, MAX_OCTAVES))
    frequency: float = key(4.0, NON_NEGATIVE)  # marble: radians per unit along x; wood: rings per unit of radius
    amplitude: float = key(2.0, NON_NEGATIVE)  # the turbulence's weight in the phase
    colour_a: Vec3 = key((0.2, 0.2, 0.25), COLOUR)  # at the procedure's value 0
    colour_b: Vec3 = key((0.9, 0.88, 0.85), COLOUR)  # at 1
    volume: Path | None = key(None, File())  # procedure "volume": a .npy (D, H, W[, C]) or an image of slices
    wrap: str = key("repeat", Choice(WRAPS))  # the volume's
    filter: str = key("clamp", Choice(SOLID_FILTERS))
    samples: int = key(4, Integer(1, 16))  # supersample: per axis


# 05_environment: a mirror-like material reflects an environment, looked up in a cube map (its six faces) or in a
# sphere map, either captured from the scene around the object's centre or read from files.
ENVIRONMENT_LOOKUPS = ("cube", "sphere")
MAX_CUBE_SIZE = 2048  # texels per cube face side: six float32 RGBA faces of 2048² are already 400 MiB


@dataclass(frozen=True)
class CubeFaces:
    """Six face images, GL's faces (GL 4.6 table 8.19) with each file's top row as the face's t = 0 row; all six
    are needed (load.py checks, after each file)."""

    positive_x: Path | None = key(None, File())
    negative_x: Path | None = key(None, File())
    positive_y: Path | None = key(None, File())
    negative_y: Path | None = key(None, File())
    positive_z: Path | None = key(None, File())
    negative_z: Path | None = key(None, File())


@dataclass(frozen=True)
class Reflection:
    """The colour becomes mix(shaded, environment(R), F): F = reflectivity, or Schlick's Fresnel term from it."""

    reflectivity: float = key(1.0, Number(0, 1))
    lookup: str = key("cube", Choice(ENVIRONMENT_LOOKUPS))
    fresnel: bool = key(False, Boolean())  # F = k + (1 − k)(1 − cos θ)⁵ with k = reflectivity
    size: int = key(128, Integer(4, MAX_CUBE_SIZE))  # a cube face's side in texels (the sphere map's is 2×)
    centre: Vec3 | None = key(None, POINT)  # where the capture is made, in world space; absent: the object's
    # translate (a teapot's origin is at its base: give its middle)
    environment: Path | None = key(None, File())  # an equirectangular image (z up); absent, and no faces: captured
    faces: CubeFaces | None = table(CubeFaces, optional=True)

    @property
    def source(self) -> str:
        return "equirectangular" if self.environment else "faces" if self.faces else "capture"


@dataclass(frozen=True)
class Material:
    shading: str = key("lambert", Choice(SHADINGS))
    colour: Vec3 = key((1.0, 1.0, 1.0), COLOUR)
    ambient: float = key(0.15, NON_NEGATIVE)
    specular: float = key(0.4, NON_NEGATIVE)  # phong
    shininess: float = key(32.0, POSITIVE)  # phong
    texture: Texture | None = table(Texture, optional=True)
    bump: Bump | None = table(Bump, optional=True)
    solid: Solid | None = table(Solid, optional=True)
    reflection: Reflection | None = table(Reflection, optional=True)  # 05_environment


@dataclass(frozen=True)
class Transform:
    translate: Vec3 = key((0.0, 0.0, 0.0), POINT)
    rotate: Vec3 = key((0.0, 0.0, 0.0), POINT)  # degrees about x, then y, then z (extrinsic)
    scale: Vec3 = key((1.0, 1.0, 1.0), Vector(3, Number(nonzero=True), broadcast=True))  # a number: uniform


@dataclass(frozen=True)
class Object:
    shape: str = key(REQUIRED, Choice(SHAPES))
    params: tuple[tuple[str, object], ...] = params("shape", SHAPE_PARAMS)  # the builder's, sorted by name
    file: Path | None = key(None, File())  # obj
    transform: Transform = table(Transform)
    material: Material = table(Material)


# 06_antialiasing: how each pixel is sampled and filtered (framework/features/antialiasing/)
AA_PATTERNS = ("regular", "jittered", "random", "adaptive", "msaa")  # msaa: GL's multisampling, the peer
AA_FILTERS = ("box", "tent", "gaussian", "lanczos")  # antialiasing_support.glsl's FILTER_*, in this order
AA_MAX_LEVEL = 4  # adaptive: 2^4 × 2^4 = 256 samples in a pixel at most


@dataclass(frozen=True)
class Antialiasing:
    pattern: str = key("jittered", Choice(AA_PATTERNS))
    samples: int = key(16, Integer(1, 256))  # per pixel; regular and jittered: a square n²; msaa: 2, 4, 8 or 16
    filter: str = key("box", Choice(AA_FILTERS))
    radius: float = key(0.5, Number(0, 4, low_open=True))  # the filter's support, in pixels (box ½: the pixel)
    threshold: float = key(0.1, NON_NEGATIVE)  # adaptive: subdivide where adjacent samples differ by more
    levels: tuple[int, int] = key((1, 2), Vector(2, Integer(0, AA_MAX_LEVEL)))  # adaptive: (min, max)
    seed: int = key(0, Integer(0, 2**31 - 1))  # jittered and random
    # jittered and random: each pixel of a tile × tile block its own pattern (tile² × the passes, each masked to its
    # pixels); 1: one pattern in every pixel (the accumulation buffer's way)
    tile: int = key(1, Integer(1, 8))
    # adaptive: the pixels up to `spread` steps (left, right, down, up) from one adaptive_level subdivides subdivide
    # too; 0: only those it picks (the slides' rule)
    spread: int = key(0, Integer(0, 2))
    # adaptive: decide a level again, until nothing changes, for the pixels whose neighbours got finer samples;
    # false: one decision a level (the slides' rule as first stated)
    recheck: bool = key(True, Boolean())


@dataclass(frozen=True)
class Scene:
    path: Path  # the scene file (not a key: the loader gives it)
    size: tuple[int, int] = key((512, 512), RENDER_SIZE)  # width, height in pixels
    background: Vec3 = key((0.05, 0.05, 0.06), COLOUR)
    assignment: str | None = key(None, Choice(ASSIGNMENTS))  # whose hooks render this scene by default
    camera: Camera = table(Camera)
    lights: tuple[Light, ...] = tables(Light, MAX_LIGHTS, (Light(),))
    objects: tuple[Object, ...] = tables(Object, MAX_OBJECTS)
    antialiasing: Antialiasing | None = table(Antialiasing, optional=True)
