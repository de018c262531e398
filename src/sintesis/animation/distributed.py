"""Frames spread over worker processes with dask.distributed (``--workers N``, ``--scheduler ADDRESS``).

``--workers N`` starts a :class:`distributed.LocalCluster` on this machine
(``processes=True``, one thread per worker); ``--scheduler tcp://HOST:8786``
sends the same tasks to a running cluster instead.

**No shared disk is needed.** The workers never open the scene's folder or
the output path:

- the scene file, its base scenes and every file it reads (meshes, images,
  cube-map folders, GLSL files and their ``#include``\\ s: the list live
  reload watches, :func:`sintesis.watch.watched_files`) are read here into
  one bundle of bytes, scattered once to every worker
  (``client.scatter(..., broadcast=True)``); each worker process writes it
  into a private temporary folder that mirrors the files' absolute paths (so
  relative references, ``base`` chains and ``--allow-outside`` files resolve
  as they do here), loads the scene from there, and keeps that scene and its
  :class:`~sintesis.render.Renderer` (its own headless GL context) for all
  its later frames;
- a task draws a batch of consecutive frames and returns them encoded: for
  an image sequence the exact bytes of the frame's file (written through
  :func:`sintesis.images.write_image` in the worker's private folder, so the
  files are byte-identical to a serial render's), for a video lossless PNG;
- the frames are written here: each sequence file atomically (a temporary
  name renamed when complete) as its batch arrives, a video's frames
  appended strictly in frame order. ``--resume`` skips the complete files of
  a sequence before anything is sent.

A worker that dies mid-run loses nothing: its unfinished batches are run
again on another worker by the scheduler (and written only once, here).
An error while drawing a frame comes back as a value, not as a failed task,
so the engine logs nothing and the CLI prints one line naming the scene and
the frame. The engine's own logging is silenced to errors that matter to it
(never shown on the terminal) while a render runs.

**Rasterizer threads.** llvmpipe draws with as many threads as there are
cores by default; N worker processes on one machine would each start that
many and fight over the cores. A local cluster gives each worker
``LP_NUM_THREADS = max(1, cores // N)`` (cores: the CPUs this process may
run on), unless ``LP_NUM_THREADS`` is already set, which is then passed on
as it is. Workers of an external cluster are started by their owner: give
each ``dask worker --nthreads 1`` and ``LP_NUM_THREADS`` = the host's
cores // the workers on that host.

**Byte-identical frames.** A frame drawn on a worker is the serial
render's, byte for byte, when the worker draws with the same numeric
environment: the same sintesis, numpy and Mesa, and the same BLAS threads —
numpy's results can differ in the last bit with ``OPENBLAS_NUM_THREADS``,
and now and then a pixel by one level. dask's nanny starts workers with
``OMP_NUM_THREADS=MKL_NUM_THREADS=OPENBLAS_NUM_THREADS=1``; a local cluster
leaves those as they are in this process instead. For workers you start,
set those variables as the client has them (or start them ``--no-nanny``).
"""

from __future__ import annotations

import hashlib
import itertools
import logging
import os
import shutil
import tempfile
import uuid
from contextlib import contextmanager
from pathlib import Path, PurePosixPath

from .. import errors
from ..errors import ParameterError, SintesisError
from .clock import FrameRange
from .frames import FrameJob, FrameRenderer, Report, pending_frames, progress_bar
from .video import VideoWriter, frame_path, output_kind

EXTRA_HINT = "pip install 'sintesis[distributed]'"
IN_FLIGHT = 3  # batches queued per worker at a time
MAX_BATCH = 16  # frames per task at most: a lost worker costs at most this many frames of work again
_RENDERERS: dict[tuple, FrameRenderer] = {}  # per worker process: job key → its scene and renderer
_MIRRORS: dict[str, Path] = {}  # per worker process: bundle digest → private folder holding its files
BLAS_THREADS = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS")  # left as they are here
_QUIET = ("distributed", "tornado", "asyncio", "bokeh")


# ---------------------------------------------------------------------------------------------- the bundle

