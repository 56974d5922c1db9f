#!/bin/bash
# Output that real tools read: each tutorial (its first 0.05 s, written every
# 0.01 s) converted by msphToVTK, then its .vtu.series opened by ParaView's
# own pvbatch (checkParaView.py): times, point counts, arrays and their
# ranges against the particle files. Skipped (exit 77) where ParaView is not
# installed (Debian: apt-get install paraview).
# Debian 12's python3-paraview conflicts with python3-vtk9, which the build's
# libvtk9-dev needs; where pvbatch cannot import paraview, its Python modules
# are unpacked privately (apt-get download python3-paraview; dpkg-deb -x)
# under $MSPH_PARAVIEW_PYTHON (default: /tmp/msphParaViewPython).
. "$(dirname "$0")/caseFunctions.sh"
pvbatch=$(command -v pvbatch) || { echo "pvbatch not found: ParaView is not installed, skipped"; exit 77; }
if ! "$pvbatch" -c 'import paraview.simple' > /dev/null 2>&1; then
    private=${MSPH_PARAVIEW_PYTHON:-/tmp/msphParaViewPython}
    if [ ! -d "$private/usr/lib/python3/dist-packages/paraview" ]; then
        mkdir -p "$private" && (cd "$private" && apt-get download python3-paraview > /dev/null 2>&1 &&
            dpkg-deb -x python3-paraview_*.deb .) ||
            { echo "pvbatch cannot import paraview and python3-paraview could not be unpacked: skipped"; exit 77; }
    fi
    export PYTHONPATH=$private/usr/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}
fi
for tutorial in damBreak2D/SPH damBreak2D/mSPH-T-K damBreakWall2D/mSPH-T-K lobovsky2D stillWater2D; do
    scratchCase "$tutorial"
    printf 'endTime 0.05;\nwriteInterval 0.01;\n' >> system/controlDict
    for app in blockParticles msphFoam msphToVTK; do
        $app > "log.$app" 2>&1 || fail "$tutorial: $app: $(tail -n 2 "log.$app")"
    done
    "$pvbatch" "$MSPH_PROJECT_DIR/tests/cases/checkParaView.py" . > log.pvbatch 2>&1 ||
        fail "$tutorial: $(grep -v '^$' log.pvbatch | tail -n 3)"
    echo "ok: $tutorial: $(tail -n 1 log.pvbatch)"
    cd / && rm -rf "$scratch"
done
