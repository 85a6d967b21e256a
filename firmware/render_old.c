/* render.c: the drawing. Once a frame the world becomes screen-space shapes
 * and tables; the rectangles that changed are then drawn from them. */
#include "render.h"
#include "ragdoll.h"
#include "font.h"
#include "config.h"
#include "scene.h"

/* Screen coordinates are in 1/16 pixel so that slow motion stays smooth. */
#define SUB 16
#define SUB_HALF (SUB / 2)
/* Unit vectors are Q12, so distances along and across a bar come out in
 * SUB * UNIT, 1/65536 pixel. */
#define UNIT 4096
/* A shape wider or taller than this (SUB, 8192 pixels) is not drawn: the
 * world fits a 4096-pixel display, and the 32-bit ranges below rely on it. */
#define EXTENT_MAX (1 << 17)
/* Radii and half widths (SUB) above 256 pixels are not drawn either. */
#define RADIUS_MAX 4096
/* Coverage runs 0..32 (5 bits, as many levels as RGB565 has for red). */
#define OPAQUE 32

typedef struct { int32_t x, y; } spt;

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

static rgb565 rgb(int r, int g, int b)
{
    return (rgb565)(((r >> 3) << 11) | ((g >> 2) << 5) | (b >> 3));
}

/* rgb for constants, in tables */
#define RGB(r, g, b) ((rgb565)((((r) >> 3) << 11) | (((g) >> 2) << 5) | ((b) >> 3)))

static inline Q16_INLINE int clampi(int v, int lo, int hi) { return v < lo ? lo : v > hi ? hi : v; }
static inline Q16_INLINE int32_t mini(int32_t a, int32_t b) { return a < b ? a : b; }
static inline Q16_INLINE int32_t maxi(int32_t a, int32_t b) { return a > b ? a : b; }
static inline Q16_INLINE int32_t absi(int32_t a) { return a < 0 ? -a : a; }

/* x / 2^n rounded down, for either sign (>> of a negative is the
 * compiler's choice in C). */
static inline Q16_INLINE int32_t asr(int32_t x, unsigned n) { return x >= 0 ? x >> n : ~(~x >> n); }

/* The pixel a SUB coordinate falls in. */
static int32_t px_of(int32_t s) { return asr(s, 4); }


/* RGB565 spread over a word, green in the high half, so that each channel
 * has five spare bits above it for a product with a coverage of 0..32. */
static inline Q16_INLINE uint32_t spread(rgb565 c) { return ((uint32_t)c | (uint32_t)c << 16) & 0x07E0F81Fu; }
static inline Q16_INLINE rgb565 unspread(uint32_t m) { return (rgb565)(m | m >> 16); }

static inline Q16_INLINE rgb565 mix(rgb565 under, rgb565 over, int a)
{
    return unspread(((spread(under) * (uint32_t)(OPAQUE - a) + spread(over) * (uint32_t)a) >> 5) & 0x07E0F81Fu);
}

static inline Q16_INLINE void blend(rgb565 *p, rgb565 c, int a) { *p = mix(*p, c, a); }

/* blend with the colour already spread, so: the same sum as mix's,
 * under * 32 + (over - under) * a, one product fewer (the differences
 * wrap, the sum does not). */
static inline Q16_INLINE void blend_spread(rgb565 *p, uint32_t so, int a)
{
    uint32_t su = spread(*p);
    *p = unspread(((su << 5) + (so - su) * (uint32_t)a) >> 5 & 0x07E0F81Fu);
}

/* Two pixels a word: the band holds rgb565s, so the word type must be
 * allowed to alias them (a GCC attribute, as Q16_INLINE is). */
typedef uint32_t __attribute__((may_alias)) pixel_pair;

static void fill(rgb565 *p, int n, rgb565 c)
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

/* ------------------------------------------------------------ shapes ---- */

enum { MAT_STEEL, MAT_WOOD };

/* A ball: centre and radius in SUB. Inside (r - 2 pixels)^2 (a squared
 * distance) it is plain shading; from there to t_out, the rim, its outline
 * and the antialiased edge, where the distance comes from the square through
 * d = c0 + (d^2 - c0^2) / (2 c0), the tangent of the root at c0, the middle
 * of that ring (within (d - c0)^2 / (2 c0): 0.14 pixel for a 6-pixel ball). */
typedef struct {
    int32_t cx, cy, r, r3;
    int32_t t_out, c0, c0sq;
    int32_t lin;              /* 2^24 / (2 c0) */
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
    int32_t lin;              /* 2^24 / (2 max(hw, SUB)): the round ends' edge */
    int32_t grain;            /* 6 * 2^16 / (2 hw + 1): six stripes across */
    int32_t wout, wside;      /* wood, steep: where |across| = rout and the side line's, as x from the centre line (SUB); wout < 0: none */
    uint32_t per_sx;          /* and 2^24 / |SUB ux|, pixels per 2^8 along (0 for a bar straight up: a row is wholly in or out) */
    rgb565 colour;         /* 0: wood */
} bar;

/* A coil spring from a: 14 straight pieces between 15 joints, the joint k at
 * a + k * step / 256 + off(k) * n, off = 0, 1, -1, 1, ..., -1, 1, 0; the
 * pieces run in four directions (u1: out, u2 across up, u3 across down, u4
 * back to the axis), two lengths. */
#define COILS 7
typedef struct {
    int32_t ax, ay, stepx, stepy, nx, ny;
    int16_t u[4][2];
    int16_t slope[4], halfw[4]; /* as a bar's, per direction; halfw < 0: none */
    int32_t len[2];           /* out and back (u1, u4); across (u2, u3) */
} coil;

typedef struct {
    uint8_t kind;
    int32_t x0, y0, x1, y1;   /* the pixels it may touch, inclusive */
    union { disc d; bar b; coil c; } s;
} shape;
enum { SHAPE_DISC, SHAPE_BAR, SHAPE_COIL };

#define SHAPES_MAX (POOL_LINKS + POOL_POINTS + 2 * POOL_BODIES)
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
    int nshapes;
    shape shapes[SHAPES_MAX];
    uint8_t body_shapes[POOL_BODIES + 1]; /* body b's shapes: from [b] up to [b + 1] */
} frame;

static spt to_screen(const frame *f, vec2 p)
{
    /* World units to SUB: floor(p * 16), then scale and flip y. */
    int64_t x = sc_floor(sc_mul(p.x, SC_INT(SUB)));
    int64_t y = (int64_t)WORLD_H * SUB - sc_floor(sc_mul(p.y, SC_INT(SUB)));
    spt s = { (int32_t)(f->ox + ((x * f->s) >> 16)), (int32_t)(f->oy + ((y * f->s) >> 16)) };
    return s;
}

static int32_t to_px_len(const frame *f, scalar len)
{
    return (int32_t)(((int64_t)sc_floor(sc_mul(len, SC_INT(SUB))) * f->s) >> 16);
}

static int clip_box(const target *t, const shape *s)
{
    return s->x1 >= t->x0 && s->x0 < t->x1 && s->y1 >= t->y0 && s->y0 < t->y1;
}

/* --------------------------------------------------------------- discs -- */

/* v^2, the inner edge of a ring at radius v; -1 (below any squared
 * distance) when v is not above 0: in a ball too small for what lies
 * inside that edge, the ring reaches its centre. */
static inline Q16_INLINE int32_t ring_sq(int32_t v) { return v > 0 ? v * v : -1; }

/* The outline's colour for a material. */
static rgb565 outline_of(int mat) { return mat == MAT_STEEL ? rgb(40, 44, 52) : rgb(96, 58, 28); }

/* like, when not 0, a ball of the same radius set up before: its
 * quotients are taken over rather than divided again (a body's balls
 * mostly share a radius, and the M0 divides in software). */
static int disc_setup(disc *d, spt c, int32_t r, int mat, const disc *like)
{
    int32_t h;
    if (r < 0 || r >= RADIUS_MAX) return 0;
    d->cx = c.x;
    d->cy = c.y;
    d->r = r;
    d->mat = (uint8_t)mat;
    d->t_out = (r + SUB_HALF) * (r + SUB_HALF);
    d->c0 = maxi(r - 12, SUB);
    d->c0sq = d->c0 * d->c0;
    if (like && like->r == r) {
        d->r3 = like->r3;
        d->lin = like->lin;
        d->inv_h = like->inv_h;
        d->inv_c = like->inv_c;
        return 1;
    }
    d->r3 = r / 3;
    d->lin = (1 << 23) / d->c0;
    h = r + r / 3 + 1;
    d->inv_h = (uint32_t)(0x80000000u / ((uint32_t)h * (uint32_t)h));
    d->inv_c = (uint32_t)(0x80000000u / ((uint32_t)(r + 1) * (uint32_t)(r + 1)));
    return 1;
}

