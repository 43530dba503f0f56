#!/usr/bin/python3
"""check_compare_vtu.py <compare_vtu.py> <femxdem-bvp>: compare_vtu.py (the
VTU part of the rank and thread comparisons) reads femxdem-bvp's
zlib-compressed binary VTU right and fails on every kind of difference.

A two-cell femxdem-bvp run gives a real .pvtu/.vtu; its decoded
displacement must show the prescribed top-face value (so a wrong decode
cannot pass as "both sides equal"). Copies of it are then rewritten (ascii,
zlib binary with several blocks, plain binary with a UInt64 header; cells
reordered and split into two pieces) and must still agree, and tampered
(one value changed by 1e-6 of its array's scale, a NaN, a cell missing, a
cell moved, an array missing or renamed, a component dropped, a piece or
a step file missing, a garbled base64 byte, another time in solution.pvd,
no files) and must fail.
Also usable as a module: write_vtu() and the tamper functions are used by
hand to break real outputs."""
import base64
import contextlib
import io
import os
import shutil
import subprocess
import sys
import tempfile
import zlib

import numpy as np

TYPE_NAMES = {"i1": "Int8", "u1": "UInt8", "i4": "Int32", "u4": "UInt32",
              "i8": "Int64", "u8": "UInt64", "f4": "Float32", "f8": "Float64"}


def encode(values, fmt, header="u4", block=1 << 15):
    values = np.ascontiguousarray(values)
    if fmt == "ascii":
        return " ".join(repr(float(v)) if values.dtype.kind == "f" else str(int(v))
                        for v in values.ravel())
    raw = values.tobytes()
    h = np.dtype("<" + header)
    if fmt == "binary":
        return (base64.b64encode(np.array([len(raw)], dtype=h).tobytes()).decode() +
                base64.b64encode(raw).decode())
    # zlib: as deal.II writes it, header and data as two base64 strings
    chunks = [raw[i:i + block] for i in range(0, len(raw), block)] or [b""]
    comp = [zlib.compress(c) for c in chunks]
    head = [len(chunks), block, len(chunks[-1])] + [len(c) for c in comp]
    return (base64.b64encode(np.array(head, dtype=h).tobytes()).decode() +
            base64.b64encode(b"".join(comp)).decode())


def write_vtu(path, piece, fmt="ascii", header="u4", block=1 << 15):
    pts, conn, offs, types, pdata, cdata = piece

    def array(v, name=None, comps=1):
        v = np.asarray(v)
        attrs = f'type="{TYPE_NAMES[v.dtype.str[1:]]}"'
        if name is not None:
            attrs += f' Name="{name}"'
        if comps != 1:
            attrs += f' NumberOfComponents="{comps}"'
        f = "ascii" if fmt == "ascii" else "binary"
        return f'<DataArray {attrs} format="{f}">\n{encode(v, fmt, header, block)}\n</DataArray>\n'

    comp = ' compressor="vtkZLibDataCompressor"' if fmt == "zlib" else ""
    htype = f' header_type="{TYPE_NAMES[header]}"' if header != "u4" else ""
    out = [f'<?xml version="1.0" ?>\n<VTKFile type="UnstructuredGrid" version="0.1"'
           f'{comp}{htype} byte_order="LittleEndian">\n<UnstructuredGrid>\n'
           f'<Piece NumberOfPoints="{len(pts)}" NumberOfCells="{len(offs)}">\n<Points>\n',
           array(pts.astype(np.float32), comps=3), "</Points>\n<Cells>\n",
           array(conn.astype(np.int32), "connectivity"), array(offs.astype(np.int32), "offsets"),
           array(types.astype(np.uint8), "types"), "</Cells>\n<PointData>\n"]
    out += [array(v, n, v.shape[1]) for n, v in pdata.items()]
    out.append("</PointData>\n<CellData>\n")
    out += [array(v, n, v.shape[1]) for n, v in cdata.items()]
    out.append("</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n")
    with open(path, "w") as f:
        f.write("".join(out))


def write_pvtu(path, sources, piece):
    pdata, cdata = piece[4], piece[5]
    arrays = lambda d: "".join(
        f'<PDataArray type="{TYPE_NAMES[v.dtype.str[1:]]}" Name="{n}" '
        f'NumberOfComponents="{v.shape[1]}" format="ascii"/>\n' for n, v in d.items())
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="PUnstructuredGrid" version="0.1" '
                'byte_order="LittleEndian">\n<PUnstructuredGrid GhostLevel="0">\n'
                f'<PPointData>\n{arrays(pdata)}</PPointData>\n'
                f'<PCellData>\n{arrays(cdata)}</PCellData>\n'
                '<PPoints><PDataArray type="Float32" NumberOfComponents="3"/></PPoints>\n' +
                "".join(f'<Piece Source="{s}"/>\n' for s in sources) +
                "</PUnstructuredGrid>\n</VTKFile>\n")


