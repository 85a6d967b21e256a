/* wood.c: a steep wooden stick, the most common: each row's parts found
 * exactly where bar_pixel's rule puts them, from where the row crosses
 * the centre line, stepped from row to row without a division; no pixel
 * tested but its edge's. */
#include "draw.h"

/* Along a row c = across (or -across where uy < 0) grows by s = SUB |uy|
 * a pixel, so the row's parts begin where c passes thresholds: the edge
 * at 1 - rout, the stripes at -edge, the far side line at edge + 1, and
 * the row ends at rout (edge = (hw - SUB) UNIT, where the side lines
 * begin). The first pixel with c >= 0, xc, and r = c there (0 <= r < s)
 * place them all: T = k s + t (0 <= t < s) is passed at xc + k, or a
 * pixel on where r < t. From row to row c falls by d = q s + e (0 <= e <
 * s): xc moves by q and r by -e, and a pixel on where r turns negative. */
enum { T_EDGE, T_STRIPES, T_SIDE, T_PAST, THRESHOLDS };

/* What every row of the bar in this clip shares: the above, the steps
 * along and across a pixel, the grain's step a pixel (its bit GRAIN_BIT
 * kept as the top bit), and the side lines' colours and the edges'
 * spread, first as c grows and last; the clip's last column from its
 * first, w. For the rows between the ends that the clip does not cut:
 * rout + c at T_EDGE's pixel less r (k_lo), rout - c at T_SIDE's less r
 * (k_rs), the grain's product
 * from rout + c (g0, g1), and how many pixels past T_SIDE's a row may
 * reach (reach). */
typedef struct {
    int32_t s, q, e, sign, rout, hwu, sx;
    int32_t k[THRESHOLDS], t[THRESHOLDS];
    int32_t k_lo, k_rs, reach;
    uint32_t len, grain, dg, g0, g1, per_sx, edge_f, edge_l;
    rgb565 line_f, line_l;
    int w;
} wood_walk;

/* A row's parts as columns from the clip's first: the edge (with the side
 * line inside it) from lo, the stripes from ls, the side line and the
 * edge from rs, up to hi (not drawn). */
typedef struct { int lo, ls, rs, hi; } wood_parts;

/* Two pixels' stripes as a word, the first pixel's stripe bit 0 of the
 * index, the second's bit 1 (put together by halves in memory: no byte
 * order assumed). A constant table: its address is one load where the
 * stripes' loop needs it. */
typedef union { pixel_pair w; rgb565 px[2]; } wood_pair;
#define PAIR(first, second) { .px = { STICK_WOOD(first, 0), STICK_WOOD(second, 0) } }
static const wood_pair wood_pairs[4] = { PAIR(0, 0), PAIR(1, 0), PAIR(0, 1), PAIR(1, 1) };

/* T >= 0 as k s + t: k from 2^24 / |uy| = 2^28 / s (per), near enough
 * for a step or two to make it exact. */
static int32_t wood_split(int32_t T, int32_t s, uint32_t per, uint16_t *t_out)
{
    int32_t n = (int32_t)(((uint32_t)T >> 8) * (per >> 4) >> 16), t = T - n * s;
    for (; t < 0; n--) t += s;
    for (; t >= s; n++) t -= s;
    *t_out = (uint16_t)t;
    return n;
}

/* The thresholds of the rows' ends (rout) and their far side lines (edge
 * + 1), once a frame: under 4200 pixels away from the centre line for
 * the widest bar drawn at the steepest slope, t under s <= 2^16. */
void wood_prepare(bar *b, uint32_t per)
{
    int32_t s = SUB * absi(b->uy);
    b->wout = 0;
    b->per_sx = b->ux ? (UINT32_C(1) << 24) / (uint32_t)absi(SUB * b->ux) : 0;
    b->k_past = (int16_t)wood_split((b->hw + SUB_HALF) * UNIT, s, per, &b->t_past);
    b->k_side = (int16_t)wood_split((b->hw - SUB) * UNIT + 1, s, per, &b->t_side);
}

/* 1 - T from T's k and t. */
static inline Q16_INLINE void wood_mirror(wood_walk *k, int to, int from)
{
    int big = k->t[from] > 1;
    k->k[to] = -k->k[from] - big;
    k->t[to] = (big ? k->s : 0) + 1 - k->t[from];
}

