"""Interactive camera control: orbit, zoom, pan, dolly and Listing 10.1's views; plain maths, no GL.

The camera is the book's (eye, target, up) of chapter 4; every operation
returns a new :class:`~sintesis.scene.Camera`. Orbiting is a turntable
about the target: the azimuth turns about the world's up axis and the
elevation is kept short of the poles so lookAt never degenerates. The
parallel views of Listing 10.1 (front, top, side: the book's *alzado*,
*planta*, *perfil*) look along −Z, −Y and −X and are fitted to the scene's
bounds so the whole scene is visible at any aspect (Exercise 4.2).
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ParameterError
from ..scene.camera import Camera

MAX_ELEVATION = math.radians(89.0)
# view name → (direction from the target to the eye, up)
PARALLEL_VIEWS = {
    "front": ((0.0, 0.0, 1.0), (0.0, 1.0, 0.0)),   # alzado: looking along −Z
    "top": ((0.0, 1.0, 0.0), (0.0, 0.0, -1.0)),    # planta: looking down −Y, −Z at the top of the image
    "side": ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0)),    # perfil: looking along −X
}


def _unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64)
    n = np.linalg.norm(v)
    if n == 0:
        raise ParameterError("camera control: zero-length vector")
    return v / n


def _rotate(v: np.ndarray, axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues' rotation of ``v`` about the unit ``axis`` (right-handed)."""
    c, s = math.cos(angle), math.sin(angle)
    return v * c + np.cross(axis, v) * s + axis * np.dot(axis, v) * (1 - c)


def camera_basis(camera: Camera) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(right, true up, forward) of the camera in world space, as lookAt builds them (eq 4.1)."""
    f = _unit(np.subtract(camera.target, camera.eye))
    r = _unit(np.cross(f, camera.up))
    u = np.cross(r, f)
    return r, u, f


def orbit(camera: Camera, d_azimuth: float, d_elevation: float, world_up=None) -> Camera:
    """Turn the eye about the target: azimuth about ``world_up``, then elevation, in radians.

    Positive azimuth turns the eye counter-clockwise seen from above (the
    scene seems to turn clockwise); positive elevation raises the eye.
    """
    up = _unit(camera.up if world_up is None else world_up)
    target = np.asarray(camera.target, np.float64)
    offset = np.asarray(camera.eye, np.float64) - target
    dist = np.linalg.norm(offset)
    d = offset / dist
    elevation = math.asin(float(np.clip(np.dot(d, up), -1.0, 1.0)))
    horizontal = d - up * np.dot(d, up)
    if np.linalg.norm(horizontal) < 1e-9:
        # At a pole (a top view): the eye leaves it towards the bottom of the image.
        horizontal = -(np.asarray(camera.up, np.float64) - up * np.dot(camera.up, up))
        if np.linalg.norm(horizontal) < 1e-9:
            horizontal = np.cross(up, [1.0, 0.0, 0.0]) if abs(up[0]) < 0.9 else np.cross(up, [0.0, 0.0, 1.0])
    horizontal = _rotate(_unit(horizontal), up, d_azimuth)
    elevation = float(np.clip(elevation + d_elevation, -MAX_ELEVATION, MAX_ELEVATION))
    d = horizontal * math.cos(elevation) + up * math.sin(elevation)
    return camera.with_(eye=tuple(target + d * dist), up=tuple(up))


def units_per_pixel(camera: Camera, viewport_height: int) -> float:
    """World units one pixel spans at the target's distance (the frustum height over the pixels)."""
    if camera.projection == "ortho":
        h = camera.ortho_height if camera.left is None else (camera.top - camera.bottom) / 2
    else:
        h = camera.distance * math.tan(math.radians(camera.fovy) / 2)
    return 2.0 * h / max(1, int(viewport_height))


def pan(camera: Camera, dx: float, dy: float, viewport_height: int) -> Camera:
    """Slide eye and target so what was under the cursor follows a drag of (dx, dy) window pixels (y down)."""
    r, u, _ = camera_basis(camera)
    s = units_per_pixel(camera, viewport_height)
    move = (-r * dx + u * dy) * s
    return camera.with_(eye=tuple(np.add(camera.eye, move)), target=tuple(np.add(camera.target, move)))


def zoom(camera: Camera, factor: float) -> Camera:
    """Scale the view by ``factor`` (< 1 closer): the eye's distance for perspective, the half-height for parallel."""
    if not factor > 0:
        raise ParameterError(f"zoom factor must be > 0, got {factor!r}")
    if camera.projection == "ortho":
        if camera.left is not None:
            c = camera.with_(left=camera.left * factor, right=camera.right * factor,
                             bottom=camera.bottom * factor, top=camera.top * factor)
        else:
            c = camera.with_(ortho_height=camera.ortho_height * factor)
        return c
    target = np.asarray(camera.target, np.float64)
    offset = np.asarray(camera.eye, np.float64) - target
    new = target + offset * factor
    dist = float(np.linalg.norm(offset)) * factor
    # Keep near/far around the target so zooming never clips the scene away.
    near = min(camera.near, dist * 0.5)
    far = max(camera.far, dist * 2.0)
    return camera.with_(eye=tuple(new), near=near, far=far)


