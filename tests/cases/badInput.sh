#!/bin/bash
# Bad input gets a clear message whose first line names file, line and key
# (an unknown type name then lists the valid ones), and a non-zero exit:
# never a crash, never a hang. Each check breaks a fresh copy of the tutorial.
. "$(dirname "$0")/caseFunctions.sh"
scratchCase damBreak2D/SPH
pristine="$scratch/pristine"
cp -r . "$pristine"
checks=0

# expectError "what" "first-line substring" "later-line substring or ''" app [args]
# The exit status must be $status (1, an input error, unless set).
expectError() {
    what=$1 first=$2 later=$3
    shift 3
    set +e
    timeout 60 "$@" > "$scratch/stdout" 2> "$scratch/stderr"
    rc=$?
    set -e
    [ "$rc" = 124 ] && fail "$what: $1 hung"
    [ "$rc" -ge 128 ] && fail "$what: $1 crashed (exit $rc)"
    [ "$rc" = "${status:-1}" ] || fail "$what: $1 exited $rc, expected ${status:-1}"
    head -n 1 "$scratch/stderr" | grep -qF -- "$first" ||
        fail "$what: first line of stderr is '$(head -n 1 "$scratch/stderr")', expected '$first'"
    if [ -n "$later" ]; then grep -qF -- "$later" "$scratch/stderr" || fail "$what: no '$later' in: $(cat "$scratch/stderr")"; fi
    echo "ok: $what -> $(head -n 1 "$scratch/stderr")"
    checks=$((checks + 1))
}

# fresh: restore the pristine case (and its 0/ from blockParticles).
fresh() {
    cd "$scratch" && rm -rf case && cp -r "$pristine" case && cd case || exit 1
}

set -e
blockParticles > /dev/null || fail "blockParticles on the pristine tutorial"
rm -rf "$pristine" && cp -r . "$pristine"

fresh
sed -i 's/^kernel            cubicSpline;/kernel            cubicSpline/' system/msphSchemes
expectError "missing ;" "system/msphSchemes:9: kernel: missing ';' at the end of line 9" "" msphFoam

fresh
sed -i 's/^CFL /CFLnumber /' system/msphSchemes
expectError "unknown keyword" "system/msphSchemes:16: CFLnumber: unknown keyword 'CFLnumber'" "Valid keywords are:" msphFoam

fresh
sed -i 's/^kernel            cubicSpline;/kernel            cubicSplin;/' system/msphSchemes
expectError "unknown kernel" "system/msphSchemes:9: kernel: unknown kernel 'cubicSplin'; did you mean 'cubicSpline'?" \
    "Valid kernels are: cubicSpline quinticSpline wendlandC2" msphFoam

fresh
sed -i 's/^model             artificial;/model             artificialViscosity;/' constant/turbulenceProperties
expectError "unknown viscosity model" "constant/turbulenceProperties:9: model: unknown viscosity model 'artificialViscosity'" \
    "Valid viscosity models are: artificial" msphFoam

fresh
echo "front { type surgeFrontier; }" >> system/probesDict
expectError "unknown function object" "system/probesDict:13: type: unknown function object 'surgeFrontier'" \
    "Valid function objects are: energy gauges hydrostaticDeviation probes surgeFront" msphFoam

fresh
echo "levels { type gauges; gaugeLocations ((0.1 0)); method wire; }" >> system/probesDict
expectError "unknown gauge method" "system/probesDict:13: method: unknown gauge method 'wire'" \
    "Valid methods are: highest integral" msphFoam

fresh
echo "walls { tank { layout zigzag; } }" >> system/blockParticlesDict  # merges into the shared walls
expectError "unknown wall layout" "system/blockParticlesDict:13: layout: unknown layout 'zigzag'" \
    "Valid layouts are: lattice staggered" blockParticles

fresh
echo "walls { step { type box; min (0.2 0); max (0.25 0.05); solid yes; layout staggered; } }" >> system/blockParticlesDict
expectError "staggered solid box" "system/blockParticlesDict:13: layout: a solid box is filled on the lattice" "" blockParticles

fresh
echo "walls { step { type box; min (0.2 0); max (0.25 0.05); solid maybe; } }" >> system/blockParticlesDict
expectError "solid neither yes nor no" "system/blockParticlesDict:13: solid:" "" blockParticles

fresh
echo "domain { leaving drain; }" >> system/msphSchemes
expectError "unknown domain leaving choice" "system/msphSchemes:18: leaving: unknown choice 'drain'" \
    "Valid choices are: fail escape" msphFoam

