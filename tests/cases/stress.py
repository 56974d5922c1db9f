#!/usr/bin/python3
"""Stability stress tests of the four methods (SPH, SPH-T, mSPH-T, mSPH-T-K).

  stillWater3D   a tank 0.24 x 0.24 m of water 0.24 m deep, dx = 0.02 m, 10 s from a start
                 settled by settleParticles (--short: 0.5 s from the lattice, no blow-up and
                 no fluid through a wall checked, the rest reported), with the settings of
                 tutorials/damBreakWall2D/<method> (adami walls, 3 layers, velocityVerlet)
                 with THREE_D's kernel (and THREE_D_CORRECTED for mSPH-T-K; below): the floor probe
                 against rho0 g (d - h) (it samples h above the floor face) within 3%, the
                 top speed below 1% of sqrt(g d), no fluid through a wall; the drift of the
                 total energy (kinetic + potential + the Tait equation's internal energy,
                 fluid particles) reported.
  violentImpact  the dam-break column made three times as tall (0.4 s; c0 by the paper's
                 rule, 41.6 m/s), and a block of water thrown at 10 m/s onto the side wall
                 of the tank, closed (U (10 0); c0 = 100 m/s, ten times the jet; 0.1 s), each
                 with the settings of tutorials/damBreakWall2D/<method> (adami walls,
                 velocityVerlet, density diffusion) and of tutorials/damBreak2D/<method> (the
                 paper's): with the first, each must run to its end with no fluid through a
                 wall at any written time; with the paper's it may instead be caught.
  stabilityMap   the 2D dam-break tutorial (dx = a/12, 0.2 s) at CFL in {0.1 ... 1.0}
                 times c0 in {5 ... 30} sqrt(g H): each run either ends, or is caught by the
                 health check with a diagnosis from the fixed list (non-finite value,
                 density out of range, out of the domain, collapsing time step) and its
                 last good state written; never a crash or a hang. A run that ends has
                 no fluid through a wall. The table: outcome, max |rho/rho0 - 1| over
                 the written times, front N (Eq. 33, against Martin & Moyce) and cost.

Usage: stress.py {stillWater3D|violentImpact|stabilityMap} [--short] [--methods SPH,mSPH-T-K]
                 [--out DIR] [--jobs 2]
       stress.py stillWater3D [--extra 'MSPHSCHEMES ENTRIES'] [--turbulence 'ENTRIES'] [--end T] [--settle]
--short: the default suite's version (fewer runs, shorter). Writes DIR/<test>.md.
Each run uses one thread; --jobs run side by side. Exit status 1 if a check fails.
Full versions on 2 cores: stillWater3D about 20 minutes, violentImpact 2, stabilityMap 8.
"""
import argparse
import functools
import os
import re
import shutil
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
PROJECT = os.environ.get("MSPH_PROJECT_DIR") or os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(PROJECT, "etc", "postProcessing"))
import compareExperiment as ce  # noqa: E402
import damBreakFront as front  # noqa: E402
import msphRun  # noqa: E402

METHODS = ["SPH", "SPH-T", "mSPH-T", "mSPH-T-K"]
RHO0, G = 1000.0, 9.81
DIAGNOSES = ["non-finite value", "density out of range", "out of the domain", "collapsing time step"]
HEADER = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n"
TIMEOUT = 1800  # s per run: a hang is a failure


def make_case(root, name, method, tutorial, block, physical, control, probes=None, schemes="", turbulence=""):
    """A case of the method's dictionaries from tutorials/<tutorial>/<method> and the given ones
    (schemes appended to its msphSchemes; turbulence, where given, replaces its turbulenceProperties)."""
    case = os.path.join(root, name)
    shutil.rmtree(case, ignore_errors=True)
    for d in ("system", "constant"):
        os.makedirs(os.path.join(case, d))
    src = os.path.join(PROJECT, "tutorials", tutorial, method)
    shutil.copy(os.path.join(src, "system", "msphSchemes"), os.path.join(case, "system"))
    shutil.copy(os.path.join(src, "constant", "turbulenceProperties"), os.path.join(case, "constant"))
    with open(os.path.join(case, "system", "msphSchemes"), "a") as f:
        # the wall tutorials let spray leave their open tanks (domain { leaving escape; }): here any
        # fluid that leaves the domain is a finding, so it stops the run (the schemes may say otherwise)
        f.write("\ndomain { leaving fail; }\n" + schemes)
    files = {"system/blockParticlesDict": block, "constant/physicalProperties": physical,
             "system/controlDict": "libs (msphKernels msphCorrections msphBoundaries msphSampling);\n"
                                   "writeFormat binary;\nlogInterval 100000;\n" + control}
    if probes:
        files["system/probesDict"] = probes
    if turbulence:
        files["constant/turbulenceProperties"] = turbulence + "\n"
    for path, text in files.items():
        with open(os.path.join(case, path), "w") as f:
            f.write(HEADER % os.path.basename(path) + text)
    return case


