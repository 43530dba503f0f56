#!/usr/bin/python3
"""Figures of a campaign of scripts/paper_campaign.py in the layout of the
paper's Figs. 4-12 (He, Li & Rui 2024), one PNG each, into <figure dir>:

  fig04_stress_paths.png     p-q paths of every test, eq. 27 envelope (a: I, b: II)
  fig05_compression.png      e against log p, 1D and CSR (a: I, b: II)
  fig06_compression_B.png    B_N and B_0 against eps_d^p in compression
  fig07_ctt.png              CTT: q and e against axial strain (I solid, II dashed)
  fig08_ctt_B.png            CTT: B_N and B_0 against eps_d^p
  fig09_ctt_B_eta.png        CTT: B_N and B_0 against eta = q/p
  fig10_ttt.png              TTT: q and e against axial strain
  fig11_ttt_B.png            TTT: B_N and B_0 against eps_d^p
  fig12_B0_Bsigma.png        all paths: B_0 and B_sigma against eps_d^p with the
                             eq. 28 and eq. 29 fits

Seed 1 (the first seed folder) is drawn in full lines, the other seeds thin
and faded, so the seed spread shows. Usage:
    /usr/bin/python3 scripts/plot_paper_figures.py <campaign dir> <figure dir>
"""
import glob
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from check_paper_claims import parse_analysis, seed_folders, shearing as shear_rows, stage_ends  # noqa: E402
from series_io import read_array, read_series  # noqa: E402

CTT = ("25000", "50000", "100000", "200000", "400000")
COMP = ("1d", "csr_1.0", "csr_0.7", "csr_0.4")
TTT = ("0", "0.5", "1")
SAMPLES = ("I", "II")
COLOURS = plt.rcParams["axes.prop_cycle"].by_key()["color"]


def seeds(root):
    return seed_folders(root)


def series(seed_dir, sample, case):
    path = os.path.join(seed_dir, f"{sample}_{case}", "series.tsv")
    return read_series(path) if os.path.exists(path) else None


def analysis(seed_dir, sample):
    path = os.path.join(seed_dir, f"analysis_{sample}", "analysis.txt")
    return parse_analysis(path) if os.path.exists(path) else {}


def style(k):
    """Seed k: the first in full, the others faded."""
    return dict(lw=1.4, alpha=1.0) if k == 0 else dict(lw=0.6, alpha=0.35)


def label_of(case):
    if case.startswith("ctt_"):
        return f"σ3 = {float(case[4:]) / 1e3:g} kPa"
    return {"1d": "1D", "csr_1.0": "CSR 1.0", "csr_0.7": "CSR 0.7", "csr_0.4": "CSR 0.4"}.get(
        case, case.replace("ttt_b", "b = "))


