#!/bin/bash
# A 2D dam break method tutorial at its own resolution (dx = a/12) to the end
# of the experiment: the run completes, values stay finite, no particle
# crosses a wall, fluid densities stay within 10% of rho0, the VTU series
# reads back with VTK's reader (point count and fields match the particle
# files), and the surge front's N against Martin & Moyce stays below 0.3 (a
# gross-error check; the paper reports 0.084 for standard SPH).
method=${1:-SPH}
. "$(dirname "$0")/caseFunctions.sh"
scratchCase "damBreak2D/$method"

./Allrun || fail "Allrun of damBreak2D/$method"
grep -q "^End:" log.msphFoam || fail "msphFoam did not reach endTime"
grep "^End:" log.msphFoam

$PYTHON "$MSPH_PROJECT_DIR/tests/cases/checkDamBreak.py" . || fail "unhealthy run"
$PYTHON "$MSPH_PROJECT_DIR/tests/cases/checkVTK.py" . || fail "VTU series does not match the particle files"

line=$($PYTHON "$MSPH_PROJECT_DIR/etc/postProcessing/damBreakFront.py" --no-plot .) || fail "damBreakFront.py"
echo "$line"
N=$(echo "$line" | sed -n 's/.*N = \([0-9.]*\).*/\1/p')
[ -n "$N" ] || fail "no N in: $line"
$PYTHON -c "import sys; sys.exit(0 if $N < 0.3 else 1)" || fail "front statistic N = $N >= 0.3"
echo "damBreak2D/$method: N = $N < 0.3"