fresh
echo "xsph { epsilon 0.5; continuity smoothed; }" >> system/msphSchemes
expectError "unknown continuity velocity" "system/msphSchemes:18: continuity: unknown continuity velocity 'smoothed'" \
    "Valid continuity velocities are: transport velocity" msphFoam

expectError "missing case directory" "-case: case directory '$scratch/nowhere' does not exist" "" \
    msphFoam -case "$scratch/nowhere"

fresh
echo "libs (msphKernelz msphTurbulence);" >> system/controlDict
expectError "missing library" "system/controlDict:13: libs: cannot load library 'msphKernelz'" "not found in:" msphFoam

fresh
echo "dx -0.0047625;" >> system/blockParticlesDict
expectError "negative dx" "system/blockParticlesDict:13: dx: must be positive, found -0.0047625" "" blockParticles

fresh
echo "equationOfState { c0 -24; }" >> constant/physicalProperties
expectError "negative c0" "constant/physicalProperties:13: c0: must be positive, found -24" "" msphFoam

fresh
echo "fluid { column { max (0.05715 0.1143 0.1); } }" >> system/blockParticlesDict
expectError "3D vector in a 2D case" "system/blockParticlesDict:13: max: expected a vector of 2 numbers" "" blockParticles

fresh
echo "fluid { column { U (10); } }" >> system/blockParticlesDict
expectError "initial velocity of 1 component in a 2D case" "system/blockParticlesDict:13: U: expected a vector of 2 numbers" "" blockParticles

fresh
printf 'FoamFile { version 2.0; format ascii; class scalarField; object rho; }\n288\n(\n1000\n1000\n)\n' > 0/particles/rho
expectError "truncated particle file" "0/particles/rho:6: expected 288 values, found only 2" "" msphFoam

fresh
printf 'FoamFile { version 2.0; format ascii; class scalarField; object rho; }\n3\n(\n1000\nnan\n1000\n)\n' > 0/particles/rho
expectError "nan in a field file" "0/particles/rho:5: value 1 is 'nan', not a finite number" "" msphFoam

fresh
sed -i 's/^kernelCorrection  none;/kernelCorrection  completness;/' system/msphSchemes
expectError "unknown kernel correction" "system/msphSchemes:11: kernelCorrection: unknown kernel correction 'completness'" \
    "Valid kernel corrections are: completeness none" msphFoam

fresh
sed -i 's/^densityFilter     { type none; }/densityFilter     { type reinitialise; kernel shepard; interval 0; }/' system/msphSchemes
expectError "filter interval 0" "system/msphSchemes:13: interval: must be at least 1 (steps), found 0" "" msphFoam

fresh
sed -i 's/^densityFilter     { type none; }/densityFilter     { type reinitialise; kernel moving; }/' system/msphSchemes
expectError "unknown filter kernel" "system/msphSchemes:13: kernel: unknown density-filter kernel 'moving'" \
    "Valid density-filter kernels are: completeness shepard" msphFoam

fresh
sed -i 's/^boundary          { type dynamic; }/boundary          { type adami; backstop 1.5; }/' system/msphSchemes
expectError "backstop out of range" "system/msphSchemes:17: backstop: must lie in [0, 1): a fraction of dx" "" msphFoam

fresh
sed -i 's/^boundary          { type dynamic; }/boundary          { type adami; pressureFloor negative; }/' system/msphSchemes
expectError "unknown pressure floor" "system/msphSchemes:17: pressureFloor: unknown pressure floor 'negative'" \
    "Valid pressure floors are: hydrostatic zero" msphFoam

fresh
sed -i 's/^boundary          { type dynamic; }/boundary          { type dynamic; backstop 0.75; }/' system/msphSchemes
expectError "backstop on dynamic walls" "system/msphSchemes:17: backstop: unknown keyword 'backstop'" "" msphFoam

fresh
printf "model laminarSPS;\nlaminarSPSCoeffs { Cs -0.12; }\n" >> constant/turbulenceProperties
expectError "negative coefficient" "constant/turbulenceProperties:12: Cs: must be zero or positive, found -0.12" "" msphFoam

fresh
echo "artificialCoeffs { alpha -0.08; }" >> constant/turbulenceProperties
expectError "negative alpha" "constant/turbulenceProperties:11: alpha: must be zero or positive, found -0.08" "" msphFoam

