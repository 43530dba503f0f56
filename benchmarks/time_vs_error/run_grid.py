#!/usr/bin/python3
"""FEM x DEM run time against error: runs a grid of settings per case,
compares each run with the case's reference run, one TSV row per run.

    benchmarks/time_vs_error/run_grid.py --build build [--grid smoke|full|
        key|reference-check|reference-knobs|convergence|stagnation|secant|
        continue|fast]
        [--cases cube,triaxial_small,...] [--work DIR] [--out results.tsv]
        [--threads N] [--end-time T] [--set SUBSECTION/KEY=VALUE] [--rerun]
        [--against reference|default] [--only 'LABEL;LABEL']

Every run is femxdem-bvp on a copy of a shipped case (scripts/prm_override.py)
with Gauss-point data every step, no VTU, no RVE histories, no checkpoints.
Runs are cached in --work (default <build>/time_vs_error): a run whose
directory holds a run_statistics.tsv for the same settings is not repeated
(--rerun repeats them). Columns of the TSV: README.md beside this script.

Error measures, each against the reference run of the same case:
  peak_error      |max F - max F_ref| / max F_ref of the case's load column
  curve_error     relative L2 error of F(t) over the reference's times
  B_sigma_rms/max, eps_d_p_rms/max   over Gauss points (absolute; points
                  where either run has NaN B_sigma are left out), at the
                  case's fixed times (linear in time between outputs)
  stress_rms/max  |sigma - sigma_ref| / RMS |sigma_ref| over Gauss points
The floor rows ("floor_*") repeat the old default with load steps 2-4 %
shorter or longer, "L,floor_x" the run L: runs that differ only in their step
sequence; their errors against that run (columns floor_*) measure the chaotic
spread of the DEM, below which no error means anything.
Row "default" (and "default,...") is the shipped case as it is; every other
row (and the
reference) sets BASE first (the settings the grid was built on: no RVE
relaxation, Newton tolerance 1e-3), so that rows keep their meaning when the
shipped defaults change; "old default" is BASE alone.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from prm_override import override, value_of  # noqa: E402
from series_io import column_name  # noqa: E402

DEM = "Material 0/dem rve/"

# Case: shipped prm, load column (sign: the compressive load positive),
# times (fractions of End time) of the Gauss-point comparisons, its
# default step, the reference settings.
CASES = {
    "cube": dict(
        prm="apps/bvp/cases/cube_element/ctt.prm", load="F_z_5", sign=-1,
        step=0.05),
    # step: the load step the grid was built on (its 'step xf' rows are
    # f times it); triaxial_small has shipped 0.0125 since the thirteenth
    # session, so its BASE rows set 0.05 (base_settings()).
    # reference_table: the quasi-static reference's load at t = 0.1 ... 1.0
    # and its peak, as tabulated in README.md (the tenth session's reference
    # run, 9,172 s; its folder is not kept): columns table_* compare every
    # run with it without running it again.
    "triaxial_small": dict(
        prm="apps/bvp/cases/triaxial_specimen/small.prm", load="F_z_2",
        sign=-1, step=0.05,
        reference_table=dict(
            times=(0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0),
            loads=(125.5, 139.1, 156.2, 156.5, 179.3, 158.5, 141.3, 137.6,
                   126.6, 118.1),
            peak=181.9)),
    # The strip's reference (tenth session; not kept) stopped at t = 0.68:
    # its peak and its load there.
    "strip_small": dict(
        prm="apps/bvp/cases/strip_footing/small.prm", load="F_z_6", sign=-1,
        step=0.05,
        reference_table=dict(times=(0.68,), loads=(2596.,), peak=3816.)),
    "biaxial_small": dict(
        prm="apps/bvp/cases/plane_strain_biaxial/small.prm", load="F_z_5",
        sign=-1, step=0.025),
}
FIELD_TIMES = (0.25, 0.5, 0.75, 1.0)


QUICK_REFERENCE = False

# Under every run but 'default' (the shipped case as it is): the settings the
# grid was built on, before the shipped cases took 300 FIRE relaxation steps
# and Newton tolerance 1e-2, so that the rows keep their meaning when the
# shipped defaults change ('old default' is this alone).
BASE = {DEM + "Relaxation method": "damped", DEM + "Relaxation steps": "0",
        "Newton/Residual tolerance": "1e-3"}


def shipped_step(case):
    """The shipped case's Maximum step."""
    with open(os.path.join(ROOT, CASES[case]["prm"])) as f:
        return float(value_of(f.read(), "Time stepping/Maximum step"))


def base_settings(case):
    """BASE, and the grid's load step where the shipped case has another
    (so that the BASE rows keep their meaning when a shipped step changes;
    for the others nothing is added, and their cached runs stay valid)."""
    h = CASES[case]["step"]
    if shipped_step(case) == h:
        return dict(BASE)
    return {**BASE, "Time stepping/Maximum step": repr(h),
            "Time stepping/Initial step": repr(h)}


REFERENCE_STAGNATION = {"Newton/Stagnation iterations": "2",
                        "Newton/Stagnation tolerance": "1e-2"}