static inline Q16_INLINE void wood_begin(wood_walk *k, const bar *b, const bar_clip *c)
{
    int32_t hw = b->hw;
    k->sign = b->uy < 0 ? -1 : 1;
    k->s = SUB * absi(b->uy);
    k->sx = SUB * b->ux;
    k->rout = (hw + SUB_HALF) * UNIT;
    k->hwu = hw * UNIT;
    k->k[T_PAST] = b->k_past;
    k->t[T_PAST] = b->t_past;
    k->k[T_SIDE] = b->k_side;
    k->t[T_SIDE] = b->t_side;
    wood_mirror(k, T_EDGE, T_PAST);
    wood_mirror(k, T_STRIPES, T_SIDE);
    /* d = sign SUB ux, and ux / uy is near slope / 1024 */
    k->q = asr(b->slope, 10);
    k->e = k->sign * k->sx - k->q * k->s;
    for (; k->e < 0; k->q--) k->e += k->s;
    for (; k->e >= k->s; k->q++) k->e -= k->s;
    k->grain = (uint32_t)b->grain;
    k->dg = (uint32_t)(k->sign * k->s) * k->grain << (31 - GRAIN_BIT);
    k->k_lo = k->rout + k->k[T_EDGE] * k->s;
    k->k_rs = k->rout - k->k[T_SIDE] * k->s;
    k->reach = k->k[T_PAST] - k->k[T_SIDE] + 1;
    k->g0 = (uint32_t)(k->hwu - k->sign * k->rout) * k->grain << (31 - GRAIN_BIT);
    k->g1 = (uint32_t)k->sign * k->grain << (31 - GRAIN_BIT);
    k->len = (uint32_t)b->len;
    k->per_sx = b->per_sx;
    k->edge_f = wood_edge[k->sign < 0];
    k->edge_l = wood_edge[k->sign > 0];
    k->line_f = wood_side[k->sign < 0][1];
    k->line_l = wood_side[k->sign > 0][1];
    k->w = c->x1 - c->x0;
}

/* The clip's first row's xc, and r there; the centre line from a at px =
 * py ux / uy, near py slope / 1024, a step or two from the exact one. */
static inline Q16_INLINE int wood_centre(const wood_walk *k, const bar *b, const bar_clip *c, int32_t *r)
{
    int32_t px0 = c->x0 * SUB + SUB_HALF - b->ax;
    int xc = (int)asr(asr(c->py * b->slope, 10) - px0 + SUB - 1, 4);
    int32_t v = k->sign * c->across0 + xc * k->s;
    for (; v < 0; xc++) v += k->s;
    for (; v >= k->s; xc--) v -= k->s;
    *r = v;
    return xc;
}

static inline Q16_INLINE int wood_at(const wood_walk *k, int i, int xc, int32_t r)
{
    return xc + k->k[i] + (r < k->t[i]);
}

/* The edge and the side line from p up to end, cc = rout - |c| at p
 * stepped by dc a pixel: the side line where the edge covers fully, else
 * blended by its cover. */
static inline Q16_INLINE void wood_line_run(rgb565 *p, const rgb565 *end, int32_t cc, int32_t dc, rgb565 line,
                                            uint32_t edge)
{
    for (; p < end; p++, cc += dc) {
        int a = cc >> COVER_SHIFT;
        if (a >= OPAQUE) *p = line;
        else blend_spread(p, edge, a);
    }
}

/* The stripes from p up to end, by the grain's product gg stepped by dg a
 * pixel (its bit GRAIN_BIT the stripe, kept as the top bit): two pixels a
 * word where the row allows it. */
static inline Q16_INLINE void wood_stripes(rgb565 *p, const rgb565 *end, uint32_t gg, uint32_t dg)
{
    uint32_t d2 = 2 * dg;
    pixel_pair *wp;
    if (p < end && ((uintptr_t)p & 2u)) {
        *p++ = wood_side[gg >> 31][0];
        gg += dg;
    }
    wp = (pixel_pair *)(void *)p;
    for (; end - p >= 2; p += 2, wp++, gg += d2) *wp = wood_pairs[gg >> 31 | (gg + dg) >> 31 << 1].w;
    if (p < end) *p = wood_side[gg >> 31][0];
}

/* A row's parts, all between the ends: c at each part's first pixel from
 * xc and r. */
