/* draw.h: what the rooms of the drawing share (inside firmware/render/):
 * the frame's shapes and their units, and each room's entry points. */
#ifndef BS_RENDER_DRAW_H
#define BS_RENDER_DRAW_H

#include "../render.h"
#include "pixel.h"
#include "palette.h"

/* ------------------------------------------------------------- units ---- */

/* Screen coordinates are in 1/16 pixel so that slow motion stays smooth. */
#define SUB 16
#define SUB_HALF (SUB / 2)
/* Unit vectors are Q12, so distances along and across a bar come out in
 * SUB * UNIT, 1/65536 pixel. */
#define UNIT 4096
/* A shape wider or taller than this (SUB, 8192 pixels) is not drawn: the
 * world fits a 4096-pixel display, and the 32-bit ranges below rely on it. */
#define EXTENT_MAX (INT32_C(1) << 17)
/* Radii and half widths (SUB) above 256 pixels are not drawn either. */
#define RADIUS_MAX 4096

/* An edge's cover from how far inside it a pixel's centre lies: OPAQUE
 * over one pixel, so 2 per SUB, and a distance along-across (SUB * UNIT)
 * shifted down by this. */
#define COVER_PER_SUB (OPAQUE / SUB)
#define COVER_SHIFT 11

/* A round edge's distance from its squared distance d2, through the
 * tangent of the root at c0, d = c0 + (d2 - c0^2) / (2 c0): lin is
 * 2^TANGENT_SHIFT / (2 c0). */
#define TANGENT_SHIFT 24
static inline Q16_INLINE int32_t tangent_lin(int32_t c0) { return (INT32_C(1) << (TANGENT_SHIFT - 1)) / c0; }
static inline Q16_INLINE int32_t tangent_dist(int32_t c0, int32_t c0sq, int32_t lin, int32_t d2)
{
    return c0 + asr((d2 - c0sq) * lin, TANGENT_SHIFT);
}

/* A ball's rim (its outline and antialiased edge) takes the tangent at
 * 3/4 pixel inside its radius, and at least a pixel from its centre. */
#define RIM_INSET (3 * SUB / 4)
static inline Q16_INLINE int32_t rim_c0(int32_t r) { return maxi(r - RIM_INSET, SUB); }
static inline Q16_INLINE int32_t rim_lin(int32_t r) { return tangent_lin(rim_c0(r)); }

typedef struct { int32_t x, y; } spt;

/* The pixel a SUB coordinate falls in. */
static inline Q16_INLINE int32_t px_of(int32_t s) { return asr(s, 4); }

/* ------------------------------------------------------------ shapes ---- */

enum { MAT_STEEL, MAT_WOOD };

/* A ball: centre and radius in SUB. Inside (r - 2 pixels)^2 (a squared
 * distance) it is plain shading; from there to t_out, the rim, its outline
 * and the antialiased edge, where the distance comes from the square
 * through the tangent at c0 = rim_c0(r), the middle of that ring (within
 * (d - c0)^2 / (2 c0): 0.14 pixel for a 6-pixel ball). */
typedef struct {
    int32_t cx, cy, r, r3;
    int32_t t_out, c0, c0sq;
    int32_t lin;              /* rim_lin(r) */
    uint32_t inv_h, inv_c;    /* 2^31 / H^2, H = r + r / 3 + 1, and 2^31 / (r + 1)^2: shading indices */
    uint8_t mat;
} disc;

/* A bar from a, along the Q12 unit vector u for len (SUB * UNIT), of half
 * width hw, with round ends. halfw >= 0: each row's pixels lie within halfw
 * of the centre line, at x = ax + (y - ay) * slope / 1024. */
typedef struct {
    int32_t ax, ay, ux, uy, len, hw;
    int32_t slope, halfw;
    int32_t amin, amax;       /* the part drawn, along: an end under its ball is left out */
    int32_t cut;              /* along from a to where the part drawn begins (see add_bar) */
    int32_t lin;              /* tangent_lin(max(hw, SUB)): the round ends' edge */
    int32_t grain;            /* 6 * 2^16 / (2 hw + 1): six stripes across */
    uint32_t per_sx;          /* 2^24 / |SUB ux|, pixels per 2^8 along (0 for a bar straight up), for draw_wood */
    rgb565 colour;            /* 0: wood */
    int16_t wout;             /* >= 0: wood, steep, drawn by draw_wood (wood_prepare), and 1
                               * where an end not hidden lies under a ball drawn from a
                               * sprite (bar_ends_of); < 0: not */
    int16_t k_past, k_side;   /* and where its rows end and its far side line begins: see wood.c */
    uint16_t t_past, t_side;
} bar;

