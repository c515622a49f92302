#!/bin/sh
# The dual-deployment reference design (OpenRocket's example: a drogue at apogee, a 42" main at 500 ft,
# 152.4 m) flown by ogive hil with the bundled flight computer, its channels mapped by the design's
# roles (meson tests hil-dual-in-process, hil-dual-pty; tools/hil-qemu.sh flies it on the emulated
# board). Required: the drogue opens within 1 s of the true apogee, the main at 152.4 m +- 10 m; the
# figures are printed (docs/hil-protocol.md quotes them).
#   usage: tools/hil-dual.sh in-process|pty|device:PATH BUILD_DIR [options for ogive hil...]
# Exit 77 (skipped) without ../shared/reference.
set -eu
mode=$1
build=$2
shift 2
root=$(cd "$(dirname "$0")/.." && pwd)
design=$root/../shared/reference/designs/or24-dual-parachute-deployment.ork
[ -f "$design" ] || { echo "SKIP: $design is absent"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
case $mode in
in-process) link=--in-process ;;
pty) link="--pty --exec $build/tools/ogive-fc-hil {}" ;;
device:*) link="--device ${mode#device:}" ;;
*) echo "usage: tools/hil-dual.sh in-process|pty|device:PATH BUILD_DIR" >&2; exit 2 ;;
esac
# only what the reference flight computer reads
printf 'baro.temperature.rate_hz = 0\naccel.high.rate_hz = 0\ngyro.rate_hz = 0\nmag.rate_hz = 0\ngps.rate_hz = 0\naccel.low.rate_hz = 100\n' \
    >"$tmp/sensors.cfg"
rc=0
# shellcheck disable=SC2086
if [ "$mode" = pty ]; then
    "$build/tools/ogive" hil "$design" --pty --exec "$build/tools/ogive-fc-hil {}" --board-deploys --check-drogue 1 \
        --check-main 152.4:10 --check-no-fire-under-thrust --sensors "$tmp/sensors.cfg" "$@" >"$tmp/out.txt" 2>&1 || rc=$?
else
    "$build/tools/ogive" hil "$design" $link --board-deploys --check-drogue 1 --check-main 152.4:10 \
        --check-no-fire-under-thrust --sensors "$tmp/sensors.cfg" "$@" >"$tmp/out.txt" 2>&1 || rc=$?
fi
grep -v '^  \[board' "$tmp/out.txt"
[ $rc -eq 0 ] || { echo "FAIL: the dual-deployment design ($mode): exit $rc"; exit 1; }
grep -q 'recovery device 1: .*, drogue: the design deploys it at apogee' "$tmp/out.txt" &&
    grep -q 'recovery device 0: .*, main: the design deploys it at 152.4 m' "$tmp/out.txt" ||
    { echo "FAIL: the roles were not taken from the design"; exit 1; }
d=$(sed -n 's/^  ok: drogue (device 1) opened at \([0-9.]*\) s, \([-+0-9.]*\) s from apogee (\([0-9.]*\) s).*/\1 \2 \3/p' "$tmp/out.txt")
m=$(sed -n 's/^  ok: main (device 0) opened at \([0-9.]*\) s, \([0-9.]*\) m, \([-+0-9.]*\) m from.*/\1 \2 \3/p' "$tmp/out.txt")
[ -n "$d" ] && [ -n "$m" ] || { echo "FAIL: no drogue or main figures"; exit 1; }
set -- $d $m
echo "figures ($mode): drogue (device 1) opened at $1 s, $2 s from the apogee at $3 s; main (device 0) at $4 s, $5 m, $6 m from 152.4 m"
if [ "$mode" = in-process ]; then
    # a drogue added to a design that has one is two devices at apogee: a usage error naming them all
    rc=0; "$build/tools/ogive" hil "$design" --in-process --add-drogue 0.1 >"$tmp/amb.txt" 2>&1 || rc=$?
    [ $rc -eq 2 ] && grep -q 'more than one device deploys at apogee' "$tmp/amb.txt" &&
        [ "$(grep -c '^  recovery device [0-2]: ' "$tmp/amb.txt")" -eq 3 ] ||
        { cat "$tmp/amb.txt"; echo "FAIL: two apogee devices were not a usage error naming them (exit $rc)"; exit 1; }
    echo "two apogee devices (--add-drogue on this design): exit 2, the three devices named"
fi
