#!/bin/sh
# What is installed compiles and runs, against the installed tree alone: installs a build into a
# staging directory (meson install --destdir), then, through pkg-config only (PKG_CONFIG_PATH and
# PKG_CONFIG_SYSROOT_DIR at the staging tree, nothing of the source tree on any path):
#   - every installed public header compiles on its own, C99 -pedantic -Werror and C++ (tests/check-headers.sh);
#   - ogive-core.pc names no libxml2, its library links no heap or stdio symbol;
#   - a program on each library (tests/install/use-core.c, use-host.c) builds as C99 and as C++ and runs;
#   - the examples (examples/Makefile) build and run, their output checked (tools/check-examples.py);
#   - the library finds its installed data: pkgdatadir of ogive.pc is the directory it looks in;
#   - the README's library snippet is examples/first-flight.c (tools/readme-blocks.py).
# usage: tools/check-install.sh BUILD_DIR   (a configured and built directory; its prefix is used)
set -eu
cd "$(dirname "$0")/.."
root=$(pwd)
build=$1
stage=$root/$build/stage
work=$root/$build/installed-check
status=0
fail() { echo "FAIL: $*"; status=1; }
start=$(date +%s)
step() { echo "-- $* ($(( $(date +%s) - start )) s)"; }
rm -rf "$stage" "$work"
mkdir -p "$work"

step "meson install --destdir"
meson install -C "$build" --destdir "$stage" --quiet >"$work/install.log" 2>&1 || { cat "$work/install.log"; exit 1; }
prefix=$(meson introspect "$build" --buildoptions | python3 -c 'import json,sys; print(next(o["value"] for o in json.load(sys.stdin) if o["name"]=="prefix"))')
libdir=$(meson introspect "$build" --buildoptions | python3 -c 'import json,sys; print(next(o["value"] for o in json.load(sys.stdin) if o["name"]=="libdir"))')
case $libdir in /*) ;; *) libdir=$prefix/$libdir ;; esac
PKG_CONFIG_PATH=$stage$libdir/pkgconfig
PKG_CONFIG_SYSROOT_DIR=$stage
# (the system's .pc files stay on the path: ogive.pc's Requires.private, libxml-2.0 ..., must resolve)
export PKG_CONFIG_PATH PKG_CONFIG_SYSROOT_DIR
pc() { pkg-config "$@"; }

step "the installed headers, each alone (C99 and C++)"
inc=$(pc --variable=includedir ogive-core) # pkg-config puts the sysroot in front
[ -f "$inc/ogive/sensors.h" ] || fail "ogive/sensors.h is not installed"
for h in "$root"/include/ogive/*.h; do
    [ -f "$inc/ogive/$(basename "$h")" ] || fail "ogive/$(basename "$h") is not installed"
done
tests/check-headers.sh "$inc" "${CC:-cc}" "${CXX:-c++}" >"$work/headers.log" 2>&1 || { cat "$work/headers.log"; fail "an installed header does not compile alone"; }

step "ogive-core.pc: no libxml2, no heap"
core_flags="$(pc --cflags --libs ogive-core)"
echo "ogive-core: $core_flags"
echo "ogive:      $(pc --cflags --libs ogive)"
case "$core_flags" in *xml*|*-logive\ *|*-lz*) fail "ogive-core.pc pulls in the host layer: $core_flags" ;; esac
corelib=$stage$libdir/libogive-core.a
[ -f "$corelib" ] || fail "libogive-core.a is not installed"
tools/check-core-symbols.sh "$corelib" nm size >"$work/symbols.log" 2>&1 || { cat "$work/symbols.log"; fail "the installed core links heap or stdio symbols"; }

step "a C99 and a C++ program on each library"
host_rpath="-Wl,-rpath,$stage$libdir"
for lib in core host; do
    pkg=ogive-core
    [ $lib = host ] && pkg=ogive
    # shellcheck disable=SC2046
    ${CC:-cc} -std=c99 -pedantic -Wall -Wextra -Werror tests/install/use-$lib.c -o "$work/use-$lib-c" \
        $(pc --cflags --libs $pkg) $host_rpath || fail "use-$lib.c does not build as C99 against $pkg"
    # shellcheck disable=SC2046
    ${CXX:-c++} -x c++ -std=c++11 -pedantic -Wall -Wextra -Werror tests/install/use-$lib.c -x none -o "$work/use-$lib-cxx" \
        $(pc --cflags --libs $pkg) $host_rpath || fail "use-$lib.c does not build as C++ against $pkg"
done
datadir=$(pc --variable=pkgdatadir ogive) # in the staging tree
for v in c cxx; do
    "$work/use-core-$v" || fail "use-core ($v) failed"
    OGIVE_DATADIR=$datadir HOME=/nonexistent OGIVE_MOTORS= "$work/use-host-$v" "$datadir/designs/simple.ork" ||
        fail "use-host ($v) failed"
done

step "the library looks for its data where ogive.pc says"
want=${datadir#"$stage"} # where it is once installed
have=$(env -u OGIVE_DATADIR "$work/use-host-c")
[ "$have" = "$want" ] || fail "the library looks for its data in $have, ogive.pc says $want"
have=$(OGIVE_DATADIR=/elsewhere "$work/use-host-c")
[ "$have" = /elsewhere ] || fail "OGIVE_DATADIR does not override the data directory ($have)"
echo "og_data_dir: $want (OGIVE_DATADIR overrides it)"

step "the examples (examples/Makefile), run and checked"
make -s -C "$work" -f "$root/examples/Makefile" CC="${CC:-cc}" LDFLAGS="$host_rpath" >"$work/make.log" 2>&1 ||
    { cat "$work/make.log"; fail "the examples do not build"; }
OGIVE_PROGRAM=$stage$prefix/bin/ogive LD_LIBRARY_PATH=$stage$libdir \
    python3 tools/check-examples.py "$work" "$datadir" ../shared/reference || fail "an example did not do what it should"

step "the README's library snippet is examples/first-flight.c"
sed -n '/README\[begin\]/,/README\[end\]/p' examples/first-flight.c | sed '1d;$d' |
    { echo '```c'; cat; echo '```'; } | sed 's/^/README[library]: /' >"$work/readme-lines.txt"
python3 tools/readme-blocks.py README.md "$work/readme-lines.txt" || fail "the README's snippet is not examples/first-flight.c"

step "the documents, the examples and a man page for every command are installed"
docdir=$stage$prefix/share/doc/ogive
for f in docs/*.md README.md examples/*; do
    [ -f "$docdir/${f#docs/}" ] || [ -f "$docdir/$f" ] || fail "$f is not installed under share/doc/ogive"
done
man1=$stage$prefix/share/man/man1
ogive=$stage$prefix/bin/ogive
if [ -x "$ogive" ]; then
    # every command `ogive --help` lists ("motors add" too: ogive-motors-add.1)
    for c in $(LD_LIBRARY_PATH=$stage$libdir "$ogive" --help |
               sed -n 's/^  \([a-z][a-z-]*\( [a-z][a-z-]*\)\{0,1\}\) .*/\1/p' | tr ' ' '-'); do
        [ -f "$man1/ogive-$c.1" ] || fail "no man page for ogive $c"
    done
    for m in "$man1"/ogive*.1; do
        w=$(LC_ALL=C groff -man -ww -z "$m" 2>&1 || true)
        [ -z "$w" ] || fail "$m: $w"
    done
    [ -f "$man1/ogive-tui.1" ] || fail "no man page for ogive-tui"
    echo "man pages: $(ls "$man1" | tr '\n' ' ')"
fi

step "done"
exit $status
