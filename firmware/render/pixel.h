/* pixel.h: the drawing's small arithmetic and its pixels: clip targets,
 * integer helpers, RGB565 blending and runs of pixels, all static inline. */
#ifndef BS_RENDER_PIXEL_H
#define BS_RENDER_PIXEL_H

#include <stdint.h>
#include "../io.h"
#include "../q16.h"

/* A clip rectangle [x0, x1) x [y0, y1) of the display and the buffer that
 * holds it: display pixel (x, y) is buf[(y - by) * stride + x - bx]. */
typedef struct {
    rgb565 *buf;
    int stride, bx, by;
    int x0, y0, x1, y1;
} target;

static inline Q16_INLINE rgb565 *at(const target *t, int x, int y)
{
    return &t->buf[(y - t->by) * t->stride + (x - t->bx)];
}

static inline Q16_INLINE int clampi(int v, int lo, int hi) { return v < lo ? lo : v > hi ? hi : v; }
static inline Q16_INLINE int32_t mini(int32_t a, int32_t b) { return a < b ? a : b; }
static inline Q16_INLINE int32_t maxi(int32_t a, int32_t b) { return a > b ? a : b; }
static inline Q16_INLINE int32_t absi(int32_t a) { return a < 0 ? -a : a; }

/* x / 2^n rounded down, for either sign (>> of a negative is the
 * compiler's choice in C). */
static inline Q16_INLINE int32_t asr(int32_t x, unsigned n) { return x >= 0 ? x >> n : ~(~x >> n); }

/* Coverage runs 0..32 (5 bits, as many levels as RGB565 has for red). */
#define OPAQUE 32

/* RGB565 spread over a word, green in the high half, so that each channel
 * has five spare bits above it for a product with a coverage of 0..32.
 * SPREAD: the same for constants, in tables. */
#define SPREAD_MASK 0x07E0F81Fu
#define SPREAD(c) (((uint32_t)(c) | (uint32_t)(c) << 16) & SPREAD_MASK)
static inline Q16_INLINE uint32_t spread(rgb565 c) { return ((uint32_t)c | (uint32_t)c << 16) & SPREAD_MASK; }
static inline Q16_INLINE rgb565 unspread(uint32_t m) { return (rgb565)(m | m >> 16); }

/* over on under by a cover a of 0..OPAQUE */
static inline Q16_INLINE rgb565 mix(rgb565 under, rgb565 over, int a)
{
    return unspread(((spread(under) * (uint32_t)(OPAQUE - a) + spread(over) * (uint32_t)a) >> 5) & SPREAD_MASK);
}

static inline Q16_INLINE void blend(rgb565 *p, rgb565 c, int a) { *p = mix(*p, c, a); }

/* blend with the colour already spread, so: the same sum as mix's,
 * under * 32 + (over - under) * a, one product fewer (the differences
 * wrap, the sum does not). */
static inline Q16_INLINE void blend_spread(rgb565 *p, uint32_t so, int a)
{
    uint32_t su = spread(*p);
    *p = unspread(((su << 5) + (so - su) * (uint32_t)a) >> 5 & SPREAD_MASK);
}

/* Two pixels a word: the band holds rgb565s, so the word type must be
 * allowed to alias them (a GCC attribute, as Q16_INLINE is). */
typedef uint32_t __attribute__((may_alias)) pixel_pair;

/* n pixels from p in colour c, a word at a time. */
static inline void fill(rgb565 *p, int n, rgb565 c)
{
    uint32_t v = (uint32_t)c | (uint32_t)c << 16;
    pixel_pair *w;
    if (n <= 0) return;
    if ((uintptr_t)p & 2u) { *p++ = c; n--; }
    w = (pixel_pair *)(void *)p;
    for (; n >= 16; n -= 16, w += 8) {
        w[0] = v; w[1] = v; w[2] = v; w[3] = v;
        w[4] = v; w[5] = v; w[6] = v; w[7] = v;
    }
    for (; n >= 2; n -= 2) *w++ = v;
    if (n) *(rgb565 *)(void *)w = c;
}

#endif