/* Whether draw_disc paints a pixel at squared distance d2 (SUB) from the
 * centre of a ball of radius r opaquely: the plain shading, or the rim's
 * shading inside the outline (the estimate of the distance grows with its
 * square, so a ball paints opaquely all it does up to some d2). The same
 * quantities as disc_setup's, but for the division, lin. */
static int disc_opaque(int32_t r, int32_t lin, int32_t d2)
{
    int32_t c0 = maxi(r - 12, SUB);
    if (r < 0 || r >= RADIUS_MAX) return 0;
    if (r - 2 * SUB >= 0 && d2 <= (r - 2 * SUB) * (r - 2 * SUB)) return 1;
    return d2 < (r + SUB_HALF) * (r + SUB_HALF) && c0 + asr((d2 - c0 * c0) * lin, 24) <= r - SUB;
}

/* Whether the ball paints every pixel within dist (SUB) of its centre
 * opaquely. */
static int disc_covers(int32_t r, int32_t lin, int32_t dist) { return disc_opaque(r, lin, dist * dist); }

/* The largest squared distance up to which the ball paints every pixel
 * opaquely, -1 if none: the plain shading's bound or the rim's, where
 * asr((d2 - c0^2) lin, 24) <= r - SUB - c0 =: m, that is (d2 - c0^2) lin
 * <= (m + 1) 2^24 - 1, whichever is further (m < 0: a floor of a negative
 * quotient), then made sure of by disc_opaque itself. */
static int32_t disc_cover2(int32_t r, int32_t lin)
{
    int32_t c0, n, d2;
    if (r < 0 || r >= RADIUS_MAX) return -1;
    c0 = maxi(r - 12, SUB);
    n = (r - SUB - c0 + 1) * (1 << 24) - 1;
    d2 = mini(c0 * c0 + (n >= 0 ? n / lin : -((lin - 1 - n) / lin)), (r + SUB_HALF) * (r + SUB_HALF) - 1);
    if (r - 2 * SUB >= 0) d2 = maxi(d2, (r - 2 * SUB) * (r - 2 * SUB));
    while (d2 >= 0 && !disc_opaque(r, lin, d2)) d2--;
    while (disc_opaque(r, lin, d2 + 1)) d2++;
    return maxi(d2, -1);
}

static void add_disc(frame *f, spt c, int32_t r, int mat)
{
    shape *sh = &f->shapes[f->nshapes];
    const shape *prev = f->nshapes > 0 && sh[-1].kind == SHAPE_DISC ? &sh[-1] : 0;
    if (!disc_setup(&sh->s.d, c, r, mat, prev ? &prev->s.d : 0)) return;
    sh->kind = SHAPE_DISC;
    sh->x0 = px_of(c.x - r - SUB_HALF);
    sh->x1 = px_of(c.x + r + SUB_HALF);
    sh->y0 = px_of(c.y - r - SUB_HALF);
    sh->y1 = px_of(c.y + r + SUB_HALF);
    f->nshapes++;
}

/* The balls' shading, made by the compiler: for u in 0..255 (a squared
 * distance in 256ths of the ball's), t = 256 sqrt(u / 256), the largest t
 * with t^2 <= 256 u; the colours go by t / 4, and the end grain's five
 * rings by the parity of 5 t / 256. Both are counts of the thresholds t
 * has passed: t / 4 >= j where j^2 <= 16 u (j from 1 to 63, t < 256),
 * 5 t / 256 >= k where ceil(256 k / 5)^2 <= 256 u (k from 1 to 4). Being
 * constant they sit in flash, not in each frame on the stack. */
#define LEVEL_GE(u, j) ((j) * (j) <= 16 * (u))
#define LEVEL8(u, j) (LEVEL_GE(u, j) + LEVEL_GE(u, (j) + 1) + LEVEL_GE(u, (j) + 2) + LEVEL_GE(u, (j) + 3) + \
                      LEVEL_GE(u, (j) + 4) + LEVEL_GE(u, (j) + 5) + LEVEL_GE(u, (j) + 6) + LEVEL_GE(u, (j) + 7))
#define LEVEL(u) (LEVEL8(u, 1) + LEVEL8(u, 9) + LEVEL8(u, 17) + LEVEL8(u, 25) + LEVEL8(u, 33) + LEVEL8(u, 41) + \
                  LEVEL8(u, 49) + LEVEL8(u, 57) - LEVEL_GE(u, 64))
#define RING_GE(u, k) ((256 * (k) + 4) / 5 * ((256 * (k) + 4) / 5) <= 256 * (u))
/* 64 on the darker rings: an index into wood[] */
#define RING(u) (((RING_GE(u, 1) + RING_GE(u, 2) + RING_GE(u, 3) + RING_GE(u, 4)) & 1) * 64)
#define REP4(m, i) m(i), m((i) + 1), m((i) + 2), m((i) + 3)
#define REP16(m, i) REP4(m, i), REP4(m, (i) + 4), REP4(m, (i) + 8), REP4(m, (i) + 12)
#define REP64(m, i) REP16(m, i), REP16(m, (i) + 16), REP16(m, (i) + 32), REP16(m, (i) + 48)
#define REP256(m) REP64(m, 0), REP64(m, 64), REP64(m, 128), REP64(m, 192)
static const uint8_t level[256] = { REP256(LEVEL) };
static const uint8_t ring[256] = { REP256(RING) };
/* The colours by t / 4 = i, from the middle of its range, tt = 4 i + 2:
 * steel lighter towards the highlight, wood in two shades for the rings. */
#define SHADE_V(i) (250 - (4 * (i) + 2) * 190 / 256)
#define SHADE_K(i) (256 - (4 * (i) + 2) * 110 / 256)
#define STEEL(i) RGB(SHADE_V(i), SHADE_V(i), SHADE_V(i) + 12 > 255 ? 255 : SHADE_V(i) + 12)
#define WOOD0(i) RGB(222 * SHADE_K(i) / 256, 160 * SHADE_K(i) / 256, 92 * SHADE_K(i) / 256)
#define WOOD1(i) RGB(204 * SHADE_K(i) / 256, 142 * SHADE_K(i) / 256, 83 * SHADE_K(i) / 256)
static const rgb565 steel[64] = { REP64(STEEL, 0) };
static const rgb565 wood[2 * 64] = { REP64(WOOD0, 0), REP64(WOOD1, 0) };

static inline Q16_INLINE rgb565 ball_shade(const disc *d, uint32_t d2, uint32_t h2)
{
    uint32_t u = (h2 * d->inv_h) >> 23;
    int t = level[u > 255 ? 255 : u];
    if (d->mat == MAT_STEEL) return steel[t];
    /* the end grain: five rings, from the distance to the centre */
    return wood[ring[(d2 * d->inv_c) >> 23] + t];
}

/* The ball's zones by d2, the squared distance of a pixel's centre from
 * the ball's, from outside in: the antialiased edge of the outline past
 * (r - 1/2 pixel)^2, blended; the outline itself past (r - 1 pixel)^2;
 * the shading darkened towards the outline past (r - 2 pixels)^2; the
 * plain shading. Each row crosses each ring in at most two pieces, walked
 * in from either end, a loop of one test each. The distance in the rings
 * comes from the square through the tangent, as in disc. */
static inline Q16_INLINE int32_t rim_dist(const disc *d, int32_t d2) { return d->c0 + asr((d2 - d->c0sq) * d->lin, 24); }

/* the antialiased edge's cover of a pixel, 0..OPAQUE */
static inline Q16_INLINE int edge_cover(const disc *d, int32_t d2)
{
    return clampi((d->r + SUB_HALF - rim_dist(d, d2)) * 2, 0, OPAQUE);
}

/* the antialiased edge's pixel: the outline blended by its cover */
static inline Q16_INLINE void edge_px(const disc *d, rgb565 *p, int32_t d2, uint32_t so)
{
    int a = edge_cover(d, d2);
    if (a > 0) blend_spread(p, so, a);
}

