"""``sintesis mesh info FILE``: counts, winding consistency, closedness, bounds."""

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
    from ..geometry import load_mesh, make_primitive, stripify
    from ..geometry.primitives import is_primitive
    from ..geometry.topology import report_lines
    from ._progress import bar
    name = str(args.file)
    with bar(3, "mesh info") as progress:  # load, edges, details: seconds each on a big mesh
        # As a scene's ``mesh = "…"``: a built-in name (the teapot too), else a file; a bare word that is
        # neither (no suffix, no folder, no such file) is a misspelt name, and the error lists the names.
        if is_primitive(name) or not (args.file.exists() or "." in name or "/" in name):
            mesh = make_primitive(name)
        else:
            mesh = load_mesh(args.file)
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
