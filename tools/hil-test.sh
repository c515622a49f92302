#!/bin/sh
# Hardware in the loop, end to end (meson test hil-pty): the reference flight computer flown
#   1. in process (`ogive hil --in-process`),
#   2. as a separate process on a pseudo-terminal (`ogive hil --pty --exec ogive-fc-hil`), lock-step,
#      recording the run,
# and requires the two runs' commands (times, devices, altitudes) to be the same lines: lock-step is
# deterministic, so "within one frame" holds with nothing to spare. Then replays the recording into
# the flight computer without the simulator and requires its answers to be the recorded ones, byte for
# byte. Checks in both runs: drogue within 0.5 s of apogee, main at 150 m +- 5 m, nothing under thrust
# or below 50 m.
#   usage: tools/hil-test.sh BUILD_DIR DESIGN.ork
set -eu
build=$1
design=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
checks="--add-drogue 0.15 --check-drogue 0.5 --check-main 150:5 --check-no-fire-under-thrust --check-min-altitude 50"
# shellcheck disable=SC2086
"$build/tools/ogive" hil "$design" --in-process $checks >"$tmp/local.txt"
# shellcheck disable=SC2086
"$build/tools/ogive" hil "$design" --pty --exec "$build/tools/ogive-fc-hil {}" \
    --record "$tmp/run" $checks >"$tmp/pty.txt"
grep -E '^ +[0-9.]+ s  (deploy|ignite|cant|stop)' "$tmp/local.txt" >"$tmp/local.cmd"
grep -E '^ +[0-9.]+ s  (deploy|ignite|cant|stop)' "$tmp/pty.txt" >"$tmp/pty.cmd"
cat "$tmp/pty.txt"
[ "$(wc -l <"$tmp/pty.cmd")" -eq 2 ] || { echo "FAIL: the board on the pty did not deploy two devices"; exit 1; }
diff "$tmp/local.cmd" "$tmp/pty.cmd" || { echo "FAIL: the pty run's commands differ from the in-process run's"; exit 1; }
echo "the pty run's commands are the in-process run's"
"$build/tools/ogive-fc-hil" --replay "$tmp/run.tx" --out "$tmp/replay.rx"
cmp "$tmp/run.rx" "$tmp/replay.rx" || { echo "FAIL: the replay's answers differ from the recorded ones"; exit 1; }
echo "the replay answers byte for byte as the board did ($(wc -c <"$tmp/run.rx") bytes)"
