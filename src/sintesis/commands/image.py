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

VIDEO_SUFFIXES = (".mp4", ".m4v", ".mov", ".mkv", ".avi", ".webm")  # animation.video.VIDEO_CODECS


EXAMPLES = {  # effect → example command lines, the end of its --help
    "brightness": ["sintesis image brightness --factor 1.6 in.png -o brighter.png",
                   "sintesis image brightness --factor 0.5 in.png -o darker.png"],
    "negative": ["sintesis image negative in.png -o negative.png"],
    "grayscale": ["sintesis image grayscale in.png -o grey.png",
                  "sintesis image grayscale --weights rec709 in.png -o luma.png"],
    "blend": ["sintesis image blend --alpha 0.33 a.png b.png -o mix.png"],
    "difference": ["sintesis image difference a.png b.png -o diff.png"],
    "convolve": ["sintesis image convolve --preset edges in.png -o edges.png",
                 "sintesis image convolve --kernel '1,2,1;2,4,2;1,2,1' --normalize in.png -o blur.png",
                 "sintesis image convolve --preset sharpen --wrap mirror in.png -o sharp.png"],
    "flip": ["sintesis image flip --horizontal in.png -o mirrored.png",
             "sintesis image flip --vertical in.png -o upside_down.png"],
    "scale": ["sintesis image scale --factor 0.5 in.png -o half.png"],
    "swirl": ["sintesis image swirl --angle 90 in.png -o swirl.png          # degrees",
              "sintesis image swirl --angle 270 --radius 0.3 --center 0.4,0.6 in.png -o swirl.png"],
    "warp": ["sintesis image warp in.png -o ripple.png",
             "sintesis image warp --grid 4x4 --displace offsets.txt in.png -o warped.png"],
    "morph": ["sintesis image morph a.png b.png --frames 30 -o morph.mp4",
              "sintesis image morph a.png b.png --pairs points.txt -o frames/%04d.png"],
    "fxaa": ["sintesis image fxaa render.png -o smooth.png"],
    "shader": ["sintesis image shader book:listing-9.1 in.png -o out.png",
               "sintesis image shader book:listing-9.2 a.png b.png -o out.png --set alfa=0.33",
               "sintesis image shader my_effect.frag in.png -o out.png --set strength=2"],
    "chain": ["sintesis image chain in.png -o out.png grayscale convolve:edges brightness:1.6",
              "sintesis image chain in.png -o out.png swirl:90:0.4 fxaa        # swirl in degrees"],
}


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
    from ._args import examples
    p = sub.add_parser("image", help="image processing on the GPU: effects, convolution, warps, morphs (chapter 9)",
                       description="Image processing on the GPU with fragment shaders (chapter 9). Where GL is a "
                                   "software rasteriser (llvmpipe) the per-pixel effects, convolution and flips "
                                   "run on the CPU with OpenCV instead, with the same pixels (--backend).",
                       **examples(EXAMPLES["convolve"][0], EXAMPLES["chain"][0], EXAMPLES["morph"][0]))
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
    e.add_argument("--angle", type=float, default=180.0, help="degrees of turn at the centre (default 180)")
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
                                       "scale:FACTOR, swirl:DEGREES[:RADIUS] (the angle in degrees, as everywhere on the command line), warp[:ripple|FILE[:GRID]], fxaa, "
                                       "shader:FILE[:NAME=VALUE…] (your fragment shader, FILE or book:listing-9.N).")
    e.add_argument("input", help="image file")
    e.add_argument("-o", "--output", required=True, help="output image file")
    e.add_argument("steps", nargs="+", metavar="STEP", help="effects in order")
    e.add_argument("--tile", type=int, default=None, metavar="N", help=argparse.SUPPRESS)
    _backend(e)

    for name, parser in effects.choices.items():
        lines = EXAMPLES[{"greyscale": "grayscale"}.get(name, name)]
        kw = examples(*lines)
        parser.epilog, parser.formatter_class = kw["epilog"], kw["formatter_class"]


def _center(text: str) -> tuple[float, float]:
    from ..errors import ParameterError
    try:
        x, y = (float(v) for v in text.split(","))
    except ValueError:
        raise ParameterError(f"--center {text!r}: expected two numbers x,y (fractions of width and height)") from None
    return x, y


def _summary(output, image, what: str) -> None:
    """The one line a successful ``sintesis image`` prints: the file, its size, what was done."""
    h, w = image.shape[:2]
    print(f"{output} ({w}x{h}, {what})")


