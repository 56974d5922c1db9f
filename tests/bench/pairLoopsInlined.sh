#!/bin/bash
# Every pair loop of the optimised interaction library's passes (each pair
# once: the NeighbourList::forEachUpper loops of every variant) has its Eigen
# operations inlined: no call from one to an out-of-line Eigen function.
# GCC inlines Eigen's small expressions only while the translation unit's
# inlining budget lasts, so a change elsewhere in Passes2D.cpp / Passes3D.cpp
# can leave, say, a vector sum as a call per pair: 13% of a 3D mSPH-T-K step,
# once (README, Speed). Such a call makes this test fail, naming the loop and
# the function.
# usage: pairLoopsInlined.sh LIBRARY
set -eu
lib=$1
command -v objdump > /dev/null || { echo "pairLoopsInlined: objdump (binutils) not found"; exit 77; }
# one line per pair loop ("loop <name>") and per Eigen call in one ("call <loop> -> <callee>")
found=$(objdump -d --no-show-raw-insn "$lib" |
    awk '/^[0-9a-f]+ <.*>:$/ { fn = $2; if (fn ~ /forEachUpper/) print "loop " fn }
         /call.*<_ZN5Eigen/ && fn ~ /forEachUpper/ { print "call " fn " -> " $NF }')
calls=$(echo "$found" | grep '^call ' | cut -c6- | c++filt | sort | uniq -c || true)
if [ -n "$calls" ]; then
    echo "pairLoopsInlined: out-of-line Eigen calls in the pair loops of $lib:"
    echo "$calls" | cut -c1-400
    exit 1
fi
loops=$(echo "$found" | grep -c '^loop ' || true)
[ "$loops" -gt 0 ] || { echo "pairLoopsInlined: no pair loop found in $lib (renamed?)"; exit 1; }
echo "pairLoopsInlined: $loops pair loops, no out-of-line Eigen call"