def run(case, settle=False):
    """Runs blockParticles (settleParticles) and msphFoam on one thread: (outcome, detail, log) with outcome
    'ran', 'caught' (exit 2 with a listed diagnosis and the last good state written) or 'FAILED'."""
    env = msphRun.env(PROJECT, threads=1)
    for app in ("blockParticles", "settleParticles", "msphFoam") if settle else ("blockParticles", "msphFoam"):
        rc, text = msphRun.run_status(case, app, env, TIMEOUT)
        if rc is None:
            return "FAILED", f"{app} hung (over {TIMEOUT} s)", text
        if app != "msphFoam" and rc != 0:
            return "FAILED", f"{app}: " + text.strip().splitlines()[-1], text
    if rc == 0 and msphRun.end_line(text):
        return "ran", "", text
    error = re.search(r"error: (.*)", text)
    error = error.group(1) if error else ""
    if rc != 2:
        return "FAILED", f"exit status {rc}: {error or text[-200:]}", text
    diagnosis = next((d for d in DIAGNOSES if d in error), None)
    last = re.search(r"The last good state was written to (.*)$", text, re.M)
    if not diagnosis:
        return "FAILED", "caught without a listed diagnosis: " + error, text
    if not last or not os.path.exists(os.path.join(last.group(1).strip(), "particles", "rho")):
        return "FAILED", "caught but no last good state: " + error, text
    t = re.search(r"at t = ([0-9.e+-]+) s", error)
    return "caught", f"{diagnosis} at t = {float(t.group(1)):.3g} s" if t else diagnosis, text


def fluid_fields(case, time):
    d = os.path.join(case, time, "particles")
    fluid = msphRun.read_field(os.path.join(d, "type")) == 0
    return {k: msphRun.read_field(os.path.join(d, f))[fluid] for k, f in
            (("x", "positions"), ("u", "U"), ("rho", "rho"), ("m", "mass"))}


def max_density_error(case):
    return max(float(np.max(np.abs(fluid_fields(case, t)["rho"] / RHO0 - 1))) for t in msphRun.time_names(case))


def max_past_walls(case, lower, upper, dx):
    return max(msphRun.fluid_past_walls(case, t, lower, upper, dx) for t in msphRun.time_names(case))


def energy(case, time, c0, g):
    """Kinetic + potential + the Tait equation's internal energy of the fluid particles [J]:
    e(rho) = int_rho0^rho p / rho'^2 drho' = B [(r^6 - 1) / (6 rho0) + 1/rho - 1/rho0], r = rho/rho0, B = rho0 c0^2 / 7."""
    f = fluid_fields(case, time)
    B = RHO0 * c0 * c0 / 7
    r = f["rho"] / RHO0
    internal = B * ((r ** 6 - 1) / (6 * RHO0) + 1 / f["rho"] - 1 / RHO0)
    return float(np.sum(f["m"] * (0.5 * np.sum(f["u"] ** 2, axis=1) - f["x"] @ np.asarray(g) + internal)))


# ---------------------------------------------------------------------------------------------------------------

# What 3D still water changes in the 2D tutorials' settings (README, Stability): a kernel that holds the cubic
# lattice at rest under pressure (the cubic spline does at no hdx in 3D: particles/LatticeStability.hpp; msphFoam
# warns). --extra entries come after it and override it.
THREE_D = "kernel wendlandC2;\nsmoothingLength { hdx 1.4; variable false; }\n"
# and for the corrected method: hdx 1.45, where the lattice is stable for the stabilised corrected force, and
# the fall-back threshold 0.2, which puts the free surface's top row (reciprocal condition number 0.109 on the
# lattice) on Shepard: with the tutorials' 0.1 the corrected force on those lopsided neighbourhoods grows
# (doc/stability.md, "mSPH-T-K's own growth").
THREE_D_CORRECTED = "smoothingLength { hdx 1.45; variable false; }\ncompletenessCoeffs { minReciprocalCondition 0.2; }\n"


