#!/usr/bin/python3
"""Plots like the paper's Figures 10-12 from a femxdem-rve-analyze directory:
B_0 against eta/eta_f, B_0 against eps_d^p, and B_sigma against eps_d^p with
the fitted eq-28 (exponential) and eq-29 (hyperbolic) laws.

Usage: /usr/bin/python3 scripts/plot_degradation.py <analysis dir> [out.png]
"""
import glob
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from series_io import read_series  # noqa: E402


def short_label(path):
    """'..._campaign_I_ctt_50e3_series_bsigma.tsv' -> 'I_ctt_50e3'."""
    name = os.path.basename(path).replace("_bsigma.tsv", "").replace("_series", "")
    for sample in ("_II_", "_I_"):
        k = name.rfind(sample)
        if k >= 0:
            return name[k + 1:]
    return name[-18:]


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    directory = sys.argv[1]
    output = sys.argv[2] if len(sys.argv) > 2 else os.path.join(directory, "degradation.png")
    fits = {}
    for line in open(os.path.join(directory, "analysis.txt")):
        if "=" in line and not line.startswith("#"):
            key, value = line.split("=", 1)
            fits[key.strip()] = value.strip()
    files = sorted(glob.glob(os.path.join(directory, "*_bsigma.tsv")))
    if not files:
        sys.exit(f"{directory}: no *_bsigma.tsv files (run femxdem-rve-analyze first)")
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.5))
    eps_max = 0.0
    for path in files:
        s = read_series(path)
        label = short_label(path)
        ax[0].plot(s["eta"] / s["eta_f"], s["B_0"], ".", ms=2, label=label)
        ax[1].plot(100 * s["epsilon_d_p"], s["B_0"], lw=1, label=label)
        ax[2].plot(100 * s["epsilon_d_p"], s["B_sigma"], ".", ms=2, label=label)
        eps_max = max(eps_max, float(np.max(s["epsilon_d_p"])))
    e = np.linspace(0.0, eps_max, 200)
    ca, cb = float(fits["eq28_c_a"]), float(fits["eq28_c_b"])
    ha, hb = float(fits["eq29_h_a"]), float(fits["eq29_h_b"])
    ax[2].plot(100 * e, 1.0 - np.exp(-ca * e ** cb), "k-",
               label=f"eq 28: c_a={ca:.3g}, c_b={cb:.3g} (R²={float(fits['eq28_r_squared']):.3f})")
    ax[2].plot(100 * e, e / (ha + hb * e), "k--",
               label=f"eq 29: h_a={ha:.3g}, h_b={hb:.3g} (R²={float(fits['eq29_r_squared']):.3f})")
    ax[0].set(xlabel="η / η_f", ylabel="B_0")
    ax[1].set(xlabel="equivalent plastic strain (%)", ylabel="B_0")
    ax[2].set(xlabel="equivalent plastic strain (%)", ylabel="B_σ")
    for a in ax:
        a.grid(True, alpha=0.3)
    ax[1].legend(fontsize=6)
    ax[2].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(output + ".part.png", dpi=110)
    os.replace(output + ".part.png", output)
    print(f"wrote {output}")


if __name__ == "__main__":
    main()
