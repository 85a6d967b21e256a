#!/usr/bin/env bash
# docs_check.sh: the documents hold together. Every relative link and
# anchor in README.md and docs/*.md leads somewhere (a file that exists, a
# heading in it), and README.md stays short enough to read (MAX_LINES).
# First the checker must catch a broken link, a broken anchor and a long
# README planted in a scratch folder. "N passed, N failed" last.
# Usage: tests/static/docs_check.sh
# shellcheck disable=SC2016  # backticks in quotes here are markdown, not commands
set -u
cd "$(dirname "$0")/../.." || exit 2
MAX_LINES=400
passed=0 failed=0
ok() { echo "ok   $1"; passed=$((passed + 1)); }
bad() { echo "FAIL $1"; failed=$((failed + 1)); }

# anchors FILE: the anchor of each heading, as GitHub makes them: lower
# case, punctuation dropped (not - or _), spaces to hyphens, and a repeated
# one numbered -1, -2, ... Fenced code is not a heading.
anchors() {
    awk '
        /^```/ { fence = !fence; next }
        fence || !/^#+ / { next }
        {
            t = $0
            sub(/^#+ +/, "", t)
            t = tolower(t)
            gsub(/[^a-z0-9 _-]/, "", t)
            gsub(/ /, "-", t)
            n = seen[t]++
            print (n ? t "-" n : t)
        }' "$1"
}

# links FILE: "LINE TARGET" for every markdown link or image outside
# fenced and inline code, except those to other sites.
links() {
    awk '
        /^```/ { fence = !fence; next }
        fence { next }
        {
            s = $0
            gsub(/`[^`]*`/, "", s)
            while (match(s, /\]\([^) ]+( "[^"]*")?\)/)) {
                t = substr(s, RSTART + 2, RLENGTH - 3)
                sub(/ ".*/, "", t)
                s = substr(s, RSTART + RLENGTH)
                if (t !~ /^[a-z]+:/) print NR, t
            }
        }' "$1"
}

# check FILE...: a FAIL line for each link that leads nowhere; prints the
# number of links it followed, and returns how many failed (at most 255).
check() {
    local f line target path anchor dest n=0 nbad=0
    for f in "$@"; do
        while read -r line target; do
            n=$((n + 1))
            path=${target%%#*}
            anchor=
            [ "$path" != "$target" ] && anchor=${target#*#}
            dest=$f
            [ -n "$path" ] && dest=$(dirname "$f")/$path
            if [ ! -e "$dest" ]; then
                echo "FAIL $f:$line: $target: no file $dest"
                nbad=$((nbad + 1))
            elif [ -n "$anchor" ] && ! anchors "$dest" | grep -qxF -- "$anchor"; then
                echo "FAIL $f:$line: $target: no heading with anchor #$anchor in $dest"
                nbad=$((nbad + 1))
            fi
        done < <(links "$f")
    done
    echo "$n links"
    return $((nbad > 255 ? 255 : nbad))
}

# The checker first: a scratch README with one good link, one to a missing
# file, one to a missing heading; and one line too many.
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$scratch/docs"
printf '# Top\n\n## A `code` heading, twice\n\n## A `code` heading, twice\n' > "$scratch/docs/a.md"
{
    echo '# Scratch'
    echo 'Good: [a](docs/a.md#a-code-heading-twice-1), [top](#scratch), `[not](a link)`.'
    echo 'Bad: [gone](docs/gone.md), [no heading](docs/a.md#nowhere).'
} > "$scratch/README.md"
out=$(check "$scratch/README.md")
nbad=$?
if [ "$nbad" -eq 2 ] && printf '%s\n' "$out" | grep -q 'gone.md' && printf '%s\n' "$out" | grep -q '#nowhere'; then
    ok "the checker finds a missing file and a missing anchor, and follows good links"
else
    bad "the checker on planted links: $nbad failures, expected 2"
    printf '%s\n' "$out"
fi
seq $((MAX_LINES + 1)) > "$scratch/long.md"
if [ "$(wc -l < "$scratch/long.md")" -gt "$MAX_LINES" ]; then
    ok "the length rule counts a file of $((MAX_LINES + 1)) lines as too long"
else
    bad "the length rule misses a file of $((MAX_LINES + 1)) lines"
fi

# The documents themselves.
for f in README.md docs/*.md; do
    out=$(check "$f")
    nbad=$?
    if [ "$nbad" -eq 0 ]; then
        ok "$f: $(printf '%s\n' "$out" | tail -n 1), all lead somewhere"
    else
        bad "$f: $nbad links lead nowhere"
        printf '%s\n' "$out" | grep '^FAIL'
    fi
done
lines=$(wc -l < README.md)
if [ "$lines" -le "$MAX_LINES" ]; then
    ok "README.md: $lines lines, at most $MAX_LINES"
else
    bad "README.md: $lines lines, more than $MAX_LINES (move the detail into a chapter in docs/)"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
