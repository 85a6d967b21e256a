#!/usr/bin/env bash
# fuzz.sh: runs each libFuzzer harness (build/fuzz/NAME, from tests/fuzz/fuzz_NAME.c)
# once over its seed corpus and crash regressions, then fuzzes it for SECONDS.
# Usage: tests/fuzz/fuzz.sh SECONDS [DIR]
#   DIR (default build/fuzz) keeps each harness's working corpus, corpus-NAME,
#   seeded from tests/fuzz/corpus/NAME and tests/fuzz/crashes/NAME-*, its log NAME.log,
#   and any crash found, NAME-crash-*; tests/ itself is never written.
# One check per harness; the last line is "N passed, N failed".
set -u
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}   # the stack of a UB report too
cd "$(dirname "$0")/../.."
seconds=${1:?usage: tests/fuzz/fuzz.sh SECONDS [DIR]}
dir=${2:-build/fuzz}
passed=0 failed=0

fail() {
    echo "FAIL $h: $1"
    tail -n 40 "$log" | sed 's/^/    /'
    failed=$((failed + 1))
}

for h in script cli core term; do
    bin=build/fuzz/$h corpus=$dir/corpus-$h log=$dir/$h.log
    mkdir -p "$corpus"
    inputs=(tests/fuzz/corpus/$h/*)
    for f in tests/fuzz/crashes/$h-*; do [ -e "$f" ] && inputs+=("$f"); done
    cp "${inputs[@]}" "$corpus"/

    # Every seed and regression once (a list of files: each is run once).
    if ! "$bin" -runs=0 -artifact_prefix="$dir/$h-" "${inputs[@]}" >"$log" 2>&1; then
        fail "$(grep -E '^Running: ' "$log" | tail -n 1 | cut -d' ' -f2-) fails"
        continue
    fi
    if [ "$seconds" -eq 0 ]; then   # -max_total_time=0 would mean no limit
        echo "ok   $h: ${#inputs[@]} seeds and regressions"
        passed=$((passed + 1))
        continue
    fi

    # Then fuzz from the working corpus; a crash stops the run and is saved.
    if ! "$bin" -max_total_time="$seconds" -timeout=10 -artifact_prefix="$dir/$h-" \
            "$corpus" >"$log" 2>&1; then
        saved=$(grep -m1 -oE "written to [^ ]+" "$log" | cut -d' ' -f3)
        fail "crash, input saved as ${saved:-?} (copy it to tests/fuzz/crashes/$h-NAME as a regression)"
        continue
    fi
    read -r runs secs < <(grep -E '^Done [0-9]+ runs in [0-9]+' "$log" | awk '{print $2, $5}')
    cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -n 1 | cut -d' ' -f2)
    echo "ok   $h: ${#inputs[@]} seeds and regressions; Done $runs runs in $secs s" \
         "($((runs / (secs > 0 ? secs : 1)))/s), cov $cov, corpus $(ls "$corpus" | wc -l) inputs"
    passed=$((passed + 1))
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
