#!/bin/bash
# Benchmarks behind the README's speed figures:
#  1. Google Benchmark of the fused interaction pass (particles per second);
#  2. whole runs of the damBreak2D tutorial at dx = a/12, a/24, a/48, timed
#     by msphFoam's own end line (particles, steps, wall time, particle-steps/s).
# Usage: tests/bench/runBenchmarks.sh [OUTFILE]   (default: stdout)
set -e
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
./Allwmake > /dev/null
. etc/bashrc
out=${1:-/dev/stdout}
{
    echo "# mSPH benchmarks, $(date -u +%Y-%m-%d), $(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
    build/linux64GccDPOpt/tests/bench/benchInteractionPass --benchmark_min_time=0.5 2>&1 | grep -E "^(Benchmark|interaction|-)"
    echo
    echo "# damBreak2D/SPH whole runs to t = 0.2 s"
    printf "%-8s %10s %8s %10s %16s %8s\n" "dx" "particles" "steps" "wall [s]" "particle-steps/s" "N"
    for refine in 1 2 4; do
        dir=$(mktemp -d)
        cp -r tutorials/damBreak2D/SPH "$dir/case"
        cd "$dir/case"
        if [ "$refine" != 1 ]; then
            dx=$(/usr/bin/python3 -c "print(0.05715/(12*$refine))")
            sed -i "s/^dx .*/dx          $dx;/" system/blockParticlesDict
            sed -i "s/^writeInterval .*/writeInterval   0.05;/" system/controlDict
        fi
        blockParticles > log.blockParticles
        msphFoam > log.msphFoam
        N=$(/usr/bin/python3 plotFront.py --no-plot | sed -n 's/.*N = \([0-9.]*\).*/\1/p')
        awk -v r="a/$((12 * refine))" -v N="$N" '/^End:/ {printf "%-8s %10s %8s %10s %16s %8s\n", r, $4, $2, $8, $10, N}' log.msphFoam
        cd "$root"
        rm -rf "$dir"
    done
} > "$out"
