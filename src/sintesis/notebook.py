"""Images inline in Jupyter (C1.6).

A :class:`~sintesis.scene.Scene` displays itself: when ``sintesis`` is imported
inside IPython it registers :func:`scene_png` as the PNG formatter of scenes
(:func:`register`; ``%load_ext sintesis.notebook`` does the same), so the scene
data never knows about renderers. Any other result, a rendered frame, an
image-processing output, a texture, several images side by side, becomes
displayable with :func:`show`::

    from sintesis.notebook import show
    show(frame)                                      # one image
    show([a, b, c], labels=["α = 3", "10", "100"])   # a row of panels, as the book prints figures
    show(small, scale=4)                             # nearest-neighbour enlargement of a tiny image

Nothing here needs Jupyter or GL: :func:`show` only wraps a numpy array.

Animations display inline as video with :func:`show_video` (a scene, a list of frames or a video
file; ``<video>`` for MP4/WebM, an image for GIF), and :func:`interact` shows a scene with a slider
per ``[params]`` entry, re-rendering when one moves (``pip install "sintesis[notebook]"``, which
brings ipywidgets; JupyterLab, Jupyter Notebook 7 and VS Code show it)::

    from sintesis.notebook import interact, show_video
    interact(sintesis.load_scene("crane.toml"))                # sliders crane.turn, crane.hoist, …
    show_video(scene, frames=48, fps=24)                       # a two-second clip, inline

Orbit by dragging the image works where the ``ipyevents`` package is installed (it sends the mouse
events of a widget to Python); without it :func:`interact` adds two sliders, azimuth and elevation
in degrees, that turn the camera the same way.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any, Sequence

if TYPE_CHECKING:
    from .scene.scene import Scene

import numpy as np

from .errors import ImageError

__all__ = ["Shown", "show", "scene_png", "register", "ShownVideo", "show_video", "Interactive", "interact"]

PREVIEW_SIZE = 640  # a scene's inline image is at most this wide or high


def scene_png(scene: object) -> bytes:
    """A scene rendered at its own size (at most :data:`PREVIEW_SIZE` a side), PNG-encoded."""
    from .images import png_bytes
    from .render.renderer import render_scene
    w, h = scene.size
    k = min(1.0, PREVIEW_SIZE / max(w, h))
    return png_bytes(render_scene(scene, max(1, int(w * k)), max(1, int(h * k))))


def register(shell: object = None) -> bool:
    """Make IPython display scenes inline (PNG); returns whether a shell was found.

    The formatter is registered by the type's name, so nothing is imported until a
    scene is displayed.
    """
    if shell is None:
        try:
            from IPython import get_ipython
        except ImportError:
            return False
        shell = get_ipython()
    if shell is None:
        return False
    shell.display_formatter.formatters["image/png"].for_type_by_name("sintesis.scene.scene", "Scene", scene_png)
    return True


def load_ipython_extension(shell: object) -> None:
    """``%load_ext sintesis.notebook``."""
    register(shell)


class Shown:
    """An image that Jupyter displays inline (``_repr_png_``); ``.image`` is the (H, W, C) uint8 array."""

    def __init__(self, image: np.ndarray):
        self.image = image

    @property
    def shape(self) -> tuple[int, ...]:
        """The image's (height, width, channels)."""
        return self.image.shape

    def _repr_png_(self) -> bytes:
        from .images import png_bytes
        return png_bytes(self.image[..., 0] if self.image.shape[2] == 1 else self.image)

    def __repr__(self) -> str:
        h, w, c = self.image.shape
        return f"<sintesis image {w}x{h}, {c} channels>"


