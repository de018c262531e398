"""``sintesis mesh info FILE``: counts, winding consistency, closedness, bounds, the file's parts, materials and textures."""

from __future__ import annotations

from pathlib import Path


def add_parser(sub) -> None:
    from ._args import examples
    p = sub.add_parser("mesh", help="inspect mesh files",
                       **examples("sintesis mesh info model.obj", "sintesis mesh info teapot --strips"))
    msub = p.add_subparsers(dest="mesh_command", metavar="ACTION", required=True)
    info = msub.add_parser("info", help="vertex/triangle counts, winding consistency, closed or not",
                           **examples("sintesis mesh info model.obj",
                                      "sintesis mesh info meshes/cube.obj --strips   # Exercise 2.2",
                                      "sintesis mesh info sphere                     # a built-in primitive"))
    info.add_argument("file", type=Path, help="mesh file (OBJ, STL, PLY, OFF, glTF, …) or a primitive name")
    info.add_argument("--strips", action="store_true", help="also stripify and report the number of strips")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..geometry import make_primitive
    from ..geometry.io import load_mesh_file
    from ..geometry.primitives import is_primitive
    from ..geometry.topology import report_lines
    from ._progress import bar
    name = str(args.file)
    mf = None
    with bar(3, "mesh info") as progress:  # load, edges, details: seconds each on a big mesh
        # As a scene's ``mesh = "…"``: a built-in name (the teapot too), else a file; a bare word that is
        # neither (no suffix, no folder, no such file) is a misspelt name, and the error lists the names.
        if is_primitive(name) or not (args.file.exists() or "." in name or "/" in name):
            mesh = make_primitive(name)
        else:
            mf = load_mesh_file(args.file)
            mesh = mf.merged()
        progress.update(1)
        rep = mesh.edge_report()
        lo, hi = mesh.bounds()
        progress.update(1)
        details = report_lines(mesh)
        progress.update(1)
    print(f"file            {args.file}")
    print(f"vertices        {mesh.vertex_count}")
    print(f"triangles       {mesh.triangle_count}")
    print(f"attributes      {', '.join(mesh.attributes)}")
    print(f"winding         {'consistent' if rep['consistent'] else 'INCONSISTENT'}"
          f" ({rep['inconsistent_edges']} edges traversed twice the same way)")
    # Exercise 2.1's questions, by name: which edges and triangles, which way round, where the border runs.
    for label, text in details:
        if label != "border":
            print(f"{label:<16}{text}")
    print(f"closed          {'yes' if rep['closed'] else 'no'} ({rep['boundary_edges']} boundary edges, "
          f"{rep['nonmanifold_edges']} non-manifold)")
    for label, text in details:
        if label == "border":
            print(f"{label:<16}{text}")
    print(f"bounds          [{lo[0]:.4g}, {lo[1]:.4g}, {lo[2]:.4g}] – [{hi[0]:.4g}, {hi[1]:.4g}, {hi[2]:.4g}]")
    if mf is not None:
        _file_lines(mf)
    if args.strips:
        # Exercise 2.2: how many strips, whether fewer are impossible, and (for a small mesh) the strips.
        from ..geometry.strips import find_strips
        found = find_strips(mesh)
        proof = "; the fewest possible" if found.exact else "; greedy: fewer may exist"
        print(f"strips          {found.count} (for {mesh.triangle_count} triangles{proof})")
        if mesh.triangle_count <= 24:
            for k, s in enumerate(found.strips, 1):
                print(f"{'':16}{k}: {' '.join(str(v + 1) for v in s)}")
    return 0


def _file_lines(mf) -> None:
    """What the file brings besides its triangles: parts (glTF nodes, OBJ groups), materials, textures."""
    parts = [(p, m) for p, m in mf.walk()]
    if len(parts) > 1:
        names = [p.name + ("" if p.mesh is None else f" ({p.mesh.triangle_count} triangles)") for p, _ in parts]
        shown = ", ".join(names[:8]) + (f", … ({len(names)} in all)" if len(names) > 8 else "")
        print(f"{'parts':<16}{len(parts)}: {shown}")
    mats = mf.materials()
    if not mats and not mf.warnings:
        return  # a file without materials (STL, a plain OBJ): nothing more to say
    print(f"{'materials':<16}{len(mats) or 'none'}")
    for m in mats:
        print(f"{'':16}{m.describe()}")
    textures = []
    for m in mats:
        for label, path, image in (("texture", m.texture, m.texture_image), ("normal map", m.normal_map, m.normal_image)):
            if image is not None:
                textures.append(f"{m.name or '(unnamed)'} {label}: embedded, {image.shape[1]}×{image.shape[0]}")
            elif path is not None:
                found = "found" if path.is_file() else "MISSING"
                textures.append(f"{m.name or '(unnamed)'} {label}: {path.name} ({found})")
    print(f"{'textures':<16}{len(textures) or 'none'}")
    for t in textures:
        print(f"{'':16}{t}")
    for wmsg in mf.warnings:
        print(f"{'warning':<16}{wmsg}")
