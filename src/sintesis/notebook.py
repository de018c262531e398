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
"""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np

from .errors import ImageError

__all__ = ["Shown", "show", "scene_png", "register"]

PREVIEW_SIZE = 640  # a scene's inline image is at most this wide or high


def scene_png(scene) -> bytes:
    """A scene rendered at its own size (at most :data:`PREVIEW_SIZE` a side), PNG-encoded."""
    from .images import png_bytes
    from .render.renderer import render_scene
    w, h = scene.size
    k = min(1.0, PREVIEW_SIZE / max(w, h))
    return png_bytes(render_scene(scene, max(1, int(w * k)), max(1, int(h * k))))


def register(shell=None) -> bool:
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


def load_ipython_extension(shell) -> None:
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


def show(image, scale: int = 1, labels: Sequence[str] | None = None, cols: int | None = None) -> Shown:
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