def reference_settings(case):
    """Quasi-static reference: every RVE by DEM at every trial (no skip),
    each increment loaded at 5e-6 per DEM step and then relaxed at L = 0 to
    an unbalanced-force ratio of 1e-3 (at most 1000 steps), BFGS on the
    sample-moduli tangent at a residual tolerance of 1e-3 (at 1e-4 the
    relaxed RVEs' noise made Newton cut its steps to 1/14 of the default),
    half the default load step. Without relaxation the answer keeps moving as the loading is
    slowed (docs/quasi_static_rve.md); the earlier reference (2.5e-6 per DEM
    step, no relaxation) is the row 'rate reference' (rate_reference()).
    --quick-reference: the default load step."""
    h = CASES[case]["step"] / (1 if QUICK_REFERENCE else 2)
    # No acceptance at a stalled residual (Newton/Stagnation iterations) in
    # a reference: what it accepts is mostly a systematic imbalance
    # (docs/newton.md); the row 'refcheck stagnation' measures what it would
    # do to the cube's reference.
    return {"Newton/Variant": "BFGS", "Newton/Residual tolerance": "1e-3",
            "Newton/Maximum iterations": "60",
            DEM + "Tangent": "sample moduli",
            DEM + "Maximum strain per step": "5e-6",
            DEM + "Relaxation tolerance": "1e-3",
            DEM + "Maximum relaxation steps": "1000",
            "Time stepping/Initial step": repr(h),
            "Time stepping/Maximum step": repr(h),
            "Time stepping/Minimum step": "1e-5"}


def rate_reference(case):
    """The first reference: Newton 1e-5 with BFGS on the relaxed-network
    tangent, a quarter of the default load step and of the default strain
    per DEM step, no relaxation (17 % above the quasi-static peak on the
    cube: README.md)."""
    h = CASES[case]["step"] / 4
    return {"Newton/Variant": "BFGS", "Newton/Residual tolerance": "1e-5",
            "Newton/Maximum iterations": "60",
            DEM + "Tangent": "relaxed network",
            DEM + "Maximum strain per step": "2.5e-6",
            "Time stepping/Initial step": repr(h),
            "Time stepping/Maximum step": repr(h),
            "Time stepping/Minimum step": "1e-5"}


