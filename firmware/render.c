/* render.c: band renderer. Sky, ground, steel balls on coil springs, wooden
 * balls on bars, and the help overlay, antialiased, in integers only. */
#include "render.h"
#include "ragdoll.h"
#include "font.h"
#include "config.h"

/* Screen coordinates are in 1/16 pixel so that slow motion stays smooth. */
#define SUB 16
#define SUB_HALF (SUB / 2)

typedef struct { int32_t x, y; } spt;

typedef struct {
    display d;
    int x0, x1;               /* the columns being drawn, x0 <= x < x1 */
    int y0, lines;            /* the rows being drawn */
    int64_t s;                /* Q16.16 pixels per world unit */
    int32_t ox, oy;           /* offset of the world's top-left, in SUB */
} canvas;

static rgb565 rgb(int r, int g, int b)
{
    return (rgb565)(((r >> 3) << 11) | ((g >> 2) << 5) | (b >> 3));
}

/* Blend colour c over the pixel with coverage a in 0..256. */
static void blend(rgb565 *px, rgb565 c, int a)
{
    int r0 = *px >> 11, g0 = (*px >> 5) & 63, b0 = *px & 31;
    int r1 = c >> 11, g1 = (c >> 5) & 63, b1 = c & 31;
    if (a >= 256) { *px = c; return; }
    *px = (rgb565)((((r0 * (256 - a) + r1 * a) >> 8) << 11) |
                      (((g0 * (256 - a) + g1 * a) >> 8) << 5) |
                      ((b0 * (256 - a) + b1 * a) >> 8));
}

static int clampi(int v, int lo, int hi) { return v < lo ? lo : v > hi ? hi : v; }

static int32_t isqrt(int64_t v) { return v <= 0 ? 0 : (int32_t)q16_isqrt64((uint64_t)v); }

/* Coverage of a pixel whose centre lies dist (SUB) from an edge at r (SUB):
 * full inside, none outside, linear over one pixel across the edge. */
static int coverage(int32_t dist, int32_t r)
{
    return clampi((r + SUB_HALF - dist) * 256 / SUB, 0, 256);
}

static spt to_screen(const canvas *c, vec2 p)
{
    /* World units to SUB: floor(p * 16), then scale and flip y. */
    int64_t x = sc_floor(sc_mul(p.x, SC_INT(SUB)));
    int64_t y = (int64_t)WORLD_H * SUB - sc_floor(sc_mul(p.y, SC_INT(SUB)));
    spt s = { (int32_t)(c->ox + ((x * c->s) >> 16)), (int32_t)(c->oy + ((y * c->s) >> 16)) };
    return s;
}

static int32_t to_px_len(const canvas *c, scalar len)
{
    return (int32_t)(((int64_t)sc_floor(sc_mul(len, SC_INT(SUB))) * c->s) >> 16);
}

/* Pixel rows and columns a box of SUB coordinates touches, clipped to the band;
 * returns 0 when it misses. */
static int box(const canvas *c, int32_t x0, int32_t y0, int32_t x1, int32_t y1,
               int *px0, int *py0, int *px1, int *py1)
{
    *px0 = clampi(x0 / SUB - 1, c->x0, c->x1 - 1);
    *px1 = clampi(x1 / SUB + 1, c->x0, c->x1 - 1);
    *py0 = clampi(y0 / SUB - 1, c->y0, c->y0 + c->lines - 1);
    *py1 = clampi(y1 / SUB + 1, c->y0, c->y0 + c->lines - 1);
    return x1 / SUB + 1 >= c->x0 && x0 / SUB - 1 < c->x1 && y1 / SUB + 1 >= c->y0 &&
           y0 / SUB - 1 < c->y0 + c->lines;
}

static rgb565 *pixel(const canvas *c, int x, int y)
{
    return &c->d.band[(y - c->y0) * (c->x1 - c->x0) + (x - c->x0)];
}

/* Ball materials: shading from a light up and to the left. */
enum { MAT_STEEL, MAT_WOOD };

