#!/bin/sh
# Fails if the cross-built core (or the controllers' library beside it, libogive-ext.a) references the
# heap, stdio or process exit, and prints its sizes.
# usage: check-core-symbols.sh path/to/libogive-core.a [nm] [size]
set -eu
lib=$1
name=$(basename "$lib" .a)
nm=${2:-arm-none-eabi-nm}
size=${3:-arm-none-eabi-size}
bad=$($nm -u "$lib" | awk '{print $NF}' | grep -xE 'malloc|calloc|realloc|free|printf|fprintf|sprintf|snprintf|vsnprintf|vprintf|puts|putchar|fopen|fclose|fread|fwrite|fputs|fgets|fflush|fseek|ftell|stdin|stdout|stderr|_impure_ptr|exit|abort|_exit|_sbrk|sbrk|_write|_read|_open|_close|time|clock|getenv|atexit' | sort -u || true)
if [ -n "$bad" ]; then
    echo "FAIL: $name references symbols it must not use:"
    echo "$bad"
    exit 1
fi
echo "$name links no heap, stdio or exit symbol; undefined symbols:"
$nm -u "$lib" | awk '{print $NF}' | grep -v ':$' | grep -v '^og_' | sort -u | tr '\n' ' '
echo
$size -t "$lib" | tail -1 | awk -v n="$name" '{printf "%s sizes: .text %d bytes, .data %d bytes, .bss %d bytes\n", n, $1, $2, $3}'