def grid(case, name):
    """(label, settings) of the runs; settings on top of the shipped case."""
    h = CASES[case]["step"]
    step = lambda f: {"Time stepping/Maximum step": repr(h * f),
                      "Time stepping/Initial step": repr(h * f / 2)}
    bfgs = {"Newton/Variant": "BFGS"}
    runs = [("default", {}), ("old default", {}), ("bfgs", bfgs)]
    if name == "smoke":
        return runs
    # The shipped default's own chaotic floor (no BASE under 'default,...'):
    # its own load step, 2-4 % shorter or longer.
    hs = shipped_step(case)
    for f in (0.96, 0.98, 1.02, 1.04):
        runs.append((f"default,floor_{f}",
                     {"Time stepping/Maximum step": repr(hs * f),
                      "Time stepping/Initial step": repr(hs * f / 2)}))
    if name == "convergence":
        # Each knob refined from the shipped default (issue 14, section 2);
        # every row is compared with the reference and with the row before
        # it in its sequence (CONVERGENCE_PREVIOUS).
        coarse = [(f"default,tol={tol}", {"Newton/Residual tolerance": tol})
                  for tol in ("1e-1", "3e-2")]
        seq = []
        for f in (0.5, 0.25, 0.125):
            seq.append((f"default,step x{f}", step(f)))
        for tol in ("3e-3", "1e-3"):
            seq.append((f"default,tol={tol}",
                        {"Newton/Residual tolerance": tol}))
        for e in ("2e-5", "5e-6", "2.5e-6"):
            seq.append((f"default,strain/step={e}",
                        {DEM + "Maximum strain per step": e}))
        # The chaotic floor of the finest load steps (their load steps 2 %
        # shorter or longer), to judge their distance from the default.
        for f in (0.25,):
            for g in (0.98, 1.02):
                seq.append((f"default,step x{f},floor_{g}", step(f * g)))
        return coarse + [runs[0]] + runs[3:] + seq
    if name == "stagnation":
        # Acceptance at the noise floor (Newton/Stagnation iterations,
        # docs/newton.md) from the shipped default: at its tolerance (so
        # only stalled steps change), and at a ten times tighter tolerance
        # with the stalled steps accepted at or below the default's.
        stag = lambda tol, cap: {"Newton/Residual tolerance": tol,
                                 "Newton/Stagnation iterations": "2",
                                 "Newton/Stagnation tolerance": cap}
        return [runs[0]] + runs[3:] + [
            ("default,stagnation cap=0.1", stag("1e-2", "0.1")),
            ("default,tol=1e-3,stagnation cap=1e-2", stag("1e-3", "1e-2")),
            ("default,tol=1e-3,stagnation cap=0.1", stag("1e-3", "0.1")),
            ("default,tol=1e-3", {"Newton/Residual tolerance": "1e-3"})]
    if name == "secant":
        # The two sample tangents from the shipped default (docs/newton.md,
        # "The sample secant tangent"), with the default's floor rows.
        return [runs[0]] + runs[3:] + [
            (f"default,tangent={t}", {DEM + "Tangent": t})
            for t in ("sample moduli", "sample secant")]
    if name == "continue":
        # Newton iterations that do not start over (Continue trials below)
        # from the shipped, relaxed default: a trial near the last one runs
        # only its correction from the last trial's relaxed state (issue 12,
        # section 3; the unrelaxed runs of the full grid stalled on the
        # overstress that relaxed while continued trials ran).
        # The same on the relaxation to a tolerance (a continued trial
        # starts near equilibrium, so it may relax in fewer steps).
        relax3 = {**bfgs, "Newton/Residual tolerance": "1e-2",
                  DEM + "Relaxation tolerance": "1e-3"}
        return [runs[0]] + runs[3:] + [
            (f"default,continue={c}", {DEM + "Continue trials below": c})
            for c in ("0.1", "0.3", "1")] + [
            ("bfgs,tol=1e-2,relax to 1e-3", relax3)] + [
            (f"bfgs,tol=1e-2,relax to 1e-3,continue={c}",
             {**relax3, DEM + "Continue trials below": c})
            for c in ("0.1", "0.3", "1")]
    if name == "fast":
        # Cheaper settings from the shipped default (issue 12's goal of 5x
        # less wall time than the old default at <= 1 % peak error): a
        # looser Newton tolerance, a coarser strain per DEM step, the
        # elastic prediction, a relaxation that stops on the stress instead
        # of a fixed count, and a longer FIRE time step; each with the
        # default's floor rows beside it.
        tol = {"Newton/Residual tolerance": "3e-2"}
        coarse = {DEM + "Maximum strain per step": "2e-5"}
        step = lambda f: {"Time stepping/Maximum step": repr(hs * f),
                          "Time stepping/Initial step": repr(hs * f / 2)}
        # Each tolerance, then its floor rows (load steps x f).
        tolerances = []
        for t, floors in (("3e-2", (0.98, 1.02)),
                          ("5e-2", (0.98, 1.02, 0.96, 1.04)),
                          ("1e-1", (0.98, 1.02, 0.96, 1.04))):
            tol_t = {"Newton/Residual tolerance": t}
            tolerances.append((f"default,tol={t}", tol_t))
            tolerances += [(f"default,tol={t},floor_{f}", {**tol_t, **step(f)})
                           for f in floors]
        return [runs[0]] + runs[4:6] + tolerances + (
            # A case that ships a coarser step than 0.0125 (the strip's
            # 0.05): the same at a quarter of its shipped step ('step xf'
            # here is f times the shipped step, not the CASES step).
            [] if hs <= 0.0125 else [
                (f"default,step x0.25,tol={t}{fl}",
                 {"Newton/Residual tolerance": t, **step(0.25 * g)})
                for t in ("3e-2", "1e-1")
                for fl, g in (("", 1.), (",floor_0.98", 0.98),
                              (",floor_1.02", 1.02))]) + [
            ("default,strain/step=2e-5", coarse),
            ("default,tol=3e-2,strain/step=2e-5", {**tol, **coarse}),
            ("default,elastic prediction",
             {DEM + "Elastic prediction": "true"}),
            ("default,FIRE dt x4", {DEM + "FIRE time step factor": "4"}),
            ("default,relax 100 + stress 1e-3",
             {DEM + "Relaxation steps": "100",
              DEM + "Relaxation stress tolerance": "1e-3",
              DEM + "Maximum relaxation steps": "500"})]
    if name == "reference-knobs":
        # The strip as shipped until 2026-12-18 (300 FIRE steps per
        # increment, set explicitly: the shipped case now relaxes as its
        # reference does) with one knob of the reference at a time (the
        # inverse of 'reference-check'): which of them moves the cheap
        # answer to the reference's (the strip's peak, seventeenth
        # session), with floor rows (load step x 0.96 ... 1.04) for the
        # 300 FIRE steps, the reference's relaxation and 600 FIRE steps.
        ref = reference_settings(case)
        fire300 = {DEM + "Relaxation method": "FIRE",
                   DEM + "Relaxation steps": "300",
                   DEM + "Relaxation tolerance": "0",
                   DEM + "Maximum relaxation steps": "1000"}
        hs2 = hs / 2
        half = {"Time stepping/Maximum step": repr(hs2),
                "Time stepping/Initial step": repr(hs2 / 2)}
        relax = {DEM + "Relaxation method": "damped",
                 DEM + "Relaxation steps": "0",
                 DEM + "Relaxation tolerance":
                     ref[DEM + "Relaxation tolerance"],
                 DEM + "Maximum relaxation steps":
                     ref[DEM + "Maximum relaxation steps"]}
        # The same tolerance and cap with the base's FIRE method.
        fire = {k: v for k, v in relax.items()
                if k != DEM + "Relaxation method"}
        floor = lambda f: {"Time stepping/Maximum step": repr(hs * f),
                           "Time stepping/Initial step": repr(hs * f / 2)}
        fire600 = {DEM + "Relaxation steps": "600"}
        knobs = [("default,300 FIRE steps", {}),
                 ("default,300 FIRE steps,floor_0.98", floor(0.98)),
                 ("default,ref relaxation", relax),
                 ("default,ref relaxation,floor_0.98", {**relax, **floor(0.98)}),
                 ("default,FIRE to 1e-3", fire),
                 ("default,FIRE to 1e-3,floor_0.98", {**fire, **floor(0.98)}),
                 ("default,600 FIRE steps", fire600),
                 ("default,ref strain/step",
                  {DEM + "Maximum strain per step":
                       ref[DEM + "Maximum strain per step"]}),
                 ("default,ref tol",
                  {"Newton/Residual tolerance":
                       ref["Newton/Residual tolerance"],
                   "Newton/Maximum iterations": "60"}),
                 ("default,ref tangent", {DEM + "Tangent": ref[DEM + "Tangent"]}),
                 ("default,half step", half)] + [
                 (f"{label},floor_{f}", {**settings, **floor(f)})
                 for label, settings in (("default,ref relaxation", relax),
                                         ("default,600 FIRE steps", fire600),
                                         ("default,300 FIRE steps", {}))
                 for f in ((1.02, 0.96, 1.04) if label != "default,600 FIRE steps"
                           else (0.98, 1.02, 0.96, 1.04))]
        return [(label, {**fire300, **settings}) for label, settings in knobs]
    if name == "relaxation-budget":
        # The shipped strip's relaxation (damped to an unbalanced-force
        # ratio of 1e-3, at most 1,000 steps; shipped since the seventeenth
        # session) with a smaller budget: a lower cap or a looser
        # tolerance, each with two floor rows, to fill the front between it
        # and 300 FIRE steps. The shipped default's own floor rows come
        # first (with --against default, 'default' is the grid's baseline).
        if case != "strip_small":
            sys.exit(f"run_grid.py: the grid 'relaxation-budget' varies the "
                     "tolerance and cap of the strip's shipped relaxation: "
                     f"--cases strip_small, not {case}")
        floor = lambda f: {"Time stepping/Maximum step": repr(hs * f),
                           "Time stepping/Initial step": repr(hs * f / 2)}
        budgets = [("default", {}),
                   ("default,cap 500", {DEM + "Maximum relaxation steps": "500"}),
                   ("default,cap 300", {DEM + "Maximum relaxation steps": "300"}),
                   ("default,tol 3e-3", {DEM + "Relaxation tolerance": "3e-3"}),
                   ("default,tol 1e-2", {DEM + "Relaxation tolerance": "1e-2"})]
        return [(f"{label}{fl}", {**settings, **(floor(f) if f else {})})
                for label, settings in budgets
                for fl, f in (("", None), (",floor_0.98", 0.98), (",floor_1.02", 1.02))
                if (label, fl) != ("default", "")]
    if name == "reference-check":
        # The reference with one knob refined at a time: how far the
        # reference itself is from converged.
        ref = reference_settings(case)
        h2 = float(ref["Time stepping/Maximum step"]) / 2
        return [("refcheck relaxation cap x2",
                 {**ref, DEM + "Maximum relaxation steps": "2000"}),
                ("refcheck strain/step/2",
                 {**ref, DEM + "Maximum strain per step": "2.5e-6"}),
                ("refcheck step/2",
                 {**ref, "Time stepping/Initial step": repr(h2),
                  "Time stepping/Maximum step": repr(h2)}),
                ("refcheck tol x10",
                 {**ref, "Newton/Residual tolerance": "1e-2"}),
                ("refcheck stagnation", {**ref, **REFERENCE_STAGNATION})]
    runs.append(("rate reference", rate_reference(case)))
    # The shipped cases' Newton before BFGS became their default.
    runs.append(("full newton", {"Newton/Variant": "full"}))
    relaxed = {**bfgs, DEM + "Tangent": "relaxed network"}
    runs += [("floor_0.98", step(0.98)), ("floor_0.96", step(0.96)),
             ("floor_1.02", step(1.02))]
    for t in ("contact stiffness", "relaxed network", "probe",
              "sample secant"):
        runs.append((f"tangent={t}", {DEM + "Tangent": t}))
        runs.append((f"tangent={t},bfgs", {DEM + "Tangent": t, **bfgs}))
    for tol in ("1e-2", "3e-3", "3e-4", "1e-4"):
        runs.append((f"bfgs,tol={tol}",
                     {**bfgs, "Newton/Residual tolerance": tol}))
    runs.append(("bfgs,criterion=displacement 1e-2",
                 {**bfgs, "Newton/Convergence criterion": "displacement",
                  "Newton/Displacement tolerance": "1e-2"}))
    runs.append(("criterion=displacement 1e-2",
                 {"Newton/Convergence criterion": "displacement",
                  "Newton/Displacement tolerance": "1e-2"}))
    for f in (2.0, 0.5):
        runs.append((f"bfgs,step x{f}", {**bfgs, **step(f)}))
    for e in ("2e-5", "5e-6"):
        runs.append((f"bfgs,strain/step={e}",
                     {**bfgs, DEM + "Maximum strain per step": e}))
    for c in ("0.1", "0.3"):
        runs.append((f"bfgs,continue={c}",
                     {**bfgs, DEM + "Continue trials below": c}))
    runs.append(("bfgs,relaxed,tol=3e-3",
                 {**relaxed, "Newton/Residual tolerance": "3e-3"}))
    runs.append(("bfgs,relaxed,update=step",
                 {**relaxed, DEM + "Tangent update": "step"}))
    runs.append(("bfgs,relaxed,strain/step=2e-5",
                 {**relaxed, DEM + "Maximum strain per step": "2e-5"}))
    runs.append(("bfgs,relaxed,step x2",
                 {**relaxed, **step(2.0)}))
    for n in ("50", "200"):
        runs.append((f"bfgs,relax={n}",
                     {**bfgs, DEM + "Relaxation steps": n}))
    runs.append(("bfgs,strain/step=5e-6,step x0.5",
                 {**bfgs, DEM + "Maximum strain per step": "5e-6",
                  **step(0.5)}))
    runs.append(("bfgs,relaxed,strain/step=5e-6",
                 {**relaxed, DEM + "Maximum strain per step": "5e-6"}))
    runs.append(("bfgs,tol=1e-2,strain/step=5e-6,step x0.5",
                 {**bfgs, DEM + "Maximum strain per step": "5e-6",
                  "Newton/Residual tolerance": "1e-2", **step(0.5)}))
    runs.append(("bfgs,fixed DEM steps",
                 {**bfgs, DEM + "DEM steps per trial": "fixed per load step"}))
    # Adaptive DEM sub-stepping: the RVE's own quasi-static criteria.
    fast = {**bfgs, "Newton/Residual tolerance": "1e-2"}
    for u in ("1e-2", "1e-3"):
        runs.append((f"bfgs,tol=1e-2,relax to {u}",
                     {**fast, DEM + "Relaxation tolerance": u}))
        runs.append((f"bfgs,tol=1e-2,strain/step=5e-6,relax to {u}",
                     {**fast, DEM + "Relaxation tolerance": u,
                      DEM + "Maximum strain per step": "5e-6"}))
    for i in ("1e-3", "3e-4"):
        runs.append((f"bfgs,tol=1e-2,I<={i}",
                     {**fast, DEM + "Maximum inertial number": i}))
    for e in ("2.5e-6", "1.25e-6"):
        runs.append((f"bfgs,tol=1e-2,strain/step={e}",
                     {**fast, DEM + "Maximum strain per step": e}))
    # The stress-steadiness test of the relaxation, alone (unbalanced force
    # off), and with a faster loading before it.
    for u in ("1e-2", "3e-3", "1e-3", "3e-4"):
        runs.append((f"bfgs,tol=1e-2,relax stress {u}",
                     {**fast, DEM + "Relaxation stress tolerance": u}))
    runs.append(("bfgs,tol=1e-2,relax stress 3e-3,check=50",
                 {**fast, DEM + "Relaxation stress tolerance": "3e-3",
                  DEM + "Relaxation check": "50"}))
    for u in ("3e-3", "1e-3"):
        runs.append((f"bfgs,tol=1e-2,strain/step=2e-5,relax stress {u}",
                     {**fast, DEM + "Relaxation stress tolerance": u,
                      DEM + "Maximum strain per step": "2e-5"}))
    # Elastic prediction (docs/elastic_prediction.md), on the unrelaxed
    # default and on the relaxed runs it is meant for.
    relax3 = {**fast, DEM + "Relaxation tolerance": "1e-3"}
    ep = {DEM + "Elastic prediction": "true"}
    runs.append(("bfgs,elastic", {**bfgs, **ep}))
    runs.append(("bfgs,elastic tol=0.3", {**bfgs, **ep,
                 DEM + "Elastic prediction tolerance": "0.3"}))
    runs.append(("bfgs,tol=1e-2,relax to 1e-3,elastic", {**relax3, **ep}))
    for key, value, tag in (("tolerance", "0.1", "tol=0.1"),
                            ("tolerance", "0.02", "tol=0.02"),
                            ("every", "10", "every=10"),
                            ("every", "2", "every=2"),
                            ("stress ratio", "0.05", "ratio=0.05")):
        runs.append((f"bfgs,tol=1e-2,relax to 1e-3,elastic {tag}",
                     {**relax3, **ep,
                      DEM + f"Elastic prediction {key}": value}))
    # FIRE relaxation (docs/quasi_static_rve.md): the same quasi-static
    # criterion reached in fewer steps; and the chaotic floor of the relaxed
    # runs (load steps 2 % shorter or longer).
    fire = {DEM + "Relaxation method": "FIRE"}
    runs.append(("bfgs,tol=1e-2,relax to 1e-3,floor_0.98",
                 {**relax3, **step(0.98)}))
    runs.append(("bfgs,tol=1e-2,relax to 1e-3,floor_1.02",
                 {**relax3, **step(1.02)}))
    runs.append(("bfgs,tol=1e-2,relax to 1e-3,FIRE", {**relax3, **fire}))
    runs.append(("bfgs,tol=1e-2,relax to 1e-3,FIRE x3",
                 {**relax3, **fire, DEM + "FIRE time step factor": "3"}))
    runs.append(("bfgs,tol=1e-2,relax to 1e-3,FIRE,floor_0.98",
                 {**relax3, **fire, **step(0.98)}))
    runs.append(("bfgs,tol=1e-2,relax to 1e-3,FIRE,floor_1.02",
                 {**relax3, **fire, **step(1.02)}))
    runs.append(("bfgs,tol=1e-2,relax to 1e-2,FIRE",
                 {**fast, **fire, DEM + "Relaxation tolerance": "1e-2"}))
    for e in ("2e-5", "5e-5"):
        runs.append((f"bfgs,tol=1e-2,strain/step={e},relax to 1e-3,FIRE",
                     {**relax3, **fire, DEM + "Maximum strain per step": e}))
    for u, cap in (("1e-4", "3000"), ("3e-4", "2000")):
        runs.append((f"bfgs,tol=1e-2,relax to {u},FIRE",
                     {**fast, **fire, DEM + "Relaxation tolerance": u,
                      DEM + "Maximum relaxation steps": cap}))
    for n in ("150", "200", "300", "400", "600"):
        runs.append((f"bfgs,tol=1e-2,relax={n},FIRE",
                     {**fast, **fire, DEM + "Relaxation steps": n}))
    fire300 = {**fast, **fire, DEM + "Relaxation steps": "300"}
    runs.append(("bfgs,tol=1e-2,relax=300,FIRE,floor_0.98",
                 {**fire300, **step(0.98)}))
    runs.append(("bfgs,tol=1e-2,relax=300,FIRE,floor_1.02",
                 {**fire300, **step(1.02)}))
    runs.append(("bfgs,tol=1e-2,relax=300,FIRE x3",
                 {**fire300, DEM + "FIRE time step factor": "3"}))
    runs.append(("bfgs,tol=1e-2,strain/step=2e-5,relax=300,FIRE",
                 {**fire300, DEM + "Maximum strain per step": "2e-5"}))
    runs.append(("bfgs,relax=300,FIRE",
                 {**bfgs, **fire, DEM + "Relaxation steps": "300"}))
    runs.append(("bfgs,tol=1e-2,relax=300",
                 {**fast, DEM + "Relaxation steps": "300"}))
    runs.append(("bfgs,relax to 1e-3,FIRE",
                 {**bfgs, **fire, DEM + "Relaxation tolerance": "1e-3"}))
    if name == "key":
        return [r for r in runs if r[0] in KEY_LABELS]
    return runs


