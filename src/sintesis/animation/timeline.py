"""The ``[animation]`` section at a time: keyframe tracks and paths as names, the camera on its path.

The scene graph calls :func:`env_values` whenever it builds the names
expressions see (so ``crane.turn`` may be a keyframed track) and the renderer
calls :func:`camera_at` for the camera of each frame. Tracks and paths are
built once per section and kept.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Mapping

if TYPE_CHECKING:
    from ..scene.sections.animation import AnimationSection

_BUILT: dict[int, tuple["AnimationSection", list, dict]] = {}


def _built(section: "AnimationSection"):
    hit = _BUILT.get(id(section))
    if hit is None or hit[0] is not section:
        if len(_BUILT) > 256:
            _BUILT.clear()
        hit = (section, [t.build() for t in section.tracks], {p.name: p.build() for p in section.paths})
        _BUILT[id(section)] = hit
    return hit[1], hit[2]


def env_values(section: "AnimationSection", env: Mapping[str, float]) -> dict[str, float]:
    """The names the section gives at ``env["time"]``: each track's value, each path's position and heading."""
    t = float(env.get("time", 0.0))
    tracks, paths = _built(section)
    out: dict[str, float] = {}
    for p in paths.values():
        out.update(p.env_values(t))
    for tr in tracks:
        out.update(tr.env_values(t))
    return out


def camera_at(section: "AnimationSection", env: Mapping[str, float], camera):
    """``camera`` moved onto the section's camera path at ``env["time"]`` (unchanged without one)."""
    c = section.camera
    if c is None:
        return camera
    from .paths import camera_on_path
    _, paths = _built(section)
    t = float(env.get("time", 0.0))
    return camera_on_path(camera, paths[c.path], t, target=c.target,
                          target_path=paths[c.target_path] if c.target_path else None,
                          look="ahead" if c.look == "ahead" and c.target is None else "target")


__all__ = ["env_values", "camera_at"]