fresh
echo "momentumGradient conservativ;" >> system/msphSchemes
expectError "unknown momentum gradient" \
    "system/msphSchemes:18: momentumGradient: unknown momentum gradient 'conservativ'; did you mean 'conservative'?" \
    "Valid momentum gradients are: conservative consistent stabilised" msphFoam

fresh
echo "timeScheme symplectic;" >> system/msphSchemes
expectError "unknown time scheme" "system/msphSchemes:18: timeScheme: unknown time scheme 'symplectic'" \
    "Valid time schemes are: predictorCorrector rungeKutta4 velocityVerlet" msphFoam

fresh
echo "boundary { type mirror; }" >> system/msphSchemes
expectError "unknown boundary model" "system/msphSchemes:18: type: unknown boundary model 'mirror'" \
    "Valid boundary models are: adami dynamic" msphFoam

fresh
echo "densityDiffusion { type deltaSPH; }" >> system/msphSchemes
expectError "unknown density diffusion" "system/msphSchemes:18: type: unknown density diffusion 'deltaSPH'" \
    "Valid density diffusions are: fourtakas molteniColagrossi none" msphFoam

fresh
echo "acousticDamper { alfa 0.1; }" >> system/msphSchemes
expectError "misspelt acoustic damper coefficient" \
    "system/msphSchemes:18: alfa: unknown keyword 'alfa' in 'acousticDamper'; did you mean 'alpha'?" \
    "Valid keywords are: alpha" msphFoam

fresh
echo "acousticDamper { alpha -0.1; }" >> system/msphSchemes
expectError "negative acoustic damper" "system/msphSchemes:18: alpha: must be zero or positive, found -0.1" "" msphFoam

fresh
echo "pairDamping { alpha 0.08; }" >> system/msphSchemes
expectError "pair damping without a velocity gradient" \
    "system/msphSchemes:18: pairDamping: needs a velocity gradient: kernelCorrection completeness, or turbulenceProperties model laminarSPS" \
    "" msphFoam

fresh
echo "writeIntervall 0.1;" >> system/controlDict
expectError "misspelt keyword" "system/controlDict:13: writeIntervall: unknown keyword 'writeIntervall'; did you mean 'writeInterval'?" \
    "Valid keywords are:" msphFoam

fresh
echo "stopAt later;" >> system/controlDict
expectError "unknown stopAt" "system/controlDict:13: stopAt: expected endTime, writeNow, noWriteNow or nextWrite, found 'later'" "" msphFoam

fresh
echo "startFrom middle;" >> system/controlDict
expectError "unknown startFrom" "system/controlDict:13: startFrom: expected startTime or latestTime, found 'middle'" "" msphFoam

# Not bad input: as OpenFOAM's blockMesh, blockParticles writes the start time
# whatever startFrom says, so a case set to continue can be built first.
fresh
rm -rf 0
echo "startFrom latestTime;" >> system/controlDict
blockParticles > "$scratch/stdout" 2>&1 || fail "blockParticles refused startFrom latestTime: $(head -n 1 "$scratch/stdout")"
[ -f 0/particles/rho ] || fail "blockParticles with startFrom latestTime wrote no 0/"
echo "ok: blockParticles with startFrom latestTime writes 0/"

fresh
echo "writeInterval 0;" >> system/controlDict
expectError "zero writeInterval" "system/controlDict:13: writeInterval: must be positive, found 0" "" msphFoam

fresh
echo "timePrecision 30;" >> system/controlDict
expectError "timePrecision out of range" "system/controlDict:13: timePrecision: expected 1 to 17" "" msphFoam

fresh
echo "endTime inf;" >> system/controlDict
expectError "inf in a dictionary" "system/controlDict:13: endTime: expected a number, found 'inf'" "" msphFoam

fresh
sed -i 's/^CFL .*/CFL nan;/' system/msphSchemes
expectError "nan in a dictionary" "system/msphSchemes:16: CFL: expected a number, found 'nan'" "" msphFoam

fresh
sed -i 's/^CFL .*/CFL high;/' system/msphSchemes
expectError "word for a number" "system/msphSchemes:16: CFL: expected a number, found 'high'" "" msphFoam

fresh
sed -i 's/^CFL .*/CFL 2;/' system/msphSchemes
expectError "CFL above 1" "system/msphSchemes:16: CFL: must lie in (0, 1]" "" msphFoam

fresh
echo "neighbourSkin -0.1;" >> system/msphSchemes
expectError "negative neighbour skin" "system/msphSchemes:18: neighbourSkin: must be positive, found -0.1" "" msphFoam

