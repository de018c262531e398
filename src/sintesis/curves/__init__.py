"""Curves and surfaces (chapter 11): Hermite, Bézier, B-spline, Catmull-Rom, bicubic patches, the teapot.

Curves (objects with ``point(u)``, ``derivative(u, order)``, ``domain``,
``point_at(s)`` for constant speed):

- :class:`Hermite`, :func:`hermite` — Q(u) = U·M_H·[P1 P4 R1 R4]ᵀ (eq 11.11), u ∈ [0, 1].
- :class:`Bezier`, :func:`bezier` — any degree (n + 1 points, degree n): matrix form
  U·M_B·G_B for cubics (eq 11.17), de Casteljau otherwise; :func:`bezier_bernstein`
  is the Bernstein sum (eq 11.22).
- :class:`BSpline`, :func:`bspline` — uniform cubic B-spline (eq 11.26), open or
  closed, u ∈ [0, number of segments].
- :class:`CatmullRom`, :func:`catmull_rom` — interpolating spline through points.
- :class:`HermiteSpline` — piecewise Hermite through points with tangents.
- :func:`solenoid`, :func:`solenoid_curve` — figure 11.1.
- :func:`continuity` — which of C0, C1, C2, G0, G1 hold at a join, with the gaps.
- :func:`arc_length_table`, :func:`point_at` — arc-length reparameterisation.
- :func:`curve_mesh`, :func:`polygon_mesh`, :func:`points_mesh`,
  :func:`control_net_mesh` — line meshes for drawing (C11.7); :func:`tube_mesh`.

Surfaces are in :mod:`sintesis.curves.surfaces` (``hermite_patch``,
``bezier_patch``, ``bspline_patch`` → :class:`~sintesis.geometry.Mesh`), the
teapot in :mod:`sintesis.curves.teapot` (also ``make_primitive("teapot")``).

Parameters outside a curve's domain raise :class:`~sintesis.errors.CurveError`
(a :class:`~sintesis.errors.ParameterError`); values within 1e-9 of the
domain's length beyond an end are clamped to it, so rounding never raises.
"""

from . import surfaces
from .arclength import ArcLengthTable, arc_length_table, point_at
from .basis import M_B, M_BS, M_CR, M_H, M_HB, matrix_form, power_row
from .bezier import Bezier, bernstein, bernstein_matrix, bezier, bezier_bernstein, de_casteljau
from .bspline import BSpline, bspline
from .catmull_rom import CatmullRom, catmull_rom
from .continuity import Continuity, continuity
from .curve import Curve
from .drawing import control_net_mesh, curve_mesh, points_mesh, polygon_mesh, tube_mesh
from .hermite import Hermite, HermiteSpline, hermite
from .solenoid import solenoid, solenoid_curve

__all__ = [
    "surfaces", "Curve", "Hermite", "HermiteSpline", "Bezier", "BSpline", "CatmullRom",
    "hermite", "bezier", "bezier_bernstein", "de_casteljau", "bernstein", "bernstein_matrix",
    "bspline", "catmull_rom", "continuity", "Continuity", "arc_length_table", "ArcLengthTable", "point_at",
    "solenoid", "solenoid_curve", "curve_mesh", "polygon_mesh", "points_mesh", "control_net_mesh", "tube_mesh",
    "M_H", "M_HB", "M_B", "M_BS", "M_CR", "power_row", "matrix_form",
]