def absolute(path: str | Path) -> Path:
    """``path`` made absolute with its folder resolved but not its last part: a scene file that is a link
    keeps its own folder as the one its relative references start from, as :func:`load_scene` reads it."""
    p = Path(path)
    return p.parent.resolve() / p.name


def scene_files(scene_file: str | Path, scene) -> list[Path]:
    """Every regular file a loaded ``scene`` (read from ``scene_file``) depends on, the scene file first
    (not the book's shaders in sintesis itself, which every worker has)."""
    from ..glsl import SHADER_DIR
    from ..watch import watched_files
    out: dict[Path, None] = {absolute(scene_file): None}
    for f in watched_files(scene.files):
        f = Path(f)
        if f.resolve().is_relative_to(SHADER_DIR):
            continue
        if f.is_dir():  # a cube-map folder: the files in it
            out.update(dict.fromkeys(c for c in sorted(f.iterdir()) if c.is_file()))
        elif f.is_file():
            out[f] = None
    return list(out)


def scene_bundle(scene_file: str | Path, scene) -> dict:
    """The scene and every file it reads as ``{"digest", "scene", "files": {absolute posix path: bytes}}``."""
    files = {}
    for f in scene_files(scene_file, scene):
        try:
            files[absolute(f).as_posix()] = Path(f).read_bytes()
        except OSError as exc:
            raise ParameterError(f"{f}: cannot read a file of the scene to send to the workers "
                                 f"({exc.strerror or exc})") from None
    h = hashlib.sha256()
    for name in sorted(files):
        h.update(name.encode("utf-8", "surrogateescape") + b"\0" + hashlib.sha256(files[name]).digest())
    return {"digest": h.hexdigest(), "scene": absolute(scene_file).as_posix(), "files": files}


def _scratch() -> str | None:
    """The worker's own scratch folder (dask removes it, also one a killed worker left); None: not a worker."""
    try:
        from distributed import get_worker
        return get_worker().local_directory
    except (ImportError, ValueError, AttributeError):
        return None


def _mirror(bundle: dict) -> Path:
    """In a worker: the private folder holding ``bundle``'s files at their absolute paths (made once)."""
    root = _MIRRORS.get(bundle["digest"])
    if root is not None:
        return root
    for old in list(_MIRRORS):  # one film at a time per worker
        shutil.rmtree(_MIRRORS.pop(old), ignore_errors=True)
    root = Path(tempfile.mkdtemp(prefix="sintesis-scene-", dir=_scratch()))
    for name, data in bundle["files"].items():
        dest = _in_mirror(root, name)
        dest.parent.mkdir(parents=True, exist_ok=True)
        dest.write_bytes(data)
    (root / ".out").mkdir()
    _MIRRORS[bundle["digest"]] = root
    import atexit
    atexit.register(shutil.rmtree, root, True)
    return root


def _in_mirror(root: Path, name: str) -> Path:
    rel = PurePosixPath(name).relative_to("/")
    if ".." in rel.parts:  # the client sends resolved paths; anything else stays out of the folder
        raise ParameterError(f"{name}: not a resolved absolute path")
    return root / rel


# --------------------------------------------------------------------------------------------- in a worker

def dask_setup(worker=None) -> None:
    """Preload of a local cluster's workers: Ctrl-C is the client's to handle (it closes the cluster).

    The workers share the terminal's process group, so without this each would die of the same SIGINT
    with a traceback of its own before the client could say "interrupted".
    """
    import signal
    import threading
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)


def _frame_renderer(job: FrameJob) -> FrameRenderer:
    fr = _RENDERERS.get(job.key())
    if fr is None:
        for old in _RENDERERS.values():  # one film at a time per worker
            old.release()
        _RENDERERS.clear()
        fr = _RENDERERS[job.key()] = FrameRenderer(job)
    return fr


def _encode(image, suffix: str | None, root: Path) -> bytes:
    """A frame's file bytes: exactly what ``write_image`` writes for ``suffix``; None: lossless PNG (video)."""
    if suffix is None:
        import io
        from PIL import Image
        buf = io.BytesIO()
        Image.fromarray(image[..., :3]).save(buf, format="PNG", compress_level=1)
        return buf.getvalue()
    from ..images import write_image
    p = write_image(root / ".out" / f"frame{suffix}", image)
    return p.read_bytes()