def _as_image(obj) -> np.ndarray:
    from .images import read_image, to_uint8
    if isinstance(obj, Shown):
        return obj.image
    if isinstance(obj, (str, Path)):
        return read_image(obj)
    from .scene.scene import Scene
    if isinstance(obj, Scene):  # rendered at its own size
        from .render.renderer import render_scene
        obj = render_scene(obj)
    a = np.asarray(obj)
    if a.ndim == 2:
        a = a[:, :, None]
    if a.ndim != 3 or a.shape[2] not in (1, 2, 3, 4) or a.size == 0:
        raise ImageError(f"show: expected an (H, W) or (H, W, 1|2|3|4) image, got shape {a.shape}")
    if a.dtype != np.uint8 and not np.issubdtype(a.dtype, np.floating):
        raise ImageError(f"show: image arrays must be uint8 or float in [0, 1], got {a.dtype}")
    a = to_uint8(a)
    if a.shape[2] == 2:  # grey + alpha: PNG of 2 channels is fine, but keep to the common layouts
        a = np.concatenate([np.repeat(a[..., :1], 3, axis=2), a[..., 1:]], axis=2)
    return np.ascontiguousarray(a)


def show(image: Any, scale: int = 1, labels: Sequence[str] | None = None, cols: int | None = None) -> Shown:
    """Wrap an image (or several) so that a notebook displays it inline.

    Parameters
    ----------
    image
        An (H, W[, C]) uint8 or float [0, 1] array, a path to an image file, a
        :class:`~sintesis.scene.Scene` (rendered at its own size), or a list of
        those, laid out side by side (``cols`` per row).
    scale
        Integer enlargement, nearest neighbour (tiny test images stay sharp).
    labels
        Captions under the panels of a list.
    cols
        Panels per row of a list (default: all in one row).

    Returns
    -------
    Shown
        Displays itself in Jupyter; ``.image`` is the uint8 array shown.
    """
    if not isinstance(scale, (int, np.integer)) or not 1 <= scale <= 16:
        raise ImageError(f"show: scale must be an integer 1..16, got {scale!r}")
    if isinstance(image, (list, tuple)):
        if not image:
            raise ImageError("show: an empty list of images")
        if labels is not None and len(labels) != len(image):
            raise ImageError(f"show: {len(image)} images but {len(labels)} labels")
        from .gallery.compose import tile
        panels = [_as_image(i) for i in image]
        if scale > 1:
            panels = [p.repeat(scale, axis=0).repeat(scale, axis=1) for p in panels]
        return Shown(tile(panels, list(labels) if labels is not None else None, cols=cols))
    if labels is not None:
        raise ImageError("show: labels are for a list of images")
    a = _as_image(image)
    if scale > 1:
        a = a.repeat(scale, axis=0).repeat(scale, axis=1)
    return Shown(a)


# --------------------------------------------------------------------------- animations inline

_VIDEO_TYPES = {".mp4": "video/mp4", ".webm": "video/webm", ".gif": "image/gif"}


class ShownVideo:
    """A video (MP4/WebM) or GIF that Jupyter displays inline, embedded in the notebook (``_repr_html_``)."""

    def __init__(self, data: bytes, mimetype: str, width: int | None = None):
        self.data, self.mimetype, self.width = data, mimetype, width

    def _repr_html_(self) -> str:
        import base64
        src = f"data:{self.mimetype};base64,{base64.b64encode(self.data).decode('ascii')}"
        width = f' width="{self.width}"' if self.width else ""
        if self.mimetype == "image/gif":
            return f'<img src="{src}"{width}/>'
        return f'<video controls autoplay loop muted playsinline{width}><source src="{src}" type="{self.mimetype}"></video>'

    def __repr__(self) -> str:
        return f"<sintesis video {self.mimetype}, {len(self.data)} bytes>"


