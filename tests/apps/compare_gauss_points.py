#!/usr/bin/python3
"""compare_gauss_points.py DIR_A DIR_B [--rtol R]: the Gauss-point files
gauss_points_NNNN.h5 of two femxdem-bvp runs of the same problem (e.g. on
other rank or thread counts) hold the same steps, the same points (matched
by their x, y, z, not by their order, which follows the partition) and the
same values of every dataset, each within R (default 1e-9) times the
largest magnitude of that dataset in DIR_A; NaN only against NaN. Exit 1
naming the first difference; no files, or a point missing on one side,
fail. Prints the largest difference found."""
import glob
import math
import os
import sys

import h5py
import numpy as np

from tolerance_option import pop_float_option


def main(argv):
    args = list(argv[1:])
    rtol = pop_float_option(args, "--rtol", 1e-9)
    if len(args) != 2:
        print(__doc__)
        return 2
    a_files = sorted(glob.glob(os.path.join(args[0], "gauss_points_*.h5")))
    b_files = sorted(glob.glob(os.path.join(args[1], "gauss_points_*.h5")))
    if not a_files:
        print(f"no gauss_points_*.h5 in {args[0]}")
        return 1
    names = lambda fs: [os.path.basename(f) for f in fs]
    if names(a_files) != names(b_files):
        print(f"different files: {names(a_files)} against {names(b_files)}")
        return 1
    worst, n_points = 0., 0
    for fa, fb in zip(a_files, b_files):
        with h5py.File(fa, "r") as a, h5py.File(fb, "r") as b:
            if sorted(a.keys()) != sorted(b.keys()):
                print(f"{os.path.basename(fa)}: datasets {sorted(a.keys())} "
                      f"against {sorted(b.keys())}")
                return 1
            key = lambda f: [tuple(np.round(p, 12)) for p in
                             zip(f["x"][:], f["y"][:], f["z"][:])]
            ka, kb = key(a), key(b)
            if len(set(ka)) != len(ka) or sorted(ka) != sorted(kb):
                print(f"{os.path.basename(fa)}: the points differ "
                      f"({len(ka)} against {len(kb)})")
                return 1
            order_b = {k: i for i, k in enumerate(kb)}
            perm = [order_b[k] for k in ka]
            n_points += len(ka)
            for name in a.keys():
                va, vb = a[name][:], b[name][:]
                if va.shape != vb.shape:
                    print(f"{os.path.basename(fa)}/{name}: shapes {va.shape} "
                          f"against {vb.shape}")
                    return 1
                if va.shape == (len(ka),):
                    vb = vb[perm]
                finite = va[np.isfinite(va)]
                scale = float(np.max(np.abs(finite))) if finite.size else 0.
                for i, (x, y) in enumerate(zip(va.ravel(), vb.ravel())):
                    if math.isnan(x) or math.isnan(y):
                        if not (math.isnan(x) and math.isnan(y)):
                            print(f"{os.path.basename(fa)}/{name}[{i}]: {x} "
                                  f"against {y}")
                            return 1
                        continue
                    d = abs(x - y)
                    if d > rtol * scale:
                        print(f"{os.path.basename(fa)}/{name}[{i}]: {x} "
                              f"against {y} (allowed {rtol:g} x {scale:g})")
                        return 1
                    if scale > 0:
                        worst = max(worst, d / scale)
    print(f"Gauss-point files agree: {len(a_files)} steps, {n_points} "
          f"point-steps, largest difference {worst:.2g} of a dataset's scale")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
