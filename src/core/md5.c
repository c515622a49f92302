/* MD5, written from RFC 1321 for the motor digest (figures-beyond-the-text.md) so that firmware can
 * match motors without a host library. Not for security: MD5 is broken as a cryptographic hash. */
#include <string.h>
#include "ogive/motor.h"

/* T[i] = floor(2^32 * |sin(i + 1)|), RFC 1321 section 3.4. */
static const uint32_t md5_t[64] = {
    0xd76aa478u, 0xe8c7b756u, 0x242070dbu, 0xc1bdceeeu,
    0xf57c0fafu, 0x4787c62au, 0xa8304613u, 0xfd469501u,
    0x698098d8u, 0x8b44f7afu, 0xffff5bb1u, 0x895cd7beu,
    0x6b901122u, 0xfd987193u, 0xa679438eu, 0x49b40821u,
    0xf61e2562u, 0xc040b340u, 0x265e5a51u, 0xe9b6c7aau,
    0xd62f105du, 0x02441453u, 0xd8a1e681u, 0xe7d3fbc8u,
    0x21e1cde6u, 0xc33707d6u, 0xf4d50d87u, 0x455a14edu,
    0xa9e3e905u, 0xfcefa3f8u, 0x676f02d9u, 0x8d2a4c8au,
    0xfffa3942u, 0x8771f681u, 0x6d9d6122u, 0xfde5380cu,
    0xa4beea44u, 0x4bdecfa9u, 0xf6bb4b60u, 0xbebfbc70u,
    0x289b7ec6u, 0xeaa127fau, 0xd4ef3085u, 0x04881d05u,
    0xd9d4d039u, 0xe6db99e5u, 0x1fa27cf8u, 0xc4ac5665u,
    0xf4292244u, 0x432aff97u, 0xab9423a7u, 0xfc93a039u,
    0x655b59c3u, 0x8f0ccc92u, 0xffeff47du, 0x85845dd1u,
    0x6fa87e4fu, 0xfe2ce6e0u, 0xa3014314u, 0x4e0811a1u,
    0xf7537e82u, 0xbd3af235u, 0x2ad7d2bbu, 0xeb86d391u,
};

/* Left-rotation amounts of the four rounds, four per round (section 3.4). */
static const unsigned md5_shift[4][4] = {
    {7, 12, 17, 22}, {5, 9, 14, 20}, {4, 11, 16, 23}, {6, 10, 15, 21}};

static uint32_t rotate_left(uint32_t x, unsigned n)
{
    return (x << n) | (x >> (32u - n));
}

/* One 64-byte block: the four rounds of sixteen operations. The message words are little-endian. */
static void md5_block(uint32_t state[4], const unsigned char block[64])
{
    uint32_t x[16];
    uint32_t a = state[0], b = state[1], c = state[2], d = state[3];
    unsigned i;

    for (i = 0; i < 16; i++)
        x[i] = (uint32_t)block[4 * i] | (uint32_t)block[4 * i + 1] << 8 | (uint32_t)block[4 * i + 2] << 16 |
               (uint32_t)block[4 * i + 3] << 24;

    for (i = 0; i < 64; i++) {
        uint32_t f, tmp;
        unsigned word, round = i / 16u;
        switch (round) {
        case 0: /* F(X,Y,Z) = XY v not(X) Z */
            f = (b & c) | (~b & d);
            word = i;
            break;
        case 1: /* G(X,Y,Z) = XZ v Y not(Z) */
            f = (b & d) | (c & ~d);
            word = (5u * i + 1u) % 16u;
            break;
        case 2: /* H(X,Y,Z) = X xor Y xor Z */
            f = b ^ c ^ d;
            word = (3u * i + 5u) % 16u;
            break;
        default: /* I(X,Y,Z) = Y xor (X v not(Z)) */
            f = c ^ (b | ~d);
            word = (7u * i) % 16u;
            break;
        }
        tmp = d;
        d = c;
        c = b;
        b = b + rotate_left(a + f + md5_t[i] + x[word], md5_shift[round][i % 4u]);
        a = tmp;
    }
    state[0] += a;
    state[1] += b;
    state[2] += c;
    state[3] += d;
}

void og_motor_md5_init(og_motor_md5 *ctx)
{
    /* section 3.3: the initial buffer A, B, C, D */
    ctx->state[0] = 0x67452301u;
    ctx->state[1] = 0xefcdab89u;
    ctx->state[2] = 0x98badcfeu;
    ctx->state[3] = 0x10325476u;
    ctx->count_low = 0;
    ctx->count_high = 0;
}

void og_motor_md5_update(og_motor_md5 *ctx, const void *data, size_t size)
{
    const unsigned char *p = data;
    unsigned used = (unsigned)(ctx->count_low & 63u);
    uint32_t low = ctx->count_low + (uint32_t)size;

    if (low < ctx->count_low)
        ctx->count_high++;
    ctx->count_low = low;
    if (sizeof(size_t) > 4)
        ctx->count_high += (uint32_t)((uint64_t)size >> 32);

    if (used) {
        unsigned room = 64u - used;
        if (size < room) {
            memcpy(ctx->block + used, p, size);
            return;
        }
        memcpy(ctx->block + used, p, room);
        md5_block(ctx->state, ctx->block);
        p += room;
        size -= room;
    }
    while (size >= 64) {
        md5_block(ctx->state, p);
        p += 64;
        size -= 64;
    }
    if (size)
        memcpy(ctx->block, p, size);
}

void og_motor_md5_final(og_motor_md5 *ctx, unsigned char out[16])
{
    /* section 3.1-3.2: a 1 bit, zeros to 56 mod 64 bytes, then the length in bits, little-endian */
    static const unsigned char padding[64] = {0x80};
    unsigned char length[8];
    uint32_t bits_low = ctx->count_low << 3;
    uint32_t bits_high = ctx->count_high << 3 | ctx->count_low >> 29;
    unsigned used = (unsigned)(ctx->count_low & 63u);
    unsigned i;

    for (i = 0; i < 4; i++) {
        length[i] = (unsigned char)(bits_low >> (8 * i));
        length[4 + i] = (unsigned char)(bits_high >> (8 * i));
    }
    og_motor_md5_update(ctx, padding, used < 56 ? 56u - used : 120u - used);
    og_motor_md5_update(ctx, length, 8);
    for (i = 0; i < 16; i++)
        out[i] = (unsigned char)(ctx->state[i / 4] >> (8 * (i % 4)));
}

void og_motor_md5_to_hex(const unsigned char sum[16], char out[OG_MOTOR_DIGEST_SIZE])
{
    static const char hex[] = "0123456789abcdef";
    int i;
    for (i = 0; i < 16; i++) {
        out[2 * i] = hex[sum[i] >> 4];
        out[2 * i + 1] = hex[sum[i] & 15];
    }
    out[32] = '\0';
}

void og_motor_md5_hex(const void *data, size_t size, char out[OG_MOTOR_DIGEST_SIZE])
{
    og_motor_md5 ctx;
    unsigned char sum[16];

    og_motor_md5_init(&ctx);
    og_motor_md5_update(&ctx, data, size);
    og_motor_md5_final(&ctx, sum);
    og_motor_md5_to_hex(sum, out);
}
