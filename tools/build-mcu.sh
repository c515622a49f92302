#!/bin/sh
# Links the core into a bare-metal Cortex-M4F image (tools/mcu: 256 KB flash, 64 KB RAM, no OS, newlib's
# libm) that builds the bundled design and flies it, in the double and the float build, with the small
# configuration of tools/mcu/small_config.h (the default limits do not fit 64 KB of RAM yet). Fails if
# the image links a heap or stdio symbol; prints .text, .data, .bss, the largest stack frame and the
# sizes of the design, model and flight state.
#   usage: tools/build-mcu.sh OUTDIR
set -eu
cd "$(dirname "$0")/.."
out=${1:-build-mcu}
mkdir -p "$out"
status=0
for real in float double; do
    extra="-DOG_CONFIG=$(pwd)/tools/mcu/small_config.h"
    [ $real = float ] && extra="$extra -DOG_REAL_FLOAT -fsingle-precision-constant -Wdouble-promotion"
    elf=$out/ogive-mcu-$real.elf
    ( cd "$out" && arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -Os -std=c99 \
        -ffunction-sections -fdata-sections -fstack-usage -Wall -Wextra -Werror -I"$OLDPWD/include" $extra \
        "$OLDPWD"/src/core/*.c "$OLDPWD"/tools/mcu/main.c -o "ogive-mcu-$real.elf" -T "$OLDPWD/tools/mcu/cortex-m4f.ld" \
        -nostartfiles -Wl,--gc-sections --specs=nano.specs -lm -Wl,-Map="ogive-mcu-$real.map" ) || { status=1; continue; }
    bad=$(arm-none-eabi-nm "$elf" | awk '{print $NF}' | grep -xE 'malloc|_malloc_r|calloc|realloc|free|_free_r|printf|_printf_r|puts|fopen|_sbrk|_write|_read' || true)
    if [ -n "$bad" ]; then
        echo "FAIL: the $real image links heap or stdio symbols: $bad"
        status=1
    fi
    stack=$(cat "$out"/*.su 2>/dev/null | sort -t'	' -k2 -n | tail -1 | awk -F'\t' '{print $2 " bytes in " $1}')
    arm-none-eabi-size "$elf" | tail -1 | awk -v r=$real -v s="$stack" \
        '{printf "mcu image (%s, small config): .text %d, .data %d, .bss %d bytes; largest stack frame %s\n", r, $1, $2, $3, s}'
    rm -f "$out"/*.su
done
exit $status
