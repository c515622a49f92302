#!/bin/sh
# Quick start: install what building and running needs (tools/deps.sh build; the test suite's tools
# come with tools/test.sh), build with the build's progress shown, and open the terminal UI on the
# design that ships with ogive (designs/simple.ork; arguments go to ogive-tui). Without the TUI (no
# ncursesw), print the built-in example design instead.
set -eu
cd "$(dirname "$0")/.."
tools/deps.sh build
if [ ! -f build/build.ninja ]; then
    echo "ogive: meson setup build"
    meson setup build >build-setup.log 2>&1 || { cat build-setup.log; exit 1; }
fi
echo "ogive: ninja -C build"
ninja -C build
if [ -x build/tui/ogive-tui ]; then
    exec build/tui/ogive-tui "$@"
fi
exec build/tools/ogive info --example "$@"