static inline Q16_INLINE void wood_row(const wood_walk *k, rgb565 *row, const wood_parts *p, int xc, int32_t r)
{
    int32_t s = k->s;
    wood_line_run(row + p->lo, row + p->ls, k->rout + r + (p->lo - xc) * s, s, k->line_f, k->edge_f);
    wood_stripes(row + p->ls, row + p->rs,
                 (uint32_t)(k->hwu + k->sign * (r + (p->ls - xc) * s)) * k->grain << (31 - GRAIN_BIT), k->dg);
    wood_line_run(row + p->rs, row + p->hi, k->rout - r - (p->rs - xc) * s, -s, k->line_l, k->edge_l);
}

/* c reaches -edge, where the stripes begin, where rout + c reaches 1.5
 * pixels: as a cover, 48 (OPAQUE a pixel). */
#define STRIPES_COVER (int)(((int32_t)(SUB + SUB_HALF) * UNIT) >> COVER_SHIFT)

/* A row all between the ends that the clip does not cut, from its first
 * pixel p, cc = rout + c there, to its far side line's, rs, r the row's:
 * the edge and the side line up to where c reaches -edge (STRIPES_COVER),
 * the stripes, and the other side line and edge up to where c reaches
 * rout. */
static inline Q16_INLINE void wood_row_in(const wood_walk *k, rgb565 *p, rgb565 *rs, int32_t cc, int32_t r)
{
    int32_t s = k->s, cr;
    for (;; p++, cc += s) {
        int a = cc >> COVER_SHIFT;
        if (a >= STRIPES_COVER) break;
        if (a >= OPAQUE) *p = k->line_f;
        else blend_spread(p, k->edge_f, a);
    }
    wood_stripes(p, rs, k->g0 + (uint32_t)cc * k->g1, k->dg);
    /* (worked out here: one value fewer held over the stripes) */
    cr = k->k_rs - r - (r < k->t[T_SIDE] ? s : 0);
    for (p = rs; cr > 0; p++, cr -= s) {
        int a = cr >> COVER_SHIFT;
        if (a >= OPAQUE) *p = k->line_l;
        else blend_spread(p, k->edge_l, a);
    }
}

/* n pixels from p of a row, all past the ends, along and across at p:
 * what the round ends cover of them. (No walk passed: what a call is
 * given the compiler keeps in memory, and the walk stays in registers.) */
static Q16_NOINLINE void wood_caps(const bar *b, rgb565 *p, int n, int32_t along, int32_t across)
{
    int32_t sx = SUB * b->ux, sy = SUB * b->uy;
    for (; n > 0; n--, p++, along += sx, across += sy)
        if (along >= b->amin && along <= b->amax) bar_end_pixel(b, p, along, across);
}

/* The same from display pixel x of row y, but for the pixels that the
 * ball of the end they lie past paints opaquely (e's; where they lie past
 * either end, a bar shorter than a pixel's step, all are drawn): those
 * before the ball's, and those after. */
static Q16_NOINLINE void wood_caps_under(const bar *b, const bar_ends *e, rgb565 *p, int n, int32_t along,
                                         int32_t across, int x, int y)
{
    int c0, c1, i = 0, j = 0;
    if ((along < 0) == (along + (n - 1) * SUB * b->ux < 0)) {
        cover_row(along < 0 ? &e->a : &e->b, y, &c0, &c1);
        i = clampi(c0 - x, 0, n);
        j = clampi(c1 - x, i, n);
    }
    if (j > i) {
        wood_caps(b, p, i, along, across);
        p += j;
        n -= j;
        along += j * SUB * b->ux;
        across += j * SUB * b->uy;
    }
    wood_caps(b, p, n, along, across);
}

/* wood_caps or, where the bar has balls to leave out, wood_caps_under. */
static inline Q16_INLINE void caps(const bar *b, const bar_ends *e, rgb565 *p, int n, int32_t along,
                                   int32_t across, int x, int y)
{
    if (e) wood_caps_under(b, e, p, n, along, across, x, y);
    else wood_caps(b, p, n, along, across);
}

/* How many of n pixels from one (along there, step a pixel) lie past the
 * ends before one between them: most of the way by the reciprocal of the
 * step, never more, the rest one by one. */
static inline Q16_INLINE int wood_outside(const wood_walk *k, int32_t along, int32_t step, int n)
{
    uint32_t far;
    int i;
    if ((uint32_t)along <= k->len) return 0;
    if (!k->per_sx) return n; /* straight up: along is the row's throughout */
    far = (uint32_t)(along < 0 ? -along : along - (int32_t)k->len) >> 8;
    /* the product in 32 bits: far capped, which only shortens the leap */
    if (k->per_sx >= 2048 && far > 4096) far = 4096;
    i = mini((int32_t)(far * k->per_sx >> 16), n);
    for (along += i * step; i < n && (uint32_t)along > k->len; i++) along += step;
    return i;
}

