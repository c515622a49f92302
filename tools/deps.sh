#!/bin/sh
# Installs the Debian 12 packages ogive needs to build, test and cross-build, if any is missing.
# Uses sudo when not run as root. chromium is test-side only: tests/picture_test.py opens every picture
# in it (headless) and skips that test when it is absent.
set -eu
pkgs="meson ninja-build pkg-config gcc g++ libc6-dev libxml2-dev zlib1g-dev libminizip-dev libmd-dev libncurses-dev
      libcmocka-dev clang libclang-rt-14-dev gcc-arm-none-eabi libnewlib-arm-none-eabi binutils-arm-none-eabi
      valgrind python3 tmux qemu-system-arm socat chromium"
missing=""
for p in $pkgs; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "ogive: installing$missing"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
$sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
$sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing >/dev/null
