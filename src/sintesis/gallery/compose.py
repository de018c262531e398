"""Composing gallery figures: side-by-side panels with captions, as the book prints them."""

from __future__ import annotations

from typing import Sequence

import numpy as np


_FONTS = ("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "DejaVuSans.ttf")


def _font(size: int):
    from PIL import ImageFont
    for f in _FONTS:  # DejaVu has the book's symbols (α, ·, −, ⇄); Pillow's default may not
        try:
            return ImageFont.truetype(f, size)
        except OSError:
            continue
    try:
        return ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1
        return ImageFont.load_default()


def label(image: np.ndarray, text: str, size: int = 11, color=(0, 0, 0), background=(255, 255, 255)) -> np.ndarray:
    """Add a caption strip under an image (``size``: the text's, in pixels of the small picture, at the
    gallery's scale)."""
    from PIL import Image, ImageDraw
    from . import px
    img = np.asarray(image)[..., :3]
    h, w = img.shape[:2]
    size = px(size)
    strip = size + px(6)
    canvas = Image.new("RGB", (w, h + strip), background)
    canvas.paste(Image.fromarray(img), (0, 0))
    draw = ImageDraw.Draw(canvas)
    font = _font(size)
    tw = draw.textlength(text, font=font)
    draw.text(((w - tw) / 2, h + px(2)), text, fill=color, font=font)
    return np.asarray(canvas)


def tile(images: Sequence[np.ndarray], labels: Sequence[str] | None = None, cols: int | None = None,
         gap: int = 4, background=(255, 255, 255)) -> np.ndarray:
    """Lay images out in a grid (row-major), each optionally captioned; ``gap`` (pixels of the small
    picture) at the gallery's scale."""
    from . import px
    gap = px(gap)
    imgs = [np.asarray(i)[..., :3] for i in images]
    if labels is not None:
        imgs = [label(i, t, background=background) for i, t in zip(imgs, labels)]
    cols = cols or len(imgs)
    rows = (len(imgs) + cols - 1) // cols
    ch = max(i.shape[0] for i in imgs)
    cw = max(i.shape[1] for i in imgs)
    out = np.empty((rows * ch + (rows - 1) * gap, cols * cw + (cols - 1) * gap, 3), np.uint8)
    out[:] = background
    for k, im in enumerate(imgs):
        r, c = divmod(k, cols)
        y, x = r * (ch + gap), c * (cw + gap)
        out[y:y + im.shape[0], x:x + im.shape[1]] = im
    return out
