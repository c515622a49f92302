#!/bin/sh
# Benchmarks: every reference design's simulations, in the double and the float build.
#   tools/bench.sh [--callgrind | --phases] [--json] [--real double|float] [NAME...]
# Wall-clock figures (flights per second, us per flight, ns per step) are noisy on shared machines;
# --callgrind prints instructions per flight and per step instead (valgrind, repeatable), for each
# file and each of its simulations. --phases prints, per flight phase (thrust, coast, descent, with
# separated branches), the steps and instructions of each simulation and its speed against OpenRocket
# (tools/bench-phases.py says how that is measured or estimated). NAME... limits the run to the designs
# whose names contain one.
set -eu
cd "$(dirname "$0")/.."
shared=../shared/reference
if [ ! -d "$shared/designs" ]; then
    echo "bench: skipped: $shared is absent (the reference designs and motors live there)"
    exit 0
fi
callgrind=0
phases=0
json=""
reals="double float"
names=""
while [ $# -gt 0 ]; do
    case $1 in
        --callgrind) callgrind=1 ;;
        --phases) phases=1 ;;
        --json) json=--json ;;
        --real) [ $# -gt 1 ] || { echo "bench: --real needs double or float" >&2; exit 2; }; reals=$2; shift ;;
        -*) echo "usage: tools/bench.sh [--callgrind | --phases] [--json] [--real double|float] [NAME...]" >&2; exit 2 ;;
        *) names="$names $1" ;;
    esac
    shift
done
if [ $phases -eq 1 ]; then
    dir=build-bench-double
    [ -f "$dir/build.ninja" ] || meson setup "$dir" -Dreal=double -Dbuildtype=release -Dtests=disabled >/dev/null
    ninja -C "$dir" tools/ogive-bench-phases >/dev/null
    # shellcheck disable=SC2086
    exec python3 tools/bench-phases.py "$dir" $names
fi
for real in $reals; do
    dir=build-bench-$real
    [ -f "$dir/build.ninja" ] || meson setup "$dir" -Dreal=$real -Dbuildtype=release -Dtests=disabled >/dev/null
    ninja -C "$dir" tools/ogive >/dev/null
    for f in "$shared"/designs/*.ork; do
        if [ -n "$names" ]; then
            want=0
            for n in $names; do case $(basename "$f") in *"$n"*) want=1 ;; esac; done
            [ $want -eq 1 ] || continue
        fi
        case $(basename "$f") in v1-*) m=$shared/motors/thrustcurve-2010 ;; *) m=$shared/motors/thrustcurve-2015 ;; esac
        if [ $callgrind -eq 1 ]; then
            # one profile dump per simulation: dump k+1 (taken as flight k+1 starts) holds flight k
            tmp=$(mktemp -d)
            out=$(valgrind --tool=callgrind --toggle-collect=og_sim_run --dump-before=og_sim_init_stamped \
                  --callgrind-out-file="$tmp/cg" "$dir/tools/ogive" bench "$f" --motors "$m" -n 1 --json 2>&1)
            ir=$(echo "$out" | sed -n 's/.*Collected : *\([0-9]*\).*/\1/p; s/.*refs: *\([0-9,]*\).*/\1/p' | tr -d , | tail -1)
            steps=$(echo "$out" | grep -o '"steps_per_flight": [0-9.]*' | awk '{s += $2} END {print s}')
            flights=$(echo "$out" | grep -o '"flights": [0-9]*' | wc -l)
            printf '%-6s %-42s %3d flights %12s instructions, %6.0f per flight step\n' "$real" "$(basename "$f")" \
                "$flights" "$ir" "$(echo "$ir $steps" | awk '{ if ($2 > 0) print $1 / $2; else print 0 }')"
            # per simulation (a skipped one has no flight, hence no dump)
            k=1
            echo "$out" | grep -o '"name": "[^"]*", "flights": [0-9]*, "flights_per_second": [0-9.]*, "time_per_flight_us": [0-9.]*, "steps_per_flight": [0-9.]*' |
                sed 's/"name": "\([^"]*\)".*"steps_per_flight": \([0-9.]*\)/\2 \1/' | while read -r st name; do
                k=$((k + 1))
                if [ -f "$tmp/cg.$k" ]; then d="$tmp/cg.$k"; else d="$tmp/cg"; fi
                fi_=$(sed -n 's/^summary: *//p' "$d")
                printf '         %-40.40s %5.0f steps %10s instructions, %6.0f per step\n' "$name" "$st" "$fi_" \
                    "$(echo "$fi_ $st" | awk '{ if ($2 > 0) print $1 / $2; else print 0 }')"
            done
            rm -rf "$tmp"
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
