#!/bin/bash
# The finding behind the mSPH-T-K tutorial's momentumGradient and fallback
# threshold: with the completeness-corrected gradient, the paper's consistent
# pressure force (Eq. 21), and Bonet & Lok's conservative one and the
# tutorial's stabilised one with the fallback threshold 1e-3 of NUMERICS.md,
# blow up in the 2D dam break at dx = a/12. The solver must then stop with its diagnosis and the last good
# state written. If one of these starts to pass, the tutorial's settings and
# the README must be revisited. With the threshold 1e-3 the particle that fails
# is one the correction took with a lopsided neighbourhood (a few neighbours on
# one side; its gradient several times the lattice's), and the diagnosis says so.
. "$(dirname "$0")/caseFunctions.sh"
scratchCase damBreak2D/mSPH-T-K
blockParticles > log.blockParticles || fail "blockParticles"
pristine="$scratch/pristine"
cp -r . "$pristine"

# expectBlowUp WHAT PATTERN LINES...: the diagnosis must also match the grep pattern PATTERN
expectBlowUp() {
    what=$1
    pattern=$2
    rm -rf "$scratch/case" && cp -r "$pristine" "$scratch/case" && cd "$scratch/case" || exit 1
    shift 2
    for line in "$@"; do echo "$line" >> system/msphSchemes; done
    set +e
    timeout 300 msphFoam > log.msphFoam 2>&1
    rc=$?
    set -e
    [ "$rc" = 0 ] && fail "$what: ran to the end: revisit the tutorial's settings"
    [ "$rc" = 2 ] || fail "$what: exit status $rc, expected 2 (blow-up)"
    grep -q "density out of range\|out of the domain\|non-finite value\|collapsing time step" log.msphFoam ||
        fail "$what: stopped without the expected diagnosis: $(tail -n 3 log.msphFoam)"
    grep -m1 'error:' log.msphFoam | grep -q "$pattern" ||
        fail "$what: the diagnosis does not say '$pattern': $(grep -m1 'error:' log.msphFoam)"
    last=$(sed -n 's/.*The last good state was written to \(.*\)$/\1/p' log.msphFoam)
    [ -n "$last" ] && [ -f "$last/particles/rho" ] || fail "$what: no last good state written"
    echo "ok: $what blows up: $(grep -m1 'error:' log.msphFoam | cut -c1-140)"
}

lopsided="reciprocal condition number [0-9.e-]* over [0-9]* neighbours (corrected): a neighbourhood this lopsided"
# the start warns of a threshold that low, and only then
warned() { grep -q "^Warning: completenessCoeffs { minReciprocalCondition" log.msphFoam; }
expectBlowUp "consistent form, threshold 0.1" "reciprocal condition number" "momentumGradient consistent;"
warned && fail "threshold 0.1: warned of a low threshold"
expectBlowUp "conservative form, threshold 1e-3" "$lopsided" "momentumGradient conservative;" "completenessCoeffs { minReciprocalCondition 1e-3; }"
warned || fail "threshold 1e-3: no warning at the start"
expectBlowUp "stabilised form (the tutorial's), threshold 1e-3" "$lopsided" "completenessCoeffs { minReciprocalCondition 1e-3; }"
warned || fail "threshold 1e-3: no warning at the start"
