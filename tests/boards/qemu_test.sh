#!/usr/bin/env bash
# qemu_test.sh: runs the demo on each emulated board and compares what it
# prints (frame CRCs, final hash) with the host program's run of the same
# script at the board's display size (qemu_for.sh display_for). A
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
# The host's run for a scalar and a display size, made once.
host_run() { # scalar size -> the file it printed to
    local out="$tmp/host-$1-$2.out"
    if [ ! -f "$out" ]; then
        "$host" --scalar "$1" --headless --frames "$frames" --script-file tests/demo.script --size "$2" \
            --crc-at "$crc_frames" --hash --sound-crc --quiet > "$out"
        [ "$(wc -l < "$out")" -ge 12 ] || bad "host --scalar $1 --size $2 printed $(wc -l < "$out") lines"
    fi
    echo "$out"
}

for port in "$@"; do
    elf=build/cross/$port/demo.elf
    machine=${port%-float} scalar=q16
    [ "$machine" != "$port" ] && scalar=float
    size=$(display_for "$machine")
    cp "$(host_run $scalar "$size")" "$tmp/host.out"
    board_run "$machine" "$elf" "$tmp/$port.out"
    rc=$?
    [ $rc -eq 0 ] || bad "$port: the board's run ended with status $rc"
    grep '^stack ' "$tmp/$port.out" | awk '{print $2}' > "build/cross/$port/stack"
    diffs=$(grep -v '^stack ' "$tmp/$port.out" | paste -d' ' "$tmp/host.out" - |
        awk '$1 == "hash" || $1 == "sound" { if ($3 != $1 || $2 != $4) printf "final %s: host %s, board %s %s\n", $1, $2, $3, $4; next }
             { if ($1 != $4 || $2 != $5 || $3 != $6) printf "frame %s: host crc %s, board %s %s %s\n", $2, $3, $4, $5, $6 }')
    if [ -n "$diffs" ] || [ "$(grep -vc '^stack ' "$tmp/$port.out")" -ne "$(wc -l < "$tmp/host.out")" ]; then
        bad "$port differs from the host's --scalar $scalar --size $size: ${diffs:-a different number of lines}"
    else
        ok "$port: $(wc -l < "$tmp/host.out") lines identical to the host's --scalar $scalar at $size (hash $(awk '/^hash/ {print $2}' "$tmp/host.out"), sound $(awk '/^sound/ {print $2}' "$tmp/host.out"))"
    fi
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
