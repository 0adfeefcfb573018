"""05_environment's plan data: where each reflective draw's environment comes from, and what it is looked up as."""

from __future__ import annotations

from dataclasses import dataclass, field

from framework.scene.schema import Object, Reflection

Vec3 = tuple[float, float, float]
CAPTURE = "environment_capture"  # the pass kind, and the counter of captures made (Resources.built)


@dataclass(frozen=True)
class EnvironmentSource:
    """One environment: captured from the scene at `centre`, or read from `files` (one equirectangular image, or
    six faces in GL's order); `size` is a face's side in texels. Objects with equal sources share one."""

    kind: str  # "capture", "equirectangular" or "faces" (schema.Reflection.source)
    size: int
    centre: Vec3 | None = None  # capture: the reflective object's centre, in world space
    files: tuple[str, ...] = ()
    where: str = field(default="", compare=False)  # the first object's key path, for errors: objects that share a
    # source share one entry


@dataclass(frozen=True)
class ReflectionDraw:
    """A reflective draw's uniforms and variant: its environment, its blend, its lookup."""

    source: EnvironmentSource
    reflectivity: float
    lookup: str  # "cube" or "sphere"
    fresnel: bool


@dataclass(frozen=True)
class EnvironmentPlan:
    """The scene's environments, each once, with whether some draw looks it up as a sphere map (then one is
    derived from its cube for the camera)."""

    sources: tuple[EnvironmentSource, ...]
    spheres: tuple[bool, ...]


def source_of(obj: Object, refl: Reflection, where: str) -> EnvironmentSource:
    if refl.environment is not None:
        return EnvironmentSource("equirectangular", refl.size, files=(str(refl.environment),), where=where)
    if refl.faces is not None:
        f = refl.faces
        files = (f.positive_x, f.negative_x, f.positive_y, f.negative_y, f.positive_z, f.negative_z)
        return EnvironmentSource("faces", refl.size, files=tuple(str(p) for p in files), where=where)
    centre = refl.centre if refl.centre is not None else obj.transform.translate
    return EnvironmentSource("capture", refl.size, centre=tuple(float(c) for c in centre), where=where)


def reflection_draw(obj: Object, index: int) -> ReflectionDraw | None:
    refl = obj.material.reflection
    if refl is None:
        return None
    return ReflectionDraw(source_of(obj, refl, f"objects[{index}].material.reflection"), refl.reflectivity,
                          refl.lookup, refl.fresnel)


def environment_plan(draws: list[ReflectionDraw]) -> EnvironmentPlan | None:
    if not draws:
        return None
    sources = tuple(dict.fromkeys(d.source for d in draws))
    return EnvironmentPlan(sources, tuple(any(d.lookup == "sphere" and d.source == s for d in draws)
                                          for s in sources))
