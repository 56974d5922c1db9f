#!/bin/bash
# The Lobovsky et al. (2014) tutorial at twice its spacing (dx = H/30) to the
# end of the measured series: the run completes, probeSample-free comparison
# runs, and its figures stay within gross-error bounds: the first impact's
# impulse at sensor 1 within 50% of the experiment's, its arrival within 0.15
# in t sqrt(g/H), and the water level at H1 (inside the column) with N < 0.1.
. "$(dirname "$0")/caseFunctions.sh"
scratchCase lobovsky2D
echo "dx 0.01;" >> system/blockParticlesDict
./Allrun > log.Allrun 2>&1 || fail "Allrun of lobovsky2D: $(tail -n 5 log.Allrun)"
grep "^End:" log.msphFoam
cat log.compareLobovsky
$PYTHON - <<'PY' || fail "lobovsky2D figures out of bounds"
import re
text = open('log.compareLobovsky').read()
s1 = re.search(r'sensor 1: .*arrival ([-+0-9.]+); .*impulse [0-9.]+ \(exp [0-9.]+, error (\d+)%\)', text)
h1 = re.search(r'level H1: M = [0-9.]+ N = ([0-9.]+)', text)
assert s1 and h1, text
arrival, impulse, N = float(s1.group(1)), float(s1.group(2)) / 100, float(h1.group(1))
print(f'sensor 1: arrival {arrival:+.3f}, impulse error {impulse:.0%}; H1: N = {N:.3f}')
assert abs(arrival) < 0.15 and impulse < 0.5 and N < 0.1
PY
echo "lobovsky2D: within bounds"