def per_sample(root, name, draw, ylabel, xlabel, title, logx=False, ncols=2, rows=1, panels=None):
    """One panel per sample (and per entry of panels): draw(ax, seed_dir, k, sample, panel)."""
    panels = panels or [None]
    fig, axes = plt.subplots(len(panels), 2, figsize=(10, 3.8 * len(panels)), squeeze=False)
    for j, panel in enumerate(panels):
        for i, sample in enumerate(SAMPLES):
            ax = axes[j][i]
            for k, d in enumerate(seeds(root)):
                draw(ax, d, k, sample, panel)
            letter = "abcdefgh"[j * 2 + i]
            ax.set_title(f"({letter}) sample {sample}" + (f", {panel}" if panel else ""), fontsize=9)
            ax.set_xlabel(xlabel)
            ax.set_ylabel(ylabel if panel is None else panel)
            if logx:
                ax.set_xscale("log")
            handles, labels = ax.get_legend_handles_labels()
            if handles:
                ax.legend(fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    root, out = sys.argv[1], sys.argv[2]
    if not seeds(root):
        sys.exit(f"plot_paper_figures.py: no seed_* folders in '{root}'")
    os.makedirs(out, exist_ok=True)
    written = []

    def save(fig, name):
        path = os.path.join(out, name)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)

    # Fig. 4: stress paths and the eq. 27 envelope.
    def fig4(ax, d, k, sample, _):
        for c, case in enumerate([f"ctt_{p}" for p in CTT] + list(COMP) + [f"ttt_b{b}" for b in TTT]):
            s = series(d, sample, case)
            if s is not None:
                ax.plot(s["p"] / 1e3, s["q"] / 1e3, color=COLOURS[c % len(COLOURS)],
                        label=label_of(case) if k == 0 else None, **style(k))
        a = analysis(d, sample)
        if k == 0 and "envelope_M" in a:
            M, pt, pc, n = (float(a[f"envelope_{x}"]) for x in ("M", "p_t", "p_c", "n"))
            p = np.linspace(1e3, ax.get_xlim()[1] * 1e3, 200)
            base = np.maximum(pc / (p + pt) - 1, 0.0)
            eta = np.maximum(M * (p + pt) / p * base ** (1 / n), M)
            ax.plot(p / 1e3, eta * p / 1e3, "k--", lw=1, label="eq. 27")
    save(per_sample(root, "fig04", fig4, "q [kPa]", "p [kPa]", "Stress paths (paper Fig. 4)"),
         "fig04_stress_paths.png")

    # Fig. 5: compression curves.
    def fig5(ax, d, k, sample, _):
        for c, case in enumerate(COMP):
            s = series(d, sample, case)
            if s is not None:
                e = stage_ends(s)
                ax.plot(s["p"][e] / 1e3, s["void_ratio"][e], "o-", ms=2, color=COLOURS[c],
                        label=label_of(case) if k == 0 else None, **style(k))
    save(per_sample(root, "fig05", fig5, "void ratio e", "p [kPa]", "Compression (paper Fig. 5)", logx=True),
         "fig05_compression.png")

    def degradation(cases, x="epsilon_d_p", rows=None):
        def draw(ax, d, k, sample, panel):
            for c, case in enumerate(cases):
                s = series(d, sample, case)
                if s is None:
                    continue
                m = rows(s) if rows else np.ones(len(s["p"]), bool)
                xs = s[x][m] if x != "eta" else (s["q"][m] / np.maximum(s["p"][m], 1.0))
                ax.plot(xs * (100 if x == "epsilon_d_p" else 1), s[panel][m], color=COLOURS[c % len(COLOURS)],
                        label=label_of(case) if k == 0 else None, **style(k))
        return draw

    xl = "ε_d^p [%]"
    save(per_sample(root, "fig06", degradation(COMP, rows=stage_ends), "", xl,
                    "Degradation in compression (paper Fig. 6)", panels=["B_N", "B_0"]), "fig06_compression_B.png")

    # Fig. 7 / 10: q and e against axial strain, both samples in one panel.
    def shear_figure(cases, title, name):
        fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
        for k, d in enumerate(seeds(root)):
            for c, case in enumerate(cases):
                for sample, ls in (("I", "-"), ("II", "--")):
                    s = series(d, sample, case)
                    if s is None:
                        continue
                    m = shear_rows(s)
                    e1 = 100 * (s["epsilon_1"][m] - s["epsilon_1"][m][0])
                    lab = f"{sample}, {label_of(case)}" if k == 0 else None
                    ax[0].plot(e1, s["q"][m] / 1e3, ls, color=COLOURS[c], label=lab, **style(k))
                    ax[1].plot(e1, s["void_ratio"][m], ls, color=COLOURS[c], **style(k))
        ax[0].set(xlabel="axial strain [%]", ylabel="q [kPa]", title="(a) deviator stress")
        ax[1].set(xlabel="axial strain [%]", ylabel="void ratio e", title="(b) volume")
        ax[0].legend(fontsize=6, ncol=2)
        fig.suptitle(title, fontsize=10)
        fig.tight_layout()
        save(fig, name)

    shear_figure([f"ctt_{p}" for p in CTT], "Conventional triaxial tests (paper Fig. 7); I solid, II dashed",
                 "fig07_ctt.png")
    save(per_sample(root, "fig08", degradation([f"ctt_{p}" for p in CTT], rows=shear_rows), "", xl,
                    "Degradation in CTT (paper Fig. 8)", panels=["B_N", "B_0"]), "fig08_ctt_B.png")
    save(per_sample(root, "fig09", degradation([f"ctt_{p}" for p in CTT], x="eta", rows=shear_rows), "",
                    "η = q/p", "Degradation against the stress ratio in CTT (paper Fig. 9)", panels=["B_N", "B_0"]),
         "fig09_ctt_B_eta.png")
    shear_figure([f"ttt_b{b}" for b in TTT], "True triaxial tests at p = 100 kPa (paper Fig. 10); I solid, II dashed",
                 "fig10_ttt.png")
    save(per_sample(root, "fig11", degradation([f"ttt_b{b}" for b in TTT], rows=shear_rows), "", xl,
                    "Degradation in TTT (paper Fig. 11)", panels=["B_N", "B_0"]), "fig11_ttt_B.png")

    # Fig. 12: B_0 and B_sigma of all paths, with the eq. 28/29 fits.
    def fig12(ax, d, k, sample, panel):
        col = 3 if panel == "B_0" else 4
        for c, f in enumerate(sorted(glob.glob(os.path.join(d, f"analysis_{sample}", "*_bsigma.tsv")))):
            t = read_array(f)
            if t.size:
                name = re.sub(r".*_(ctt_\d+|csr_[\d.]+|1d|ttt_b[\d.]+)_series_bsigma\.tsv$", r"\1", f)
                ax.plot(100 * t[:, 0], t[:, col], ".", ms=1.5, color=COLOURS[c % len(COLOURS)],
                        label=label_of(name) if k == 0 and name != f else None, alpha=style(k)["alpha"])
        a = analysis(d, sample)
        if k == 0 and panel == "B_sigma" and "eq28_c_a" in a:
            eps = np.linspace(1e-6, ax.get_xlim()[1] / 100, 200)
            ca, cb = float(a["eq28_c_a"]), float(a["eq28_c_b"])
            ha, hb = float(a["eq29_h_a"]), float(a["eq29_h_b"])
            ax.plot(100 * eps, 1 - np.exp(-ca * eps ** cb), "k-", lw=1, label="eq. 28")
            ax.plot(100 * eps, eps / (ha + hb * eps), "k--", lw=1, label="eq. 29")
    save(per_sample(root, "fig12", fig12, "", xl, "All paths (paper Fig. 12)", panels=["B_0", "B_sigma"]),
         "fig12_B0_Bsigma.png")
    print("\n".join(f"wrote {p}" for p in written))


if __name__ == "__main__":
    main()
