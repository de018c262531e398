"""Writing frames: image sequences (atomic, resumable) and video files (MP4, WebM, MKV, MOV, GIF).

An output name with a printf frame field (``frames/%04d.png``) is an image
sequence: frame ``k`` goes to ``pattern % k``, each file written to a
temporary name and renamed when complete, so an interrupted render never
leaves a half-written frame and ``--resume`` can skip every file that exists.
A video file is encoded through imageio + imageio-ffmpeg (imported only when
needed) into a temporary file beside the target and renamed when the last
frame is in; GIFs go through imageio's Pillow plugin (frames are kept in
memory until the end, as Pillow writes a GIF in one go). H.264 and VP9 need
even sides in yuv420p: an odd width or height is padded by one repeated
row/column.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from .._atomic import atomic_path
from ..errors import ParameterError
from ..images import write_image

VIDEO_CODECS = {".mp4": "libx264", ".mkv": "libx264", ".mov": "libx264", ".webm": "libvpx-vp9",
                ".avi": "mpeg4"}
VIDEO_SUFFIXES = (*VIDEO_CODECS, ".gif")
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".rgb")
_FIELD = re.compile(r"%(0?\d*)d")
_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_PNG_END = b"\x00\x00\x00\x00IEND\xaeB`\x82"


def output_kind(path: str | Path) -> str:
    """``"sequence"`` (a name with one ``%d``-style field), ``"video"`` or ``"gif"``; else ParameterError."""
    p = Path(path)
    suffix = p.suffix.lower()
    fields = _FIELD.findall(str(p).replace("%%", ""))
    if suffix in VIDEO_SUFFIXES:
        if fields:
            raise ParameterError(f"output {str(path)!r}: a video file name takes no frame number field")
        return "gif" if suffix == ".gif" else "video"
    if suffix in IMAGE_SUFFIXES:
        check_pattern(path)
        return "sequence"
    raise ParameterError(f"output {str(path)!r}: expected a video ({', '.join(VIDEO_SUFFIXES)}) or an image "
                         f"sequence such as frames/%04d.png")


def check_pattern(pattern: str | Path) -> str:
    """``pattern`` if it has exactly one frame-number field (``%d``, ``%04d``) in its file name."""
    text = str(pattern)
    bare = text.replace("%%", "")
    fields = _FIELD.findall(bare)
    if len(fields) != 1:
        raise ParameterError(f"output {text!r}: an image sequence needs one frame number field in its name, "
                             f"e.g. frames/%04d.png (found {len(fields)})")
    if "%" in _FIELD.sub("", bare):
        raise ParameterError(f"output {text!r}: only one %d-style field (and %% for a literal %) is allowed")
    if _FIELD.search(str(Path(text).parent).replace("%%", "")):
        raise ParameterError(f"output {text!r}: the frame number must be in the file name, not in a folder")
    return text


def frame_path(pattern: str | Path, frame: int) -> Path:
    """The file of frame ``frame`` in an image sequence."""
    return Path(str(pattern) % int(frame))


def is_complete(path: Path) -> bool:
    """Whether ``path`` holds a whole frame: a PNG must start with its signature and end with IEND."""
    try:
        size = path.stat().st_size
    except OSError:
        return False
    if path.suffix.lower() != ".png":
        return size > 0
    if size < len(_PNG_SIGNATURE) + len(_PNG_END):
        return False
    with open(path, "rb") as fh:
        head = fh.read(8)
        fh.seek(-12, 2)
        tail = fh.read(12)
    return head == _PNG_SIGNATURE and tail == _PNG_END


def remove_stale_temporaries(path: Path) -> int:
    """Delete temporary files an interrupted atomic write of ``path`` left behind; return how many."""
    n = 0
    for tmp in path.parent.glob(f".{path.name}.*"):
        try:
            tmp.unlink()
            n += 1
        except OSError:
            pass
    return n


class SequenceWriter:
    """Frames to ``pattern % k``, each written atomically."""

    def __init__(self, pattern: str | Path):
        self.pattern = check_pattern(pattern)
        Path(self.pattern).parent.mkdir(parents=True, exist_ok=True)

    def path(self, frame: int) -> Path:
        return frame_path(self.pattern, frame)

    def write(self, frame: int, image: np.ndarray) -> Path:
        return write_image(self.path(frame), image)

    def __enter__(self) -> "SequenceWriter":
        return self

    def __exit__(self, *exc) -> None:
        pass


def _even(image: np.ndarray) -> np.ndarray:
    h, w = image.shape[:2]
    if h % 2:
        image = np.concatenate([image, image[-1:]], axis=0)
    if w % 2:
        image = np.concatenate([image, image[:, -1:]], axis=1)
    return image


class VideoWriter:
    """Frames appended in order to a video or GIF file, which appears (renamed) only when complete.

    Use as a context manager: leaving the block by an exception deletes the temporary file.
    """

    def __init__(self, path: str | Path, fps: float):
        self.path = Path(path)
        self.kind = output_kind(self.path)
        if self.kind == "sequence":
            raise ParameterError(f"{self.path}: an image name; VideoWriter writes video files")
        self.fps = float(fps)
        self.count = 0
        self._atomic = None
        self._tmp: Path | None = None
        self._writer = None
        self._frames: list[np.ndarray] = []

    def __enter__(self) -> "VideoWriter":
        self._atomic = atomic_path(self.path)
        self._tmp = self._atomic.__enter__()
        if self.kind == "video":
            from ..errors import require
            iio = require("imageio.v2", "video", f"video output ({self.path.suffix})")
            require("imageio_ffmpeg", "video", f"video output ({self.path.suffix})")
            codec = VIDEO_CODECS[self.path.suffix.lower()]
            self._writer = iio.get_writer(str(self._tmp), format="FFMPEG", mode="I", fps=self.fps, codec=codec,
                                          macro_block_size=1, pixelformat="yuv420p", quality=8,
                                          ffmpeg_log_level="error")
        return self

    def append(self, image: np.ndarray) -> None:
        """Add the next frame, an (H, W, 3|4) uint8 image (alpha dropped; odd sizes padded for H.264)."""
        rgb = np.ascontiguousarray(np.asarray(image)[..., :3])
        if self.kind == "gif":
            self._frames.append(rgb)
        else:
            self._writer.append_data(_even(rgb))
        self.count += 1

    def __exit__(self, exc_type, exc, tb) -> None:
        try:
            if self._writer is not None:
                self._writer.close()
            if exc_type is None and self.kind == "gif":
                if not self._frames:
                    raise ParameterError(f"{self.path}: no frames to write")
                from ..errors import require
                iio3 = require("imageio.v3", "video", "GIF output")
                iio3.imwrite(self._tmp, np.stack(self._frames), plugin="pillow", extension=".gif",
                             duration=1000.0 / self.fps, loop=0)
        except BaseException as e:
            self._atomic.__exit__(type(e), e, e.__traceback__)
            raise
        self._atomic.__exit__(exc_type, exc, tb)


def read_video(path: str | Path) -> np.ndarray:
    """All frames of a video or GIF as (N, H, W, 3) uint8 (for checks and tests)."""
    import imageio.v3 as iio3
    p = Path(path)
    if p.suffix.lower() == ".gif":
        a = iio3.imread(p, plugin="pillow", index=None, mode="RGB")
    else:
        import imageio.v2 as iio
        with iio.get_reader(str(p), format="FFMPEG") as r:
            a = np.stack([np.asarray(f)[..., :3] for f in r])
    return np.asarray(a)


__all__ = ["output_kind", "check_pattern", "frame_path", "is_complete", "SequenceWriter", "VideoWriter",
           "read_video", "remove_stale_temporaries"]