/* A row the clip cuts, or past an end (along0 at the clip's first
 * column, display column x0, row y): the parts cut to the clip and to the
 * ends, the round ends' pixels by caps. */
static inline Q16_INLINE void wood_row_cut(const wood_walk *k, const bar *b, const bar_ends *e, rgb565 *row,
                                           wood_parts p, int32_t along0, int xc, int32_t r, int x0, int y)
{
    int lo = maxi(p.lo, 0), hi = mini(p.hi, k->w + 1), in_lo, in_hi;
    if (lo >= hi) return;
    in_lo = lo + wood_outside(k, along0 + lo * k->sx, k->sx, hi - lo);
    in_hi = in_lo >= hi ? hi : hi - wood_outside(k, along0 + (hi - 1) * k->sx, -k->sx, hi - in_lo);
    /* nothing past an end a ball hides: the pixels from lo to in_lo lie
     * past one end, or (a bar shorter than a step) past either */
    if (in_lo > lo && !(hidden(b, along0 + lo * k->sx) && hidden(b, along0 + (in_lo - 1) * k->sx)))
        caps(b, e, row + lo, in_lo - lo, along0 + lo * k->sx, k->sign * (r + (lo - xc) * k->s), x0 + lo, y);
    if (in_hi < hi && in_hi > in_lo && !hidden(b, along0 + in_hi * k->sx))
        caps(b, e, row + in_hi, hi - in_hi, along0 + in_hi * k->sx, k->sign * (r + (in_hi - xc) * k->s), x0 + in_hi,
             y);
    if (in_lo >= in_hi) return;
    p.lo = in_lo;
    p.hi = in_hi;
    p.ls = clampi(p.ls, in_lo, in_hi);
    p.rs = clampi(p.rs, in_lo, in_hi);
    wood_row(k, row, &p, xc, r);
}

/* A steep wooden bar (wout >= 0) at least a pixel wide, the frame's shape
 * sh: in each row its parts, the edge with the side line inside it, the
 * stripes, the side line and the edge, from the thresholds; the rows the
 * clip or an end cuts by wood_row_cut, less what lies under the balls at
 * its ends (e, where it has them: wout 1). */
Q16_NOINLINE void draw_wood(const frame *f, const target *t, const shape *sh)
{
    const bar *b = &sh->s.b;
    bar_ends ends;
    const bar_ends *e;
    bar_clip c = bar_start(t, b, sh->x0, sh->y0, sh->x1, sh->y1);
    wood_walk k;
    int32_t along0 = c.along0, sy = SUB * b->uy, r;
    int n, xc;
    rgb565 *row = at(t, c.x0, c.y0);
    wood_begin(&k, b, &c);
    xc = wood_centre(&k, b, &c, &r);
    e = b->wout ? bar_ends_of(f, sh, &ends) : 0;
    /* (row moves on while a row follows: never past the buffer) */
    for (n = c.y1 - c.y0; n >= 0; n--, along0 += sy, row += n >= 0 ? t->stride : 0) {
        int lo = xc + k.k[T_EDGE], rs = xc + k.k[T_SIDE];
        int32_t cc = k.k_lo + r;
        if (r < k.t[T_EDGE]) {
            lo++;
            cc += k.s;
        }
        rs += r < k.t[T_SIDE];
        /* the row's last pixel lies within reach of rs */
        if (lo >= 0 && rs + k.reach <= k.w + 1 && (uint32_t)(along0 + lo * k.sx) <= k.len &&
            (uint32_t)(along0 + (rs + k.reach - 1) * k.sx) <= k.len) {
            wood_row_in(&k, row + lo, row + rs, cc, r);
        } else {
            wood_parts p;
            p.lo = lo;
            p.ls = wood_at(&k, T_STRIPES, xc, r);
            p.rs = rs;
            p.hi = wood_at(&k, T_PAST, xc, r);
            wood_row_cut(&k, b, e, row, p, along0, xc, r, c.x0, c.y1 - n);
        }
        xc += k.q;
        r -= k.e;
        if (r < 0) {
            r += k.s;
            xc++;
        }
    }
}
