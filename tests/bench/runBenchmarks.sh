#!/bin/bash
# Benchmarks behind the README's speed figures:
#  1. Google Benchmark of one right-hand side (SPH, SPH-T, mSPH-T-K passes),
#     particles per second, 2D and 3D;
#  2. whole runs of the four damBreak2D methods at dx = a/12, a/24, a/48,
#     timed by msphFoam's own end line (particles, steps, wall time,
#     particle-steps/s), with the accuracy table: tutorials/damBreak2D/compareMethods.
# Usage: tests/bench/runBenchmarks.sh [OUTDIR]   (default: ./benchmarks)
# About 7 minutes on 2 cores. Run nothing else meanwhile: the timings use both cores.
set -e
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mkdir -p "${1:-benchmarks}" && cd "${1:-benchmarks}" && pwd)
cd "$root"
./Allwmake > /dev/null
{
    echo "# mSPH benchmarks, $(date -u +%Y-%m-%d), $(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
    build/linux64GccDPOpt/tests/bench/benchInteractionPass --benchmark_min_time=0.5 2>&1 | grep -E "^(Benchmark|pass|-)"
} | tee "$out/passes.txt"
MSPH_PROJECT_DIR=$root /usr/bin/python3 tutorials/damBreak2D/compareMethods --out "$out/damBreak2D"
