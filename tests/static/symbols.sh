#!/usr/bin/env bash
# symbols.sh: the firmware, compiled freestanding on its own and linked into
# one relocatable object, may reference no undefined symbol but memcpy,
# memset and memmove: no libc, no heap, no platform symbol.
set -u
passed=0 failed=0
check() { # name object
    local extra
    extra=$(nm -u "$2" | awk '{print $NF}' | grep -vxE 'memcpy|memset|memmove')
    if [ -z "$extra" ]; then
        echo "ok   symbols $1"
        passed=$((passed + 1))
    else
        echo "FAIL symbols $1 references: $(echo $extra)"
        failed=$((failed + 1))
    fi
}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ld -r -o "$tmp/firmware.o" "$@"
check "firmware ($#) objects" "$tmp/firmware.o"
# The check must be able to fail: an object that calls the C library.
printf '#include <stddef.h>\nvoid *malloc(size_t);\nvoid *f(void) { return malloc(4); }\n' > "$tmp/p.c"
cc -ffreestanding -c -o "$tmp/p.o" "$tmp/p.c"
ld -r -o "$tmp/probe.o" "$@" "$tmp/p.o"
if nm -u "$tmp/probe.o" | grep -qw malloc; then
    echo "ok   symbols check sees a libc call"
    passed=$((passed + 1))
else
    echo "FAIL symbols check missed a libc call"
    failed=$((failed + 1))
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
