#!/usr/bin/env bash
# profile_target.sh: where the M0's instructions go in one scene's frames
# (physics and the drawing of what changed), by function. QEMU traces every
# block of instructions it runs (-d in_asm,exec,nochain: each block's
# instructions once, when it is translated, then a line each time it runs,
# with the function it is in); the blocks run between the two calls of
# profile_mark (hal/programs/profile.c) are counted, each by its length.
# The trace goes through a pipe: hundreds of MB for ten frames.
# Usage: tests/boards/profile_target.sh ELF FRAMES [CSV]
#        tests/boards/profile_target.sh --check ELF FRAMES FUNCTION...
#   (make test: the table names each FUNCTION the scene must run, and its
#   total is the sum of its rows; "N passed, N failed")
set -u
if [ "$1" = --check ]; then
    shift
    elf=$1 frames=$2
    shift 2
    out=$("$0" "$elf" "$frames") || { echo "FAIL profile of $elf did not run"; echo "0 passed, 1 failed"; exit 1; }
    passed=0 failed=0
    for fn in "$@"; do
        if printf '%s\n' "$out" | awk -v f="$fn" '$1 == f && $2 > 0 { found = 1 } END { exit !found }'; then
            echo "ok   profile: $fn"; passed=$((passed + 1))
        else
            echo "FAIL profile: no $fn in the table of $elf"; failed=$((failed + 1))
        fi
    done
    # the rows under a thousandth are left out: they add up to at most the total
    if printf '%s\n' "$out" | awk '$1 == "all" { all = $2 } $3 ~ /%$/ { sum += $2 } END { exit !(all > 0 && sum <= all + 1 && sum >= all * 0.95) }'; then
        echo "ok   profile: the rows add up to the total"; passed=$((passed + 1))
    else
        echo "FAIL profile: the rows do not add up to the total"; failed=$((failed + 1))
    fi
    echo "$passed passed, $failed failed"
    [ "$failed" -eq 0 ]
    exit
fi
elf=$1
frames=$2
csv=${3:-}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
mkfifo "$dir/trace"
# shellcheck disable=SC2016
awk -v frames="$frames" -v csv="$csv" '
    /^IN: / { start = ""; next }
    /^0x[0-9a-f]+:/ {
        if (start == "") { start = $1; n[start] = 0 }
        n[start]++
        next
    }
    /^Trace / {
        split($4, f, "/")
        pc = "0x" f[2] ":"
        name = $5
        if (name == "profile_mark") { on = !on; marks++; next }
        if (on) { ins[name] += n[pc]; runs[name]++ }
    }
    END {
        if (marks < 2) { print "profile_target: the run never reached its second mark" > "/dev/stderr"; exit 1 }
        for (k in ins) total += ins[k]
        printf "%-28s %12s %7s\n", "function", "per frame", "share"
        if (csv != "") print "function,instructions_per_frame,share" > csv
        for (;;) {
            best = ""
            for (k in ins) if (!(k in done) && (best == "" || ins[k] > ins[best])) best = k
            if (best == "" || ins[best] * 1000 < total) break
            done[best] = 1
            printf "%-28s %12.0f %6.1f%%\n", best, ins[best] / frames, 100 * ins[best] / total
            if (csv != "") printf "%s,%.0f,%.4f\n", best, ins[best] / frames, ins[best] / total >> csv
        }
        printf "%-28s %12.0f\n", "all", total / frames
    }' "$dir/trace" &
reader=$!
timeout 900 qemu-system-arm -M microbit -icount shift=0 -display none -monitor none \
    -semihosting-config enable=on,target=native -kernel "$elf" -d in_asm,exec,nochain -D "$dir/trace" > "$dir/out" 2>&1
status=$?
wait $reader || exit 1
grep -q "profile off" "$dir/out" || { echo "profile_target: $elf failed:" >&2; cat "$dir/out" >&2; exit 1; }
exit $status