# The convergence grid: the row each refinement is compared with (the same
# knob one refinement coarser, or for strain/step=2e-5 the default one finer;
# the shipped default is in each sequence: load step 0.05, Newton tolerance
# 1e-2, strain per DEM step 1e-5).
CONVERGENCE_PREVIOUS = {
    "default,step x0.5": "default",
    "default,step x0.25": "default,step x0.5",
    "default,step x0.125": "default,step x0.25",
    "default,tol=3e-2": "default,tol=1e-1",
    "default": "default,tol=3e-2",
    "default,tol=3e-3": "default",
    "default,tol=1e-3": "default,tol=3e-3",
    "default,strain/step=2e-5": "default",
    "default,strain/step=5e-6": "default",
    "default,strain/step=2.5e-6": "default,strain/step=5e-6",
}


# The runs of the full grid that decide the front on the cube case (README):
# the "key" grid of the larger cases.
KEY_LABELS = ("default", "bfgs", "full newton", "floor_0.98",
              "tangent=relaxed network,bfgs", "bfgs,strain/step=5e-6",
              "bfgs,relaxed,strain/step=5e-6",
              "bfgs,tol=1e-2,strain/step=5e-6,step x0.5",
              "bfgs,tol=1e-2,relax to 1e-3",
              "bfgs,tol=1e-2,relax to 1e-3,elastic")


