#!/usr/bin/env bash
# run.sh: runs every test program make test built and totals their
# "N passed, N failed" lines into the last line.
# Usage (from make test): tests/run.sh DEMO_FRAMES DEMO_CRC_EVERY PORT...
set -u
cd "$(dirname "$0")/.."
total_passed=0 total_failed=0
run() {
    local out
    echo "== $*"
    out=$("$@" 2>&1)
    echo "$out"
    local last
    last=$(printf '%s\n' "$out" | grep -E '^[0-9]+ passed, [0-9]+ failed$' | tail -n 1)
    if [ -z "$last" ]; then
        echo "FAIL $1 printed no result line"
        total_failed=$((total_failed + 1))
        return
    fi
    total_passed=$((total_passed + $(echo "$last" | awk '{print $1}')))
    total_failed=$((total_failed + $(echo "$last" | awk '{print $3}')))
}
run build/test/unit
run build/test/smoke_float
run build/test/smoke_double
run build/test/smoke_exact
run tests/cli.sh build/test/ballspring
run tests/symbols.sh build/free/*.o
run tests/stress.sh 1000 300 1000   # sequences (q16, float/double), frames; make stress runs more
run tests/fuzz.sh 5 build/test/fuzz   # libFuzzer, 5 s a harness; make fuzz runs longer
# The boards under QEMU against the host (make qemu-test), then budgets.
frames=$1 every=$2
shift 2
run tests/qemu_test.sh build/test/ballspring "$frames" "$every" "$@"
run tests/cross_checks.sh "$@"
run tests/board_test.sh build/cross/stellaris/toy.elf build/test/ballspring build/test/oled_ppm
echo "$total_passed passed, $total_failed failed"
[ "$total_failed" -eq 0 ]
