"""Reading and writing images: PNG, JPEG, … through Pillow, and the book's raw ``.rgb``.

Arrays are (height, width, channels) uint8 with the first row at the top of
the image (how files and numpy see images). GL's first row is the bottom: the
GL layer flips once, at upload and readback. Writes are atomic.
"""

from __future__ import annotations

from pathlib import Path
from struct import error as struct_error

import numpy as np

from ._atomic import write_bytes
from .errors import ImageError
from .limits import limit



_FORMATS = {".png": "PNG", ".jpg": "JPEG", ".jpeg": "JPEG", ".bmp": "BMP", ".tif": "TIFF", ".tiff": "TIFF"}


def check_size(p: Path, width: int, height: int, max_side: int | None = None) -> None:
    """Refuse an image of ``width``×``height`` over ``SINTESIS_MAX_IMAGE_PIXELS`` (or a side over ``max_side``)
    — called with the sizes a header or the file size says, before anything is decoded or read."""
    if width * height > limit("IMAGE_PIXELS"):
        raise ImageError(f"{p}: {width}×{height} is over the image limit of {limit('IMAGE_PIXELS'):,} pixels "
                         f"(SINTESIS_MAX_IMAGE_PIXELS)")
    if max_side is not None and max(width, height) > max_side:
        raise ImageError(f"{p}: {width}×{height} is larger than the texture limit of {max_side} pixels a side "
                         f"(the GL's GL_MAX_TEXTURE_SIZE, or SINTESIS_MAX_TEXTURE_SIZE)")


def read_image(path: str | Path, width: int | None = None, height: int | None = None,
               channels: int | None = None, max_side: int | None = None) -> np.ndarray:
    """Read an image file to a uint8 array (H, W, C).

    ``.rgb`` files are the raw RGB bytes of Listing 6.1 and need ``width`` and
    ``height``. ``channels`` (1, 3 or 4) converts on the way in. Sizes are checked
    before the pixels are read: the pixel limit (``SINTESIS_MAX_IMAGE_PIXELS``) and
    ``max_side`` (a texture's, see :func:`sintesis.limits.texture_side`) from the
    file's header, a raw file's length from its size on disk.
    """
    p = Path(path)
    try:
        if not p.is_file():
            raise ImageError(f"{p}: no such image file")
        size = p.stat().st_size
    except (OSError, ValueError) as exc:  # a name too long, a link loop
        raise ImageError(f"{p}: cannot read ({getattr(exc, 'strerror', None) or exc})") from None
    if p.suffix.lower() == ".rgb":
        if width is None or height is None:
            raise ImageError(f"{p}: a raw .rgb file needs its width and height")
        if not (isinstance(width, int) and isinstance(height, int)) or width < 1 or height < 1:
            raise ImageError(f"{p}: raw .rgb width and height must be positive integers, got {width!r}×{height!r}")
        check_size(p, width, height, max_side)
        if size != width * height * 3:  # from the file's size: a sparse 10 GiB file is never read
            raise ImageError(f"{p}: raw .rgb has {size} bytes, expected {width}×{height}×3 = {width * height * 3}")
        data = p.read_bytes()
        if len(data) != size:  # pragma: no cover - the file changed while being read
            raise ImageError(f"{p}: raw .rgb changed size while it was read")
        a = np.frombuffer(data, dtype=np.uint8).reshape(height, width, 3)
    else:
        import warnings
        from PIL import Image, UnidentifiedImageError
        Image.MAX_IMAGE_PIXELS = limit("IMAGE_PIXELS")
        try:
            with warnings.catch_warnings():
                # Pillow only warns between 1× and 2× its limit (and decodes): here that is our error.
                warnings.simplefilter("error", Image.DecompressionBombWarning)
                try:
                    im = Image.open(p)
                except Image.DecompressionBombWarning as exc:
                    raise Image.DecompressionBombError(str(exc)) from None
            with im:
                check_size(p, im.width, im.height, max_side)  # from the header: nothing decoded yet
                im.load()
                if im.mode in ("RGBA", "LA", "PA") or "transparency" in im.info:
                    mode = "RGBA"
                elif im.mode in ("1", "L", "I", "I;16", "F"):
                    mode = "L"
                else:
                    mode = "RGB"
                a = np.asarray(im.convert(mode))
        except Image.DecompressionBombError as exc:  # Pillow's words: "Image size (N pixels) exceeds …"
            import re
            n = re.search(r"\((\d+) pixels\)", str(exc))
            size = f"{int(n.group(1)):,} pixels " if n else ""
            raise ImageError(f"{p}: {size}over the image limit of {limit('IMAGE_PIXELS'):,} pixels "
                             f"(SINTESIS_MAX_IMAGE_PIXELS)") from None
        except (UnidentifiedImageError, OSError, ValueError, SyntaxError, EOFError,
                struct_error) as exc:  # Pillow reports damaged files in all of these
            raise ImageError(f"{p}: not a readable image ({str(exc).splitlines()[0] if str(exc) else type(exc).__name__})") from None
    if a.ndim == 2:
        a = a[:, :, None]
    if channels is not None and a.shape[2] != channels:
        a = convert_channels(a, channels)
    return np.ascontiguousarray(a)


