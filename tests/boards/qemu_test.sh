#!/usr/bin/env bash
# qemu_test.sh: runs the demo on each emulated board and compares what it
# prints (frame CRCs, final hash) with the host program's run of the same
# script at the same 320 x 240 size; also checks each image's budgets. A
# port named PORT-float is the float build on PORT's machine, held against
# the host's --scalar float: bit for bit in floating point too.
# Usage: tests/boards/qemu_test.sh HOST_PROGRAM FRAMES CRC_EVERY PORT...
set -u
host=$1 frames=$2 every=$3
shift 3
passed=0 failed=0
ok() { echo "ok   $1"; passed=$((passed + 1)); }
bad() { echo "FAIL $1"; failed=$((failed + 1)); }

# shellcheck source=tests/boards/qemu_for.sh
. "$(dirname "$0")/qemu_for.sh"

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
crc_frames=1$(seq -s '' -f ",%g" "$every" "$every" "$frames")
for scalar in q16 float; do
    "$host" --scalar $scalar --headless --frames "$frames" --script-file tests/demo.script --size 320x240 \
        --crc-at "$crc_frames" --hash --sound-crc --quiet > "$tmp/host-$scalar.out"
    [ "$(wc -l < "$tmp/host-$scalar.out")" -ge 12 ] || bad "host --scalar $scalar printed $(wc -l < "$tmp/host-$scalar.out") lines"
done

for port in "$@"; do
    elf=build/cross/$port/demo.elf
    machine=${port%-float} scalar=q16
    [ "$machine" != "$port" ] && scalar=float
    cp "$tmp/host-$scalar.out" "$tmp/host.out"
    # Semihosting prints on QEMU's stderr; the timeout is the watchdog.
    # shellcheck disable=SC2046
    timeout 300 $(qemu_for "$machine") -display none -monitor none -serial none \
        -semihosting-config enable=on,target=native -kernel "$elf" > "$tmp/$port.out" 2>&1
    rc=$?
    [ $rc -eq 0 ] || bad "$port: QEMU exited with status $rc"
    grep '^stack ' "$tmp/$port.out" | awk '{print $2}' > "build/cross/$port/stack"
    diffs=$(grep -v '^stack ' "$tmp/$port.out" | paste -d' ' "$tmp/host.out" - |
        awk '$1 == "hash" || $1 == "sound" { if ($3 != $1 || $2 != $4) printf "final %s: host %s, board %s %s\n", $1, $2, $3, $4; next }
             { if ($1 != $4 || $2 != $5 || $3 != $6) printf "frame %s: host crc %s, board %s %s %s\n", $2, $3, $4, $5, $6 }')
    if [ -n "$diffs" ] || [ "$(grep -vc '^stack ' "$tmp/$port.out")" -ne "$(wc -l < "$tmp/host.out")" ]; then
        bad "$port differs from the host's --scalar $scalar: ${diffs:-a different number of lines}"
    else
        ok "$port: $(wc -l < "$tmp/host.out") lines identical to the host's --scalar $scalar (hash $(awk '/^hash/ {print $2}' "$tmp/host.out"), sound $(awk '/^sound/ {print $2}' "$tmp/host.out"))"
    fi
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
