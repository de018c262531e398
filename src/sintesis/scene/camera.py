"""Cameras (chapter 4): lookAt, perspective and parallel projections, fit to bounds."""

from __future__ import annotations

import math

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike

from .. import transforms as T
from ..errors import ParameterError
from .arguments import checked_init

PROJECTIONS = ("perspective", "ortho")


@checked_init
@dataclass
class Camera:
    """A camera in the book's terms: eye, target (the point looked at), up.

    ``fovy`` is the full vertical angle in degrees (as scene files write it).
    An orthographic camera uses ``left/right/bottom/top`` when given; else a
    view of half-height ``ortho_height`` centred on the view axis, with the
    width following the viewport's aspect (C4.4).
    """

    projection: str = "perspective"
    eye: tuple[float, float, float] = (4.0, 3.0, 5.0)
    target: tuple[float, float, float] = (0.0, 0.0, 0.0)
    up: tuple[float, float, float] = (0.0, 1.0, 0.0)
    fovy: float = 45.0
    near: float = 0.1
    far: float = 100.0
    left: float | None = None
    right: float | None = None
    bottom: float | None = None
    top: float | None = None
    ortho_height: float = 1.0

    def __post_init__(self):
        if self.projection not in PROJECTIONS:
            raise ParameterError(f"camera projection {self.projection!r}: expected 'perspective' or 'ortho'")
        for k in ("eye", "target", "up"):
            try:
                a = np.asarray(getattr(self, k), dtype=np.float64).reshape(-1)
            except (TypeError, ValueError):
                a = np.empty(0)
            if a.shape != (3,) or not np.all(np.isfinite(a)) or np.abs(a).max() > 1e30:
                raise ParameterError(f"camera: {k}: expected 3 finite numbers (|x| ≤ 1e30), got {getattr(self, k)!r}")
            setattr(self, k, tuple(float(x) for x in a))
        for k in ("fovy", "near", "far", "ortho_height", "left", "right", "bottom", "top"):
            v = getattr(self, k)
            if v is None and k in ("left", "right", "bottom", "top"):
                continue
            if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)) or np.isnan(v) or \
                    (k != "far" and not np.isfinite(v)):
                key = "height" if k == "ortho_height" else k  # the scene file's name for it
                raise ParameterError(f"camera: {key}: expected a finite number, got {v!r}")
            setattr(self, k, float(v))
        self.validate()

    def validate(self) -> None:
        """Raise a ParameterError if the camera cannot make a view (eye on target, near ≥ far, a plane not finite …)."""
        for k in ("near", "far", "fovy", "ortho_height", "left", "right", "bottom", "top"):
            v = getattr(self, k)
            if v is not None and not (isinstance(v, (int, float)) and math.isfinite(v)):
                # An infinite far plane would need its own projection matrix (and every technique that
                # fits a light or a volume to the view frustum would meet infinity): refused instead.
                hint = " (an infinite far plane is not supported: give a large one such as 1e6)" if k == "far" else ""
                key = "height" if k == "ortho_height" else k  # the scene file's name for it
                raise ParameterError(f"camera: {key} must be a finite number, got {v!r}{hint}")
        d = np.subtract(self.target, self.eye)
        if np.linalg.norm(d) == 0:
            raise ParameterError("camera: eye and target are the same point")
        if np.linalg.norm(np.cross(d / np.linalg.norm(d), self.up)) < 1e-6:
            raise ParameterError("camera: up is parallel to the view direction (or zero)")
        if self.projection == "perspective":
            if self.near <= 0:
                raise ParameterError(f"camera: near must be > 0 for a perspective camera, got {self.near:g}")
            if not 0 < self.fovy < 180:
                raise ParameterError(f"camera: fovy must be in (0, 180) degrees, got {self.fovy:g}")
        if self.near >= self.far:
            raise ParameterError(f"camera: near must be < far, got near={self.near:g} far={self.far:g}")
        explicit = [self.left, self.right, self.bottom, self.top]
        if self.projection == "ortho" and any(v is not None for v in explicit):
            if any(v is None for v in explicit):
                raise ParameterError("camera: an ortho camera needs all of left, right, bottom, top (or none)")
            if self.left == self.right or self.bottom == self.top:
                raise ParameterError("camera: ortho needs left ≠ right and bottom ≠ top")

    def view_matrix(self) -> np.ndarray:
        """Eq 4.1's matrix for eye, target and up (computed again only when one of them changes)."""
        key = (self.eye, self.target, self.up)
        if not all(type(v) is tuple for v in key):
            return T.look_at(*key)
        cached = self.__dict__.get("_view")
        if cached is None or cached[0] != key:
            cached = self.__dict__["_view"] = (key, T.look_at(*key))
        return cached[1].copy()

    def projection_matrix(self, aspect: float) -> np.ndarray:
        """The projection matrix (eq 4.2 or 4.3) at this width / height ``aspect``."""
        if self.projection == "perspective":
            return T.perspective(np.radians(self.fovy), aspect, self.near, self.far)
        if self.left is not None:
            return T.ortho(self.left, self.right, self.bottom, self.top, self.near, self.far)
        h = self.ortho_height
        return T.ortho(-h * aspect, h * aspect, -h, h, self.near, self.far)

    @property
    def distance(self) -> float:
        """Distance from the eye to the target."""
        return float(np.linalg.norm(np.subtract(self.eye, self.target)))

    def with_(self, **changes) -> "Camera":
        """A copy with some fields changed, checked as a new camera: ``cam.with_(fovy=30)``."""
        return replace(self, **changes)

    def fit(self, lo: "ArrayLike", hi: "ArrayLike", aspect: float = 1.0, margin: float = 1.05) -> "Camera":
        """The same view direction, moved and sized so the box [lo, hi] is whole in view.

        The target moves to the box's centre. A perspective camera's eye moves
        along its view axis to the least distance at which every corner of the
        box is inside both the vertical and the horizontal angle; a parallel
        camera's half-height becomes the largest extent of the corners seen
        along the view axis (explicit left/right/bottom/top are replaced).
        """
        lo, hi = np.asarray(lo, float), np.asarray(hi, float)
        centre = (lo + hi) / 2
        radius = max(float(np.linalg.norm(hi - lo)) / 2, 1e-6) * margin
        direction = np.subtract(self.eye, self.target)
        direction = direction / np.linalg.norm(direction)
        box = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
        if self.projection == "perspective":
            # Tight fit: put the eye on the view axis through the box centre at the
            # least distance D at which every corner is inside both half-angles.
            tan_v = np.tan(np.radians(self.fovy) / 2) / margin
            tan_h = tan_v * aspect
            axes = self.with_(eye=tuple(centre + direction), target=tuple(centre)).view_matrix()[:3, :3]
            rel = (box - centre) @ axes.T.astype(np.float64)  # x right, y up, z towards the eye
            dist = float(np.max(rel[:, 2] + np.maximum(np.abs(rel[:, 0]) / tan_h, np.abs(rel[:, 1]) / tan_v)))
            dist = max(dist, radius * 1e-3)
            depth = dist - rel[:, 2]
            near = max(float(depth.min()) * 0.9, dist * 1e-3)
            return self.with_(eye=tuple(centre + direction * dist), target=tuple(centre), near=near,
                              far=float(depth.max()) * 1.1 + 1e-6)
        # Parallel: fit the box's corners as seen along the view axis (tighter than the sphere).
        dist = radius * 3
        cam = self.with_(eye=tuple(centre + direction * dist), target=tuple(centre), left=None, right=None,
                         bottom=None, top=None, near=dist - radius * 1.5, far=dist + radius * 1.5)
        v = np.c_[box, np.ones(len(box))] @ cam.view_matrix().T.astype(np.float64)
        half_w = np.abs(v[:, 0]).max() * margin
        half_h = np.abs(v[:, 1]).max() * margin
        return cam.with_(ortho_height=float(max(half_h, half_w / aspect, 1e-6)))

    def as_projection(self, projection: str) -> "Camera":
        """Switch parallel ⇄ perspective keeping what is at the target the same size (Exercise 4.3).

        The camera matrix (eye, target, up) is untouched: only the projection
        changes. The parallel view's half-height equals the perspective
        frustum's half-height at the target's distance.
        """
        if projection == self.projection:
            return self
        d = self.distance
        if projection == "ortho":
            h = d * np.tan(np.radians(self.fovy) / 2) if self.left is None else None
            if h is None:
                raise ParameterError("as_projection: camera already has explicit bounds")
            return self.with_(projection="ortho", ortho_height=float(h), left=None, right=None, bottom=None, top=None)
        h = self.ortho_height if self.left is None else (self.top - self.bottom) / 2
        fovy = float(np.degrees(2 * np.arctan(h / d)))
        return self.with_(projection="perspective", fovy=fovy, near=max(self.near, d * 1e-3), left=None,
                          right=None, bottom=None, top=None)
