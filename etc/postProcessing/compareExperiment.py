#!/usr/bin/python3
"""Compare a simulated time series with an experimental one.

The simulated series is a column of a function-object file (OpenFOAM layout,
postProcessing/<name>/<startTime>/<field>, '#' header lines, then
'time value value ...'), or any two-column file. With '*' for the start time
(quoted: 'postProcessing/probes/*/p') the files of a run that was continued
are joined, the later start times superseding. The experimental file has
'#' header lines, then 'time value ...' rows (--expColumn picks the value
column). A nan sample (a probe with no fluid) is left out, or read as
--dry's value (a dry pressure sensor reads 0). Both are put on the experiment's
axes first: t_exp = t_sim * timeScale, v_exp = v_sim / valueScale (e.g.
timeScale sqrt(g/H), valueScale rho g H for Lobovsky et al.).
Reported over the window [a, b] of experimental times (default: all):
    M = sqrt(sum v_sim^2 / sum v_exp^2),  N = sqrt(sum (v_sim - v_exp)^2 / sum v_exp^2)
      (the paper's Eqs. 32-33, the simulation interpolated linearly at the experimental times)
    the peak value and time of each, their relative error |P_sim - P_exp| / P_exp
    the arrival: the first time each reaches half the experiment's peak
    the impulse (the integral of the value over the window) of each, and its relative error
--lowpass W averages both series over a moving window of W (experiment's time units) first.
--peaks: EXP holds only peaks ('#' header lines, then 'index time value' rows, as when a
paper quotes peak values but no series); each is matched with the simulated maximum
within its time +- S (--search S, default 0.1) and its value and time errors reported.
Usage: compareExperiment.py SIM EXP [--column i] [--expColumn j] [--dry v] [--timeScale s] [--valueScale s] [--window a:b]
                            [--lowpass W] [--peaks [--search S]] [--label NAME] [--plot FILE.png]
Prints one line:  label: M = .. N = .. peak sim .. at .. exp .. at .. (err ..) impulse ... (err ..)
or with --peaks one line per peak:  label: peak i sim .. at .. exp .. at .. (error +.., time +..)
"""
import argparse
import os
import sys

import numpy as np

import msphRun  # beside this file: on the path of whoever imports or runs it


class InputError(Exception):
    pass


def _rows(path, min_columns, layout):
    """Rows of numbers after '#' lines; vectors '(x y)' become their components."""
    if not os.path.exists(path):
        raise InputError(f"{path}: no such file")
    rows = []
    width = None
    with open(path) as f:
        for number, line in enumerate(f, 1):
            text = line.strip()
            if not text or text.startswith("#"):
                continue
            fields = text.replace("(", " ").replace(")", " ").split()
            try:
                values = [float(x) for x in fields]
            except ValueError:
                raise InputError(f"{path}:{number}: expected numbers, found '{text[:60]}'")
            if len(values) < min_columns:
                raise InputError(f"{path}:{number}: expected at least {min_columns} columns ({layout}), found {len(values)}")
            if width is not None and len(values) != width:
                raise InputError(f"{path}:{number}: expected {width} columns like the rows before, found {len(values)}")
            width = len(values)
            rows.append(values)
    return np.array(rows).reshape(len(rows), width or 0)


def read_columns(path, min_columns=2, layout="time value"):
    """Rows of numbers after '#' lines; vectors '(x y)' become their components.
    A path whose start-time directory is '*' (postProcessing/<name>/*/<field>) reads a run that was
    continued: OpenFOAM's function objects write one directory per start time, and the files are
    joined in time order, each one's rows kept up to the first time of the next (a continued run
    supersedes what the run before it sampled after its restart time)."""
    if os.path.basename(os.path.dirname(path)) != "*":
        files = [path]
    else:  # only the start-time directory is a wildcard: the case's own name may hold any character
        root, field = os.path.dirname(os.path.dirname(path)), os.path.basename(path)
        starts = msphRun.time_names(root) if os.path.isdir(root) else []
        files = [os.path.join(root, t, field) for t in starts if os.path.isfile(os.path.join(root, t, field))]
        if not files:
            raise InputError(f"{path}: no such file")
    parts = [(f, d) for f in files if len(d := _rows(f, min_columns, layout))]
    for f, d in parts[1:]:
        if d.shape[1] != parts[0][1].shape[1]:
            raise InputError(f"{f}: {d.shape[1]} columns where {parts[0][0]} has {parts[0][1].shape[1]}")
    kept = [d[d[:, 0] < later[0, 0]] for (_, d), (_, later) in zip(parts, parts[1:])] + [d for _, d in parts[-1:]]
    data = np.vstack(kept) if kept else np.zeros((0, 0))
    if len(data) < 2:
        raise InputError(f"{path}: fewer than two rows of data")
    if np.any(np.diff(data[:, 0]) <= 0):
        bad = int(np.argmax(np.diff(data[:, 0]) <= 0)) + 1
        raise InputError(f"{path}: the time column does not increase (data row {bad + 1})")
    return data


