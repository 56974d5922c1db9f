"""Running mSPH cases from a comparison script, and reading what they write.

env(project, threads): the environment with the installed applications on PATH.
run(case, app, environment): runs APP -case CASE into CASE/log.APP; (ok, log text).
run_status(case, app, environment, timeout): the same, (exit status or None past the timeout, log text).
end_line(text): (steps, particles, wall time, particle-steps/s) of msphFoam's End line, or None.
read_field(path): a particle field file, ascii or binary (OpenFOAM layout), as a numpy array.
time_names(case) / latest_time(case): the case's time directories in time order / the latest one.
fluid_positions(case, time): the fluid particles' positions at a written time.
fluid_past_walls(case, time, lower, upper, dx): fluid particles beyond the first row of wall particles.
fluid_inside_solid(case, time, lower, upper, dx): fluid particles beyond the first row inside a solid box.
write_results(path, error_name, rows) / read_results(path): a comparison's cost and error per run (csv).
"""
import os
import re
import subprocess

import numpy as np


def env(project, threads=None):
    e = dict(os.environ)
    e["MSPH_PROJECT_DIR"] = project
    if threads is not None:
        e["OMP_NUM_THREADS"] = str(threads)
    platform = os.path.join(project, "platforms", e.get("MSPH_OPTIONS", "linux64GccDPOpt"))
    e["PATH"] = os.path.join(platform, "bin") + os.pathsep + e["PATH"]
    return e


def run(case, app, environment):
    rc, text = run_status(case, app, environment)
    return rc == 0, text


def run_status(case, app, environment, timeout=None):
    """Runs APP -case CASE into CASE/log.APP: (exit status, log text); None for the status past `timeout` s."""
    log_path = os.path.join(case, "log." + app)
    try:
        with open(log_path, "w") as log:
            rc = subprocess.run([app, "-case", case], stdout=log, stderr=subprocess.STDOUT, env=environment,
                                timeout=timeout).returncode
    except subprocess.TimeoutExpired:
        rc = None
    return rc, open(log_path).read()


def ensemble_cfl(member):
    """The CFL number of ensemble member i: the tutorials' 0.3, lowered by 2% per member (one run of an
    impact is one sample: its peaks move with round-off)."""
    return 0.3 * (1 - 0.02 * member)


def run_case(case, environment):
    """blockParticles, then msphFoam, on CASE: None where both ran, else the failure's message
    (the text after 'error: ' in the log, or 'failed')."""
    ok, text = run(case, "blockParticles", environment)
    ok, text = run(case, "msphFoam", environment) if ok else (False, text)
    if ok:
        return None
    m = re.search(r"error: (.*)", text)
    return m.group(1) if m else "failed"


def end_line(text):
    m = re.search(r"^End: (\d+) steps, (\d+) particles, wall time ([0-9.]+) s, ([0-9.e+]+) particle-steps/s", text, re.M)
    return (int(m.group(1)), int(m.group(2)), float(m.group(3)), float(m.group(4))) if m else None


def escaped(text):
    """Fluid particles the run removed outside its domain (`domain { leaving escape; }`), from the End line."""
    m = re.search(r"^End: .*?, (\d+) fluid particles escaped the domain", text, re.M)
    return int(m.group(1)) if m else 0


def smoothing_length(text):
    """The run's smoothing length h [m], from msphFoam's "Particles:" line in its log."""
    return float(re.search(r", h = ([0-9.e+-]+) m,", text).group(1))


_COMPONENTS = {b"scalarField": 1, b"labelField": 1, b"vector2DField": 2, b"vectorField": 3}


def read_field(path):
    """Values of a field file: n rows of its components (binary: doubles, labels as int64)."""
    data = open(path, "rb").read()
    header_end = data.index(b"}") + 1
    header = data[:header_end]
    cls = re.search(rb"class\s+(\w+);", header).group(1)
    comps = _COMPONENTS[cls]
    m = re.compile(rb"\s*(\d+)\s*\(").match(data, header_end)
    n, start = int(m.group(1)), m.end()
    if re.search(rb"format\s+binary;", header):
        dtype = "<i8" if cls == b"labelField" else "<f8"
        values = np.frombuffer(data[start:start + 8 * n * comps], dtype=dtype)
    else:
        text = data[start:].decode().replace("(", " ").replace(")", " ")
        values = np.array(text.split()[:n * comps], dtype=float)
    return values.reshape(n, comps) if comps > 1 else values


def time_names(case):
    """The names of the case's time directories, in time order."""
    return sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", d) and os.path.isdir(os.path.join(case, d))),
                  key=float)


def latest_time(case):
    return time_names(case)[-1]


def fluid_positions(case, time):
    """The positions of the fluid particles at `time`."""
    particles = os.path.join(case, time, "particles")
    x = read_field(os.path.join(particles, "positions"))
    return x[read_field(os.path.join(particles, "type")) == 0]


def fluid_past_walls(case, time, lower, upper, dx):
    """Fluid particles at `time` farther than dx/2 (the first row of wall particles) outside the wall faces
    lower <= x <= upper (per component; inf for an open side): fluid that crossed a wall."""
    x = fluid_positions(case, time)
    return int(np.sum(np.any((x < np.asarray(lower) - dx / 2) | (x > np.asarray(upper) + dx / 2), axis=1)))


def fluid_inside_solid(case, time, lower, upper, dx):
    """Fluid particles at `time` more than dx/2 (the first row of its boundary particles) inside the solid box
    lower <= x <= upper: fluid that entered an obstacle."""
    x = fluid_positions(case, time)
    return int(np.sum(np.all((x > np.asarray(lower) + dx / 2) & (x < np.asarray(upper) - dx / 2), axis=1)))


RESULT_COLUMNS = ["method", "dx", "steps", "particles", "wall_s", "error"]


def append_schemes(case, text, origin):
    """Appends entries to the case's system/msphSchemes (the last entry of a keyword wins), marked with their origin."""
    if text:
        with open(os.path.join(case, "system", "msphSchemes"), "a") as f:
            f.write(f"\n// {origin}\n{text}\n")


def write_results(path, error_name, rows):
    """rows: (method, dx, steps, particles, wall time [s], error); the error's name goes in a comment line."""
    with open(path, "w") as f:
        f.write(f"# error: {error_name}\n" + ",".join(RESULT_COLUMNS) + "\n")
        for method, dx, steps, particles, wall, error in rows:
            f.write(f"{method},{dx:.9g},{steps},{particles},{wall:.3f},{error:.6g}\n")


def read_results(path):
    """(error name, list of dicts with RESULT_COLUMNS) of a file write_results wrote."""
    lines = open(path).read().splitlines()
    name = lines[0].split(":", 1)[1].strip()
    rows = []
    for line in lines[2:]:
        v = line.split(",")
        rows.append({"method": v[0], "dx": float(v[1]), "steps": int(v[2]), "particles": int(v[3]),
                     "wall_s": float(v[4]), "error": float(v[5])})
    return name, rows