def convert_channels(a: np.ndarray, channels: int) -> np.ndarray:
    """An (H, W, C) uint8 image with 1, 3 or 4 channels (grey by Rec. 709 luma; alpha 255 when added)."""
    c = a.shape[2]
    if c == channels:
        return a
    rgb = np.repeat(a[..., :1], 3, axis=2) if c in (1, 2) else a[..., :3]
    alpha = a[..., 3:4] if c == 4 else (a[..., 1:2] if c == 2 else np.full(a.shape[:2] + (1,), 255, np.uint8))
    if channels == 1:
        return np.round(rgb.astype(np.float32) @ np.array([0.2126, 0.7152, 0.0722], np.float32))[..., None].astype(np.uint8)
    if channels == 3:
        return np.ascontiguousarray(rgb)
    if channels == 4:
        return np.concatenate([rgb, alpha], axis=2)
    raise ImageError(f"channels must be 1, 3 or 4, got {channels}")


def to_uint8(image: np.ndarray) -> np.ndarray:
    """uint8 as is; floats clipped to [0, 1] and scaled to 0..255."""
    a = np.asarray(image)
    if a.dtype == np.uint8:
        return a
    if np.issubdtype(a.dtype, np.floating):
        return np.round(np.clip(a, 0.0, 1.0) * 255.0).astype(np.uint8)
    raise ImageError(f"image arrays must be uint8 or float, got {a.dtype}")


def write_image(path: str | Path, image: np.ndarray) -> Path:
    """Write (H, W[, C]) uint8 or float [0, 1] to PNG/JPEG/… or raw ``.rgb``; atomic."""
    p = Path(path)
    a = to_uint8(image)
    if a.ndim == 2:
        a = a[:, :, None]
    if a.ndim != 3 or a.shape[2] not in (1, 3, 4):
        raise ImageError(f"{p}: expected an (H, W, 1|3|4) image, got shape {a.shape}")
    if p.suffix.lower() == ".rgb":
        data = np.ascontiguousarray(convert_channels(a, 3)).tobytes()
    else:
        import io
        from PIL import Image
        # The common formats without Image.init(), which loads every Pillow plugin.
        fmt = _FORMATS.get(p.suffix.lower()) or Image.registered_extensions().get(p.suffix.lower())
        if fmt is None:
            raise ImageError(f"{p}: unknown image format {p.suffix!r} (use .png, .jpg, .bmp, .tif or .rgb)")
        if fmt == "JPEG" and a.shape[2] == 4:
            a = a[..., :3]
        im = Image.fromarray(a[..., 0] if a.shape[2] == 1 else a)
        buf = io.BytesIO()  # encoded in memory; the bytes reach the disk through one checked path
        try:
            im.save(buf, format=fmt)
        except (OSError, ValueError, KeyError) as exc:
            raise ImageError(f"{p}: cannot write image ({exc})") from None
        data = buf.getbuffer()
    write_bytes(p, data)
    return p


def png_bytes(image: np.ndarray) -> bytes:
    """PNG-encoded bytes (for notebooks' ``_repr_png_``)."""
    import io
    from PIL import Image
    buf = io.BytesIO()
    Image.fromarray(to_uint8(image)).save(buf, format="PNG")
    return buf.getvalue()