def series(path, column=0):
    """(t, v) of one value column (0: the first after time) of a file."""
    data = read_columns(path)
    if column + 1 >= data.shape[1]:
        raise InputError(f"{path}: has {data.shape[1] - 1} value columns, column {column} asked for")
    return data[:, 0], data[:, column + 1]


def lowpass(t, v, width):
    """Moving average over a window of `width` (time units of t), on a uniform grid."""
    if width <= 0:
        return t, v
    dt = np.median(np.diff(t))
    grid = np.arange(t[0], t[-1], dt)
    vg = np.interp(grid, t, v)
    n = max(int(round(width / dt)), 1)
    return grid, np.convolve(vg, np.ones(n) / n, mode="same")


def statistics(ts, vs, te, ve, window=None):
    """M, N of Eqs. 32-33 at the experimental times within the window."""
    keep = np.ones_like(te, dtype=bool) if window is None else (te >= window[0]) & (te <= window[1])
    if ts.max() < te[keep].max():
        raise InputError(f"the simulation ends at {ts.max():.4g}, before the window's last experimental time {te[keep].max():.4g}")
    vsim = np.interp(te[keep], ts, vs)
    M = np.sqrt(np.sum(vsim**2) / np.sum(ve[keep]**2))
    N = np.sqrt(np.sum((vsim - ve[keep])**2) / np.sum(ve[keep]**2))
    return M, N


def peak(t, v, window=None):
    keep = np.ones_like(t, dtype=bool) if window is None else (t >= window[0]) & (t <= window[1])
    i = np.argmax(np.where(keep, v, -np.inf))
    return v[i], t[i]


def arrival(t, v, level, window):
    """The first time within the window where v reaches level (nan if never)."""
    keep = (t >= window[0]) & (t <= window[1]) & (v >= level)
    return t[keep][0] if keep.any() else np.nan


def impulse(t, v, window):
    keep = (t >= window[0]) & (t <= window[1])
    return np.trapz(v[keep], t[keep])


def simulated(sim, column, time_scale, value_scale, smooth, dry=None):
    """The simulated series on the experiment's axes, its nan samples (a probe with no fluid) left out, or read
    as `dry` where given (a dry pressure sensor reads 0), low-passed; and the time span the file covers."""
    ts, vs = series(sim, column)
    ts, vs = ts * time_scale, vs / value_scale
    if dry is not None:
        vs = np.where(np.isnan(vs), dry, vs)
    finite = np.isfinite(vs)
    return lowpass(ts[finite], vs[finite], smooth), (ts[0], ts[-1])


def compare(sim, exp, column=0, time_scale=1.0, value_scale=1.0, window=None, peak_window=None, smooth=0.0, exp_column=0,
            dry=None):
    (ts, vs), _ = simulated(sim, column, time_scale, value_scale, smooth, dry)
    te, ve = lowpass(*series(exp, exp_column), smooth)
    w = window or (te[0], te[-1])
    M, N = statistics(ts, vs, te, ve, w)
    pw = peak_window or w
    ps, tps = peak(ts, vs, pw)
    pe, tpe = peak(te, ve, pw)
    Is, Ie = impulse(ts, vs, pw), impulse(te, ve, pw)
    return {"M": M, "N": N, "peakSim": ps, "peakSimTime": tps, "peakExp": pe, "peakExpTime": tpe,
            "arrivalSim": arrival(ts, vs, 0.5 * pe, pw), "arrivalExp": arrival(te, ve, 0.5 * pe, pw),
            "peakError": abs(ps - pe) / abs(pe), "impulseSim": Is, "impulseExp": Ie,
            "impulseError": abs(Is - Ie) / abs(Ie), "sim": (ts, vs), "exp": (te, ve)}


def read_peaks(path):
    """(times, values) of a peaks file: 'index time value' rows."""
    data = read_columns(path, 3, "index time value")
    if data.shape[1] != 3:
        raise InputError(f"{path}: expected 3 columns (index time value), found {data.shape[1]}")
    if np.any(np.diff(data[:, 1]) <= 0):
        raise InputError(f"{path}: the peak times (column 2) do not increase")
    return data[:, 1], data[:, 2]