def cells_subset(piece, cells):
    """The piece reduced to the given cells (in that order), its points
    renumbered."""
    pts, conn, offs, types, pdata, cdata = piece
    starts = np.concatenate([[0], offs[:-1]])
    ids = [conn[starts[c]:offs[c]] for c in cells]
    used = sorted(set(int(i) for v in ids for i in v))
    new = {p: k for k, p in enumerate(used)}
    conn2 = np.array([new[int(i)] for v in ids for i in v], dtype=np.int64)
    offs2 = np.cumsum([len(v) for v in ids]).astype(np.int64)
    return (pts[used], conn2, offs2, types[list(cells)],
            {n: v[used] for n, v in pdata.items()},
            {n: v[list(cells)] for n, v in cdata.items()})


def perturbed(piece, name, index, delta, kind=4):
    p = list(piece)
    p[kind] = {n: v.copy() for n, v in piece[kind].items()}
    v = p[kind][name]
    v.ravel()[index] = v.ravel()[index] + delta
    return tuple(p)


def main():
    tool, bvp = sys.argv[1], sys.argv[2]
    sys.path.insert(0, os.path.dirname(os.path.abspath(tool)))
    sys.dont_write_bytecode = True  # no __pycache__ in the source tree
    import compare_vtu
    work = tempfile.mkdtemp(prefix="compare_vtu.")
    try:
        return run(tool, bvp, compare_vtu, work)
    finally:
        shutil.rmtree(work)


