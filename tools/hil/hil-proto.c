/* The hardware-in-the-loop protocol: see hil-proto.h. */
#include "hil-proto.h"

enum { WAIT_SYNC1, WAIT_SYNC2, WAIT_TYPE, WAIT_LENGTH, IN_PAYLOAD };

uint16_t hil_crc16(uint16_t crc, const uint8_t *data, size_t n)
{
    size_t i;
    int b;
    for (i = 0; i < n; i++) {
        crc = (uint16_t)(crc ^ (uint16_t)(data[i] << 8));
        for (b = 0; b < 8; b++)
            crc = (uint16_t)((crc & 0x8000u) ? (((unsigned)crc << 1) ^ 0x1021u) : ((unsigned)crc << 1));
    }
    return crc;
}

void hil_put_u16(uint8_t *p, uint16_t v)
{
    p[0] = (uint8_t)(v & 0xFFu);
    p[1] = (uint8_t)(v >> 8);
}

void hil_put_u32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v & 0xFFu);
    p[1] = (uint8_t)((v >> 8) & 0xFFu);
    p[2] = (uint8_t)((v >> 16) & 0xFFu);
    p[3] = (uint8_t)(v >> 24);
}

void hil_put_f32(uint8_t *p, float v)
{
    union { float f; uint32_t u; } x;
    x.f = v;
    hil_put_u32(p, x.u);
}

uint16_t hil_get_u16(const uint8_t *p)
{
    return (uint16_t)(p[0] | (p[1] << 8));
}

uint32_t hil_get_u32(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

float hil_get_f32(const uint8_t *p)
{
    union { float f; uint32_t u; } x;
    x.u = hil_get_u32(p);
    return x.f;
}

size_t hil_encode(uint8_t *out, uint8_t type, const uint8_t *payload, size_t length)
{
    uint16_t crc;
    size_t i;
    if (length > HIL_MAX_PAYLOAD)
        return 0;
    out[0] = HIL_SYNC1;
    out[1] = HIL_SYNC2;
    out[2] = type;
    out[3] = (uint8_t)length;
    for (i = 0; i < length; i++)
        out[4 + i] = payload[i];
    crc = hil_crc16(0xFFFFu, out + 2, length + 2);
    hil_put_u16(out + 4 + length, crc);
    return length + 6;
}

void hil_parser_init(hil_parser *p)
{
    p->state = WAIT_SYNC1;
    p->type = p->length = 0;
    p->have = 0;
    p->crc_errors = p->frames = 0;
}

int hil_parser_feed(hil_parser *p, uint8_t byte, hil_msg *out)
{
    switch (p->state) {
    case WAIT_SYNC1:
        if (byte == HIL_SYNC1)
            p->state = WAIT_SYNC2;
        return 0;
    case WAIT_SYNC2:
        p->state = byte == HIL_SYNC2 ? WAIT_TYPE : byte == HIL_SYNC1 ? WAIT_SYNC2 : WAIT_SYNC1;
        return 0;
    case WAIT_TYPE:
        /* a type of no message is no frame: the sync was a payload's bytes, look again */
        if (!((byte >= HIL_MSG_HELLO && byte <= HIL_MSG_END) || (byte >= HIL_MSG_ACK && byte <= HIL_MSG_STOP))) {
            p->state = byte == HIL_SYNC1 ? WAIT_SYNC2 : WAIT_SYNC1;
            return 0;
        }
        p->type = byte;
        p->state = WAIT_LENGTH;
        return 0;
    case WAIT_LENGTH:
        if (byte > HIL_MAX_PAYLOAD) { /* not a frame: look for the next sync */
            p->state = WAIT_SYNC1;
            return 0;
        }
        p->length = byte;
        p->have = 0;
        p->state = IN_PAYLOAD;
        return 0;
    default: {
        uint8_t head[2];
        uint16_t crc;
        unsigned i;
        p->buf[p->have++] = byte;
        if (p->have < (unsigned)p->length + 2u)
            return 0;
        p->state = WAIT_SYNC1;
        head[0] = p->type;
        head[1] = p->length;
        crc = hil_crc16(hil_crc16(0xFFFFu, head, 2), p->buf, p->length);
        if (crc != hil_get_u16(p->buf + p->length)) {
            p->crc_errors++;
            return 0;
        }
        out->type = p->type;
        out->length = p->length;
        for (i = 0; i < p->length; i++)
            out->payload[i] = p->buf[i];
        p->frames++;
        return 1;
    }
    }
}
