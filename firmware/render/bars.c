/* bars.c: the sticks, wooden or of one colour, and the coils' pieces:
 * straight bars with round ends, antialiased, row by row. */
#include "draw.h"
#include "../q16.h"


/* The bar's unit vector and length from a to b; 0 when it is too big. */
static int bar_line(bar *b, spt a, spt e)
{
    uint32_t len;
    if (absi(e.x) >= EXTENT_MAX || absi(e.y) >= EXTENT_MAX) return 0;
    len = q16_isqrt64((uint64_t)((int64_t)e.x * e.x + (int64_t)e.y * e.y));
    b->ax = a.x;
    b->ay = a.y;
    if (len == 0) { b->ux = UNIT; b->uy = 0; }
    else { b->ux = e.x * UNIT / (int32_t)len; b->uy = e.y * UNIT / (int32_t)len; }
    b->len = (int32_t)len * UNIT;
    return 1;
}

/* (a body's sticks mostly share one half width) */
void bar_style(bar *b, int32_t hw, rgb565 colour, const bar *like)
{
    b->hw = hw;
    if (like && like->hw == hw) {
        b->lin = like->lin;
        b->grain = like->grain;
    } else {
        b->lin = tangent_lin(maxi(hw, SUB));
        b->grain = 393216 / (2 * hw + 1);
    }
    b->colour = colour;
    b->halfw = -1;
    b->wout = -1;
}

/* How far along from a ball's centre a bar's pixels lie under it, when
 * the ball paints opaquely up to d2 = cover2 and the pixels lie within
 * across of the centre line (both SUB): such a pixel's distance^2 is
 * (along^2 + across^2) / |u|^2, and |u|^2 >= (1 - 2^-10) UNIT^2 (each
 * component truncated by under one). In along units, 0 for none. */
static int32_t bar_cover(int32_t cover2, int32_t across)
{
    int32_t room = cover2 - (cover2 >> 10) - 1 - across * across;
    return room > 0 ? (int32_t)q16_isqrt32((uint32_t)room) * UNIT : 0;
}

/* A stick; an end whose ball (drawn later, opaque over the end) hides it
 * is cut off square, and the box shrinks to the corners when both are.
 * Nor is what lies under a hiding ball drawn at all: past a hiding end
 * the bar is drawn from cut along from the ball's centre, where no pixel
 * beside it is under the ball any more (bar_cover's for the bar's reach
 * across, rout, and 1/16 pixel: the end b's ball is at e, which the
 * rounded unit vector puts skew across and off from len along; off comes
 * off the cut, and with skew over 1/16 pixel there is no cut at b). The
 * part drawn then runs along from a + cut, over len less both cuts:
 * draw_bar takes cut off along, and the rest goes on as before. cover2:
 * how far the hiding balls paint opaquely, the less of the two. */
void add_bar(frame *f, spt a, spt b, int32_t hw, rgb565 colour, int hide_a, int hide_b, int32_t cover2)
{
    shape *sh = &f->shapes[f->nshapes];
    bar *br = &sh->s.b;
    spt e = { b.x - a.x, b.y - a.y };
    int32_t cut_a = 0, cut_b = 0;
    if (hw < 0 || hw >= RADIUS_MAX || !bar_line(br, a, e)) return;
    sh->kind = SHAPE_BAR;
    bar_style(br, hw, colour, f->nshapes > 0 && sh[-1].kind == SHAPE_BAR ? &sh[-1].s.b : 0);
    bar_box(sh, a, b, hw, br->len);
    if (hide_a || hide_b) {
        /* a body's sticks mostly share it: worked out once for them */
        if (f->cut_hw != hw || f->cut_cover2 != cover2) {
            f->cut_hw = hw;
            f->cut_cover2 = cover2;
            f->cut = bar_cover(cover2, hw + SUB_HALF + 1);
        }
        if (hide_a) cut_a = mini(f->cut, br->len);
        if (hide_b && absi(e.x * br->uy - e.y * br->ux) <= UNIT)
            cut_b = mini(maxi(f->cut - absi(e.x * br->ux + e.y * br->uy - br->len), 0), br->len - cut_a);
    }
    if (hide_a && hide_b) {
        int32_t mx = (hw + SUB_HALF) * absi(br->uy) / UNIT + SUB + (br->len >> 24);
        int32_t my = (hw + SUB_HALF) * absi(br->ux) / UNIT + SUB + (br->len >> 24);
        sh->x0 = px_of(mini(a.x, b.x) - mx);
        sh->x1 = px_of(maxi(a.x, b.x) + mx);
        sh->y0 = px_of(mini(a.y, b.y) - my);
        sh->y1 = px_of(maxi(a.y, b.y) + my);
    }
    br->cut = cut_a;
    br->len -= cut_a + cut_b;
    br->amin = hide_a ? 0 : -(hw + SUB_HALF) * UNIT;
    br->amax = hide_b ? br->len : br->len + (hw + SUB_HALF) * UNIT;
    /* Steep enough, and small enough for the product in 32 bits: each row
     * visits only the pixels near the centre line. The margin covers the
     * slope's truncation (under 1/1024 a SUB of height, rows / 64 SUB in
     * all), the floors and the offsets' own rounding (4 SUB). The x
     * offsets from the centre line come from one division, 2^24 / |uy|
     * (under 2^17, for |uy| >= UNIT / 16 less the rounding), each a floor
     * less at most a SUB. */
    if (steep(sh, br->ux, br->uy)) {
        int32_t per = (1 << 24) / absi(br->uy), wout = (hw + SUB_HALF) * per >> 12;
        br->slope = br->ux * 1024 / br->uy;
        br->halfw = wout + 4 + (sh->y1 - sh->y0) / 64;
        if (!colour && hw >= SUB) {
            br->wout = wout;
            br->wside = (hw - SUB) * per >> 12;
            br->per_sx = br->ux ? (1u << 24) / (uint32_t)absi(SUB * br->ux) : 0;
        }
    }
    f->nshapes++;
}

