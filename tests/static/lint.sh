#!/usr/bin/env bash
# lint.sh: static analysis of every C source, cppcheck and clang-tidy; any
# finding not suppressed in place, with its reason, fails.
# Usage: tests/static/lint.sh (make test runs it through tests/run.sh)
#
# Six checks, each printed as ok or FAIL, then "N passed, N failed":
# cppcheck clean, clang-tidy clean, no function in firmware/ over
# FUNCTION_LINES lines, and each of the three reporting a fault planted in a
# scratch file (a check that cannot fail would pass in silence).
#
# The sources: every .c under the top-level folders that hold any (today
# firmware, hal, host, tests), found afresh each run; build/, where the
# generated files are, is not searched.
#
# cppcheck: --enable=warning,performance,portability --std=c11, with
# --inline-suppr so that a `cppcheck-suppress ID` comment silences its own
# line only (put the reason beside it), and --error-exitcode.
#
# clang-tidy, these checks and why:
#   clang-analyzer-core.*     null dereference, garbage values, division by
#                             zero, uninitialised arguments, followed path by
#                             path, so also on paths no test run takes
#   clang-analyzer-unix.*     malloc/free and C library misuse (host, tests)
#   bugprone-integer-division an int quotient used as a float: the physics
#                             compiles as Q16.16, float and double alike
#   bugprone-macro-parentheses  the SC_, Q16_ and table macros are used
#                             inside expressions
#   bugprone-misplaced-widening-cast, bugprone-incorrect-roundings,
#   bugprone-sizeof-expression, bugprone-too-small-loop-variable: overflow
#                             and rounding slips of fixed-point code
# Left out as noise here: cert-err33-c (every unchecked printf), the
# analyzer's insecureAPI (memcpy, snprintf), bugprone-easily-swappable-
# parameters, bugprone-implicit-widening-of-multiplication-result (small
# int products), and valist (false alarms on every va_start in clang 14).
# A line is silenced with NOLINT(check) or NOLINTNEXTLINE(check) and the
# reason beside it. Board files (under a folder of hal/) are analysed for
# their core: RISC-V where the path says riscv, Cortex-M0 otherwise.
set -u
cd "$(dirname "$0")/../.."
[ $# -eq 0 ] || { echo "usage: tests/static/lint.sh (no arguments)" >&2; exit 2; }
passed=0 failed=0
ok() { echo "ok   $1"; passed=$((passed + 1)); }
bad() { echo "FAIL $1"; failed=$((failed + 1)); }

CHECKS='-*,clang-analyzer-core.*,clang-analyzer-unix.*,bugprone-integer-division,bugprone-macro-parentheses,'
CHECKS+='bugprone-misplaced-widening-cast,bugprone-incorrect-roundings,bugprone-sizeof-expression,'
CHECKS+='bugprone-too-small-loop-variable'
CPPCHECK_FLAGS=(--enable=warning,performance,portability --std=c11 --inline-suppr --error-exitcode=1 --quiet
                --template='{file}:{line}:{column}: {severity}: {message} [{id}]' -I firmware -I hal)

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The planted fault: x is returned unset when n <= 0.
printf 'int planted(int n)\n{\n    int x;\n    if (n > 0) x = n;\n    return x;\n}\n' > "$tmp/planted.c"

mapfile -t dirs < <(find . -path ./build -prune -o -name '*.c' -print | cut -d/ -f2 | sort -u)
mapfile -t files < <(find "${dirs[@]}" -name '*.c' | sort)
[ ${#files[@]} -gt 0 ] || { echo "lint.sh: no C sources found" >&2; exit 2; }
echo "sources: ${#files[@]} files in ${dirs[*]}"

# The flags clang-tidy compiles a file with. The demo's generated script
# table is made afresh here, and its frame counts are any valid ones.
board_gen=$(find hal -name script2c.awk | head -n 1)
if [ -n "$board_gen" ]; then
    awk -f "$board_gen" firmware/io.h tests/demo.script > "$tmp/demo_script.h" || bad "cannot generate demo_script.h with $board_gen"
fi
flags_for() {
    local common="-std=c11 -Ifirmware -Ihal -I$tmp"
    case $1 in
    hal/*/*riscv*|hal/*riscv*/*) echo "$common --target=riscv32-unknown-elf -march=rv32imac -ffreestanding" ;;
    hal/avr/*) echo "$common --target=avr -mmcu=atmega2560 -isystem /usr/lib/avr/include -ffreestanding" ;;
    hal/*/*) echo "$common --target=arm-none-eabi -mcpu=cortex-m0 -mthumb -ffreestanding -DDEMO_FRAMES=1800 -DDEMO_CRC_EVERY=180" ;;
    *) echo "$common" ;;
    esac
}
tidy_one() { # file -> its findings as "path:line:col: warning: ... [check]"
    # shellcheck disable=SC2046
    clang-tidy --quiet --checks="$CHECKS" "$1" -- $(flags_for "$1") 2>&1 |
        grep -E '(warning|error): ' | sed "s|^$PWD/||"
}

