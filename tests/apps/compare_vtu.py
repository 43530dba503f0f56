#!/usr/bin/python3
"""compare_vtu.py A B [--rtol R] [--ignore NAME[,NAME...]]: the VTU output of
two femxdem-bvp runs of the same problem (e.g. on other rank or thread
counts) holds the same cells and the same values of every data array.

A and B are two .pvtu (or .vtu) files of the same step, or two output
directories: then every solution_*.pvtu (or, without any, *.vtu) of A must
exist in B, and the two solution.pvd (if any) must list the same steps.

Cells are matched by the positions of their vertices (not by their order,
which follows the partition into pieces), and the points of a cell by their
position; a cell or an array missing on one side, or a different number of
components, fails. Every PointData and CellData array (except the --ignore
ones, e.g. 'subdomain', which is the rank by design) must agree within R
(default 0) times the largest finite magnitude of that array in A; NaN only
against NaN, Inf only against the same Inf. Exit 1 naming the first
difference; prints the largest difference found.

The files are read with numpy, zlib, base64 and xml.etree only: format
"ascii", or "binary" (base64, with a UInt32 or UInt64 header; zlib-compressed
when the file names vtkZLibDataCompressor, as deal.II writes them). Decoded
sizes are checked against NumberOfPoints / NumberOfCells, so a wrong decode
fails instead of comparing garbage."""
import base64
import glob
import math
import os
import sys
import xml.etree.ElementTree as ET
import zlib

import numpy as np

from tolerance_option import pop_float_option

TYPES = {"Int8": "i1", "UInt8": "u1", "Int16": "i2", "UInt16": "u2",
         "Int32": "i4", "UInt32": "u4", "Int64": "i8", "UInt64": "u8",
         "Float32": "f4", "Float64": "f8"}


class Bad(Exception):
    pass


def b64(text):
    return base64.b64decode(text + "=" * (-len(text) % 4), validate=True)


def decode_binary(text, dtype, header, compressed):
    """The bytes of one base64 DataArray: header and data may be encoded
    separately (deal.II, VTK) or as one string."""
    hsize = np.dtype(header).itemsize
    text = "".join(text.split())

    def header_ints(raw, n):
        return [int(v) for v in np.frombuffer(raw[:n * hsize], dtype=header)]

    if compressed:
        first = b64(text[:4 * math.ceil(3 * hsize / 3)])  # covers >= 3 ints
        n_blocks = header_ints(first, 1)[0]
        hbytes = (3 + n_blocks) * hsize
        hchars = 4 * math.ceil(hbytes / 3)
        for together in (False, True):
            try:
                if together:
                    raw = b64(text)
                    head, body = raw[:hbytes], raw[hbytes:]
                else:
                    head, body = b64(text[:hchars]), b64(text[hchars:])
                ints = header_ints(head, 3 + n_blocks)
                block, last, sizes = ints[1], ints[2], ints[3:]
                if sum(sizes) != len(body):
                    continue
                out, pos = [], 0
                for i, s in enumerate(sizes):
                    chunk = zlib.decompress(body[pos:pos + s])
                    want = last if (i == n_blocks - 1 and last) else block
                    if len(chunk) != want:
                        raise Bad(f"a zlib block of {len(chunk)} bytes, "
                                  f"the header says {want}")
                    out.append(chunk)
                    pos += s
                return np.frombuffer(b"".join(out), dtype=dtype)
            except (ValueError, zlib.error):
                continue
        raise Bad("cannot decode a zlib-compressed binary DataArray")
    for together in (False, True):
        try:
            if together:
                raw = b64(text)
                head, body = raw[:hsize], raw[hsize:]
            else:
                hchars = 4 * math.ceil(hsize / 3)
                head, body = b64(text[:hchars]), b64(text[hchars:])
            n = header_ints(head, 1)[0]
            if n == len(body):
                return np.frombuffer(body, dtype=dtype)
        except ValueError:
            continue
    raise Bad("cannot decode a binary DataArray")


def read_array(el, root_attrs):
    t = el.get("type")
    if t not in TYPES:
        raise Bad(f"DataArray '{el.get('Name')}' of unknown type {t}")
    order = "<" if root_attrs.get("byte_order", "LittleEndian") == "LittleEndian" else ">"
    dtype = np.dtype(order + TYPES[t])
    fmt = el.get("format", "ascii")
    text = el.text or ""
    if fmt == "ascii":
        values = np.array(text.split(), dtype=np.float64).astype(dtype)
    elif fmt == "binary":
        header = order + TYPES[root_attrs.get("header_type", "UInt32")]
        compressed = root_attrs.get("compressor", "")
        if compressed not in ("", "vtkZLibDataCompressor"):
            raise Bad(f"compressor {compressed} is not supported")
        values = decode_binary(text, dtype, header, bool(compressed))
    else:
        raise Bad(f"DataArray format '{fmt}' is not supported")
    comps = int(el.get("NumberOfComponents", "1"))
    if values.size % comps:
        raise Bad(f"DataArray '{el.get('Name')}': {values.size} values for "
                  f"{comps} components")
    return values.reshape(-1, comps)


