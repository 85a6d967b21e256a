#!/usr/bin/env bash
# avr_core.sh: the core compiled for an 8-bit AVR (the Arduino Mega's
# ATmega2560), where int is 16 bits, with every warning an error: a shift
# of 1 by 16 or more, a constant product past 32,767 or a table initialised
# from one is an error there, though the 32-bit builds never see it.
# Usage: tests/static/avr_core.sh SOURCE... (the firmware's sources, as make lists them)
set -u
cd "$(dirname "$0")/../.."
passed=0 failed=0
ok() { echo "ok   $1"; passed=$((passed + 1)); }
bad() { echo "FAIL $1"; failed=$((failed + 1)); }
CC_AVR="avr-gcc -mmcu=atmega2560 -std=c11 -Wall -Wextra -Werror -Wshadow -Wstrict-prototypes \
    -Wdeclaration-after-statement -Os -ffreestanding -c"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if ! command -v avr-gcc >/dev/null; then
    bad "avr-gcc is not installed (Debian's gcc-avr)"
    echo "$passed passed, $failed failed"
    exit 1
fi
n=0 broken=0
for src in "$@"; do
    n=$((n + 1))
    if ! $CC_AVR -o "$tmp/$n.o" "$src" 2> "$tmp/err"; then
        broken=$((broken + 1))
        head -5 "$tmp/err"
        bad "$src does not build for the AVR"
    fi
done
[ "$broken" -eq 0 ] && ok "the core's $n sources build for the ATmega2560 (16-bit int), warnings as errors"
# The check must be able to fail: a Q16.16 constant written as if int
# were 32 bits.
printf '#include <stdint.h>\nint32_t one_q16(void) { return 1 << 16; }\n' > "$tmp/p.c"
if $CC_AVR -o "$tmp/p.o" "$tmp/p.c" 2>/dev/null; then bad "a planted 1 << 16 got through"
else ok "the AVR build refuses a planted 1 << 16"; fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
