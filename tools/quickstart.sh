#!/bin/sh
# Quick start: install what is missing, build, and open the terminal UI on the design that ships with
# ogive (designs/simple.ork; arguments go to ogive-tui). Without the TUI (no ncursesw), print the
# built-in example design instead.
set -eu
cd "$(dirname "$0")/.."
tools/deps.sh
[ -f build/build.ninja ] || meson setup build >/dev/null
ninja -C build >/dev/null
if [ -x build/tui/ogive-tui ]; then
    exec build/tui/ogive-tui "$@"
fi
exec build/tools/ogive info --example "$@"
