"""Polygonal modelling (chapter 2): mesh data, primitives, normals, strips, mesh files."""

from .mesh import Mesh, MODES
from .primitives import PRIMITIVES, make_primitive, cube, sphere, torus, cone, cylinder, plane
from .strips import stripify
from .io import load_mesh

__all__ = ["Mesh", "MODES", "PRIMITIVES", "make_primitive", "cube", "sphere", "torus", "cone",
           "cylinder", "plane", "stripify", "load_mesh"]
