#!/usr/bin/env bash
# docs_figures.sh: the figures in README.md and docs/*.md that change with
# the code, written from the build's outputs, so that they cannot go stale.
# Two forms in the documents:
#   a block, a table on lines of its own:
#       <!-- figures: NAME -->
#       ...
#       <!-- end figures: NAME -->
#   a value inside a sentence:  <!--f:KIND ARGS-->24,536<!--/f-->
# (KIND: target, target-k, ratio, size, symbol, frame, bytes, board and a few
# worked from them; see value()).
# The inputs are the images of make cross (sizes; the stack peaks that
# tests/boards/qemu_test.sh measured), the page of make web, build/bench/target.csv
# (make bench-target) and build/bench/board.txt (the Stellaris board's
# bench). Sizes and instruction counts under QEMU's -icount are
# deterministic for a given compiler, so the check is exact: a change that
# moves them fails it until make docs-figures writes the new figures.
# Usage: tests/static/docs_figures.sh [--measure] --check | --update
#   --measure  runs the two benchmarks first (their images must be built)
#   --check    compares every figure with the build; "N passed, N failed"
#   --update   rewrites the figures in the documents (make docs-figures)
set -u
cd "$(dirname "$0")/../.." || exit 2
# shellcheck source=tests/boards/qemu_for.sh
. tests/boards/qemu_for.sh
PORTS="cortex-m0 cortex-m3 cortex-m4 riscv32"
TARGET=build/bench/target.csv
BOARD=build/bench/board.txt
measure=0 mode=
for a in "$@"; do
    case $a in
    --measure) measure=1 ;;
    --check | --update) mode=$a ;;
    *) echo "usage: tests/static/docs_figures.sh [--measure] --check | --update" >&2; exit 2 ;;
    esac
done
[ -n "$mode" ] || { echo "usage: tests/static/docs_figures.sh [--measure] --check | --update" >&2; exit 2; }
passed=0 failed=0
ok() { echo "ok   $1"; passed=$((passed + 1)); }
bad() { echo "FAIL $1"; failed=$((failed + 1)); }

if [ "$measure" = 1 ]; then
    # shellcheck disable=SC2086  # the ports are words
    tests/boards/bench_target.sh "$TARGET" $PORTS cortex-m0-float cortex-m4-float avr > /dev/null || exit 1
    # shellcheck disable=SC2046  # the machine's command is words
    if ! timeout 300 $(qemu_for stellaris) -serial none -semihosting-config enable=on,target=native \
        -icount shift=0 -display none -monitor none -kernel build/cross/stellaris/bench.elf \
        > "$BOARD.tmp" 2>&1; then
        cat "$BOARD.tmp" >&2
        exit 1
    fi
    mv "$BOARD.tmp" "$BOARD"
fi

