/* wood.c: a steep wooden stick, the most common: each row's parts found
 * from x offsets worked out once for the stick, and no pixel tested but
 * its edge's. */
#include "draw.h"

/* x offsets from the clip's left edge (SUB), raised by this so that their
 * shifts see no negative: a bar's box reaches under 2^18 SUB (EXTENT_MAX
 * and its margins) to either side of the clip's edge. In 1/1024 SUB, as
 * draw_wood steps the centre line, that is 2^31 and the offset under
 * 2^28 either way, with py slope under 2^30: within 32 bits unsigned. */
#define BIAS (INT32_C(1) << 21)

/* n pixels from p of a row past an end of a bar, along and across at p:
 * what its round end covers of them. */
static Q16_NOINLINE void cap_run(const bar *b, rgb565 *p, int n, int32_t along, int32_t across)
{
    int32_t sx = SUB * b->ux, sy = SUB * b->uy;
    for (; n > 0; n--, p++, along += sx, across += sy)
        if (along >= b->amin && along <= b->amax) bar_end_pixel(b, p, along, across);
}

/* What every row of a steep wooden bar shares: the steps along and across
 * a pixel, the edge's reach (SUB * UNIT), the grain's step a pixel, the
 * side lines' colours (and spread, for the edge's blends), left and right
 * as across grows; the centre line's x (xq) and the offsets of the parts
 * from it (k_*); the clip's last column, w, from its first; and whether
 * the clip's left edge cuts into the bar's box. */
typedef struct {
    int32_t sx, sy, rout;
    uint32_t dg, per_sx, len, edge_l, edge_r;
    rgb565 line_l, line_r;
    uint32_t xq, k_lo, k_ls, k_rs, k_hi;
    int w, cut;
} wood_walk;

/* A row's parts as columns from the clip's first: the edge (with the side
 * line inside it) from lo, the stripes from ls, the side line and the
 * edge from rs, up to hi. */
typedef struct { int lo, ls, rs, hi; } wood_parts;

/* Two pixels' stripes as a word, the first pixel's stripe bit 0 of the
 * index, the second's bit 1 (put together by halves in memory: no byte
 * order assumed). A constant table: its address is one load where the
 * stripes' loop needs it. */
typedef union { pixel_pair w; rgb565 px[2]; } wood_pair;
#define PAIR(first, second) { .px = { STICK_WOOD(first, 0), STICK_WOOD(second, 0) } }
static const wood_pair wood_pairs[4] = { PAIR(0, 0), PAIR(1, 0), PAIR(0, 1), PAIR(1, 1) };

static inline Q16_INLINE void wood_begin(wood_walk *k, const bar *b, const bar_clip *c)
{
    k->sx = SUB * b->ux;
    k->sy = SUB * b->uy;
    k->rout = (b->hw + SUB_HALF) * UNIT;
    k->dg = (uint32_t)(asr(k->sy, 8) * b->grain) << (31 - GRAIN_BIT);
    k->per_sx = b->per_sx;
    k->edge_l = wood_edge[k->sy < 0];
    k->edge_r = wood_edge[k->sy >= 0];
    k->len = (uint32_t)b->len;
    k->line_l = wood_side[k->sy < 0][1];
    k->line_r = wood_side[k->sy >= 0][1];
    /* the centre line's x from the clip's left edge, raised by BIAS, in
     * 1/1024 SUB: ax + py slope / 1024, a step of SUB slope a row; the
     * parts' first pixels are (xc + k) / SUB less BIAS / SUB, k from the
     * offsets: the edge SUB_HALF - 1 - wout, the stripes SUB_HALF - 1 -
     * wside, the side line SUB_HALF + wside, past the edge SUB_HALF + wout */
    k->xq = ((uint32_t)(b->ax - c->x0 * SUB + BIAS) << 10) + (uint32_t)(c->py * b->slope);
    k->k_lo = (uint32_t)(SUB_HALF - 1 - b->wout);
    k->k_ls = (uint32_t)(SUB_HALF - 1 - b->wside);
    k->k_rs = (uint32_t)(SUB_HALF + b->wside);
    k->k_hi = (uint32_t)(SUB_HALF + b->wout);
    k->w = c->x1 - c->x0;
}