/* A coil spring from a: 14 straight pieces between 15 joints, the joint k at
 * a + k step + off(k) n, off = 0, 1, -1, 1, ..., -1, 1, 0 (step whole SUB);
 * the pieces run in four directions (out, across one way and the other,
 * back to the axis), each walked along its major axis. */
#define COILS 7
typedef struct {
    int32_t slope;            /* minor per major, Q16 (|slope| <= 1) */
    uint16_t hv;              /* the wire's half width along the minor axis, pixels * 2^14; 0: not drawn */
    int16_t span, minor;      /* |major| and minor of the piece, SUB */
    uint8_t ymajor;           /* walked by rows (1) or by columns (0) */
    int8_t sign;              /* the major coordinate's way along the piece */
} coil_dir;
typedef struct {
    int32_t ax, ay;
    int16_t stepx, stepy, nx, ny;
    coil_dir dir[4];
} coil;

typedef struct {
    uint8_t kind;
    uint8_t pa, pb;           /* the world's points it is drawn from (both the same for a ball) */
    int32_t x0, y0, x1, y1;   /* the pixels it may touch, inclusive */
    union { disc d; bar b; coil c; } s;
} shape;
/* SHAPE_NONE: a link or ball too big to draw, which keeps its place in
 * the frame's shapes with a box that touches nothing. */
enum { SHAPE_DISC, SHAPE_BAR, SHAPE_COIL, SHAPE_NONE };

#define SHAPES_MAX RENDER_SHAPES
/* The ground's edge is kept at knots 2^shift SUB apart (at least 8
 * pixels: its slow waves are straight to a tenth of a pixel over that),
 * from x = 0, in the render_memory: they depend on the display's size
 * alone. */
#define KNOTS RENDER_KNOTS

/* Everything a frame's bands share. */
typedef struct {
    int width, height;
    int64_t s;                 /* Q16.16 pixels per world unit */
    int32_t coil_hw;           /* the springs' wire: half-width, SUB, and colour */
    rgb565 coil_colour;
    int32_t ox, oy;            /* the world's top-left, in SUB */
    /* background */
    int shift, nknots;
    const int32_t *knot;       /* ground edge, SUB */
    int hill0, hill1;          /* rows the edge can cross */
    int32_t sky0, sky_span, ground0, ground_span;
    uint32_t sky_inv, ground_inv;  /* 2^24 / (span + 1): t in 0..255 down the span */
    /* the help overlay */
    const char *const *lines;
    int nlines, k, lh, bx0, by0, bw, bh;
    /* the last ball's radius and disc_cover2, and the last sticks' cut
     * under their balls (add_bar) for a half width and cover2 */
    int32_t cover_r, cover2, cut_hw, cut_cover2, cut;
    render_memory *kept;       /* its sprites, for the balls like them */
    int short_of_room;         /* a body's shapes did not all fit: its balls may be missing */
    int nshapes;
    shape shapes[SHAPES_MAX];
} frame;

/* Whether shape s may touch the clip t. */
static inline Q16_INLINE int clip_box(const target *t, const shape *s)
{
    return s->x1 >= t->x0 && s->x0 < t->x1 && s->y1 >= t->y0 && s->y0 < t->y1;
}

/* A bar is steep when it runs at most this many columns a
 * row, and drawn then near its centre line row by row, if its box has
 * fewer rows than STEEP_ROWS (for the product in 32 bits). */
#define STEEP_RATIO 16
#define STEEP_ROWS (1 << 12)
static inline Q16_INLINE int steep(const shape *sh, int32_t ux, int32_t uy)
{
    return absi(ux) <= STEEP_RATIO * absi(uy) && (sh->y1 - sh->y0) < STEEP_ROWS;
}

/* ------------------------------------------------ shapes.c: the frame ---- */

