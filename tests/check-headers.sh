#!/bin/sh
# Build-only test: every public header compiles on its own as C99 with -pedantic -Werror, and from C++.
# usage: check-headers.sh INCLUDE_DIR CC [CXX]
set -u
inc=$1
cc=$2
cxx=${3:-}
status=0
for h in "$inc"/ogive/*.h; do
    name=ogive/$(basename "$h")
    for real in "" "-DOG_REAL_FLOAT"; do
        if ! printf '#include "%s"\nint og_header_test_%s;\n' "$name" x | \
            $cc -std=c99 -pedantic -Wall -Wextra -Werror $real -I"$inc" -fsyntax-only -x c - ; then
            echo "FAIL: $name as C99 $real"
            status=1
        fi
        if [ -n "$cxx" ] && ! printf '#include "%s"\nint og_header_test_x;\n' "$name" | \
            $cxx -std=c++11 -pedantic -Wall -Wextra -Werror $real -I"$inc" -fsyntax-only -x c++ - ; then
            echo "FAIL: $name as C++ $real"
            status=1
        fi
    done
    echo "ok: $name"
done
exit $status
