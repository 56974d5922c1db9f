#!/bin/bash
# The Kleefsman et al. (2005) tutorial (3D, a solid box on the floor) at its
# own dx = 0.04 m to t = 0.7 s, past the first impact on the box: the solid
# box is there (4 x 10 x 4 boundary particles inside its faces at t = 0), no
# fluid enters it, and the figures stay within gross-error bounds: the first
# impact at P1 arrives within 0.08 s of the experiment's (measured: 0.032 s
# late), the water height in the reservoir (H4) with N < 0.1 and 0.5 m from
# the dam (H3) with N < 0.5 over [0, 0.7] s (measured 0.031 and 0.35: H3
# reads 20-35% above the experiment from 0.3 s); the tutorial's blocks are
# whole numbers of dx, and a block that is not gets blockParticles' warning.
. "$(dirname "$0")/caseFunctions.sh"
# kleefsman3D.sh full OUTDIR: the tutorial's whole run, its figures and plot copied to OUTDIR.
scratchCase kleefsman3D
if [ "${1:-}" = full ]; then
    ./Allrun > log.Allrun 2>&1 || fail "Allrun of kleefsman3D: $(tail -n 5 log.Allrun)"
    grep "^End:" log.msphFoam
    cat log.compareKleefsman
    mkdir -p "$2" && cp log.compareKleefsman kleefsman.png "$2/"
    exit 0
fi
sed -i "s/^endTime .*/endTime 0.71;/" system/controlDict
runApplication() { "$@" > "log.$1" 2>&1 || fail "$1: $(tail -n 5 "log.$1")"; }
runApplication blockParticles
grep -q "^Warning" log.blockParticles && fail "the tutorial's blocks are whole numbers of dx: $(grep ^Warning log.blockParticles)"
# the experiment's 0.55 m column is not: blockParticles says what its rows fill
mkdir -p "$scratch/offGrid" && cp -r system constant "$scratch/offGrid/"
sed -i 's/max (3.22 1 0.56)/max (3.22 1 0.55)/' "$scratch/offGrid/system/blockParticlesDict"
blockParticles -case "$scratch/offGrid" > "$scratch/offGrid/log" 2>&1 || fail "blockParticles, 0.55 m column"
grep -q "Warning: fluid block 'column' is 0.55 m along z, not a whole number of dx = 0.04 m: its 13 rows fill 0.52 m (5.5% less)" \
    "$scratch/offGrid/log" || fail "no warning for a block of 13.75 rows: $(cat "$scratch/offGrid/log")"
runApplication msphFoam
grep "^End:" log.msphFoam
$PYTHON - <<'PY' || fail "kleefsman3D figures out of bounds"
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.environ["MSPH_PROJECT_DIR"], "etc", "postProcessing"))
import compareExperiment as ce
import msphRun
lo, hi, dx = (0.6635, 0.2955, 0.0), (0.8245, 0.6985, 0.161), 0.04
x = msphRun.read_field("0/particles/positions")
wall = msphRun.read_field("0/particles/type") != 0
inBox = np.all((x > np.asarray(lo)) & (x < np.asarray(hi)), axis=1)
solid = int(np.sum(wall & inBox))
entered = msphRun.fluid_inside_solid(".", msphRun.latest_time("."), lo, hi, dx)
data = os.path.join(os.environ["MSPH_PROJECT_DIR"], "etc", "validation", "kleefsman2005")
p1 = ce.compare("postProcessing/front/0/p", os.path.join(data, "pressure.dat"), 0, 1, 1, (0, 0.7), (0.3, 0.7),
                0.05 * np.sqrt(0.55 / 9.81), 0, 0.0)
arrival = p1["arrivalSim"] - p1["arrivalExp"]
N = [ce.compare("postProcessing/levels/0/height", os.path.join(data, "height.dat"), i, 1, 1, (0, 0.7), None, 0, i)["N"]
     for i in (2, 3)]
print(f"solid box: {solid} boundary particles; fluid inside it at the end: {entered}; "
      f"P1 arrival {arrival:+.3f} s; H3 N = {N[0]:.3f}, H4 N = {N[1]:.3f}")
assert solid == 4 * 10 * 4 and entered == 0 and abs(arrival) < 0.08 and N[0] < 0.5 and N[1] < 0.1
PY
echo "kleefsman3D: within bounds"
