/* background.c: the sky, brighter towards the horizon, and the green
 * hills, darker towards the bottom, their edge a slow wave, antialiased. */
#include "draw.h"
#include "../config.h"

/* The ground's mean height, world units: the hills' waves run about it
 * and the sky brightens down to it. */
#define GROUND_MEAN 150

/* The high word of a b, from four 16-bit products (the M0 has no 64-bit
 * multiply: a call to the library's costs several times as much). */
static uint32_t mul_hi(uint32_t a, uint32_t b)
{
    uint32_t al = a & 0xFFFFu, ah = a >> 16, bl = b & 0xFFFFu, bh = b >> 16;
    uint32_t lh = al * bh, hl = ah * bl;
    return ah * bh + (lh >> 16) + (hl >> 16) + (((al * bl) >> 16) + (lh & 0xFFFFu) + (hl & 0xFFFFu)) / 65536u;
}

static void ground_knots(const frame *f, render_memory *m)
{
    /* SUB per world unit in Q16, under 2^22 for displays up to 4096 wide;
     * the ground's height below the world's top, a positive Q16 under
     * 768 units, times it, over 2^32: its depth in SUB */
    uint32_t per_px = (uint32_t)(f->s * SUB);
    /* world units per SUB in Q16, and the world x of knot 0, both modulo
     * 2^32 (Q16 wraps at 65536 units, a whole number of the waves' turns) */
    uint32_t per_sub = (uint32_t)(((int64_t)1 << 32) / (f->s * SUB));
    uint32_t wq = (uint32_t)(0 - f->ox) * per_sub;
    uint32_t per_knot = per_sub << f->shift;
    int32_t lo = INT32_MAX, hi = INT32_MIN;
    int k;
    for (k = 0; k < f->nknots; k++, wq += per_knot) {
        /* ground height in world units, Q16: the mean plus a slow wave */
        int32_t gh = GROUND_MEAN * 65536 + q16_sin((wq * 96u) >> 16) * 24 + q16_sin(((wq * 41u) >> 16) + 9000u) * 14;
        int32_t y = f->oy + (int32_t)mul_hi((uint32_t)(WORLD_H * 65536 - gh), per_px);
        m->knot[k] = y;
        lo = mini(lo, y);
        hi = maxi(hi, y);
    }
    m->knot_lo = lo;
    m->knot_hi = hi;
}

void background_begin(frame *f, render_memory *m, int knots)
{
    int width = f->width;
    for (f->shift = 7; ((width * SUB - SUB_HALF) >> f->shift) + 2 > KNOTS; f->shift++) {}
    f->nknots = ((width * SUB - SUB_HALF) >> f->shift) + 2;
    if (knots) ground_knots(f, m);
    f->knot = m->knot;
    f->hill0 = px_of(m->knot_lo);
    f->hill1 = px_of(m->knot_hi);
    f->ground0 = m->knot_lo;
    /* the sky brightens down to the ground's mean height; the hills
     * darken from their highest point to the world's bottom */
    f->sky0 = f->oy;
    f->sky_span = (int32_t)(((int64_t)(WORLD_H - GROUND_MEAN) * SUB * f->s) >> 16);
    f->ground_span = maxi(0, f->oy + (int32_t)(((int64_t)WORLD_H * SUB * f->s) >> 16) - f->ground0);
    f->sky_inv = (UINT32_C(1) << 24) / (uint32_t)(f->sky_span + 1);
    f->ground_inv = (UINT32_C(1) << 24) / (uint32_t)(f->ground_span + 1);
}
