#!/bin/sh
# The README's accuracy table ("Accuracy against OpenRocket"), printed from the output of the reference
# flights test (tests/test_sim_reference.c, its lines "README: ") of the same build, so that the
# README's figures are those of the commit they sit in.
#   tools/readme-figures.sh [TEST_EXE]                 print the table
#   tools/readme-figures.sh --check README.md TEST_EXE  exit 1 if the README's table differs
# TEST_EXE: build/tests/test_sim-reference by default (a real=double build: the README's figures are
# the double build's). Exit status 77 (skipped) when the test skips because ../shared/reference is
# absent. Meson runs the check as the test readme-figures (suite reference).
set -eu
readme=
if [ "${1:-}" = "--check" ]; then
    readme=$2
    shift 2
fi
exe=${1:-build/tests/test_sim-reference}
out=$("$exe" 2>&1) || { printf '%s\n' "$out" | tail -20; echo "readme-figures: $exe failed" >&2; exit 1; }
rows=$(printf '%s\n' "$out" | sed -n 's/^README: //p')
if [ -z "$rows" ]; then
    if printf '%s\n' "$out" | grep -q '^skipped:'; then
        echo "readme-figures: skipped, $exe found no reference data"
        exit 77
    fi
    echo "readme-figures: $exe printed no README: lines" >&2
    exit 1
fi
table=$(printf '%s\n' \
    "| | designs | worst apogee | worst max velocity | worst time to apogee | worst flight time | worst ground-hit velocity |" \
    "|---|---|---|---|---|---|---|" \
    "$rows")
if [ -z "$readme" ]; then
    printf '%s\n' "$table"
    exit 0
fi
# the README's table: from its header line to the first line that is not a table row
current=$(awk '/^\| \| designs \| worst apogee/ { on = 1 } on && !/^\|/ { exit } on { print }' "$readme")
if [ "$current" != "$table" ]; then
    echo "readme-figures: the accuracy table of $readme is not the one the tests print; replace it with:"
    printf '%s\n' "$table"
    echo "(it has:)"
    printf '%s\n' "$current"
    exit 1
fi
echo "readme-figures: $readme's accuracy table is the tests' output"
