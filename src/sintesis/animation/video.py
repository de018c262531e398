"""Writing frames: image sequences (atomic, resumable) and video files (MP4, WebM, MKV, MOV, GIF).

An output name with a printf frame field (``frames/%04d.png``) is an image
sequence: frame ``k`` goes to ``pattern % k``, each file written to a
temporary name and renamed when complete, so an interrupted render never
leaves a half-written frame and ``--resume`` can skip every file that exists.
A video file or a GIF is encoded by ffmpeg (imageio-ffmpeg's binary,
looked for only when needed), fed one frame at a time on a pipe, into a
temporary file beside the target that is renamed when the last frame is in
and ffmpeg has exited cleanly; a GIF is streamed too (a palette per frame),
so no output keeps its frames in memory. H.264 and VP9 need even sides in
yuv420p: an odd width or height is padded by one repeated row/column.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from .._atomic import atomic_path, signals_held, temporary_prefix
from ..errors import OutputError, ParameterError
from ..images import write_image

VIDEO_CODECS = {".mp4": "libx264", ".m4v": "libx264", ".mkv": "libx264", ".mov": "libx264",
                ".webm": "libvpx-vp9", ".avi": "mpeg4"}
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
    import glob
    n = 0
    for tmp in path.parent.glob(glob.escape(temporary_prefix(path)) + "*"):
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


# The encoder of each container (what the container can hold and the bundled ffmpeg has), and its settings.
_H264 = ("-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "10", "-preset", "medium")
ENCODER_ARGS: dict[str, tuple[str, ...]] = {
    ".mp4": _H264, ".m4v": _H264, ".mkv": _H264, ".mov": _H264,
    ".webm": ("-c:v", "libvpx-vp9", "-pix_fmt", "yuv420p", "-crf", "20", "-b:v", "0", "-deadline", "good",
              "-cpu-used", "4", "-row-mt", "1"),
    ".avi": ("-c:v", "mpeg4", "-pix_fmt", "yuv420p", "-q:v", "3"),
    # A palette per frame (palettegen stats_mode=single, paletteuse new=1): one frame in memory at a time.
    ".gif": ("-filter_complex", "split[a][b];[a]palettegen=stats_mode=single:reserve_transparent=0[p];"
                                "[b][p]paletteuse=new=1:dither=sierra2_4a", "-c:v", "gif", "-loop", "0"),
}


def _ffmpeg() -> str:
    from ..errors import require
    imageio_ffmpeg = require("imageio_ffmpeg", "video",
                             "video and GIF output (or write an image sequence such as frames/%04d.png)")
    return imageio_ffmpeg.get_ffmpeg_exe()


class _Encoder:
    """One ffmpeg process fed raw RGB frames on its stdin, writing ``tmp``; its exit status is checked.

    ffmpeg runs in its own session, so a Ctrl-C on the terminal reaches sintesis only, which stops it
    (:meth:`kill`) and removes the temporary file. Its messages go to a temporary log, and the last
    line is the cause in the one-line error when it fails.
    """

    def __init__(self, tmp: Path, target: Path, size: tuple[int, int], fps: float):
        import subprocess
        import tempfile
        from fractions import Fraction
        self.target = target
        w, h = size
        rate = Fraction(fps).limit_denominator(1001)
        cmd = [_ffmpeg(), "-hide_banner", "-nostdin", "-loglevel", "error", "-y",
               "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{w}x{h}", "-r", str(rate), "-i", "pipe:0",
               *ENCODER_ARGS[target.suffix.lower()], "-r", str(rate), str(tmp)]
        self.log = tempfile.TemporaryFile()
        try:
            with signals_held():  # an interrupt waits until the process is known, to be stopped
                self.proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                                             stderr=self.log, start_new_session=True)
        except OSError as exc:
            self.log.close()
            raise OutputError(f"{target}: cannot start the encoder ffmpeg ({exc})") from None

    def write(self, frame: np.ndarray) -> None:
        try:
            self.proc.stdin.write(memoryview(np.ascontiguousarray(frame)).cast("B"))
        except OSError:  # ffmpeg is gone (a full disk, a bad setting): its log says why
            self.proc.wait()
            raise OutputError(self._failure()) from None

    def close(self) -> None:
        """Finish the file; an OutputError if ffmpeg did not exit cleanly (a full disk at the trailer)."""
        try:
            self.proc.stdin.close()
        except OSError:
            pass
        status = self.proc.wait()
        if status != 0:
            raise OutputError(self._failure())
        self.log.close()

    def kill(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
        try:
            self.proc.stdin.close()
        except OSError:
            pass
        self.proc.wait()
        self.log.close()

    def _failure(self) -> str:
        self.log.seek(0)
        lines = [ln.strip() for ln in self.log.read().decode("utf-8", "replace").splitlines() if ln.strip()]
        self.log.close()
        # "[out#0/mp4 @ 0x…] Error writing trailer: No space left on device" → the part after the tag.
        if not lines:
            return f"{self.target}: cannot write: ffmpeg exited with status {self.proc.returncode}"
        last = re.sub(r"^(\[[^\]]*\]\s*)+", "", lines[-1])
        return f"{self.target}: cannot write: {last}"


class VideoWriter:
    """Frames appended in order to a video or GIF file, which appears (renamed) only when complete.

    Every container is encoded by ffmpeg (imageio-ffmpeg's binary) from raw frames on a pipe, one
    frame at a time: H.264 in MP4/MKV/MOV/M4V, VP9 in WebM, MPEG-4 in AVI, and a GIF with a palette
    per frame. Use as a context manager: leaving the block by an exception (or Ctrl-C, or SIGTERM)
    stops ffmpeg and deletes the temporary file; ffmpeg failing (a full disk) is an
    :class:`~sintesis.errors.OutputError` naming the file, and no file is left.
    """

    def __init__(self, path: str | Path, fps: float):
        self.path = Path(path)
        self.kind = output_kind(self.path)
        if self.kind == "sequence":
            raise ParameterError(f"{self.path}: an image name; VideoWriter writes video files")
        self.fps = float(fps)
        if not (self.fps > 0) or self.fps == float("inf"):
            raise ParameterError(f"{self.path}: fps must be a positive number, got {fps!r}")
        self.count = 0
        self._atomic = None
        self._tmp: Path | None = None
        self._encoder: _Encoder | None = None
        self._shape: tuple[int, ...] | None = None

    def __enter__(self) -> "VideoWriter":
        _ffmpeg()  # missing: said before any frame is drawn
        self._atomic = atomic_path(self.path)
        self._tmp = self._atomic.__enter__()
        return self

    def append(self, image: np.ndarray) -> None:
        """Add the next frame, an (H, W, 1|3|4) image (alpha dropped; odd sizes padded for H.264); every
        frame has the first one's size."""
        a = np.asarray(image)
        if a.dtype != np.uint8:
            from ..images import to_uint8
            a = to_uint8(a)
        if a.ndim == 2:
            a = a[:, :, None]
        rgb = np.repeat(a[..., :1], 3, axis=2) if a.shape[2] in (1, 2) else a[..., :3]
        if self.kind != "gif":
            rgb = _even(rgb)  # yuv420p: even sides
        if self._encoder is None:
            self._shape = rgb.shape
            self._encoder = _Encoder(self._tmp, self.path, (rgb.shape[1], rgb.shape[0]), self.fps)
        elif rgb.shape != self._shape:
            raise ParameterError(f"{self.path}: frame {self.count} is {rgb.shape[1]}x{rgb.shape[0]}, the first "
                                 f"was {self._shape[1]}x{self._shape[0]}; a video's frames have one size")
        self._encoder.write(rgb)
        self.count += 1

    def __exit__(self, exc_type, exc, tb) -> None:
        try:
            if exc_type is not None:
                if self._encoder is not None:
                    self._encoder.kill()
            elif self._encoder is None:
                raise ParameterError(f"{self.path}: no frames to write")
            else:
                self._encoder.close()
                if self._tmp.stat().st_size == 0:
                    raise OutputError(f"{self.path}: cannot write: the encoder exited cleanly but wrote nothing")
        except BaseException as e:
            if self._encoder is not None:
                self._encoder.kill()
            self._atomic.__exit__(type(e), e, e.__traceback__)
            raise
        self._atomic.__exit__(exc_type, exc, tb)


def read_video(path: str | Path) -> np.ndarray:
    """All frames of a video or GIF as (N, H, W, 3) uint8 (for checks and tests)."""
    import imageio.v3 as iio3
    p = Path(path)
    if p.suffix.lower() == ".gif":
        a = iio3.imread(p, plugin="pillow", index=None, mode="RGB")
    else:  # imageio-ffmpeg's reader takes any container ffmpeg reads (.m4v too), whatever the suffix
        import imageio_ffmpeg
        gen = imageio_ffmpeg.read_frames(str(p), pix_fmt="rgb24")
        try:
            w, h = next(gen)["size"]
            a = np.stack([np.frombuffer(f, np.uint8).reshape(h, w, 3) for f in gen])
        finally:
            gen.close()
    return np.asarray(a)


__all__ = ["output_kind", "check_pattern", "frame_path", "is_complete", "SequenceWriter", "VideoWriter",
           "read_video", "remove_stale_temporaries"]
