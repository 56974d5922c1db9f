#!/bin/bash
# Probes and gauges: probeSample on the written times gives the same values as
# the function objects did during the run (binary output, so the particle
# state read back is the state sampled), and bad probe input is refused with
# file, line and key.
. "$(dirname "$0")/caseFunctions.sh"
scratchCase damBreak2D/SPH
set -e
printf 'endTime 0.06;\nwriteFormat binary;\n' >> system/controlDict
cat >> system/probesDict <<'DICT'
wall
{
    type            probes;
    fields          (p pWall rho U);
    probeLocations  ((0.4572 0.05) (0.2 0.02) (0.3 0.2));   // on the far wall, in the flow, in the air
}
levels
{
    type            gauges;
    gaugeLocations  ((0.03 0) (0.2 0) (0.4 0));
}
// half a smoothing length above the column's top (0.1143): a fluid fraction
// of about 0.2, below the default minFluidFraction 0.5
surface { type probes; probeLocations ((0.028 0.1173)); }
surfaceAny { type probes; probeLocations ((0.028 0.1173)); minFluidFraction 0; }
energy { type energy; }
DICT
blockParticles > log.blockParticles
msphFoam > log.msphFoam 2>&1 || fail "msphFoam: $(tail -n 3 log.msphFoam)"
grep -q "wall: probe 0 samples the fluid at (0.451247 0.05) (on a wall, moved along its normal)" log.msphFoam ||
    fail "probe 0 on the wall x = 0.4572 should sample h = 0.00595 m inside: $(grep 'wall: probe 0' log.msphFoam)"
grep -q "wall: probe 2 has no fluid within its support" log.msphFoam || fail "no 'no fluid' line for the probe in the air"
[ "$(grep -c 'wall: probe 2 has no fluid' log.msphFoam)" = 1 ] || fail "the 'no fluid' line should be said once"
[ "$(grep -c 'levels: gauge 2 finds no fluid on its line' log.msphFoam)" = 1 ] || fail "a dry gauge should say so once"
[ "$(grep -c 'surface: probe 0 has a fluid fraction of 0\.[0-4][0-9]* < minFluidFraction 0.5 at t = 0 s' log.msphFoam)" = 1 ] ||
    fail "the probe above the surface should say once that its fluid fraction is below 0.5: $(grep 'surface: probe 0' log.msphFoam)"
grep -q 'surfaceAny: probe 0 has a fluid fraction' log.msphFoam && fail "minFluidFraction 0 should read any fluid"
mv postProcessing run
probeSample > log.probeSample 2>&1 || fail "probeSample: $(tail -n 3 log.probeSample)"
$PYTHON - <<'PY' || fail "probeSample differs from the in-run function objects"
import numpy as np, os
def rows(path):
    out = {}
    for line in open(path):
        if line.startswith('#'): continue
        t, *v = line.replace('(', ' ').replace(')', ' ').split()
        out[float(t)] = np.array([float(x) for x in v])
    return out
n = 0
for name, field in [('wall', 'p'), ('wall', 'pWall'), ('wall', 'rho'), ('wall', 'U'), ('levels', 'height'),
                    ('surface', 'p'), ('surfaceAny', 'p')]:
    run = rows(f'run/{name}/0/{field}')
    post = rows(f'postProcessing/{name}/0/{field}')
    assert len(post) == 7, (name, field, sorted(post))
    for t, v in post.items():
        match = [k for k in run if abs(k - t) < 1e-12]
        assert match, (name, field, t)
        r = run[match[0]]
        same = np.allclose(np.nan_to_num(r, nan=-1), np.nan_to_num(v, nan=-1), rtol=1e-9, atol=1e-12)
        assert same, (name, field, t, r, v)
        n += 1
h = rows('postProcessing/levels/0/height')
assert abs(h[0.0][0] - 0.1143) < 0.0047625 / 2, h[0.0]   # the column, at rest: within dx/2
assert h[0.0][2] == 0, h[0.0]                            # dry floor
wet, anyFluid = rows('postProcessing/surface/0/p')[0.0][0], rows('postProcessing/surfaceAny/0/p')[0.0][0]
assert np.isnan(wet) and np.isfinite(anyFluid), (wet, anyFluid)   # the fraction threshold, and 0 keeps any fluid
print(f'probeSample matches the in-run function objects at {n} (field, time) pairs; column height at t = 0: {h[0.0][0]:.5f} m')