/* The frame's shapes from the world, with the background's and the
 * overlay's layout; knots: whether m's knots for the ground's edge are to
 * be worked out afresh (f->width, height, s, ox and oy are set: fit). */
void frame_begin(frame *f, const sim_world *w, const char *const *lines, int nlines, render_memory *m,
                 int knots);

/* A stick from a to b as the frame's next shape, as add_body adds one: an
 * end cut where hide_a, hide_b (its ball painting opaquely to cover2). */
void frame_add_bar(frame *f, spt a, spt b, int32_t hw, rgb565 colour, int hide_a, int hide_b, int32_t cover2);

/* ----------------------------------------------- balls.c: balls, sprites -- */

/* Whether a ball of radius r (SUB) with rim_lin lin paints the pixels at
 * squared distance d2 from its centre opaquely, and the largest d2 up to
 * which it paints every one so (-1: none). */
int disc_opaque(int32_t r, int32_t lin, int32_t d2);
int32_t disc_cover2(int32_t r, int32_t lin);
static inline Q16_INLINE int disc_covers(int32_t r, int32_t lin, int32_t dist) { return disc_opaque(r, lin, dist * dist); }
void add_disc(frame *f, spt c, int32_t r, int mat);
/* A ball from its sprite, made first if it holds another, or drawn. */
void draw_ball(const frame *f, const target *t, const shape *sh);

/* Balls from 3 pixels of radius up to the big sprite's size are drawn
 * from a sprite (balls.c), centred on the pixel their centre falls in. */
#define SPRITE_MIN (3 * SUB)
static inline Q16_INLINE int sprite_side(int32_t r) { return 2 * ((r + SUB_HALF - 1) / SUB) + 1; }
static inline Q16_INLINE int sprite_kept(int32_t r) { return r >= SPRITE_MIN && sprite_side(r) <= RENDER_SPRITE_BIG; }
static inline Q16_INLINE spt sprite_at(spt c)
{
    spt p = { px_of(c.x) * SUB + SUB_HALF, px_of(c.y) * SUB + SUB_HALF };
    return p;
}

/* Where a ball drawn from a sprite paints opaquely: the sprite's top-left
 * pixel and side, and its rows' opaque runs (render_memory's sprite_row);
 * side 0 where that is not known. A stick's end that its ball does not
 * hide (a small ball: its rim's outline lies inside the end's reach) need
 * not draw what lies under the ball's opaque pixels, for the ball is drawn
 * after it, over them, from a sprite that depends on its radius alone. */
typedef struct {
    const int8_t (*row)[4];
    int x, y, side;
} ball_cover;
typedef struct { ball_cover a, b; } bar_ends;

/* Where the balls at a stick's ends paint opaquely, for the ends they do
 * not hide; 0 where neither is known. Only a stick that add_body marked
 * (wout 1: an end not hidden lies under a ball drawn from a sprite)
 * comes here: most sticks' balls hide both ends. */
const bar_ends *bar_ends_of(const frame *f, const shape *sh, bar_ends *e);

/* The columns x0 .. x1 - 1 of row y that the ball paints opaquely (none:
 * x0 = x1). */
static inline Q16_INLINE void cover_row(const ball_cover *c, int y, int *x0, int *x1)
{
    int j = y - c->y;
    *x0 = *x1 = 0;
    if (j < 0 || j >= c->side || c->row[j][1] > c->row[j][2]) return;
    *x0 = c->x + c->row[j][1];
    *x1 = c->x + c->row[j][2] + 1;
}

/* ------------------------------------------- bars.c, wood.c: the sticks -- */

/* The wooden sticks' colours by stripe and side line, and the side lines'
 * spread, for the edge's blends. */
extern const rgb565 wood_side[2][2];
extern const uint32_t wood_edge[2];

/* A bar's half width and colour (0: wood); like, when not 0, a bar of the
 * same half width styled before, whose quotients are taken over. */
static inline Q16_INLINE void bar_style(bar *b, int32_t hw, rgb565 colour, const bar *like)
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

/* One pixel of a bar past an end, along and across from its start. */
void bar_end_pixel(const bar *b, rgb565 *p, int32_t along, int32_t across);
/* One pixel of a bar by its geometry alone, along and across at it: what
 * draw_bar's rows and draw_wood's come to, a pixel at a time. */