# ---- cppcheck
if ! command -v cppcheck >/dev/null; then
    bad "cppcheck is not installed"
else
    cppcheck "${CPPCHECK_FLAGS[@]}" "${dirs[@]}" > "$tmp/cppcheck" 2>&1
    rc=$?
    n=$(grep -cE '^[^ ]+:[0-9]+:[0-9]+: ' "$tmp/cppcheck")
    if [ $rc -eq 0 ] && [ "$n" -eq 0 ]; then ok "cppcheck: no findings in ${dirs[*]}"
    else grep -E '^[^ ]+:[0-9]+:[0-9]+: ' "$tmp/cppcheck"; bad "cppcheck: $n findings (exit $rc)"; fi
    if cppcheck "${CPPCHECK_FLAGS[@]}" "$tmp/planted.c" 2>&1 | grep -q 'uninitvar'; then
        ok "cppcheck sees a planted uninitialised variable"
    else bad "cppcheck missed a planted uninitialised variable"; fi
fi

# ---- clang-tidy, two files at a time
if ! command -v clang-tidy >/dev/null; then
    bad "clang-tidy is not installed"
else
    export -f tidy_one flags_for
    export CHECKS tmp
    printf '%s\n' "${files[@]}" | xargs -P 2 -I{} bash -c 'tidy_one "$1" > "$tmp/tidy.$(echo "$1" | tr / _)"' _ {}
    cat "$tmp"/tidy.* > "$tmp/tidy"
    n=$(wc -l < "$tmp/tidy")
    if [ "$n" -eq 0 ]; then ok "clang-tidy: no findings in ${#files[@]} files"
    else cat "$tmp/tidy"; bad "clang-tidy: $n findings"; fi
    if clang-tidy --quiet --checks="$CHECKS" "$tmp/planted.c" -- -std=c11 2>&1 | grep -q 'clang-analyzer-core'; then
        ok "clang-tidy sees a planted garbage return value"
    else bad "clang-tidy missed a planted garbage return value"; fi
fi

# ---- function size: a function's body runs from a "{" alone at the start
# of a line to the next "}" at the start of a line (the layout every file
# here has). A longer function is split into named steps.
FUNCTION_LINES=80
long_functions() {
    awk -v limit=$FUNCTION_LINES '
        /^\{/ { start = FNR; name = prev }
        /^\}/ && start { n = FNR - start - 1
                         if (n > limit) printf "%s:%d: %s: %d lines\n", FILENAME, start, name, n
                         start = 0 }
        /^[A-Za-z_].*\(/ { prev = $0 }' "$@"
}
mapfile -t core < <(find firmware -name '*.c' | sort)
long_functions "${core[@]}" > "$tmp/long"
if [ ! -s "$tmp/long" ]; then ok "no function in firmware/ over $FUNCTION_LINES lines (${#core[@]} files)"
else cat "$tmp/long"; bad "functions in firmware/ over $FUNCTION_LINES lines: $(wc -l < "$tmp/long")"; fi
{ printf 'int planted_long(int x)\n{\n'; for _ in $(seq 81); do printf '    x += 1;\n'; done; printf '    return x;\n}\n'; } > "$tmp/long.c"
if long_functions "$tmp/long.c" | grep -q 'planted_long'; then ok "the size rule sees a planted 82-line function"
else bad "the size rule missed a planted 82-line function"; fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
