/* coils.c: the springs, each a coil of wire: a zigzag of fourteen straight
 * pieces, each walked a pixel at a time along its major axis, the wire's
 * span across it antialiased, one blend a pixel; thinner and lighter on a
 * small display. */
#include "draw.h"
#include "../q16.h"

/* A coil's wire, half-width in SUB: 1.25 pixels from half a pixel per
 * world unit up (640 x 480 and larger), and below that thinner with the
 * picture, down to half a pixel (a line one pixel wide), so that on a small
 * display (a terminal, a board's panel) the turns stay apart; and thinner
 * is lighter, so a small coil reads as a spring and not as a dark blot
 * (coil_shade, palette.h). */
#define COIL_HW (SUB + SUB / 4)
#define COIL_HW_MIN (SUB / 2)
void coil_wire(frame *f)
{
    int64_t hw = (COIL_HW * f->s) >> 15;
    int32_t thin;
    f->coil_hw = hw < COIL_HW_MIN ? COIL_HW_MIN : hw > COIL_HW ? COIL_HW : (int32_t)hw;
    thin = COIL_HW - f->coil_hw; /* 0 .. COIL_HW - COIL_HW_MIN */
    f->coil_colour = coil_shade(thin, COIL_HW - COIL_HW_MIN);
}

/* Across a piece (its minor axis) positions are in pixels * 2^16: the
 * wire's span across a column or a row, and each end pixel's cover. */
#define PX_SHIFT 16
#define PX_ONE (INT32_C(1) << PX_SHIFT)

/* Piece k's direction (1 .. 2 COILS): out from the axis, across it one
 * way and the other in turn, back to it. */
static inline Q16_INLINE int piece_dir(int k) { return k == 1 ? 0 : k == 2 * COILS ? 3 : (k & 1 ? 1 : 2); }

/* sqrt(1 + s^2) in Q14 for s = i / 32, i = 0 .. 32: how much wider than
 * the wire is its span across a column of a line of slope s. */
static const uint16_t secant[33] = {
    16384, 16392, 16416, 16456, 16512, 16583, 16670, 16771, 16888, 17020, 17165,
    17325, 17498, 17684, 17883, 18095, 18318, 18552, 18798, 19054, 19321, 19597,
    19882, 20177, 20480, 20791, 21110, 21437, 21771, 22111, 22458, 22811, 23170,
};

/* A direction's pieces, of vector (dx, dy) (SUB): the axis they are
 * walked along and which way, their run and rise, the slope, and the
 * wire's span across (its half width times sqrt(1 + slope^2), from the
 * table between its steps: within 1/8000 of it). Its pieces hold the
 * vector exactly: the joints are whole steps apart. */
static void dir_setup(coil_dir *d, int32_t dx, int32_t dy, int32_t hw)
{
    int32_t major = absi(dx) >= absi(dy) ? dx : dy, minor = major == dx ? dy : dx, am = absi(major), s, i, sec;
    d->ymajor = (uint8_t)(major != dx);
    d->sign = (int8_t)(major < 0 ? -1 : 1);
    d->span = (int16_t)am;
    d->minor = (int16_t)minor;
    if (am == 0) {
        /* a piece of no length: nothing of it drawn */
        d->slope = 0;
        d->hv = 0;
        return;
    }
    d->slope = minor * 65536 / am * d->sign;
    s = absi(d->slope);
    i = s >> 11;
    sec = i >= 32 ? secant[32] : secant[i] + (((secant[i + 1] - secant[i]) * (s & 2047)) >> 11);
    /* in pixels * 2^14: hw / 16 pixels times sec / 2^14 */
    d->hv = (uint16_t)((hw * sec) >> 4);
}

/* Whether the pieces along a and b, one after the other, share their
 * major axis and run the same way along it: then the columns (or rows)
 * up to their joint are the first's and from it the second's, and the
 * wire's outer corner is the two lines' own; else each goes on past the
 * joint by the wire's half width, and the two overlap there. */
static inline Q16_INLINE int dir_follows(const coil_dir *a, const coil_dir *b)
{
    return a->ymajor == b->ymajor && a->sign == b->sign;
}