static rgb565 ball_shade(int mat, int32_t dx, int32_t dy, int32_t d, int32_t r)
{
    /* distance from the highlight, a third of the radius up-left, in 0..256 */
    int32_t hx = dx + r / 3, hy = dy + r / 3;
    int t = clampi((int)(isqrt((int64_t)hx * hx + (int64_t)hy * hy) * 256 / (r + r / 3 + 1)), 0, 256);
    if (mat == MAT_STEEL) {
        int v = 250 - t * 190 / 256;
        return rgb(v, v, clampi(v + 12, 0, 255));
    }
    /* Wood: concentric rings of the end grain, darker towards the rim. */
    {
        int ring = (int)((d * 5 / (r + 1)) & 1) * 18;
        int k = 256 - t * 110 / 256;
        return rgb(clampi((222 - ring) * k / 256, 0, 255), clampi((160 - ring) * k / 256, 0, 255),
                   clampi((92 - ring / 2) * k / 256, 0, 255));
    }
}

static void disc(const canvas *c, spt p, int32_t r, int mat)
{
    int x0, y0, x1, y1, x, y;
    int32_t rim = r - SUB;   /* a dark outline one pixel wide */
    if (!box(c, p.x - r, p.y - r, p.x + r, p.y + r, &x0, &y0, &x1, &y1)) return;
    for (y = y0; y <= y1; y++) {
        int32_t dy = y * SUB + SUB_HALF - p.y;
        for (x = x0; x <= x1; x++) {
            int32_t dx = x * SUB + SUB_HALF - p.x;
            int64_t d2 = (int64_t)dx * dx + (int64_t)dy * dy;
            int32_t d;
            int a;
            if (d2 > (int64_t)(r + SUB_HALF) * (r + SUB_HALF)) continue;
            d = isqrt(d2);
            a = coverage(d, r);
            if (d > rim) blend(pixel(c, x, y), mat == MAT_STEEL ? rgb(40, 44, 52) : rgb(96, 58, 28), a);
            else blend(pixel(c, x, y), ball_shade(mat, dx, dy, d, r), 256);
            if (d > rim - SUB && d <= rim) blend(pixel(c, x, y), rgb(60, 40, 20), coverage(rim - d, SUB / 2) / 2);
        }
    }
}

/* A bar from a to b of half-width hw, antialiased; wooden bars get grain
 * along their length, plain ones are one colour. */
static void bar(const canvas *c, spt a, spt b, int32_t hw, int wood, rgb565 colour)
{
    int64_t ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
    int32_t len = isqrt(len2);
    int x0, y0, x1, y1, x, y;
    if (!box(c, (a.x < b.x ? a.x : b.x) - hw, (a.y < b.y ? a.y : b.y) - hw,
             (a.x > b.x ? a.x : b.x) + hw, (a.y > b.y ? a.y : b.y) + hw, &x0, &y0, &x1, &y1))
        return;
    for (y = y0; y <= y1; y++) {
        int64_t py = y * SUB + SUB_HALF - a.y;
        for (x = x0; x <= x1; x++) {
            int64_t px = x * SUB + SUB_HALF - a.x;
            int64_t dot = px * ex + py * ey, d2;
            int32_t d, across;
            int a8;
            if (len2 == 0 || dot <= 0) d2 = px * px + py * py;
            else if (dot >= len2) d2 = (px - ex) * (px - ex) + (py - ey) * (py - ey);
            else {
                int64_t cr = px * ey - py * ex; /* |cross| / len is the distance */
                d2 = (cr / len) * (cr / len);
            }
            if (d2 > (int64_t)(hw + SUB_HALF) * (hw + SUB_HALF)) continue;
            d = isqrt(d2);
            a8 = coverage(d, hw);
            if (!wood) { blend(pixel(c, x, y), colour, a8); continue; }
            across = len ? (int32_t)((px * ey - py * ex) / len) : 0;
            {
                int grain = ((across + hw) * 6 / (2 * hw + 1)) & 1;
                int edge = d > hw - SUB ? 60 : 0;
                blend(pixel(c, x, y), rgb(214 - grain * 22 - edge, 150 - grain * 18 - edge,
                                          84 - grain * 10 - edge / 2), a8);
            }
        }
    }
}

/* A coil spring from a to b: a zigzag of COILS turns, its width fixed, so a
 * stretched spring shows open coils and a squashed one tight coils. */
#define COILS 7
static void coil(const canvas *c, spt a, spt b, int32_t amp, int32_t hw)
{
    int64_t ex = b.x - a.x, ey = b.y - a.y;
    int32_t len = isqrt(ex * ex + ey * ey);
    spt prev = a;
    int k;
    if (len == 0) return;
    for (k = 1; k <= 2 * COILS; k++) {
        int32_t off = k == 2 * COILS ? 0 : (k & 1 ? amp : -amp);
        spt q = { (int32_t)(a.x + ex * k / (2 * COILS) - ey * off / len),
                  (int32_t)(a.y + ey * k / (2 * COILS) + ex * off / len) };
        bar(c, prev, q, hw, 0, rgb(34, 34, 38));
        prev = q;
    }
}

