# tally.sh: runs a test program and adds its last "N passed, N failed" line
# to the totals; sourced by the scripts that run several (run.sh, stress.sh).
total_passed=0 total_failed=0
# run PROGRAM ARGS...: its output, then counted; no result line is a failure.
run() {
    local out last
    echo "== $*"
    out=$("$@" 2>&1)
    printf '%s\n' "$out"
    last=$(printf '%s\n' "$out" | grep -E '^[0-9]+ passed, [0-9]+ failed$' | tail -n 1)
    if [ -z "$last" ]; then
        echo "FAIL $1 printed no result line"
        total_failed=$((total_failed + 1))
        return
    fi
    total_passed=$((total_passed + $(echo "$last" | awk '{print $1}')))
    total_failed=$((total_failed + $(echo "$last" | awk '{print $3}')))
}
# total: the line over everything run, and the exit status.
total() {
    echo "$total_passed passed, $total_failed failed"
    [ "$total_failed" -eq 0 ]
}
