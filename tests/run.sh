#!/usr/bin/env bash
# run.sh: runs every test program make test built and totals their
# "N passed, N failed" lines into the last line.
# Usage (from make test): FREE_OBJ="OBJECT..." FW_SRC="SOURCE..." tests/run.sh DEMO_FRAMES DEMO_CRC_EVERY "FLOAT_IMAGE..." PORT...
set -u
cd "$(dirname "$0")/.."
# shellcheck source=tests/tally.sh
. tests/tally.sh
run build/test/unit
run build/test/smoke_float
run build/test/smoke_double
run build/test/smoke_exact
run tests/cli.sh build/test/ballspring build/lab/lab   # and lab bench's argument
run tests/golden.sh build/test/ballspring   # tests/golden.txt
run tests/golden.sh build/nostore/ballspring   # the same pictures without the balls' store
# The firmware's freestanding objects, as make lists them (FREE_OBJ): a
# glob would also take objects of sources since moved.
# shellcheck disable=SC2086
run tests/static/symbols.sh ${FREE_OBJ:?the firmware objects, as make test sets it}
# shellcheck disable=SC2086
run tests/static/avr_core.sh ${FW_SRC:?the firmware sources, as make test sets it}   # 16-bit int
run tests/stress/stress.sh 1000 300 1000   # sequences (q16, float/double), frames; make stress runs more
run tests/fuzz/fuzz.sh 5 build/test/fuzz   # libFuzzer, 5 s a harness; make fuzz runs longer
run tests/web/web_test.sh build/web/index.html build/test/ballspring   # headless Chromium (make web-test)
run tests/static/lint.sh   # cppcheck and clang-tidy: a new finding fails
run tests/static/docs_check.sh   # links and anchors in README.md and docs/, README's length
# The boards under QEMU against the host (make qemu-test), then budgets.
frames=$1 every=$2 float_images=$3
shift 3
# shellcheck disable=SC2086
run tests/boards/qemu_test.sh build/test/ballspring "$frames" "$every" "$@" $float_images
run tests/boards/cross_checks.sh "$@"
run tests/static/docs_figures.sh --measure --check   # the documents' figures against the build (make docs-figures)
run tests/boards/profile_target.sh --check build/cross/cortex-m0-profile/bench.elf 10 draw_coil draw_wood draw_ball world_solve   # make profile-target
run tests/boards/board_test.sh build/cross/stellaris/toy.elf build/test/ballspring build/test/oled_ppm
total
