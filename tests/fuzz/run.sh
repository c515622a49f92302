#!/bin/sh
# Runs one libFuzzer target for a bounded time, as `meson test --suite fuzz` does:
#     run.sh EXE NAME SECONDS SOURCE_ROOT BUILD_DIR
# Corpora: BUILD_DIR/fuzz-corpus/NAME (first, so that what the run finds is kept there and never in the
# source tree), the committed seeds SOURCE_ROOT/tests/fuzz/corpus/NAME, and the seeds tools/fuzz-seeds.py
# builds from ../shared/reference into BUILD_DIR/fuzz-seeds/NAME. A crash's input goes to
# BUILD_DIR/fuzz-artifacts/. SOURCE_ROOT/tests/fuzz/dict/NAME.dict, if there is one, is libFuzzer's
# dictionary. OG_FUZZ_SECONDS overrides SECONDS. Prints the executions and the corpus.
set -eu
exe=$1
name=$2
seconds=${OG_FUZZ_SECONDS:-$3}
src=$4
build=$5
work=$build/fuzz-corpus/$name
seeds=$build/fuzz-seeds/$name
artifacts=$build/fuzz-artifacts
log=$build/fuzz-$name.log
mkdir -p "$work" "$artifacts"
if [ ! -d "$seeds" ] && command -v python3 >/dev/null 2>&1; then
    python3 "$src/tools/fuzz-seeds.py" "$name" "$seeds" "$src/../shared" || true
fi
set -- "$work" "$src/tests/fuzz/corpus/$name"
[ -d "$seeds" ] && set -- "$@" "$seeds"
dict=$src/tests/fuzz/dict/$name.dict
[ -f "$dict" ] && set -- -dict="$dict" "$@"
rc=0
start=$(date +%s)
# -timeout: one input taking this long is a hang; -error_exitcode=1: a finding fails the test (libFuzzer's own
# default, 77, is what meson takes for a skip); -rss_limit_mb: the .ork reader may hold a 256 MiB
# decompressed design at once, under ASan
"$exe" -max_total_time="$seconds" -timeout=30 -error_exitcode=1 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$artifacts/$name-" "$@" >"$log" 2>&1 || rc=$?
elapsed=$(($(date +%s) - start))
runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
corpus=$(sed -n 's/^#[0-9]*.*corp: \([0-9]*\)\/.*/\1/p' "$log" | tail -1)
echo "fuzz-$name: ${runs:-?} executions in ${elapsed} s, corpus of ${corpus:-?} inputs (log: $log)"
if [ $rc -ne 0 ]; then
    echo "fuzz-$name: FAILED (exit $rc); the crash and its input:"
    grep -E '^(==|SUMMARY|artifact_prefix|Test unit written|fuzz-)' "$log" | head -20
    grep -v "^#" "$log" | tail -40
fi
exit $rc
