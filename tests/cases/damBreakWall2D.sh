#!/bin/bash
# A Hu & Kashiwagi (2004) tutorial (method $1) at twice its spacing (dx = 10
# mm) through its own Allrun: the run completes, the peaks comparison runs,
# the first peak at point A comes within 0.075 s of the experiment's 0.35 s
# (measured +0.050 s with SPH, +0.008 s with SPH-T, +0.021 s with mSPH-T,
# +0.030 s with mSPH-T-K; the peak is searched within 0.1 s), the second
# peak is within a factor 2.5 of 1230 Pa (a gross-error bound: measured +3%,
# +30%, +76% and -5%), and no fluid particle ends past
# the first row of wall particles (the adami walls' backstop; 136 did with
# mSPH-T-K without it) nor left the domain (the tutorials let such a particle
# escape, so that one thrown over the open tank does not stop a run); where
# the lattice warning comes with the pair damping on, it says what the damping
# does.
. "$(dirname "$0")/caseFunctions.sh"
scratchCase "damBreakWall2D/$1"
echo "dx 0.01;" >> system/blockParticlesDict
./Allrun > log.Allrun 2>&1 || fail "Allrun of damBreakWall2D/$1: $(tail -n 5 log.Allrun)"
grep "^End:" log.msphFoam
# the lattice warning of a turbulence-resolving method says what its pair damping does to the motion
if grep -q "rearranges and moves" log.msphFoam && grep -q "^pairDamping *{ *alpha *0*[.0-9]*[1-9]" system/msphSchemes; then
    grep -q "pairDamping (on in this case) damps the rearrangement in part" log.msphFoam ||
        fail "damBreakWall2D/$1: the lattice warning does not mention the case's pair damping"
fi
cat log.compareExperiment
$PYTHON - "$MSPH_PROJECT_DIR/etc/postProcessing" <<'PY' || fail "damBreakWall2D/$1 figures out of bounds"
import re, sys
sys.path.insert(0, sys.argv[1])
import msphRun
text = open('log.compareExperiment').read()
peaks = re.findall(r'peak (\d) sim [0-9.e+]+ at [0-9.]+, exp [0-9.]+ at [0-9.]+ \(error ([-+0-9.]+), time ([-+0-9.]+)\)', text)
assert len(peaks) == 2, text
t1, e2 = float(peaks[0][2]), float(peaks[1][1])
last = msphRun.latest_time('.')
past = msphRun.fluid_past_walls('.', last, (0, 0), (1.18, float('inf')), 0.01)
escaped = msphRun.escaped(open('log.msphFoam').read())  # thrown out of the open tank (leaving escape)
print(f'first peak {t1:+.4f} s from the experiment, second peak error {e2:+.2f}, fluid past the walls at {last} s: {past}, escaped: {escaped}')
assert abs(t1) < 0.075 and abs(e2) < 1.5 and past == 0 and escaped == 0
PY
echo "damBreakWall2D/$1: within bounds"