def render_batch_task(job: FrameJob, frames: list[int], suffix: str | None, bundle: dict) -> list[tuple]:
    """Run in a worker: draw ``frames`` of ``job`` from ``bundle``'s files; ``[(frame, bytes), …]``.

    A failure is returned, not raised (so the engine does not log it): ``[(frame, None, class, message)]``.
    """
    root = _mirror(bundle)
    local = FrameJob(str(_in_mirror(root, bundle["scene"])), job.overrides, job.allow_outside, job.size,
                     job.samples, job.fps)
    out: list[tuple] = []
    k = frames[0] if frames else -1
    try:
        fr = _frame_renderer(local)
        for k in frames:
            out.append((k, _encode(fr.render(k), suffix, root)))
    except Exception as exc:  # reported as one line by the client
        cls = type(exc).__name__ if isinstance(exc, SintesisError) else "SintesisError"
        text = str(exc) if isinstance(exc, SintesisError) else f"{type(exc).__name__}: {exc}"
        text = " ".join(text.replace(str(root), "").split())  # name the files as the client knows them
        return [(k, None, cls, text)]
    return out


# --------------------------------------------------------------------------------------------- the client

def _dask():
    """``distributed``'s client API, or a one-line error naming the extra to install."""
    try:
        import distributed
    except ImportError:
        raise ParameterError(f"--workers/--scheduler need dask.distributed, which is not installed: "
                             f"install the distributed extra ({EXTRA_HINT})") from None
    return distributed