def read_piece_file(path):
    """[(points, connectivity, offsets, types, point_data, cell_data)] of
    one .vtu; each data dict maps a name to an (n, components) array."""
    root = ET.parse(path).getroot()
    if root.get("type") != "UnstructuredGrid":
        raise Bad(f"{path}: not an UnstructuredGrid VTKFile")
    attrs = root.attrib
    pieces = []
    for piece in root.iter("Piece"):
        n_points = int(piece.get("NumberOfPoints"))
        n_cells = int(piece.get("NumberOfCells"))
        pts = read_array(piece.find("Points/DataArray"), attrs)
        if pts.shape != (n_points, 3):
            raise Bad(f"{path}: {pts.shape} points, NumberOfPoints = {n_points}")
        cells = {a.get("Name"): read_array(a, attrs).ravel()
                 for a in piece.findall("Cells/DataArray")}
        conn, offs = cells["connectivity"].astype(np.int64), cells["offsets"].astype(np.int64)
        types = cells["types"].astype(np.int64)
        if len(offs) != n_cells or len(types) != n_cells or \
                (n_cells and offs[-1] != len(conn)) or \
                (conn.size and (conn.min() < 0 or conn.max() >= n_points)):
            raise Bad(f"{path}: inconsistent cells")
        data = {}
        for kind, n in (("PointData", n_points), ("CellData", n_cells)):
            data[kind] = {}
            for a in piece.findall(kind + "/DataArray"):
                name = a.get("Name")
                v = read_array(a, attrs)
                if v.shape[0] != n:
                    raise Bad(f"{path}: {kind} '{name}' has {v.shape[0]} "
                              f"tuples for {n}")
                if name in data[kind]:
                    raise Bad(f"{path}: {kind} '{name}' twice")
                data[kind][name] = v
        pieces.append((pts, conn, offs, types, data["PointData"], data["CellData"]))
    if not pieces:
        raise Bad(f"{path}: no Piece")
    return pieces


def read(path):
    """The whole data set of a .pvtu (all its pieces) or a .vtu, as
    {cell key: (type, {name: values at the cell's vertices, in the order of
    the sorted vertex positions}, {name: cell values})}."""
    if path.endswith(".pvtu"):
        root = ET.parse(path).getroot()
        if root.get("type") != "PUnstructuredGrid":
            raise Bad(f"{path}: not a PUnstructuredGrid VTKFile")
        sources = [os.path.join(os.path.dirname(path), p.get("Source"))
                   for p in root.iter("Piece")]
        if not sources:
            raise Bad(f"{path}: names no piece")
        pnames = sorted(a.get("Name") for a in root.findall("*/PPointData/PDataArray"))
        cnames = sorted(a.get("Name") for a in root.findall("*/PCellData/PDataArray"))
    else:
        sources, pnames, cnames = [path], None, None
    cells = {}
    for src in sources:
        if not os.path.isfile(src):
            raise Bad(f"{path}: its piece {src} does not exist")
        for pts, conn, offs, types, pdata, cdata in read_piece_file(src):
            if pnames is not None and (sorted(pdata) != pnames or sorted(cdata) != cnames):
                raise Bad(f"{src}: arrays {sorted(pdata)}, {sorted(cdata)} against "
                          f"the .pvtu's {pnames}, {cnames}")
            start = 0
            for c in range(len(offs)):
                ids = conn[start:offs[c]]
                start = offs[c]
                pos = [tuple(float(x) for x in pts[i]) for i in ids]
                order = sorted(range(len(ids)), key=lambda j: pos[j])
                key = tuple(pos[j] for j in order)
                if len(set(key)) != len(key):
                    raise Bad(f"{src}: cell {c} has two vertices at one place")
                if key in cells:
                    raise Bad(f"{src}: two cells with the vertices {key}")
                cells[key] = (int(types[c]),
                              {n: v[ids[order]] for n, v in pdata.items()},
                              {n: v[c] for n, v in cdata.items()})
    if not cells:
        raise Bad(f"{path}: no cells")
    return cells


