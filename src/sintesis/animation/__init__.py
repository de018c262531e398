"""Animation (chapter 12): time, keyframes, paths, shader animation, GPU particles, frames to files.

- :mod:`.clock` — :class:`FrameRange` (``a:b[:step]``), frame ``k`` at time ``k / fps``.
- :mod:`.keyframes` — :class:`Track`: linear, step, smooth, cubic keys (``[[animation.tracks]]``).
- :mod:`.paths` — :class:`MotionPath`: constant-speed motion along Catmull-Rom / B-spline curves,
  the camera on a path (``[[animation.paths]]``, ``[animation.camera]``).
- :mod:`.shading` — section 12.1: expressions for alpha and colours, Listing 12.1's noise
  displacement, texture wobble, a moving 3D texture (``animate = {…}`` on objects).
- :mod:`.particles` — section 12.3: :class:`ParticleSystem` (``[[particles]]``); drawn by
  :mod:`sintesis.passes.particles` in the vertex shader.
- :mod:`.video` — PNG sequences (atomic, resumable), MP4/WebM/GIF through imageio.
- :mod:`.frames` — render a frame range in this process; :mod:`.distributed` — over dask workers.

Importing this package loads no GL and none of the optional video/distributed libraries.
"""

from .clock import FrameRange, check_fps, frame_time
from .keyframes import Track, interpolate
from .paths import MotionPath

__all__ = ["FrameRange", "frame_time", "check_fps", "Track", "interpolate", "MotionPath"]