def show_video(source: Any, frames: Any = None, fps: float | None = None, size: tuple[int, int] | None = None,
               format: str = "mp4", width: int | None = None) -> ShownVideo:
    """Show an animation inline: a scene's frames, a list of images, or a video file.

    Parameters
    ----------
    source
        A :class:`~sintesis.scene.Scene` (drawn with :func:`sintesis.render_animation`: ``frames``,
        ``fps`` and ``size`` as there), a sequence of (H, W[, C]) images, or the path of an MP4, WebM
        or GIF file (embedded as it is).
    format
        ``"mp4"`` (the default), ``"webm"`` or ``"gif"``: what a scene or a list of frames is encoded
        as (the ``video`` extra: imageio and ffmpeg).
    width
        The displayed width in pixels (default: the video's own).
    """
    import tempfile
    from .scene.scene import Scene
    if isinstance(source, (str, Path)):
        p = Path(source)
        if p.suffix.lower() not in _VIDEO_TYPES:
            raise ImageError(f"show_video: {p}: expected an .mp4, .webm or .gif file")
        if not p.is_file():
            raise ImageError(f"show_video: {p}: no such file")
        return ShownVideo(p.read_bytes(), _VIDEO_TYPES[p.suffix.lower()], width)
    suffix = f".{format.lower().lstrip('.')}"
    if suffix not in _VIDEO_TYPES:
        raise ImageError(f"show_video: format {format!r}: expected 'mp4', 'webm' or 'gif'")
    with tempfile.TemporaryDirectory(prefix="sintesis-video-") as tmp:
        out = Path(tmp) / f"clip{suffix}"
        if isinstance(source, Scene):
            from .animation.frames import render_animation
            render_animation(source, out, frames=frames, fps=fps, size=size, progress=False)
        else:
            from .animation.clock import check_fps
            from .animation.video import VideoWriter
            images = [_as_image(i) for i in source]
            if not images:
                raise ImageError("show_video: no frames")
            with VideoWriter(out, check_fps(24.0 if fps is None else fps)) as writer:
                for im in images:
                    writer.append(im)
        return ShownVideo(out.read_bytes(), _VIDEO_TYPES[suffix], width)


# --------------------------------------------------------------------------- the interactive widget

def _widgets():
    try:
        import ipywidgets
    except ImportError:
        from .errors import SintesisError
        raise SintesisError('sintesis.notebook.interact needs ipywidgets: pip install "sintesis[notebook]"') from None
    return ipywidgets


def _slider_range(p) -> tuple[float, float, float]:
    """(min, max, step) of a parameter's slider: its own bounds, else 50 steps either side of the value."""
    step = float(p.step) if p.step and p.step > 0 else 1.0
    lo = float(p.min) if p.min is not None else float(p.value) - 50 * step
    hi = float(p.max) if p.max is not None else float(p.value) + 50 * step
    return lo, hi, step


