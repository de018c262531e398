"""Scene description (plain data, no GL): nodes, cameras, lights, materials, scene files."""

from .camera import Camera
from .light import Light
from .material import MATERIAL_NAMES, Material
from .node import Node
from .scene import DrawItem, Param, Scene, View, default_light
from .loader import build_scene, load_scene

__all__ = ["Camera", "Light", "Material", "MATERIAL_NAMES", "Node", "Scene", "View", "Param", "DrawItem",
           "default_light", "load_scene", "build_scene"]
