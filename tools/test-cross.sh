#!/bin/sh
# The aarch64 Linux cross build (tools/cross/aarch64-linux-gnu.txt, Debian's cross compiler and arm64
# -dev packages, which tools/deps.sh installs): the host library, the CLI, the TUI and the tests are
# built for the board, its install is checked to hold libogive-core.a, ogive-core.pc, libogive, ogive
# and ogive-tui for aarch64, and the core's and the command line's tests run under qemu-user (the
# cross file's exe_wrapper). Left out under qemu: the tests that start a program of the build from a
# native script (cli, hil-pty, hil-realtime: they would need binfmt_misc), and listener, whose
# test_threads_share_model blocks for good under qemu-aarch64 7.2 (two threads flying at once; no CPU
# used: a hang of the emulator's threads, not a slow test; it passes natively in 1.5 s). Not part of tools/test.sh
# (several minutes on 2 cores: docs/install.md); a job of its own.
#   usage: tools/test-cross.sh [BUILD_DIR]   (default build-test-aarch64)
set -eu
cd "$(dirname "$0")/.."
tools/deps.sh
dir=${1:-build-test-aarch64}
status=0
start=$(date +%s)
step() { echo "-- $* ($(( $(date +%s) - start )) s)"; }
step "meson setup (cross)"
if [ ! -f "$dir/build.ninja" ]; then
    meson setup "$dir" --cross-file tools/cross/aarch64-linux-gnu.txt -Dwerror=true \
        -Dio=enabled -Dtools=enabled -Dtui=enabled -Dtests=enabled >"$dir.setup.log" 2>&1 ||
        { cat "$dir.setup.log"; exit 1; }
fi
step "ninja"
ninja -C "$dir" >"$dir.build.log" 2>&1 || { tail -40 "$dir.build.log"; exit 1; }

step "the install holds the board's libraries and programs"
rm -rf "$dir/stage"
meson install -C "$dir" --destdir stage --quiet >"$dir.install.log" 2>&1 || { cat "$dir.install.log"; exit 1; }
for f in libogive-core.a pkgconfig/ogive-core.pc pkgconfig/ogive.pc libogive.so ogive ogive-tui; do
    found=$(find "$dir/stage" -name "$(basename "$f")" \( -type f -o -type l \) | head -1)
    if [ -z "$found" ]; then
        echo "FAIL: the cross build installs no $f"
        status=1
    elif [ "${f%.pc}" = "$f" ] && [ "${f%.a}" = "$f" ] && ! file -L "$found" | grep -q "ARM aarch64"; then
        echo "FAIL: $found is not an aarch64 binary: $(file -L "$found")"
        status=1
    fi
done
aarch64-linux-gnu-nm -u "$(find "$dir/stage" -name libogive-core.a | head -1)" >/dev/null || status=1
tools/check-core-symbols.sh "$(find "$dir/stage" -name libogive-core.a | head -1)" aarch64-linux-gnu-nm aarch64-linux-gnu-size |
    tail -1 || status=1

step "the core's and the command line's tests under qemu-aarch64"
tests=$(meson test -C "$dir" --list 2>/dev/null | awk -F' / ' '$1 ~ /:(core|tools)$/ {print $2}' |
        grep -vxE 'cli|hil-pty|hil-realtime|listener' | tr '\n' ' ')
# shellcheck disable=SC2086
if meson test -C "$dir" --no-rebuild --num-processes 2 --timeout-multiplier 4 --print-errorlogs $tests \
        >"$dir.test.log" 2>&1; then
    grep -E '^(Ok|Expected Fail|Fail|Skipped|Timeout): ' "$dir.test.log"
else
    grep -E '^ *[0-9]+/[0-9]+ ' "$dir.test.log" | grep -vE ' (OK|EXPECTEDFAIL|SKIP) ' || true
    tail -60 "$dir.test.log"
    status=1
fi
step "done"
exit $status
