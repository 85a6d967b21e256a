#!/usr/bin/env bash
# check.sh: the quick check (make check), host only: the unit tests, the
# command line, the golden values and the documents' links; "N passed,
# N failed" last. make test runs these and everything else.
set -u
cd "$(dirname "$0")/.."
# shellcheck source=tests/tally.sh
. tests/tally.sh
run build/test/unit
run tests/cli.sh build/test/ballspring build/lab/lab
run tests/golden.sh build/test/ballspring
run tests/static/docs_check.sh   # links and anchors in README.md and docs/, README's length
total