/* This row's parts, and the centre line on to the next row. */
static inline Q16_INLINE wood_parts wood_row_parts(wood_walk *k, const bar *b)
{
    uint32_t xc = k->xq >> 10;
    wood_parts r;
    r.lo = (int)((xc + k->k_lo) >> 4) - BIAS / SUB;
    r.hi = (int)((xc + k->k_hi) >> 4) - BIAS / SUB - 1;
    r.ls = (int)((xc + k->k_ls) >> 4) - BIAS / SUB;
    r.rs = (int)((xc + k->k_rs) >> 4) - BIAS / SUB;
    k->xq += (uint32_t)(SUB * b->slope);
    return r;
}

/* A row cut by the clip, or past an end (along at lo and ra at hi): the
 * parts cut to the clip and to the ends, a hidden end left out, a round
 * one's pixels by cap_run. Returns whether any part is left between the
 * ends. */
static inline Q16_INLINE int wood_trim(const wood_walk *k, const bar *b, rgb565 *row, wood_parts *r,
                                       int32_t along, int32_t ra, int32_t across0)
{
    int32_t sx = k->sx, along_lo;
    uint32_t len = k->len;
    int lo = r->lo, hi = r->hi, lo0, hi0;
    if (lo < 0) {
        along -= lo * sx;
        lo = 0;
    }
    if (hi > k->w) {
        ra -= (hi - k->w) * sx;
        hi = k->w;
    }
    if (lo > hi) return 0;
    lo0 = lo;
    hi0 = hi;
    along_lo = along;
    /* in to the first pixel between the ends: most of the way by the
     * reciprocal of the step, the rest (a pixel) one by one */
    if ((uint32_t)along > len) {
        int n = (int)(((uint32_t)(along < 0 ? -along : along - (int32_t)len) >> 8) * k->per_sx >> 16);
        n = mini(n, hi - lo + 1);
        lo += n;
        along += n * sx;
    }
    if ((uint32_t)ra > len) {
        int n = (int)(((uint32_t)(ra < 0 ? -ra : ra - (int32_t)len) >> 8) * k->per_sx >> 16);
        n = mini(n, hi - lo + 1);
        hi -= n;
        ra -= n * sx;
    }
    for (; lo <= hi && (uint32_t)along > len; lo++) along += sx;
    for (; hi >= lo && (uint32_t)ra > len; hi--) ra -= sx;
    if (lo > lo0 && !hidden(b, along_lo)) cap_run(b, row + lo0, lo - lo0, along_lo, across0 + lo0 * k->sy);
    if (hi < hi0 && !hidden(b, along_lo + (hi0 - lo0) * sx))
        cap_run(b, row + hi + 1, hi0 - hi, along_lo + (hi + 1 - lo0) * sx, across0 + (hi + 1) * k->sy);
    if (lo > hi) return 0;
    r->lo = lo;
    r->hi = hi;
    r->ls = clampi(r->ls, lo, hi + 1);
    r->rs = clampi(r->rs, lo, hi + 1);
    return 1;
}

/* The edge and the side line from p up to end, across cc at p: the side
 * line where the edge covers fully, else blended by its cover. Returns
 * across at end. */
static inline Q16_INLINE int32_t wood_line_run(rgb565 *p, const rgb565 *end, int32_t cc, int32_t sy, int32_t rout,
                                               rgb565 line, uint32_t edge)
{
    for (; p != end; p++, cc += sy) {
        int a = (rout - absi(cc)) >> COVER_SHIFT;
        if (a >= OPAQUE) *p = line;
        else if (a > 0) blend_spread(p, edge, a);
    }
    return cc;
}

/* The stripes from p up to end, by the grain's product gg stepped by dg a
 * pixel (its bit GRAIN_BIT the stripe, kept as the top bit): two pixels a
 * word where the row allows it. */
static inline Q16_INLINE void wood_stripes(rgb565 *p, const rgb565 *end, uint32_t gg, uint32_t dg)
{
    uint32_t d2 = 2 * dg;
    pixel_pair *wp;
    if (p != end && ((uintptr_t)p & 2u)) {
        *p++ = wood_side[gg >> 31][0];
        gg += dg;
    }
    wp = (pixel_pair *)(void *)p;
    for (; end - p >= 2; p += 2, wp++, gg += d2) *wp = wood_pairs[gg >> 31 | (gg + dg) >> 31 << 1].w;
    if (p != end) *p = wood_side[gg >> 31][0];
}