/* the shading darkened towards the outline, from half way in at the
 * outline to none a pixel further in */
static inline Q16_INLINE void dark_px(const disc *d, rgb565 *p, int32_t d2, int32_t h2)
{
    int w = rim_dist(d, d2) - (d->r - 2 * SUB);
    *p = mix(ball_shade(d, (uint32_t)d2, (uint32_t)h2), rgb(60, 40, 20), clampi(w, 0, SUB));
}

static void draw_disc(const target *t, const shape *sh)
{
    const disc *d = &sh->s.d;
    rgb565 outline = outline_of(d->mat);
    uint32_t so = spread(outline);
    int32_t t_out = d->t_out, t_edge = ring_sq(d->r - SUB_HALF), t_line = ring_sq(d->r - SUB);
    int32_t t_dark = ring_sq(d->r - 2 * SUB), r3x2 = 2 * d->r3;
    int x0 = maxi(sh->x0, t->x0), x1 = mini(sh->x1, t->x1 - 1);
    int y0 = maxi(sh->y0, t->y0), y1 = mini(sh->y1, t->y1 - 1), y;
    for (y = y0; y <= y1; y++) {
        /* d^2 and the squared distance from the highlight, a third of the
         * radius up and to the left: h^2 = d^2 + 2 r3 (dx + dy) + 2 r3^2 */
        int32_t dy = y * SUB + SUB_HALF - d->cy, dx = x0 * SUB + SUB_HALF - d->cx, dy2 = dy * dy;
        int32_t hc = r3x2 * (dy + d->r3), dxe = dx + (x1 - x0) * SUB;
        rgb565 *p = at(t, x0, y), *end = p + (x1 - x0);
        if (dy2 >= t_out) continue;
        for (; p <= end && dx * dx + dy2 >= t_out; p++) dx += SUB;
        for (; end >= p && dxe * dxe + dy2 >= t_out; end--) dxe -= SUB;
        for (; p <= end && dx * dx + dy2 > t_edge; p++, dx += SUB) edge_px(d, p, dx * dx + dy2, so);
        for (; end >= p && dxe * dxe + dy2 > t_edge; end--, dxe -= SUB) edge_px(d, end, dxe * dxe + dy2, so);
        for (; p <= end && dx * dx + dy2 > t_line; p++, dx += SUB) *p = outline;
        for (; end >= p && dxe * dxe + dy2 > t_line; end--, dxe -= SUB) *end = outline;
        for (; p <= end && dx * dx + dy2 > t_dark; p++, dx += SUB)
            dark_px(d, p, dx * dx + dy2, dx * dx + dy2 + r3x2 * dx + hc);
        for (; end >= p && dxe * dxe + dy2 > t_dark; end--, dxe -= SUB)
            dark_px(d, end, dxe * dxe + dy2, dxe * dxe + dy2 + r3x2 * dxe + hc);
        if (d->mat == MAT_STEEL) {
            for (; p <= end; p++, dx += SUB) {
                uint32_t u = ((uint32_t)(dx * dx + dy2 + r3x2 * dx + hc) * d->inv_h) >> 23;
                *p = steel[level[u > 255 ? 255 : u]];
            }
        } else {
            for (; p <= end; p++, dx += SUB) {
                uint32_t d2 = (uint32_t)(dx * dx + dy2), u = ((d2 + (uint32_t)(r3x2 * dx + hc)) * d->inv_h) >> 23;
                *p = wood[ring[(d2 * d->inv_c) >> 23] + level[u > 255 ? 255 : u]];
            }
        }
    }
}

/* The balls kept: a ball of a radius and material drawn once into one of
 * m's sprites, centred on a pixel, and then copied to wherever such a
 * ball is, its centre on the pixel its own centre falls in. A body's
 * balls mostly share one radius: the copy costs a fraction of drawing
 * each, the price a ball's place rounded to the pixel. Every ball from 3
 * pixels of radius up to what fits the big sprite is drawn so, from the
 * smallest sprite it fits (whatever else the frame holds: a picture drawn
 * in pieces is the one drawn whole), the sprite made again for a ball
 * unlike the last; a ball too big, or so small that its copy would save
 * little, is drawn where it is, to 1/16 pixel. The edge's pixels are the
 * outline blended: for them the store keeps the cover. */
#define SPRITE_MIN (3 * SUB)

static int sprite_side(int32_t r) { return 2 * ((r + SUB_HALF - 1) / SUB) + 1; }

/* Whether a ball of radius r is drawn from a sprite. */
static int sprite_kept(int32_t r) { return r >= SPRITE_MIN && sprite_side(r) <= RENDER_SPRITE_BIG; }

/* The centre of the pixel that c falls in: where such a ball is drawn. */
static spt sprite_at(spt c)
{
    spt p = { px_of(c.x) * SUB + SUB_HALF, px_of(c.y) * SUB + SUB_HALF };
    return p;
}

/* The sprite a ball of radius r is drawn from, or 0: a small one of its
 * material, or the big one. */
static render_sprite *sprite_for(render_memory *m, int32_t r, int mat)
{
    if (!sprite_kept(r)) return 0;
    return &m->sprite[sprite_side(r) > RENDER_SPRITE_SMALL ? RENDER_SPRITES - 1 : mat == MAT_STEEL];
}

static void sprite_build(render_memory *m, render_sprite *s, int32_t r, int mat)
{
    disc d;
    int half = (r + SUB_HALF - 1) / SUB, i, j;
    spt c = { half * SUB + SUB_HALF, half * SUB + SUB_HALF };
    rgb565 outline = outline_of(mat);
    int32_t t_edge = ring_sq(r - SUB_HALF), t_line = ring_sq(r - SUB), t_dark = ring_sq(r - 2 * SUB);
    d.mat = (uint8_t)mat;
    s->r = -1;
    if (!disc_setup(&d, c, r, mat, 0)) return;
    s->r = r;
    s->mat = (uint8_t)mat;
    s->half = (uint8_t)half;
    for (j = 0; j <= 2 * half; j++) {
        int8_t *row = m->sprite_row[s->row0 + j];
        rgb565 *px = &m->sprite_px[s->px0 + j * s->side];
        int32_t dy = (j - half) * SUB;
        row[0] = row[1] = (int8_t)(2 * half + 1);
        row[2] = row[3] = -1;
        for (i = 0; i <= 2 * half; i++) {
            int32_t dx = (i - half) * SUB, d2 = dx * dx + dy * dy;
            int32_t h2 = d2 + 2 * d.r3 * (dx + dy) + 2 * d.r3 * d.r3;
            int a = OPAQUE;
            rgb565 colour = outline;
            if (d2 >= d.t_out) a = 0;
            else if (d2 > t_edge) a = edge_cover(&d, d2);
            else if (d2 <= t_dark) colour = ball_shade(&d, (uint32_t)d2, (uint32_t)h2);
            else if (d2 <= t_line) dark_px(&d, &colour, d2, h2);
            px[i] = a == OPAQUE ? colour : (rgb565)a;
            if (a > 0 && row[0] > i) row[0] = (int8_t)i;
            if (a > 0) row[3] = (int8_t)i;
            if (a == OPAQUE && row[1] > i) row[1] = (int8_t)i;
            if (a == OPAQUE) row[2] = (int8_t)i;
        }
        /* a row without an opaque pixel is all edge: its opaque run is
         * empty, just past the edge */
        if (row[1] > row[2]) {
            row[1] = (int8_t)(row[3] + 1);
            row[2] = row[3];
        }
    }
}

/* n of the sprite's edge pixels from a (covers) blended to p, the colour
 * the outline's, spread as so. */
static inline Q16_INLINE void sprite_edge(rgb565 *p, const rgb565 *a, int n, uint32_t so)
{
    for (; n > 0; n--, p++, a++)
        if (*a) blend_spread(p, so, *a);
}

/* n pixels from q to p: a word at a time where both are aligned alike. */
static inline Q16_INLINE void copy_px(rgb565 *p, const rgb565 *q, int n)
{
    if ((((uintptr_t)p ^ (uintptr_t)q) & 2u) == 0 && n > 0) {
        const pixel_pair *qw;
        pixel_pair *pw;
        if ((uintptr_t)p & 2u) {
            *p++ = *q++;
            n--;
        }
        for (pw = (pixel_pair *)(void *)p, qw = (const pixel_pair *)(const void *)q; n >= 2; n -= 2) *pw++ = *qw++;
        p = (rgb565 *)(void *)pw;
        q = (const rgb565 *)(const void *)qw;
    }
    for (; n >= 2; n -= 2, p += 2, q += 2) {
        p[0] = q[0];
        p[1] = q[1];
    }
    if (n > 0) *p = *q;
}

