"""Reading femxdem series files (header lines '# N: name (unit)', then rows)."""
import numpy as np


def read_series(path):
    """Columns of a series file as a dict name -> numpy array."""
    names = []
    with open(path) as f:
        for line in f:
            if line.startswith("# ") and ":" in line and line[2].isdigit():
                names.append(line.split(":", 1)[1].split("(")[0].strip())
    data = np.loadtxt(path, comments="#", ndmin=2)
    if data.shape[1] != len(names):
        raise SystemExit(f"{path}: {data.shape[1]} columns but {len(names)} names in the header")
    return {n: data[:, i] for i, n in enumerate(names)}
