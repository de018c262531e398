"""Image processing (chapter 9): sintesis's two backends against scipy.ndimage and OpenCV, in one run.

On 2048×2048 and 4096×4096 RGBA uint8 images (opaque), upload and download
included for sintesis's GL backend:

- convolution with a 5×5 and a 15×15 Gaussian (rank 1): sintesis on GL as it
  chooses (two 1-D passes) and forced to one m×n pass, sintesis's CPU backend
  (``backend="cpu"``: OpenCV under the GLSL passes' rules),
  ``scipy.ndimage.correlate`` (one 2-D pass), scipy's two ``correlate1d``,
  ``cv2.filter2D`` and ``cv2.sepFilter2D``;
- a random 7×5 kernel (rank > 1: no separable path for anyone);
- a three-effect chain, greyscale → edges (Table 9.1) → brightness 1.6:
  ``sintesis.imaging.chain`` on GL (one upload, ping-pong, one download) and
  on the CPU, against the same three steps in numpy + scipy and in OpenCV.

Every contender runs at least twice and keeps its best wall time; the ratio is
the contender's time over sintesis GL's (> 1: sintesis GL is faster). The CPU
column is the process's CPU time in that run, all threads counted: llvmpipe
and OpenCV use every core, scipy one. The closing table gives, per task and
size, OpenCV's best time over the CPU backend's (the goal: at least 0.8) and
which backend ``auto`` picks here. The raw OpenCV calls filter the opacity
too (sintesis keeps it), so they do a little less work. Results are checked
against scipy before timing. Run: ``.venv/bin/python benchmarks/bench_image.py``
(``--size 1024`` for a quick run; ``--size 2048 4096`` is the default).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

SIZES = (2048, 4096)


REPEAT = 3
CPU = "sintesis cpu (OpenCV inside)"
PAIRS: dict = {}  # task → (the cpu backend's call, OpenCV's fastest call for it), timed in turn for the goal
PAIRED_RUNS = 9


def best_of(fn, repeat: int | None = None) -> tuple[float, float]:
    """Best wall time of ``repeat`` (≥ 2) runs, and the process CPU time of that run.

    A call under 0.3 s runs more often (up to 15 times, or 2 s in all), so that the best of its
    runs is not one that other work on the machine happened to slow down.

    CPU time counts every thread (llvmpipe renders on all cores, OpenCV too),
    so on a busy machine it shows the work done when the wall time cannot.
    """
    best = (float("inf"), float("inf"))
    runs, spent = 0, 0.0
    while runs < max(2, repeat or REPEAT) or (best[0] < 0.3 and runs < 15 and spent < 2.0):
        c0, t0 = time.process_time(), time.perf_counter()
        fn()
        t, c = time.perf_counter() - t0, time.process_time() - c0
        runs, spent = runs + 1, spent + t
        if t < best[0]:
            best = (t, c)
    return best


def paired(cpu, opencv, runs: int = PAIRED_RUNS) -> tuple[float, float, float, float]:
    """The two calls in turn, ``runs`` times each: best wall and CPU time of each. Taking turns
    exposes both to the same load from other work, which a run of one after the other does not."""
    best = [float("inf")] * 4
    for _ in range(runs):
        for k, fn in ((0, cpu), (2, opencv)):
            c0, t0 = time.process_time(), time.perf_counter()
            fn()
            best[k] = min(best[k], time.perf_counter() - t0)
            best[k + 1] = min(best[k + 1], time.process_time() - c0)
    return tuple(best)


def gaussian(n: int) -> np.ndarray:
    g = np.exp(-np.linspace(-2.0, 2.0, n) ** 2)
    g /= g.sum()
    return g


def _check(ours: np.ndarray, ref: np.ndarray, what: str) -> None:
    err = np.abs(ours[..., :3].astype(np.int32) - ref[..., :3].astype(np.int32)).max()
    if err > 1:
        raise AssertionError(f"{what}: sintesis differs from scipy by {err} levels")


def bench_convolution(img: np.ndarray, n: int) -> list[tuple[str, str, float]]:
    import cv2
    import scipy.ndimage as ndi
    from sintesis import imaging

    g = gaussian(n)
    k = np.outer(g, g)
    k3 = k[:, :, None]
    small = img[:256, :256]
    ref = np.clip(np.round(ndi.correlate(small.astype(np.float64), k3, mode="nearest")), 0, 255)
    _check(imaging.convolve(small, k, backend="gl"), ref, f"{n}x{n} separable")
    _check(imaging.convolve(small, k, separable=False, backend="gl"), ref, f"{n}x{n} general")
    _check(imaging.convolve(small, k, backend="cpu"), ref, f"{n}x{n} cpu")
    task = f"convolve {n}×{n} Gaussian"
    kf = k.astype(np.float32)
    gf = g.astype(np.float32)
    PAIRS[task] = (lambda: imaging.convolve(img, k, backend="cpu"),
                   lambda: cv2.sepFilter2D(img, -1, gf, gf, borderType=cv2.BORDER_REPLICATE))
    return [
        (task, "sintesis gl (two 1-D passes)", best_of(lambda: imaging.convolve(img, k, backend="gl"))),
        (task, "sintesis gl (one m×n pass)", best_of(lambda: imaging.convolve(img, k, separable=False,
                                                                              backend="gl"))),
        (task, CPU, best_of(lambda: imaging.convolve(img, k, backend="cpu"))),
        (task, "scipy.ndimage.correlate", best_of(lambda: ndi.correlate(img, k3, mode="nearest"))),
        (task, "scipy correlate1d ×2", best_of(lambda: ndi.correlate1d(ndi.correlate1d(img, g, axis=1, mode="nearest"),
                                                                       g, axis=0, mode="nearest"))),
        (task, "cv2.filter2D", best_of(lambda: cv2.filter2D(img, -1, kf, borderType=cv2.BORDER_REPLICATE))),
        (task, "cv2.sepFilter2D", best_of(lambda: cv2.sepFilter2D(img, -1, gf, gf, borderType=cv2.BORDER_REPLICATE))),
    ]


def bench_general(img: np.ndarray) -> list[tuple[str, str, float]]:
    import cv2
    import scipy.ndimage as ndi
    from sintesis import imaging

    k = np.random.default_rng(0).random((7, 5))
    k /= k.sum()
    small = img[:256, :256]
    ref = np.clip(np.round(ndi.correlate(small.astype(np.float64), k[:, :, None], mode="nearest")), 0, 255)
    _check(imaging.convolve(small, k, backend="gl"), ref, "7x5 random")
    _check(imaging.convolve(small, k, backend="cpu"), ref, "7x5 random cpu")
    task = "convolve 7×5 random"
    PAIRS[task] = (lambda: imaging.convolve(img, k, backend="cpu"),
                   lambda: cv2.filter2D(img, -1, k.astype(np.float32), borderType=cv2.BORDER_REPLICATE))
    return [
        (task, "sintesis gl", best_of(lambda: imaging.convolve(img, k, backend="gl"))),
        (task, CPU, best_of(lambda: imaging.convolve(img, k, backend="cpu"))),
        (task, "scipy.ndimage.correlate", best_of(lambda: ndi.correlate(img, k[:, :, None], mode="nearest"))),
        (task, "cv2.filter2D", best_of(lambda: cv2.filter2D(img, -1, k.astype(np.float32),
                                                              borderType=cv2.BORDER_REPLICATE))),
    ]


def bench_chain(img: np.ndarray) -> list[tuple[str, str, float]]:
    import cv2
    import scipy.ndimage as ndi
    from sintesis import imaging

    edges = imaging.PRESETS["edges"]

    def numpy_scipy(a):
        # Each step rounded and clamped to 8 bits, as the GPU chain keeps RGBA8 between passes.
        grey = np.round(a[..., :3].astype(np.float32).mean(axis=2))
        e = np.clip(np.round(ndi.correlate(grey, edges.astype(np.float32), mode="nearest")), 0, 255)
        out = np.empty_like(a)
        out[..., :3] = np.clip(np.round(e * 1.6), 0, 255)[..., None]
        out[..., 3] = a[..., 3]
        return out

    m = np.zeros((4, 4), np.float32)
    m[:3, :3] = 1.0 / 3.0
    m[3, 3] = 1.0

    def opencv(a):
        grey = cv2.transform(a, m)                       # r = g = b = mean, alpha kept, saturated to uint8
        e = cv2.filter2D(grey, -1, edges.astype(np.float32), borderType=cv2.BORDER_REPLICATE)
        e[..., 3] = a[..., 3]
        return cv2.convertScaleAbs(e, alpha=1.6)          # saturating ×1.6 (alpha 255 stays 255)

    steps = ["grayscale", ("convolve", "edges"), ("brightness", 1.6)]
    small = img[:256, :256]
    _check(imaging.chain(small, steps, backend="gl"), numpy_scipy(small), "chain")
    _check(imaging.chain(small, steps, backend="cpu"), numpy_scipy(small), "chain cpu")
    task = "chain grey→edges→×1.6"
    PAIRS[task] = (lambda: imaging.chain(img, steps, backend="cpu"), lambda: opencv(img))
    return [
        (task, "sintesis gl chain", best_of(lambda: imaging.chain(img, steps, backend="gl"))),
        (task, CPU, best_of(lambda: imaging.chain(img, steps, backend="cpu"))),
        (task, "numpy + scipy.ndimage", best_of(lambda: numpy_scipy(img))),
        (task, "OpenCV", best_of(lambda: opencv(img))),
    ]


def table(rows: list[tuple[str, str, tuple[float, float]]]) -> str:
    lines = [f"{'task':<28} {'contender':<30} {'wall (s)':>9} {'÷ sintesis gl':>14} {'cpu (s)':>8}"]
    base: dict[str, float] = {}
    for task, who, (t, c) in rows:
        base.setdefault(task, t)  # the first row of each task is sintesis GL's own choice
        lines.append(f"{task:<28} {who:<30} {t:>9.3f} {t / base[task]:>14.2f} {c:>8.3f}")
    return "\n".join(lines)


GOAL = 0.8  # the CPU backend at least 0.8× OpenCV's speed


def summary(results: dict[int, list[tuple[str, str, tuple[float, float]]]],
            pairs: dict[int, dict[str, tuple[float, float, float, float]]], auto: str) -> str:
    """Per task and size: GL, the best OpenCV and scipy calls (wall, from the table), and the goal's
    ratio, OpenCV's time over the CPU backend's, from the two timed in turn (:func:`paired`), in wall
    time and in process CPU time (steadier when other work shares the cores)."""
    lines = [f"{'task':<28} {'size':>5} {'gl (s)':>8} {'scipy (s)':>9} {'cpu (s)':>8} {'OpenCV (s)':>10} "
             f"{'OpenCV ÷ cpu':>13} {'(cpu time)':>10} {'gl ÷ cpu':>9}  goal: ≥ {GOAL}"]
    for size, rows in results.items():
        for task in dict.fromkeys(r[0] for r in rows):
            mine = [r for r in rows if r[0] == task]
            gl = min(t for _, who, (t, _) in mine if who.startswith("sintesis gl"))
            sp = min(t for _, who, (t, _) in mine if "scipy" in who)
            cpu, cpu_c, cv, cv_c = pairs[size][task]
            lines.append(f"{task:<28} {size:>5} {gl:>8.3f} {sp:>9.3f} {cpu:>8.3f} {cv:>10.3f} {cv / cpu:>13.2f} "
                         f"{cv_c / cpu_c:>10.2f} {gl / cpu:>9.2f}  {'met' if cv / cpu >= GOAL else 'not met'}")
    lines.append(f"cpu and OpenCV here: the two calls in turn, best of {PAIRED_RUNS} each (OpenCV: sepFilter2D for "
                 "the Gaussians, filter2D for 7×5, the chain's four calls); backend='auto' here: " + auto)
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> str:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, nargs="+", default=list(SIZES),
                        help=f"image sides in pixels (default {' '.join(map(str, SIZES))})")
    parser.add_argument("--repeat", type=int, default=3, help="runs per contender, best kept (default 3)")
    args = parser.parse_args(argv if argv is not None else [])
    global REPEAT
    REPEAT = max(2, args.repeat)
    import os

    from sintesis import imaging
    from sintesis.gl.context import get_context, info
    i = info(get_context())
    results, pairs = {}, {}
    texts = []
    for size in args.size:
        img = np.random.default_rng(1).integers(0, 256, (size, size, 4), dtype=np.uint8)
        img[..., 3] = 255
        rows = bench_convolution(img, 5) + bench_convolution(img, 15) + bench_general(img) + bench_chain(img)
        results[size] = rows
        pairs[size] = {task: paired(*fns) for task, fns in PAIRS.items()}
        texts.append(f"image processing, {size}×{size} RGBA uint8, GL: {i['renderer']}, {os.cpu_count()} CPUs; "
                     f"best wall time of {REPEAT} runs; sintesis gl includes upload and download\n" + table(rows))
    auto = imaging.choose_backend(["grayscale", "convolve:edges", "brightness:1.6"], "auto")
    text = "\n\n".join(texts) + "\n\n" + summary(results, pairs, auto)
    print(text)
    return text


if __name__ == "__main__":
    import sys
    main(sys.argv[1:])