static void draw_sprite(const target *t, const render_memory *m, const render_sprite *s, const disc *d)
{
    int half = s->half, x = px_of(d->cx) - half, y = px_of(d->cy) - half, j;
    int j0 = maxi(0, t->y0 - y), j1 = mini(2 * half, t->y1 - 1 - y);
    int c0 = t->x0 - x, c1 = t->x1 - 1 - x;
    uint32_t so = spread(outline_of(s->mat));
    const rgb565 *q = &m->sprite_px[s->px0 + j0 * s->side];
    const int8_t(*row)[4] = &m->sprite_row[s->row0 + j0];
    /* the sprite's pixel i of a row goes to p + i - c0, p the clip's first
     * pixel of the row (i >= c0) */
    rgb565 *p = at(t, t->x0, y + j0);
    for (j = j0; j <= j1; j++, q += s->side, row++) {
        int e0 = maxi((*row)[0], c0), o0 = clampi((*row)[1], e0, c1 + 1);
        int o1 = mini((*row)[2], c1), e1 = mini((*row)[3], c1), i;
        sprite_edge(p + (e0 - c0), q + e0, o0 - e0, so);
        copy_px(p + (o0 - c0), q + o0, o1 - o0 + 1);
        i = maxi(o1 + 1, o0);
        sprite_edge(p + (i - c0), q + i, e1 - i + 1, so);
        if (j < j1) p += t->stride;
    }
}

/* ---------------------------------------------------------------- bars -- */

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

/* like, when not 0, a bar of the same half width styled before: its
 * quotients are taken over (a body's sticks mostly share one). */
static void bar_style(bar *b, int32_t hw, rgb565 colour, const bar *like)
{
    b->hw = hw;
    if (like && like->hw == hw) {
        b->lin = like->lin;
        b->grain = like->grain;
    } else {
        b->lin = (1 << 23) / maxi(hw, SUB);
        b->grain = 393216 / (2 * hw + 1);
    }
    b->colour = colour;
    b->halfw = -1;
    b->wout = -1;
}

/* The pixels a bar from a to b may touch: its ends' box, widened by the
 * half width, the antialiased half pixel and the unit vector's rounding. */
static void bar_box(shape *sh, spt a, spt b, int32_t hw, int32_t len)
{
    int32_t m = hw + SUB_HALF + SUB + (len >> 24);
    sh->x0 = px_of(mini(a.x, b.x) - m);
    sh->x1 = px_of(maxi(a.x, b.x) + m);
    sh->y0 = px_of(mini(a.y, b.y) - m);
    sh->y1 = px_of(maxi(a.y, b.y) + m);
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

/* disc_cover2 of a ball, the last one's taken over for the same radius */
static int32_t cover2_of(frame *f, int32_t r, int32_t lin)
{
    if (f->cover_r != r) {
        f->cover_r = r;
        f->cover2 = disc_cover2(r, lin);
    }
    return f->cover2;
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
static void add_bar(frame *f, spt a, spt b, int32_t hw, rgb565 colour, int hide_a, int hide_b, int32_t cover2)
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
    if (absi(br->ux) <= 16 * absi(br->uy) && (sh->y1 - sh->y0) < (1 << 12)) {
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
#define WOOD(grain, edge) RGB(214 - (grain) * 22 - (edge) * 60, 150 - (grain) * 18 - (edge) * 60, \
                              84 - (grain) * 10 - (edge) * 30)
static const rgb565 wood_side[2][2] = { { WOOD(0, 0), WOOD(0, 1) }, { WOOD(1, 0), WOOD(1, 1) } };
/* The side lines' two colours spread, for the edge's blends (SPREAD:
 * spread() for constants). */
#define SPREAD(c) (((uint32_t)(c) | (uint32_t)(c) << 16) & 0x07E0F81Fu)
static const uint32_t wood_edge[2] = { SPREAD(WOOD(0, 1)), SPREAD(WOOD(1, 1)) };

static inline Q16_INLINE rgb565 bar_colour(const bar *b, int32_t across, int edgy)
{
    int32_t g = across + b->hw * UNIT;
    if (b->colour) return b->colour;
    return wood_side[(((g > 0 ? g : 0) >> 8) * b->grain >> 20) & 1][edgy];
}

/* One pixel of a bar past one of its ends (along outside 0..len, inside
 * amin..amax), along and across from its start: what the round end
 * covers, from the distance to the end. The pixels beside the bar, the
 * many, are drawn by draw_bar itself. */
static Q16_NOINLINE void bar_end_pixel(const bar *b, rgb565 *p, int32_t along, int32_t across)
{
    int32_t hw = b->hw, o = along < 0 ? -along : along - b->len, os = o >> 12, as = absi(across) >> 12, d2, c0;
    int edgy;
    d2 = os * os + as * as;
    if (d2 >= (hw + SUB_HALF) * (hw + SUB_HALF)) return;
    edgy = hw < SUB || d2 > (hw - SUB) * (hw - SUB);
    c0 = maxi(hw, SUB);
    if (hw >= SUB_HALF && d2 <= (hw - SUB_HALF) * (hw - SUB_HALF)) *p = bar_colour(b, across, edgy);
    else blend(p, bar_colour(b, across, edgy),
               clampi((hw + SUB_HALF - (c0 + asr((d2 - c0 * c0) * b->lin, 24))) * 2, 0, OPAQUE));
}

/* The grain's stripe at g = across + hw (in along-across units). */
static inline Q16_INLINE unsigned stripe(int32_t g, int32_t grain) { return (uint32_t)((g >> 8) * grain) << 11 >> 31; }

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
        blend_spread(p, so ? so : wood_edge[stripe(c + hwu > 0 ? c + hwu : 0, grain)], (rout + c) >> 11);
    if (p == stop) return;
    if (c > rin) {
        /* stepped over the solid run: the row has none */
        for (; p != stop && c < rout; p += dir, c += sy)
            blend_spread(p, so ? so : wood_edge[stripe(c + hwu, grain)], (rout - c) >> 11);
        return;
    }
    /* p is solid; the other edge from the far end back to the last solid pixel */
    q = stop - dir;
    e = c + (int32_t)((q - p) * dir) * sy;
    for (; q != p && e >= rout; q -= dir) e -= sy;
    for (; q != p && e > rin; q -= dir, e -= sy)
        blend_spread(q, so ? so : wood_edge[stripe(e + hwu, grain)], (rout - e) >> 11);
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
            blend(p, bar_colour(b, across, a > edge), (rout - a) >> 11);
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
            blend(q, bar_colour(b, rc, a > edge), (rout - a) >> 11);
        } else if (ra >= b->amin && ra <= b->amax) {
            bar_end_pixel(b, q, ra, rc);
        }
    }
    solid_run(b, p, q + 1, across, sy);
}

/* Whether along, outside 0..len, is past an end that a ball hides, where
 * the bar draws nothing. */