def still_water_3d(method, root, short, extra="", turbulence="", end=None, settle=False):
    """extra: appended to the method's msphSchemes; turbulence: replaces its turbulenceProperties;
    settle: settleParticles before the short run too (the full run always settles: still water from the
    lattice rings with the tank's sound, 0.027-0.05 sqrt(g d) in the first 0.2 s)."""
    settle = settle or not short
    d, L = 0.24, 0.24
    dx = 0.02
    end = end or (0.5 if short else 10)
    c0 = 10 * np.sqrt(G * d)
    case = make_case(
        root, f"stillWater3D-{method}", method, "damBreakWall2D",
        f"dimension 3;\ndx {dx};\nfluid {{ water {{ type box; min (0 0 0); max ({L} {L} {d}); }} }}\n"
        f"walls {{ tank {{ type box; min (0 0 0); max ({L} {L} {1.25 * d}); layers 3; open (zMax); }} }}\n",
        f"rho0 {RHO0};\ng (0 0 -{G});\nequationOfState {{ type tait; c0 {c0:.6g}; }}\n",
        f"endTime {end};\nwriteInterval {end / 4};\n",
        f"noise {{ type hydrostaticDeviation; writeInterval 0.01; }}\n"
        f"bottom {{ type probes; fields (p); probeLocations (({L / 2} {L / 2} 0)); writeInterval 0.01; }}\n",
        THREE_D + (THREE_D_CORRECTED if method == "mSPH-T-K" else "") + extra, turbulence)
    outcome, detail, text = run(case, settle)
    r = {"method": method, "outcome": outcome, "detail": detail, "case": case}
    if outcome != "ran":
        return r
    r["steps"], r["particles"], r["wall"], _ = msphRun.end_line(text)
    h = msphRun.smoothing_length(text)
    noise = ce.read_columns(os.path.join(case, "postProcessing", "noise", "*", "deviation"))
    t = noise[:, 0]
    last = t >= 0.75 * t[-1]
    depth = float(np.mean(noise[last, 1]))
    probe = ce.read_columns(os.path.join(case, "postProcessing", "bottom", "*", "p"))
    r["probe"] = float(np.mean(probe[probe[:, 0] >= 0.75 * t[-1], 1])) / (RHO0 * G * (depth - h))
    r["speed"] = float(np.max(noise[:, 6])) / np.sqrt(G * d)
    r["interior"] = float(np.mean(noise[last, 2])) / (RHO0 * G * d)
    r["past"] = max_past_walls(case, (0, 0, 0), (L, L, np.inf), dx)
    ts = msphRun.time_names(case)
    E0 = energy(case, ts[0], c0, (0, 0, -G))
    r["drift"] = (energy(case, ts[-1], c0, (0, 0, -G)) - E0) / (RHO0 * L * L * d * G * d)
    # The short version (0.5 s) checks what must hold from the start: no blow-up, no fluid through a wall.
    # The column settles for about a second (the floor probe reads 3-5% high, then 0.8% at 10 s with SPH),
    # so the probe and the top speed are checked over the 10 s of the full version only.
    r["ok"] = (short or (abs(r["probe"] - 1) <= 0.03 and r["speed"] < 0.01)) and r["past"] == 0
    return r


def report_still_water_3d(results):
    lines = ["| method | particles | steps | wall [s] | floor probe / rho0 g (d - h) | top speed / sqrt(g d) | "
             "interior noise / rho0 g d | fluid past the walls | energy drift / (M g d) | check |", "|" + " --- |" * 10]
    for r in results:
        if r["outcome"] != "ran":
            lines.append(f"| {r['method']} | | | | {r['outcome']}: {r['detail']} | | | | | FAILED |")
            continue
        lines.append(f"| {r['method']} | {r['particles']} | {r['steps']} | {r['wall']:.0f} | {r['probe']:.4f} | "
                     f"{r['speed']:.4f} | {r['interior']:.4f} | {r['past']} | {r['drift']:+.2e} | "
                     f"{'ok' if r['ok'] else 'FAILED'} |")
    return lines, all(r.get("ok") for r in results)


# ---------------------------------------------------------------------------------------------------------------

A = 0.05715
TANK = (0.4572, 0.2286)