/* The pixels a coil from a, its joints at a + k step + off(k) n, may
 * touch: its joints' box, widened by how far the wire reaches past a
 * joint (its half width along the major axis, and the span across, at
 * most half width times the square root of 2, plus as much again where a
 * line goes on past its joint), the slope's rounding and a pixel. */
static void coil_box(shape *sh, spt a, spt z, int32_t amp, int32_t hw)
{
    int32_t m = amp + hw * 5 / 2 + SUB;
    sh->x0 = px_of(mini(a.x, z.x) - m);
    sh->x1 = px_of(maxi(a.x, z.x) + m);
    sh->y0 = px_of(mini(a.y, z.y) - m);
    sh->y1 = px_of(maxi(a.y, z.y) + m);
}

void frame_add_coil(frame *f, const spt *pa, const spt *pb, int32_t amp, int32_t hw)
{
    static const int8_t across[4] = { 1, 2, -2, -1 };
    shape *sh = &f->shapes[f->nshapes];
    coil *c = &sh->s.c;
    spt a = *pa, e = { pb->x - pa->x, pb->y - pa->y }, z;
    uint32_t len;
    int i;
    /* a wire from half a pixel to its full width (its span at least a pixel) */
    if (absi(e.x) >= EXTENT_MAX || absi(e.y) >= EXTENT_MAX || amp < 0 || amp >= RADIUS_MAX || hw < COIL_HW_MIN ||
        hw > COIL_HW)
        return;
    len = q16_isqrt64((uint64_t)((int64_t)e.x * e.x + (int64_t)e.y * e.y));
    if (len == 0) return;
    sh->kind = SHAPE_COIL;
    c->ax = a.x;
    c->ay = a.y;
    /* a whole step in SUB, rounded: the last joint is within half a SUB
     * a step of b, under its ball */
    c->stepx = (int16_t)((e.x >= 0 ? e.x + COILS : e.x - COILS) / (2 * COILS));
    c->stepy = (int16_t)((e.y >= 0 ? e.y + COILS : e.y - COILS) / (2 * COILS));
    c->nx = (int16_t)(-e.y * amp / (int32_t)len);
    c->ny = (int16_t)(e.x * amp / (int32_t)len);
    for (i = 0; i < 4; i++)
        dir_setup(&c->dir[i], c->stepx + across[i] * c->nx, c->stepy + across[i] * c->ny, hw);
    z.x = a.x + 2 * COILS * c->stepx;
    z.y = a.y + 2 * COILS * c->stepy;
    coil_box(sh, a, z, amp, hw);
    f->nshapes++;
}

/* The wire's clip and pixels for pieces walked along one axis: indices
 * along it (major) and across it (minor), inclusive, and the steps in the
 * buffer along each. */
typedef struct {
    rgb565 *buf;
    int mstep, nstep;
    int m0, m1, n0, n1;
    int mb, nb;               /* the buffer's first pixel's indices */
    rgb565 colour;
    uint32_t so;
} wire_clip;

/* A span's pixel by its cover, in 1/32 pixel: 1 .. OPAQUE (all of it:
 * the colour itself). */
static inline Q16_INLINE void wire_px(rgb565 *p, uint32_t so, int32_t a) { blend_spread(p, so, (int)a); }

/* n columns (or rows) from col, each span wholly within the clip across:
 * the span across the first from top (1/32 pixel from the buffer's
 * first minor pixel, times 2^11), w32 wide (at least a pixel), top
 * stepping by slope; each span's first pixel by how much of it the span
 * covers, the ones after it opaque, the last by its share. */
static Q16_NOINLINE void spans_inside(const wire_clip *w, rgb565 *col, const rgb565 *end, int32_t top,
                                      int32_t slope, int32_t w32)
{
    uint32_t so = w->so;
    int nstep = w->nstep, mstep = w->mstep;
    for (; col != end; col += mstep, top += slope) {
        int32_t t = asr(top, PX_SHIFT - 5), a0 = OPAQUE - (t & (OPAQUE - 1)), rest = w32 - a0;
        rgb565 *p = col + (t >> 5) * nstep;
        wire_px(p, so, a0);
        for (; rest > OPAQUE; rest -= OPAQUE) {
            p += nstep;
            *p = w->colour;
        }
        if (rest > 0) wire_px(p + nstep, so, rest);
    }
}

