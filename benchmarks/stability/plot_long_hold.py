#!/usr/bin/python3
"""Plot and summarise femxdem-long-hold tables (docs/stability.md, "Long
runs"): stress components, kinetic energy and volume strain against the
step; prints the drift of each run.

    plot_long_hold.py out.png fixed.tsv [servo.tsv ...]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from series_io import read_series  # noqa: E402


def read(path):
    """Columns by bare name (a heading without its unit: "sigma_xx" for
    "sigma_xx (Pa)" or an older run's "sigma_xx[Pa]")."""
    return read_series(path)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out, paths = sys.argv[1], sys.argv[2:]
    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    for path in paths:
        d = read(path)
        s = d["step"]
        label = path.rsplit("/", 1)[-1].replace(".tsv", "")
        for c in ("sigma_xx", "sigma_yy", "sigma_zz"):
            axes[0].plot(s, -d[c] / 1e3, label=f"{label} {c[:8]}")
        axes[1].semilogy(s, np.maximum(d["kinetic"], 1e-40), label=label)
        axes[2].plot(s, d["volume_strain"], label=label)
        # Drift over the second half (a servo run first settles from the
        # sample's K0 state to the isotropic target).
        k = len(s) // 2
        rel = max(abs(d[c][-1] - d[c][k]) / abs(d[c][k])
                  for c in ("sigma_xx", "sigma_yy", "sigma_zz"))
        print(f"{label}: {int(s[-1])} steps; stress drift from step "
              f"{int(s[k])} to the end {rel:.2e} (largest component, "
              f"relative); kinetic energy at the end {d['kinetic'][-1]:.3e} J "
              f"(largest after step {int(s[k])}: "
              f"{d['kinetic'][k:].max():.3e} J); volume strain at the end "
              f"{d['volume_strain'][-1]:.3e}; intact bonds "
              f"{int(d['intact_bonds'][0])} -> {int(d['intact_bonds'][-1])}")
    axes[0].set_ylabel("compressive stress [kPa]")
    axes[1].set_ylabel("kinetic energy [J]")
    axes[2].set_ylabel("volume strain of the cell [-]")
    for a in axes:
        a.set_xlabel("DEM step")
        a.legend(fontsize=6)
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