def violent_impact(job, root, short):
    method, kind, tutorial = job
    dx = A / 12
    if kind == "tallColumn":
        height = 3 * TANK[1]
        block = f"column {{ type box; min (0 0); max ({A} {6 * A}); }}"
        c0, end = 24 * np.sqrt(3), 0.2 if short else 0.4   # 16 sqrt(2 g H) for the column 3 x as tall
    else:
        height = TANK[1]   # closed: the splash would rise 5 m (v^2 / 2g) out of an open tank
        block = "jet { type box; min (0.25 0.08); max (0.35 0.12); U (10 0); }"
        c0, end = 100, 0.05 if short else 0.1
    layers = 3 if tutorial == "damBreakWall2D" else 2   # adami walls: 3 layers with the cubic spline
    case = make_case(
        root, f"{kind}-{method}-{tutorial}", method, tutorial,
        f"dimension 2;\ndx {dx:.12g};\nfluid {{ {block} }}\n"
        f"walls {{ tank {{ type box; min (0 0); max ({TANK[0]} {height}); layers {layers};"
        f"{' open (yMax);' if kind == 'tallColumn' else ''} }} }}\n",
        f"rho0 {RHO0};\ng (0 -{G});\nequationOfState {{ type tait; c0 {c0:.6g}; }}\n",
        f"endTime {end};\nwriteInterval {end / 20};\n")
    outcome, detail, text = run(case)
    if kind == "jet" and msphRun.time_names(case) and not np.allclose(fluid_fields(case, msphRun.time_names(case)[0])["u"], (10, 0)):
        outcome, detail = "FAILED", "the start time's U is not the block's U (10 0)"
    r = {"method": method, "kind": kind, "tutorial": tutorial, "c0": c0, "end": end, "outcome": outcome,
         "detail": detail}
    if outcome == "ran":
        r["steps"], r["particles"], r["wall"], _ = msphRun.end_line(text)
    if msphRun.time_names(case):
        r["past"] = max_past_walls(case, (0, 0), (TANK[0], np.inf if kind == "tallColumn" else height), dx)
        r["rho"] = max_density_error(case)
    # The wall tutorials' settings must hold; the paper's (damBreak2D's) may be caught, never crash.
    r["ok"] = (outcome == "ran" and r["past"] == 0) or (outcome == "caught" and tutorial == "damBreak2D")
    return r


def report_violent_impact(results):
    lines = ["| case | method | settings of | c0 [m/s] | end [s] | outcome | particles | steps | wall [s] | max abs(rho/rho0 - 1) | "
             "fluid past the walls (max over written times) | check |", "|" + " --- |" * 12]
    for r in results:
        lines.append(f"| {r['kind']} | {r['method']} | {r['tutorial']} | {r['c0']:.1f} | {r['end']} | {r['outcome']} {r['detail']} | "
                     f"{r.get('particles', '')} | {r.get('steps', '')} | {r.get('wall', float('nan')):.1f} | "
                     f"{r.get('rho', float('nan')):.3f} | {r.get('past', '')} | {'ok' if r['ok'] else 'FAILED'} |")
    return lines, all(r["ok"] for r in results)


# ---------------------------------------------------------------------------------------------------------------

CFLS = [0.1, 0.2, 0.3, 0.5, 0.7, 1.0]
C0S = [5, 10, 15, 22.6, 30]   # times sqrt(g H), H = 2a; 22.6 is the tutorial's 24 m/s


def stability_run(job, root, short):
    method, cfl, f = job
    c0 = f * np.sqrt(G * 2 * A)
    case = os.path.join(root, f"map-{method}-CFL{cfl}-c0{f}")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(PROJECT, "tutorials", "damBreak2D", method), case,
                    ignore=shutil.ignore_patterns("README.md", "*.png"))
    with open(os.path.join(case, "system", "msphSchemes"), "a") as fh:
        fh.write(f"CFL {cfl};\n")
    with open(os.path.join(case, "constant", "physicalProperties"), "a") as fh:
        fh.write(f"equationOfState {{ type tait; c0 {c0:.6g}; }}\n")
    with open(os.path.join(case, "system", "controlDict"), "a") as fh:
        fh.write("writeFormat binary;\nlogInterval 100000;\n")
    outcome, detail, text = run(case)
    r = {"method": method, "cfl": cfl, "c0": f, "outcome": outcome, "detail": detail}
    if msphRun.time_names(case):
        r["rho"] = max_density_error(case)
    if outcome == "ran":
        r["steps"], r["particles"], r["wall"], _ = msphRun.end_line(text)
        T, Z = front.read_front(case)
        r["N"] = front.statistics(T, Z, *front.read_experiment())[1]
        r["past"] = max_past_walls(case, (0, 0), TANK, A / 12)
    r["ok"] = outcome == "caught" or (outcome == "ran" and r["past"] == 0)
    shutil.rmtree(case)   # 120 runs: keep the table, not the runs
    return r


