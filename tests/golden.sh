#!/usr/bin/env bash
# golden.sh: what the toy draws and how it moves, against tests/golden.txt.
#
# The file holds values written by an earlier build (make golden), never by
# the run that checks them: the demo's frame CRCs, final hash and sound CRC;
# each scene's hash after 1,800 frames with impulses in Q16.16, float and
# double; three bodies in a hand (Woody, a wheel, a chain: grabbed, dragged
# fast into a corner and across, let go) in the same three; each scene at
# rest on the Stellaris board's 128 x 64 panel in its
# 16 greys; each scene's frames drawn as changes on a 240 x 180 panel,
# where the balls no longer hide the sticks' round ends (a CRC of their
# CRCs); and each scene as a 320 x 240 PNG. Every value that differs is
# named with both values. Other tests say the values are right (the boards
# against the host, a whole redraw against a changed one, the physics
# tests); these say a change changed nothing, or what it changed.
#
# Usage: tests/golden.sh [--update] PROGRAM (the toy, each scalar by --scalar)
#   --update  rewrite tests/golden.txt and print what changed (make golden)
set -u
cd "$(dirname "$0")/.."
update=0
[ "${1:-}" = --update ] && { update=1; shift; }
[ $# -eq 1 ] || { echo "usage: tests/golden.sh [--update] PROGRAM" >&2; exit 2; }
q16=$1
golden=tests/golden.txt
scenes="chain2 chain3 chain4 wheel4 wheel5 wheel6 ragdoll"
# The demo as the boards run it (tests/boards/qemu_test.sh): 320 x 240, a CRC
# every 180 frames.
demo_frames=1800 demo_every=180
# A scene's run: three impulses, the last one 600 frames before the end.
impulses="60:impulse,600:impulse,1200:impulse"
# The hand: a ball grabbed where it is at frame 150 (Woody's head, a
# wheel's and a chain's top ball), dragged at once across the window, into
# a corner and back, and let go; 900 frames.
hand_ragdoll="150:drag 509.06715 467.92638,151:drag 900 700,175:drag 985 745,230:drag 100 400,260:drag 600 120,300:release,600:impulse"
hand_wheel6="150:drag 309.51871 220.07193,151:drag 309 700,200:drag 30 30,240:drag 990 400,280:release"
hand_chain4="150:drag 541.60114 128.12152,151:drag 1000 700,200:drag 20 20,240:drag 500 760,280:release"
# At rest: the bodies have landed and Woody has got up.
rest=900
# The picture: just after the bodies land, springs squashed.
shot=120

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# measure: every value, one "name value" a line, in a fixed order.
measure() {
    local s p frame crcs
    "$q16" --headless --frames $demo_frames --script-file tests/demo.script --size 320x240 \
        --crc-at "1$(seq -s '' -f ",%g" $demo_every $demo_every $demo_frames)" --hash --sound-crc --quiet |
        awk '$1 == "crc" { print "demo.crc." $2, $3; next } { print "demo." $1, $2 }'
    for s in $scenes; do
        for p in q16 float double; do
            "$q16" --scalar "$p" --headless --frames 1800 --scene "$s" --script "$impulses" --hash --quiet |
                awk -v n="$s.$p.hash" '{ print n, $2 }'
        done
    done
    for s in ragdoll wheel6 chain4; do
        script=hand_$s
        for p in q16 float double; do
            "$q16" --scalar "$p" --headless --frames 900 --scene "$s" --script "${!script}" --hash --quiet |
                awk -v n="$s.hand.$p.hash" '{ print n, $2 }'
        done
    done
    for s in $scenes; do
        "$q16" --headless --frames $rest --scene "$s" --size 128x64 --gray4 --keys gamepad \
            --screenshot-at $rest --out "$tmp/$s/board" --quiet
        frame=$(printf %06d $rest)
        echo "$s.board.png $(cksum < "$tmp/$s/board/frame-$frame.png" | awk '{ printf "%08x", $1 }')"
        crcs=$("$q16" --headless --frames $rest --scene "$s" --size 240x180 --script "60:impulse,600:impulse" \
            --crc-at "$(seq -s , 0 30 $rest)" --quiet) || return 1
        echo "$s.240x180.crc $(echo "$crcs" | cksum | awk '{ printf "%08x", $1 }')"
        "$q16" --headless --frames $shot --scene "$s" --size 320x240 \
            --screenshot-at $shot --out "$tmp/$s/shot" --quiet
        frame=$(printf %06d $shot)
        echo "$s.320x240.png $(cksum < "$tmp/$s/shot/frame-$frame.png" | awk '{ printf "%08x", $1 }')"
    done
}

for s in $scenes; do mkdir -p "$tmp/$s/board" "$tmp/$s/shot"; done
if ! measure > "$tmp/now"; then
    echo "FAIL golden: a run stopped (its message is above)"
    echo "0 passed, 1 failed"
    exit 1
fi

if [ $update -eq 1 ]; then
    {
        sed -n '/^#/p' "$golden" 2>/dev/null
        cat "$tmp/now"
    } > "$tmp/new"
    changes=$(awk 'NR == FNR { if ($1 !~ /^#/) old[$1] = $2; next }
                   !($1 in old) { print "  new  " $1 " " $2; next }
                   old[$1] != $2 { print "  " $1 ": " old[$1] " -> " $2 }
                   { seen[$1] = 1 }
                   END { for (n in old) if (!(n in seen)) print "  gone " n " " old[n] }' \
                  "$golden" "$tmp/now" 2>/dev/null)
    mv "$tmp/new" "$golden"
    if [ -n "$changes" ]; then echo "$golden: what changed"; echo "$changes"
    else echo "$golden: nothing changed"; fi
    exit 0
fi

[ -f "$golden" ] || { echo "FAIL golden: no $golden (make golden writes it)"; echo "0 passed, 1 failed"; exit 1; }
awk 'NR == FNR { if ($1 !~ /^#/ && NF) { want[$1] = $2; order[++n] = $1 } next }
     { got[$1] = $2 }
     END {
         for (i = 1; i <= n; i++) {
             k = order[i]
             if (!(k in got)) { print "FAIL " k ": golden " want[k] ", this build gives none"; failed++ }
             else if (got[k] != want[k]) { print "FAIL " k ": golden " want[k] ", this build " got[k]; failed++ }
             else passed++
         }
         for (k in got) if (!(k in want)) { print "FAIL " k ": this build gives " got[k] ", the golden file has none"; failed++ }
         print "ok   " passed " of " n " golden values"
         print passed + 0 " passed, " failed + 0 " failed"
         exit failed > 0
     }' "$golden" "$tmp/now"