/* The same where a span may reach past the clip across (lo .. hi, from
 * the buffer's first): a span wholly within it as above, one wholly
 * beside it skipped, the others pixel by pixel, each tested against it. */
static Q16_NOINLINE void spans_clipped(const wire_clip *w, rgb565 *col, int n, int32_t top, int32_t slope,
                                       int32_t w32)
{
    int lo = w->n0 - w->nb, hi = w->n1 - w->nb, nstep = w->nstep;
    for (; n > 0; n--, col += w->mstep, top += slope) {
        int32_t t = asr(top, PX_SHIFT - 5);
        int r = (int)(t >> 5), r1 = (int)((t + w32 - 1) >> 5);
        if (r1 < lo || r > hi) continue;
        if (r >= lo && r1 <= hi) {
            int32_t a0 = OPAQUE - (t & (OPAQUE - 1)), rest = w32 - a0;
            rgb565 *p = col + r * nstep;
            wire_px(p, w->so, a0);
            for (; rest > OPAQUE; rest -= OPAQUE) {
                p += nstep;
                *p = w->colour;
            }
            if (rest > 0) wire_px(p + nstep, w->so, rest);
            continue;
        }
        for (r = maxi(r, lo); r <= mini(r1, hi); r++)
            wire_px(col + r * nstep, w->so, mini(t + w32, (r + 1) * OPAQUE) - maxi(t, r * OPAQUE));
    }
}

/* A piece along d from the joint at major pm, minor pn (SUB): the columns
 * (or rows) whose centres lie from the joint to the next, each end
 * reaching on by e0 and e1 (SUB) where the wire goes on past the joint
 * (across, the wire reaches at most reach past the line's ends),
 * half open where the next piece takes over; the line through the joint
 * at each centre, the same whatever the clip (the slope's steps a column
 * are whole in the units across). */
static inline Q16_INLINE void wire_piece(const wire_clip *w, const coil_dir *d, int32_t pm, int32_t pn, int32_t e0,
                                         int32_t e1, int32_t reach)
{
    int i0, i1;
    rgb565 *col;
    int32_t hv = (int32_t)d->hv << 2, lo = mini(pn, pn + d->minor) - reach, hi = maxi(pn, pn + d->minor) + reach, top;
    /* nothing of it in the clip across (a band's rows, for a piece along
     * x), or along */
    if (hv == 0 || lo >= (w->n1 + 1) * SUB || hi < w->n0 * SUB) return;
    if (d->sign > 0) {
        i0 = (int)asr(pm - e0 - SUB_HALF + SUB - 1, 4);
        i1 = (int)asr(pm + d->span + e1 - SUB_HALF + SUB - 1, 4) - 1;
    } else {
        i0 = (int)asr(pm - d->span - e1 - SUB_HALF, 4) + 1;
        i1 = (int)asr(pm + e0 - SUB_HALF, 4);
    }
    i0 = maxi(i0, w->m0);
    i1 = mini(i1, w->m1);
    if (i0 > i1) return;
    top = (pn - w->nb * SUB) * (PX_ONE / SUB) - hv + asr((i0 * SUB + SUB_HALF - pm) * d->slope, 4);
    col = w->buf + (i0 - w->mb) * w->mstep;
    if (lo >= w->n0 * SUB && hi < (w->n1 + 1) * SUB)
        spans_inside(w, col, col + (i1 - i0 + 1) * w->mstep, top, d->slope, hv >> (PX_SHIFT - 6));
    else
        spans_clipped(w, col, i1 - i0 + 1, top, d->slope, hv >> (PX_SHIFT - 6));
}

/* The clips for pieces along x (columns) and along y (rows). */
static void wire_clips(wire_clip w[2], const frame *f, const target *t, const shape *sh)
{
    int x0 = maxi(sh->x0, t->x0), x1 = mini(sh->x1, t->x1 - 1), y0 = maxi(sh->y0, t->y0), y1 = mini(sh->y1, t->y1 - 1);
    wire_clip cx = { 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0 };
    cx.buf = t->buf;
    cx.nstep = t->stride;
    cx.m0 = x0;
    cx.m1 = x1;
    cx.n0 = y0;
    cx.n1 = y1;
    cx.mb = t->bx;
    cx.nb = t->by;
    cx.colour = f->coil_colour;
    cx.so = spread(f->coil_colour);
    w[0] = cx;
    w[1] = cx;
    w[1].mstep = t->stride;
    w[1].nstep = 1;
    w[1].m0 = y0;
    w[1].m1 = y1;
    w[1].n0 = x0;
    w[1].n1 = x1;
    w[1].mb = t->by;
    w[1].nb = t->bx;
}