static inline Q16_INLINE int hidden(const bar *b, int32_t along)
{
    return along < 0 ? b->amin == 0 : b->amax == b->len;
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

/* The first row of a bar in the clip: its columns x0..x1 and rows y0..y1,
 * and py, along and across at (x0, y0). */
typedef struct { int x0, x1, y0, y1; int32_t py, along0, across0; } bar_clip;

static bar_clip bar_start(const target *t, const bar *b, int bx0, int by0, int bx1, int by1)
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

/* Each row by bar_row_at; along and across at the column x0 go from row
 * to row by a step. */
static void draw_bar(const target *t, const bar *b, int bx0, int by0, int bx1, int by1)
{
    bar_clip c = bar_start(t, b, bx0, by0, bx1, by1);
    int32_t sx = SUB * b->ux, sy = SUB * b->uy;
    int y;
    for (y = c.y0; y <= c.y1; y++, c.py += SUB, c.along0 += sy, c.across0 -= sx)
        bar_row_at(t, b, y, c.x0, c.x1, c.py, c.along0, c.across0);
}

/* x offsets from the clip's left edge (SUB), raised by this so that their
 * shifts see no negative: a bar's box reaches under 2^18 SUB (EXTENT_MAX
 * and its margins) to either side of the clip's edge. In 1/1024 SUB, as
 * draw_wood steps the centre line, that is 2^31 and the offset under
 * 2^28 either way, with py slope under 2^30: within 32 bits unsigned. */
#define BIAS (1 << 21)

/* n pixels from p of a row past an end of a bar, along and across at p:
 * what its round end covers of them. */
static Q16_NOINLINE void cap_run(const bar *b, rgb565 *p, int n, int32_t along, int32_t across)
{
    int32_t sx = SUB * b->ux, sy = SUB * b->uy;
    for (; n > 0; n--, p++, along += sx, across += sy)
        if (along >= b->amin && along <= b->amax) bar_end_pixel(b, p, along, across);
}

/* A steep wooden bar (wout >= 0) at least a pixel wide: in each row its
 * parts, the edge with the side line inside it, the stripes, the side
 * line and the edge, lie between x offsets from its centre line worked
 * out once for the bar, and no pixel is tested but the edge's for its
 * cover (from across, exact; a full cover is the side line). The side
 * lines are the outer stripes' colour, one on either side. */
static Q16_NOINLINE void draw_wood(const target *t, const bar *b, int bx0, int by0, int bx1, int by1)
{
    bar_clip c = bar_start(t, b, bx0, by0, bx1, by1);
    int32_t sx = SUB * b->ux, sy = SUB * b->uy, rout = (b->hw + SUB_HALF) * UNIT;
    int32_t along0 = c.along0, across0 = c.across0;
    uint32_t dg = (uint32_t)(asr(sy, 8) * b->grain) << 11;
    uint32_t per_sx = b->per_sx, edge_l = wood_edge[sy < 0], edge_r = wood_edge[sy >= 0], len = (uint32_t)b->len;
    rgb565 line_l = wood_side[sy < 0][1], line_r = wood_side[sy >= 0][1];
    /* two pixels' stripes as a word, the first pixel's stripe bit 0 of
     * the index (put together in memory: no byte order assumed) */
    union { pixel_pair w; rgb565 px[2]; } pair[4];
    /* the centre line's x from the clip's left edge, raised by BIAS, in
     * 1/1024 SUB: ax + py slope / 1024, a step of SUB slope a row; the
     * parts' first pixels are (xc + k) / SUB less BIAS / SUB, k from the
     * offsets: the edge SUB_HALF - 1 - wout, the stripes SUB_HALF - 1 -
     * wside, the side line SUB_HALF + wside, past the edge SUB_HALF + wout */
    uint32_t xq = ((uint32_t)(b->ax - c.x0 * SUB + BIAS) << 10) + (uint32_t)(c.py * b->slope);
    uint32_t k_lo = (uint32_t)(SUB_HALF - 1 - b->wout), k_ls = (uint32_t)(SUB_HALF - 1 - b->wside);
    uint32_t k_rs = (uint32_t)(SUB_HALF + b->wside), k_hi = (uint32_t)(SUB_HALF + b->wout);
    int n, w = c.x1 - c.x0;
    rgb565 *row = at(t, c.x0, c.y0);
    for (n = 0; n < 4; n++) {
        pair[n].px[0] = wood_side[n & 1][0];
        pair[n].px[1] = wood_side[n >> 1][0];
    }
    /* (row moves on while a row follows: never past the buffer) */
    for (n = c.y1 - c.y0; n >= 0; n--, along0 += sy, across0 -= sx, row += n >= 0 ? t->stride : 0) {
        uint32_t xc = xq >> 10;
        int lo = (int)((xc + k_lo) >> 4) - BIAS / SUB, hi = (int)((xc + k_hi) >> 4) - BIAS / SUB - 1;
        int ls = (int)((xc + k_ls) >> 4) - BIAS / SUB, rs = (int)((xc + k_rs) >> 4) - BIAS / SUB;
        int32_t along, ra, cc;
        uint32_t gg;
        rgb565 *p, *end;
        xq += (uint32_t)(SUB * b->slope);
        along = along0 + lo * sx;
        ra = along + (hi - lo) * sx;
        if (lo < 0 || hi > w || (uint32_t)along > len || (uint32_t)ra > len) {
            /* cut by the clip, or past an end: a hidden one left out,
             * a round one's pixels by cap_run */
            int lo0, hi0;
            int32_t along_lo;
            if (lo < 0) {
                along -= lo * sx;
                lo = 0;
            }
            if (hi > w) {
                ra -= (hi - w) * sx;
                hi = w;
            }
            if (lo > hi) continue;
            lo0 = lo;
            hi0 = hi;
            along_lo = along;
            /* in to the first pixel between the ends: most of the way by
             * the reciprocal of the step, the rest (a pixel) one by one */
            if ((uint32_t)along > len) {
                int k = (int)(((uint32_t)(along < 0 ? -along : along - (int32_t)len) >> 8) * per_sx >> 16);
                k = mini(k, hi - lo + 1);
                lo += k;
                along += k * sx;
            }
            if ((uint32_t)ra > len) {
                int k = (int)(((uint32_t)(ra < 0 ? -ra : ra - (int32_t)len) >> 8) * per_sx >> 16);
                k = mini(k, hi - lo + 1);
                hi -= k;
                ra -= k * sx;
            }
            for (; lo <= hi && (uint32_t)along > len; lo++) along += sx;
            for (; hi >= lo && (uint32_t)ra > len; hi--) ra -= sx;
            if (lo > lo0 && !hidden(b, along_lo)) cap_run(b, row + lo0, lo - lo0, along_lo, across0 + lo0 * sy);
            if (hi < hi0 && !hidden(b, along_lo + (hi0 - lo0) * sx))
                cap_run(b, row + hi + 1, hi0 - hi, along_lo + (hi + 1 - lo0) * sx, across0 + (hi + 1) * sy);
            if (lo > hi) continue;
            ls = clampi(ls, lo, hi + 1);
            rs = clampi(rs, lo, hi + 1);
        }
        p = row + lo;
        cc = across0 + lo * sy;
        for (end = row + ls; p != end; p++, cc += sy) {
            int a = (rout - absi(cc)) >> 11;
            if (a >= OPAQUE) *p = line_l;
            else if (a > 0) blend_spread(p, edge_l, a);
        }
        /* the stripes, by the grain's product stepped (its bit 20 the
         * stripe, kept as the top bit): two pixels a word where the row
         * allows it */
        gg = (uint32_t)(asr(cc + b->hw * UNIT, 8) * b->grain) << 11;
        end = row + rs;
        if (p != end && ((uintptr_t)p & 2u)) {
            *p++ = wood_side[gg >> 31][0];
            gg += dg;
        }
        {
            uint32_t d2 = 2 * dg;
            pixel_pair *wp = (pixel_pair *)(void *)p;
            for (; end - p >= 2; p += 2, wp++, gg += d2) *wp = pair[gg >> 31 | (gg + dg) >> 31 << 1].w;
            if (p != end) *p++ = wood_side[gg >> 31][0];
        }
        cc = across0 + rs * sy;
        for (end = row + hi + 1; p != end; p++, cc += sy) {
            int a = (rout - absi(cc)) >> 11;
            if (a >= OPAQUE) *p = line_r;
            else if (a > 0) blend_spread(p, edge_r, a);
        }
    }
}

/* A coil's wire, half-width in SUB: 1.25 pixels from half a pixel per
 * world unit up (640 x 480 and larger), and below that thinner with the
 * picture, down to half a pixel (a line one pixel wide), so that on a small
 * display (a terminal, a board's panel) the turns stay apart; and thinner
 * is lighter, so a small coil reads as a spring and not as a dark blot:
 * from (34, 34, 38) at full width to (96, 98, 110) at the thinnest. */
#define COIL_HW (SUB + SUB / 4)
#define COIL_HW_MIN (SUB / 2)
static void coil_wire(frame *f)
{
    int64_t hw = (COIL_HW * f->s) >> 15;
    int32_t thin;
    f->coil_hw = hw < COIL_HW_MIN ? COIL_HW_MIN : hw > COIL_HW ? COIL_HW : (int32_t)hw;
    thin = COIL_HW - f->coil_hw; /* 0 .. COIL_HW - COIL_HW_MIN */
    f->coil_colour = rgb(34 + 62 * thin / (COIL_HW - COIL_HW_MIN), 34 + 64 * thin / (COIL_HW - COIL_HW_MIN),
                         38 + 72 * thin / (COIL_HW - COIL_HW_MIN));
}

static void add_coil(frame *f, spt a, spt b, int32_t amp, int32_t hw)
{
    shape *sh = &f->shapes[f->nshapes];
    coil *c = &sh->s.c;
    spt e = { b.x - a.x, b.y - a.y };
    uint32_t len;
    int i;
    if (absi(e.x) >= EXTENT_MAX || absi(e.y) >= EXTENT_MAX || amp < 0 || amp >= RADIUS_MAX) return;
    len = q16_isqrt64((uint64_t)((int64_t)e.x * e.x + (int64_t)e.y * e.y));
    if (len == 0) return;
    sh->kind = SHAPE_COIL;
    bar_box(sh, a, b, amp + hw, 0);
    c->ax = a.x;
    c->ay = a.y;
    c->stepx = e.x * 256 / (2 * COILS);
    c->stepy = e.y * 256 / (2 * COILS);
    c->nx = -e.y * amp / (int32_t)len;
    c->ny = e.x * amp / (int32_t)len;
    for (i = 0; i < 4; i++) {
        static const int8_t across[4] = { 1, 2, -2, -1 };
        int32_t dx = asr(c->stepx, 8) + across[i] * c->nx, dy = asr(c->stepy, 8) + across[i] * c->ny;
        int32_t l = (int32_t)q16_isqrt32((uint32_t)(dx * dx + dy * dy));
        if (l == 0) { c->u[i][0] = UNIT; c->u[i][1] = 0; }
        else { c->u[i][0] = (int16_t)(dx * UNIT / l); c->u[i][1] = (int16_t)(dy * UNIT / l); }
        c->len[i == 1 || i == 2] = l * UNIT;
        c->halfw[i] = -1;
        if (c->u[i][1] != 0 && absi(c->u[i][0]) <= 16 * absi(c->u[i][1]) && (sh->y1 - sh->y0) < (1 << 12)) {
            c->slope[i] = (int16_t)(c->u[i][0] * 1024 / c->u[i][1]);
            c->halfw[i] = (int16_t)((hw + SUB_HALF) * UNIT / absi(c->u[i][1]) + 2 + (sh->y1 - sh->y0) / 64);
        }
    }
    f->nshapes++;
}

static spt coil_joint(const coil *c, int k)
{
    int off = k == 0 || k == 2 * COILS ? 0 : (k & 1 ? 1 : -1);
    spt q = { c->ax + asr(c->stepx * k, 8) + off * c->nx, c->ay + asr(c->stepy * k, 8) + off * c->ny };
    return q;
}

static Q16_NOINLINE void draw_coil(const frame *f, const target *t, const coil *c)
{
    shape piece;
    bar *b = &piece.s.b;
    spt prev = coil_joint(c, 0);
    int k;
    bar_style(b, f->coil_hw, f->coil_colour, 0);
    for (k = 1; k <= 2 * COILS; k++) {
        spt q = coil_joint(c, k);
        int dir = k == 1 ? 0 : k == 2 * COILS ? 3 : (k & 1 ? 1 : 2);
        b->ax = prev.x;
        b->ay = prev.y;
        b->ux = c->u[dir][0];
        b->uy = c->u[dir][1];
        b->len = c->len[dir == 1 || dir == 2];
        b->slope = c->slope[dir];
        b->halfw = c->halfw[dir];
        b->cut = 0;
        b->amin = -(b->hw + SUB_HALF) * UNIT;
        b->amax = b->len + (b->hw + SUB_HALF) * UNIT;
        bar_box(&piece, prev, q, b->hw, b->len);
        if (clip_box(t, &piece)) draw_bar(t, b, piece.x0, piece.y0, piece.x1, piece.y1);
        prev = q;
    }
}

/* ----------------------------------------------------------- background -- */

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
        /* ground height in world units, Q16: 150 plus a slow wave */
        int32_t gh = 150 * 65536 + q16_sin((wq * 96u) >> 16) * 24 + q16_sin(((wq * 41u) >> 16) + 9000u) * 14;
        int32_t y = f->oy + (int32_t)mul_hi((uint32_t)(WORLD_H * 65536 - gh), per_px);
        m->knot[k] = y;
        lo = mini(lo, y);
        hi = maxi(hi, y);
    }
    m->knot_lo = lo;
    m->knot_hi = hi;
}

