#!/bin/bash
# etc/postProcessing/compareExperiment.py: M, N, peak and impulse of known
# series, the peaks mode (--peaks) on two known pulses, an experiment's
# second column (--expColumn), a dry probe's nan as 0 (--dry), and a clear message
# (file, line) for an experimental file with bad columns, never a Python
# trace.
. "$(dirname "$0")/caseFunctions.sh"
scratch=$(mktemp -d "${TMPDIR:-/tmp}/msphCompare.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
cd "$scratch" || exit 1
tool="$PYTHON $MSPH_PROJECT_DIR/etc/postProcessing/compareExperiment.py"
$PYTHON - <<'PY'
import numpy as np
t = np.linspace(0, 2, 2001)
v = np.exp(-((t - 1) / 0.1) ** 2)                     # a pulse of height 1 at t = 1, integral sqrt(pi) 0.1
with open('exp.dat', 'w') as f:
    f.write('# experiment\n# t v\n')
    for a, b in zip(t, v): f.write(f'{a} {b}\n')
with open('sim', 'w') as f:                            # a probe file: time in half units, values doubled, column 1
    f.write('# Probe 0 (0 0)\n# Probe 1 (1 0)\n#        Probe  0  1\n#         Time\n')
    for a, b in zip(t, v): f.write(f'{a / 2} {0} {2 * 1.1 * b}\n')
with open('bad.dat', 'w') as f:
    f.write('# header\n0 1\n0.1 2\n0.2 x3\n')
with open('short.dat', 'w') as f:
    f.write('# header\n0 1\n0.1\n')
with open('twoPulses', 'w') as f:                      # pulses of 2 at t = 0.5 and 1 at t = 1.4
    f.write('# Probe 0 (0 0)\n#         Time\n')
    for a in t: f.write(f'{a} {2 * np.exp(-((a - 0.5) / 0.05) ** 2) + np.exp(-((a - 1.4) / 0.05) ** 2)}\n')
with open('exp2.dat', 'w') as f:                      # two value columns: a step, then the pulse
    f.write('# t step v\n')
    for a, b in zip(t, v): f.write(f'{a} {float(a > 1)} {b}\n')
with open('simDry', 'w') as f:                         # the pulse, nan where it is below 0.01 (a dry probe)
    f.write('# Probe 0 (0 0)\n#         Time\n')
    for a, b in zip(t, v): f.write(f'{a} {b if b > 0.01 else float("nan")}\n')
with open('peaks.dat', 'w') as f:
    f.write('# peaks\n#peak t p\n1 0.52 2.5\n2 1.4 0.8\n')
with open('peaksTwoColumns.dat', 'w') as f:
    f.write('# peaks\n0.52 2.5\n1.4 0.8\n')
PY
out=$($tool twoPulses peaks.dat --peaks --search 0.1) || fail "compareExperiment --peaks: $out"
echo "$out"
$PYTHON - "$out" <<'PY' || fail "wrong peaks: $out"
import re, sys
rows = re.findall(r'peak (\d) sim ([0-9.e+-]+) at ([0-9.]+), exp [0-9.]+ at [0-9.]+ \(error ([-+0-9.]+), time ([-+0-9.]+)\)', sys.argv[1])
assert len(rows) == 2, rows
(_, p1, t1, e1, d1), (_, p2, t2, e2, d2) = rows
assert abs(float(p1) - 2) < 1e-3 and abs(float(e1) + 0.2) < 1e-3 and abs(float(d1) + 0.02) < 1e-3, rows[0]
assert abs(float(p2) - 1) < 1e-3 and abs(float(e2) - 0.25) < 1e-3 and abs(float(d2)) < 1e-3, rows[1]
PY
out=$($tool sim exp.dat --column 1 --timeScale 2 --valueScale 2 --window 0.5:1.5) || fail "compareExperiment: $out"
echo "$out"
$PYTHON - "$out" <<'PY' || fail "wrong statistics: $out"
import re, sys
s = sys.argv[1]
M = float(re.search(r'M = ([0-9.]+)', s).group(1)); N = float(re.search(r'N = ([0-9.]+)', s).group(1))
err = float(re.search(r'peak sim .* \(error ([0-9.]+)\)  arrival', s).group(1))
ierr = float(re.search(r'impulse .* \(error ([0-9.]+)\)$', s).group(1))
assert abs(M - 1.1) < 1e-3 and abs(N - 0.1) < 1e-3 and abs(err - 0.1) < 1e-3 and abs(ierr - 0.1) < 2e-3, (M, N, err, ierr)
PY
# --expColumn picks the experiment's pulse; --dry 0 reads the probe's nan samples as 0 (N from the cut-off alone);
# without it they are left out and the first wet value is held before the pulse
dry=$($tool simDry exp2.dat --expColumn 1 --window 0:1.2 --dry 0) || fail "compareExperiment --dry: $dry"
wet=$($tool simDry exp2.dat --expColumn 1 --window 0:1.2) || fail "compareExperiment --expColumn: $wet"
echo "$dry"
$PYTHON - "$dry" "$wet" <<'PY' || fail "wrong --expColumn / --dry: $dry / $wet"
import re, sys
M, N = (float(x) for x in re.search(r'M = ([0-9.]+)  N = ([0-9.]+)', sys.argv[1]).groups())
N_wet = float(re.search(r'N = ([0-9.]+)', sys.argv[2]).group(1))
assert abs(M - 1) < 1e-3 and N < 0.005 and N_wet > 5 * N, (M, N, N_wet)  # measured 0.0030 and 0.025
PY
expectBad() {
    set +e
    $tool sim "$1" > out 2> err
    rc=$?
    set -e
    [ "$rc" = 1 ] || fail "$1: exit $rc, expected 1"
    head -n 1 err | grep -qF -- "$2" || fail "$1: first line '$(head -n 1 err)', expected '$2'"
    grep -q Traceback err && fail "$1: a Python trace"
    echo "ok: $1 -> $(head -n 1 err)"
}
set -e
expectBad bad.dat "compareExperiment: error: bad.dat:4: expected numbers, found '0.2 x3'"
expectBad short.dat "compareExperiment: error: short.dat:3: expected at least 2 columns (time value), found 1"
expectBad missing.dat "compareExperiment: error: missing.dat: no such file"
set +e
$tool twoPulses peaksTwoColumns.dat --peaks > out 2> err
rc=$?
set -e
[ "$rc" = 1 ] && head -n 1 err | grep -qF "compareExperiment: error: peaksTwoColumns.dat:2: expected at least 3 columns" &&
    ! grep -q Traceback err || fail "a peaks file with two columns: exit $rc, $(cat err)"
echo "ok: peaks file with two columns -> $(head -n 1 err)"
# a continued run: one directory per start time, joined in time order, the later start superseding
# what the run before it sampled after its restart (and the command line takes the quoted '*')
$PYTHON - <<'PY' || fail "joining the start times of a continued run"
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.environ["MSPH_PROJECT_DIR"], "etc", "postProcessing"))
import compareExperiment as ce
def write(path, t, v):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("# Probe 0 (0 0)\n#         Time\n")
        for a, b in zip(t, v): f.write(f"{a} {b}\n")
