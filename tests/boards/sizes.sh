#!/usr/bin/env bash
# sizes.sh: flash (text + rodata + data), static RAM (data + bss) and the
# stack peak of each cross-built image, as a table.
set -u
unmeasured=
printf '%-16s %8s %8s %8s\n' core flash ram stack
for port in "$@"; do
    elf=build/cross/$port/demo.elf
    read -r text data bss _ < <(size -A -d "$elf" | awk '
        $1 == ".text" || $1 == ".code" || $1 == ".rodata" || $1 == ".ARM.exidx" { t += $2 }
        $1 == ".data" || $1 == ".sdata" { d += $2 }
        $1 == ".bss" || $1 == ".sbss" { b += $2 }
        END { print t + 0, d + 0, b + 0 }')
    stack=$(cat "build/cross/$port/stack" 2>/dev/null || echo "-")
    [ "$stack" = "-" ] && unmeasured=1
    printf '%-16s %8d %8d %8s\n' "$port" $((text + data)) $((data + bss)) "$stack"
done
echo "bytes; the stack peak is measured by painting the stack under QEMU${unmeasured:+ (make qemu-test fills it in)}"