/* How far the pieces at joint j go on past it, from on: the first two
 * pieces' joint, the ones between pieces across, the last two's; none at
 * either end. */
static inline Q16_INLINE int32_t joint_on(const int32_t on[3], int j)
{
    return j == 0 || j == 2 * COILS ? 0 : j == 1 ? on[0] : j == 2 * COILS - 1 ? on[2] : on[1];
}

/* The pieces k0 .. k1 of the coil that may reach rows y0 .. y1 - 1 (SUB):
 * the joint j lies within |n| of a + j step across the rows, and a piece
 * reaches at most m past its joints; widened by one either way for the
 * quotients' rounding. A coil with no step down the rows: all of them. */
static void pieces_in_rows(const coil *c, int32_t y0, int32_t y1, int32_t m, int *k0, int *k1)
{
    int32_t sy = c->stepy, ay = c->ay, lo, hi;
    *k0 = 1;
    *k1 = 2 * COILS;
    if (sy == 0) return;
    m += absi(c->ny);
    if (sy < 0) {
        /* the rows upside down, the step down them */
        int32_t y = y0;
        y0 = -y1;
        y1 = -y;
        ay = -ay;
        sy = -sy;
    }
    /* a + k step + m at least y0, a + (k - 1) step - m below y1 */
    lo = (y0 - m - ay) / sy - 1;
    hi = (y1 + m - ay) / sy + 2;
    *k0 = (int)clampi(lo, 1, 2 * COILS + 1);
    *k1 = (int)clampi(hi, 0, 2 * COILS);
}

/* The pieces one by one (those that may reach the clip's rows), each into
 * the clip of its major axis; where the wire goes on past a joint depends
 * on the pair of directions alone. */
Q16_NOINLINE void draw_coil(const frame *f, const target *t, const shape *sh)
{
    static const int8_t across[4] = { 1, 2, -2, -1 };
    const coil *c = &sh->s.c;
    const coil_dir *d = c->dir;
    wire_clip w[2];
    int k, k0, k1;
    int32_t hw = f->coil_hw, reach[4], most = 0, on_prev, on[3];
    spt p, v[4];
    /* how far the two pieces at a joint go on past it (joint_on) */
    on[0] = dir_follows(&d[0], &d[2]) ? 0 : hw;
    on[1] = dir_follows(&d[1], &d[2]) ? 0 : hw;
    on[2] = dir_follows(&d[1], &d[3]) ? 0 : hw;
    wire_clips(w, f, t, sh);
    for (k = 0; k < 4; k++) {
        v[k].x = c->stepx + across[k] * c->nx;
        v[k].y = c->stepy + across[k] * c->ny;
        /* the span across, as far again where it goes on past a joint,
         * and a SUB for the slope's rounding */
        reach[k] = ((int32_t)d[k].hv >> (PX_SHIFT - 2 - 4)) + hw + 1;
        most = maxi(most, reach[k]);
    }
    pieces_in_rows(c, w[1].m0 * SUB, (w[1].m1 + 1) * SUB, most + SUB, &k0, &k1);
    /* the joint k0 - 1 */
    k = k0 - 1;
    p.x = c->ax + k * c->stepx + (k == 0 || k == 2 * COILS ? 0 : k & 1 ? 1 : -1) * c->nx;
    p.y = c->ay + k * c->stepy + (k == 0 || k == 2 * COILS ? 0 : k & 1 ? 1 : -1) * c->ny;
    on_prev = joint_on(on, k);
    for (k = k0; k <= k1; k++) {
        int i = piece_dir(k);
        int32_t on_next = joint_on(on, k);
        if (d[i].ymajor) wire_piece(&w[1], &d[i], p.y, p.x, on_prev, on_next, reach[i]);
        else wire_piece(&w[0], &d[i], p.x, p.y, on_prev, on_next, reach[i]);
        on_prev = on_next;
        /* on to the next joint: the piece's own vector */
        p.x += v[i].x;
        p.y += v[i].y;
    }
}
