#!/usr/bin/python3
"""Surge front of the 2D dam break against Martin & Moyce (1952).

Reads postProcessing/front/<startTime>/front.dat (time [s], front [m]) of
one or more cases, plots Z = x/a against T = t sqrt(2g/a) over the experiment
(etc/validation/martinMoyce1952/front_n2.dat) and prints the paper's
statistics (Eqs. 32-33) over the experimental points, T = 0 skipped:
    M = sqrt(sum Z_sim^2 / sum Z_exp^2),  N = sqrt(sum (Z_sim - Z_exp)^2 / sum Z_exp^2)
Usage: damBreakFront.py [--no-plot] [--shift dT] [--out FILE.png] [CASE ...]
(default: the current directory, the plot in CASE/front.png)
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compareExperiment  # noqa: E402

A = 0.05715   # column width [m]
G = 9.81


def read_front(case):
    try:  # every start time's file, joined (a continued run supersedes from its restart time)
        data = compareExperiment.read_columns(os.path.join(case, "postProcessing", "front", "*", "front.dat"))
    except compareExperiment.InputError as e:
        sys.exit(f"damBreakFront: {e}")
    t, x = data[:, 0], data[:, 1]
    return t * np.sqrt(2 * G / A), x / A


def statistics(T, Z, Texp, Zexp, shift=0.0):
    """M and N at the experimental times (T = 0 skipped). `shift` is the
    experiment's release lag dT: its front at T is compared with the
    simulation's at T - dT (as Lethe shifts simulated times by +0.175); 0 for
    the raw comparison the paper makes."""
    keep = Texp > 0
    Te, Ze = Texp[keep] - shift, Zexp[keep]
    if Te.max() > T.max():
        sys.exit(f"damBreakFront: the run ends at T = {T.max():.2f}, before the last measurement T = {Te.max():.2f}")
    return compareExperiment.statistics(T, Z, Te, Ze)


EXPERIMENT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "validation", "martinMoyce1952",
                          "front_n2.dat")


def read_experiment(path=EXPERIMENT):
    exp = np.loadtxt(path, comments="#")
    return exp[:, 0], exp[:, 1]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("cases", nargs="*", default=["."])
    p.add_argument("--no-plot", action="store_true")
    p.add_argument("--shift", type=float, default=None, help="also report N_shift with this dT")
    p.add_argument("--out", default=None, help="plot file (default: CASE/front.png)")
    p.add_argument("--experiment", default=EXPERIMENT)
    args = p.parse_args()
    if args.out is None:
        args.out = os.path.join(args.cases[0], "front.png")

    Texp, Zexp = read_experiment(args.experiment)
    curves = []
    for case in args.cases:
        T, Z = read_front(case)
        M, N = statistics(T, Z, Texp, Zexp)
        line = f"{os.path.basename(os.path.abspath(case))}: M = {M:.4f}  N = {N:.4f}"
        if args.shift is not None:
            _, Ns = statistics(T, Z, Texp, Zexp, args.shift)
            line += f"  N_shift(dT={args.shift}) = {Ns:.4f}"
        print(line)
        curves.append((case, T, Z, M, N))

    if args.no_plot:
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(Texp, Zexp, "ko", mfc="none", label="Martin & Moyce (1952), $n^2 = 2$")
    for case, T, Z, M, N in curves:
        ax.plot(T, Z, "-", label=f"{os.path.basename(os.path.abspath(case))} (N = {N:.3f})")
    ax.set_xlabel(r"$T = t\sqrt{2g/a}$")
    ax.set_ylabel(r"$Z = x/a$")
    ax.set_xlim(0, 3.6)
    ax.set_ylim(1, 4.6)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"Plot: {args.out}")


if __name__ == "__main__":
    main()