/* Sky, brighter towards the horizon, and a gently rolling green ground. */
static void background(const canvas *c)
{
    int x, y;
    int32_t top = c->oy, bottom = c->oy + (int32_t)(((int64_t)WORLD_H * SUB * c->s) >> 16);
    for (x = c->x0; x < c->x1; x++) {
        /* ground height in world units: 150 plus a slow wave */
        int64_t wx = (int64_t)(x * SUB - c->ox) * 65536 / (c->s * SUB);
        int32_t gh = 150 + (int32_t)((q16_sin((uint32_t)(wx * 96)) * 24) >> 16) +
                     (int32_t)((q16_sin((uint32_t)(wx * 41 + 9000)) * 14) >> 16);
        int32_t gy = (int32_t)(c->oy + (((int64_t)(WORLD_H - gh) * SUB * c->s) >> 16)) / SUB;
        for (y = c->y0; y < c->y0 + c->lines; y++) {
            rgb565 *p = pixel(c, x, y);
            if (y < gy) {
                int t = clampi((int)((int64_t)(y * SUB - top) * 256 / (gy * SUB - top + 1)), 0, 256);
                *p = rgb(80 + t * 110 / 256, 150 + t * 80 / 256, 225 + t * 25 / 256);
            } else {
                int t = clampi((int)((int64_t)(y - gy) * SUB * 256 / (bottom - gy * SUB + 1)), 0, 256);
                *p = rgb(120 - t * 60 / 256, 190 - t * 60 / 256, 40 - t * 20 / 256);
            }
        }
    }
}

static void body(const canvas *c, const sim_world *w, const sim_body *b)
{
    spt s[POOL_POINTS];
    int32_t r[POOL_POINTS];
    int i;
    for (i = 0; i < b->npoints; i++) {
        s[i] = to_screen(c, w->pt[b->first_point + i].pos);
        r[i] = to_px_len(c, w->pt[b->first_point + i].radius);
    }
    for (i = b->first_link; i < b->first_link + b->nlinks; i++) {
        const sim_link *l = &w->ln[i];
        spt pa = s[l->a - b->first_point], pb = s[l->b - b->first_point];
        int32_t rr = r[l->a - b->first_point];
        if (b->kind == BODY_SPRINGS) coil(c, pa, pb, rr * 2 / 3, SUB + SUB / 4);
        else if (l->restitution == STICK_RESTITUTION) bar(c, pa, pb, rr * 3 / 4, 1, 0);
        /* the ragdoll's stance springs are muscles: not drawn */
    }
    for (i = 0; i < b->npoints; i++) disc(c, s[i], r[i], b->kind == BODY_SPRINGS ? MAT_STEEL : MAT_WOOD);
    if (b->kind == BODY_RAGDOLL) {
        /* two eyes on the head, looking the way the neck leans */
        spt h = s[RD_HEAD];
        int32_t e = r[RD_HEAD] / 3;
        spt l = { h.x - e, h.y - e / 2 }, rr = { h.x + e, h.y - e / 2 };
        disc(c, l, e / 2, MAT_STEEL);
        disc(c, rr, e / 2, MAT_STEEL);
    }
}

static void text(const canvas *c, int x, int y, int k, const char *str, rgb565 colour)
{
    int col, row, i;
    for (; *str; str++, x += (FONT_W + 1) * k) {
        for (row = 0; row < FONT_H * k; row++) {
            int py = y + row;
            uint8_t bits;
            if (py < c->y0 || py >= c->y0 + c->lines) continue;
            bits = font_row(*str, row / k);
            for (col = 0; col < FONT_W * k; col++) {
                i = x + col;
                if (i >= c->x0 && i < c->x1 && (bits >> (FONT_W - 1 - col / k)) & 1u)
                    *pixel(c, i, py) = colour;
            }
        }
    }
}

