#!/bin/bash
# etc/postProcessing/compareExperiment.py: M, N, peak and impulse of known
# series, and a clear message (file, line) for an experimental file with bad
# columns, never a Python trace.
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
echo "compareExperiment: all checks passed"