static rgb565 sky_colour(const frame *f, int y)
{
    uint32_t t = ((uint32_t)clampi(y * SUB + SUB_HALF - f->sky0, 0, f->sky_span) * f->sky_inv) >> 16;
    return rgb((int)(80 + t * 110 / 256), (int)(150 + t * 80 / 256), (int)(225 + t * 25 / 256));
}

static rgb565 ground_colour(const frame *f, int y)
{
    uint32_t t = ((uint32_t)clampi(y * SUB + SUB_HALF - f->ground0, 0, f->ground_span) * f->ground_inv) >> 16;
    return rgb((int)(120 - t * 60 / 256), (int)(190 - t * 60 / 256), (int)(40 - t * 20 / 256));
}

/* One row where the hills' edge may cross it: the knots' segments whose
 * edge lies wholly below or above the row join into runs of one colour;
 * the segments it crosses are worked out pixel by pixel, antialiased. */
static void hills_row(const frame *f, const target *t, int y)
{
    rgb565 sky = sky_colour(f, y), grass = ground_colour(f, y), *row = at(t, t->x0, y);
    int32_t top = y * SUB, bottom = top + SUB;
    unsigned per = (unsigned)f->shift - 4; /* a segment is 2^per columns */
    int x = t->x0, run = x, kind = -1, k;
    for (k = x >> per; x < t->x1; k++) {
        int end = mini((k + 1) << per, t->x1), c;
        int32_t ya = f->knot[k], yb = f->knot[k + 1];
        c = mini(ya, yb) >= bottom ? 0 : maxi(ya, yb) <= top ? 1 : 2;
        if (c != kind && kind >= 0) fill(row + (run - t->x0), x - run, kind ? grass : sky);
        if (c == 2) {
            for (; x < end; x++) {
                int32_t e = ya + asr((yb - ya) * (x * SUB + SUB_HALF - (k << f->shift)), (unsigned)f->shift);
                row[x - t->x0] = e >= bottom ? sky : e <= top ? grass : mix(sky, grass, (bottom - e) * 2);
            }
            kind = -1;
        } else if (c != kind) {
            run = x;
            kind = c;
        }
        x = end;
    }
    if (kind >= 0) fill(row + (run - t->x0), x - run, kind ? grass : sky);
}

/* Sky brighter towards the horizon, and green hills darker towards the
 * bottom: one colour a row, in runs; where the clip is the buffer's whole
 * width, the rows of one colour (the gradient's steps are rows apart) in
 * one run. */
static void background(const frame *f, const target *t)
{
    int y, n, w = t->x1 - t->x0, whole = w == t->stride;
    for (y = t->y0; y < t->y1; y += n) {
        rgb565 c;
        n = 1;
        if (y >= f->hill0 && y <= f->hill1) {
            hills_row(f, t, y);
            continue;
        }
        c = y < f->hill0 ? sky_colour(f, y) : ground_colour(f, y);
        if (whole)
            while (y + n < t->y1 && (y + n < f->hill0 ? y < f->hill0 && sky_colour(f, y + n) == c
                                                      : y + n > f->hill1 && ground_colour(f, y + n) == c))
                n++;
        fill(at(t, t->x0, y), n * w, c);
    }
}

/* ------------------------------------------------------------- overlay -- */

/* A line of text at (x, y), each font pixel k x k (k is 1 or 2), clipped:
 * only the glyph rows inside the clip are looked at. */
static void text(const target *t, int x, int y, int k, const char *str, rgb565 colour)
{
    int ks = k - 1, row, y0 = maxi(y, t->y0), y1 = mini(y + FONT_H * k, t->y1);
    for (row = y0; row < y1; row++) {
        const char *c;
        int cx;
        rgb565 *p = at(t, t->x0, row);
        for (c = str, cx = x; *c && cx < t->x1; c++, cx += (FONT_W + 1) * k) {
            unsigned bits = font_row(*c, (row - y) >> ks);
            int col;
            if (!bits || cx + FONT_W * k <= t->x0) continue;
            for (col = 0; col < FONT_W * k; col++)
                if ((bits >> (FONT_W - 1 - (col >> ks))) & 1u && cx + col >= t->x0 && cx + col < t->x1)
                    p[cx + col - t->x0] = colour;
        }
    }
}

