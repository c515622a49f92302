/* A flight computer's program for hardware in the loop (docs/hil-protocol.md), as it would run on a
 * small Linux board: it speaks the protocol's framing itself (no ogive library), reads the barometer
 * samples `ogive hil` streams over a serial line, and deploys the parachute at apogee as the
 * barometer sees it (three samples a metre under the highest). It logs what it decided.
 *
 *   cc -std=c99 hil-board.c -o hil-board
 *   ogive hil design.ork --board-deploys --pty --exec "./hil-board {}" --drogue-device 0 --check-drogue 1
 *   ogive hil design.ork --board-deploys --drogue-device 0 --device /dev/ttyUSB0   (the program on the board)
 *
 * usage: hil-board SERIAL_DEVICE [RECOVERY_DEVICE]   (the device index `ogive hil` lists; default 0) */
#define _POSIX_C_SOURCE 200809L
#include <fcntl.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <unistd.h>

enum { HELLO = 0x01, SAMPLE = 0x02, FRAME = 0x03, END = 0x04, ACK = 0x81, DEPLOY = 0x82, LOG = 0x85 };

static int fd;

/* CRC-16/CCITT-FALSE: polynomial 0x1021, initial 0xFFFF, no reflection, no final XOR */
static uint16_t crc16(uint16_t crc, const uint8_t *p, size_t n)
{
    while (n--) {
        int bit;
        crc ^= (uint16_t)(*p++ << 8);
        for (bit = 0; bit < 8; bit++)
            crc = (uint16_t)(crc & 0x8000 ? (crc << 1) ^ 0x1021 : crc << 1);
    }
    return crc;
}

static void send_frame(uint8_t type, const void *payload, uint8_t n)
{
    uint8_t buf[256 + 6];
    uint16_t crc;
    buf[0] = 0xA5;
    buf[1] = 0x5A;
    buf[2] = type;
    buf[3] = n;
    memcpy(buf + 4, payload, n);
    crc = crc16(0xFFFF, buf + 2, (size_t)n + 2);
    buf[4 + n] = (uint8_t)(crc & 0xff);
    buf[5 + n] = (uint8_t)(crc >> 8);
    if (write(fd, buf, (size_t)n + 6) != (ssize_t)n + 6)
        exit(1);
}

static int read_byte(void)
{
    uint8_t c;
    return read(fd, &c, 1) == 1 ? c : -1;
}

/* The next good frame: hunts for A5 5A, checks the CRC. Returns its type, or -1 at the end of input. */
static int next_frame(uint8_t *payload, uint8_t *n)
{
    for (;;) {
        uint8_t head[2];
        int c, i;
        uint16_t crc;
        if ((c = read_byte()) < 0)
            return -1;
        if (c != 0xA5)
            continue;
        if ((c = read_byte()) < 0)
            return -1;
        if (c != 0x5A)
            continue;
        if ((c = read_byte()) < 0)
            return -1;
        head[0] = (uint8_t)c;
        if ((c = read_byte()) < 0)
            return -1;
        head[1] = (uint8_t)c;
        for (i = 0; i < head[1] + 2; i++) {
            if ((c = read_byte()) < 0)
                return -1;
            payload[i] = (uint8_t)c;
        }
        crc = crc16(crc16(0xFFFF, head, 2), payload, head[1]);
        if ((crc & 0xff) != payload[head[1]] || (crc >> 8) != payload[head[1] + 1])
            continue; /* a bad CRC: dropped, hunt again */
        *n = head[1];
        return head[0];
    }
}

static uint32_t u32_at(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static float f32_at(const uint8_t *p)
{
    uint32_t u = u32_at(p);
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

int main(int argc, char **argv)
{
    uint8_t payload[256 + 2], n;
    struct termios tio;
    double pad_pressure = 0, max_altitude = 0;
    int pad_samples = 0, falling = 0, deployed = 0, launched = 0, type;
    uint8_t device = (uint8_t)(argc > 2 ? atoi(argv[2]) : 0);

    if (argc < 2) {
        fprintf(stderr, "usage: hil-board SERIAL_DEVICE [RECOVERY_DEVICE]\n");
        return 2;
    }
    fd = open(argv[1], O_RDWR | O_NOCTTY);
    if (fd < 0) {
        perror(argv[1]);
        return 1;
    }
    if (tcgetattr(fd, &tio) == 0) { /* raw bytes, no echo, no line discipline */
        tio.c_iflag = 0;
        tio.c_oflag = 0;
        tio.c_lflag = 0;
        tio.c_cflag |= CLOCAL | CREAD;
        tio.c_cc[VMIN] = 1;
        tio.c_cc[VTIME] = 0;
        tcsetattr(fd, TCSANOW, &tio);
    }
    while ((type = next_frame(payload, &n)) >= 0) {
        if (type == SAMPLE && n >= 5 && payload[0] == 2 && n >= 9 && !launched &&
            f32_at(payload + 5) > 3.0f * 9.80665f) {
            launched = 1; /* the low-g accelerometer's axis: over 3 g */
        } else if (type == SAMPLE && n >= 9 && payload[0] == 0) {
            double pressure = f32_at(payload + 5), h;
            if (!launched) {
                pad_pressure = (pad_pressure * pad_samples + pressure) / (pad_samples + 1);
                pad_samples++;
                continue;
            }
            h = 44330.8 * (1.0 - pow(pressure / pad_pressure, 0.190263));
            if (h > max_altitude) {
                max_altitude = h;
                falling = 0;
            } else if (h < max_altitude - 1.0 && ++falling >= 3 && !deployed) {
                char text[96];
                int len = snprintf(text, sizeof text, "apogee by the barometer: %.1f m; deploying device %u",
                                   max_altitude, (unsigned)device);
                send_frame(LOG, text, (uint8_t)len);
                send_frame(DEPLOY, &device, 1);
                deployed = 1;
            }
        } else if (type == FRAME && n >= 4) {
            send_frame(ACK, payload, 4); /* the frame's sequence number, answered */
        } else if (type == END) {
            break;
        }
    }
    close(fd);
    return deployed ? 0 : 3;
}
