#!/usr/bin/python3
"""Work-precision: wall time against error for the four methods at three resolutions.

Runs (or, with --reuse, reads back) the method comparisons of the validation
tutorials and plots each run's wall time against its error, one line per
method through its resolutions:
  - tutorials/damBreak2D/compareMethods: the front against Martin & Moyce,
    N_shift (NUMERICS.md), dx = a/12, a/24, a/48;
  - tutorials/damBreakWall2D/compareMethods: the pressure at Hu & Kashiwagi's
    point A, the mean of the first and second peaks' relative errors,
    dx = 10, 5, 2.5 mm (two runs at a time, one thread each).
A user picks the method and resolution that reach an error at the least cost.

Usage: workPrecision.py [--out DIR] [--reuse] [--cases damBreak2D,damBreakWall2D]
Writes DIR/workPrecision.md and DIR/workPrecision.png, the comparisons in DIR/<case>.
About 45 minutes on 2 cores (damBreakWall2D at 2.5 mm is most of it).
"""
import argparse
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
PROJECT = os.environ.get("MSPH_PROJECT_DIR", os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, os.path.join(PROJECT, "etc", "postProcessing"))
import msphRun  # noqa: E402

CASES = ["damBreak2D", "damBreakWall2D"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(os.getcwd(), "workPrecision"))
    ap.add_argument("--reuse", action="store_true", help="reuse finished runs under --out")
    ap.add_argument("--cases", default=",".join(CASES))
    a = ap.parse_args()
    cases = a.cases.split(",")
    env = dict(os.environ, MSPH_PROJECT_DIR=PROJECT)
    tables = {}
    for case in cases:
        out = os.path.join(a.out, case)
        cmd = ["/usr/bin/python3", os.path.join(PROJECT, "tutorials", case, "compareMethods"), "--out", out]
        if a.reuse:
            cmd.append("--reuse")
        print("workPrecision: " + " ".join(cmd), flush=True)
        subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL)   # a failed run is a row it leaves out
        results = os.path.join(out, "results.csv")
        if not os.path.exists(results):
            sys.exit(f"workPrecision: {case}'s comparison wrote no {results}")
        name, rows = msphRun.read_results(results)
        order = list(dict.fromkeys(r["method"] for r in rows))
        tables[case] = name, sorted(rows, key=lambda r: (order.index(r["method"]), -r["dx"]))

    lines = [f"# Work-precision, {os.cpu_count()} cores", ""]
    for case in cases:
        name, rows = tables[case]
        lines += [f"{case}: error = {name}", "", "| method | dx [m] | particles | steps | wall [s] | error |",
                  "| --- | --- | --- | --- | --- | --- |"]
        lines += [f"| {r['method']} | {r['dx']:.4g} | {r['particles']} | {r['steps']} | {r['wall_s']:.1f} | "
                  f"{r['error']:.3f} |" for r in rows]
        lines.append("")
    text = "\n".join(lines)
    print(text)
    with open(os.path.join(a.out, "workPrecision.md"), "w") as f:
        f.write(text)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(cases), figsize=(6 * len(cases), 4.5), squeeze=False)
    for ax, case in zip(axes[0], cases):
        name, rows = tables[case]
        for method in dict.fromkeys(r["method"] for r in rows):
            mine = sorted((r for r in rows if r["method"] == method), key=lambda r: -r["dx"])
            ax.loglog([r["wall_s"] for r in mine], [r["error"] for r in mine], "o-", label=method)
            for r in mine:
                ax.annotate(f"{r['dx'] * 1000:.3g} mm", (r["wall_s"], r["error"]), fontsize=6)
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel(name)
        ax.set_title(case)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "workPrecision.png"), dpi=90)
    print(f"plot: {os.path.join(a.out, 'workPrecision.png')}")


if __name__ == "__main__":
    main()