def run(tool, bvp, compare_vtu, work):
    os.chdir(work)
    with open("case.prm", "w") as f:
        f.write("subsection Mesh\n  set Subdivisions = 1, 1, 2\n  set Upper corner = 1, 1, 2\nend\n"
                "subsection Material 0\n  set Model = linear elastic\nend\n"
                "subsection Boundary conditions\n"
                "  set Dirichlet boundaries = 4: xyz; 5: z: -1e-3*t\n  set Pressures = 1: 1e4\nend\n"
                "subsection Time stepping\n  set End time = 1\n  set Initial step = 1\nend\n"
                "subsection Output\n  set Directory = real\nend\n")
    r = subprocess.run([bvp, "case.prm"], capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout, r.stderr)
        return 1
    real = "real/solution_0001.pvtu"
    piece_file = "real/solution_0001.0.vtu"
    if "vtkZLibDataCompressor" not in open(piece_file).read(2000):
        print(f"{piece_file} is not zlib-compressed: the real-file case tests less")
    (piece,) = compare_vtu.read_piece_file(piece_file)
    pts, conn, offs, types, pdata, cdata = piece
    # The decode is right: the top face (z = 2) has u_z = -1e-3 (Float32),
    # the bottom face (z = 0) is fixed, 2 cells of 8 vertices.
    u = pdata["displacement"]
    top, bottom = pts[:, 2] == 2, pts[:, 2] == 0
    checks = [len(offs) == 2, len(conn) == 16, top.sum() == 4, bottom.sum() == 4,
              np.all(u[top, 2] == np.float32(-1e-3)), np.all(u[bottom] == 0),
              np.all(np.isfinite(pdata["stress_zz"]))]
    if not all(checks):
        print("the real VTU file is not decoded right:", checks, u)
        return 1
    scale = float(np.max(np.abs(pdata["stress_zz"])))

    def case_dir(name):
        d = os.path.join(work, name)
        shutil.copytree("real", d)
        return d

    def rewrite(name, pieces, fmt="ascii", header="u4", block=1 << 15, step=1):
        """A copy of the real run whose step is written as the given pieces."""
        d = case_dir(name)
        stem = f"solution_{step:04d}"
        for f in os.listdir(d):
            if f.startswith(stem) and f.endswith(".vtu"):
                os.remove(os.path.join(d, f))
        sources = []
        for i, p in enumerate(pieces):
            sources.append(f"{stem}.{i}.vtu")
            write_vtu(os.path.join(d, sources[-1]), p, fmt, header, block)
        write_pvtu(os.path.join(d, stem + ".pvtu"), sources, pieces[0])
        return d

    def verdict(b, *extra, a="real"):
        """compare_vtu.py's exit code, run in this process (quicker than a
        Python per case); an exception (a crash) is not a verdict."""
        out = io.StringIO()
        try:
            with contextlib.redirect_stdout(out):
                rc = compare_vtu.main(["compare_vtu.py", a, b, *extra])
            print(f"  {os.path.relpath(b, work)} {' '.join(extra)}: exit {rc}: "
                  f"{out.getvalue().strip()}")
            return rc
        except Exception as e:
            print(f"compare_vtu.py crashed on {b}: {e!r}")
            return -1

    nan_piece = perturbed(piece, "stress_zz", 5, np.nan)
    moved = list(piece)
    moved[0] = pts.copy()
    moved[0][conn[0], 0] += np.float32(0.25)   # one vertex of cell 0 elsewhere
    one_comp = list(piece)
    one_comp[4] = dict(pdata, displacement=pdata["displacement"][:, :2].copy())
    no_array = list(piece)
    no_array[4] = {n: v for n, v in pdata.items() if n != "q"}
    renamed = list(piece)
    renamed[4] = {(n if n != "q" else "q2"): v for n, v in pdata.items()}
    cases = [  # (name, directory or file B, options, expected exit code)
        ("identical", "real", [], 0),
        ("rewritten as ascii", rewrite("ascii", [piece]), [], 0),
        ("zlib in blocks of 64 bytes", rewrite("blocks", [piece], "zlib", block=64), [], 0),
        ("plain binary, UInt64 header", rewrite("u64", [piece], "binary", "u8"), [], 0),
        ("cells reordered, two pieces",
         rewrite("split", [cells_subset(piece, [1]), cells_subset(piece, [0])], "zlib"), [], 0),
        ("a value off by 1e-6 of scale",
         rewrite("off", [perturbed(piece, "stress_zz", 3, 1e-6 * scale)]), ["--rtol", "1e-7"], 1),
        ("the same within --rtol 1e-5",
         rewrite("off5", [perturbed(piece, "stress_zz", 3, 1e-6 * scale)]), ["--rtol", "1e-5"], 0),
        ("a displacement off by one Float32 unit", rewrite(
            "ulp", [perturbed(piece, "displacement", int(np.argmax(top)) * 3 + 2,
                              np.float32(-1e-3) * np.float32(2 ** -23))]), [], 1),
        ("a NaN", rewrite("nan", [nan_piece]), ["--rtol", "1"], 1),
        ("NaN against NaN", rewrite("nan2", [nan_piece]), [], 0, "nan"),
        ("a cell missing", rewrite("missing", [cells_subset(piece, [0])]), ["--rtol", "1"], 1),
        ("a cell moved", rewrite("moved", [tuple(moved)]), ["--rtol", "1"], 1),
        ("an array missing", rewrite("noarray", [tuple(no_array)]), ["--rtol", "1"], 1),
        ("an array renamed", rewrite("renamed", [tuple(renamed)]), ["--rtol", "1"], 1),
        ("an array ignored", rewrite("ignored", [tuple(no_array)]), ["--ignore", "q"], 0),
        ("a component missing", rewrite("comp", [tuple(one_comp)]), ["--rtol", "1"], 1),
    ]
    d = case_dir("nopiece")
    os.remove(os.path.join(d, "solution_0001.0.vtu"))
    cases.append(("a piece file missing", d, ["--rtol", "1"], 1))
    d = case_dir("nostep")
    os.remove(os.path.join(d, "solution_0001.pvtu"))
    cases.append(("a step missing", d, ["--rtol", "1"], 1))
    os.makedirs("empty")
    cases.append(("no VTU files", "empty", [], 1))
    cases.append(("no VTU files in A", "real", [], 1, "empty"))
    d = case_dir("pvd")
    pvd = open(os.path.join(d, "solution.pvd")).read()
    open(os.path.join(d, "solution.pvd"), "w").write(pvd.replace('timestep="1"', 'timestep="2"'))
    cases.append(("solution.pvd with another time", d, ["--rtol", "1"], 1))
    d = case_dir("garbled")
    text = open(os.path.join(d, "solution_0001.0.vtu")).read()
    i = text.index('Name="stress_zz"')
    i = text.index("\n", i) + 40
    open(os.path.join(d, "solution_0001.0.vtu"), "w").write(text[:i] + "A" + text[i + 1:])
    cases.append(("a garbled base64 byte", d, ["--rtol", "1"], 1))
    results = [(n, verdict(b, *o, a=(a[0] if a else "real")), want) for n, b, o, want, *a in cases]
    # The same verdicts on single files (not directories).
    results.append(("single .pvtu files, a value off", verdict(
        "off/solution_0001.pvtu", "--rtol", "1e-7", a=real), 1))
    results.append(("single .vtu files, identical", verdict(
        "ascii/solution_0001.0.vtu", a=piece_file), 0))
    bad = [f"{n} (exit {got}, expected {want})" for n, got, want in results if got != want]
    if bad:
        print("compare_vtu.py wrong on:", "; ".join(bad))
        return 1
    print(f"COMPARE_VTU_OK ({len(results)} cases)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