void bar_pixel(const bar *b, rgb565 *p, int32_t along, int32_t across);
/* A bar into the clip, within its box bx0..bx1, by0..by1: any bar; and
 * a steep wooden one (wout >= 0) of the frame's shapes, within the
 * shape's box, leaving out what lies past its ends under their balls'
 * opaque pixels (bar_ends_of). */
void draw_bar(const target *t, const bar *b, int bx0, int by0, int bx1, int by1);
void draw_wood(const frame *f, const target *t, const shape *sh);
/* A steep wooden bar made one for draw_wood, per = 2^24 / |uy|. */
void wood_prepare(bar *b, uint32_t per);

/* The pixels a bar from a to b may touch: its ends' box, widened by the
 * half width, the antialiased half pixel and the unit vector's rounding. */
static inline Q16_INLINE void bar_box(shape *sh, spt a, spt b, int32_t hw, int32_t len)
{
    int32_t m = hw + SUB_HALF + SUB + (len >> 24);
    sh->x0 = px_of(mini(a.x, b.x) - m);
    sh->x1 = px_of(maxi(a.x, b.x) + m);
    sh->y0 = px_of(mini(a.y, b.y) - m);
    sh->y1 = px_of(maxi(a.y, b.y) + m);
}

/* The first row of a bar in the clip: its columns x0..x1 and rows y0..y1,
 * and py, along and across at (x0, y0). */
typedef struct { int x0, x1, y0, y1; int32_t py, along0, across0; } bar_clip;

static inline Q16_INLINE bar_clip bar_start(const target *t, const bar *b, int bx0, int by0, int bx1, int by1)
{
    bar_clip c;
    int32_t px;
    c.x0 = maxi(bx0, t->x0);
    c.x1 = mini(bx1, t->x1 - 1);
    c.y0 = maxi(by0, t->y0);
    c.y1 = mini(by1, t->y1 - 1);
    px = c.x0 * SUB + SUB_HALF - b->ax;
    c.py = c.y0 * SUB + SUB_HALF - b->ay;
    c.along0 = px * b->ux + c.py * b->uy - b->cut;
    c.across0 = px * b->uy - c.py * b->ux;
    return c;
}

/* Whether along, outside 0..len, is past an end that a ball hides, where
 * the bar draws nothing. */
static inline Q16_INLINE int hidden(const bar *b, int32_t along)
{
    return along < 0 ? b->amin == 0 : b->amax == b->len;
}

/* The grain's stripe at g = across + hw (in along-across units, g > 0
 * where stripes are drawn): bit GRAIN_BIT of g grain, six stripes across
 * the bar. The product taken modulo 2^32 is linear in g, so that a row
 * steps it by a constant a pixel and lands where the rule does. */
#define GRAIN_BIT 28
static inline Q16_INLINE unsigned stripe(int32_t g, int32_t grain)
{
    return (uint32_t)g * (uint32_t)grain << (31 - GRAIN_BIT) >> 31;
}

/* A wooden bar's side lines and edge, where the stripes are not: the
 * darker colour of its side, the first stripe's (across < 0) or the
 * last's. */
static inline Q16_INLINE unsigned side_of(int32_t across) { return across >= 0; }

/* ---------------------------------------------------- coils.c: springs -- */

/* The springs' wire for the frame's scale: its half width and colour. */
void coil_wire(frame *f);
/* A spring from *a to *b as the frame's next shape, its coil amp across
 * (SUB) and of wire half width hw. */
void frame_add_coil(frame *f, const spt *a, const spt *b, int32_t amp, int32_t hw);
void draw_coil(const frame *f, const target *t, const shape *sh);

/* ------------------------------------- background.c: the sky and hills -- */

/* The sky's and the ground's gradients for the frame; knots: the ground's
 * edge worked out afresh into m, else m's kept. */
void background_begin(frame *f, render_memory *m, int knots);
/* (the drawing itself, draw_background, is in background.h) */

/* ------------------------------------------ overlay.c: the help overlay -- */

void overlay_layout(frame *f, const char *const *lines, int n);
void draw_overlay(const frame *f, const target *t);

#endif