# energy: the same in the run and in probeSample, and equal to the sums over the written particles
# (kinetic, potential -m g.x, Tait internal energy B [(r^6 - 1)/(6 rho0) + 1/rho - 1/rho0], fluid only)
import re, sys
sys.path.insert(0, os.path.join(os.environ['MSPH_PROJECT_DIR'], 'etc', 'postProcessing'))
import msphRun
c0 = float(re.search(r'c0\s+([0-9.eE+-]+);', open(os.path.join(os.environ['MSPH_PROJECT_DIR'],
           'etc/caseDicts/damBreak2D/physicalProperties')).read()).group(1))
rho0, g = 1000.0, np.array([0, -9.81])
run, post = rows('run/energy/0/energy'), rows('postProcessing/energy/0/energy')
assert len(post) == 7, sorted(post)
directory = {float(name): name for name in msphRun.time_names('.')}
for t, v in post.items():
    r = run[[k for k in run if abs(k - t) < 1e-12][0]]
    assert np.allclose(r[:4], v[:4], rtol=1e-9), (t, r, v)
    d = os.path.join(directory[t], 'particles')
    f = msphRun.read_field(os.path.join(d, 'type')).ravel() == 0
    m = msphRun.read_field(os.path.join(d, 'mass')).ravel()[f]
    x, u = msphRun.read_field(os.path.join(d, 'positions'))[f], msphRun.read_field(os.path.join(d, 'U'))[f]
    rho = msphRun.read_field(os.path.join(d, 'rho')).ravel()[f]
    B, q = rho0 * c0 * c0 / 7, rho / rho0
    expect = [np.sum(0.5 * m * np.sum(u * u, axis=1)), -np.sum(m * (x @ g)),
              np.sum(m * B * ((q ** 6 - 1) / (6 * rho0) + 1 / rho - 1 / rho0))]
    expect.append(sum(expect))
    assert np.allclose(v[:4], expect, rtol=1e-8, atol=1e-9 * expect[1]), (t, v, expect)
assert post[0.0][4] == 0, post[0.0]
print(f'energy: in-run, probeSample and the particle files agree at {len(post)} times; '
      f'E(0.06) - E(0) = {post[max(post)][4]:.3g} J/m of {post[0.0][3]:.4g}')
PY

# Bad probe input: file, line, key on the first line, non-zero exit.
cp system/probesDict probesDict.good
expectFail() {
    set +e
    timeout 60 msphFoam > out 2> err
    rc=$?
    set -e
    [ "$rc" = 1 ] || fail "$1: exit $rc, expected 1"
    head -n 1 err | grep -qF -- "$2" || fail "$1: first line '$(head -n 1 err)', expected '$2'"
    echo "ok: $1 -> $(head -n 1 err)"
    cp probesDict.good system/probesDict
}
echo "bad { type probes; probeLocations ((5 0.01)); }" >> system/probesDict
expectFail "probe outside the domain" "system/probesDict:29: probeLocations: point 0 lies outside the domain (component 0 = 5"
echo "bad { type probes; probeLocations (); }" >> system/probesDict
expectFail "empty probe list" "system/probesDict:29: probeLocations: the list is empty"
echo "bad { type probes; fields (p T); probeLocations ((0.1 0.1)); }" >> system/probesDict
expectFail "unknown probe field" "system/probesDict:29: fields: unknown field 'T'"
echo "bad { type probes; probeLocations ((0.1 0.1 0.1)); }" >> system/probesDict
expectFail "3D probe in 2D" "system/probesDict:29: probeLocations: expected a list of vectors"
echo "bad { type probes; probeLocations ((0.1 0.1)); minFluidFraction 1; }" >> system/probesDict
expectFail "fluid fraction threshold of 1" "system/probesDict:29: minFluidFraction: must lie in [0, 1)"
echo "bad { type gauges; }" >> system/probesDict
expectFail "gauge without locations" "system/probesDict:29: gaugeLocations: keyword 'gaugeLocations' is missing"
set +e
probeSample -time 7 > out 2> err
rc=$?
set -e
[ "$rc" = 1 ] && head -n 1 err | grep -qF "command line: -time: the case has no time directory 7" || fail "probeSample -time 7: $(cat err)"
echo "probes: all checks passed"
