#!/usr/bin/env bash
# stress.sh: the stress test (tests/stress.c) on the Q16.16, float and double
# builds, and one "N passed, N failed" line over the three.
# Usage: tests/stress.sh Q16_SEQUENCES FLOAT_DOUBLE_SEQUENCES FRAMES
# (make test runs a bounded number, make stress the long run).
set -u
cd "$(dirname "$0")/.."
q16_seqs=$1 fp_seqs=$2 frames=$3
passed=0 failed=0
for run in "build/test/stress $q16_seqs" "build/test/stress_float $fp_seqs" "build/test/stress_double $fp_seqs"; do
    bin=${run% *} seqs=${run#* }
    echo "-- $bin $seqs $frames"
    out=$("$bin" "$seqs" "$frames" 2>&1)
    printf '%s\n' "$out"
    last=$(printf '%s\n' "$out" | grep -E '^[0-9]+ passed, [0-9]+ failed$' | tail -n 1)
    if [ -z "$last" ]; then
        echo "FAIL $bin died before its result line"
        failed=$((failed + 1))
        continue
    fi
    passed=$((passed + $(echo "$last" | awk '{print $1}')))
    failed=$((failed + $(echo "$last" | awk '{print $3}')))
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
