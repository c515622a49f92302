#!/bin/sh
# Hardware in the loop with no hardware: the reference flight computer built as a Cortex-M4F image
# (tools/mcu/fc-main.c: fc.c and its serial front end on USART2), run on QEMU's netduinoplus2 (an
# STM32F405) with that UART on a pseudo-terminal, and flown by `ogive hil --device` that pty in lock-
# step. Its deployments must be those of the same flight computer in process (`--in-process`), line
# for line. The sensors are the barometer and the low-g accelerometer at 100 Hz (what the computer
# reads; the emulated UART then carries 0.3 MB instead of 2.4 MB). Then, on the same board:
#   - the dual-deployment reference design (tools/hil-dual.sh; skipped without ../shared/reference),
#     at 10 Hz (sensors and frames) to past its main, the channels by the design's roles;
#   - two hostile images (-DFC_FAKE, tools/flight-computer/fc-fake.h): swapped channels and a board that
#     stops answering, each failing with its reason within the timeout.
#   usage: tools/hil-qemu.sh BUILD_DIR DESIGN.ork
# Exit 77 (skipped) without qemu-system-arm or arm-none-eabi-gcc.
set -eu
build=$1
design=$2
root=$(cd "$(dirname "$0")/.." && pwd)
command -v qemu-system-arm >/dev/null || { echo "SKIP: no qemu-system-arm"; exit 77; }
command -v arm-none-eabi-gcc >/dev/null || { echo "SKIP: no arm-none-eabi-gcc"; exit 77; }
tmp=$(mktemp -d)
qemu_pid=
cleanup() { [ -n "$qemu_pid" ] && kill "$qemu_pid" 2>/dev/null; wait 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT

# image NAME [-DFC_FAKE=K]: the flight computer as written for a small MCU (float only, the same flags
# as tools/test.sh's check), into $tmp/NAME.elf
image() {
    name=$1
    shift
    cflags="-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -Os -std=c99 -ffunction-sections
            -fdata-sections -Wall -Wextra -Werror -Wdouble-promotion $*"
    mkdir -p "$tmp/$name"
    for f in tools/flight-computer/fc.c tools/flight-computer/fc-link.c tools/flight-computer/fc-fake.c \
             tools/hil/hil-proto.c tools/mcu/board.c tools/mcu/fc-main.c; do
        # shellcheck disable=SC2086
        arm-none-eabi-gcc $cflags -c "$root/$f" -o "$tmp/$name/$(basename "$f" .c).o"
    done
    # shellcheck disable=SC2086
    arm-none-eabi-gcc $cflags "$tmp/$name"/*.o -o "$tmp/$name.elf" -T "$root/tools/mcu/cortex-m4f.ld" -nostartfiles \
        -Wl,--gc-sections --specs=nano.specs -lm
}

# boot ELF: QEMU, its second serial port (USART2) on a pty, whose path goes to $pty
boot() {
    [ -n "$qemu_pid" ] && { kill "$qemu_pid" 2>/dev/null; wait "$qemu_pid" 2>/dev/null || true; }
    log=$tmp/qemu-$(basename "$1" .elf).err
    qemu-system-arm -M netduinoplus2 -kernel "$1" -display none -monitor none -serial null -serial pty \
        >"$log" 2>&1 &
    qemu_pid=$!
    pty=
    i=0
    while [ $i -lt 100 ] && { [ -z "$pty" ] || [ ! -e "$pty" ]; }; do
        pty=$(sed -n 's/.*char device redirected to \(\/dev\/[^ ]*\) (label serial1).*/\1/p' "$log")
        { [ -n "$pty" ] && [ -e "$pty" ]; } || sleep 0.1
        i=$((i + 1))
    done
    [ -n "$pty" ] && [ -e "$pty" ] || { echo "FAIL: QEMU named no pty"; cat "$log"; exit 1; }
    echo "QEMU's USART2 is on $pty"
}

image fc
arm-none-eabi-size "$tmp/fc.elf" | tail -1 | awk '{printf "flight computer image: .text %d, .data %d, .bss %d bytes\n", $1, $2, $3}'
bad=$(arm-none-eabi-nm "$tmp/fc.elf" | awk '{print $NF}' |
      grep -xE 'malloc|_malloc_r|free|_free_r|printf|_printf_r|puts|_sbrk|_write|_read' || true)
[ -z "$bad" ] || { echo "FAIL: the flight computer image links heap or stdio symbols: $bad"; exit 1; }

cat >"$tmp/sensors.cfg" <<'CFG'
# only what the reference flight computer reads
baro.temperature.rate_hz = 0
accel.low.rate_hz = 100
accel.high.rate_hz = 0
gyro.rate_hz = 0
mag.rate_hz = 0
gps.rate_hz = 0
CFG
# to 36 s: past the main (33.4 s on the mini design); QEMU's emulated USART takes one byte per main-loop turn
# (about 4 KB/s here), so the whole 75 s descent would take 80 s
args="--add-drogue 0.15 --sensors $tmp/sensors.cfg --max-time 36 --check-drogue 0.5 --check-main 150:5
      --check-no-fire-under-thrust"

boot "$tmp/fc.elf"
start=$(date +%s)
# shellcheck disable=SC2086
"$build/tools/ogive" hil "$design" --device "$pty" --timeout 20 $args >"$tmp/qemu.txt" ||
    { cat "$tmp/qemu.txt"; echo "FAIL: the flight with the emulated board failed"; exit 1; }
end=$(date +%s)
# shellcheck disable=SC2086
"$build/tools/ogive" hil "$design" --in-process $args >"$tmp/local.txt"
grep -v '^  \[board' "$tmp/qemu.txt"
echo "(the emulated flight took $((end - start)) s)"
grep -E '^ +[0-9.]+ s  (deploy|ignite|cant|stop)' "$tmp/local.txt" >"$tmp/local.cmd"
grep -E '^ +[0-9.]+ s  (deploy|ignite|cant|stop)' "$tmp/qemu.txt" >"$tmp/qemu.cmd"
[ "$(wc -l <"$tmp/qemu.cmd")" -eq 2 ] || { echo "FAIL: the emulated board did not deploy two devices"; exit 1; }
diff "$tmp/local.cmd" "$tmp/qemu.cmd" || { echo "FAIL: the emulated board's commands differ from the in-process run's"; exit 1; }
echo "the emulated Cortex-M4F's deployments are the in-process flight computer's"

# the low rates of the flights below: a tenth of the bytes
printf 'baro.temperature.rate_hz = 0\naccel.high.rate_hz = 0\ngyro.rate_hz = 0\nmag.rate_hz = 0\ngps.rate_hz = 0\naccel.low.rate_hz = 10\nbaro.pressure.rate_hz = 10\n' \
    >"$tmp/slow.cfg"
slow="--sensors $tmp/slow.cfg --frame-rate 10"
start=$(date +%s)
rc=0
# shellcheck disable=SC2086
"$root/tools/hil-dual.sh" "device:$pty" "$build" --timeout 20 --max-time 33 $slow || rc=$?
[ $rc -eq 0 ] || [ $rc -eq 77 ] || { echo "FAIL: the dual-deployment design on the emulated board"; exit 1; }
echo "(the emulated dual-deployment flight took $(($(date +%s) - start)) s)"

# hostile images: each fails (exit 1) with its reason, within the timeout
for case in "swapped|FC_FAKE_SWAPPED|--max-time 11|FAIL: drogue: device 1 .*never opened" \
            "silent|FC_FAKE_SILENT|--max-time 6|did not answer frame"; do
    name=${case%%|*}; rest=${case#*|}; kind=${rest%%|*}; rest=${rest#*|}; extra=${rest%%|*}; pattern=${rest#*|}
    image "$name" "-DFC_FAKE=$kind"
    boot "$tmp/$name.elf"
    start=$(date +%s)
    rc=0
    # shellcheck disable=SC2086
    "$build/tools/ogive" hil "$design" --device "$pty" --add-drogue 0.15 --check-drogue 0.5 --pad-time 1 --timeout 2 \
        $slow $extra >"$tmp/$name.txt" 2>&1 || rc=$?
    took=$(($(date +%s) - start))
    why=$(grep -m1 -E "$pattern" "$tmp/$name.txt" || true)
    [ $rc -eq 1 ] && [ -n "$why" ] || { cat "$tmp/$name.txt"; echo "FAIL: the emulated '$name' board: exit $rc"; exit 1; }
    echo "emulated hostile board $name: exit 1 in $took s: $(echo "$why" | sed 's/^ *//')"
done