# need FILE...: fails (naming the make target) when an input is missing.
need() {
    local f
    for f in "$@"; do
        [ -s "$f" ] || { echo "no $f (make docs-figures builds it)" >&2; return 1; }
    done
}
# n: a whole number with thousands commas.
n() { awk -v x="$1" 'BEGIN { s = sprintf("%.0f", x); while (s ~ /[0-9][0-9][0-9][0-9]/) sub(/[0-9][0-9][0-9]($|,)/, ",&", s); sub(/^,/, "", s); print s }'; }
# kilo: instructions as "427 k", or "1.09 M" from a million.
kilo() { awk -v x="$1" 'BEGIN { if (x >= 1e6) printf "%.2f M\n", x / 1e6; else printf "%.0f k\n", x / 1e3 }'; }
# target CORE SCALAR SCENE WHAT: one count of make bench-target.
target() {
    need "$TARGET" || return 1
    awk -F, -v c="$1" -v s="$2" -v sc="$3" -v w="$4" '$1 == c && $2 == s && $3 == sc && $4 == w { print $5; f = 1 }
        END { exit !f }' "$TARGET" || { echo "no $1,$2,$3,$4 in $TARGET" >&2; return 1; }
}
# size PORT flash|ram|stack: bytes of an image (flash: text, rodata and
# data; RAM: data and bss; the stack peak painted and measured under QEMU).
size_of() {
    local elf=build/cross/$1/demo.elf stack=build/cross/$1/stack
    [ "$1" = stellaris ] && elf=build/cross/stellaris/toy.elf
    need "$elf" || return 1
    case $2 in
    stack)
        if [ "$1" = stellaris ]; then
            need "$BOARD" && awk '$1 == "stack" { print $2 }' "$BOARD"
        else
            need "$stack" && cat "$stack"
        fi ;;
    *) size -A -d "$elf" | awk -v what="$2" '
        $1 == ".text" || $1 == ".code" || $1 == ".rodata" || $1 == ".ARM.exidx" { t += $2 }
        $1 == ".data" || $1 == ".sdata" { d += $2 }
        $1 == ".bss" || $1 == ".sbss" { b += $2 }
        END { print what == "flash" ? t + d : d + b }' ;;
    esac
}
# board WHAT FIELD: a figure of the Stellaris bench's line that starts WHAT
# (a hyphen in WHAT stands for a space, for the inline form).
board() {
    need "$BOARD" || return 1
    awk -v w="${1//-/ }" -v f="$2" 'index($0, w) == 1 { for (i = 1; i < NF; i++) if ($i == f) { print $(i + 1); got = 1; exit } }
        END { exit !got }' "$BOARD" || { echo "no '$1' $2 in $BOARD" >&2; return 1; }
}

# value KIND ARGS: an inline figure.
value() {
    local kind=$1 v a b
    shift
    case $kind in
    target) v=$(target "$@") && n "$v" ;;
    target-k) v=$(target "$@") && kilo "$v" ;;
    # ratio CORE1 SCALAR1 CORE2 SCALAR2 SCENE WHAT: the first over the second
    ratio) a=$(target "$1" "$2" "$5" "$6") && b=$(target "$3" "$4" "$5" "$6") &&
        awk -v a="$a" -v b="$b" 'BEGIN { printf "%.3g\n", a / b }' ;;
    size) v=$(size_of "$@") && n "$v" ;;
    bytes) need "$1" && n "$(stat -c %s "$1")" ;;
    # symbol PORT NAME: the bytes of one function or object in the image
    symbol) a=build/cross/$1/demo.elf
        [ "$1" = stellaris ] && a=build/cross/stellaris/toy.elf
        need "$a" && v=$(nm -S "$a" | awk -v s="$2" '$4 == s { print $2; exit }') && [ -n "$v" ] &&
        n "$((16#$v))" ;;
    # frame PORT FUNCTION: the bytes of stack a function's own frame takes
    # (gcc's -fstack-usage, the .su files beside the image's objects)
    frame) v=$(find "build/cross/$1" -name '*.su' -exec cat {} + 2> /dev/null |
        awk -F'\t' -v f="$2" '{ n = split($1, a, ":") } a[n] == f { print $2; exit }') && [ -n "$v" ] &&
        n "$v" ;;
    # ram+stack PORT: static RAM and the stack peak together
    ram+stack) a=$(size_of "$1" ram) && b=$(size_of "$1" stack) && n $((a + b)) ;;
    # spare PORT BUDGET: what static RAM and the stack peak leave of BUDGET bytes
    spare) a=$(size_of "$1" ram) && b=$(size_of "$1" stack) && n $(($2 - a - b)) ;;
    # fps MHZ CORE SCALAR SCENE WHAT: frames a second at MHZ million instructions a second
    fps) v=$(target "$2" "$3" "$4" "$5") && awk -v m="$1" -v v="$v" 'BEGIN { printf "%.3g\n", m * 1e6 / v }' ;;
    # times K CORE SCALAR SCENE WHAT: a count times K (two bytes a pixel)
    times) v=$(target "$2" "$3" "$4" "$5") && n $(($1 * v)) ;;
    # pct CORE SCALAR SCENE WHAT1 WHAT2: the first as a percentage of the second
    pct) a=$(target "$1" "$2" "$3" "$4") && b=$(target "$1" "$2" "$3" "$5") &&
        awk -v a="$a" -v b="$b" 'BEGIN { printf "%.0f%%\n", 100 * a / b }' ;;
    board) v=$(board "$@") && n "$v" ;;
    *) echo "unknown figure kind '$kind'" >&2; return 1 ;;
    esac
}