def run_case(build, case, label, settings, work, threads, rerun):
    """Runs one setting (or reuses its cached run); returns its directory."""
    spec = CASES[case]
    source = os.path.join(ROOT, spec["prm"])
    safe = "".join(c if c.isalnum() or c in "=.,-" else "_" for c in label)
    directory = os.path.join(work, case, safe)
    stats = os.path.join(directory, "run_statistics.tsv")
    stamp = os.path.join(directory, "settings.json")
    # The stamp holds the settings and the shipped case's text: a run is
    # reused only if neither changed (an edited case invalidates its rows).
    with open(source) as f:
        case_text = f.read()
    stamp_value = {"settings": settings, "case": case_text}
    if (not rerun and os.path.exists(stats) and os.path.exists(stamp)):
        old = json.load(open(stamp))
        if old == stamp_value:
            return directory
    if os.path.isdir(directory):
        for f in os.listdir(directory):
            p = os.path.join(directory, f)
            if os.path.isfile(p):
                os.remove(p)
    os.makedirs(directory, exist_ok=True)
    full = {"Output/Directory": directory, "Output/Every": "1",
            "Output/VTU": "false", "Output/Gauss point data": "true",
            "Output/Checkpoint every": "0", DEM + "History points": "",
            **settings}
    text = override(case_text, full, os.path.dirname(source))
    prm = os.path.join(directory, "case.prm")
    with open(prm, "w") as f:
        f.write(text)
    log = os.path.join(directory, "log.txt")
    start = time.time()
    with open(log, "w") as out:
        code = subprocess.call(
            [os.path.join(build, "apps", "femxdem-bvp"), "--threads",
             str(threads), prm], stdout=out, stderr=subprocess.STDOUT)
    print(f"  {case:15s} {label:40s} exit {code} {time.time() - start:7.1f} s",
          flush=True)
    with open(stamp, "w") as f:
        json.dump(stamp_value, f)
    return directory


