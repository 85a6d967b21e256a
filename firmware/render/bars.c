/* bars.c: the sticks, wooden or of one colour, and the coils' pieces:
 * straight bars with round ends, antialiased, row by row. */
#include "draw.h"
#include "../q16.h"


/* Wood: six stripes of grain along the bar, a darker line down each side. */
const rgb565 wood_side[2][2] = { { STICK_WOOD(0, 0), STICK_WOOD(0, 1) }, { STICK_WOOD(1, 0), STICK_WOOD(1, 1) } };
const uint32_t wood_edge[2] = { SPREAD(STICK_WOOD(0, 1)), SPREAD(STICK_WOOD(1, 1)) };

/* A pixel's colour, across from the centre line; edgy: on the side line
 * or the edge, where wood has its side's colour, not the stripes'. */
static inline Q16_INLINE rgb565 bar_colour(const bar *b, int32_t across, int edgy)
{
    if (b->colour) return b->colour;
    if (edgy) return wood_side[side_of(across)][1];
    return wood_side[stripe(across + b->hw * UNIT, b->grain)][0];
}

/* One pixel of a bar past one of its ends (along outside 0..len, inside
 * amin..amax), along and across from its start: what the round end
 * covers, from the distance to the end. The pixels beside the bar, the
 * many, are drawn by draw_bar itself. */
Q16_NOINLINE void bar_end_pixel(const bar *b, rgb565 *p, int32_t along, int32_t across)
{
    int32_t hw = b->hw, o = along < 0 ? -along : along - b->len, os = o >> 12, as = absi(across) >> 12, d2, c0;
    int edgy;
    d2 = os * os + as * as;
    if (d2 >= (hw + SUB_HALF) * (hw + SUB_HALF)) return;
    edgy = hw < SUB || d2 > (hw - SUB) * (hw - SUB);
    c0 = maxi(hw, SUB);
    if (hw >= SUB_HALF && d2 <= (hw - SUB_HALF) * (hw - SUB_HALF)) *p = bar_colour(b, across, edgy);
    else blend(p, bar_colour(b, across, edgy),
               clampi((hw + SUB_HALF - tangent_dist(c0, c0 * c0, b->lin, d2)) * COVER_PER_SUB, 0, OPAQUE));
}

/* A wooden bar's solid run of a row, p up to end, g growing by sy a
 * pixel: the darker side lines where g < lo or g > hi (|across| > hw - 1
 * pixel; lo > hi: no stripes, the sides meet at g = lo), the stripes
 * alone between. g runs one way, so in three parts, each a loop of one
 * test, where one loop worked out both for each pixel. */
static inline Q16_INLINE void wood_run(rgb565 *p, const rgb565 *end, int32_t g, int32_t sy, int32_t grain,
                                       int32_t lo, int32_t hi)
{
    if (sy >= 0) {
        for (; p != end && g < lo; p++, g += sy) *p = wood_side[0][1];
        /* the middle, the most, two pixels at a time while both are in it */
        for (; end - p >= 2 && g + sy <= hi; p += 2, g += 2 * sy) {
            p[0] = wood_side[stripe(g, grain)][0];
            p[1] = wood_side[stripe(g + sy, grain)][0];
        }
        for (; p != end && g <= hi; p++, g += sy) *p = wood_side[stripe(g, grain)][0];
        fill(p, (int)(end - p), wood_side[1][1]);
    } else {
        for (; p != end && g > hi; p++, g += sy) *p = wood_side[1][1];
        for (; end - p >= 2 && g + sy >= lo; p += 2, g += 2 * sy) {
            p[0] = wood_side[stripe(g, grain)][0];
            p[1] = wood_side[stripe(g + sy, grain)][0];
        }
        for (; p != end && g >= lo; p++, g += sy) *p = wood_side[stripe(g, grain)][0];
        fill(p, (int)(end - p), wood_side[0][1]);
    }
}