/* Dark glass at three quarters: a quarter of what is under it (two pixels
 * a word, each channel shifted down two bits with its neighbours' bits
 * masked off) plus three quarters of the glass colour. */
static void darken(rgb565 *p, int n, rgb565 glass)
{
    uint32_t g = ((uint32_t)glass >> 2 & 0x39E7u) * 3u;
    uint32_t gg = g | g << 16;
    pixel_pair *w;
    if (n <= 0) return;
    if ((uintptr_t)p & 2u) { *p = (rgb565)((*p >> 2 & 0x39E7u) + g); p++; n--; }
    for (w = (pixel_pair *)(void *)p; n >= 2; n -= 2, w++) *w = (*w >> 2 & 0x39E739E7u) + gg;
    if (n) { p = (rgb565 *)(void *)w; *p = (rgb565)((*p >> 2 & 0x39E7u) + g); }
}

static void overlay_layout(frame *f, const char *const *lines, int n)
{
    int longest = 0, i;
    f->lines = lines;
    f->nlines = n;
    f->k = f->height >= 480 ? 2 : 1;
    f->lh = (FONT_H + 3) * f->k;
    for (i = 0; i < n; i++) {
        int len = 0;
        while (lines[i][len]) len++;
        if (len > longest) longest = len;
    }
    f->bw = longest * (FONT_W + 1) * f->k + 8 * f->k;
    f->bh = n * f->lh + 6 * f->k;
    /* Lines closer together where they would not fit (a board's panel). */
    if (f->bh > f->height) {
        f->lh = (FONT_H + 1) * f->k;
        f->bh = n * f->lh + 6 * f->k;
    }
    f->bx0 = (f->width - f->bw) / 2;
    f->by0 = (f->height - f->bh) / 2;
}

static Q16_NOINLINE void overlay(const frame *f, const target *t)
{
    int y, i, x0 = clampi(f->bx0, t->x0, t->x1), x1 = clampi(f->bx0 + f->bw, t->x0, t->x1);
    for (y = clampi(f->by0, t->y0, t->y1); y < clampi(f->by0 + f->bh, t->y0, t->y1); y++)
        darken(at(t, x0, y), x1 - x0, rgb(16, 20, 40));
    for (i = 0; i < f->nlines; i++)
        text(t, f->bx0 + 4 * f->k, f->by0 + 4 * f->k + i * f->lh, f->k, f->lines[i],
             i == 0 ? rgb(255, 220, 120) : rgb(235, 235, 235));
}

/* --------------------------------------------------------------- frame -- */

/* The body's balls on screen come from m, where render_frame put them. */
static Q16_NOINLINE void add_body(frame *f, const sim_world *w, const sim_body *b, const render_memory *m)
{
    spt s[POOL_POINTS];
    int32_t r[POOL_POINTS], lin[POOL_POINTS];
    int i;
    /* A body's links join its own points: without points, nothing to draw. */
    if (b->npoints == 0) return;
    for (i = 0; i < b->npoints; i++) {
        s[i].x = m->sx[b->first_point + i];
        s[i].y = m->sy[b->first_point + i];
        r[i] = m->sr[b->first_point + i];
        /* a body's balls mostly share a radius: divide once for them */
        lin[i] = i > 0 && r[i] == r[i - 1] ? lin[i - 1] : (1 << 23) / maxi(r[i] - 12, SUB);
    }
    for (i = b->first_link; i < b->first_link + b->nlinks; i++) {
        const sim_link *l = &w->ln[i];
        spt pa = s[l->a - b->first_point], pb = s[l->b - b->first_point];
        int32_t rr = r[l->a - b->first_point];
        if (b->kind == BODY_SPRINGS) add_coil(f, pa, pb, rr * 2 / 3, f->coil_hw);
        else if (l->restitution == STICK_RESTITUTION) {
            int ia = l->a - b->first_point, ib = l->b - b->first_point;
            /* the reach of the stick's end, and 1/16 pixel for the rounding
             * of its unit vector, which can only shorten distances */
            int32_t reach = rr * 3 / 4 + SUB_HALF + 1;
            int hide_a = disc_covers(r[ia], lin[ia], reach), hide_b = disc_covers(r[ib], lin[ib], reach);
            int32_t cover2 = hide_a ? cover2_of(f, r[ia], lin[ia]) : 0;
            if (hide_b) cover2 = hide_a ? mini(cover2, cover2_of(f, r[ib], lin[ib])) : cover2_of(f, r[ib], lin[ib]);
            add_bar(f, pa, pb, rr * 3 / 4, 0, hide_a, hide_b, cover2);
        }
        /* the ragdoll's stance springs are muscles: not drawn */
    }
    for (i = 0; i < b->npoints; i++) add_disc(f, s[i], r[i], b->kind == BODY_SPRINGS ? MAT_STEEL : MAT_WOOD);
    if (b->kind == BODY_RAGDOLL && b->npoints > RD_HEAD) {
        /* two eyes on the head, looking the way the neck leans, on the
         * head as it is drawn */
        spt h = sprite_kept(r[RD_HEAD]) ? sprite_at(s[RD_HEAD]) : s[RD_HEAD];
        int32_t e = r[RD_HEAD] / 3;
        spt le = { h.x - e, h.y - e / 2 }, re = { h.x + e, h.y - e / 2 };
        add_disc(f, le, e / 2, MAT_STEEL);
        add_disc(f, re, e / 2, MAT_STEEL);
    }
}

/* The world fitted to a width x height display, its aspect kept, and
 * centred: pixels per unit and the world's top-left. */
static void fit(frame *f, int width, int height)
{
    int64_t sx = ((int64_t)width << 16) / WORLD_W, sy = ((int64_t)height << 16) / WORLD_H;
    f->width = width;
    f->height = height;
    f->s = sx < sy ? sx : sy;
    f->ox = (int32_t)(((int64_t)width * SUB - ((WORLD_W * SUB * f->s) >> 16)) / 2);
    f->oy = (int32_t)(((int64_t)height * SUB - ((WORLD_H * SUB * f->s) >> 16)) / 2);
}

/* knots: whether m's knots are to be worked out (the display's size, or
 * everything, is new); else they are the last frame's, for this size. */
static void frame_begin(frame *f, const sim_world *w, const char *const *lines, int nlines, render_memory *m,
                        int knots)
{
    int b, width = f->width;
    coil_wire(f);
    for (f->shift = 7; ((width * SUB - SUB_HALF) >> f->shift) + 2 > KNOTS; f->shift++) {}
    f->nknots = ((width * SUB - SUB_HALF) >> f->shift) + 2;
    if (knots) ground_knots(f, m);
    f->knot = m->knot;
    f->hill0 = px_of(m->knot_lo);
    f->hill1 = px_of(m->knot_hi);
    f->ground0 = m->knot_lo;
    /* the sky brightens down to the ground's mean height, 150 units; the
     * hills darken from their highest point to the world's bottom */
    f->sky0 = f->oy;
    f->sky_span = (int32_t)(((int64_t)(WORLD_H - 150) * SUB * f->s) >> 16);
    f->ground_span = maxi(0, f->oy + (int32_t)(((int64_t)WORLD_H * SUB * f->s) >> 16) - f->ground0);
    f->sky_inv = (1u << 24) / (uint32_t)(f->sky_span + 1);
    f->ground_inv = (1u << 24) / (uint32_t)(f->ground_span + 1);
    f->nshapes = 0;
    f->cover_r = -1;
    f->cut_hw = -1;
    for (b = 0; b < w->nbodies; b++) {
        f->body_shapes[b] = f->nshapes;
        add_body(f, w, &w->body[b], m);
    }
    f->body_shapes[w->nbodies] = f->nshapes;
    f->kept = m;
    overlay_layout(f, lines, nlines);
}

/* A ball from its sprite, made first if it holds another, or drawn. */
static void draw_ball(const frame *f, const target *t, const shape *sh)
{
    render_sprite *s = sprite_for(f->kept, sh->s.d.r, sh->s.d.mat);
    if (!s) {
        draw_disc(t, sh);
        return;
    }
    if (s->r != sh->s.d.r || s->mat != sh->s.d.mat) sprite_build(f->kept, s, sh->s.d.r, sh->s.d.mat);
    draw_sprite(t, f->kept, s, &sh->s.d);
}

