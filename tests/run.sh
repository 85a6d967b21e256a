#!/usr/bin/env bash
# run.sh: runs every test program make test built and totals their
# "N passed, N failed" lines into the last line.
# Usage (from make test): tests/run.sh DEMO_FRAMES DEMO_CRC_EVERY PORT...
set -u
cd "$(dirname "$0")/.."
# shellcheck source=tests/tally.sh
. tests/tally.sh
run build/test/unit
run build/test/smoke_float
run build/test/smoke_double
run build/test/smoke_exact
run tests/cli.sh build/test/ballspring
run tests/golden.sh build/test/ballspring build/test/ballspring-float build/test/ballspring-double   # tests/golden.txt
run tests/symbols.sh build/obj/free/firmware/*.o build/obj/free/firmware/render/*.o
run tests/stress.sh 1000 300 1000   # sequences (q16, float/double), frames; make stress runs more
run tests/fuzz.sh 5 build/test/fuzz   # libFuzzer, 5 s a harness; make fuzz runs longer
run tests/web_test.sh build/web/index.html build/test/ballspring   # headless Chromium (make web-test)
run tests/lint.sh   # cppcheck and clang-tidy: a new finding fails
# The boards under QEMU against the host (make qemu-test), then budgets.
frames=$1 every=$2
shift 2
run tests/qemu_test.sh build/test/ballspring "$frames" "$every" "$@"
run tests/cross_checks.sh "$@"
run tests/board_test.sh build/cross/stellaris/toy.elf build/test/ballspring build/test/oled_ppm
total