def read_tsv(path):
    with open(path) as f:
        rows = [r for r in csv.reader(f, delimiter="\t")
                if r and not r[0].startswith("#")]
    return rows[0], [[float(x) for x in r] for r in rows[1:]]


def load_curve(directory, case):
    header, rows = read_tsv(os.path.join(directory, "load_displacement.tsv"))
    spec = CASES[case]
    names = [column_name(h) for h in header]
    j = names.index(spec["load"])
    t = np.array([r[1] for r in rows])
    return t, spec["sign"] * np.array([r[j] for r in rows])


def gauss_fields(directory):
    """time -> dict of arrays, points sorted by position."""
    out = {}
    for f in sorted(os.listdir(directory)):
        if not (f.startswith("gauss_points_") and f.endswith(".h5")):
            continue
        with h5py.File(os.path.join(directory, f), "r") as h:
            order = np.lexsort((np.round(h["z"][()], 9),
                                np.round(h["y"][()], 9),
                                np.round(h["x"][()], 9)))
            d = {k: h[k][()][order] for k in h if k != "time"}
            out[float(h["time"][0])] = d
    return out


def fields_at(fields, t):
    """Fields at time t, linear between the outputs around it."""
    times = sorted(fields)
    if t <= times[0]:
        return fields[times[0]]
    if times[-1] < t <= times[-1] + 1e-9 * max(1., abs(t)):
        return fields[times[-1]]  # the last step's time carries round-off
    for a, b in zip(times, times[1:]):
        if a <= t <= b:
            w = 0 if b == a else (t - a) / (b - a)
            return {k: (1 - w) * fields[a][k] + w * fields[b][k]
                    for k in fields[a]}
    return None  # the run did not get that far


STRESS = ("stress_xx", "stress_yy", "stress_zz", "stress_xy", "stress_xz",
          "stress_yz")


