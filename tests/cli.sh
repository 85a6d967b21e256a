#!/usr/bin/env bash
# cli.sh: checks the built program's command line from outside: hashes, error
# messages and exit status, trace CSV, screenshots, output paths and
# signals. Usage: tests/cli.sh PROGRAM [LAB]   (LAB: build/lab/lab, whose
# bench argument is checked too)
set -u

prog=${1:?usage: tests/cli.sh PROGRAM [LAB]}
lab=${2:-}
case $prog in /*) ;; *) prog=$PWD/$prog ;; esac
if [ ! -x "$prog" ]; then
    echo "cli.sh: $prog is not an executable" >&2
    exit 2
fi

tmp=$(mktemp -d) || exit 2
trap 'chmod -R u+w "$tmp" 2>/dev/null; rm -rf "$tmp"' EXIT

passed=0
failed=0
ok() { echo "ok   $1"; passed=$((passed + 1)); }
fail() { echo "FAIL $1: $2"; failed=$((failed + 1)); }

# A watchdog, so that a run that hangs fails its check instead of the suite.
watchdog=
if command -v timeout >/dev/null 2>&1; then watchdog="timeout 120"; fi

# Runs the program; leaves stdout in $tmp/out, stderr in $tmp/err, status in $rc.
run() {
    $watchdog "$prog" "$@" >"$tmp/out" 2>"$tmp/err"
    rc=$?
}

one_line() { tr -d '\n' <"$tmp/err" | head -c 300; }

# ---- hashes ----

run --headless --frames 600 --scene ragdoll --seed 7 --script 60:impulse --hash
h1=$(cat "$tmp/out") rc1=$rc
run --headless --frames 600 --scene ragdoll --seed 7 --script 60:impulse --hash
h2=$(cat "$tmp/out")
if [ "$rc1" = 0 ] && [ "$rc" = 0 ] && [ "$h1" = "$h2" ]; then ok "hash_repeatable"
else fail "hash_repeatable" "status $rc1/$rc, '$h1' vs '$h2'"; fi

run --headless --frames 600 --scene ragdoll --seed 1 --script 60:impulse --hash
s1=$(cat "$tmp/out")
run --headless --frames 600 --scene ragdoll --seed 2 --script 60:impulse --hash
s2=$(cat "$tmp/out")
if [ -n "$s1" ] && [ -n "$s2" ] && [ "$s1" != "$s2" ]; then ok "hash_depends_on_seed"
else fail "hash_depends_on_seed" "seed 1 '$s1', seed 2 '$s2'"; fi

# The impulse must change the run, or the script is not being applied.
run --headless --frames 600 --scene ragdoll --seed 1 --hash
s3=$(cat "$tmp/out")
if [ -n "$s1" ] && [ "$s3" != "$s1" ]; then ok "hash_depends_on_script"
else fail "hash_depends_on_script" "with and without the impulse: '$s1'"; fi

# Each output is one line, "hash" and eight lower-case hex digits (several
# runs, so a missing zero pad has a fair chance to show).
bad=
for s in "$h1" "$s1" "$s2" "$s3"; do
    if [ "$(printf '%s\n' "$s" | wc -l)" != 1 ] || ! printf '%s\n' "$s" | grep -Eq '^hash [0-9a-f]{8}$'; then
        bad="$bad '$s'"
    fi
done
for scene in chain2 chain3 chain4 wheel4 wheel5 wheel6; do
    run --headless --frames 30 --scene $scene --hash
    if ! grep -Eq '^hash [0-9a-f]{8}$' "$tmp/out" || [ "$(wc -l <"$tmp/out")" != 1 ]; then bad="$bad $scene:'$(cat "$tmp/out")'"; fi
done
if [ -z "$bad" ]; then ok "hash_format"; else fail "hash_format" "$bad"; fi

# A success says only what it did, on one line of stderr (no warning, no noise).
if [ "$(wc -l <"$tmp/err")" = 1 ] && grep -q '^ballspring: ran 30 frames, Wheel6 at the end; wrote no file$' "$tmp/err"; then
    ok "success_says_only_what_it_did"
else fail "success_says_only_what_it_did" "stderr: $(one_line)"; fi

# ---- errors: status 2, one "ballspring: " line naming the problem, nothing left behind ----

printf 'x\n' >"$tmp/afile"
mkdir "$tmp/eshots"
# A fake ELF header: control bytes and NULs, as in any binary file.
printf '\177ELF\002\001\001\000\000\000\000\000\000\000\000\000\002\000>\000' >"$tmp/elf.bin"
# Text, then a line of NUL bytes: binary, though each part alone looks fine.
printf '10 help\n\000\000\000\000\000\000\n20 next\n' >"$tmp/nul.txt"
# 200 noise bytes from a fixed LCG (not /dev/urandom: the outcome must not
# depend on the draw).
x=12345
for ((i = 0; i < 200; i++)); do
    x=$(((x * 1103515245 + 12345) % 2147483648))
    printf "\\$(printf %03o $(((x >> 16) % 256)))"
done >"$tmp/random.bin"

# expect_error NAME TEXT ARGS...: TEXT must appear in the message.
expect_error() {
    local name=$1 want=$2 lines
    shift 2
    rm -f "$tmp/e.csv" "$tmp/e.csv.tmp" "$tmp"/eshots/*
    run "$@"
    lines=$(wc -l <"$tmp/err")
    if [ "$rc" != 2 ]; then fail "$name" "status $rc, want 2; stderr: $(one_line)"
    elif [ "$lines" != 1 ] || [ "$(tail -c 1 "$tmp/err" | od -An -c | tr -d ' ')" != '\n' ]; then
        fail "$name" "$lines lines on stderr, want 1: $(one_line)"
    elif [ "$(head -c 12 "$tmp/err")" != "ballspring: " ]; then fail "$name" "does not start 'ballspring: ': $(one_line)"
    elif ! grep -qF -- "$want" "$tmp/err"; then fail "$name" "message lacks '$want': $(one_line)"
    elif [ -s "$tmp/out" ]; then fail "$name" "printed on stdout: $(head -c 100 "$tmp/out")"
    elif [ -e "$tmp/e.csv" ] || [ -e "$tmp/e.csv.tmp" ]; then fail "$name" "left a trace file behind"
    elif [ -n "$(ls -A "$tmp/eshots")" ]; then fail "$name" "left files in --out: $(ls -A "$tmp/eshots" | tr '\n' ' ')"
    else ok "$name"; fi
}

# Every run also asks for a trace and a screenshot, to see neither is left.
T=(--trace "$tmp/e.csv" --screenshot-at 0 --out "$tmp/eshots" --hash)
expect_error "error_unknown_option" "argument 4" --headless --frames 10 --bogus "${T[@]}"
expect_error "error_unknown_option_named" "'--bogus'" --headless --frames 10 --bogus "${T[@]}"
expect_error "error_unknown_scene" "'chain9'" --headless --frames 10 --scene chain9 "${T[@]}"
expect_error "error_unknown_button" "'jump'" --headless --frames 10 --script 5:help,6:jump "${T[@]}"
expect_error "error_unknown_button_item" "item 2" --headless --frames 10 --script 5:help,6:jump "${T[@]}"
expect_error "error_bad_frames_value" "'12x'" --headless --frames 12x "${T[@]}"
expect_error "error_frames_zero" "'0'" --headless --frames 0 "${T[@]}"
expect_error "error_frames_huge" "argument 3" --headless --frames 99999999999999999999 "${T[@]}"
expect_error "error_script_frame_zero" "item 1" --headless --frames 10 --script 0:help "${T[@]}"
expect_error "error_script_frame_negative" "item 1, column 1" --headless --frames 10 --script -5:help "${T[@]}"
expect_error "error_script_frame_huge" "over the limit" --headless --frames 10 --script 99999999999999999999:help "${T[@]}"
expect_error "error_script_frame_word" "item 2" --headless --frames 10 --script 5:help,five:help "${T[@]}"
expect_error "error_decreasing_frames" "item 2" --headless --frames 100 --script 60:help,30:help "${T[@]}"
expect_error "error_script_beyond_frames" "60" --headless --frames 50 --script 60:help "${T[@]}"
expect_error "error_screenshot_beyond_frames" "51" --headless --frames 50 --screenshot-at 51 --trace "$tmp/e.csv"
expect_error "error_screenshot_bad_item" "item 2" --headless --frames 50 --screenshot-at 0,x --trace "$tmp/e.csv"
expect_error "error_screenshot_frame_huge" "item 1 '99999999999999999999'" --headless --frames 50 --screenshot-at 99999999999999999999 "${T[@]}"
expect_error "error_screenshot_decreasing" "item 2: frame 3 comes before frame 5" --headless --frames 50 --screenshot-at 5,3 --out "$tmp/eshots" --trace "$tmp/e.csv"
expect_error "error_crc_decreasing" "--crc-at item 3: frame 2 comes before frame 9" --headless --frames 50 --crc-at 1,9,2 "${T[@]}"
expect_error "error_drag_no_y" "item 2, column 17: drag wants X and Y" --headless --frames 10 --script "5:help,6:drag 10" "${T[@]}"
expect_error "error_drag_word" "X 'left'" --headless --frames 10 --script "6:drag left 20" "${T[@]}"
expect_error "error_drag_outside" "from 0 to 768" --headless --frames 10 --script "6:drag 20 800" "${T[@]}"
printf '5 help\n6 drag 10 20\n7 drag 10 y\n' >"$tmp/drag.txt"
expect_error "error_drag_in_file" "$tmp/drag.txt:3, column 11: drag Y 'y'" --headless --frames 10 --script-file "$tmp/drag.txt" "${T[@]}"
expect_error "error_script_file_missing" "$tmp/nope.txt" --headless --frames 10 --script-file "$tmp/nope.txt" "${T[@]}"
expect_error "error_script_file_binary" "$tmp/elf.bin" --headless --frames 10 --script-file "$tmp/elf.bin" "${T[@]}"
expect_error "error_script_file_nul_bytes" "$tmp/nul.txt" --headless --frames 30 --script-file "$tmp/nul.txt" "${T[@]}"
expect_error "error_script_file_random_bytes" "$tmp/random.bin" --headless --frames 10 --script-file "$tmp/random.bin" "${T[@]}"
expect_error "error_script_file_is_program" "$prog" --headless --frames 10 --script-file "$prog" "${T[@]}"
printf '10 h\377elp\n' >"$tmp/ff.txt"
expect_error "error_script_file_not_utf8" "$tmp/ff.txt:1, column 5: byte 0xff" --headless --frames 30 --script-file "$tmp/ff.txt" "${T[@]}"
# Endless NULs: named at the first byte, and the read stops there (no hang).
expect_error "error_script_file_dev_zero" "/dev/zero:1, column 1: byte 0x00" --headless --frames 10 --script-file /dev/zero "${T[@]}"
# Unreadable: a directory, and a path through a regular file (both fail
# for root too, unlike mode 000).
expect_error "error_script_file_is_dir" "$tmp/eshots: Is a directory" --headless --frames 10 --script-file "$tmp/eshots" "${T[@]}"
expect_error "error_script_file_under_a_file" "$tmp/afile/s.txt: Not a directory" --headless --frames 10 --script-file "$tmp/afile/s.txt" "${T[@]}"
printf '50 help\n40 next\n' >"$tmp/down.txt"
expect_error "error_script_file_decreasing" "$tmp/down.txt:2, column 1: frame 40 comes before frame 50" --headless --frames 60 --script-file "$tmp/down.txt" "${T[@]}"
printf '# ok\n10 help\n\n20 jump\n' >"$tmp/badline.txt"
expect_error "error_script_file_line" "$tmp/badline.txt:4" --headless --frames 30 --script-file "$tmp/badline.txt" "${T[@]}"
expect_error "error_size_zero" "'0x0'" --headless --frames 10 --size 0x0 "${T[@]}"
expect_error "error_size_huge" "'9999x9999'" --headless --frames 10 --size 9999x9999 "${T[@]}"
expect_error "error_size_zero_width" "'0x240'" --headless --frames 10 --size 0x240 "${T[@]}"
expect_error "error_size_over_limit" "from 1 to 4096" --headless --frames 10 --size 4097x480 "${T[@]}"
expect_error "error_size_star" "'640*480'" --headless --frames 10 --size '640*480' "${T[@]}"
expect_error "error_seed_range" "'4294967296'" --headless --frames 10 --seed 4294967296 "${T[@]}"
expect_error "error_frames_missing" "--frames" --headless --trace "$tmp/e.csv" --hash
expect_error "error_frames_value_missing" "argument 2" --headless --frames
expect_error "error_hash_needs_headless" "--headless" --hash
expect_error "error_out_missing" "--out $tmp/nodir: No such file" --headless --frames 10 --screenshot-at 5 --out "$tmp/nodir" --trace "$tmp/e.csv"
expect_error "error_out_is_a_file" "--out $tmp/afile: not a directory" --headless --frames 10 --screenshot-at 5 --out "$tmp/afile" --trace "$tmp/e.csv"
# Root ignores chmod 555, so "cannot write" is a path below a regular file.
expect_error "error_out_under_a_file" "--out $tmp/afile/sub: Not a directory" --headless --frames 10 --screenshot-at 5 --out "$tmp/afile/sub" --trace "$tmp/e.csv"
# A scripted screenshot needs --out as much as --screenshot-at does.
expect_error "error_out_for_scripted_screenshot" "--out $tmp/nodir" --headless --frames 10 --script 5:screenshot --out "$tmp/nodir" --trace "$tmp/e.csv"
expect_error "error_trace_dir_missing" "$tmp/nodir/t.csv" --headless --frames 10 --trace "$tmp/nodir/t.csv"
if [ "$(id -u)" != 0 ]; then
    mkdir "$tmp/ro" && chmod 555 "$tmp/ro"
    expect_error "error_out_not_writable" "--out $tmp/ro: Permission denied" --headless --frames 10 --screenshot-at 0 --out "$tmp/ro" --trace "$tmp/e.csv"
    if [ -n "$(ls -A "$tmp/ro")" ]; then fail "error_out_not_writable_clean" "left $(ls -A "$tmp/ro")"; fi
else
    echo "note: running as root, chmod 555 cannot stop writes; the path-under-a-file case stands in"
fi

# ---- trace CSV ----

# check_trace NAME FILE FRAMES POINTS: header, row count, every frame with
# every point once, at least 4 decimals, and every ball inside the window.
check_trace() {
    local name=$1 f=$2 frames=$3 points=$4 rows why
    if [ ! -f "$f" ]; then fail "$name" "no trace file"; return; fi
    if [ "$(head -n 1 "$f")" != "frame,body,point,x,y,r" ]; then
        fail "${name}_header" "header '$(head -n 1 "$f")'"
    else ok "${name}_header"; fi
    rows=$(($(wc -l <"$f") - 1))
    if [ "$rows" = $(((frames + 1) * points)) ]; then ok "${name}_rows"
    else fail "${name}_rows" "$rows rows, want ($frames + 1) * $points = $(((frames + 1) * points))"; fi
    why=$(awk -F, -v frames="$frames" -v points="$points" '
        NR == 1 { next }
        NF != 6 { print "line " NR ": " NF " fields"; exit }
        $4 !~ /^-?[0-9]+\.[0-9][0-9][0-9][0-9]+$/ || $5 !~ /^-?[0-9]+\.[0-9][0-9][0-9][0-9]+$/ {
            print "line " NR ": fewer than 4 decimals: " $0; exit }
        $1 !~ /^[0-9]+$/ || $1 + 0 > frames { print "line " NR ": bad frame " $1; exit }
        { n[$1 + 0]++; key = $1 "," $2 "," $3; if (key in seen) { print "line " NR ": repeats " key; exit } seen[key] = 1 }
        { x = $4 + 0; y = $5 + 0; r = $6 + 0
          if (r <= 0 || x < r || x > 1024 - r || y < r || y > 768 - r) {
              print "line " NR ": ball outside the window: " $0; exit } }
        END { for (i = 0; i <= frames; i++) if (n[i] != points) { print "frame " i ": " n[i] + 0 " rows, want " points; exit } }
    ' "$f")
    if [ -z "$why" ]; then ok "${name}_rows_valid"; else fail "${name}_rows_valid" "$why"; fi
}

run --headless --frames 300 --trace "$tmp/t.csv"
if [ "$rc" = 0 ]; then ok "trace_chain2_runs"; else fail "trace_chain2_runs" "status $rc: $(one_line)"; fi
check_trace "trace_chain2" "$tmp/t.csv" 300 4
if [ ! -e "$tmp/t.csv.tmp" ]; then ok "trace_no_tmp_left"; else fail "trace_no_tmp_left" "t.csv.tmp remains"; fi

# Harder cases: two kicks to the ragdoll (14 points), a shrunken wheel pair.
run --headless --frames 900 --scene ragdoll --seed 3 --script 60:impulse,300:impulse --trace "$tmp/r.csv"
check_trace "trace_ragdoll" "$tmp/r.csv" 900 14
run --headless --frames 600 --scene wheel6 --seed 5 --script 1:scale_down,2:scale_down,100:impulse --trace "$tmp/w.csv"
check_trace "trace_wheel6_scaled" "$tmp/w.csv" 600 14

# ---- screenshots ----

mkdir "$tmp/shots"
run --headless --frames 10 --screenshot-at 0,10 --out "$tmp/shots" --size 320x240
if [ "$rc" = 0 ]; then ok "screenshot_runs"; else fail "screenshot_runs" "status $rc: $(one_line)"; fi
for f in frame-000000.png frame-000010.png; do
    p=$tmp/shots/$f
    if [ ! -f "$p" ]; then fail "screenshot_$f" "missing"; continue; fi
    if command -v file >/dev/null 2>&1; then
        if file "$p" | grep -q "PNG image data, 320 x 240"; then ok "screenshot_$f"
        else fail "screenshot_$f" "$(file "$p")"; fi
    else
        # No file(1): the signature and IHDR width/height by hand.
        sig=$(head -c 24 "$p" | od -An -tx1 | tr -d ' \n')
        if [ "$sig" = "89504e470d0a1a0a0000000d4948445200000140000000f0" ]; then ok "screenshot_$f"
        else fail "screenshot_$f" "header $sig"; fi
    fi
done
n=$(ls -A "$tmp/shots" | wc -l)
if [ "$n" = 2 ]; then ok "screenshot_only_two_files"; else fail "screenshot_only_two_files" "$(ls -A "$tmp/shots" | tr '\n' ' ')"; fi
if ! cmp -s "$tmp/shots/frame-000000.png" "$tmp/shots/frame-000010.png"; then ok "screenshot_frames_differ"
else fail "screenshot_frames_differ" "frame 0 and frame 10 are the same image"; fi

# Drawn as changes (the default) or whole, the same pictures, byte for byte:
# impulses, the help shown and hidden, a scale change, the next scene.
mkdir "$tmp/full-shots" "$tmp/changed-shots"
R=(--headless --frames 420 --scene chain4 --size 200x150 --screenshot-at 1,29,60,95,130,200,260,331,420
   --script 30:impulse,61:help,96:help,150:scale_down,200:impulse,250:next,330:help,400:restart)
run "${R[@]}" --out "$tmp/full-shots" --redraw full
rfull=$rc
run "${R[@]}" --out "$tmp/changed-shots" --redraw changed
differ=
for p in "$tmp/full-shots"/*.png; do
    cmp -s "$p" "$tmp/changed-shots/$(basename "$p")" || differ="$differ $(basename "$p")"
done
if [ "$rfull" = 0 ] && [ "$rc" = 0 ] && [ "$(ls "$tmp/full-shots" | wc -l)" = 9 ] && [ -z "$differ" ]; then
    ok "redraw_full_and_changed_same_pictures"
else fail "redraw_full_and_changed_same_pictures" "status $rfull/$rc, differ:${differ:- none}"; fi
expect_error "error_redraw_value" "--redraw 'some' is not 'full' or 'changed'" --headless --frames 10 --redraw some "${T[@]}"

# Disk full: the PNG's name is a symlink (made here) to /dev/full, which is
# written through, never renamed over (the link stays a link).
if [ -w /dev/full ]; then
    mkdir "$tmp/full"
    ln -s /dev/full "$tmp/full/frame-000010.png"
    rm -f "$tmp/e.csv"
    run --headless --frames 10 --screenshot-at 0,10 --out "$tmp/full" --trace "$tmp/e.csv"
    if [ "$rc" = 2 ] && [ "$(wc -l <"$tmp/err")" = 1 ] && grep -q "frame-000010.png: No space left" "$tmp/err"; then ok "screenshot_disk_full_error"
    else fail "screenshot_disk_full_error" "status $rc: $(one_line)"; fi
    if [ -L "$tmp/full/frame-000010.png" ] && [ -c /dev/full ] && [ "$(ls -A "$tmp/full" | wc -l)" = 2 ]; then
        ok "screenshot_disk_full_no_file"
    else fail "screenshot_disk_full_no_file" "left: $(ls -A "$tmp/full" | tr '\n' ' ')"; fi
    if [ ! -e "$tmp/e.csv" ] && [ ! -e "$tmp/e.csv.tmp" ]; then ok "screenshot_disk_full_no_trace"
    else fail "screenshot_disk_full_no_trace" "trace left behind"; fi
else
    echo "note: no writable /dev/full; disk-full check skipped"
fi
expect_error "error_gray4_twice" "argument 5: --gray4 given twice" --headless --frames 10 --gray4 --gray4 "${T[@]}"
expect_error "error_gray4_value" "argument 5: unknown option '16'" --headless --frames 10 --gray4 16 "${T[@]}"
expect_error "error_gray4_no_screenshot" "--gray4 changes screenshots, and this run takes none" --headless --frames 10 --gray4 --trace "$tmp/e.csv" --hash

# ---- live: a failed screenshot is shown and the toy goes on ----

# In a pseudo-terminal (script(1)): 'p' with --out under a regular file, then
# 'q'. The reason must be on the status line of the frames after it, and the
# toy must quit normally. The pauses let the terminal open before the keys.
if command -v script >/dev/null 2>&1 && script -qec true /dev/null >/dev/null 2>&1; then
    (sleep 2; printf p; sleep 1; printf q; sleep 1) |
        $watchdog script -qec "stty cols 200 rows 30; '$prog' --out '$tmp/afile/sub'" "$tmp/live.log" >/dev/null 2>&1
    rc=$?
    shown=$(grep -aoF "cannot write $tmp/afile/sub/screenshot-001.png: Not a directory  Chain2" "$tmp/live.log" | wc -l)
    if [ "$rc" = 0 ] && [ "$shown" -gt 1 ]; then ok "live_screenshot_failure_shown"
    else fail "live_screenshot_failure_shown" "status $rc, message on $shown frames"; fi

    # The help as text naming the keys, the scale at its limits said on the
    # status line, 256 colours unless the terminal says 24-bit, the sound
    # written on quitting.
    (sleep 2; printf h; sleep 0.5; printf '\033[A'; sleep 0.5; printf '\033[B'; sleep 0.3; printf '\033[B'; sleep 0.3; printf '\033[B'; sleep 0.5; printf q; sleep 1) |
        TERM=xterm-256color COLORTERM= $watchdog script -qec "stty cols 100 rows 30; '$prog' --sound-out '$tmp/live.wav'" \
        "$tmp/live2.log" >/dev/null 2>&1
    rc=$?
    missing=
    for want in "h ? F1       this help" "r Backspace  restart" "mouse        grab, throw" \
                "scale 1 is the largest already" "scale 16/25 is the smallest already"; do
        grep -aqF "$want" "$tmp/live2.log" || missing="$missing '$want'"
    done
    if [ "$rc" = 0 ] && [ -z "$missing" ]; then ok "live_help_text_and_scale_limits"
    else fail "live_help_text_and_scale_limits" "status $rc, missing:$missing"; fi
    if grep -aq '38;5;' "$tmp/live2.log" && ! grep -aq '38;2;' "$tmp/live2.log"; then ok "live_256_colours"
    else fail "live_256_colours" "TERM=xterm-256color without COLORTERM sent 24-bit colour"; fi
    size=$(stat -c %s "$tmp/live.wav" 2>/dev/null || echo 0)
    if [ "$size" -gt 44 ] && [ $(((size - 44) % 256)) = 0 ] && [ ! -e "$tmp/live.wav.tmp" ]; then ok "live_sound_out"
    else fail "live_sound_out" "$size bytes"; fi
    # Ctrl-C ends the toy (status 130: by the signal) with no sound file,
    # whole or half, and the terminal given back.
    leave=$'\e[?1049l'
    mkdir "$tmp/int"
    (sleep 2; printf '\003'; sleep 1) |
        $watchdog script -qec "stty cols 100 rows 30; '$prog' --sound-out '$tmp/int/int.wav'" "$tmp/live4.log" >/dev/null 2>&1
    rc=$?
    if [ "$rc" = 130 ] && [ -z "$(ls -A "$tmp/int")" ] && grep -aq 'Chain2' "$tmp/live4.log" && grep -aqF "$leave" "$tmp/live4.log"; then
        ok "live_interrupt_leaves_no_sound_file"
    else fail "live_interrupt_leaves_no_sound_file" "status $rc, left: $(ls -A "$tmp/int")"; fi
    # A WAV that cannot be opened: said where it can be read, not on the
    # alternate screen that is wiped as the toy ends.
    (sleep 2; printf q; sleep 1) |
        $watchdog script -qec "stty cols 100 rows 30; '$prog' --sound-out '$tmp/nodir/x.wav'" "$tmp/live5.log" >/dev/null 2>&1
    rc=$?
    log=$(cat -v "$tmp/live5.log")
    after=${log##*"$(printf '%s' "$leave" | cat -v)"}
    if [ "$rc" = 2 ] && printf '%s' "$after" | grep -q "ballspring: --sound-out $tmp/nodir/x.wav: No such file"; then ok "live_file_error_seen"
    else fail "live_file_error_seen" "status $rc; after the terminal was given back: '$(printf '%s' "$after" | tail -c 200)'"; fi
    # A CSI parameter of 11 digits (signed overflow before): ignored, the
    # toy goes on and quits normally, the terminal given back last.
    (sleep 2; printf '\033[99999999999A\033[1111111111111111~'; sleep 1; printf q; sleep 1) |
        $watchdog script -qec "stty cols 100 rows 30; '$prog'" "$tmp/live6.log" >/dev/null 2>&1
    rc=$?
    log=$(cat -v "$tmp/live6.log")
    after=${log##*"$(printf '%s' "$leave" | cat -v)"}
    if [ "$rc" = 0 ] && grep -aqF "$leave" "$tmp/live6.log" && ! printf '%s' "$after" | grep -qF '^['; then ok "live_huge_csi_parameter"
    else fail "live_huge_csi_parameter" "status $rc, $(grep -acF "$leave" "$tmp/live6.log") restores: $(tail -c 200 "$tmp/live6.log" | cat -v)"; fi
    (sleep 2; printf q; sleep 1) |
        TERM=xterm-256color COLORTERM=truecolor $watchdog script -qec "stty cols 100 rows 30; '$prog'" "$tmp/live3.log" >/dev/null 2>&1
    if grep -aq '38;2;' "$tmp/live3.log"; then ok "live_24bit_colours"
    else fail "live_24bit_colours" "COLORTERM=truecolor did not get 24-bit colour"; fi
else
    echo "note: no script(1); live screenshot check skipped"
fi

# ---- the pointer in scripts ----

# A grab changes the run; a release with nothing pressed changes nothing;
# "F:name" and "F name" are one syntax, inline and in files.
run --headless --frames 300 --scene chain4 --hash
none=$(cat "$tmp/out")
run --headless --frames 300 --scene chain4 --script "1:drag 488 318,2:drag 700 690,200:release" --hash
grabbed=$(cat "$tmp/out") grc=$rc
run --headless --frames 300 --scene chain4 --script "1 drag 488.0 318,2 drag 700 690.000,200 release" --hash
spaced=$(cat "$tmp/out")
run --headless --frames 300 --scene chain4 --script "100:release" --hash
if [ "$grc" = 0 ] && [ "$grabbed" != "$none" ] && [ "$spaced" = "$grabbed" ] && [ "$(cat "$tmp/out")" = "$none" ]; then
    ok "script_pointer_events"
else fail "script_pointer_events" "status $grc: none '$none', grabbed '$grabbed', spaced '$spaced', release '$(cat "$tmp/out")'"; fi
# Pressed in empty sky, nothing is grabbed, but the pointer is in the hash.
run --headless --frames 300 --scene chain4 --script "1:drag 512 700" --hash
if [ "$(cat "$tmp/out")" != "$none" ]; then ok "hash_covers_the_pointer"
else fail "hash_covers_the_pointer" "a press in the sky left the hash at '$none'"; fi

# ---- script file against inline ----

printf '# the same as --script 60:impulse,120:scale_down,300:impulse\n\n60 impulse\n   # indented comment\n\t\n120\tscale_down   # trailing\r\n300:impulse\n' >"$tmp/s.txt"
run --headless --frames 600 --scene ragdoll --seed 9 --script-file "$tmp/s.txt" --hash
fh=$(cat "$tmp/out") frc=$rc
run --headless --frames 600 --scene ragdoll --seed 9 --script 60:impulse,120:scale_down,300:impulse --hash
ih=$(cat "$tmp/out")
if [ "$frc" = 0 ]; then ok "script_file_runs"; else fail "script_file_runs" "status $frc"; fi
if [ -n "$fh" ] && [ "$fh" = "$ih" ]; then ok "script_file_equals_inline"
else fail "script_file_equals_inline" "file '$fh', inline '$ih'"; fi

# ---- --gray4: the boards' 16-grey panel picture ----

mkdir -p "$tmp/g4" "$tmp/rgb"
run --headless --frames 40 --scene wheel5 --size 128x64 --gray4 --screenshot-at 40 --script 40:screenshot --out "$tmp/g4"
g4rc=$rc
run --headless --frames 40 --scene wheel5 --size 128x64 --screenshot-at 40 --out "$tmp/rgb"
kind=$(file -b "$tmp/g4/frame-000040.png" 2>/dev/null)
if [ "$g4rc" = 0 ] && [ "${kind#PNG image data, 128 x 64, 8-bit/color RGB}" != "$kind" ]; then ok "gray4_png"
else fail "gray4_png" "status $g4rc, '$kind'"; fi
if [ -s "$tmp/rgb/frame-000040.png" ] && ! cmp -s "$tmp/g4/frame-000040.png" "$tmp/rgb/frame-000040.png"; then
    ok "gray4_differs_from_colour"
else fail "gray4_differs_from_colour" "the --gray4 PNG is the colour one (or missing)"; fi
# A scripted screenshot goes through the same conversion as --screenshot-at.
if [ -s "$tmp/g4/screenshot-001.png" ] && cmp -s "$tmp/g4/screenshot-001.png" "$tmp/g4/frame-000040.png"; then
    ok "gray4_scripted_screenshot"
else fail "gray4_scripted_screenshot" "screenshot-001.png is not frame-000040.png"; fi

# ---- --help, --version, the summary ----

run --help
if [ "$rc" = 0 ] && [ ! -s "$tmp/err" ] && grep -q '^usage: ballspring' "$tmp/out"; then
    missing=
    # Every option the parser takes, named in the usage with its range or default.
    for o in --scene --seed --size --out --sound-out --headless --frames --script --script-file --trace \
             --hash --screenshot-at --crc-at --sound-crc --gray4 --redraw --quiet --help --version; do
        grep -q -- "^  $o\b\|, $o\b" "$tmp/out" || missing="$missing $o"
    done
    grep -q 'default chain2' "$tmp/out" && grep -q '0 to 4294967295 (default 1)' "$tmp/out" &&
        grep -q '1 to 4096 (default 640x480)' "$tmp/out" || missing="$missing (a range or default)"
    grep -q '^  Space  *impulse$' "$tmp/out" && grep -q '^  q Esc  *quit$' "$tmp/out" || missing="$missing (the keys)"
    if [ -z "$missing" ]; then ok "help_lists_every_option"; else fail "help_lists_every_option" "missing:$missing"; fi
else fail "help_lists_every_option" "status $rc, stderr '$(one_line)', first line '$(head -n 1 "$tmp/out")'"; fi
run --seed 3 --help --no-such-option
if [ "$rc" = 0 ] && grep -q '^usage:' "$tmp/out"; then ok "help_ends_the_parse"
else fail "help_ends_the_parse" "status $rc"; fi
run --version
if [ "$rc" = 0 ] && grep -Eq '^ballspring [0-9]+\.[0-9]+$' "$tmp/out" && [ "$(wc -l <"$tmp/out")" = 1 ]; then ok "version"
else fail "version" "status $rc, '$(cat "$tmp/out")'"; fi
run --hepl
if [ "$rc" = 2 ] && grep -q "unknown option '--hepl' (see --help)" "$tmp/err"; then ok "unknown_option_points_to_help"
else fail "unknown_option_points_to_help" "status $rc, '$(one_line)'"; fi

# A headless run says on stderr what it did, and stdout keeps only the numbers.
mkdir -p "$tmp/sum"
(cd "$tmp/sum" && $watchdog "$prog" --headless --frames 30 --screenshot-at 10,30 --size 64x48 --hash \
    --trace t.csv >"$tmp/out" 2>"$tmp/err")
rc=$?
if [ "$rc" = 0 ] && grep -Eq '^hash [0-9a-f]{8}$' "$tmp/out" && [ "$(wc -l <"$tmp/out")" = 1 ] &&
   [ "$(wc -l <"$tmp/err")" = 1 ] && grep -q '^ballspring: ran 30 frames' "$tmp/err" &&
   grep -q '2 PNGs in \. (the current directory' "$tmp/err" && grep -q 'the trace in t.csv' "$tmp/err" &&
   [ -s "$tmp/sum/frame-000030.png" ]; then ok "headless_summary"
else fail "headless_summary" "status $rc, stdout '$(tr '\n' ' ' <"$tmp/out")', stderr '$(one_line)'"; fi
run --headless --frames 20 --script 5:quit --quiet --hash
if [ "$rc" = 0 ] && [ ! -s "$tmp/err" ]; then ok "quiet_is_quiet"; else fail "quiet_is_quiet" "stderr '$(one_line)'"; fi
run --headless --frames 20 --script 5:quit
if grep -q '^ballspring: ran 5 frames, Chain2 at the end; wrote no file$' "$tmp/err"; then ok "summary_counts_frames_run"
else fail "summary_counts_frames_run" "'$(one_line)'"; fi

# ---- --keys: the keys the help names in a picture ----

mkdir -p "$tmp/kk" "$tmp/kg"
run --headless --frames 20 --size 128x64 --script 2:help --screenshot-at 20 --out "$tmp/kk" --quiet
run --headless --frames 20 --size 128x64 --script 2:help --screenshot-at 20 --out "$tmp/kg" --keys gamepad --quiet
krc=$rc
mkdir -p "$tmp/kn"
run --headless --frames 20 --size 128x64 --screenshot-at 20 --out "$tmp/kn" --keys gamepad --quiet
if [ "$krc" = 0 ] && [ -s "$tmp/kg/frame-000020.png" ] && ! cmp -s "$tmp/kk/frame-000020.png" "$tmp/kg/frame-000020.png" &&
   ! cmp -s "$tmp/kn/frame-000020.png" "$tmp/kg/frame-000020.png"; then ok "keys_change_the_help_only"
else fail "keys_change_the_help_only" "status $krc"; fi
expect_error "error_keys" "argument 2: --keys 'mouse' is not keyboard, gamepad or words" --keys mouse

# ---- --scalar ----

# Each scalar runs its own build of the core: the same run gives three
# hashes, each repeatable, and the trace, the CRCs and the sound in each.
sc_all=
for sc in q16 float double; do
    run --scalar $sc --headless --frames 300 --scene wheel5 --script 60:impulse --hash --crc-at 300 --sound-crc \
        --trace "$tmp/sc-$sc.csv" --quiet
    a=$(cat "$tmp/out") arc=$rc
    run --headless --frames 300 --scene wheel5 --script 60:impulse --hash --crc-at 300 --sound-crc --quiet --scalar $sc
    if [ "$arc" = 0 ] && [ "$rc" = 0 ] && [ "$a" = "$(cat "$tmp/out")" ] && [ "$(echo "$a" | wc -l)" = 3 ] &&
       [ "$(wc -l < "$tmp/sc-$sc.csv")" = $((1 + 301 * 12)) ]; then ok "scalar_${sc}_runs"
    else fail "scalar_${sc}_runs" "status $arc/$rc: $a"; fi
    sc_all="$sc_all $(echo "$a" | awk '$1 == "hash" { print $2 }')"
done
run --headless --frames 300 --scene wheel5 --script 60:impulse --hash
if [ "$(echo $sc_all | tr ' ' '\n' | sort -u | wc -l)" = 3 ] && [ "$(cat "$tmp/out")" = "hash $(echo $sc_all | cut -d' ' -f1)" ]
then ok "scalar_three_cores_q16_default"
else fail "scalar_three_cores_q16_default" "hashes$sc_all, default $(cat "$tmp/out")"; fi
expect_error "error_scalar" "argument 2: --scalar 'fixed' is not q16, float or double" --scalar fixed

# ---- --sound-out, --sound-crc ----

# le32 FILE OFFSET: the little-endian 32-bit word there.
le32() { od -An -tu4 -j "$2" -N4 --endian=little "$1" | tr -d ' '; }
run --headless --frames 240 --scene chain3 --script 100:impulse --sound-out "$tmp/s.wav" --sound-crc --quiet
c0=$(cat "$tmp/out")
size=$(stat -c %s "$tmp/s.wav" 2>/dev/null || echo 0)
if [ "$rc" = 0 ] && [ "$(head -c 4 "$tmp/s.wav")" = RIFF ] && [ "$(dd if="$tmp/s.wav" bs=1 skip=8 count=8 2>/dev/null)" = "WAVEfmt " ] &&
   [ "$(le32 "$tmp/s.wav" 4)" = $((size - 8)) ] && [ "$(le32 "$tmp/s.wav" 24)" = 7680 ] &&
   [ "$(od -An -tu2 -j 20 -N4 --endian=little "$tmp/s.wav" | tr -s ' ')" = " 1 1" ] &&
   [ "$(od -An -tu2 -j 34 -N2 --endian=little "$tmp/s.wav" | tr -d ' ')" = 16 ] &&
   [ "$(le32 "$tmp/s.wav" 40)" = $((240 * 128 * 2)) ] && [ "$size" = $((44 + 240 * 128 * 2)) ] &&
   [ ! -e "$tmp/s.wav.tmp" ]; then ok "sound_wav_header_and_length"
else fail "sound_wav_header_and_length" "status $rc, $size bytes, header $(od -An -tx1 -N44 "$tmp/s.wav" | tr -d '\n')"; fi
# Chain3 lands (sounds), so the file is not silent; and the CRC line is one line.
if [ "$(tail -c +45 "$tmp/s.wav" | tr -d '\000' | wc -c)" -gt 1000 ] && grep -Eq '^sound [0-9a-f]{8}$' "$tmp/out"; then
    ok "sound_wav_has_the_sounds"
else fail "sound_wav_has_the_sounds" "'$(cat "$tmp/out")'"; fi
# Ten frames in the air are ten frames of zeros.
run --headless --frames 10 --sound-out "$tmp/q.wav"
if [ "$rc" = 0 ] && [ "$(stat -c %s "$tmp/q.wav")" = $((44 + 10 * 256)) ] &&
   [ "$(tail -c +45 "$tmp/q.wav" | tr -d '\000' | wc -c)" = 0 ] && grep -q "the sound in $tmp/q.wav" "$tmp/err"; then
    ok "sound_silence_is_silent"
else fail "sound_silence_is_silent" "status $rc, '$(one_line)'"; fi
# The same run, the same samples; a different run, others.
run --headless --frames 240 --scene chain3 --script 100:impulse --sound-crc --quiet
c1=$(cat "$tmp/out")
run --headless --frames 240 --scene chain3 --script 120:impulse --sound-crc --quiet
if [ -n "$c1" ] && [ "$c1" = "$c0" ] && [ "$c1" != "$(cat "$tmp/out")" ]; then ok "sound_crc_depends_on_the_run"
else fail "sound_crc_depends_on_the_run" "'$c0', '$c1' and '$(cat "$tmp/out")'"; fi
# A sound file that cannot be written: a message naming it, exit 2, nothing left.
run --headless --frames 10 --sound-out "$tmp/nodir/s.wav"
if [ "$rc" = 2 ] && grep -q "^ballspring: --sound-out $tmp/nodir/s.wav: No such file or directory$" "$tmp/err" &&
   [ ! -e "$tmp/nodir" ]; then ok "sound_out_error"
else fail "sound_out_error" "status $rc, '$(one_line)'"; fi
run --headless --frames 10 --sound-out "$tmp/x.wav" --script-file "$tmp/none.txt"
if [ "$rc" = 2 ] && [ ! -e "$tmp/x.wav" ] && [ ! -e "$tmp/x.wav.tmp" ]; then ok "sound_out_nothing_on_bad_args"
else fail "sound_out_nothing_on_bad_args" "status $rc"; fi
run --sound-crc
if [ "$rc" = 2 ] && grep -q -- "--sound-crc need --headless" "$tmp/err"; then ok "sound_crc_needs_headless"
else fail "sound_crc_needs_headless" "status $rc, '$(one_line)'"; fi

# ---- output paths: nothing at them clobbered (docs/robustness.md, "Output paths and signals") ----
# Only paths made here: a FIFO, links (to /dev/null, /dev/stdout, a file);
# /dev itself is never named as an output, so an old build that renamed
# over its outputs could not harm it.

o=$tmp/outs
mkdir "$o"
# A FIFO is written in place: its reader gets the CSV, and it stays a FIFO.
mkfifo "$o/fifo"
$watchdog cat "$o/fifo" >"$o/fifo.got" &
catpid=$!
run --headless --frames 10 --trace "$o/fifo"
frc=$rc
if [ -p "$o/fifo" ]; then wait $catpid; else kill $catpid 2>/dev/null; wait $catpid 2>/dev/null; fi
if [ "$frc" = 0 ] && [ -p "$o/fifo" ] && [ "$(wc -l <"$o/fifo.got")" = 45 ] && [ "$(head -n 1 "$o/fifo.got")" = "frame,body,point,x,y,r" ]; then
    ok "out_fifo_written_in_place"
else fail "out_fifo_written_in_place" "status $frc, $(wc -l <"$o/fifo.got") lines read, fifo $(stat -c %F "$o/fifo")"; fi
# A link to a file: the file replaced whole, the link kept.
printf 'old\n' >"$o/real.csv"
ln -s real.csv "$o/link.csv"
run --headless --frames 10 --trace "$o/link.csv"
if [ "$rc" = 0 ] && [ -L "$o/link.csv" ] && [ "$(wc -l <"$o/real.csv")" = 45 ]; then ok "out_link_to_file_kept"
else fail "out_link_to_file_kept" "status $rc, link.csv $(stat -c %F "$o/link.csv"), real.csv $(wc -l <"$o/real.csv") lines"; fi
# A link to a device (/dev/null): written through, the link kept.
ln -s /dev/null "$o/null.wav"
run --headless --frames 10 --sound-out "$o/null.wav"
if [ "$rc" = 0 ] && [ -L "$o/null.wav" ] && [ -c /dev/null ]; then ok "out_link_to_device_kept"
else fail "out_link_to_device_kept" "status $rc: $(one_line)"; fi
# A link to nothing: refused, and left as it was.
ln -s nowhere "$o/dangling.csv"
run --headless --frames 10 --trace "$o/dangling.csv"
if [ "$rc" = 2 ] && grep -q "dangling.csv: a symbolic link to nothing" "$tmp/err" && [ -L "$o/dangling.csv" ] && [ ! -e "$o/nowhere" ]; then
    ok "out_link_to_nothing_refused"
else fail "out_link_to_nothing_refused" "status $rc: $(one_line)"; fi
# - is standard output; so is a link to /dev/stdout, whichever file that is.
(cd "$o" && $watchdog "$prog" --headless --frames 5 --trace - --quiet >"$o/dash.out" 2>"$tmp/err")
rc=$?
if [ "$rc" = 0 ] && [ "$(wc -l <"$o/dash.out")" = 25 ] && [ ! -e "$o/-" ]; then ok "out_dash_is_stdout"
else fail "out_dash_is_stdout" "status $rc, $(wc -l <"$o/dash.out") lines: $(one_line)"; fi
ln -s /dev/stdout "$o/so"
printf 'before\n' >"$o/so.out"
$watchdog "$prog" --headless --frames 5 --trace "$o/so" --quiet >>"$o/so.out" 2>"$tmp/err"
rc=$?
if [ "$rc" = 0 ] && [ -L "$o/so" ] && [ "$(wc -l <"$o/so.out")" = 26 ] && [ "$(head -n 1 "$o/so.out")" = before ]; then
    ok "out_dev_stdout_written_in_place"
else fail "out_dev_stdout_written_in_place" "status $rc, so $(stat -c %F "$o/so"), $(wc -l <"$o/so.out") lines: $(one_line)"; fi
# Piped: the trace streams.
n=$($watchdog "$prog" --headless --frames 5 --trace "$o/so" --quiet 2>/dev/null | wc -l)
if [ "$n" = 25 ] && [ -L "$o/so" ]; then ok "out_dev_stdout_piped"; else fail "out_dev_stdout_piped" "$n lines"; fi
# An old FILE.tmp is someone else's: left alone.
printf 'keep\n' >"$o/t.csv.tmp"
run --headless --frames 10 --trace "$o/t.csv"
if [ "$rc" = 0 ] && [ "$(cat "$o/t.csv.tmp")" = keep ] && [ "$(wc -l <"$o/t.csv")" = 45 ]; then ok "out_old_tmp_left_alone"
else fail "out_old_tmp_left_alone" "status $rc, t.csv.tmp '$(head -c 40 "$o/t.csv.tmp")'"; fi
# A path of 4095 characters: a run that fails (its screenshot's name is a
# directory) leaves the file there as it was; one that succeeds replaces it.
long=$o
while [ $((${#long} + 202 + 100)) -lt 4095 ]; do long=$long/$(printf 'd%.0s' $(seq 200)); done
mkdir -p "$long"
long=$long/$(printf 'f%.0s' $(seq $((4095 - ${#long} - 1))))
printf 'keep\n' >"$long"
mkdir -p "$o/shots/frame-000005.png"
run --headless --frames 10 --trace "$long" --screenshot-at 5 --out "$o/shots"
if [ "${#long}" = 4095 ] && [ "$rc" = 2 ] && [ "$(cat "$long" 2>/dev/null)" = keep ]; then ok "out_longest_path_kept_on_failure"
else fail "out_longest_path_kept_on_failure" "length ${#long}, status $rc, the file: '$(head -c 20 "$long" 2>&1)'"; fi
run --headless --frames 10 --trace "$long"
if [ "$rc" = 0 ] && [ "$(wc -l <"$long")" = 45 ] && [ "$(ls -A "$(dirname "$long")" | wc -l)" = 1 ]; then ok "out_longest_path_replaced"
else fail "out_longest_path_replaced" "status $rc: $(one_line)"; fi

# ---- two outputs at one file: refused before anything is written ----
mkdir "$o/two"
expect_error "error_two_outputs_one_file" "--trace and --sound-out both write $o/two/x" --headless --frames 10 --trace "$o/two/x" --sound-out "$o/two/x"
expect_error "error_two_outputs_by_directory" "both write" --headless --frames 10 --trace "$o/two/x" --sound-out "$o/two/./x"
expect_error "error_trace_is_a_screenshot" "--trace and --screenshot-at both write" --headless --frames 10 --trace "$o/two/frame-000005.png" --screenshot-at 5 --out "$o/two"
expect_error "error_trace_with_hash_on_stdout" "--trace and --hash both write to standard output" --headless --frames 10 --trace - --hash
expect_error "error_sound_is_a_screenshot_name" "where a screenshot may be saved" --headless --frames 10 --sound-out "$o/two/screenshot-001.png" --script 5:screenshot --out "$o/two"
if [ -z "$(ls -A "$o/two")" ]; then ok "two_outputs_nothing_written"; else fail "two_outputs_nothing_written" "$(ls -A "$o/two")"; fi
# A WAV's sizes are 32-bit: 16,777,215 frames of sound at most.
expect_error "error_wav_over_4_gib" "a WAV file holds at most 4 GiB, 16777215 frames" --headless --frames 16777216 --sound-out "$o/two/s.wav"

# ---- standard output: a failed write is exit 2 with a message ----
# (/dev/full here is only the shell's redirection, never an output path.)
stdout_check() {
    if [ "$rc" = 2 ] && grep -q "^ballspring: standard output: $2" "$tmp/err"; then ok "$1"
    else fail "$1" "status $rc: $(one_line)"; fi
}
if [ -w /dev/full ]; then
    $watchdog "$prog" --headless --frames 10 --hash >/dev/full 2>"$tmp/err"; rc=$?
    stdout_check "stdout_full_hash" "No space left"
    $watchdog "$prog" --help >/dev/full 2>"$tmp/err"; rc=$?
    stdout_check "stdout_full_help" "No space left"
fi
$watchdog "$prog" --headless --frames 10 --hash >&- 2>"$tmp/err"; rc=$?
stdout_check "stdout_closed_hash" "Bad file descriptor"
$watchdog "$prog" --version >&- 2>"$tmp/err"; rc=$?
stdout_check "stdout_closed_version" "Bad file descriptor"
# With stdout closed, the trace must not become descriptor 1 (and get the
# crc lines); the run fails, and leaves no trace.
$watchdog "$prog" --headless --frames 10 --trace "$o/fd1.csv" --crc-at 5 >&- 2>"$tmp/err"
rc=$?
if [ "$rc" = 2 ] && [ ! -e "$o/fd1.csv" ]; then ok "stdout_closed_trace_not_fd1"
else fail "stdout_closed_trace_not_fd1" "status $rc, $(grep -c crc "$o/fd1.csv" 2>/dev/null) crc lines in the trace"; fi

# ---- signals: every temporary removed, the signal's status ----
# sig_run NAME SIGNAL: a long run with a trace and a WAV, the signal sent
# once both temporaries are there (waited for, not timed).
sig_run() {
    local name=$1 sig=$2 num d pid
    num=$(kill -l "$sig")
    d=$tmp/sig-$sig
    mkdir "$d"
    env --default-signal="$sig" "$prog" --headless --frames 16000000 --trace "$d/t.csv" --sound-out "$d/s.wav" \
        >/dev/null 2>&1 &
    pid=$!
    for _ in $(seq 600); do [ "$(ls -A "$d" | wc -l)" -ge 2 ] && break; sleep 0.1; done
    kill -s "$sig" $pid
    { wait $pid; } 2>/dev/null
    rc=$?
    if [ "$rc" = $((128 + num)) ] && [ -z "$(ls -A "$d")" ]; then ok "$name"
    else fail "$name" "status $rc, want $((128 + num)); left: $(ls -A "$d" | tr '\n' ' ')"; fi
}
if env --default-signal=INT true 2>/dev/null; then
    sig_run "signal_int_removes_temporaries" INT
    sig_run "signal_term_removes_temporaries" TERM
    sig_run "signal_hup_removes_temporaries" HUP
else echo "note: env has no --default-signal; SIGINT, SIGTERM, SIGHUP not sent"; fi
# SIGPIPE: the trace's FIFO's reader goes after 1000 bytes.
d=$tmp/sig-PIPE
mkdir "$d"
mkfifo "$d/fifo"
$watchdog head -c 1000 "$d/fifo" >/dev/null &
headpid=$!
$watchdog "$prog" --headless --frames 16000000 --trace "$d/fifo" --sound-out "$d/s.wav" >/dev/null 2>&1
rc=$?
kill $headpid 2>/dev/null
wait $headpid 2>/dev/null
if [ "$rc" = 141 ] && [ "$(ls -A "$d")" = fifo ]; then ok "signal_pipe_removes_temporaries"
else fail "signal_pipe_removes_temporaries" "status $rc, want 141; left: $(ls -A "$d" | tr '\n' ' ')"; fi

# ---- scripts: a byte-order mark, "F: name", the limit of decimals ----
run --headless --frames 30 --script 10:next,20:impulse --hash
want=$(cat "$tmp/out")
run --headless --frames 30 --script "10: next,20:  impulse" --hash
if [ "$rc" = 0 ] && [ "$(cat "$tmp/out")" = "$want" ]; then ok "script_colon_space"
else fail "script_colon_space" "status $rc: $(one_line)"; fi
printf '\357\273\27710 next\n20: impulse\n' >"$tmp/bom.txt"
run --headless --frames 30 --script-file "$tmp/bom.txt" --hash
if [ "$rc" = 0 ] && [ "$(cat "$tmp/out")" = "$want" ]; then ok "script_file_byte_order_mark"
else fail "script_file_byte_order_mark" "status $rc: $(one_line)"; fi
expect_error "error_drag_decimals" "drag X '0.1234567891' has more than 9 decimals" --headless --frames 10 --script "5:drag 0.1234567891 5"
run --help
if grep -q "up to 9 decimals" "$tmp/out"; then ok "help_names_the_decimals"; else fail "help_names_the_decimals" "not in --help"; fi

# ---- lab bench REPEATS: range-checked, no wrap ----
if [ -n "$lab" ]; then
    bad=
    for r in 4294967326 99999999999999999999 -31 29 257 "" 3x; do
        out=$($watchdog "$lab" bench "$r" 2>&1)
        lrc=$?
        if [ "$lrc" = 0 ] || ! printf '%s' "$out" | grep -qF "repeats '$r' is not a whole number from 30 to 256"; then
            bad="$bad '$r' ($lrc: $(printf '%s' "$out" | head -c 80))"
        fi
    done
    if [ -z "$bad" ]; then ok "lab_bench_repeats_checked"; else fail "lab_bench_repeats_checked" "$bad"; fi
else
    echo "note: no LAB program given; lab bench's argument not checked"
fi

echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
