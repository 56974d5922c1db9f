#!/usr/bin/python3
"""mSPH and PySPH side by side on PySPH's own dam-break examples.

PySPH (Debian's python3-pysph, 1.0b1) runs its dam_break_2d and dam_break_3d
examples for a fixed number of steps without output; mSPH runs the same
geometry, dx, kernel (Wendland C2), h/dx (1.3), speed of sound and artificial
viscosity (cases in tests/bench/peer/) for about as many steps. PySPH's time is
its own "Run took" (code generation and particle creation left out); mSPH's the
wall time of its End line (setup left out). Per case and thread count this
prints

  <case> threads <n> msph <s per particle per RHS> pysph <...> ratio <r>
  <case> threads <n> msph <s per particle per step> pysph <...> ratio <r>

where a right-hand side (RHS) is one evaluation of the rates: PySPH's 2D example
integrates with PEC (one per step), its 3D example with EPEC (two), mSPH's
predictor-corrector takes two. Particles are all particles, fluid and boundary,
in both codes (both evaluate continuity for boundary particles).

Usage: peerPySPH.py [--steps2D N] [--steps3D N] [--threads 1,2] [--cases 2D,3D] [--out DIR]
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "etc", "postProcessing"))
import msphRun  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PROJECT = os.environ.get("MSPH_PROJECT_DIR", os.path.dirname(os.path.dirname(HERE)))

# Per case: PySPH's example module, its right-hand sides per step, and the
# quantities mSPH's case needs to turn a step count into an end time (the
# first step's dt = CFL h / c0, the fluid at rest).
CASES = {
    "2D": dict(module="pysph.examples.dam_break_2d", rhs=1, dx=0.03, c0=62.642),
    "3D": dict(module="pysph.examples.dam_break_3d", rhs=2, dx=0.02, c0=32.85),
}
MSPH_RHS = 2  # predictorCorrector
HDX, CFL = 1.3, 0.3


def cpu_model():
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return "unknown cpu"


def load():
    return os.getloadavg()[0]


def run_pysph(case, steps, threads, work):
    cmd = ["/usr/bin/python3", "-m", CASES[case]["module"], "--max-steps", str(steps), "--disable-output"]
    if threads > 1:
        cmd.append("--openmp")
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    out = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit("peerPySPH: PySPH failed (%s):\n%s" % (" ".join(cmd), (out.stdout + out.stderr)[-2000:]))
    total = re.search(r"Total:\s*(\d+)", out.stdout)
    took = re.search(r"Run took:\s*([0-9.eE+-]+)\s*secs", out.stdout)
    if not total or not took:
        sys.exit("peerPySPH: no particle count or 'Run took' in PySPH's output:\n" + out.stdout[-2000:])
    return int(total.group(1)), steps, float(took.group(1))


def run_msph(case, steps, threads, work):
    run = os.path.join(work, "msph" + case)
    shutil.copytree(os.path.join(HERE, "peer", "damBreak" + case), run)
    p = CASES[case]
    dt0 = CFL * HDX * p["dx"] / p["c0"]
    with open(os.path.join(run, "system", "controlDict"), "a") as f:
        f.write("endTime %.9g;\n" % (steps * dt0))
    env = msphRun.env(PROJECT, threads)
    for app in ("blockParticles", "msphFoam"):
        ok, log = msphRun.run(run, app, env)
        if not ok:
            sys.exit("peerPySPH: %s failed on %s:\n%s" % (app, run, log[-2000:]))
    steps_m, particles, wall, _ = msphRun.end_line(log)
    shutil.rmtree(run)
    return particles, steps_m, wall


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps2D", type=int, default=3000)
    ap.add_argument("--steps3D", type=int, default=30)
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--cases", default="2D,3D")
    ap.add_argument("--out", default=None, help="also write the table to DIR/peer.txt")
    a = ap.parse_args()
    try:
        import pysph  # noqa: F401
    except ImportError:
        sys.exit("peerPySPH: PySPH is not installed: apt-get install python3-pysph (Debian)")
    lines = ["# mSPH against PySPH %s, %d cores: %s" % (pysph.__version__, os.cpu_count(), cpu_model())]
    print(lines[0], flush=True)
    with tempfile.TemporaryDirectory() as work:
        for case in a.cases.split(","):
            steps = a.steps2D if case == "2D" else a.steps3D
            for threads in (int(t) for t in a.threads.split(",")):
                l0 = load()
                n_p, s_p, t_p = run_pysph(case, steps, threads, work)
                n_m, s_m, t_m = run_msph(case, steps, threads, work)
                rhs_m = t_m / (n_m * s_m * MSPH_RHS)
                rhs_p = t_p / (n_p * s_p * CASES[case]["rhs"])
                step_m, step_p = t_m / (n_m * s_m), t_p / (n_p * s_p)
                detail = ("# %s threads %d: mSPH %d particles %d steps %.2f s; PySPH %d particles %d steps %.2f s;"
                          " load %.1f -> %.1f" % (case, threads, n_m, s_m, t_m, n_p, s_p, t_p, l0, load()))
                for line in (detail,
                             "damBreak%s threads %d msph %.3e pysph %.3e ratio %.2f  (s per particle per RHS)"
                             % (case, threads, rhs_m, rhs_p, rhs_p / rhs_m),
                             "damBreak%s threads %d msph %.3e pysph %.3e ratio %.2f  (s per particle per step)"
                             % (case, threads, step_m, step_p, step_p / step_m)):
                    print(line, flush=True)
                    lines.append(line)
    if a.out:
        os.makedirs(a.out, exist_ok=True)
        with open(os.path.join(a.out, "peer.txt"), "w") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
