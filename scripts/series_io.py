"""Reading femxdem series files (docs/outputs.md, fem/tsv_series.h).

Every series femxdem writes is tab-separated: '#' comment lines, one header
row of 'name (unit)' cells, then the rows. Series written before that layout
are read too: femxdem-rve's and femxdem-rve-analyze's numbered comment lines
'# N: name (unit)', and femxdem-bvp's header cells 'name[unit]',
'name(unit)' or a bare 'name'. A column is found by its name, the heading
without its unit."""
import re

import numpy as np


def column_name(heading):
    """'F_z_5 (N)', 'F_z_5[N]', 'wall_time(s)', 'time' -> the bare name."""
    return re.split(r"\s*[\[(]", heading.strip(), maxsplit=1)[0]


def _is_header(cells):
    first = cells[0].strip().lower()
    return bool(first) and first[0].isalpha() and not first.startswith(("nan", "inf"))


def read_table(path):
    """(names, rows) of a series: the bare column names and the rows as lists
    of strings (tab-separated; whitespace-separated for a numbered-comment
    series)."""
    numbered, header, rows = [], None, []
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if not line.strip():
                continue
            if line.startswith("#"):
                m = re.match(r"#\s*(\d+):\s*(\S+)", line)
                if m:
                    numbered.append(column_name(m.group(2)))
                continue
            cells = line.split("\t") if "\t" in line else line.split()
            if header is None and not rows and _is_header(cells):
                header = [column_name(c) for c in cells]
                continue
            rows.append(cells)
    names = header if header is not None else numbered
    if not names:
        raise SystemExit(f"{path}: no header row and no numbered column names")
    return names, rows


def read_columns(path):
    """Columns of a series as a dict name -> list of floats."""
    names, rows = read_table(path)
    for k, r in enumerate(rows):
        if len(r) != len(names):
            raise SystemExit(f"{path}: row {k + 1} has {len(r)} values for {len(names)} columns")
    return {n: [float(r[i]) for r in rows] for i, n in enumerate(names)}


def read_series(path):
    """Columns of a series file as a dict name -> numpy array."""
    names, rows = read_table(path)
    for k, r in enumerate(rows):
        if len(r) != len(names):
            raise SystemExit(f"{path}: row {k + 1} has {len(r)} values for {len(names)} columns")
    data = np.array([[float(v) for v in r] for r in rows], dtype=float).reshape(len(rows), -1)
    if not rows:
        data = np.zeros((0, len(names)))
    return {n: data[:, i] for i, n in enumerate(names)}


def read_array(path):
    """The rows of a series as a 2-D numpy array (columns by position), the
    comments and the header row left out; (0, n) for a series without rows."""
    names, rows = read_table(path)
    return np.array([[float(v) for v in r] for r in rows], dtype=float).reshape(len(rows), len(names))