/* A bar's solid run of a row, p up to end, across at p growing by sy a
 * pixel: one colour, or the wood's stripes and side lines. */
static inline Q16_INLINE void solid_run(const bar *b, rgb565 *p, rgb565 *end, int32_t across, int32_t sy)
{
    int32_t hw = b->hw, edge = hw >= SUB ? (hw - SUB) * UNIT : -1;
    if (b->colour) fill(p, (int)(end - p), b->colour);
    else if (edge >= 0) wood_run(p, end, across + hw * UNIT, sy, b->grain, hw * UNIT - edge, hw * UNIT + edge);
    else wood_run(p, end, across + hw * UNIT, sy, b->grain, hw * UNIT, hw * UNIT - 1); /* under two pixels wide: all side line */
}

/* A row of n pixels from p of a bar at least a pixel wide, all between
 * its ends (along within 0..len), across at p growing by sy a pixel. What
 * a pixel gets depends on across alone, and across runs one way: walked
 * so that it grows, the row is outside (across <= -rout), the edge, the
 * solid run (|across| <= rin), the other edge and outside again, each
 * part a loop of one test; the solid run is found from both ends, as
 * bar_row_ends finds it, but without the test of along. */
static inline Q16_INLINE void bar_row(const bar *b, rgb565 *p, int n, int32_t across, int32_t sy, int32_t rout,
                                      int32_t rin)
{
    int dir = 1;
    rgb565 *stop, *q;
    int32_t c = across, e;
    /* the edges' colours spread, wood's by its side (across < 0, > 0) */
    uint32_t so_l = b->colour ? spread(b->colour) : wood_edge[0], so_r = b->colour ? so_l : wood_edge[1];
    if (sy < 0) {
        /* walked from the right */
        p += n - 1;
        dir = -1;
        c = across + (n - 1) * sy;
        sy = -sy;
    }
    stop = p + n * dir;
    for (; p != stop && c <= -rout; p += dir) c += sy;
    for (; p != stop && c < -rin; p += dir, c += sy)
        blend_spread(p, so_l, (rout + c) >> COVER_SHIFT);
    if (p == stop) return;
    if (c > rin) {
        /* stepped over the solid run: the row has none */
        for (; p != stop && c < rout; p += dir, c += sy)
            blend_spread(p, so_r, (rout - c) >> COVER_SHIFT);
        return;
    }
    /* p is solid; the other edge from the far end back to the last solid pixel */
    q = stop - dir;
    e = c + (int32_t)((q - p) * dir) * sy;
    for (; q != p && e >= rout; q -= dir) e -= sy;
    for (; q != p && e > rin; q -= dir, e -= sy)
        blend_spread(q, so_r, (rout - e) >> COVER_SHIFT);
    if (dir > 0) solid_run(b, p, q + 1, c, sy);
    else solid_run(b, q, p + 1, e, -sy);
}

/* A row of n pixels from p that reaches past an end of the bar, along and
 * across at p: from either end of it in to the solid run, pixel by pixel,
 * past what lies outside, blending the antialiased edge beside the bar
 * here and leaving the round ends to bar_end_pixel; the run itself by its
 * stripes (a bar's solid pixels in a row are one run, for it is convex). */