def errors(directory, reference, case, end_time, until=None):
    """Error measures of a run against the reference (NaN: not reached).
    until: compare over t <= until only (a reference that stopped early:
    its peak, curve and the field times up to there)."""
    e = {}
    t, F = load_curve(directory, case)
    tr, Fr = load_curve(reference, case)
    if until is not None:
        keep = tr <= until * (1 + 1e-9)
        tr, Fr = tr[keep], Fr[keep]
        if t[-1] > tr[-1]:
            F = np.append(F[t < tr[-1]], np.interp(tr[-1], t, F))
            t = np.append(t[t < tr[-1]], tr[-1])
    complete = t[-1] >= tr[-1] * (1 - 1e-9)
    e["completed"] = int(complete)
    peak_ref = np.max(Fr)
    e["peak"] = float(np.max(F))
    e["peak_error"] = (abs(np.max(F) - peak_ref) / abs(peak_ref)
                       if complete else math.nan)
    if complete:
        Fi = np.interp(tr, t, F)
        e["curve_error"] = math.sqrt(np.trapz((Fi - Fr) ** 2, tr) /
                                     np.trapz(Fr ** 2, tr))
    else:
        e["curve_error"] = math.nan
    run_f, ref_f = gauss_fields(directory), gauss_fields(reference)
    acc = {k: [] for k in ("B_sigma", "eps_d_p", "stress")}
    for frac in FIELD_TIMES:
        if until is not None and frac * end_time > until * (1 + 1e-9):
            continue
        a, b = fields_at(run_f, frac * end_time), fields_at(ref_f,
                                                            frac * end_time)
        if a is None or b is None:
            for k in acc:
                acc[k].append(None)
            continue
        for k in ("B_sigma", "eps_d_p"):
            ok = np.isfinite(a[k]) & np.isfinite(b[k])
            acc[k].append(a[k][ok] - b[k][ok])
        ds = np.sqrt(sum((a[c] - b[c]) ** 2 *
                         (1 if c[-2] == c[-1] else 2) for c in STRESS))
        sr = np.sqrt(sum(b[c] ** 2 * (1 if c[-2] == c[-1] else 2)
                         for c in STRESS))
        acc["stress"].append(ds / math.sqrt(np.mean(sr ** 2)))
    for k, values in acc.items():
        if any(v is None for v in values):
            e[k + "_rms"] = e[k + "_max"] = math.nan
            continue
        allv = np.concatenate(values)
        e[k + "_rms"] = math.sqrt(np.mean(allv ** 2)) if allv.size else 0.
        e[k + "_max"] = float(np.max(np.abs(allv))) if allv.size else 0.
    return e


def table_errors(directory, case):
    """Against the case's tabulated reference (CASES reference_table): the
    signed peak error (max F - peak) / peak, F's peak over the table's time
    range, and the relative L2 error over the tabulated loads,
    sqrt(sum (F - F_ref)^2 / sum F_ref^2), F linear between the run's steps
    (NaN for a table of fewer than three loads); NaN if the case has no
    table or the run did not reach its last time."""
    table = CASES[case].get("reference_table")
    if table is None:
        return {"table_peak_error": math.nan, "table_curve_error": math.nan}
    t, F = load_curve(directory, case)
    times, loads = np.array(table["times"]), np.array(table["loads"])
    if t[-1] < times[-1] * (1 - 1e-9):
        return {"table_peak_error": math.nan, "table_curve_error": math.nan}
    Fi = np.interp(times, t, F)
    peak = max(np.max(F[t <= times[-1] * (1 + 1e-9)]), Fi[-1])
    return {"table_peak_error": (peak - table["peak"]) / table["peak"],
            "table_curve_error": (math.sqrt(np.sum((Fi - loads) ** 2) /
                                            np.sum(loads ** 2))
                                  if len(times) >= 3 else math.nan)}


STAT_COLUMNS = ("wall_time(s)", "cpu_time(s)", "steps", "cuts",
                "newton_iterations", "failed_iterations", "line_search_steps",
                "evaluations", "dem_particle_steps", "rve_full",
                "rve_continued", "rve_cached", "rve_predicted",
                "stagnated_steps")
ERROR_COLUMNS = ("completed", "peak", "peak_error", "curve_error", "B_sigma_rms",
                 "B_sigma_max", "eps_d_p_rms", "eps_d_p_max", "stress_rms",
                 "stress_max", "table_peak_error", "table_curve_error")


def statistics(directory):
    path = os.path.join(directory, "run_statistics.tsv")
    if not os.path.exists(path):
        return {c: math.nan for c in STAT_COLUMNS}
    header, rows = read_tsv(path)
    # Columns a run of an older femxdem-bvp did not write stay nan.
    # This TSV keeps run_statistics.tsv's older headings ("wall_time(s)"):
    # a column is matched by its name, whatever the run wrote.
    stats = {c: math.nan for c in STAT_COLUMNS}
    ours = {column_name(c): c for c in STAT_COLUMNS}
    stats.update((ours[column_name(h)], v) for h, v in zip(header, rows[0])
                 if column_name(h) in ours)
    return stats


