#!/bin/sh
# Benchmarks: every reference design's simulations, in the double and the float build.
#   tools/bench.sh [--callgrind] [--json]
# Wall-clock figures (flights per second, us per flight, ns per step) are noisy on shared machines;
# --callgrind prints instructions per flight and per step instead (valgrind, repeatable).
set -eu
cd "$(dirname "$0")/.."
shared=../shared/reference
if [ ! -d "$shared/designs" ]; then
    echo "bench: skipped: $shared is absent (the reference designs and motors live there)"
    exit 0
fi
callgrind=0
json=""
for a in "$@"; do
    case $a in
        --callgrind) callgrind=1 ;;
        --json) json=--json ;;
        *) echo "usage: tools/bench.sh [--callgrind] [--json]" >&2; exit 2 ;;
    esac
done
for real in double float; do
    dir=build-bench-$real
    [ -f "$dir/build.ninja" ] || meson setup "$dir" -Dreal=$real -Dbuildtype=release -Dtests=disabled >/dev/null
    ninja -C "$dir" tools/ogive >/dev/null
    for f in "$shared"/designs/*.ork; do
        case $(basename "$f") in v1-*) m=$shared/motors/thrustcurve-2010 ;; *) m=$shared/motors/thrustcurve-2015 ;; esac
        if [ $callgrind -eq 1 ]; then
            out=$(valgrind --tool=callgrind --toggle-collect=og_sim_run --callgrind-out-file=/dev/null \
                  "$dir/tools/ogive" bench "$f" --motors "$m" -n 1 --json 2>&1)
            ir=$(echo "$out" | sed -n 's/.*Collected : *\([0-9]*\).*/\1/p; s/.*refs: *\([0-9,]*\).*/\1/p' | tr -d , | tail -1)
            steps=$(echo "$out" | grep -o '"steps_per_flight": [0-9.]*' | awk '{s += $2} END {print s}')
            flights=$(echo "$out" | grep -o '"flights": [0-9]*' | wc -l)
            printf '%-6s %-42s %3d flights %12s instructions, %6.0f per flight step\n' "$real" "$(basename "$f")" \
                "$flights" "$ir" "$(echo "$ir $steps" | awk '{ if ($2 > 0) print $1 / $2; else print 0 }')"
        else
            "$dir/tools/ogive" bench "$f" --motors "$m" $json
        fi
    done
done
# loading: every reference design, and every reference motor (both thrustcurve sets)
ninja -C build-bench-double tools/ogive-bench-load >/dev/null
echo "load (double, release):"
build-bench-double/tools/ogive-bench-load "$shared"/designs/*.ork "$shared"/motors/thrustcurve-2010 \
    "$shared"/motors/thrustcurve-2015 | sed 's/^/  /'