/* Wood: six stripes of grain along the bar, a darker line down each side. */
const rgb565 wood_side[2][2] = { { STICK_WOOD(0, 0), STICK_WOOD(0, 1) }, { STICK_WOOD(1, 0), STICK_WOOD(1, 1) } };
const uint32_t wood_edge[2] = { SPREAD(STICK_WOOD(0, 1)), SPREAD(STICK_WOOD(1, 1)) };

static inline Q16_INLINE rgb565 bar_colour(const bar *b, int32_t across, int edgy)
{
    int32_t g = across + b->hw * UNIT;
    if (b->colour) return b->colour;
    return wood_side[(((g > 0 ? g : 0) >> 8) * b->grain >> GRAIN_BIT) & 1][edgy];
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
 * pixel: the darker side line where g < lo or g > hi (|across| > hw - 1
 * pixel), the stripes alone between. g runs one way, so in three parts,
 * each a loop of one test, where one loop worked out both for each pixel. */
static inline Q16_INLINE void wood_run(rgb565 *p, const rgb565 *end, int32_t g, int32_t sy, int32_t grain,
                                       int32_t lo, int32_t hi)
{
    if (sy >= 0) {
        for (; p != end && g < lo; p++, g += sy) *p = wood_side[stripe(g, grain)][1];
        /* the middle, the most, two pixels at a time while both are in it */
        for (; end - p >= 2 && g + sy <= hi; p += 2, g += 2 * sy) {
            p[0] = wood_side[stripe(g, grain)][0];
            p[1] = wood_side[stripe(g + sy, grain)][0];
        }
        for (; p != end && g <= hi; p++, g += sy) *p = wood_side[stripe(g, grain)][0];
    } else {
        for (; p != end && g > hi; p++, g += sy) *p = wood_side[stripe(g, grain)][1];
        for (; end - p >= 2 && g + sy >= lo; p += 2, g += 2 * sy) {
            p[0] = wood_side[stripe(g, grain)][0];
            p[1] = wood_side[stripe(g + sy, grain)][0];
        }
        for (; p != end && g >= lo; p++, g += sy) *p = wood_side[stripe(g, grain)][0];
    }
    for (; p != end; p++, g += sy) *p = wood_side[stripe(g, grain)][1];
}

/* A bar's solid run of a row, p up to end, across at p growing by sy a
 * pixel: one colour, or the wood's stripes and side lines. */
static inline Q16_INLINE void solid_run(const bar *b, rgb565 *p, rgb565 *end, int32_t across, int32_t sy)
{
    int32_t hw = b->hw, edge = hw >= SUB ? (hw - SUB) * UNIT : -1;
    if (b->colour) fill(p, (int)(end - p), b->colour);
    else if (edge >= 0) wood_run(p, end, across + hw * UNIT, sy, b->grain, hw * UNIT - edge, hw * UNIT + edge);
    else wood_run(p, end, across + hw * UNIT, sy, b->grain, 1, 0); /* under two pixels wide: all side line */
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
    int32_t c = across, e, hwu = b->hw * UNIT, grain = b->grain;
    /* the edge's colour spread, or 0 for the wood's, by its stripe */
    uint32_t so = b->colour ? spread(b->colour) : 0;
    if (sy < 0) {
        /* walked from the right */
        p += n - 1;
        dir = -1;
        c = across + (n - 1) * sy;
        sy = -sy;
    }
    stop = p + n * dir;
    for (; p != stop && c <= -rout; p += dir) c += sy;
    /* here c + hwu, the grain's g, may be just below 0 */
    for (; p != stop && c < -rin; p += dir, c += sy)
        blend_spread(p, so ? so : wood_edge[stripe(c + hwu > 0 ? c + hwu : 0, grain)], (rout + c) >> COVER_SHIFT);
    if (p == stop) return;
    if (c > rin) {
        /* stepped over the solid run: the row has none */
        for (; p != stop && c < rout; p += dir, c += sy)
            blend_spread(p, so ? so : wood_edge[stripe(c + hwu, grain)], (rout - c) >> COVER_SHIFT);
        return;
    }
    /* p is solid; the other edge from the far end back to the last solid pixel */
    q = stop - dir;
    e = c + (int32_t)((q - p) * dir) * sy;
    for (; q != p && e >= rout; q -= dir) e -= sy;
    for (; q != p && e > rin; q -= dir, e -= sy)
        blend_spread(q, so ? so : wood_edge[stripe(e + hwu, grain)], (rout - e) >> COVER_SHIFT);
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
