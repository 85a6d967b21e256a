#!/usr/bin/env bash
# bench_target.sh: runs each benchmark image under QEMU with -icount (one
# instruction, one nanosecond of virtual time), converts its timer ticks to
# instructions with the calibration loop it ran, subtracts the cost of an
# empty measurement, and prints a table; writes the CSV named first. The
# AVR's image runs under simavr instead, and its figures are cycles.
# Usage: tests/boards/bench_target.sh CSV IMAGE_DIR...   (IMAGE_DIR: cortex-m0-float ...)
set -u
# shellcheck source=tests/boards/qemu_for.sh
. "$(dirname "$0")/qemu_for.sh"
csv=$1
shift
mkdir -p "$(dirname "$csv")"
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
echo "core,scalar,scene,what,instructions" > "$csv.tmp"
for dir in "$@"; do
    port=${dir%-float}
    scalar=q16
    [ "$port" != "$dir" ] && scalar=float
    # The AVR under simavr, whose Timer1 counts its cycles (QEMU's AVR
    # timer refuses -icount): its figures are cycles, not instructions,
    # what a 16 MHz part spends. simavr colours the USART's lines and ends
    # each with a dot.
    if [ "$port" = avr ]; then
        timeout 600 simavr -m atmega2560 -f 16000000 "build/cross/$dir/bench.elf" 2>&1 |
            sed 's/\x1b\[[0-9;]*m//g; s/\.$//' | grep -v '^Loaded\|^avr_gdb_init\|^signal caught' > "$tmp"
        grep -q '^grabpeak ' "$tmp" || { echo "bench_target: avr failed under simavr:" >&2; cat "$tmp" >&2; rm -f "$csv.tmp"; exit 1; }
    elif ! qemu_for "$port" > /dev/null; then
        exit 1
    elif ! board_run "$port" "build/cross/$dir/bench.elf" "$tmp" -icount shift=0; then
        echo "bench_target: $dir failed under QEMU:" >&2
        cat "$tmp" >&2
        rm -f "$csv.tmp"
        exit 1
    fi
    awk -v core="$port" -v scalar="$scalar" '
        $1 == "calib" { per = core == "avr" ? 1 : $4 / $3 }   # instructions (the AVR: cycles) per tick
        $1 == "empty" { empty = $3 / $4 }           # ticks per empty measurement
        $1 == "step" || $1 == "peak" || $1 == "draw" || $1 == "changed" || $1 == "op" || $1 ~ /^grab/ {
            n = ($3 / $4 - empty) * per
            what = $1 == "step" ? "physics" : $1 == "peak" ? "physics-peak" : $1 == "draw" ? "render" : \
                   $1 == "changed" ? "render-changed" : $1 == "grab" ? "physics-held" : \
                   $1 == "grabpeak" ? "physics-held-peak" : "op"
            printf "%s,%s,%s,%s,%.0f\n", core, scalar, $2, what, n
        }
        $1 == "slowest" {                           # a frame: its physics and its drawing, two intervals
            printf "%s,%s,%s,frame-slowest,%.0f\n", core, scalar, $2, ($3 - 2 * empty) * per
        }
        $1 == "pixels" { printf "%s,%s,%s,pixels-changed,%.0f\n", core, scalar, $2, $3 / $4 }' "$tmp" >> "$csv.tmp"
done
mv "$csv.tmp" "$csv"
# The table: one row per scene and what, one column per core and scalar.
awk -F, 'NR > 1 {
        col = $1 " " $2; key = $4 " " $3
        if (!(col in seen)) { seen[col] = 1; cols[++nc] = col }
        if (!(key in seenk)) { seenk[key] = 1; keys[++nk] = key }
        v[key, col] = $5 }
    END {
        printf "%-18s", "instructions"
        for (c = 1; c <= nc; c++) printf " %16s", cols[c]
        printf "\n"
        for (k = 1; k <= nk; k++) {
            printf "%-18s", keys[k]
            for (c = 1; c <= nc; c++) printf " %16s", v[keys[k], cols[c]]
            printf "\n"
        }
    }' "$csv"
echo "written: $csv"
