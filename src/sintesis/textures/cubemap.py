"""Cube maps for environment mapping (section 8.1, Listings 8.1–8.2): six square faces.

Face selection and face coordinates follow the OpenGL specification (4.5 core,
Table 8.19), not the book's eq 8.1 (see the Errata): the major axis of the
direction r picks the face, then ``s = (s_c/|m_a| + 1)/2``,
``t = (t_c/|m_a| + 1)/2`` with

====  ==============  =====  =====  ====
axis  face            s_c    t_c    m_a
====  ==============  =====  =====  ====
+rx   0 POSITIVE_X    −rz    −ry    rx
−rx   1 NEGATIVE_X    +rz    −ry    rx
+ry   2 POSITIVE_Y    +rx    +rz    ry
−ry   3 NEGATIVE_Y    +rx    −rz    ry
+rz   4 POSITIVE_Z    +rx    −ry    rz
−rz   5 NEGATIVE_Z    −rx    −ry    rz
====  ==============  =====  =====  ====

Faces are stored as the image files are, first row at the top, and uploaded
without flipping: for cube maps t = 0 is the first row of the file, which is
how every published cube-map image set is drawn (the table above is
left-handed, the RenderMan convention, and the images are made for it). So
``faces[f, row, col]`` is the texel at ``s = (col + ½)/N``, ``t = (row + ½)/N``.

Face file names accepted by :func:`load_cubemap` (any image extension, or raw
``.rgb`` whose square size is found from the file length):

====  ===========================================
face  names
====  ===========================================
+X    posx, px, positive_x, right, izquierda
−X    negx, nx, negative_x, left, derecha
+Y    posy, py, positive_y, top, up, arriba
−Y    negy, ny, negative_y, bottom, down, abajo
+Z    posz, pz, positive_z, front, delante
−Z    negz, nz, negative_z, back, detras
====  ===========================================

right/left/top/bottom/front/back is the common skybox naming (+X is
"right"); the Spanish names are Listing 8.2's, with its assignment
(``izquierda`` to ``GL_TEXTURE_CUBE_MAP_POSITIVE_X``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np
from numpy.typing import ArrayLike, DTypeLike

from ..errors import ImageError, ParameterError
from ..images import read_image
from .texture import as_texel_array, normalize_filter

FACES = ("+x", "-x", "+y", "-y", "+z", "-z")
FACE_NAMES = {
    "+x": ("posx", "px", "positive_x", "right", "izquierda"),
    "-x": ("negx", "nx", "negative_x", "left", "derecha"),
    "+y": ("posy", "py", "positive_y", "top", "up", "arriba"),
    "-y": ("negy", "ny", "negative_y", "bottom", "down", "abajo"),
    "+z": ("posz", "pz", "positive_z", "front", "delante"),
    "-z": ("negz", "nz", "negative_z", "back", "detras"),
}
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tga", ".tif", ".tiff", ".webp", ".ppm", ".rgb")

# (axis of m_a, sign, (axis, sign) of s_c, (axis, sign) of t_c) per face, from the table above.
_TABLE = (
    (0, +1, (2, -1), (1, -1)),
    (0, -1, (2, +1), (1, -1)),
    (1, +1, (0, +1), (2, +1)),
    (1, -1, (0, +1), (2, -1)),
    (2, +1, (0, +1), (1, -1)),
    (2, -1, (0, -1), (1, -1)),
)


@dataclass(frozen=True, eq=False)
class CubeMap:
    """Six square faces (6, N, N, C) in GL order +X, −X, +Y, −Y, +Z, −Z; first row = top of each image."""

    faces: np.ndarray
    filter: str = "linear"
    name: str = ""

    def __post_init__(self):
        label = self.name or "cube map"
        a = np.asarray(self.faces)
        if a.ndim == 3:
            a = a[..., None]
        if a.ndim != 4 or a.shape[0] != 6:
            raise ImageError(f"{label}: expected faces of shape (6, N, N[, C]), got {a.shape}")
        if a.shape[1] != a.shape[2]:
            raise ImageError(f"{label}: cube-map faces must be square, got {a.shape[2]}×{a.shape[1]}")
        object.__setattr__(self, "faces", as_texel_array(a, 3, label))
        object.__setattr__(self, "filter", normalize_filter(self.filter, f"{label}: filter"))

    @property
    def size(self) -> int:
        """Each face's side in texels."""
        return int(self.faces.shape[1])

    @property
    def channels(self) -> int:
        """Channels per texel."""
        return int(self.faces.shape[3])

    def face(self, name: str) -> np.ndarray:
        """One face by ``"+x"`` … ``"-z"`` (or any accepted file name, e.g. ``"posx"``)."""
        return self.faces[face_index(name)]


