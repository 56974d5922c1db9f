#!/bin/bash
# Graceful stop: SIGUSR1 writes the state now and the run goes on; SIGTERM
# (as SIGINT) writes the state after the step, says so and exits 0; the run
# then continues from that time with startFrom latestTime. No temporary
# directory is left behind. Adding stopAt writeNow to system/controlDict while
# the run goes on stops it the same way (re-read as OpenFOAM's runTimeModifiable).
. "$(dirname "$0")/caseFunctions.sh"
scratchCase damBreak2D/SPH
echo "dx 0.00238125;" >> system/blockParticlesDict   # a/24: a few seconds per 0.1 s
echo "endTime 5;" >> system/controlDict
blockParticles > log.blockParticles || fail "blockParticles"

msphFoam > log.msphFoam 2>&1 &
pid=$!
waitFor() {  # waitFor PATTERN: until the log has it (60 s at most)
    for _ in $(seq 600); do grep -q "$1" log.msphFoam && return 0; kill -0 $pid 2>/dev/null || break; sleep 0.1; done
    kill $pid 2>/dev/null; fail "no '$1' in the log: $(tail -n 3 log.msphFoam)"
}
waitFor "Writing time 0.05"
kill -USR1 $pid
waitFor "Writing time 0.05[0-9]"     # a time just after 0.05, not a write time
kill -0 $pid || fail "SIGUSR1 stopped the run"
now=$(sed -n 's/^Writing time \(0.05[0-9][0-9]*\)$/\1/p' log.msphFoam | head -n1)
[ -f "$now/particles/rho" ] || fail "SIGUSR1: no complete time directory $now"
kill -TERM $pid
wait $pid
rc=$?
[ $rc = 0 ] || fail "SIGTERM: exit code $rc, expected 0: $(tail -n 3 log.msphFoam)"
grep -q "^Stopped by signal SIGTERM" log.msphFoam || fail "SIGTERM: no 'Stopped by signal' line"
stopped=$(sed -n 's/^Stopped by signal SIGTERM at t = \([^ ]*\) s.*/\1/p' log.msphFoam)
latest=$(ls -d [0-9]* | sort -g | tail -n1)
[ -f "$latest/particles/rho" ] || fail "SIGTERM: the latest time $latest is incomplete"
ls -a | grep -q "writing" && fail "a temporary directory was left behind: $(ls -a | grep writing)"
echo "ok: SIGUSR1 wrote $now and the run went on; SIGTERM stopped it at t = $stopped with $latest written, exit 0"

# continue from the stop for a short while
sed -i 's/^endTime 5;/endTime 0.15;/' system/controlDict
echo "startFrom latestTime;" >> system/controlDict
msphFoam > log.continued 2>&1 || fail "continuing from $latest: $(tail -n 3 log.continued)"
grep -q "Starting time loop at t = $latest " log.continued || fail "did not continue from $latest: $(grep Starting log.continued)"
[ -f 0.15/particles/rho ] || fail "the continued run did not reach 0.15"
echo "ok: continued from $latest to 0.15"

# runTimeModifiable: stopAt writeNow written into controlDict while the run goes on
sed -i '/^startFrom/d; s/^endTime 0.15;/endTime 5;/' system/controlDict
msphFoam > log.modified 2>&1 &
pid=$!
for _ in $(seq 600); do grep -q "^Writing time 0.2$" log.modified && break; kill -0 $pid 2>/dev/null || break; sleep 0.1; done
grep -q "^Writing time 0.2$" log.modified || { kill $pid; fail "the run from 0.15 did not reach 0.2: $(tail -n 3 log.modified)"; }
echo "stopAt writeNow;" >> system/controlDict
wait $pid
rc=$?
[ $rc = 0 ] || fail "stopAt writeNow: exit code $rc: $(tail -n 3 log.modified)"
grep -q "^Re-read .*controlDict" log.modified || fail "stopAt writeNow: controlDict was not re-read"
grep -q "^Stopped by stopAt writeNow" log.modified || fail "stopAt writeNow: no 'Stopped by stopAt' line: $(tail -n 3 log.modified)"
last=$(ls -d [0-9]* | sort -g | tail -n1)
[ -f "$last/particles/rho" ] || fail "stopAt writeNow: the latest time $last is incomplete"
echo "ok: stopAt writeNow, added while running, stopped the run at $last with exit 0"