static inline Q16_INLINE void bar_row_ends(const bar *b, rgb565 *p, int n, int32_t along, int32_t across)
{
    int32_t hw = b->hw, rout = (hw + SUB_HALF) * UNIT, rin = hw >= SUB_HALF ? (hw - SUB_HALF) * UNIT : -1;
    int32_t edge = hw >= SUB ? (hw - SUB) * UNIT : -1;
    int32_t sx = SUB * b->ux, sy = SUB * b->uy, ra, rc;
    uint32_t len = (uint32_t)b->len;
    rgb565 *q = p + n - 1;
    for (; p <= q; p++, along += sx, across += sy) {
        int32_t a = absi(across);
        if (a >= rout) continue;
        if ((uint32_t)along <= len) {
            if (a <= rin) break;
            blend(p, bar_colour(b, across, a > edge), (rout - a) >> COVER_SHIFT);
        } else if (along >= b->amin && along <= b->amax) {
            bar_end_pixel(b, p, along, across);
        }
    }
    if (p > q) return;
    ra = along + (int32_t)(q - p) * sx;
    rc = across + (int32_t)(q - p) * sy;
    for (; q > p; q--, ra -= sx, rc -= sy) {
        int32_t a = absi(rc);
        if (a >= rout) continue;
        if ((uint32_t)ra <= len) {
            if (a <= rin) break;
            blend(q, bar_colour(b, rc, a > edge), (rout - a) >> COVER_SHIFT);
        } else if (ra >= b->amin && ra <= b->amax) {
            bar_end_pixel(b, q, ra, rc);
        }
    }
    solid_run(b, p, q + 1, across, sy);
}

/* One row of a bar: its candidate pixels (near the centre line when the
 * bar is steep), nothing when it lies wholly past a hidden end, and the
 * rest drawn by bar_row between the ends or bar_row_ends. along and
 * across at the column x0, and py (SUB) of the row from a. */
static inline Q16_INLINE void bar_row_at(const target *t, const bar *b, int y, int x0, int x1, int32_t py,
                                         int32_t along0, int32_t across0)
{
    int32_t hw = b->hw, rout = (hw + SUB_HALF) * UNIT, rin = hw >= SUB_HALF ? (hw - SUB_HALF) * UNIT : -1;
    int32_t sx = SUB * b->ux, sy = SUB * b->uy, along, across, ra;
    uint32_t len = (uint32_t)b->len;
    int lo = x0, hi = x1;
    if (b->halfw >= 0) {
        int32_t xc = b->ax + asr(py * b->slope, 10);
        lo = maxi(lo, px_of(xc - b->halfw));
        hi = mini(hi, px_of(xc + b->halfw));
    }
    if (lo > hi) return;
    along = along0 + (lo - x0) * sx;
    /* along runs one way over the row: a row wholly past an end that
     * a ball hides (or that its round end does not reach) is empty */
    ra = along + (hi - lo) * sx;
    if ((along < b->amin && ra < b->amin) || (along > b->amax && ra > b->amax)) return;
    across = across0 + (lo - x0) * sy;
    /* a wooden bar's row between its ends, or past one a ball hides,
     * where nothing is drawn: the rest lies between the ends */
    if (!b->colour && rin >= 0 && ((uint32_t)along <= len || hidden(b, along)) &&
        ((uint32_t)ra <= len || hidden(b, ra))) {
        for (; lo <= hi && (uint32_t)along > len; lo++, along += sx) across += sy;
        for (; hi >= lo && (uint32_t)ra > len; hi--) ra -= sx;
        if (lo <= hi) bar_row(b, at(t, lo, y), hi - lo + 1, across, sy, rout, rin);
    } else {
        bar_row_ends(b, at(t, lo, y), hi - lo + 1, along, across);
    }
}

/* Each row by bar_row_at; along and across at the column x0 go from row
 * to row by a step. */
void draw_bar(const target *t, const bar *b, int bx0, int by0, int bx1, int by1)
{
    bar_clip c = bar_start(t, b, bx0, by0, bx1, by1);
    int32_t sx = SUB * b->ux, sy = SUB * b->uy;
    int y;
    for (y = c.y0; y <= c.y1; y++, c.py += SUB, c.along0 += sy, c.across0 -= sx)
        bar_row_at(t, b, y, c.x0, c.x1, c.py, c.along0, c.across0);
}

/* bar_row_ends over one pixel is the rule itself: nothing outside the
 * bar, the edge blended, the solid run's colour, or the round end. */
void bar_pixel(const bar *b, rgb565 *p, int32_t along, int32_t across) { bar_row_ends(b, p, 1, along, across); }