def parallel_view(name: str, lo, hi, aspect: float, template: Camera | None = None) -> Camera:
    """Listing 10.1's front / top / side parallel views, fitted so the whole box [lo, hi] is visible."""
    if name not in PARALLEL_VIEWS:
        raise ParameterError(f"parallel view {name!r}: expected one of {', '.join(PARALLEL_VIEWS)}")
    direction, up = PARALLEL_VIEWS[name]
    lo, hi = np.asarray(lo, np.float64), np.asarray(hi, np.float64)
    c = (lo + hi) / 2
    base = Camera(projection="ortho", eye=tuple(c + np.asarray(direction)), target=tuple(c), up=up)
    return base.fit(lo, hi, aspect=aspect)


def box_corners(lo, hi) -> np.ndarray:
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    return np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])


class CameraControl:
    """The viewer's camera state: the current camera, the one to go home to, and the mode.

    ``mode`` is ``"perspective"`` or one of the parallel views; the last
    perspective camera is kept so the menu's *Perspective* returns to it.
    """

    def __init__(self, camera: Camera, world_up=None, orbit_speed: float = math.radians(0.4),
                 key_angle: float = math.radians(5.0), zoom_step: float = 0.9):
        self.camera = camera
        self.home = camera
        self.world_up = tuple(_unit(camera.up if world_up is None else world_up))
        self.orbit_speed, self.key_angle, self.zoom_step = orbit_speed, key_angle, zoom_step
        self.mode = "perspective" if camera.projection == "perspective" else "parallel"
        self._perspective = camera if camera.projection == "perspective" else None
        self._fitted = False  # a parallel view not yet zoomed or panned: refit it on reshape

    def _set(self, camera: Camera, fitted: bool = False) -> Camera:
        self.camera = camera
        self._fitted = fitted
        if camera.projection == "perspective":
            self._perspective = camera
        return camera

    def orbit_pixels(self, dx: float, dy: float) -> Camera:
        """A drag of (dx, dy) window pixels (y down): right turns the scene right, up tilts it up."""
        if self.mode in PARALLEL_VIEWS:
            self.mode = "parallel"  # orbiting leaves the named view
        return self._set(orbit(self.camera, -dx * self.orbit_speed, dy * self.orbit_speed, self.world_up))

    def orbit_keys(self, key: str) -> Camera:
        """Orbit one step for an arrow key (``left``, ``right``, ``up``, ``down``)."""
        steps = {"left": (-1, 0), "right": (1, 0), "up": (0, 1), "down": (0, -1)}
        if key not in steps:
            raise ParameterError(f"orbit key {key!r}: expected left, right, up or down")
        a, e = steps[key]
        if self.mode in PARALLEL_VIEWS:
            self.mode = "parallel"
        return self._set(orbit(self.camera, a * self.key_angle, e * self.key_angle, self.world_up))

    def zoom(self, clicks: float) -> Camera:
        """Wheel clicks away from the user (positive) come closer."""
        return self._set(zoom(self.camera, self.zoom_step ** float(clicks)))

    def pan(self, dx: float, dy: float, viewport_height: int) -> Camera:
        """Move eye and target together by (dx, dy) pixels in the view plane."""
        return self._set(pan(self.camera, dx, dy, viewport_height))

    def view(self, name: str, lo, hi, aspect: float) -> Camera:
        """Switch to ``"perspective"`` or a parallel view of Listing 10.1."""
        if name == "perspective":
            self.mode = "perspective"
            return self._set(self._perspective or self.home.as_projection("perspective"))
        self.mode = name
        return self._set(parallel_view(name, lo, hi, aspect), fitted=True)

    def toggle_projection(self) -> Camera:
        """Parallel ⇄ perspective keeping the camera matrix (Exercise 4.3)."""
        if self.camera.projection == "perspective":
            self.mode = "parallel"
            return self._set(self.camera.as_projection("ortho"))
        self.mode = "perspective"
        return self._set(self.camera.as_projection("perspective"))

    def fit(self, lo, hi, aspect: float) -> Camera:
        """Fit the camera to the box [lo, hi] at this aspect, keeping its direction."""
        return self._set(self.camera.fit(lo, hi, aspect=aspect), fitted=self.camera.projection == "ortho")

    def reset(self) -> Camera:
        """Back to the camera the control started with."""
        self.mode = "perspective" if self.home.projection == "perspective" else "parallel"
        return self._set(self.home)

    def reshape(self, lo, hi, aspect: float) -> Camera:
        """On a new aspect: a fitted parallel view is refitted, so the scene stays whole (C4.4, Exercise 4.2)."""
        if self._fitted and self.mode in PARALLEL_VIEWS:
            return self._set(parallel_view(self.mode, lo, hi, aspect), fitted=True)
        return self.camera
