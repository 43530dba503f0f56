#!/usr/bin/python3
"""Plot a femxdem-rve series (series.tsv) like the paper's Figures 5-9:
q - axial strain, void ratio - axial strain, e - log p, and the degradation
variables B_N, B_0 against the equivalent plastic strain eps_d^p.

Usage: /usr/bin/python3 scripts/plot_series.py series.tsv [out.png] [more series.tsv ...]
A series given as LABEL=path.tsv is labelled LABEL in the legends (by
default, the name of the series' folder); an argument that is itself an
existing file is read as a path, even if it holds "=". A series that cannot
be read stops the script with its name (exit 1).
Uses Debian's python3-matplotlib / python3-numpy (run with /usr/bin/python3).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402,F401
from series_io import read_series  # noqa: E402


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    inputs = [a for a in sys.argv[1:] if a.endswith(".tsv")]
    output = next((a for a in sys.argv[1:] if a.endswith(".png")), "series.png")
    fig, ax = plt.subplots(2, 2, figsize=(10, 8))
    for given in inputs:
        label, sep, path = given.partition("=")
        if not sep or os.path.isfile(given):
            path = given
            label = path.rsplit("/", 2)[-2] if "/" in path else path
        try:
            s = read_series(path)
        except (OSError, ValueError, KeyError) as e:
            sys.exit(f"plot_series.py: cannot read '{path}': {e}")
        ax[0, 0].plot(100 * s["epsilon_1"], s["q"] / 1e3, label=label)
        ax[0, 1].plot(100 * s["epsilon_1"], s["void_ratio"], label=label)
        ax[1, 0].semilogx(s["p"] / 1e3, s["void_ratio"], label=label)
        x = s.get("epsilon_d_p", s["epsilon_s"])
        ax[1, 1].plot(100 * x, s["B_N"], label=f"B_N {label}")
        ax[1, 1].plot(100 * x, s["B_0"], "--", label=f"B_0 {label}")
    ax[0, 0].set(xlabel="axial strain (%)", ylabel="q (kPa)")
    ax[0, 1].set(xlabel="axial strain (%)", ylabel="void ratio e")
    ax[1, 0].set(xlabel="p (kPa)", ylabel="void ratio e")
    ax[1, 1].set(xlabel="equivalent plastic strain (%)", ylabel="degradation variable", ylim=(0, 1.05))
    for a in ax.flat:
        a.grid(True, alpha=0.3)
    ax[1, 1].legend(fontsize=7)
    ax[0, 0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(output + ".part.png", dpi=110)
    os.replace(output + ".part.png", output)
    print(f"wrote {output}")


if __name__ == "__main__":
    main()