# block NAME: a generated table.
block() {
    local p s w c
    case $1 in
    sizes)
        echo "| core | flash | RAM | stack peak |"
        echo "| --- | --- | --- | --- |"
        for p in $PORTS stellaris avr; do
            echo "| $p | $(value size "$p" flash) | $(value size "$p" ram) | $(value size "$p" stack) |"
        done ;;
    web-size)
        echo "| file | bytes |"
        echo "| --- | --- |"
        echo "| \`build/web/index.html\` | $(value bytes build/web/index.html) |"
        echo "| \`build/web/core.wasm\` (inlined in it) | $(value bytes build/web/core.wasm) |" ;;
    physics)
        echo "| physics frame (step and AI) | M0 Q16.16 | M3 Q16.16 | M4F Q16.16 | RV32 Q16.16 | M0 float (soft) | M4F float (FPU) |"
        echo "| --- | --- | --- | --- | --- | --- | --- |"
        while IFS=: read -r label s w c; do
            printf '| %s |' "$label"
            for p in cortex-m0:q16 cortex-m3:q16 cortex-m4:q16 riscv32:q16 cortex-m0:float cortex-m4:float; do
                printf ' %s |' "$(value "$c" "${p%:*}" "${p#*:}" "$s" "$w")"
            done
            echo
        done <<'EOF'
Chain2:Chain2:physics:target
Wheel6:Wheel6:physics:target
RagDoll:RagDoll:physics:target
RagDoll, slowest frame:RagDoll:physics-peak:target
RagDoll held by the head and swung (`physics-held`):RagDoll:physics-held:target
the same, slowest frame:RagDoll:physics-held-peak:target
one stick solve (`op stick`):stick:op:target
a drawn 320 x 240 RagDoll frame, whole:RagDoll:render:target-k
the same, only what changed (`render-changed`):RagDoll:render-changed:target-k
EOF
        ;;
    render)
        echo "| drawn 320 x 240 frame | whole, M0 | changed, M0 | slowest frame, M0 | whole, M3 | changed, M3 | changed, RV32 | pixels flushed (changed) |"
        echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
        for s in Chain2 Chain3 Chain4 Wheel4 Wheel5 Wheel6 RagDoll; do
            echo "| $s | $(value target-k cortex-m0 q16 $s render) | $(value target-k cortex-m0 q16 $s render-changed)" \
                "| $(value target-k cortex-m0 q16 $s frame-slowest)" \
                "| $(value target-k cortex-m3 q16 $s render) | $(value target-k cortex-m3 q16 $s render-changed)" \
                "| $(value target-k riscv32 q16 $s render-changed) | $(value target cortex-m0 q16 $s pixels-changed) |"
        done ;;
    budget)
        # Per scene on the M0 (the mean frame, drawn as changes): the cores
        # at an instruction a cycle; the SPI at 16 bits a pixel; a frame
        # with one band is the physics, the drawing and the transfer one
        # after the other, with two the transfer overlaps the drawing.
        echo "| scene | physics, M0 | drawing, M0 | pixels flushed | frames/s, 16 MHz M0 | frames/s, 133 MHz M0+ | SPI at 8 MHz | SPI at 32 MHz | 16 MHz, SPI 8 MHz: one band, two | 16 MHz, SPI 32 MHz: one band, two |"
        echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
        for s in Chain2 Chain3 Chain4 Wheel4 Wheel5 Wheel6 RagDoll; do
            if ! a=$(target cortex-m0 q16 $s physics) || ! b=$(target cortex-m0 q16 $s render-changed) ||
                ! p=$(target cortex-m0 q16 $s pixels-changed); then
                echo "| $s | |"
                continue
            fi
            awk -v s="$s" -v a="$a" -v b="$b" -v p="$p" -v fa="$(n "$a")" -v fp="$(n "$p")" 'BEGIN {
                spi8 = p * 16 / 8e3; spi32 = p * 16 / 32e3; cpu = (a + b) / 16e3; phys = a / 16e3; draw = b / 16e3
                one8 = cpu + spi8; two8 = phys + (draw > spi8 ? draw : spi8)
                one32 = cpu + spi32; two32 = phys + (draw > spi32 ? draw : spi32)
                k = b >= 1e6 ? sprintf("%.2f M", b / 1e6) : sprintf("%.0f k", b / 1e3)
                printf "| %s | %s | %s | %s | %.1f | %.0f | %.1f ms | %.1f ms | %.1f ms, %.1f ms | %.1f ms, %.1f ms |\n", \
                    s, fa, k, fp, 16e6 / (a + b), 133e6 / (a + b), spi8, spi32, one8, two8, one32, two32 }'
        done ;;
    m4-budget)
        # Per scene on the M4 (the mean frame, drawn as changes, and a
        # whole frame) at 64 MHz and an instruction a cycle.
        echo "| scene | physics and drawing, M4 | frames/s at 64 MHz | whole frame, M4 | whole frames/s at 64 MHz |"
        echo "| --- | --- | --- | --- | --- |"
        for s in Chain2 Chain3 Chain4 Wheel4 Wheel5 Wheel6 RagDoll; do
            if ! a=$(target cortex-m4 q16 $s physics) || ! b=$(target cortex-m4 q16 $s render-changed) ||
                ! w=$(target cortex-m4 q16 $s render); then
                echo "| $s | |"
                continue
            fi
            awk -v s="$s" -v a="$a" -v b="$b" -v w="$w" 'BEGIN {
                printf "| %s | %.0f k | %.0f | %.0f k | %.0f |\n", s, (a + b) / 1e3, 64e6 / (a + b), w / 1e3, 64e6 / w }'
        done ;;
    board-costs)
        echo "| | physics step | drawn frame (render, greys, SPI) | SPI bytes per frame |"
        echo "| --- | --- | --- | --- |"
        echo "| Chain2, frames 1 to 600 | $(value board 'chain2 frames' step) | $(value board 'chain2 frames' draw) | $(value board 'chain2 frames' spi-bytes) |"
        echo "| Chain2 at rest | $(value board 'chain2 at rest' step) | $(value board 'chain2 at rest' draw) | $(value board 'chain2 at rest' spi-bytes) |"
        echo "| Woody from the start (300 frames, landing and standing up) | $(value board 'ragdoll frames' step) | $(value board 'ragdoll frames' draw) | $(value board 'ragdoll frames' spi-bytes) |"
        echo "| Woody knocked over and getting up (150 frames) | $(value board 'ragdoll knocked' step) | $(value board 'ragdoll knocked' draw) | $(value board 'ragdoll knocked' spi-bytes) (at most $(value board 'ragdoll knocked' most)) |"
        echo "| Woody standing | $(value board 'ragdoll standing' step) | $(value board 'ragdoll standing' draw) | $(value board 'ragdoll standing' spi-bytes) (at most $(value board 'ragdoll standing' most)) |"
        echo "| every frame drawn and sent whole | | $(value board 'whole screen' draw) | $(value board 'whole screen' spi-bytes) |" ;;
    *) echo "unknown block '$1'" >&2; return 1 ;;
    esac
}

