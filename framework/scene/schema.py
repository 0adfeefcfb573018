"""What a scene is, as frozen dataclasses. Every field has been validated by `load.py` before it gets here.

Conventions: right-handed world, z up by default; colours are linear RGB; angles in degrees in files.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

Vec3 = tuple[float, float, float]

SHAPES = ("plane", "cube", "sphere", "cylinder", "torus", "teapot", "obj")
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


@dataclass(frozen=True)
class Camera:
    kind: str = "perspective"
    eye: Vec3 = (0.0, -4.0, 2.0)
    target: Vec3 = (0.0, 0.0, 0.0)
    up: Vec3 = (0.0, 0.0, 1.0)
    fov: float = 45.0  # vertical, degrees (perspective)
    height: float = 2.0  # visible height in world units (orthographic)
    near: float = 0.1
    far: float = 100.0


@dataclass(frozen=True)
class Light:
    kind: str = "directional"
    direction: Vec3 = (-0.4, -0.6, -1.0)  # directional: the way the light travels
    position: Vec3 = (0.0, 0.0, 5.0)  # point
    colour: Vec3 = (1.0, 1.0, 1.0)
    intensity: float = 1.0


@dataclass(frozen=True)
class Texture:
    """An image file or a procedural image, how it is mapped onto the surface, and how it is filtered."""

    image: Path | None = None  # resolved against the scene file's folder
    procedural: str | None = None
    params: tuple[tuple[str, object], ...] = ()  # procedural parameters, sorted by name
    mapping: str = "uv"
    repeat: tuple[float, float] = (1.0, 1.0)  # tiling: the slides' s, per axis
    filter: str = "gl_linear"
    wrap: str = "repeat"
    anisotropy: float = 16.0  # gl_anisotropic only
    derivatives: str = "auto"  # 03's filters only
    lod_bias: float = 0.0  # added to λ (GL 4.6 §8.14.1's bias), for the filters that minify through mip levels

    @property
    def uses_hooks(self) -> bool:
        return self.mapping != "uv" or self.filter not in GL_FILTERS


@dataclass(frozen=True)
class Material:
    shading: str = "lambert"
    colour: Vec3 = (1.0, 1.0, 1.0)
    ambient: float = 0.15
    specular: float = 0.4  # phong
    shininess: float = 32.0  # phong
    texture: Texture | None = None


@dataclass(frozen=True)
class Transform:
    translate: Vec3 = (0.0, 0.0, 0.0)
    rotate: Vec3 = (0.0, 0.0, 0.0)  # degrees about x, then y, then z (extrinsic)
    scale: Vec3 = (1.0, 1.0, 1.0)


@dataclass(frozen=True)
class Object:
    shape: str
    params: tuple[tuple[str, object], ...] = ()  # the shape builder's parameters, sorted by name
    file: Path | None = None  # obj
    transform: Transform = field(default_factory=Transform)
    material: Material = field(default_factory=Material)


@dataclass(frozen=True)
class Scene:
    path: Path
    size: tuple[int, int] = (512, 512)  # width, height in pixels
    background: Vec3 = (0.05, 0.05, 0.06)
    assignment: str | None = None  # whose hooks render this scene by default
    camera: Camera = field(default_factory=Camera)
    lights: tuple[Light, ...] = (Light(),)
    objects: tuple[Object, ...] = ()
