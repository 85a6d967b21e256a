/* coils.c: the springs, each a coil of wire drawn as fourteen straight
 * pieces through draw_bar, thinner and lighter on a small display. */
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

static inline Q16_INLINE spt coil_joint(const coil *c, int k)
{
    int off = k == 0 || k == 2 * COILS ? 0 : (k & 1 ? 1 : -1);
    spt q = { c->ax + asr(c->stepx * k, 8) + off * c->nx, c->ay + asr(c->stepy * k, 8) + off * c->ny };
    return q;
}

/* Piece k of a coil, from the joint from to the joint to, into sh and its
 * bar, already styled with the wire's half width and colour. */
static inline Q16_INLINE void piece_at(const coil *c, int k, spt from, spt to, shape *sh)
{
    bar *b = &sh->s.b;
    int dir = k == 1 ? 0 : k == 2 * COILS ? 3 : (k & 1 ? 1 : 2);
    b->ax = from.x;
    b->ay = from.y;
    b->ux = c->u[dir][0];
    b->uy = c->u[dir][1];
    b->len = c->len[dir == 1 || dir == 2];
    b->slope = c->slope[dir];
    b->halfw = c->halfw[dir];
    b->cut = 0;
    b->amin = -(b->hw + SUB_HALF) * UNIT;
    b->amax = b->len + (b->hw + SUB_HALF) * UNIT;
    bar_box(sh, from, to, b->hw, b->len);
}

void coil_piece(const frame *f, const coil *c, int k, shape *sh)
{
    bar_style(&sh->s.b, f->coil_hw, f->coil_colour, 0);
    piece_at(c, k, coil_joint(c, k - 1), coil_joint(c, k), sh);
}

/* The pieces one by one through draw_bar, the wire styled once. */
Q16_NOINLINE void draw_coil(const frame *f, const target *t, const coil *c)
{
    shape piece;
    spt prev = coil_joint(c, 0);
    int k;
    bar_style(&piece.s.b, f->coil_hw, f->coil_colour, 0);
    for (k = 1; k <= 2 * COILS; k++) {
        spt q = coil_joint(c, k);
        piece_at(c, k, prev, q, &piece);
        if (clip_box(t, &piece)) draw_bar(t, &piece.s.b, piece.x0, piece.y0, piece.x1, piece.y1);
        prev = q;
    }
}