t1, t2 = np.arange(0, 1.0001, 0.1), np.arange(0.6, 2.0001, 0.1)   # stopped at 1.0, continued from 0.6
write("pp/probe/0/p", t1, t1)
write("pp/probe/0.6/p", t2, t2 + 10)
write("pp/probe/1.5/p", [1.5], [99])                              # a continuation with one sample
data = ce.read_columns("pp/probe/*/p")
t, v = data[:, 0], data[:, 1]
assert np.all(np.diff(t) > 0), t
assert np.allclose(v[t < 0.55], t[t < 0.55]) and np.allclose(v[(t > 0.55) & (t < 1.45)], t[(t > 0.55) & (t < 1.45)] + 10), data
assert v[-1] == 99 and t[-1] == 1.5, data
assert ce.read_columns("pp/probe/0/p").shape == (11, 2)          # one start time: that file alone
write("pq/probe/0/p", t1, t1)
os.makedirs("pq/probe/0.6")
with open("pq/probe/0.6/p", "w") as f: f.write("0.6 1 2\n0.7 1 2\n")
try:
    ce.read_columns("pq/probe/*/p")
    raise SystemExit("columns that differ between start times were accepted")
except ce.InputError as e:
    assert "pq/probe/0.6/p: 3 columns where pq/probe/0/p has 2" in str(e), e
PY
$PYTHON - <<'PY'
t = [i / 100 for i in range(201)]
with open("expRamp.dat", "w") as f:
    f.write("# t v\n")
    for a in t: f.write(f"{a} {a + 10}\n")
PY
out=$($tool 'pp/probe/*/p' expRamp.dat --window 0.6:1.4) || fail "compareExperiment on joined start times: $out"
echo "$out"
echo "$out" | grep -qE 'N = 0\.000' || fail "joined start times against the same series: $out"
echo "compareExperiment: all checks passed"