def worker_threads(workers: int, cores: int | None = None) -> str:
    """``LP_NUM_THREADS`` for each of ``workers`` local workers: the caller's own value, else cores // workers."""
    own = os.environ.get("LP_NUM_THREADS", "").strip()
    if own:
        return own
    if cores is None:
        try:
            cores = len(os.sched_getaffinity(0))
        except AttributeError:  # pragma: no cover - not Linux
            cores = os.cpu_count() or 1
    return str(max(1, cores // max(1, workers)))


@contextmanager
def _quiet_engine():
    """The engine's loggers off while a render runs (a worker lost or Ctrl-C is ours to report)."""
    saved = {name: logging.getLogger(name).level for name in _QUIET}
    for name in _QUIET:
        logging.getLogger(name).setLevel(logging.CRITICAL + 1)  # even its CRITICAL "closed comm" lines
    try:
        yield
    finally:
        for name, level in saved.items():
            logging.getLogger(name).setLevel(level)


def check_scheduler_address(address: str) -> str:
    """``address`` if dask can parse it as a scheduler's (a known scheme, a port 1…65535), else one line."""
    _dask()
    from distributed.comm.addressing import parse_address, parse_host_port
    text = str(address).strip()
    if not text:
        raise ParameterError("--scheduler: empty address; expected e.g. tcp://HOST:8786")
    try:
        scheme, location = parse_address(text)
        from distributed.comm.registry import backends
        if scheme not in backends:
            raise ValueError(f"unknown address scheme {scheme!r} (known: {', '.join(sorted(backends))})")
        if scheme in ("tcp", "tls", "ws", "wss"):
            host, port = parse_host_port(location, default_port=8786)
            if not host or not 0 < int(port) < 65536:
                raise ValueError(f"{'port ' + str(port) + ' is outside 1…65535' if host else 'no host'}")
    except (ValueError, TypeError) as exc:
        raise ParameterError(f"--scheduler {text!r}: not a scheduler address "
                             f"({' '.join(str(exc).split())}); expected e.g. tcp://HOST:8786") from None
    return text


@contextmanager
def environ_kept():
    """This process's environment as it was after the block: dask's nanny writes its worker settings
    (``OMP_NUM_THREADS=1``, ``PYTHONHASHSEED`` …) into ``os.environ`` before spawning a worker and leaves
    them there, where every later subprocess (and the next cluster's workers) would inherit them."""
    saved = dict(os.environ)
    try:
        yield
    finally:
        if dict(os.environ) != saved:
            os.environ.clear()
            os.environ.update(saved)


def _client(dd, workers: int | None, scheduler: str | None):
    if scheduler is not None:
        scheduler = check_scheduler_address(scheduler)
        try:
            client = dd.Client(scheduler, timeout="20s")
        except (ValueError, TypeError) as exc:
            raise ParameterError(f"--scheduler {scheduler!r}: not a scheduler address "
                                 f"({' '.join(str(exc).split())}); expected e.g. tcp://HOST:8786") from None
        except (OSError, TimeoutError) as exc:
            raise ParameterError(f"--scheduler {scheduler}: cannot connect ({' '.join(str(exc).split())})") \
                from None
        try:
            client.wait_for_workers(1, timeout=60)
        except (TimeoutError, OSError):
            client.close()
            raise ParameterError(f"--scheduler {scheduler}: no worker joined within 60 s") from None
        return client, None
    import dask
    # dask starts workers with one BLAS/OpenMP thread (OMP_NUM_THREADS=1 …); numpy's results then differ from
    # this process's in the last bit now and then, and a frame by a pixel's level: the workers get this
    # process's environment instead, so their frames are the serial render's, byte for byte.
    spawn_env = {k: v for k, v in dask.config.get("distributed.nanny.pre-spawn-environ", {}).items()
                 if k not in BLAS_THREADS}
    import warnings
    with dask.config.set({"distributed.nanny.pre-spawn-environ": spawn_env}), warnings.catch_warnings():
        warnings.simplefilter("ignore")  # e.g. "Port 8787 is already in use" (its HTTP server takes another)
        cluster = dd.LocalCluster(n_workers=int(workers), processes=True, threads_per_worker=1,
                                  dashboard_address=None, silence_logs=logging.CRITICAL + 1, preload=[__name__],
                                  env={"LP_NUM_THREADS": worker_threads(int(workers))})
    return dd.Client(cluster), cluster


def _close(client, cluster) -> None:
    for thing in (client, cluster):
        if thing is None:
            continue
        try:
            thing.close()
        except Exception:  # a cluster torn down by Ctrl-C or a lost scheduler: nothing left to close
            pass


def batches(todo: list[int], workers: int, most: int = MAX_BATCH) -> list[list[int]]:
    """``todo`` in consecutive batches: about four per worker (so the load balances), at most ``most`` frames."""
    if not todo:
        return []
    size = max(1, min(most, len(todo) // max(1, 4 * workers)))
    return [todo[i:i + size] for i in range(0, len(todo), size)]


def _write_bytes(path: Path, data: bytes) -> None:
    from .._atomic import atomic_path
    try:
        with atomic_path(path) as tmp:
            tmp.write_bytes(data)
    except OSError as exc:
        raise errors.ImageError(f"{path}: cannot write frame ({exc.strerror or exc})") from None


def _decode(data: bytes):
    import io
    import numpy as np
    from PIL import Image
    with Image.open(io.BytesIO(data)) as im:
        return np.asarray(im.convert("RGB"))


def _failure(scene_file: str, item: tuple) -> SintesisError:
    k, _, cls, text = item
    kind = getattr(errors, cls, SintesisError)
    if not (isinstance(kind, type) and issubclass(kind, SintesisError)):
        kind = SintesisError
    where = "" if text.startswith(scene_file) else f"{scene_file}: "
    frame = "" if f"frame {k}" in text else f"frame {k}: "
    return kind(f"{where}{frame}{text}")


def render_distributed(job: FrameJob, frames: FrameRange, output: str | Path, workers: int | None = None,
                       scheduler: str | None = None, resume: bool = False, progress: bool | None = None,
                       scene=None) -> Report:
    """Render ``frames`` on dask workers (a local cluster of ``workers`` processes or ``scheduler``'s cluster)
    that need not see this machine's disk; the frames are written here (``scene``: already loaded)."""
    if workers is not None and workers < 1:
        raise ParameterError(f"--workers must be ≥ 1, got {workers}")
    if workers is None and scheduler is None:
        raise ParameterError("render_distributed needs workers or a scheduler address")
    dd = _dask()  # before any file is touched: a missing extra, a bad address
    if scheduler is not None:
        check_scheduler_address(scheduler)
    kind = output_kind(output)
    report = Report()
    if kind == "sequence":
        todo, report.skipped = pending_frames(frames, output, resume)
        pattern = str(Path(output).resolve())
        Path(pattern).parent.mkdir(parents=True, exist_ok=True)
        suffix = Path(pattern).suffix.lower()
    else:
        todo, pattern, suffix = list(frames), None, None
    # The scene is loaded here too: bad input fails now, with one line, not inside a worker.
    if scene is None:
        from ..scene import load_scene
        scene = load_scene(job.scene, job.overrides, allow_outside=job.allow_outside)
    w, h = job.size or scene.size
    report.size = (int(w), int(h))
    job = FrameJob(str(absolute(job.scene)), job.overrides, job.allow_outside, (int(w), int(h)),
                   job.samples, job.fps)
    if not todo:
        return report
    bundle = scene_bundle(job.scene, scene)
    with _quiet_engine(), environ_kept():
        client, cluster = _client(dd, workers, scheduler)
        try:
            _run(dd, client, job, todo, kind, pattern, suffix, bundle, output, report, progress)
        except (dd.CancelledError, dd.comm.CommClosedError) as exc:
            raise SintesisError(f"{job.scene}: lost the connection to the cluster ({type(exc).__name__})") \
                from None
        finally:
            _close(client, cluster)
    return report


def _workers(client) -> int:
    return len(client.scheduler_info().get("workers", {})) or 1


def _completed(dd, client, job, todo, suffix, data):
    """Each batch's frames as it completes; about ``IN_FLIGHT`` batches a worker are queued at a time, so a
    long film neither floods the scheduler nor makes Ctrl-C wait for thousands of tasks to be cancelled."""
    tag = uuid.uuid4().hex[:12]
    pending = iter(batches(todo, _workers(client)))

    def submit(b):
        return client.submit(render_batch_task, job, b, suffix, data, pure=False,
                             key=f"sintesis-frames-{tag}-{b[0]}-{b[-1]}")

    first = [submit(b) for b in itertools.islice(pending, IN_FLIGHT * _workers(client))]
    running = dd.as_completed(first)
    for fut in running:
        items = _result(dd, fut, job)
        for b in itertools.islice(pending, max(1, IN_FLIGHT * _workers(client) - running.count())):
            running.add(submit(b))  # workers that joined since get work too
        yield items


def _run(dd, client, job, todo, kind, pattern, suffix, bundle, output, report, progress) -> None:
    [data] = client.scatter([bundle], broadcast=True, hash=False)
    results = _completed(dd, client, job, todo, suffix, data)
    with progress_bar(len(todo), progress) as bar:
        if kind == "sequence":
            for items in results:
                for k, encoded in items:
                    _write_bytes(frame_path(pattern, k), encoded)
                    report.rendered.append(k)
                    bar.update(1)
            report.rendered.sort()
            return
        waiting: dict[int, bytes] = {}
        order = iter(todo)
        nxt = next(order, None)
        with VideoWriter(output, job.fps) as out:
            for items in results:
                for k, encoded in items:
                    waiting[k] = encoded
                    bar.update(1)
                while nxt is not None and nxt in waiting:  # append strictly in frame order
                    out.append(_decode(waiting.pop(nxt)))
                    report.rendered.append(nxt)
                    nxt = next(order, None)


def _result(dd, fut, job) -> list[tuple]:
    try:
        items = fut.result()
    except dd.KilledWorker:
        raise SintesisError(f"{job.scene}: frames of task {fut.key}: the workers drawing them kept dying "
                            "(out of memory, or a crash in the GL driver?)") from None
    finally:
        fut.release()
    if items and items[0][1] is None:
        raise _failure(job.scene, items[0])
    return items


__all__ = ["render_distributed", "render_batch_task", "scene_bundle", "scene_files", "worker_threads", "batches",
           "check_scheduler_address", "absolute",
           "environ_kept"]