def face_index(name: str | int) -> int:
    """0…5 for a face given as an index, ``"+x"``…``"-z"`` or a file name such as ``"posx"``."""
    if isinstance(name, (int, np.integer)) and not isinstance(name, bool):
        if 0 <= name < 6:
            return int(name)
        raise ParameterError(f"cube-map face {name}: expected 0…5")
    key = str(name).strip().lower()
    for i, f in enumerate(FACES):
        if key == f or key in FACE_NAMES[f]:
            return i
    raise ParameterError(f"cube-map face {name!r}: expected one of {', '.join(FACES)} or a face file name "
                         f"({', '.join(n for f in FACES for n in FACE_NAMES[f][:2])}, …)")


def _read_face(path: Path) -> np.ndarray:
    from ..limits import texture_side
    if path.suffix.lower() == ".rgb":
        n = max(1, math.isqrt(path.stat().st_size // 3))
        return read_image(path, width=n, height=n, max_side=texture_side())
    return read_image(path, max_side=texture_side())


def load_cubemap(folder: str | Path, filter: str = "linear") -> CubeMap:
    """Read six face images from ``folder`` (names in the module docstring) into a :class:`CubeMap`.

    Raises :class:`ImageError` naming a missing face, a face with two
    candidate files, or faces that are not square or not all the same size.
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise ImageError(f"{folder}: no such cube-map folder")
    files = {p.stem.lower(): p for p in sorted(folder.iterdir())
             if p.is_file() and p.suffix.lower() in IMAGE_SUFFIXES}
    chosen: dict[str, Path] = {}
    for f in FACES:
        found = [files[n] for n in FACE_NAMES[f] if n in files]
        if not found:
            raise ImageError(f"{folder}: cube-map face {f.upper()} is missing "
                             f"(expected a file named {', '.join(FACE_NAMES[f])} with an image extension)")
        if len(found) > 1:
            raise ImageError(f"{folder}: cube-map face {f.upper()} has several files "
                             f"({', '.join(p.name for p in found)}); keep one")
        chosen[f] = found[0]
    images = {f: _read_face(p) for f, p in chosen.items()}
    sizes = {f: (a.shape[1], a.shape[0]) for f, a in images.items()}
    for f, (w, h) in sizes.items():
        if w != h:
            raise ImageError(f"{chosen[f]}: cube-map face {f.upper()} is {w}×{h}; faces must be square")
    if len(set(sizes.values())) > 1:
        listing = ", ".join(f"{f.upper()} {w}×{h}" for f, (w, h) in sizes.items())
        raise ImageError(f"{folder}: cube-map faces differ in size ({listing}); all six must be equal")
    channels = max(a.shape[2] for a in images.values())
    channels = 3 if channels < 3 else channels
    from ..images import convert_channels
    faces = np.stack([convert_channels(images[f], channels) for f in FACES])
    return CubeMap(faces, filter=filter, name=str(folder))


def _directions(direction) -> np.ndarray:
    d = np.asarray(direction, dtype=np.float64)
    if d.ndim < 1 or d.shape[-1] != 3:
        raise ParameterError(f"cube-map directions must have shape (..., 3), got {d.shape}")
    if not np.all(np.isfinite(d)):
        raise ParameterError("cube-map directions contain NaN or infinity")
    if np.any(np.all(d == 0.0, axis=-1)):
        raise ParameterError("cube-map direction (0, 0, 0) has no face; directions must be non-zero")
    return d


def cubemap_lookup(direction: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """GL face selection and face coordinates for directions (..., 3): ``(face, s, t)``.

    ``face`` is 0…5 (+X, −X, +Y, −Y, +Z, −Z); ties between equal magnitudes go
    to x, then y (the specification leaves ties to the implementation).
    """
    d = _directions(direction)
    a = np.abs(d)
    major = np.where((a[..., 0] >= a[..., 1]) & (a[..., 0] >= a[..., 2]), 0,
                     np.where(a[..., 1] >= a[..., 2], 1, 2))
    neg = np.take_along_axis(d, major[..., None], axis=-1)[..., 0] < 0
    face = 2 * major + neg
    s = np.empty(d.shape[:-1])
    t = np.empty(d.shape[:-1])
    for f, (ax, _sign, (sa, ss), (ta, ts)) in enumerate(_TABLE):
        m = face == f
        if not np.any(m):
            continue
        ma = a[..., ax][m]
        s[m] = (ss * d[..., sa][m] / ma + 1.0) / 2.0
        t[m] = (ts * d[..., ta][m] / ma + 1.0) / 2.0
    return face.astype(np.int64), s, t


def cubemap_direction(face: ArrayLike, s: ArrayLike, t: ArrayLike) -> np.ndarray:
    """The inverse of :func:`cubemap_lookup`: unit directions (..., 3) for face coordinates."""
    face, s, t = np.broadcast_arrays(np.asarray(face), np.asarray(s, np.float64), np.asarray(t, np.float64))
    d = np.zeros(face.shape + (3,))
    for f, (ax, sign, (sa, ss), (ta, ts)) in enumerate(_TABLE):
        m = face == f
        d[..., ax][m] = sign
        d[..., sa][m] = ss * (2.0 * s[m] - 1.0)
        d[..., ta][m] = ts * (2.0 * t[m] - 1.0)
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


def sample_cubemap(cube: CubeMap, directions: ArrayLike) -> np.ndarray:
    """Nearest-texel lookup ``texture(samplerCube, r)`` in numpy: (..., C) as stored (uint8 or float)."""
    face, s, t = cubemap_lookup(directions)
    n = cube.size
    col = np.clip(np.floor(s * n).astype(np.int64), 0, n - 1)
    row = np.clip(np.floor(t * n).astype(np.int64), 0, n - 1)
    return cube.faces[face, row, col]


#: Where each face sits in the horizontal cross of Figure 8.1, (row, column) in face units.
CROSS = {"+y": (0, 1), "-x": (1, 0), "+z": (1, 1), "+x": (1, 2), "-z": (1, 3), "-y": (2, 1)}


def unfold_cubemap(cube: CubeMap, background: float | ArrayLike = 0) -> np.ndarray:
    """The six faces in a horizontal cross (3N × 4N), as Figure 8.1 shows the map.

    ::

              +Y
          −X  +Z  +X  −Z
              −Y

    With the GL table's orientation the faces meet edge to edge along every
    fold of the cross. Empty cells are ``background``.
    """
    n, c = cube.size, cube.channels
    out = np.empty((3 * n, 4 * n, c), cube.faces.dtype)
    out[...] = np.asarray(background, dtype=cube.faces.dtype)
    for f, (r, col) in CROSS.items():
        out[r * n:(r + 1) * n, col * n:(col + 1) * n] = cube.faces[FACES.index(f)]
    return out


def cubemap_from_function(size: int, func: Callable[[np.ndarray], np.ndarray], dtype: DTypeLike = np.float32) -> CubeMap:
    """Fill each face by calling ``func(directions (N, N, 3)) -> (N, N, C)`` at the texel centres."""
    if isinstance(size, bool) or not isinstance(size, (int, np.integer)) or not 1 <= size <= 4096:
        raise ParameterError(f"cube-map size {size!r}: expected an integer 1…4096")
    c = (np.arange(size) + 0.5) / size
    s, t = np.meshgrid(c, c, indexing="xy")         # s along columns, t along rows
    faces = np.stack([np.asarray(func(cubemap_direction(np.full(s.shape, f), s, t))) for f in range(6)])
    return CubeMap(faces.astype(dtype) if faces.dtype != np.uint8 else faces)


FACE_COLOURS = {"+x": (220, 60, 50), "-x": (60, 200, 210), "+y": (70, 190, 70),
                "-y": (200, 70, 200), "+z": (60, 90, 220), "-z": (230, 200, 50)}


def labelled_cubemap(size: int = 64, grid: int = 4) -> CubeMap:
    """A test cube map: each face its own colour, a grid, its name and an arrow to its top edge.

    +X red, −X cyan, +Y green, −Y magenta, +Z blue, −Z yellow. The arrow points
    to the first row (t = 0) and the text reads left to right along s, so a
    flipped or rotated face shows at once.
    """
    if isinstance(size, bool) or not isinstance(size, (int, np.integer)) or not 16 <= size <= 2048:
        raise ParameterError(f"labelled_cubemap size {size!r}: expected an integer 16…2048")
    from PIL import Image, ImageDraw, ImageFont
    faces = []
    for f in FACES:
        col = np.array(FACE_COLOURS[f], np.float64)
        im = Image.new("RGB", (size, size), tuple(int(v) for v in col))
        draw = ImageDraw.Draw(im)
        dark = tuple(int(v * 0.45) for v in col)
        step = size / grid
        for k in range(grid + 1):
            x = min(int(round(k * step)), size - 1)
            draw.line([(x, 0), (x, size - 1)], fill=dark, width=max(1, size // 64))
            draw.line([(0, x), (size - 1, x)], fill=dark, width=max(1, size // 64))
        try:
            font = ImageFont.load_default(size=max(8, size // 3))
        except TypeError:  # Pillow without FreeType sizes
            font = ImageFont.load_default()
        label = f.upper()
        box = draw.textbbox((0, 0), label, font=font)
        tw, th = box[2] - box[0], box[3] - box[1]
        draw.text(((size - tw) / 2 - box[0], size * 0.58 - th / 2 - box[1]), label, fill=(255, 255, 255), font=font)
        # Arrow to the top edge (t = 0): a stem and a head.
        cx, top, bottom = size / 2, size * 0.08, size * 0.36
        draw.line([(cx, bottom), (cx, top + size * 0.06)], fill=(255, 255, 255), width=max(1, size // 24))
        draw.polygon([(cx, top), (cx - size * 0.1, top + size * 0.12), (cx + size * 0.1, top + size * 0.12)],
                     fill=(255, 255, 255))
        faces.append(np.asarray(im))
    return CubeMap(np.stack(faces), name="labelled cube map")
