#!/usr/bin/env bash
# web_test.sh: the web page in headless Chromium against the host program
# (tests/web/web_test.js), or its live screenshot; the browser is always stopped.
# Usage: tests/web/web_test.sh PAGE HOST_PROGRAM
#        tests/web/web_test.sh --bench PAGE HOST_PROGRAM | --shot PAGE OUT.png [QUERY]
set -u
cd "$(dirname "$0")/../.."
if [ $# -lt 2 ] || { [ "${1#--}" != "$1" ] && [ $# -lt 3 ]; }; then
    echo "usage: tests/web/web_test.sh PAGE HOST_PROGRAM | --bench PAGE HOST_PROGRAM | --shot PAGE OUT.png" >&2
    exit 2
fi
case $1 in
--shot|--bench) mode=${1#--} page=$2 arg=$3 query=${4:-} ;;
*) mode=test page=$1 arg=$2 query= ;;
esac
tmp=$(mktemp -d)
browser=
stop() {
    if [ -n "$browser" ] && kill -0 "$browser" 2>/dev/null; then
        kill "$browser" 2>/dev/null
        for _ in 1 2 3 4 5 6 7 8 9 10; do kill -0 "$browser" 2>/dev/null || break; sleep 0.5; done
        kill -9 "$browser" 2>/dev/null
        wait "$browser" 2>/dev/null
    fi
    # Its renderers and helpers go with it; any that linger (found by this
    # run's own profile folder) are stopped by their ids.
    for _ in 1 2 3 4 5 6 7 8 9 10; do pgrep -f -- "$tmp/profile" > /dev/null || break; sleep 0.5; done
    pgrep -f -- "$tmp/profile" | while read -r pid; do kill -9 "$pid" 2>/dev/null; done
    rm -rf "$tmp"
}
trap stop EXIT
trap 'exit 1' INT TERM
# Port 0: the browser picks a free one and writes it into its profile.
chromium --headless=new --no-sandbox --disable-gpu --user-data-dir="$tmp/profile" \
    --remote-debugging-port=0 --no-first-run --no-default-browser-check --mute-audio \
    about:blank > "$tmp/chromium.log" 2>&1 &
browser=$!
for _ in $(seq 100); do [ -s "$tmp/profile/DevToolsActivePort" ] && break; sleep 0.2; done
if [ ! -s "$tmp/profile/DevToolsActivePort" ]; then
    echo "FAIL chromium did not open its DevTools port in 20 s:"
    tail -n 5 "$tmp/chromium.log"
    echo "0 passed, 1 failed"
    exit 1
fi
timeout -k 5 300 node tests/web/web_test.js "$mode" "$tmp/profile/DevToolsActivePort" "$page" "$arg" "$query"
