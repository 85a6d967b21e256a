#!/usr/bin/env bash
# board_test.sh: the Stellaris board under QEMU in real time, driven through
# QEMU's monitor (keys in, screen dumps out) and checked against the host.
# Usage: tests/boards/board_test.sh TOY.elf HOST_PROGRAM OLED_PPM
#   TOY.elf       build/cross/stellaris/toy.elf
#   HOST_PROGRAM  build/test/ballspring (its --gray4 screenshots)
#   OLED_PPM      build/test/oled_ppm (screen dump to PNG)
# With BOARD_PICTURE=FILE.png it only plays to Woody standing and saves the
# OLED there at the dump's size (make board-picture).
#
# What it relies on (QEMU 7.2's lm3s6965evb): the monitor's `sendkey KEY
# MS` holds a key MS milliseconds (10 if not given: too short for a 60 Hz
# poll) and keeps it released as long before the next queued key event,
# so keys sent back to back arrive one after another; `stop`
# and `cont` freeze and resume the board; `xp` reads its RAM; `screendump`
# writes a 512 x 256 P6 PPM, every panel pixel a 4 x 4 block. The board
# publishes the frame being drawn and the last frame on the panel
# (board_frame in hal/stellaris/toy.c): a dump taken while the board is
# stopped with the two equal shows exactly that frame, the host's
# --screenshot-at of the same number.
set -u
# shellcheck source=tests/boards/qemu_for.sh
. "$(dirname "$0")/qemu_for.sh"

elf=${1:?usage: tests/boards/board_test.sh TOY.elf HOST_PROGRAM OLED_PPM}
host=${2:?usage: tests/boards/board_test.sh TOY.elf HOST_PROGRAM OLED_PPM}
conv=${3:?usage: tests/boards/board_test.sh TOY.elf HOST_PROGRAM OLED_PPM}
keep=build/board-test       # the pictures of a failed check are kept here
rest_frame=600              # chain2 is still from frame 550 on (checked on the host)
dump_bytes=$((15 + 512 * 256 * 3))

passed=0 failed=0
ok() { echo "ok   $1"; passed=$((passed + 1)); }
fail() { echo "FAIL $1: $2"; failed=$((failed + 1)); }
finish() {
    echo "$passed passed, $failed failed"
    [ "$failed" -eq 0 ]
    exit
}

for f in "$elf" "$host" "$conv"; do
    [ -e "$f" ] || { echo "board_test: $f is missing"; fail setup "$f is missing"; finish; }
done
addr=$(arm-none-eabi-nm "$elf" | awk '$3 == "board_frame" { print $1 }')
[ -n "$addr" ] || { fail setup "no board_frame symbol in $elf"; finish; }

tmp=$(mktemp -d) || exit 2
qpid= catpid=
cleanup() {
    if [ -n "$qpid" ] && kill -0 "$qpid" 2>/dev/null; then
        printf 'quit\n' >&3 2>/dev/null
        for _ in 1 2 3 4 5 6 7 8 9 10; do kill -0 "$qpid" 2>/dev/null || break; sleep 0.1; done
        kill "$qpid" 2>/dev/null
        wait "$qpid" 2>/dev/null
    fi
    [ -n "$catpid" ] && kill "$catpid" 2>/dev/null
    exec 3>&- 2>/dev/null
    rm -rf "$tmp"
}
trap cleanup EXIT
trap 'echo "board_test: interrupted"; exit 1' INT TERM HUP