def compare_peaks(sim, exp, column=0, time_scale=1.0, value_scale=1.0, search=0.1, smooth=0.0):
    """Each experimental peak against the simulated maximum within its time +- search."""
    (ts, vs), (start, end) = simulated(sim, column, time_scale, value_scale, smooth)
    te, pe = read_peaks(exp)
    out = []
    for t_e, p_e in zip(te, pe):
        if start > t_e - search or end < t_e + search:
            raise InputError(f"{sim}: the simulation covers {start:.4g} to {end:.4g}, not the search window "
                             f"{t_e - search:.4g} to {t_e + search:.4g} of the experimental peak at {t_e:.4g}")
        p_s, t_s = peak(ts, vs, (t_e - search, t_e + search))
        out.append({"peakSim": p_s, "peakSimTime": t_s, "peakExp": p_e, "peakExpTime": t_e,
                    "error": (p_s - p_e) / abs(p_e), "timeError": t_s - t_e})
    return out, (ts, vs), (te, pe)


def peak_lines(label, peaks):
    return [f"{label}: peak {i + 1} sim {r['peakSim']:.4g} at {r['peakSimTime']:.4g}, exp {r['peakExp']:.4g} at "
            f"{r['peakExpTime']:.4g} (error {r['error']:+.3f}, time {r['timeError']:+.4f})" for i, r in enumerate(peaks)]


def line(label, r):
    return (f"{label}: M = {r['M']:.4f}  N = {r['N']:.4f}  peak sim {r['peakSim']:.4g} at {r['peakSimTime']:.4g}, "
            f"exp {r['peakExp']:.4g} at {r['peakExpTime']:.4g} (error {r['peakError']:.3f})  arrival sim {r['arrivalSim']:.4g}, "
            f"exp {r['arrivalExp']:.4g}  impulse sim {r['impulseSim']:.4g}, "
            f"exp {r['impulseExp']:.4g} (error {r['impulseError']:.3f})")


def overlay(curves, out, xlabel="t", ylabel="value", title=""):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 4))
    for label, (t, v), style in curves:
        ax.plot(t, v, style, label=label, lw=1)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def window_arg(text):
    try:
        a, b = (float(x) for x in text.split(":"))
    except ValueError:
        raise InputError(f"command line: --window: expected a:b, found '{text}'")
    return a, b


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("sim")
    p.add_argument("exp")
    p.add_argument("--column", type=int, default=0)
    p.add_argument("--expColumn", type=int, default=0, help="the experiment's value column (0: the first after time)")
    p.add_argument("--dry", type=float, default=None, help="read a nan sample (no fluid at the probe) as this value")
    p.add_argument("--timeScale", type=float, default=1.0)
    p.add_argument("--valueScale", type=float, default=1.0)
    p.add_argument("--window", default=None)
    p.add_argument("--peakWindow", default=None, help="a:b for the peak and the impulse (default: the window)")
    p.add_argument("--lowpass", type=float, default=0.0)
    p.add_argument("--peaks", action="store_true", help="EXP holds peaks: index time value")
    p.add_argument("--search", type=float, default=0.1, help="with --peaks: the half-width of each peak's window")
    p.add_argument("--label", default=None)
    p.add_argument("--plot", default=None)
    a = p.parse_args()
    label = a.label or os.path.basename(a.sim)
    if a.peaks:
        try:
            peaks, sim, exp = compare_peaks(a.sim, a.exp, a.column, a.timeScale, a.valueScale, a.search, a.lowpass)
        except InputError as e:
            print(f"compareExperiment: error: {e}", file=sys.stderr)
            return 1
        print("\n".join(peak_lines(label, peaks)))
        if a.plot:
            overlay([("experiment (peaks)", exp, "ko"), (label, sim, "r-")], a.plot)
        return 0
    try:
        w = window_arg(a.window) if a.window else None
        pw = window_arg(a.peakWindow) if a.peakWindow else None
        r = compare(a.sim, a.exp, a.column, a.timeScale, a.valueScale, w, pw, a.lowpass, a.expColumn, a.dry)
    except InputError as e:
        print(f"compareExperiment: error: {e}", file=sys.stderr)
        return 1
    print(line(label, r))
    if a.plot:
        overlay([("experiment", r["exp"], "k-"), (label, r["sim"], "r-")], a.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