def compare_step(pa, pb, rtol, ignore):
    """Largest difference / scale over the arrays of one step; raises Bad."""
    a, b = read(pa), read(pb)
    missing = [k for k in a if k not in b]
    extra = [k for k in b if k not in a]
    if missing or extra:
        where = missing[0] if missing else extra[0]
        centre = np.mean(np.array(where), axis=0)
        raise Bad(f"{os.path.basename(pa)}: {len(a)} cells against {len(b)}, "
                  f"{len(missing)} missing in B, {len(extra)} missing in A "
                  f"(e.g. the cell at {centre.tolist()})")
    keys = list(a)
    worst = 0.
    for slot, kind in ((1, "PointData"), (2, "CellData")):
        na = sorted(n for n in a[keys[0]][slot] if n not in ignore)
        nb = sorted(n for n in b[keys[0]][slot] if n not in ignore)
        if na != nb:
            raise Bad(f"{os.path.basename(pa)}: {kind} arrays {na} against {nb}")
        for name in na:
            va = np.concatenate([np.atleast_2d(a[k][slot][name]) for k in keys]).astype(np.float64)
            vb_parts = []
            for k in keys:
                x = np.atleast_2d(b[k][slot][name])
                y = np.atleast_2d(a[k][slot][name])
                if x.shape != y.shape:
                    raise Bad(f"{os.path.basename(pa)}: {kind} '{name}' has "
                              f"shape {y.shape} against {x.shape} in a cell")
                vb_parts.append(x)
            vb = np.concatenate(vb_parts).astype(np.float64)
            if a[keys[0]][0] != b[keys[0]][0] or any(a[k][0] != b[k][0] for k in keys):
                raise Bad(f"{os.path.basename(pa)}: cell types differ")
            finite = va[np.isfinite(va)]
            scale = float(np.max(np.abs(finite))) if finite.size else 0.
            nan_a, nan_b = np.isnan(va), np.isnan(vb)
            if np.any(nan_a != nan_b):
                i = np.argwhere(nan_a != nan_b)[0]
                raise Bad(f"{os.path.basename(pa)}: {kind} '{name}'{i.tolist()}: "
                          f"{va[tuple(i)]} against {vb[tuple(i)]}")
            inf_a, inf_b = np.isinf(va), np.isinf(vb)
            if np.any(inf_a | inf_b):
                bad = (inf_a | inf_b) & ~(inf_a & inf_b & (va == vb))
                if np.any(bad):
                    i = np.argwhere(bad)[0]
                    raise Bad(f"{os.path.basename(pa)}: {kind} '{name}'{i.tolist()}: "
                              f"{va[tuple(i)]} against {vb[tuple(i)]}")
            ok = np.isfinite(va) & np.isfinite(vb)
            d = np.where(ok, np.abs(va - vb), 0.)
            if np.any(d > rtol * scale):
                i = np.unravel_index(np.argmax(d), d.shape)
                raise Bad(f"{os.path.basename(pa)}: {kind} '{name}'{list(i)}: "
                          f"{va[i]!r} against {vb[i]!r} (difference {d[i]:.3g}, "
                          f"allowed {rtol:g} x {scale:g})")
            if scale > 0:
                worst = max(worst, float(np.max(d)) / scale)
    return worst, len(keys)


def pvd_steps(path):
    return [(d.get("timestep"), d.get("file"))
            for d in ET.parse(path).getroot().iter("DataSet")]


def main(argv):
    args = list(argv[1:])
    rtol = pop_float_option(args, "--rtol", 0.)
    ignore = set()
    if "--ignore" in args:
        i = args.index("--ignore")
        ignore = set(args[i + 1].split(","))
        del args[i:i + 2]
    if len(args) != 2:
        print(__doc__)
        return 2
    a, b = args
    try:
        if os.path.isdir(a):
            files = sorted(glob.glob(os.path.join(a, "solution_*.pvtu"))) or \
                sorted(glob.glob(os.path.join(a, "*.vtu")))
            if not files:
                raise Bad(f"no solution_*.pvtu or *.vtu in {a}")
            names = [os.path.basename(f) for f in files]
            ext = os.path.splitext(names[0])[1]
            others = sorted(os.path.basename(f) for f in
                            glob.glob(os.path.join(b, "solution_*" + ext if ext == ".pvtu" else "*.vtu")))
            if names != others:
                raise Bad(f"different files: {names} against {others}")
            pvd_a, pvd_b = os.path.join(a, "solution.pvd"), os.path.join(b, "solution.pvd")
            if os.path.exists(pvd_a) or os.path.exists(pvd_b):
                if not (os.path.exists(pvd_a) and os.path.exists(pvd_b)):
                    raise Bad("solution.pvd on one side only")
                if pvd_steps(pvd_a) != pvd_steps(pvd_b):
                    raise Bad(f"solution.pvd: {pvd_steps(pvd_a)} against {pvd_steps(pvd_b)}")
            pairs = [(os.path.join(a, n), os.path.join(b, n)) for n in names]
        else:
            pairs = [(a, b)]
        worst, n_cells = 0., 0
        for pa, pb in pairs:
            w, n = compare_step(pa, pb, rtol, ignore)
            worst, n_cells = max(worst, w), n_cells + n
    except (Bad, OSError, ET.ParseError, KeyError, ValueError) as e:
        print(f"compare_vtu.py: {type(e).__name__ + ': ' if not isinstance(e, Bad) else ''}{e}")
        return 1
    print(f"VTU files agree: {len(pairs)} steps, {n_cells} cell-steps, every "
          f"array{' but ' + ','.join(sorted(ignore)) if ignore else ''} within "
          f"rtol {rtol:g}, largest difference {worst:.2g} of an array's scale")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