def report_stability_map(results):
    lines = ["| method | CFL | c0 / sqrt(g H) | outcome | max abs(rho/rho0 - 1) | front N | fluid past the walls | "
             "steps | wall [s] |", "|" + " --- |" * 9]
    for r in results:
        outcome = r["outcome"] + (": " + r["detail"] if r["detail"] else "")
        lines.append(f"| {r['method']} | {r['cfl']} | {r['c0']} | {outcome} | {r.get('rho', float('nan')):.3f} | "
                     f"{r.get('N', float('nan')):.3f} | {r.get('past', '')} | {r.get('steps', '')} | "
                     f"{r.get('wall', float('nan')):.1f} |")
    # The same as one grid per method: front N where the run ended, the time where it was caught.
    for method in dict.fromkeys(r["method"] for r in results):
        mine = [r for r in results if r["method"] == method]
        c0s = list(dict.fromkeys(r["c0"] for r in mine))
        lines += ["", f"{method}: front N, or the time the health check caught the run", "",
                  "| CFL | " + " | ".join(f"c0 = {f} sqrt(g H)" for f in c0s) + " |", "|" + " --- |" * (len(c0s) + 1)]
        for cfl in dict.fromkeys(r["cfl"] for r in mine):
            cells = []
            for f in c0s:
                r = next(r for r in mine if r["cfl"] == cfl and r["c0"] == f)
                t = re.search(r"t = (\S+) s", r["detail"])
                cells.append(f"{r['N']:.3f}" if r["outcome"] == "ran" else
                             f"caught {t.group(1)} s" if r["outcome"] == "caught" and t else r["outcome"])
            lines.append(f"| {cfl} | " + " | ".join(cells) + " |")
    return lines, all(r["ok"] for r in results)


# ---------------------------------------------------------------------------------------------------------------

def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("test", choices=["stillWater3D", "violentImpact", "stabilityMap"])
    ap.add_argument("--short", action="store_true", help="the default suite's version")
    ap.add_argument("--methods", default=None)
    ap.add_argument("--out", default=None, help="keep the runs and the table here (default: a temporary directory)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--extra", default="", help="stillWater3D: entries appended to each method's msphSchemes")
    ap.add_argument("--turbulence", default="", help="stillWater3D: the turbulenceProperties entries instead of the method's")
    ap.add_argument("--end", type=float, default=None, help="stillWater3D: the end time [s] (default 10, --short 0.5)")
    ap.add_argument("--settle", action="store_true", help="stillWater3D --short: settleParticles before each run (the full version always does)")
    a = ap.parse_args()
    if (a.extra or a.turbulence or a.end or a.settle) and a.test != "stillWater3D":
        ap.error("--extra, --turbulence, --end and --settle are for stillWater3D")
    methods = a.methods.split(",") if a.methods else (["SPH", "mSPH-T-K"] if a.short else METHODS)
    if a.test == "stillWater3D":
        jobs, report = methods, report_still_water_3d
        work = functools.partial(still_water_3d, extra=a.extra, turbulence=a.turbulence, end=a.end, settle=a.settle)
    elif a.test == "violentImpact":
        jobs = [(m, k, t) for k in ("tallColumn", "jet") for t in ("damBreakWall2D", "damBreak2D") for m in methods]
        work, report = violent_impact, report_violent_impact
    else:
        cfls, c0s = ([0.3, 1.0], [5, 22.6]) if a.short else (CFLS, C0S)
        jobs = [(m, cfl, f) for m in methods for cfl in cfls for f in c0s]
        work, report = stability_run, report_stability_map
    root = a.out or tempfile.mkdtemp(prefix="msphStress-")
    os.makedirs(root, exist_ok=True)
    with ThreadPoolExecutor(max_workers=a.jobs) as pool:
        results = list(pool.map(lambda j: work(j, root, a.short), jobs))
    lines, ok = report(results)
    text = "\n".join(lines) + "\n"
    print(text)
    with open(os.path.join(root, a.test + ".md"), "w") as f:
        f.write(text)
    if not a.out:
        shutil.rmtree(root)
    if not ok:
        print(f"stress.py {a.test}: a check FAILED (see the table)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
