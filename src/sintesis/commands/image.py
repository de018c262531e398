"""``sintesis image <effect>``: the image processing of chapter 9 on files.

::

    sintesis image brightness --factor 1.6 in.png -o out.png
    sintesis image convolve --preset edges --wrap mirror in.png -o out.png
    sintesis image chain in.png -o out.png grayscale convolve:edges brightness:1.6
    sintesis image morph a.png b.png --frames 30 -o morph.mp4
    sintesis image shader book:listing-9.2 a.png b.png -o out.png --set alfa=0.33

Outputs are written to a temporary name and renamed when complete, so a
failed run leaves no output file.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

VIDEO_SUFFIXES = (".mp4", ".mov", ".mkv", ".avi", ".webm", ".m4v")


def _io(p, inputs: int = 1) -> None:
    if inputs == 1:
        p.add_argument("input", help="image file (PNG, JPEG, …)")
    else:
        p.add_argument("input_a", metavar="A", help="first image")
        p.add_argument("input_b", metavar="B", help="second image, the same size")
    p.add_argument("-o", "--output", required=True, help="output image file (written atomically)")
    p.add_argument("--tile", type=int, default=None, metavar="N",
                   help="process in tiles of at most N pixels a side (default: the GL limit)")
    _backend(p)


BACKEND_HELP = ("where the effect runs: gl (the GLSL passes), cpu (OpenCV, the cpu extra) or auto (cpu when GL is "
                "a software rasteriser such as llvmpipe and the effect has a CPU path, else gl); default "
                "$SINTESIS_IMAGE_BACKEND, else auto")


def _backend(p) -> None:
    p.add_argument("--backend", choices=["auto", "gl", "cpu"], default=None, help=BACKEND_HELP)


def add_parser(sub) -> None:
    p = sub.add_parser("image", help="image processing on the GPU: effects, convolution, warps, morphs (chapter 9)",
                       description="Image processing on the GPU with fragment shaders (chapter 9). Where GL is a "
                                   "software rasteriser (llvmpipe) the per-pixel effects, convolution and flips "
                                   "run on the CPU with OpenCV instead, with the same pixels (--backend).")
    effects = p.add_subparsers(dest="effect", metavar="EFFECT", parser_class=type(p))
    p.set_defaults(func=run, effect=None)

    e = effects.add_parser("brightness", help="multiply the colour by a factor (Listing 9.1)")
    e.add_argument("--factor", type=float, default=1.6, help="> 1 brighter, < 1 darker (default 1.6)")
    _io(e)
    e = effects.add_parser("negative", help="one minus the colour (section 9.1.2)")
    _io(e)
    e = effects.add_parser("grayscale", aliases=["greyscale"],
                           help="r = g = b = the plain average of r, g, b (section 9.1.3), or Rec. 709 luma",
                           description="Grey levels, section 9.1.3: by default r = g = b = (r + g + b) / 3, the "
                                       "book's plain average; --weights rec709 takes the weighted mean "
                                       "0.2126 r + 0.7152 g + 0.0722 b instead.")
    e.add_argument("--weights", default="average", choices=["average", "rec709"],
                   help="average (default: the book's 1/3 each) or rec709 (0.2126, 0.7152, 0.0722)")
    _io(e)
    e = effects.add_parser("blend", help="mix two images, a·(1−alpha) + b·alpha (Listing 9.2)")
    e.add_argument("--alpha", type=float, default=0.5, help="in [0, 1] (default 0.5)")
    _io(e, 2)
    e = effects.add_parser("difference", help="|a − b| of two images (Exercise 9.1)")
    _io(e, 2)

    e = effects.add_parser("convolve", help="filter with an m×n kernel (eq 9.1, Table 9.1)")
    k = e.add_mutually_exclusive_group(required=True)
    k.add_argument("--preset", choices=["blur", "sharpen", "edges"], help="a filter of Table 9.1")
    k.add_argument("--kernel", help='rows separated by ";", weights by ",": "0,-1,0;-1,5,-1;0,-1,0"')
    e.add_argument("--normalize", action="store_true", help="divide the weights by their sum")
    e.add_argument("--wrap", choices=["clamp", "repeat", "mirror"], default="clamp",
                   help="what lies beyond the border (default clamp: the nearest edge pixel)")
    _io(e)

    e = effects.add_parser("flip", help="mirror left–right or top–bottom (Exercise 9.4)")
    d = e.add_mutually_exclusive_group(required=True)
    d.add_argument("--horizontal", action="store_true", help="left–right")
    d.add_argument("--vertical", action="store_true", help="top–bottom")
    _io(e)
    e = effects.add_parser("scale", help="resize keeping the aspect ratio (section 9.4)")
    e.add_argument("--factor", type=float, required=True, help="output size = round(factor · size)")
    _io(e)
    e = effects.add_parser("swirl", help="turn the middle of the image (Figure 9.1)")
    e.add_argument("--angle", type=float, default=3.0, help="radians at the centre (default 3.0)")
    e.add_argument("--radius", type=float, default=0.5, help="fraction of the shorter side (default 0.5)")
    e.add_argument("--center", default="0.5,0.5", help="fraction of width,height (default 0.5,0.5)")
    _io(e)
    e = effects.add_parser("warp", help="distort with a displaced grid mesh (Figure 9.5)")
    e.add_argument("--grid", default=None,
                   help="COLSxROWS cells (default 16x16, or the displacement file's; the ripple needs 2x2 or more)")
    w = e.add_mutually_exclusive_group()
    w.add_argument("--displace", metavar="FILE",
                   help="per-vertex offsets in pixels: .npy (rows+1, cols+1, 2) or text 'dx dy' per vertex")
    w.add_argument("--function", choices=["ripple"], default=None, help="a built-in displacement (default ripple)")
    _io(e)
    e = effects.add_parser("morph", help="morph one image into another: frames to a video, GIF or files (section 9.4)")
    e.add_argument("input_a", metavar="A", help="first image")
    e.add_argument("input_b", metavar="B", help="last image, the same size")
    e.add_argument("-o", "--output", required=True,
                   help="morph.mp4, morph.gif or a numbered pattern such as frames/%%04d.png")
    e.add_argument("--frames", type=int, default=30, help="number of frames, first = A, last = B (default 30)")
    e.add_argument("--fps", type=float, default=15.0, help="frames per second of a video or GIF (default 15)")
    e.add_argument("--grid", default="16x16", help="COLSxROWS cells of the mesh (default 16x16)")
    m = e.add_mutually_exclusive_group()
    m.add_argument("--pairs", metavar="FILE", help="point pairs, one 'xa ya xb yb' (pixels) per line")
    m.add_argument("--displace", metavar="FILE", help="offsets of the mesh on B, as for warp")
    e.add_argument("--tile", type=int, default=None, metavar="N", help=argparse.SUPPRESS)
    _backend(e)
    e = effects.add_parser("fxaa", help="fast approximate antialiasing of a finished image (section 9.3)")
    _io(e)
    e = effects.add_parser("shader", help="run your own fragment shader over one or two images (Listings 9.1–9.3)",
                           description="Run a fragment shader over one or two images. It reads the first image "
                                       "as imagen (or imagenA, image), the second as imagenB (or image_b), the "
                                       "pixel's texture coordinate as coordenadaTextura (or v_texcoord), or the "
                                       "pixel's colour as `in vec4 color` (Listing 9.1); texel_size, image_size, "
                                       "time and desplazamiento (vec2[k*k], the k×k neighbourhood's offsets) are "
                                       "filled by sintesis. #version may be left out; #include finds files beside "
                                       "the shader and sintesis's shared GLSL.")
    e.add_argument("fragment", metavar="FRAG", help="a .glsl file, or book:listing-9.1 (…9.2, 9.3)")
    e.add_argument("input", metavar="INPUT", help="image file")
    e.add_argument("input2", metavar="INPUT2", nargs="?", default=None,
                   help="second image, the same size (for a shader that declares imagenB)")
    e.add_argument("-o", "--output", required=True, help="output image file (written atomically)")
    e.add_argument("--set", dest="values", action="append", default=[], metavar="NAME=VALUE",
                   help="a uniform's value: a number, true/false, or comma-separated numbers for vectors, "
                        "matrices (row by row) and arrays; blur, sharpen or edges for a float[9] "
                        "(repeat for several uniforms)")
    e.add_argument("--wrap", choices=["clamp", "repeat", "mirror"], default="clamp",
                   help="what the shader reads beyond the border (default clamp: the nearest edge pixel)")
    e.add_argument("--filter", choices=["nearest", "linear"], default="nearest",
                   help="how the images are sampled between texel centres (default nearest)")
    e.add_argument("--tile", type=int, default=None, metavar="N", help=argparse.SUPPRESS)
    _backend(e)

    e = effects.add_parser("chain", help="several effects in one go: one upload, ping-pong passes, one download",
                           description="Steps are NAME[:VALUE[:VALUE…]] (values may be key=value): "
                                       "brightness:1.6, negative, grayscale[:rec709], "
                                       "convolve:PRESET|KERNEL[:WRAP[:normalize]], flip:horizontal|vertical, "
                                       "scale:FACTOR, swirl:ANGLE[:RADIUS], warp[:ripple|FILE[:GRID]], fxaa, "
                                       "shader:FILE[:NAME=VALUE…] (your fragment shader, FILE or book:listing-9.N).")
    e.add_argument("input", help="image file")
    e.add_argument("-o", "--output", required=True, help="output image file")
    e.add_argument("steps", nargs="+", metavar="STEP", help="effects in order")
    e.add_argument("--tile", type=int, default=None, metavar="N", help=argparse.SUPPRESS)
    _backend(e)


def _center(text: str) -> tuple[float, float]:
    from ..errors import ParameterError
    try:
        x, y = (float(v) for v in text.split(","))
    except ValueError:
        raise ParameterError(f"--center {text!r}: expected two numbers x,y (fractions of width and height)") from None
    return x, y


def run(args) -> int:
    from .. import imaging
    from ..errors import ParameterError
    from ..images import read_image, write_image

    effect = {"greyscale": "grayscale"}.get(args.effect, args.effect)
    if effect is None:
        print("sintesis image: choose an effect (sintesis image --help)", file=sys.stderr)
        return 2
    tile = args.tile
    if tile is not None and tile < 1:
        raise ParameterError(f"--tile must be ≥ 1, got {tile}")

    if effect == "morph":
        a, b = read_image(args.input_a), read_image(args.input_b)
        displacement = imaging.load_displacement(args.displace, imaging.parse_grid(args.grid))[0] \
            if args.displace else None
        pairs = imaging.load_pairs(args.pairs) if args.pairs else None
        frames = imaging.morph_frames(a, b, args.frames, args.grid, displacement, pairs, tile=tile,
                                      backend=args.backend)
        write_frames(args.output, frames, args.fps)
        return 0

    if effect == "shader":
        run_shader(args, tile)
        return 0

    if effect in ("blend", "difference"):
        a, b = read_image(args.input_a), read_image(args.input_b)
        kw = {"tile": tile, "backend": args.backend}
        out = imaging.blend(a, b, args.alpha, **kw) if effect == "blend" else imaging.difference(a, b, **kw)
        write_image(args.output, out)
        return 0

    img = read_image(args.input)
    if effect == "brightness":
        out = imaging.brightness(img, args.factor, tile=tile, backend=args.backend)
    elif effect == "negative":
        out = imaging.negative(img, tile=tile, backend=args.backend)
    elif effect == "grayscale":
        out = imaging.grayscale(img, args.weights, tile=tile, backend=args.backend)
    elif effect == "convolve":
        kernel = imaging.as_kernel(args.preset or args.kernel, args.normalize)
        note = imaging.even_note(kernel)
        if note:
            print(f"sintesis image convolve: {note}", file=sys.stderr)
        out = imaging.convolve(img, kernel, wrap=args.wrap, tile=tile, backend=args.backend)
    elif effect == "flip":
        out = imaging.flip(img, "horizontal" if args.horizontal else "vertical", tile=tile, backend=args.backend)
    elif effect == "scale":
        out = imaging.scale(img, args.factor, tile=tile, backend=args.backend)
    elif effect == "swirl":
        out = imaging.swirl(img, args.angle, args.radius, _center(args.center), tile=tile, backend=args.backend)
    elif effect == "warp":
        grid = imaging.parse_grid(args.grid) if args.grid else None
        if args.displace:
            displacement, grid = imaging.load_displacement(args.displace, grid)
        else:
            displacement = args.function or "ripple"
        out = imaging.warp(img, displacement, grid, tile=tile, backend=args.backend)
    elif effect == "fxaa":
        out = imaging.fxaa(img, tile=tile, backend=args.backend)
    elif effect == "chain":
        out = imaging.chain(img, args.steps, tile=tile, backend=args.backend)
    else:  # pragma: no cover - argparse only offers the effects above
        raise ParameterError(f"unknown effect {effect!r}")
    write_image(args.output, out)
    return 0


def run_shader(args, tile: int | None) -> None:
    """``sintesis image shader``: the shader is checked (file, includes, --set values) before any image is read."""
    from .. import imaging
    from ..errors import ParameterError
    from ..images import read_image, write_image
    from ..passes.image.user_glsl import parse_assignment

    values = dict(parse_assignment(v) for v in args.values)
    p = imaging.UserShader(args.fragment, values, args.wrap, args.filter)
    given = 1 if args.input2 is None else 2
    if p.inputs == 2 and given == 1:
        raise ParameterError(f"{p.label} reads two images ({', '.join(p.samplers)}): give INPUT2")
    if p.inputs == 1 and given == 2:
        raise ParameterError(f"{p.label} reads one image (it declares no imagenB or image_b): drop INPUT2")
    images = [read_image(args.input)] + ([read_image(args.input2)] if given == 2 else [])
    out = imaging.shader(images[0], p, *images[1:], tile=tile, backend=args.backend)
    write_image(args.output, out)


def write_frames(output: str | Path, frames, fps: float = 15.0) -> None:
    """Frames to a video (through imageio-ffmpeg), a GIF, or numbered image files (``frames/%04d.png``).

    Videos and GIFs appear only when complete; each numbered file is written atomically.
    """
    import numpy as np

    from .._atomic import atomic_path
    from ..errors import ParameterError
    from ..images import write_image

    out = str(output)
    if not (fps > 0):
        raise ParameterError(f"--fps must be > 0, got {fps}")
    if "%" in out:
        try:
            out % 0
        except (TypeError, ValueError):
            raise ParameterError(f"{out}: a frame pattern needs one integer field such as %04d") from None
        for i, f in enumerate(frames):
            write_image(out % i, f)
        return
    suffix = Path(out).suffix.lower()
    if suffix == ".gif":
        import imageio.v3 as iio
        stack = [np.asarray(f)[..., :3] if np.asarray(f).ndim == 3 else f for f in frames]
        with atomic_path(out) as tmp:
            iio.imwrite(tmp, np.stack(stack), extension=".gif", duration=1000.0 / fps, loop=0)
        return
    if suffix in VIDEO_SUFFIXES:
        try:
            import imageio.v2 as iio2
            import imageio_ffmpeg  # noqa: F401  (the writer's backend; say so if it is missing)
        except ImportError:
            raise ParameterError("video output needs imageio and imageio-ffmpeg (pip install 'sintesis[video]'); "
                                 "or write frames/%04d.png") from None
        with atomic_path(out) as tmp:
            writer = iio2.get_writer(tmp, format="FFMPEG", mode="I", fps=fps, codec="libx264",
                                     macro_block_size=1, ffmpeg_log_level="error")
            try:
                for f in frames:
                    f = np.asarray(f)
                    f = np.repeat(f, 3, axis=2) if f.ndim == 3 and f.shape[2] == 1 else f[..., :3]
                    # yuv420p needs even sides: repeat the last row / column.
                    f = np.pad(f, ((0, f.shape[0] % 2), (0, f.shape[1] % 2), (0, 0)), mode="edge")
                    writer.append_data(f)
            finally:
                writer.close()
        return
    raise ParameterError(f"{out}: a morph is written as a video ({', '.join(VIDEO_SUFFIXES)}), a .gif, "
                         "or numbered images such as frames/%04d.png")