fresh
echo "boundary { type dynamic;" >> system/msphSchemes
expectError "unclosed dictionary" "system/msphSchemes:18: boundary: dictionary opened here is never closed by '}'" "" msphFoam

fresh
echo '#include "nothere"' >> system/msphSchemes
expectError "missing include" "system/msphSchemes:18: #include: cannot open './system/nothere'" "" msphFoam

fresh
echo "smoothingLength { hdx -1; }" >> system/msphSchemes
expectError "negative hdx" "system/msphSchemes:18: hdx: must be positive, found -1" "" msphFoam

fresh
/usr/bin/python3 -c "
f = '0/particles/id'; s = open(f).read(); open(f, 'w').write(s.replace('\n1\n', '\n0\n', 1))"
expectError "duplicate particle id" "0/particles/id: particle id 0 appears twice (values 0 and 1)" "" msphFoam

fresh
/usr/bin/python3 -c "
f = '0/particles/rho'; lines = open(f).read().split('\n')
i = lines.index('(')
lines[i - 1] = str(int(lines[i - 1]) - 1); del lines[i + 1]
open(f, 'w').write('\n'.join(lines))"
expectError "field shorter than positions" "0/particles/rho: has 679 values, positions has 680" "" msphFoam

fresh
echo "writeFormat binary;" >> system/controlDict
blockParticles > /dev/null
/usr/bin/python3 -c "
f = '0/particles/rho'; b = bytearray(open(f, 'rb').read())
b[b.index(b'(', b.index(b'}')) + 1 + 8 * 100 + 3] ^= 0x10  # one bit of value 100: the size stays
open(f, 'wb').write(b)"
expectError "corrupted binary field of the right size" \
    "0/particles/rho:7: checksum: the binary values do not match the file's checksum" "the file is corrupted" msphFoam

# A disk that fills during a write: a file size limit (8 KiB, below one
# field's size) with SIGXFSZ ignored, so the write fails rather than the
# process being killed. The run stops with a message naming the file, leaves
# no partial time directory and does not touch what was written before.
fresh
echo "writeFormat binary;" >> system/controlDict
blockParticles > /dev/null
before=$(cat 0/particles/* | md5sum)
status=3 expectError "disk full during a write" "particles/positions: write failed (disk full or file size limit?)" "" \
    bash -c "trap '' XFSZ; ulimit -f 8; exec msphFoam > /dev/null"
[ -z "$(ls -A | grep -E '^\.?0\.0.*writing|^0\.0')" ] || fail "disk full: a time directory was left behind: $(ls -A)"
[ "$(cat 0/particles/* | md5sum)" = "$before" ] || fail "disk full: the start time's files changed"

# An unwritable case (run as an unprivileged user where the tests run as
# root, who may write anywhere; skipped where that user cannot reach the
# installation, e.g. a checkout in a private directory): the message names
# the directory and the cause.
fresh
chmod -R a+rX "$scratch"
if [ "$(id -u)" = 0 ] && id nobody > /dev/null 2>&1 && command -v su > /dev/null &&
    su nobody -s /bin/bash -c "$(command -v msphFoam) -help && test -r $PWD/system/controlDict" > /dev/null 2>&1; then
    chmod -R a-w .
    status=3 expectError "unwritable case" "postProcessing/front/0: cannot create directories: Permission denied" "" \
        su nobody -s /bin/bash -c "$(command -v msphFoam) -case $PWD"
    chmod -R u+w .
elif [ "$(id -u)" != 0 ]; then
    chmod -R a-w .
    status=3 expectError "unwritable case" "postProcessing/front/0: cannot create directories: Permission denied" "" msphFoam
    chmod -R u+w .
else
    echo "skipped: unwritable case (as root, and user nobody cannot run $(command -v msphFoam) on the case)"
fi

fresh
before=$(cat 0/particles/* | md5sum)
expectError "settleParticles on fluid that flows" "the fluid flows rather than settles" "Nothing was written" settleParticles
[ "$(cat 0/particles/* | md5sum)" = "$before" ] || fail "settleParticles refused, yet the start time's files changed"
expectError "settleParticles -duration 0" "command line: -duration: must be positive" "" settleParticles -duration 0
expectError "settleParticles -damping foo" "command line: -damping: kinetic or viscous, not 'foo'" "" settleParticles -damping foo

fresh
expectError "unknown option" "command line:" "-help" msphFoam -cse .

echo "$checks bad-input checks passed"
