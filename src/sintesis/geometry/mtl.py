"""Wavefront material libraries (``.mtl``): the Phong terms and texture maps an OBJ file's faces name.

Read: ``newmtl``, ``Kd``, ``Ka``, ``Ks``, ``Ns``, ``d`` (and ``Tr`` = 1 − d),
``map_Kd``, ``map_Bump``/``bump``/``norm`` (a normal map). Map options
(``-s 1 1 1``, ``-bm 0.5`` …) are skipped; the rest of the line is the file
name, resolved against the ``.mtl`` file's folder.
"""

from __future__ import annotations

from pathlib import Path

from .meshfile import FileMaterial

# map options and how many numbers follow each (-o, -s, -t take up to 3)
_OPTIONS = {"-blendu": 1, "-blendv": 1, "-bm": 1, "-boost": 1, "-cc": 1, "-clamp": 1, "-imfchan": 1,
            "-mm": 2, "-o": 3, "-s": 3, "-t": 3, "-texres": 1, "-type": 1}


def _map_file(args: str) -> str:
    words = args.split()
    i = 0
    while i < len(words) and words[i] in _OPTIONS:
        n = _OPTIONS[words[i]]
        i += 1
        taken = 0
        while taken < n and i < len(words):
            try:
                float(words[i])
            except ValueError:
                if words[i - 1] in ("-imfchan", "-type", "-blendu", "-blendv", "-cc", "-clamp") and taken == 0:
                    i += 1  # a word argument (on/off, a channel letter)
                break
            i += 1
            taken += 1
    return " ".join(words[i:]).replace("\\", "/")


def _rgb(args: str) -> tuple[float, float, float] | None:
    try:
        v = [float(x) for x in args.split()[:3]]
    except ValueError:
        return None
    if len(v) == 1:
        v = v * 3
    return tuple(v) if len(v) == 3 else None


def read_mtl(path: Path) -> dict[str, FileMaterial]:
    """Materials by name; file names are resolved against the .mtl's folder (existence not checked here)."""
    out: dict[str, FileMaterial] = {}
    cur: FileMaterial | None = None
    for raw in path.read_text(encoding="utf-8", errors="replace").splitlines():
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        key, _, args = line.partition(" ")
        args = args.strip()
        k = key.lower()
        if k == "newmtl":
            cur = out[args] = FileMaterial(name=args, source="mtl")
            continue
        if cur is None:
            continue
        try:
            if k in ("kd", "ka", "ks"):
                v = _rgb(args)
                if v is not None:
                    setattr(cur, k, tuple(min(max(x, 0.0), 1.0) for x in v))
            elif k == "ns":
                cur.shininess = min(max(float(args.split()[0]), 0.0), 1e4)
            elif k == "d":
                cur.alpha = min(max(float(args.split()[-1]), 0.0), 1.0)
            elif k == "tr" and cur.alpha is None:
                cur.alpha = min(max(1.0 - float(args.split()[-1]), 0.0), 1.0)
            elif k == "map_kd" and args:
                cur.texture = path.parent / _map_file(args)
            elif k in ("map_bump", "bump", "norm") and args:
                cur.normal_map = path.parent / _map_file(args)
        except (ValueError, IndexError):
            continue  # a malformed term is skipped, as other readers do
    return out