def end_time_of(directory):
    with open(os.path.join(directory, "case.prm")) as f:
        value = value_of(f.read(), "Time stepping/End time")
    return 1.0 if value is None else float(value)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", required=True)
    parser.add_argument("--grid", choices=("smoke", "key", "full", "reference-check", "reference-knobs", "relaxation-budget", "convergence", "stagnation", "secant", "continue", "fast"), default="full")
    parser.add_argument("--cases", default="cube")
    parser.add_argument("--work")
    parser.add_argument("--out")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--end-time", type=float,
                        help="override every case's End time (smoke runs)")
    parser.add_argument("--rerun", action="store_true")
    parser.add_argument("--set", action="append", default=[],
                        metavar="SUBSECTION/KEY=VALUE",
                        help="an entry set in every run (e.g. another "
                             "sample file)")
    parser.add_argument("--only", default="",
                        help="run only these labels of the grid (';' "
                             "separated, as labels hold ','; the reference "
                             "always runs)")
    parser.add_argument("--against", choices=("reference", "default"),
                        default="reference",
                        help="compare every run with the case's reference "
                             "run (default), or with the grid's 'default' "
                             "run and run no reference (a case whose "
                             "reference takes hours: the convergence grid's "
                             "previous_* columns need none)")
    parser.add_argument("--quick-reference", action="store_true",
                        help="a cheaper reference (see reference_settings)")
    args = parser.parse_args()
    global QUICK_REFERENCE
    QUICK_REFERENCE = args.quick_reference
    build = os.path.abspath(args.build)
    work = os.path.abspath(args.work or os.path.join(build, "time_vs_error"))
    out = args.out or os.path.join(work, "results.tsv")
    cases = args.cases.split(",")
    for c in cases:
        if c not in CASES:
            sys.exit(f"run_grid.py: unknown case '{c}' (known: "
                     f"{', '.join(CASES)})")
    extra = ({"Time stepping/End time": repr(args.end_time)}
             if args.end_time else {})
    for item in args.set:
        key, sep, value = item.partition("=")
        if not sep or "/" not in key:
            sys.exit(f"run_grid.py: --set '{item}' is not "
                     "'Subsection/Key=value'")
        extra[key] = value
    # Every case's grid before any run: a grid refused for a case (or an
    # --only label not in it) stops here, not after hours of runs.
    only = set(filter(None, args.only.split(";")))
    for case in cases:
        labels = {r[0] for r in grid(case, args.grid)}
        if only - labels:
            sys.exit("run_grid.py: --only: not in the grid: " +
                     ", ".join(sorted(only - labels)))
    rows = []
    for case in cases:
        ref_label = "reference_quick" if QUICK_REFERENCE else "reference"
        if args.against == "default":
            ref_label = "default"
            reference = run_case(build, case, ref_label, dict(extra), work,
                                 args.threads, args.rerun)
        else:
            reference = run_case(build, case, ref_label,
                                 {**base_settings(case),
                                  **reference_settings(case),
                                  **extra},
                                 work, args.threads, args.rerun)
        end_time = end_time_of(reference)
        # The compared-with run is a row too (its errors against itself 0),
        # and the run that floor rows 'default,floor_x' are measured against.
        directories = {ref_label: reference}
        chosen = [r for r in grid(case, args.grid)
                  if (not only or r[0] in only) and r[0] != ref_label]
        first = ([(ref_label, {})] if args.against == "default" else
                 [(ref_label, reference_settings(case))])
        for label, settings in first + chosen:
            base = ({} if label == "default" or label.startswith("default,")
                    else base_settings(case))
            d = run_case(build, case, label, {**base, **settings, **extra},
                         work, args.threads, args.rerun)
            directories[label] = d
            # The chaotic spread: 'floor_x' against the old default, 'L,floor_x'
            # against L (the same run with load steps x times as long).
            if label.startswith("floor"):
                floor_of = directories.get("old default")
            elif ",floor_" in label:
                floor_of = directories.get(label.rsplit(",floor_", 1)[0])
            else:
                floor_of = None
            row = {"case": case, "label": label,
                   "settings": "; ".join(f"{k}={v}"
                                         for k, v in settings.items())}
            row.update(statistics(d))
            try:
                # Against the tabulated reference: needs no reference run.
                row.update(table_errors(d, case))
            except (OSError, ValueError, IndexError) as e:
                print(f"  {label}: no table errors ({e})")
            try:
                row.update(errors(d, reference, case, end_time))
                if floor_of is not None:
                    f = errors(d, floor_of, case, end_time)
                    row["floor_peak"] = f["peak_error"]
                    row["floor_curve"] = f["curve_error"]
                    row["floor_B_sigma_rms"] = f["B_sigma_rms"]
                previous = (CONVERGENCE_PREVIOUS.get(label)
                            if args.grid == "convergence" else None)
                if previous in directories:
                    f = errors(d, directories[previous], case, end_time)
                    row["previous_peak"] = f["peak_error"]
                    row["previous_curve"] = f["curve_error"]
            except (OSError, ValueError, IndexError) as e:
                print(f"  {label}: no error measures ({e})")
                row.update({c: math.nan for c in ERROR_COLUMNS
                            if not c.startswith("table_")})
                row["completed"] = 0
            rows.append(row)
    columns = ("case", "label") + STAT_COLUMNS + ERROR_COLUMNS + (
        "floor_peak", "floor_curve", "floor_B_sigma_rms", "previous_peak",
        "previous_curve", "settings")
    with open(out + ".tmp", "w") as f:
        f.write("\t".join(columns) + "\n")
        for r in rows:
            f.write("\t".join(
                (f"{r.get(c, math.nan):.6g}"
                 if isinstance(r.get(c, math.nan), float) else
                 str(r.get(c, math.nan))) for c in columns) + "\n")
    os.replace(out + ".tmp", out)
    print(f"wrote {out} ({len(rows)} rows)")


if __name__ == "__main__":
    main()