/* Draws the frame's scene into the clip rectangle t. */
static void draw_clip(const frame *f, const target *t)
{
    int i;
    if (t->x0 >= t->x1 || t->y0 >= t->y1) return;
    background(f, t);
    for (i = 0; i < f->nshapes; i++) {
        const shape *sh = &f->shapes[i];
        if (!clip_box(t, sh)) continue;
        if (sh->kind == SHAPE_DISC) draw_ball(f, t, sh);
        else if (sh->kind == SHAPE_BAR && sh->s.b.wout >= 0) draw_wood(t, &sh->s.b, sh->x0, sh->y0, sh->x1, sh->y1);
        else if (sh->kind == SHAPE_BAR) draw_bar(t, &sh->s.b, sh->x0, sh->y0, sh->x1, sh->y1);
        else draw_coil(f, t, &sh->s.c);
    }
    if (f->nlines > 0) overlay(f, t);
}

/* ------------------------------------------------------- what changed -- */

void render_init(render_memory *m)
{
    int i;
    for (i = 0; i < RENDER_SPRITES; i++) {
        render_sprite s = { -1, 0, 0, RENDER_SPRITE_SMALL, 0, 0 };
        if (i == RENDER_SPRITES - 1) s.side = RENDER_SPRITE_BIG;
        s.row0 = (uint8_t)(i * RENDER_SPRITE_SMALL);
        s.px0 = (uint16_t)(i * RENDER_SPRITE_SMALL * RENDER_SPRITE_SMALL);
        m->sprite[i] = s;
    }
    render_forget(m);
}

void render_forget(render_memory *m) { m->width = 0; }

vec2 render_world_at(const display *d, int px, int py)
{
    frame f;
    int64_t x, y;
    fit(&f, d->width, d->height);
    /* to_screen backwards, from the pixel's centre: SUB on screen, then
     * Q16.16 units (2^16 / SUB = 2^12 per SUB of the world). */
    x = (((int64_t)px * SUB + SUB_HALF - f.ox) * ((int64_t)1 << 28)) / f.s;
    y = (int64_t)WORLD_H * 65536 - (((int64_t)py * SUB + SUB_HALF - f.oy) * ((int64_t)1 << 28)) / f.s;
    return v2(sc_from_q16(q16_sat(x)), sc_from_q16(q16_sat(y)));
}

/* Area a within the display (empty if it misses it). */
static render_area clip_area(const display *d, int32_t x0, int32_t y0, int32_t x1, int32_t y1)
{
    render_area a;
    x0 = clampi(x0, 0, d->width);
    y0 = clampi(y0, 0, d->height);
    x1 = clampi(x1, 0, d->width);
    y1 = clampi(y1, 0, d->height);
    a.x = (int16_t)x0;
    a.y = (int16_t)y0;
    a.w = (int16_t)(x1 > x0 ? x1 - x0 : 0);
    a.h = (int16_t)(y1 > y0 ? y1 - y0 : 0);
    return a;
}

/* The pixels body b's shapes may touch (each shape's box is inclusive). */
static render_area body_box(const frame *f, const display *d, int b)
{
    int32_t x0 = INT32_MAX, y0 = INT32_MAX, x1 = INT32_MIN, y1 = INT32_MIN;
    int i;
    if (f->body_shapes[b] == f->body_shapes[b + 1]) return clip_area(d, 0, 0, 0, 0);
    for (i = f->body_shapes[b]; i < f->body_shapes[b + 1]; i++) {
        x0 = mini(x0, f->shapes[i].x0);
        y0 = mini(y0, f->shapes[i].y0);
        x1 = maxi(x1, f->shapes[i].x1);
        y1 = maxi(y1, f->shapes[i].y1);
    }
    return clip_area(d, x0, y0, x1 + 1, y1 + 1);
}

static int touch(render_area a, render_area b)
{
    return a.x <= b.x + b.w && b.x <= a.x + a.w && a.y <= b.y + b.h && b.y <= a.y + a.h;
}

static render_area join(render_area a, render_area b)
{
    int x0 = mini(a.x, b.x), y0 = mini(a.y, b.y);
    int x1 = maxi(a.x + a.w, b.x + b.w), y1 = maxi(a.y + a.h, b.y + b.h);
    render_area j = { (int16_t)x0, (int16_t)y0, (int16_t)(x1 - x0), (int16_t)(y1 - y0) };
    return j;
}

/* Adds area a to the list, merged with every area it overlaps or touches,
 * as often as the merges make new overlaps; an empty area adds nothing. */
static void invalidate(render_memory *m, render_area a)
{
    int i;
    if (a.w <= 0 || a.h <= 0) return;
    for (i = 0; i < m->nareas;) {
        if (touch(m->area[i], a)) {
            a = join(m->area[i], a);
            m->area[i] = m->area[--m->nareas];
            i = 0;
        } else {
            i++;
        }
    }
    m->area[m->nareas++] = a;
}

/* Draws area a of the frame into the band, as many rows of its own width
 * at a time as the band holds, and flushes each. */
static void draw_area(const frame *f, const display *d, render_area a)
{
    target t;
    int fit_rows = d->band_lines * d->width / a.w;
    t.buf = d->band;
    t.stride = a.w;
    t.bx = a.x;
    t.x0 = a.x;
    t.x1 = a.x + a.w;
    for (t.y0 = a.y; t.y0 < a.y + a.h; t.y0 += fit_rows) {
        int rows = mini(fit_rows, a.y + a.h - t.y0);
        t.by = t.y0;
        t.y1 = t.y0 + rows;
        draw_clip(f, &t);
        d->flush(a.x, t.y0, a.w, rows);
    }
}

void render_frame(const sim_world *w, const display *d, const char *const *lines, int nlines, render_memory *m)
{
    frame f;
    render_area now[POOL_BODIES], overlay;
    int b, i, moved[POOL_BODIES], any = 0;
    int full = m->width != d->width || m->height != d->height || m->npoints != w->npoints ||
               m->nbodies != w->nbodies;
    fit(&f, d->width, d->height);
    /* Which bodies moved on screen since the last frame drawn. */
    for (b = 0; b < w->nbodies; b++) {
        const sim_body *body = &w->body[b];
        moved[b] = full;
        for (i = body->first_point; i < body->first_point + body->npoints; i++) {
            spt s = to_screen(&f, w->pt[i].pos);
            int32_t r = to_px_len(&f, w->pt[i].radius);
            moved[b] |= s.x != m->sx[i] || s.y != m->sy[i] || r != m->sr[i];
            m->sx[i] = s.x;
            m->sy[i] = s.y;
            m->sr[i] = r;
        }
        any |= moved[b];
    }
    m->nareas = 0;
    m->pixels = 0;
    /* A scene at rest costs this much and no more. */
    if (!full && !any && m->help == (nlines > 0)) return;
    frame_begin(&f, w, lines, nlines, m, full);
    for (b = 0; b < w->nbodies; b++) now[b] = body_box(&f, d, b);
    overlay = nlines > 0 ? clip_area(d, f.bx0, f.by0, f.bx0 + f.bw, f.by0 + f.bh) : clip_area(d, 0, 0, 0, 0);
    if (full) {
        invalidate(m, clip_area(d, 0, 0, d->width, d->height));
    } else {
        /* Each body that moved, where it was and where it is; the overlay
         * where it came or went. */
        for (b = 0; b < w->nbodies; b++) {
            if (!moved[b]) continue;
            invalidate(m, m->box[b]);
            invalidate(m, now[b]);
        }
        if (m->help != (nlines > 0)) invalidate(m, nlines > 0 ? overlay : m->overlay);
    }
    for (i = 0; i < m->nareas; i++) {
        draw_area(&f, d, m->area[i]);
        m->pixels += (uint32_t)m->area[i].w * (uint32_t)m->area[i].h;
    }
    /* What this frame showed, for the next. */
    m->width = (int16_t)d->width;
    m->height = (int16_t)d->height;
    m->npoints = w->npoints;
    m->nbodies = w->nbodies;
    for (b = 0; b < w->nbodies; b++) m->box[b] = now[b];
    m->help = nlines > 0;
    m->overlay = overlay;
}
