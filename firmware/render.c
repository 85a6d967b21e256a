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
    hal_display_info d;
    int y0, lines;            /* the band being drawn */
    int64_t s;                /* Q16.16 pixels per world unit */
    int32_t ox, oy;           /* offset of the world's top-left, in SUB */
} canvas;

static hal_pixel rgb(int r, int g, int b)
{
    return (hal_pixel)(((r >> 3) << 11) | ((g >> 2) << 5) | (b >> 3));
}

/* Blend colour c over the pixel with coverage a in 0..256. */
static void blend(hal_pixel *px, hal_pixel c, int a)
{
    int r0 = *px >> 11, g0 = (*px >> 5) & 63, b0 = *px & 31;
    int r1 = c >> 11, g1 = (c >> 5) & 63, b1 = c & 31;
    if (a >= 256) { *px = c; return; }
    *px = (hal_pixel)((((r0 * (256 - a) + r1 * a) >> 8) << 11) |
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
    *px0 = clampi(x0 / SUB - 1, 0, c->d.width - 1);
    *px1 = clampi(x1 / SUB + 1, 0, c->d.width - 1);
    *py0 = clampi(y0 / SUB - 1, c->y0, c->y0 + c->lines - 1);
    *py1 = clampi(y1 / SUB + 1, c->y0, c->y0 + c->lines - 1);
    return x1 >= 0 && x0 / SUB <= c->d.width && y1 / SUB >= c->y0 &&
           y0 / SUB <= c->y0 + c->lines;
}

static hal_pixel *pixel(const canvas *c, int x, int y)
{
    return &c->d.band[(y - c->y0) * c->d.width + x];
}

/* Ball materials: shading from a light up and to the left. */
enum { MAT_STEEL, MAT_WOOD };

static hal_pixel ball_shade(int mat, int32_t dx, int32_t dy, int32_t d, int32_t r)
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
static void bar(const canvas *c, spt a, spt b, int32_t hw, int wood, hal_pixel colour)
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
    for (x = 0; x < c->d.width; x++) {
        /* ground height in world units: 150 plus a slow wave */
        int64_t wx = (int64_t)(x * SUB - c->ox) * 65536 / (c->s * SUB);
        int32_t gh = 150 + (int32_t)((q16_sin((uint32_t)(wx * 96)) * 24) >> 16) +
                     (int32_t)((q16_sin((uint32_t)(wx * 41 + 9000)) * 14) >> 16);
        int32_t gy = (int32_t)(c->oy + (((int64_t)(WORLD_H - gh) * SUB * c->s) >> 16)) / SUB;
        for (y = c->y0; y < c->y0 + c->lines; y++) {
            hal_pixel *p = pixel(c, x, y);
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

static void text(const canvas *c, int x, int y, int k, const char *str, hal_pixel colour)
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
                if (i >= 0 && i < c->d.width && (bits >> (FONT_W - 1 - col / k)) & 1u)
                    *pixel(c, i, py) = colour;
            }
        }
    }
}

static void overlay(const canvas *c, const char *const *lines, int n)
{
    int k = c->d.height >= 480 ? 2 : 1;
    int lh = (FONT_H + 3) * k, longest = 0, i, x, y;
    int w, h, x0, y0;
    for (i = 0; i < n; i++) {
        int len = 0;
        while (lines[i][len]) len++;
        if (len > longest) longest = len;
    }
    w = longest * (FONT_W + 1) * k + 8 * k;
    h = n * lh + 6 * k;
    x0 = (c->d.width - w) / 2;
    y0 = (c->d.height - h) / 2;
    for (y = clampi(y0, c->y0, c->y0 + c->lines); y < clampi(y0 + h, c->y0, c->y0 + c->lines); y++)
        for (x = clampi(x0, 0, c->d.width); x < clampi(x0 + w, 0, c->d.width); x++)
            blend(pixel(c, x, y), rgb(16, 20, 40), 200);
    for (i = 0; i < n; i++)
        text(c, x0 + 4 * k, y0 + 4 * k + i * lh, k, lines[i], i == 0 ? rgb(255, 220, 120) : rgb(235, 235, 235));
}

void render_frame(const sim_world *w, const hal_display_info *d, const char *const *lines, int nlines)
{
    canvas c;
    int64_t sx, sy;
    int b;
    c.d = *d;
    sx = ((int64_t)c.d.width << 16) / WORLD_W;
    sy = ((int64_t)c.d.height << 16) / WORLD_H;
    c.s = sx < sy ? sx : sy;
    c.ox = (int32_t)(((int64_t)c.d.width * SUB - ((WORLD_W * SUB * c.s) >> 16)) / 2);
    c.oy = (int32_t)(((int64_t)c.d.height * SUB - ((WORLD_H * SUB * c.s) >> 16)) / 2);
    for (c.y0 = 0; c.y0 < c.d.height; c.y0 += c.d.band_lines) {
        c.lines = c.d.height - c.y0 < c.d.band_lines ? c.d.height - c.y0 : c.d.band_lines;
        background(&c);
        for (b = 0; b < w->nbodies; b++) body(&c, w, &w->body[b]);
        if (nlines > 0) overlay(&c, lines, nlines);
        c.d.flush(c.y0, c.lines);
    }
}
