#!/bin/sh
# page.sh: writes the self-contained page: the template with the core (as
# base64), the demo script, compare.js and hal.js in place of their marker
# lines.
# Usage: hal/web/page.sh TEMPLATE CORE.wasm HAL.js COMPARE.js DEMO.script OUT.html
set -eu
tmpl=$1 wasm=$2 js=$3 cmp=$4 demo=$5 out=$6
# Inside a <script> element only these could end it early or change how it is read.
for f in "$js" "$cmp" "$demo"; do
    if grep -qi -e '</script' -e '<!--' "$f"; then
        echo "page.sh: $f contains '</script' or '<!--', which would break the page" >&2
        exit 2
    fi
done
trap 'rm -f "$out.b64" "$out.tmp"' EXIT
base64 -w 0 "$wasm" > "$out.b64"
awk -v core="$out.b64" -v js="$js" -v cmp="$cmp" -v demo="$demo" '
    function put(file,   line) {
        while ((getline line < file) > 0) print line
        close(file)
    }
    $0 == "@CORE_WASM@" { put(core); print ""; next }
    $0 == "@HAL_JS@" { put(js); next }
    $0 == "@COMPARE_JS@" { put(cmp); next }
    $0 == "@DEMO_SCRIPT@" { put(demo); next }
    { print }
' "$tmpl" > "$out.tmp"
if grep -q '^@[A-Z_]*@$' "$out.tmp"; then
    echo "page.sh: $tmpl: a marker was left unfilled" >&2
    exit 2
fi
mv "$out.tmp" "$out"