# For each document: the blocks and values it holds (outside code spans),
# worked out into files, then compared (--check) or put in (--update) by one awk pass.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for doc in README.md docs/*.md; do
    grep -q -e '<!-- figures: ' -e '<!--f:' "$doc" || continue
    : > "$work/values"
    rm -f "$work"/block.*
    while read -r name; do
        if block "$name" > "$work/block.$name" 2> "$work/err" && ! grep -q '|  |\|| |$' "$work/block.$name"; then :; else
            bad "$doc: block $name: $(sort -u "$work/err" | tr "\n" " ")"
            rm -f "$work/block.$name"
        fi
    done < <(sed -n 's/^<!-- figures: \([a-z0-9-]*\) -->$/\1/p' "$doc")
    # shellcheck disable=SC2016  # the backticks below are a code span in markdown
    while read -r key; do
        # shellcheck disable=SC2086
        if v=$(value $key 2> "$work/err") && [ -n "$v" ]; then
            printf '%s\t%s\n' "$key" "$v" >> "$work/values"
        else
            bad "$doc: figure '$key': $(tr '\n' ' ' < "$work/err")"
        fi
    done < <(sed 's/`[^`]*`//g' "$doc" | grep -o '<!--f:[^>]*-->[^<]*<!--/f-->' |
             sed 's/^<!--f:\([^>]*\)-->.*$/\1/' | sort -u)
    # The document as the build would have it; each figure that differs
    # is named (with both values) on standard error.
    awk -v dir="$work" -v doc="$doc" '
        BEGIN {
            FS = "\n"
            while ((getline line < (dir "/values")) > 0) {
                t = index(line, "\t"); val[substr(line, 1, t - 1)] = substr(line, t + 1)
            }
        }
        inblock && $0 == "<!-- end figures: " name " -->" {
            if (have) {
                for (i = 1; i <= nnew; i++) print new[i]
                if (old != newtext) printf "FAIL %s: block %s differs from the build:\n%s\nthe build gives:\n%s\n", doc, name, old, newtext > "/dev/stderr"
                else printf "ok   %s: block %s\n", doc, name > "/dev/stderr"
            } else printf "%s", old
            inblock = 0; print; next
        }
        inblock { old = old $0 "\n"; next }
        /^<!-- figures: [a-z0-9-]+ -->$/ {
            print
            name = $0; sub(/^<!-- figures: /, "", name); sub(/ -->$/, "", name)
            inblock = 1; old = ""; nnew = 0; newtext = ""
            have = (getline l < (dir "/block." name)) > 0
            while (have && 1) { new[++nnew] = l; newtext = newtext l "\n"; if ((getline l < (dir "/block." name)) <= 0) break }
            next
        }
        {
            out = ""; s = $0
            while (match(s, /<!--f:[^>]*-->[^<]*<!--\/f-->/)) {
                m = substr(s, RSTART, RLENGTH)
                k = m; sub(/^<!--f:/, "", k); sub(/-->.*/, "", k)
                cur = m; sub(/^<!--f:[^>]*-->/, "", cur); sub(/<!--\/f-->$/, "", cur)
                if (k in val) {
                    if (cur != val[k]) printf "FAIL %s:%d: figure %s is %s, the build gives %s\n", doc, NR, k, cur, val[k] > "/dev/stderr"
                    else printf "ok   %s:%d: figure %s = %s\n", doc, NR, k, cur > "/dev/stderr"
                    m = "<!--f:" k "-->" val[k] "<!--/f-->"
                }
                out = out substr(s, 1, RSTART - 1) m; s = substr(s, RSTART + RLENGTH)
            }
            print out s
        }
        END { if (inblock) printf "FAIL %s: block %s has no end line\n", doc, name > "/dev/stderr" }
    ' "$doc" > "$work/new" 2> "$work/report"
    while IFS= read -r line; do
        case $line in
        "ok   "*) ok "${line#ok   }" ;;
        "FAIL "*) if [ "$mode" = --update ]; then echo "new  ${line#FAIL }"; failed=$((failed + 1)); else bad "${line#FAIL }"; fi ;;
        *) echo "     $line" ;;
        esac
    done < "$work/report"
    if [ "$mode" = --update ] && ! cmp -s "$doc" "$work/new"; then
        cat "$work/new" > "$doc"
        echo "written: $doc"
    fi
done
if [ "$mode" = --update ]; then
    echo "figures written: $passed unchanged, $failed changed or missing (missing ones are named above)"
    exit 0
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
