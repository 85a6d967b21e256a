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
#define PX_ONE (1 << PX_SHIFT)
/* a cover in pixels * 2^16 to 0..OPAQUE, rounded */
#define COVER_OF(v) (((v) + (PX_ONE / OPAQUE / 2)) >> (PX_SHIFT - 5))

/* Piece k's direction (1 .. 2 COILS): out from the axis, across it one
 * way and the other in turn, back to it. */
static inline Q16_INLINE int piece_dir(int k) { return k == 1 ? 0 : k == 2 * COILS ? 3 : (k & 1 ? 1 : 2); }

/* A piece along d, from a joint at major m and minor n (SUB), walked
 * along the major axis; d's pieces hold d's vector exactly (the joints are
 * whole steps apart). */
static void dir_setup(coil_dir *d, int32_t dx, int32_t dy, int32_t hw)
{
    int32_t major = absi(dx) >= absi(dy) ? dx : dy, minor = major == dx ? dy : dx, am = absi(major);
    uint32_t n2 = (uint32_t)(dx * dx + dy * dy);
    /* the length in SUB / 4, from the square's root to a quarter of SUB */
    int32_t len4 = n2 < (1u << 28) ? (int32_t)q16_isqrt32(n2 << 4) : (int32_t)q16_isqrt32(n2) << 2;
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
    /* the wire's half width hw across the piece is hw len / |major|
     * along the minor axis: in pixels * 2^14, hw (SUB) 2^8 (4 len) / |major| */
    d->hv = (uint16_t)(hw * (int32_t)(((uint32_t)len4 << 8) / (uint32_t)am));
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

void frame_add_coil(frame *f, spt a, spt b, int32_t amp, int32_t hw)
{
    static const int8_t across[4] = { 1, 2, -2, -1 };
    shape *sh = &f->shapes[f->nshapes];
    coil *c = &sh->s.c;
    spt e = { b.x - a.x, b.y - a.y }, z;
    uint32_t len;
    int i;
    if (absi(e.x) >= EXTENT_MAX || absi(e.y) >= EXTENT_MAX || amp < 0 || amp >= RADIUS_MAX) return;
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

static inline Q16_INLINE void wire_px(rgb565 *p, rgb565 colour, uint32_t so, int32_t cover)
{
    int a = COVER_OF(cover);
    if (a >= OPAQUE) *p = colour;
    else if (a > 0) blend_spread(p, so, a);
}

/* n columns (or rows) from col, the span across the first from top (pixels
 * * 2^16 from the buffer's first minor pixel), wide w2, top stepping by
 * slope: each span's end pixels by how much of each it covers, the rest
 * opaque, all within the clip across. */
static Q16_NOINLINE void spans_inside(const wire_clip *w, rgb565 *col, int n, int32_t top, int32_t slope,
                                      int32_t w2)
{
    rgb565 colour = w->colour;
    uint32_t so = w->so;
    int nstep = w->nstep, mstep = w->mstep;
    for (; n > 0; n--, col += mstep, top += slope) {
        rgb565 *p = col + asr(top, PX_SHIFT) * nstep;
        int32_t first = PX_ONE - (int32_t)((uint32_t)top & (PX_ONE - 1)), rest = w2 - first;
        if (rest <= 0) {
            wire_px(p, colour, so, w2);
            continue;
        }
        wire_px(p, colour, so, first);
        for (p += nstep; rest > PX_ONE; rest -= PX_ONE, p += nstep) *p = colour;
        wire_px(p, colour, so, rest);
    }
}

/* The same where a span may reach past the clip across: each pixel
 * tested against it. */
static Q16_NOINLINE void spans_clipped(const wire_clip *w, rgb565 *col, int n, int32_t top, int32_t slope,
                                       int32_t w2)
{
    int lo = w->n0 - w->nb, hi = w->n1 - w->nb;
    for (; n > 0; n--, col += w->mstep, top += slope) {
        int32_t bot = top + w2;
        int r0 = (int)asr(top, PX_SHIFT), r1 = (int)asr(bot - 1, PX_SHIFT), r;
        for (r = maxi(r0, lo); r <= mini(r1, hi); r++) {
            int32_t a = maxi(top, r * PX_ONE), b = mini(bot, (r + 1) * PX_ONE);
            wire_px(col + r * w->nstep, w->colour, w->so, b - a);
        }
    }
}

/* A piece along d from the joint at major pm, minor pn (SUB): the columns
 * (or rows) whose centres lie from the joint to the next, each end
 * reaching on by e0 and e1 (SUB) where the wire goes on past the joint,
 * half open where the next piece takes over; the line through the joint
 * at each centre, the same whatever the clip (the slope's steps a column
 * are whole in the units across). */
static inline Q16_INLINE void wire_piece(const wire_clip *w, const coil_dir *d, int32_t pm, int32_t pn, int32_t e0,
                                         int32_t e1)
{
    int i0, i1;
    int32_t hv = (int32_t)d->hv << 2, lo = mini(pn, pn + d->minor), hi = maxi(pn, pn + d->minor), top;
    int32_t reach = (hv >> (PX_SHIFT - 4)) + maxi(e0, e1) + 1;
    if (d->sign > 0) {
        i0 = (int)asr(pm - e0 - SUB_HALF + SUB - 1, 4);
        i1 = (int)asr(pm + d->span + e1 - SUB_HALF + SUB - 1, 4) - 1;
    } else {
        i0 = (int)asr(pm - d->span - e1 - SUB_HALF, 4) + 1;
        i1 = (int)asr(pm + e0 - SUB_HALF, 4);
    }
    i0 = maxi(i0, w->m0);
    i1 = mini(i1, w->m1);
    /* nothing of it in the clip (along, or across: a band's rows, for a
     * piece along x) */
    if (i0 > i1 || hv == 0 || px_of(lo - reach) > w->n1 || px_of(hi + reach) < w->n0) return;
    top = (pn - w->nb * SUB) * (PX_ONE / SUB) - hv + asr((i0 * SUB + SUB_HALF - pm) * d->slope, 4);
    if (px_of(lo - reach) >= w->n0 && px_of(hi + reach) <= w->n1)
        spans_inside(w, w->buf + (i0 - w->mb) * w->mstep, i1 - i0 + 1, top, d->slope, 2 * hv);
    else
        spans_clipped(w, w->buf + (i0 - w->mb) * w->mstep, i1 - i0 + 1, top, d->slope, 2 * hv);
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

/* The pieces one by one, each into the clip of its major axis; where the
 * wire goes on past a joint depends on the pair of directions alone. */
Q16_NOINLINE void draw_coil(const frame *f, const target *t, const shape *sh)
{
    const coil *c = &sh->s.c;
    const coil_dir *d = c->dir;
    wire_clip w[2];
    int k;
    int32_t hw = f->coil_hw, on02 = dir_follows(&d[0], &d[2]) ? 0 : hw, on12 = dir_follows(&d[1], &d[2]) ? 0 : hw;
    int32_t on13 = dir_follows(&d[1], &d[3]) ? 0 : hw;
    spt p = { c->ax, c->ay };
    wire_clips(w, f, t, sh);
    for (k = 1; k <= 2 * COILS; k++) {
        int i = piece_dir(k);
        int32_t e0 = k == 1 ? 0 : k == 2 ? on02 : k == 2 * COILS ? on13 : on12;
        int32_t e1 = k == 1 ? on02 : k == 2 * COILS - 1 ? on13 : k == 2 * COILS ? 0 : on12;
        if (d[i].ymajor) wire_piece(&w[1], &d[i], p.y, p.x, e0, e1);
        else wire_piece(&w[0], &d[i], p.x, p.y, e0, e1);
        /* on to the next joint: the piece's own vector */
        p.x += c->stepx + (i == 0 ? 1 : i == 1 ? 2 : i == 2 ? -2 : -1) * c->nx;
        p.y += c->stepy + (i == 0 ? 1 : i == 1 ? 2 : i == 2 ? -2 : -1) * c->ny;
    }
}
