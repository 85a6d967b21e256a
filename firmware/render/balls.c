/* balls.c: the balls, steel and wood, shaded with a highlight and an
 * antialiased rim; and the sprites, balls drawn once and copied. */
#include "draw.h"
#include "../rom.h"


/* v^2, the inner edge of a ring at radius v; -1 (below any squared
 * distance) when v is not above 0: in a ball too small for what lies
 * inside that edge, the ring reaches its centre. */
static inline Q16_INLINE int32_t ring_sq(int32_t v) { return v > 0 ? v * v : -1; }

/* The outline's colour for a material. */
static rgb565 outline_of(int mat) { return mat == MAT_STEEL ? OUTLINE_STEEL : OUTLINE_WOOD; }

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
    d->c0 = rim_c0(r);
    d->c0sq = d->c0 * d->c0;
    if (like && like->r == r) {
        d->r3 = like->r3;
        d->lin = like->lin;
        d->inv_h = like->inv_h;
        d->inv_c = like->inv_c;
        return 1;
    }
    d->r3 = r / 3;
    d->lin = tangent_lin(d->c0);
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
int disc_opaque(int32_t r, int32_t lin, int32_t d2)
{
    int32_t c0 = rim_c0(r);
    if (r < 0 || r >= RADIUS_MAX) return 0;
    if (r - 2 * SUB >= 0 && d2 <= (r - 2 * SUB) * (r - 2 * SUB)) return 1;
    return d2 < (r + SUB_HALF) * (r + SUB_HALF) && tangent_dist(c0, c0 * c0, lin, d2) <= r - SUB;
}

/* The largest squared distance up to which the ball paints every pixel
 * opaquely, -1 if none: the plain shading's bound or the rim's, where
 * asr((d2 - c0^2) lin, TANGENT_SHIFT) <= r - SUB - c0 =: m, that is
 * (d2 - c0^2) lin <= (m + 1) 2^TANGENT_SHIFT - 1, whichever is further (m < 0: a floor of a negative
 * quotient), then made sure of by disc_opaque itself. */
int32_t disc_cover2(int32_t r, int32_t lin)
{
    int32_t c0, n, d2;
    if (r < 0 || r >= RADIUS_MAX) return -1;
    c0 = rim_c0(r);
    n = (r - SUB - c0 + 1) * (INT32_C(1) << TANGENT_SHIFT) - 1;
    d2 = mini(c0 * c0 + (n >= 0 ? n / lin : -((lin - 1 - n) / lin)), (r + SUB_HALF) * (r + SUB_HALF) - 1);
    if (r - 2 * SUB >= 0) d2 = maxi(d2, (r - 2 * SUB) * (r - 2 * SUB));
    while (d2 >= 0 && !disc_opaque(r, lin, d2)) d2--;
    while (disc_opaque(r, lin, d2 + 1)) d2++;
    return maxi(d2, -1);
}

void add_disc(frame *f, spt c, int32_t r, int mat)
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
#define LEVEL_GE(u, j) ((j) * (j) <= INT32_C(16) * (u))
#define LEVEL8(u, j) (LEVEL_GE(u, j) + LEVEL_GE(u, (j) + 1) + LEVEL_GE(u, (j) + 2) + LEVEL_GE(u, (j) + 3) + \
                      LEVEL_GE(u, (j) + 4) + LEVEL_GE(u, (j) + 5) + LEVEL_GE(u, (j) + 6) + LEVEL_GE(u, (j) + 7))
#define LEVEL(u) (LEVEL8(u, 1) + LEVEL8(u, 9) + LEVEL8(u, 17) + LEVEL8(u, 25) + LEVEL8(u, 33) + LEVEL8(u, 41) + \
                  LEVEL8(u, 49) + LEVEL8(u, 57) - LEVEL_GE(u, 64))
