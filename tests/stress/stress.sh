#!/usr/bin/env bash
# stress.sh: the stress test (tests/stress/stress.c) on the Q16.16, float and double
# builds, and one "N passed, N failed" line over the three.
# Usage: tests/stress/stress.sh Q16_SEQUENCES FLOAT_DOUBLE_SEQUENCES FRAMES
# (make test runs a bounded number, make stress the long run).
set -u
cd "$(dirname "$0")/../.."
q16_seqs=$1 fp_seqs=$2 frames=$3
# shellcheck source=tests/tally.sh
. tests/tally.sh
run build/test/stress "$q16_seqs" "$frames"
run build/test/stress_float "$fp_seqs" "$frames"
run build/test/stress_double "$fp_seqs" "$frames"
total
