"""Scenes: TOML files validated into frozen dataclasses (`load_scene`)."""

from framework.scene.load import load_scene, parse_scene
from framework.scene.schema import Camera, Light, Material, Object, Scene, Texture, Transform

__all__ = ["load_scene", "parse_scene", "Camera", "Light", "Material", "Object", "Scene", "Texture", "Transform"]