class Interactive:
    """What :func:`interact` returns: the scene's image and its controls, kept in sync.

    ``widget`` is the ipywidgets box Jupyter displays (the object displays itself too);
    ``image`` the ``ipywidgets.Image``; ``sliders`` the parameter sliders by name (and
    ``"azimuth"``/``"elevation"`` when there is no drag support); ``last`` the last frame
    drawn, RGBA uint8. :meth:`update` draws again; :meth:`close` frees the renderer.
    """

    def __init__(self, scene: "Scene", width: int | None = None, height: int | None = None, time: float = 0.0,
                 orbit: bool = True):
        from .render.renderer import Renderer, check_size
        from .scene.scene import Scene
        if not isinstance(scene, Scene):
            raise ImageError(f"interact: expected a sintesis Scene, got {type(scene).__name__}")
        w, h = scene.size
        if width is None and height is None:
            k = min(1.0, PREVIEW_SIZE / max(w, h))
            width, height = max(1, int(w * k)), max(1, int(h * k))
        elif width is None or height is None:
            k = (width / w) if width is not None else (height / h)
            width, height = (width or max(1, round(w * k))), (height or max(1, round(h * k)))
        width, height = check_size(width, height, "interact size")
        ipw = _widgets()
        self.scene, self.time = scene, float(time)
        self.renderer = Renderer(width, height, scene.samples)
        self.image = ipw.Image(format="png", width=width, height=height)
        self.sliders: dict = {}
        self.last: np.ndarray | None = None
        self._home = scene.camera
        controls = []
        for name, p in scene.params.items():
            lo, hi, step = _slider_range(p)
            slider = ipw.FloatSlider(value=float(p.value), min=lo, max=hi, step=step, description=p.label or name,
                                     continuous_update=True, readout_format=".3g",
                                     style={"description_width": "initial"})
            slider.observe(self._param_observer(name), names="value")
            self.sliders[name] = slider
            controls.append(slider)
        self.drag = None
        if orbit:
            self.drag = self._drag_events()
            if self.drag is None:  # no mouse events here: orbit with two sliders, in degrees
                for name, lo, hi in (("azimuth", -180.0, 180.0), ("elevation", -89.0, 89.0)):
                    slider = ipw.FloatSlider(value=0.0, min=lo, max=hi, step=1.0, description=f"{name} (°)",
                                             style={"description_width": "initial"})
                    slider.observe(self._orbit_observer, names="value")
                    self.sliders[name] = slider
                    controls.append(slider)
        self.widget = ipw.VBox([self.image, *controls])
        self.update()

    # --- callbacks (plain functions: a test calls them without a front end) ---
    def _param_observer(self, name: str):
        def on_change(change) -> None:
            self.scene.set_param(name, change["new"])
            self.update()
        return on_change

    def _orbit_observer(self, change=None) -> None:
        from .app.camera_control import orbit
        az = float(self.sliders["azimuth"].value)
        el = float(self.sliders["elevation"].value)
        self.scene.camera = orbit(self._home, np.radians(az), np.radians(el))
        self.update()

    def _drag_events(self):
        try:
            from ipyevents import Event
        except ImportError:
            return None
        ev = Event(source=self.image, watched_events=["mousedown", "mouseup", "mousemove", "mouseleave"],
                   prevent_default_action=True)
        state = {"down": None}

        def handle(event: dict) -> None:
            kind = event.get("type")
            if kind == "mousedown":
                state["down"] = (event.get("relativeX", 0), event.get("relativeY", 0))
            elif kind in ("mouseup", "mouseleave"):
                state["down"] = None
            elif kind == "mousemove" and state["down"] is not None:
                x, y = event.get("relativeX", 0), event.get("relativeY", 0)
                self.drag_by(x - state["down"][0], y - state["down"][1])
                state["down"] = (x, y)
        ev.on_dom_event(handle)
        return ev

    def drag_by(self, dx: float, dy: float) -> None:
        """Orbit as a mouse drag of (dx, dy) pixels would (0.4° a pixel, as the viewer), and draw again."""
        from .app.camera_control import orbit
        self.scene.camera = orbit(self.scene.camera, np.radians(-0.4 * dx), np.radians(0.4 * dy))
        self.update()

    def update(self) -> np.ndarray:
        """Draw the scene at its current parameter values and show it; returns the frame."""
        from .images import png_bytes
        self.last = self.renderer.render(self.scene, time=self.time)
        self.image.value = png_bytes(self.last)
        return self.last

    def close(self) -> None:
        """Free the renderer and close the widgets."""
        self.renderer.release()
        self.widget.close()

    def _ipython_display_(self) -> None:
        from IPython.display import display
        display(self.widget)

    def __repr__(self) -> str:
        return f"<sintesis interact: {len(self.scene.params)} parameters>"


def interact(scene: "Scene", width: int | None = None, height: int | None = None, time: float = 0.0,
             orbit: bool = True) -> Interactive:
    """Show ``scene`` in a notebook with a slider per ``[params]`` entry, drawn again as one moves.

    Each slider's range and step are the parameter's ``min``, ``max`` and ``step`` (a parameter with
    no bounds gets 50 steps either side of its value); moving it calls
    :meth:`Scene.set_param <sintesis.scene.Scene.set_param>` and draws the scene again with one
    renderer kept for the widget. ``orbit``: drag the image to turn the camera about its target
    where ``ipyevents`` is installed, else two sliders (azimuth, elevation, in degrees). The size
    defaults to the scene's, at most :data:`PREVIEW_SIZE` a side.

    Needs ipywidgets (``pip install "sintesis[notebook]"``); works in JupyterLab, Jupyter
    Notebook and VS Code. The renderer belongs to the kernel's thread, as every renderer does.
    """
    return Interactive(scene, width, height, time, orbit)