/* Where the help overlay goes for these lines: its box, in pixels. */
static render_area overlay_box(const display *d, const char *const *lines, int n, int *k, int *lh)
{
    int longest = 0, i;
    render_area a;
    *k = d->height >= 480 ? 2 : 1;
    *lh = (FONT_H + 3) * *k;
    for (i = 0; i < n; i++) {
        int len = 0;
        while (lines[i][len]) len++;
        if (len > longest) longest = len;
    }
    a.w = (int16_t)(longest * (FONT_W + 1) * *k + 8 * *k);
    a.h = (int16_t)(n * *lh + 6 * *k);
    a.x = (int16_t)((d->width - a.w) / 2);
    a.y = (int16_t)((d->height - a.h) / 2);
    return a;
}

static void overlay(const canvas *c, const char *const *lines, int n)
{
    int k, lh, i, x, y;
    render_area a = overlay_box(&c->d, lines, n, &k, &lh);
    for (y = clampi(a.y, c->y0, c->y0 + c->lines); y < clampi(a.y + a.h, c->y0, c->y0 + c->lines); y++)
        for (x = clampi(a.x, c->x0, c->x1); x < clampi(a.x + a.w, c->x0, c->x1); x++)
            blend(pixel(c, x, y), rgb(16, 20, 40), 200);
    for (i = 0; i < n; i++)
        text(c, a.x + 4 * k, a.y + 4 * k + i * lh, k, lines[i], i == 0 ? rgb(255, 220, 120) : rgb(235, 235, 235));
}

void render_forget(render_memory *m) { m->width = 0; }

/* The world fitted to the display, its aspect kept, and centred. */
static void fit(canvas *c, const display *d)
{
    int64_t sx = ((int64_t)d->width << 16) / WORLD_W, sy = ((int64_t)d->height << 16) / WORLD_H;
    c->d = *d;
    c->s = sx < sy ? sx : sy;
    c->ox = (int32_t)(((int64_t)d->width * SUB - ((WORLD_W * SUB * c->s) >> 16)) / 2);
    c->oy = (int32_t)(((int64_t)d->height * SUB - ((WORLD_H * SUB * c->s) >> 16)) / 2);
}

vec2 render_world_at(const display *d, int px, int py)
{
    canvas c;
    int64_t x, y;
    fit(&c, d);
    /* to_screen backwards, from the pixel's centre: SUB on screen, then
     * Q16.16 units (2^16 / SUB = 2^12 per SUB of the world). */
    x = (((int64_t)px * SUB + SUB_HALF - c.ox) * ((int64_t)1 << 28)) / c.s;
    y = (int64_t)WORLD_H * 65536 - (((int64_t)py * SUB + SUB_HALF - c.oy) * ((int64_t)1 << 28)) / c.s;
    return v2(sc_from_q16(q16_sat(x)), sc_from_q16(q16_sat(y)));
}

/* Area a within the display (empty if it misses it). */
static render_area clip(const display *d, render_area a)
{
    int x0 = clampi(a.x, 0, d->width), y0 = clampi(a.y, 0, d->height);
    int x1 = clampi(a.x + a.w, 0, d->width), y1 = clampi(a.y + a.h, 0, d->height);
    render_area c = { (int16_t)x0, (int16_t)y0, (int16_t)(x1 > x0 ? x1 - x0 : 0), (int16_t)(y1 > y0 ? y1 - y0 : 0) };
    return c;
}

/* floor(a / SUB) for any sign. */
static int32_t floor_px(int32_t a) { return a >= 0 ? a / SUB : -((SUB - 1 - a) / SUB); }

/* The pixels body b can touch, from its points on screen (s, r): each
 * point's box widened by the body's largest ball (a bar or coil from a big
 * ball keeps the big ball's width up to the small one) and two pixels of
 * antialiasing, clipped to the display. */
static render_area body_box(const display *d, const spt *s, const int32_t *r, int n)
{
    int32_t x0 = INT32_MAX, y0 = INT32_MAX, x1 = INT32_MIN, y1 = INT32_MIN, big = 0;
    render_area a;
    int i;
    if (n == 0) x0 = y0 = x1 = y1 = 0;
    for (i = 0; i < n; i++) big = r[i] > big ? r[i] : big;
    for (i = 0; i < n; i++) {
        x0 = s[i].x < x0 ? s[i].x : x0;
        y0 = s[i].y < y0 ? s[i].y : y0;
        x1 = s[i].x > x1 ? s[i].x : x1;
        y1 = s[i].y > y1 ? s[i].y : y1;
    }
    x0 = clampi(floor_px(x0 - big) - 2, 0, d->width);
    y0 = clampi(floor_px(y0 - big) - 2, 0, d->height);
    x1 = clampi(floor_px(x1 + big) + 3, 0, d->width);
    y1 = clampi(floor_px(y1 + big) + 3, 0, d->height);
    a.x = (int16_t)x0;
    a.y = (int16_t)y0;
    a.w = (int16_t)(x1 > x0 ? x1 - x0 : 0);
    a.h = (int16_t)(y1 > y0 ? y1 - y0 : 0);
    return a;
}