/* The stripes' first pixel of a row between the ends, as the row's
 * geometry places it: from ls (along there a) on, the first pixel where
 * along is within the bar, else past hi. The grain steps from there, so
 * that where the clip cuts the row in the stripes are the ones drawn where
 * it does not. */
static inline Q16_INLINE int grain_start(const wood_walk *k, int ls, int hi, int32_t a)
{
    if ((uint32_t)a > k->len) {
        int skip = (int)(((uint32_t)(a < 0 ? -a : a - (int32_t)k->len) >> 8) * k->per_sx >> 16);
        skip = mini(skip, hi - ls + 1);
        ls += skip;
        a += skip * k->sx;
        for (; ls <= hi && (uint32_t)a > k->len; ls++) a += k->sx;
    }
    return ls;
}

/* A row of draw_wood's that the clip cuts in on the left: the same parts,
 * the grain stepped from the stripes' first pixel as the row's geometry
 * places it (r.ls, or the first pixel past it between the ends), not from
 * the first one the clip leaves. */
static Q16_NOINLINE void wood_row_cut(const wood_walk *k, const bar *b, rgb565 *row, wood_parts r, int32_t along0,
                                      int32_t across0)
{
    int32_t along = along0 + r.lo * k->sx, ra = along + (r.hi - r.lo) * k->sx;
    int ls = grain_start(k, r.ls, r.hi, along0 + r.ls * k->sx);
    if (!wood_trim(k, b, row, &r, along, ra, across0)) return;
    wood_line_run(row + r.lo, row + r.ls, across0 + r.lo * k->sy, k->sy, k->rout, k->line_l, k->edge_l);
    wood_stripes(row + r.ls, row + r.rs,
                 ((uint32_t)(asr(across0 + ls * k->sy + b->hw * UNIT, 8) * b->grain) << (31 - GRAIN_BIT)) +
                     (uint32_t)(r.ls - ls) * k->dg,
                 k->dg);
    wood_line_run(row + r.rs, row + r.hi + 1, across0 + r.rs * k->sy, k->sy, k->rout, k->line_r, k->edge_r);
}

/* A steep wooden bar (wout >= 0) at least a pixel wide: in each row its
 * parts, the edge with the side line inside it, the stripes, the side
 * line and the edge, lie between x offsets from its centre line worked
 * out once for the bar, and no pixel is tested but the edge's for its
 * cover (from across, exact; a full cover is the side line). The side
 * lines are the outer stripes' colour, one on either side. */
Q16_NOINLINE void draw_wood(const target *t, const bar *b, int bx0, int by0, int bx1, int by1)
{
    bar_clip c = bar_start(t, b, bx0, by0, bx1, by1);
    wood_walk k;
    int32_t along0 = c.along0, across0 = c.across0;
    int n;
    rgb565 *row = at(t, c.x0, c.y0);
    wood_begin(&k, b, &c);
    k.cut = c.x0 > bx0;
    /* (row moves on while a row follows: never past the buffer) */
    for (n = c.y1 - c.y0; n >= 0; n--, along0 += k.sy, across0 -= k.sx, row += n >= 0 ? t->stride : 0) {
        wood_parts r = wood_row_parts(&k, b);
        int32_t along = along0 + r.lo * k.sx, ra = along + (r.hi - r.lo) * k.sx, cc;
        if (r.lo < 0 && k.cut) {
            wood_row_cut(&k, b, row, r, along0, across0);
            continue;
        }
        if (r.hi > k.w || (uint32_t)along > k.len || (uint32_t)ra > k.len)
            if (!wood_trim(&k, b, row, &r, along, ra, across0)) continue;
        cc = wood_line_run(row + r.lo, row + r.ls, across0 + r.lo * k.sy, k.sy, k.rout, k.line_l, k.edge_l);
        wood_stripes(row + r.ls, row + r.rs,
                     (uint32_t)(asr(cc + b->hw * UNIT, 8) * b->grain) << (31 - GRAIN_BIT), k.dg);
        wood_line_run(row + r.rs, row + r.hi + 1, across0 + r.rs * k.sy, k.sy, k.rout, k.line_r, k.edge_r);
    }
}
