#!/usr/bin/python3
"""The platen load against time of the biaxial mesh study's runs (issue 14
section 2, docs/stability.md "Mesh refinement"): one curve per run folder
of mesh_study.py (its load_displacement.tsv) or per load table (a
load_displacement.tsv copied elsewhere, such as the committed 6 x 1 x 12
run), F_z on the platen (boundary id 5, compression positive) against t
(the axial strain is 4 % t: 2 % at the End time 0.5). Runs of the same mesh share a colour.

  plot_mesh_study.py RUN_OR_TABLE... --png out.png [--title TEXT]

A run folder is named by mesh_study.py as m<nx><ny><nz>[_x<factor>]; a
table is labelled LABEL=PATH (LABEL's leading m<nx><ny><nz> sets its
colour). It prints each curve's peak and its load at the end, and refuses
a folder or table without time and F_z_5 by name.
"""
import argparse
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mesh_study import platen_load  # noqa: E402


def curves(entries):
    out = []
    for entry in entries:
        # LABEL=PATH, split at the last '=' (a label may hold one); an
        # existing path is taken whole.
        label, sep, path = entry.rpartition("=")
        if not sep or os.path.exists(entry):
            path, label = entry, os.path.basename(os.path.normpath(entry))
        table = (os.path.join(path, "load_displacement.tsv")
                 if os.path.isdir(path) else path)
        if not os.path.isfile(table):
            sys.exit(f"plot_mesh_study.py: '{entry}': no load table {table}")
        loaded = platen_load(table)
        if loaded is None:
            sys.exit(f"plot_mesh_study.py: '{table}': no time and F_z_5 columns")
        mesh = re.match(r"m(\d{3,})", label)
        out.append((label, mesh.group(1) if mesh else label, *loaded))
    return out


def main():
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--png", required=True)
    parser.add_argument("--title", default="plane-strain biaxial: platen "
                                           "load on each mesh")
    args = parser.parse_args()
    data = curves(args.runs)
    meshes = list(dict.fromkeys(m for _, m, _, _ in data))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    seen = set()
    for label, mesh, t, f in data:
        c = colours[meshes.index(mesh) % len(colours)]
        ax.plot(t, f, color=c, lw=1.2,
                label=label if mesh not in seen else None)
        seen.add(mesh)
        k = int(f.argmax())
        print(f"{label}\tpeak {f[k]:.1f} N at t = {t[k]:g}\t"
              f"end {f[-1]:.1f} N at t = {t[-1]:g}")
    ax.set_xlabel("t (axial strain 4 % t)")
    ax.set_ylabel("platen load F_z [N]")
    ax.set_title(args.title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.png, dpi=110)
    print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