#define RING_GE(u, k) ((INT32_C(256) * (k) + 4) / 5 * ((INT32_C(256) * (k) + 4) / 5) <= INT32_C(256) * (u))
/* 64 on the darker rings: an index into wood[] */
#define RING(u) (((RING_GE(u, 1) + RING_GE(u, 2) + RING_GE(u, 3) + RING_GE(u, 4)) & 1) * 64)
#define REP4(m, i) m(i), m((i) + 1), m((i) + 2), m((i) + 3)
#define REP16(m, i) REP4(m, i), REP4(m, (i) + 4), REP4(m, (i) + 8), REP4(m, (i) + 12)
#define REP64(m, i) REP16(m, i), REP16(m, (i) + 16), REP16(m, (i) + 32), REP16(m, (i) + 48)
#define REP256(m) REP64(m, 0), REP64(m, 64), REP64(m, 128), REP64(m, 192)
static const CORE_ROM uint8_t level[256] = { REP256(LEVEL) };
static const CORE_ROM uint8_t ring[256] = { REP256(RING) };
/* The colours by t / 4 (palette.h). */
static const CORE_ROM rgb565 steel[64] = { REP64(STEEL_SHADE, 0) };
static const CORE_ROM rgb565 wood[2 * 64] = { REP64(WOOD_SHADE, 0), REP64(WOOD_RING_SHADE, 0) };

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
static inline Q16_INLINE int32_t rim_dist(const disc *d, int32_t d2) { return tangent_dist(d->c0, d->c0sq, d->lin, d2); }