static int touch(render_area a, render_area b)
{
    return a.x <= b.x + b.w && b.x <= a.x + a.w && a.y <= b.y + b.h && b.y <= a.y + a.h;
}

static render_area join(render_area a, render_area b)
{
    int x0 = a.x < b.x ? a.x : b.x, y0 = a.y < b.y ? a.y : b.y;
    int x1 = a.x + a.w > b.x + b.w ? a.x + a.w : b.x + b.w;
    int y1 = a.y + a.h > b.y + b.h ? a.y + a.h : b.y + b.h;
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

/* Draws area a of the frame, band by band of its width. */
static void draw_area(canvas *c, const sim_world *w, render_area a, const char *const *lines, int nlines)
{
    int b;
    c->x0 = a.x;
    c->x1 = a.x + a.w;
    for (c->y0 = a.y; c->y0 < a.y + a.h; c->y0 += c->d.band_lines) {
        c->lines = a.y + a.h - c->y0 < c->d.band_lines ? a.y + a.h - c->y0 : c->d.band_lines;
        background(c);
        for (b = 0; b < w->nbodies; b++) body(c, w, &w->body[b]);
        if (nlines > 0) overlay(c, lines, nlines);
        c->d.flush(c->x0, c->y0, a.w, c->lines);
    }
}

void render_frame(const sim_world *w, const display *d, const char *const *lines, int nlines, render_memory *m)
{
    canvas c;
    int b, i, k, lh, full;
    spt s[POOL_POINTS];
    int32_t r[POOL_POINTS];
    render_area box[POOL_BODIES], overlay = { 0, 0, 0, 0 };
    fit(&c, d);
    for (i = 0; i < w->npoints; i++) {
        s[i] = to_screen(&c, w->pt[i].pos);
        r[i] = to_px_len(&c, w->pt[i].radius);
    }
    for (b = 0; b < w->nbodies; b++)
        box[b] = body_box(d, s + w->body[b].first_point, r + w->body[b].first_point, w->body[b].npoints);
    if (nlines > 0) overlay = clip(d, overlay_box(d, lines, nlines, &k, &lh));

    /* Everything, unless this display showed these bodies last time: then
     * each body that moved (its old place and its new), and the overlay if
     * it came or went. */
    full = m->width != d->width || m->height != d->height || m->npoints != w->npoints ||
           m->nbodies != w->nbodies;
    m->nareas = 0;
    if (full) {
        render_area all = { 0, 0, (int16_t)d->width, (int16_t)d->height };
        invalidate(m, all);
    } else {
        for (b = 0; b < w->nbodies; b++) {
            const sim_body *body = &w->body[b];
            int moved = 0;
            for (i = body->first_point; i < body->first_point + body->npoints; i++)
                moved |= s[i].x != m->sx[i] || s[i].y != m->sy[i] || r[i] != m->sr[i];
            if (!moved) continue;
            invalidate(m, m->box[b]);
            invalidate(m, box[b]);
        }
        if (m->help != (nlines > 0)) invalidate(m, nlines > 0 ? overlay : m->overlay);
    }
    m->pixels = 0;
    for (i = 0; i < m->nareas; i++) {
        draw_area(&c, w, m->area[i], lines, nlines);
        m->pixels += (uint32_t)m->area[i].w * (uint32_t)m->area[i].h;
    }
    /* What this frame showed, for the next. */
    m->width = (int16_t)d->width;
    m->height = (int16_t)d->height;
    m->npoints = w->npoints;
    m->nbodies = w->nbodies;
    for (i = 0; i < w->npoints; i++) {
        m->sx[i] = s[i].x;
        m->sy[i] = s[i].y;
        m->sr[i] = r[i];
    }
    for (b = 0; b < w->nbodies; b++) m->box[b] = box[b];
    m->help = nlines > 0;
    m->overlay = overlay;
}