def run(args) -> int:
    from .. import imaging
    from ..errors import ParameterError
    from ..images import read_image, write_image
    from ._progress import bar, track

    effect = {"greyscale": "grayscale"}.get(args.effect, args.effect)
    if effect is None:
        print("sintesis image: choose an effect (sintesis image --help)", file=sys.stderr)
        return 2
    tile = args.tile
    if tile is not None and tile < 1:
        raise ParameterError(f"--tile must be ≥ 1, got {tile}")

    _check_output(args.output)  # a bad -o fails before any image is read
    if effect == "morph":
        from ..limits import limit
        if args.frames > limit("FRAMES"):
            raise ParameterError(f"--frames {args.frames}: over the limit of {limit('FRAMES')} frames "
                                 "(SINTESIS_MAX_FRAMES)")
        a, b = read_image(args.input_a), read_image(args.input_b)
        displacement = imaging.load_displacement(args.displace, imaging.parse_grid(args.grid))[0] \
            if args.displace else None
        pairs = imaging.load_pairs(args.pairs) if args.pairs else None
        frames = imaging.morph_frames(a, b, args.frames, args.grid, displacement, pairs, tile=tile,
                                      backend=args.backend)
        write_frames(args.output, track(frames, args.frames, "image morph"), args.fps)
        h, w = a.shape[:2]
        print(f"{args.output} ({args.frames} frames, {w}x{h}, {args.fps:g} fps)")
        return 0

    if effect == "shader":
        run_shader(args, tile)
        return 0

    # Three stages on the bar (read, process, write): a big image takes seconds in each.
    with bar(3, f"image {effect}") as stages:
        if effect in ("blend", "difference"):
            a, b = read_image(args.input_a), read_image(args.input_b)
            stages.update(1)
            kw = {"tile": tile, "backend": args.backend}
            out = imaging.blend(a, b, args.alpha, **kw) if effect == "blend" else imaging.difference(a, b, **kw)
            stages.update(1)
            write_image(args.output, out)
            stages.update(1)
            what = f"alpha {args.alpha:g}" if effect == "blend" else "difference"
        else:
            img = read_image(args.input)
            stages.update(1)
            out, what = _effect(effect, img, args, tile)
            stages.update(1)
            write_image(args.output, out)
            stages.update(1)
    _summary(args.output, out, what)
    return 0


def _effect(effect: str, img, args, tile):
    """One effect of one image: (the image, a few words for the summary line)."""
    from .. import imaging
    from ..errors import ParameterError
    if effect == "brightness":
        return imaging.brightness(img, args.factor, tile=tile, backend=args.backend), f"brightness ×{args.factor:g}"
    if effect == "negative":
        return imaging.negative(img, tile=tile, backend=args.backend), "negative"
    if effect == "grayscale":
        return imaging.grayscale(img, args.weights, tile=tile, backend=args.backend), f"grayscale ({args.weights})"
    if effect == "convolve":
        kernel = imaging.as_kernel(args.preset or args.kernel, args.normalize)
        note = imaging.even_note(kernel)
        if note:
            print(f"sintesis image convolve: {note}", file=sys.stderr)
        out = imaging.convolve(img, kernel, wrap=args.wrap, tile=tile, backend=args.backend)
        return out, f"{kernel.shape[0]}x{kernel.shape[1]} kernel, wrap {args.wrap}"
    if effect == "flip":
        how = "horizontal" if args.horizontal else "vertical"
        return imaging.flip(img, how, tile=tile, backend=args.backend), f"flipped {how}"
    if effect == "scale":
        return imaging.scale(img, args.factor, tile=tile, backend=args.backend), f"scaled ×{args.factor:g}"
    if effect == "swirl":
        out = imaging.swirl(img, args.angle, args.radius, _center(args.center), tile=tile, backend=args.backend)
        return out, f"swirl {args.angle:g}°"
    if effect == "warp":
        grid = imaging.parse_grid(args.grid) if args.grid else None
        if args.displace:
            displacement, grid = imaging.load_displacement(args.displace, grid)
        else:
            displacement = args.function or "ripple"
        return imaging.warp(img, displacement, grid, tile=tile, backend=args.backend), "warp"
    if effect == "fxaa":
        return imaging.fxaa(img, tile=tile, backend=args.backend), "fxaa"
    if effect == "chain":
        steps = list(args.steps)
        out = imaging.chain(img, steps, tile=tile, backend=args.backend)
        return out, f"{len(steps)} step{'s' if len(steps) != 1 else ''}"
    raise ParameterError(f"unknown effect {effect!r}")  # pragma: no cover - argparse offers only the above


def _check_output(output: str) -> None:
    """Refuse an output path no file can be written to (a folder, a read-only place, …), before any work."""
    from .._atomic import check_output
    check_output(output % 0 if "%" in output and _is_pattern(output) else output)


def _is_pattern(output: str) -> bool:
    try:
        output % 0
    except (TypeError, ValueError):
        return False
    return True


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
    _summary(args.output, out, p.label)


def write_frames(output: str | Path, frames, fps: float = 15.0) -> None:
    """Frames to a video (through imageio-ffmpeg), a GIF, or numbered image files (``frames/%04d.png``).

    Videos and GIFs appear only when complete; each numbered file is written atomically. Frames are
    taken from ``frames`` one at a time, so an iterator is never held whole in memory.
    """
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
    if suffix == ".gif" or suffix in VIDEO_SUFFIXES:
        from ..animation.video import VideoWriter
        with VideoWriter(out, fps) as video:  # one frame at a time to ffmpeg; no file unless complete
            for f in frames:
                video.append(f)
        return
    raise ParameterError(f"{out}: a morph is written as a video ({', '.join(VIDEO_SUFFIXES)}), a .gif, "
                         "or numbered images such as frames/%04d.png")