/* the antialiased edge's cover of a pixel, 0..OPAQUE */
static inline Q16_INLINE int edge_cover(const disc *d, int32_t d2)
{
    return clampi((d->r + SUB_HALF - rim_dist(d, d2)) * COVER_PER_SUB, 0, OPAQUE);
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
    *p = mix(ball_shade(d, (uint32_t)d2, (uint32_t)h2), RIM_SHADOW, clampi(w, 0, SUB));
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
 * outline blended: for them the store keeps the cover. SPRITE_MIN,
 * sprite_kept (whether a ball of radius r is drawn so) and sprite_at (the
 * centre of the pixel its centre falls in) are in draw.h. */

/* What a kept ball of radius r (its disc d set up centred on pixel
 * (half, half)) covers of its pixel (i, j), 0 to OPAQUE, and its colour
 * there where it covers it all. */
typedef struct {
    disc d;
    int half;
    rgb565 outline;
    int32_t t_edge, t_line, t_dark;
} sprite_maker;

static int sprite_begin(sprite_maker *k, int32_t r, int mat)
{
    static const disc none;
    spt c;
    k->d = none; /* what disc_setup leaves, for compilers that cannot tell */
    k->half = (r + SUB_HALF - 1) / SUB;
    c.x = c.y = k->half * SUB + SUB_HALF;
    k->outline = outline_of(mat);
    k->t_edge = ring_sq(r - SUB_HALF);
    k->t_line = ring_sq(r - SUB);
    k->t_dark = ring_sq(r - 2 * SUB);
    k->d.mat = (uint8_t)mat;
    return disc_setup(&k->d, c, r, mat, 0);
}

static inline Q16_INLINE int sprite_value(const sprite_maker *k, int i, int j, rgb565 *colour)
{
    const disc *d = &k->d;
    int32_t dx = (i - k->half) * SUB, dy = (j - k->half) * SUB, d2 = dx * dx + dy * dy;
    int32_t h2 = d2 + 2 * d->r3 * (dx + dy) + 2 * d->r3 * d->r3;
    *colour = k->outline;
    if (d2 >= d->t_out) return 0;
    if (d2 > k->t_edge) return edge_cover(d, d2);
    if (d2 <= k->t_dark) *colour = ball_shade(d, (uint32_t)d2, (uint32_t)h2);
    else if (d2 <= k->t_line) dark_px(d, colour, d2, h2);
    return OPAQUE;
}

#if RENDER_SPRITE_STORE
/* The sprite a ball of radius r is drawn from, or 0: a small one of its
 * material, or the big one. */
static render_sprite *sprite_for(render_memory *m, int32_t r, int mat)
{
    if (!sprite_kept(r)) return 0;
    return &m->sprite[sprite_side(r) > RENDER_SPRITE_SMALL ? RENDER_SPRITES - 1 : mat == MAT_STEEL];
}

static void sprite_build(render_memory *m, render_sprite *s, int32_t r, int mat)
{
    sprite_maker k;
    int i, j;
    s->r = -1;
    if (!sprite_begin(&k, r, mat)) return;
    s->r = r;
    s->mat = (uint8_t)mat;
    s->half = (uint8_t)k.half;
    for (j = 0; j <= 2 * k.half; j++) {
        int8_t *row = m->sprite_row[s->row0 + j];
        rgb565 *px = &m->sprite_px[s->px0 + j * s->side];
        row[0] = row[1] = (int8_t)(2 * k.half + 1);
        row[2] = row[3] = -1;
        for (i = 0; i <= 2 * k.half; i++) {
            rgb565 colour;
            int a = sprite_value(&k, i, j, &colour);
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
    if (c0 <= 0 && c1 >= 2 * half) {
        /* the clip's columns take the whole sprite: nothing to cut */
        for (p -= c0, j = j0; j <= j1; j++, q += s->side, row++) {
            int o1 = (*row)[2], i = maxi(o1 + 1, (*row)[1]);
            sprite_edge(p + (*row)[0], q + (*row)[0], (*row)[1] - (*row)[0], so);
            copy_px(p + (*row)[1], q + (*row)[1], o1 - (*row)[1] + 1);
            sprite_edge(p + i, q + i, (*row)[3] - i + 1, so);
            if (j < j1) p += t->stride;
        }
        return;
    }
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

void draw_ball(const frame *f, const target *t, const shape *sh)
{
    render_sprite *s = sprite_for(f->kept, sh->s.d.r, sh->s.d.mat);
    if (!s) {
        draw_disc(t, sh);
        return;
    }
    if (s->r != sh->s.d.r || s->mat != sh->s.d.mat) sprite_build(f->kept, s, sh->s.d.r, sh->s.d.mat);
    draw_sprite(t, f->kept, s, &sh->s.d);
}

/* Where the wooden ball of a world's point paints opaquely, from the
 * sprite already made for its radius (side 0: none made). */
static void ball_cover_of(const frame *f, int point, ball_cover *c)
{
    const render_memory *m = f->kept;
    int32_t r = m->sr[point];
    const render_sprite *s = sprite_for(f->kept, r, MAT_WOOD);
    c->side = 0;
    if (!s || s->r != r || s->mat != MAT_WOOD) return;
    c->row = &m->sprite_row[s->row0];
    c->x = px_of(m->sx[point]) - s->half;
    c->y = px_of(m->sy[point]) - s->half;
    c->side = 2 * s->half + 1;
}

/* A body's balls, wooden where it has sticks, are its shapes after its
 * sticks, unless the frame ran short of room. */
Q16_NOINLINE const bar_ends *bar_ends_of(const frame *f, const shape *sh, bar_ends *e)
{
    const bar *b = &sh->s.b;
    e->a.side = e->b.side = 0;
    if (f->short_of_room) return 0;
    if (b->amin < 0) ball_cover_of(f, sh->pa, &e->a);
    if (b->amax > b->len) ball_cover_of(f, sh->pb, &e->b);
    return e->a.side || e->b.side ? e : 0;
}

#else

/* (add_body marks no stick without the store) */
const bar_ends *bar_ends_of(const frame *f, const shape *sh, bar_ends *e)
{
    (void)f;
    (void)sh;
    (void)e;
    return 0;
}

/* Without the store, a ball that would be kept is worked out where it is
 * drawn, pixel by pixel as sprite_build would keep it, at the centre of
 * the pixel its centre falls in: the same picture, for RAM's sake. */
void draw_ball(const frame *f, const target *t, const shape *sh)
{
    sprite_maker k;
    int x, y, i, j, j0, j1, i0, i1;
    uint32_t so;
    (void)f;
    if (!sprite_kept(sh->s.d.r)) {
        draw_disc(t, sh);
        return;
    }
    if (!sprite_begin(&k, sh->s.d.r, sh->s.d.mat)) return;
    x = px_of(sh->s.d.cx) - k.half;
    y = px_of(sh->s.d.cy) - k.half;
    j0 = maxi(0, t->y0 - y);
    j1 = mini(2 * k.half, t->y1 - 1 - y);
    i0 = maxi(0, t->x0 - x);
    i1 = mini(2 * k.half, t->x1 - 1 - x);
    so = spread(k.outline);
    for (j = j0; j <= j1; j++) {
        rgb565 *p = at(t, x + i0, y + j);
        for (i = i0; i <= i1; i++, p++) {
            rgb565 colour;
            int a = sprite_value(&k, i, j, &colour);
            if (a == OPAQUE) *p = colour;
            else if (a > 0) blend_spread(p, so, a);
        }
    }
}

#endif
