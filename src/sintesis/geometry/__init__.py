"""Polygonal modelling (chapter 2): mesh data, primitives, normals, strips, mesh files."""

from .mesh import Mesh, MODES, as_mesh
from .primitives import PRIMITIVES, make_primitive, cube, sphere, torus, cone, cylinder, plane
from .strips import stripify
from .io import load_mesh

__all__ = ["Mesh", "MODES", "as_mesh", "PRIMITIVES", "make_primitive", "cube", "sphere", "torus", "cone",
           "cylinder", "plane", "stripify", "load_mesh"]
