#!/usr/bin/env bash
# cross_checks.sh: the cross-built Q16.16 images stay within the micro:bit's
# budgets and contain no floating point: no soft-float helper, no FPU
# instruction. Run after qemu_test.sh, which measures the stack peaks; a
# missing image or stack peak is a failure that names it.
# Usage: tests/boards/cross_checks.sh PORT...
set -u
passed=0 failed=0
ok() { echo "ok   $1"; passed=$((passed + 1)); }
bad() { echo "FAIL $1"; failed=$((failed + 1)); }

# Soft-float helpers: the ARM EABI's __aeabi_f*/__aeabi_d* and GCC's
# __addsf3, __muldf3, __floatsisf, __fixdfsi, __extendsfdf2 and kin.
SOFTFLOAT='^(__aeabi_[fd][a-z0-9]*|__[a-z]+[sdt]f[0-9]?|__[a-z]+[sdt]f[sdt]?i[0-9]?)$'
# FPU instructions in a Thumb disassembly (VFP mnemonics start with v).
FPU_OP=$'\t''v(add|sub|mul|div|mov|ldr|str|ldm|stm|push|pop|cvt|cmp|sqrt|neg|abs|fma|fms|nm|mla|mls|mrs|msr)'

floaty() { # elf -> the offending symbols or instructions, if any; fails
    # when a tool fails, so that an unreadable image never reads as clean
    local syms dis objdump_
    case $1 in *riscv*) objdump_=riscv64-unknown-elf-objdump ;; */avr/*) objdump_=avr-objdump ;; *) objdump_=arm-none-eabi-objdump ;; esac
    syms=$(nm "$1") && dis=$($objdump_ -d "$1") || return 1
    printf '%s\n' "$syms" | awk '{print $NF}' | grep -E "$SOFTFLOAT" | head -3
    printf '%s\n' "$dis" | grep -E "$FPU_OP" | head -3
    # rv32imac has no F or D extension; any f-register op is a mistake
    [ "$objdump_" = riscv64-unknown-elf-objdump ] && printf '%s\n' "$dis" | grep -E $'\t''f(add|sub|mul|div|l[wd]|s[wd]|mv|cvt)\.' | head -3
    return 0
}

[ $# -gt 0 ] || { echo "usage: tests/boards/cross_checks.sh PORT..." >&2; exit 2; }
for port in "$@"; do
    elf=build/cross/$port/demo.elf
    if [ ! -f "$elf" ]; then bad "$port: no image $elf (make cross)"; continue; fi
    if ! found=$(floaty "$elf"); then bad "$port: cannot read $elf"; continue; fi
    if [ -z "$found" ]; then ok "$port: no floating point in the Q16.16 image"
    else bad "$port: floating point in the Q16.16 image: $(echo $found)"; fi
done

# The check must be able to fail: a float function, built for M0 and M4F.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf 'float f(float a, int b) { return a * (float)b + 1.5f; }\nvoid _start(void) {}\n' > "$tmp/f.c"
arm-none-eabi-gcc -mcpu=cortex-m0 -mthumb -O2 -nostdlib -o "$tmp/m0.elf" "$tmp/f.c" -lgcc
arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -O2 -nostdlib -o "$tmp/m4.elf" "$tmp/f.c"
[ -n "$(floaty "$tmp/m0.elf")" ] && ok "the check sees soft float on M0" || bad "the check missed soft float on M0"
[ -n "$(floaty "$tmp/m4.elf")" ] && ok "the check sees FPU instructions on M4F" || bad "the check missed FPU instructions on M4F"

# A board's budget: static RAM and the measured stack peak together within
# its RAM, the image within its flash. Checked whenever the port is among
# those named: a missing image or stack measurement is a failure, not a
# skip.
budget() { # port ram flash
    local port=$1 elf=build/cross/$1/demo.elf stack flash ram
    case " $ports " in *" $port "*) ;; *) return ;; esac
    stack=$(cat "build/cross/$port/stack" 2>/dev/null)
    if [ ! -f "$elf" ]; then
        bad "$port: no image $elf for the budgets"
    elif [ -z "$stack" ]; then
        bad "$port: no stack peak in build/cross/$port/stack (tests/boards/qemu_test.sh measures it)"
    else
        read -r flash ram < <(size -A -d "$elf" | awk '
            $1 == ".text" || $1 == ".code" || $1 == ".ARM.exidx" { f += $2 } $1 == ".data" { f += $2; r += $2 }
            $1 == ".bss" { r += $2 } END { print f + 0, r + 0 }')
        [ "$flash" -le "$3" ] && ok "$port flash $flash <= $3" || bad "$port flash $flash > $3"
        [ $((ram + stack)) -le "$2" ] && ok "$port RAM $ram + stack $stack <= $2" ||
            bad "$port RAM $ram + stack $stack > $2"
    fi
}
ports="$*"
# The micro:bit: its 16 KB of RAM with room to spare, 12 KB for everything
# (static data, the body pool, the display's bands, the stack), and, here,
# 64 KB of flash.
budget cortex-m0 12288 65536
# The Arduino Mega: 8 KB of RAM, 256 KB of flash.
budget avr 8192 262144
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
