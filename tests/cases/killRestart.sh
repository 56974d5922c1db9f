#!/bin/bash
# Nothing lost to kill -9: a run writing every 2 ms (binary) is killed with
# SIGKILL at 20 random moments, each time continued with startFrom
# latestTime. After every kill each numeric time directory must be complete
# (every field present, of the right length, its checksum right), the next
# run must start from the latest one, and it removes the hidden half-written
# directory a kill during a write leaves (one is planted before the last
# run, as kills rarely land in a write). The last run goes on for 0.02 s to
# its end.
. "$(dirname "$0")/caseFunctions.sh"
scratchCase damBreak2D/SPH
echo "dx 0.00238125;" >> system/blockParticlesDict     # a/24: about 50 steps per 0.01 s
# endTime 5: no kill may come after the run's end (20 kills are a few seconds of running)
printf 'endTime 5;\nwriteInterval 0.002;\nwriteFormat binary;\nstartFrom latestTime;\n' >> system/controlDict
blockParticles > log.blockParticles || fail "blockParticles"

check='
import os, re, sys
sys.path.insert(0, os.path.join(os.environ["MSPH_PROJECT_DIR"], "etc", "postProcessing"))
import msphRun
n = None
for d in sorted((d for d in os.listdir(".") if re.fullmatch(r"[0-9.e+-]+", d)), key=float):
    for f in ("positions", "U", "rho", "mass", "type", "id"):
        path = os.path.join(d, "particles", f)
        if not os.path.exists(path): sys.exit(f"{d}: no particles/{f}: a partial time directory")
        k = len(msphRun.read_field(path))
        n = n or k
        if k != n: sys.exit(f"{path}: {k} values, {n} in the others")
    if not os.path.exists(os.path.join(d, "uniform", "time")): sys.exit(f"{d}: no uniform/time")
'
midWrite=0
for kill in $(seq 20); do
    latest=$(ls -d [0-9]* | sort -g | tail -n 1)
    msphFoam > log.run$kill 2>&1 &
    pid=$!
    sleep "0.$(printf '%02d' $((RANDOM % 40 + 10)))"     # 0.10 to 0.49 s
    kill -9 $pid 2>/dev/null
    wait $pid 2>/dev/null
    # (a run killed before its time loop printed nothing to check)
    if grep -q "^Starting time loop" log.run$kill; then
        grep -q "^Starting time loop at t = $latest s" log.run$kill ||
            fail "kill $kill: the run did not start from the latest time $latest: $(grep '^Starting' log.run$kill)"
    fi
    grep -q "error" log.run$kill && fail "kill $kill: $(grep -m1 error log.run$kill)"
    ls -A | grep -q '\.writing$' && midWrite=$((midWrite + 1))
    $PYTHON -c "$check" || fail "after kill $kill"
done
# What a kill during a write leaves (a hidden directory, renamed only when
# complete): the next run removes it and says so.
mkdir -p .0.5.writing/particles && touch .0.5.writing/particles/positions
end=$($PYTHON -c "print($(ls -d [0-9]* | sort -g | tail -n 1) + 0.02)")
echo "endTime $end;" >> system/controlDict
msphFoam > log.final 2>&1 || fail "the run after 20 kills: $(tail -n 2 log.final)"
grep -q "^Removed .0.5.writing: a write that an earlier run did not finish" log.final ||
    fail "the run did not report removing .0.5.writing"
grep -q "^End:" log.final || fail "the run after 20 kills did not reach the end"
ls -A | grep -q '\.writing$' && fail "a half-written directory is left after the final run"
$PYTHON -c "$check" || fail "after the final run"
echo "ok: 20 kill -9 ($midWrite during a write), every time directory complete, the run continued to $(ls -d [0-9]* | sort -g | tail -n 1) s"