# ---- QEMU, headless, its monitor on a free local TCP port ----
start_qemu() {
    local try port
    for try in 1 2 3 4 5; do
        port=$((20000 + (RANDOM % 30000)))
        # Someone listening there already: take another.
        (exec 4<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null && continue
        # shellcheck disable=SC2046
        $(qemu_for stellaris) -kernel "$elf" -display none -serial none -icount shift=3,sleep=on \
            -semihosting-config enable=on,target=native \
            -monitor "tcp:127.0.0.1:$port,server,nowait" 2>"$tmp/log" &
        qpid=$!
        for _ in $(seq 50); do
            if ! kill -0 "$qpid" 2>/dev/null; then break; fi
            if exec 3<>"/dev/tcp/127.0.0.1/$port"; then
                cat <&3 >"$tmp/mon" &
                catpid=$!
                return 0
            fi 2>/dev/null
            sleep 0.1
        done
        kill "$qpid" 2>/dev/null
        wait "$qpid" 2>/dev/null
        qpid=
    done
    return 1
}

mon() { printf '%s\n' "$*" >&3; }

# frames: drawing, shown and the board's SysTick counts (see above) into
# $drawing, $shown and $ticks, through `xp`, whose answer is a line
# "ADDRESS: DRAWING SHOWN TICKS".
xp_seen=0
frames() {
    local n line
    if ! kill -0 "$qpid" 2>/dev/null; then
        fail qemu "QEMU exited early: $(tail -c 300 "$tmp/log" | tr '\n' ';')"
        finish
    fi
    mon "xp /3wx 0x$addr"
    for _ in $(seq 100); do
        n=$(tr -d '\r' <"$tmp/mon" | grep -ac "^0*$addr: ")
        if [ "$n" -gt "$xp_seen" ]; then
            xp_seen=$n
            line=$(tr -d '\r' <"$tmp/mon" | grep -a "^0*$addr: " | tail -n 1)
            read -r _ drawing shown ticks <<<"$line"
            drawing=$((drawing)) shown=$((shown)) ticks=$((ticks))
            return 0
        fi
        sleep 0.02
    done
    drawing=-1 shown=-1 ticks=0
    return 1
}

# wait_frame N: until the panel shows frame N or later (60 s at most).
wait_frame() {
    for _ in $(seq 600); do
        frames && [ "$shown" -ge "$1" ] && return 0
        sleep 0.1
    done
    return 1
}

presses() { grep -ac '^button ' "$tmp/log"; }

# wait_presses N: until the log holds N button lines (5 s at most).
wait_presses() {
    for _ in $(seq 100); do
        [ "$(presses)" -ge "$1" ] && return 0
        sleep 0.05
    done
    return 1
}

# dump FILE.ppm: a screen dump taken with the board stopped between two
# frames; $dumped is the frame it shows.
dump() {
    local size
    rm -f "$1"
    for _ in $(seq 40); do
        mon stop
        if frames && [ "$drawing" = "$shown" ]; then
            dumped=$shown
            mon "screendump $1"
            for _ in $(seq 100); do
                size=$(stat -c %s "$1" 2>/dev/null || echo 0)
                [ "$size" -eq "$dump_bytes" ] && break
                sleep 0.02
            done
            mon cont
            [ "$size" -eq "$dump_bytes" ] && return 0
            return 1
        fi
        mon cont
        sleep 0.03
    done
    return 1
}

# The presses so far as a host script, "F:NAME,...".
script() { awk '$1 == "button" { printf "%s%s:%s", sep, $2, $3; sep = "," }' "$tmp/log"; }

# host_shot FRAME OUT.png: the host's --gray4 picture of the log's replay.
host_shot() {
    local s args=()
    s=$(script)
    [ -n "$s" ] && args=(--script "$s")
    mkdir -p "$tmp/host"
    "$host" --headless --frames "$1" --size 128x64 --gray4 --keys gamepad "${args[@]}" --screenshot-at "$1" \
        --out "$tmp/host" 2>"$tmp/host.err" || return 1
    mv "$tmp/host/frame-$(printf %06d "$1").png" "$2"
}

# same_as_host NAME: dumps the screen and compares it, pixel for pixel (the
# same encoder writes both PNGs, so equal pixels are equal bytes), with
# the host's replay at that frame; a difference is described by --diff.
same_as_host() {
    local name=$1
    if ! dump "$tmp/$name.ppm"; then
        fail "$name" "no screen dump between two frames"
        return 1
    fi
    if ! "$conv" "$tmp/$name.ppm" "$tmp/$name.png" 2>"$tmp/conv.err"; then
        fail "$name" "screen dump: $(cat "$tmp/conv.err")"
        return 1
    fi
    if ! host_shot "$dumped" "$tmp/$name-host.png"; then
        fail "$name" "host replay failed: $(head -c 300 "$tmp/host.err")"
        return 1
    fi
    if ! cmp -s "$tmp/$name.png" "$tmp/$name-host.png"; then
        mkdir -p "$keep"
        cp "$tmp/$name.png" "$keep/$name-board.png"
        cp "$tmp/$name-host.png" "$keep/$name-host.png"
        fail "$name" "the panel at frame $dumped differs from the host's replay (script '$(script)'): $("$conv" --diff "$tmp/$name.png" "$tmp/$name-host.png" 2>&1 | head -n 1); $keep/$name-board.png against $keep/$name-host.png"
        return 1
    fi
    return 0
}

if ! start_qemu; then
    fail qemu "QEMU did not start with a monitor: $(head -c 300 "$tmp/log")"
    finish
fi

# ---- every line reads pressed from reset: press and release each once ----
wait_frame 1 || { fail boot "the board shows no frame: $(head -c 300 "$tmp/log")"; finish; }
for k in up down left right ctrl; do mon "sendkey $k 100"; done
frames
wait_frame $((shown + 75))   # 5 keys of 200 ms, and a little more
if [ "$(presses)" -eq 0 ]; then ok "unreleased_keys_ignored"
else fail "unreleased_keys_ignored" "the first press of a key that read pressed from reset was taken: $(grep -a '^button' "$tmp/log" | head -n 5 | tr '\n' ';')"; fi

if [ -n "${BOARD_PICTURE:-}" ]; then
    for _ in 1 2 3 4 5 6; do mon "sendkey right 100"; done
    wait_presses 6 && frames && wait_frame $((shown + 420)) && dump "$tmp/pic.ppm" &&
        "$conv" "$tmp/pic.ppm" "$BOARD_PICTURE" --full && echo "$BOARD_PICTURE: frame $dumped" ||
        fail picture "no picture of Woody"
    finish
fi

# ---- (d) 60 Hz, counted while chain2 comes to rest ----
# Against the board's own clock: its SysTick counts, which under -icount
# are virtual time (a fixed 8 ns an instruction, the host's sleep while the
# core sleeps), so a loaded host slows the run but not the count. The two
# readings are taken between frames (drawing == shown), where the board
# has just added a frame's wait to its count.
frames
f0=$shown k0=$ticks
wait_frame "$rest_frame"
frames
f1=$shown k1=$ticks
# Frames per second of board time, to a tenth: 60, give or take the frame
# or two a reading can fall across; far more if the pacing were gone.
rate=$(( (f1 - f0) * 125000000 / (((k1 - k0) & 0xFFFFFFFF) > 0 ? ((k1 - k0) & 0xFFFFFFFF) : 1) ))
if [ "$rate" -ge 590 ] && [ "$rate" -le 610 ]; then ok "paced_60hz ($((rate / 10)).$((rate % 10)) frames a board second over $((f1 - f0)) frames)"
else fail "paced_60hz" "$((rate / 10)).$((rate % 10)) frames a board second over $((f1 - f0)) frames, expected 59 to 61"; fi

# ---- (a) at rest: the panel is the host's --gray4 picture ----
mkdir -p "$tmp/rest"
"$host" --headless --frames $((rest_frame + 120)) --size 128x64 --gray4 \
    --screenshot-at "$rest_frame,$((rest_frame + 120))" --out "$tmp/rest" >/dev/null 2>&1
if cmp -s "$tmp/rest/frame-$(printf %06d $rest_frame).png" "$tmp/rest/frame-$(printf %06d $((rest_frame + 120))).png"
then
    same_as_host at_rest && ok "at_rest (frame $dumped)"
else
    fail at_rest "chain2 still moves on the host between frames $rest_frame and $((rest_frame + 120))"
fi
cp "$tmp/at_rest.png" "$tmp/last.png" 2>/dev/null

# ---- (b) each key does what it should ----
# key KEY HOLD NAME...: the press is logged with those names, the picture
# changes, and it is the host's replay of the log.
key() {
    local k=$1 hold=$2 name=$3 before got want
    shift 3
    before=$(presses)
    mon "sendkey $k $hold"
    want="$*"
    if ! wait_presses $((before + $#)); then
        fail "key_$name" "after 'sendkey $k' the log has $(($(presses) - before)) of $# presses ($want)"
        return
    fi
    sleep $(( (hold + 99) / 1000 )).$(( ((hold + 99) % 1000) / 100 ))  # released
    got=$(grep -a '^button ' "$tmp/log" | tail -n +$((before + 1)) | awk '{ printf "%s%s", sep, $3; sep = " " }')
    if [ "$got" != "$want" ]; then
        fail "key_$name" "'sendkey $k' logged '$got', expected '$want'"
        return
    fi
    frames
    wait_frame $((shown + 20))
    same_as_host "key_$name" || return
    if cmp -s "$tmp/key_$name.png" "$tmp/last.png"; then
        fail "key_$name" "the picture did not change"
        return
    fi
    cp "$tmp/key_$name.png" "$tmp/last.png"
    ok "key_$name ($k: $want, frame $dumped as on the host)"
}
key right 100 next next
key ctrl 100 impulse impulse
key left 100 restart restart
key down 100 scale_down scale_down
key up 100 scale_up scale_up
key ctrl 1500 help impulse help

# ---- (c) a quick series: seven presses, ten a second, none lost or doubled ----
before=$(presses)
for _ in 1 2 3 4 5 6 7; do mon "sendkey right 50"; done
wait_presses $((before + 7))
sleep 0.5   # a doubled press would come after the last
frames
wait_frame $((shown + 10))
series=$(grep -a '^button ' "$tmp/log" | tail -n +$((before + 1)))
if [ "$(printf '%s\n' "$series" | grep -c ' next$')" -eq 7 ] && [ "$(printf '%s\n' "$series" | wc -l)" -eq 7 ]; then
    if same_as_host quick_series; then ok "quick_series (7 presses, 7 logged, frame $dumped as on the host)"; fi
else
    fail quick_series "7 presses of right logged as: $(printf '%s' "$series" | tr '\n' ';')"
fi

finish
