/* render.c: the drawing's entry points. Once a frame the world becomes
 * screen-space shapes (shapes.c); the rectangles that changed since the
 * last frame are then drawn from them band by band, each shape by its own
 * room (balls.c, bars.c, wood.c, coils.c, background.c, overlay.c). */
#include "draw.h"
#include "background.h"
#include "../config.h"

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

/* The world fitted to a width x height display, its aspect kept, and
 * centred: pixels per unit (Q16.16) and the world's top-left (SUB). */
typedef struct { int64_t s; int32_t ox, oy; } fitting;

static fitting fit_of(int width, int height)
{
    int64_t sx = ((int64_t)width << 16) / WORLD_W, sy = ((int64_t)height << 16) / WORLD_H;
    fitting v;
    v.s = sx < sy ? sx : sy;
    v.ox = (int32_t)(((int64_t)width * SUB - ((WORLD_W * SUB * v.s) >> 16)) / 2);
    v.oy = (int32_t)(((int64_t)height * SUB - ((WORLD_H * SUB * v.s) >> 16)) / 2);
    return v;
}

static void fit(frame *f, int width, int height)
{
    fitting v = fit_of(width, height);
    f->width = width;
    f->height = height;
    f->s = v.s;
    f->ox = v.ox;
    f->oy = v.oy;
}

/* Draws the frame's scene into the clip rectangle t: the background and
 * its first n shapes (none where the clip holds none). */
static void draw_clip(const frame *f, const target *t, int n)
{
    int i;
    if (t->x0 >= t->x1 || t->y0 >= t->y1) return;
    draw_background(f, t);
    for (i = 0; i < n; i++) {
        const shape *sh = &f->shapes[i];
        if (!clip_box(t, sh)) continue;
        if (sh->kind == SHAPE_DISC) draw_ball(f, t, sh);
        else if (sh->kind == SHAPE_BAR && sh->s.b.wout >= 0) draw_wood(f, t, sh);
        else if (sh->kind == SHAPE_BAR) draw_bar(t, &sh->s.b, sh->x0, sh->y0, sh->x1, sh->y1);
        else draw_coil(f, t, sh);
    }
    if (f->nlines > 0) draw_overlay(f, t);
}

/* ------------------------------------------------------- what changed -- */

void render_init(render_memory *m)
{
#if RENDER_SPRITE_STORE
    int i;
    for (i = 0; i < RENDER_SPRITES; i++) {
        render_sprite s = { -1, 0, 0, RENDER_SPRITE_SMALL, 0, 0 };
        if (i == RENDER_SPRITES - 1) s.side = RENDER_SPRITE_BIG;
        s.row0 = (uint8_t)(i * RENDER_SPRITE_SMALL);
        s.px0 = (uint16_t)(i * RENDER_SPRITE_SMALL * RENDER_SPRITE_SMALL);
        m->sprite[i] = s;
    }
#endif
    render_forget(m);
}

void render_forget(render_memory *m) { m->width = 0; }

vec2 render_world_at(const display *d, int px, int py)
{
    fitting f = fit_of(d->width, d->height);
    int64_t x, y;
    /* to_screen backwards, from the pixel's centre: SUB on screen, then
     * Q16.16 units (2^16 / SUB = 2^12 per SUB of the world). */
    x = (((int64_t)px * SUB + SUB_HALF - f.ox) * ((int64_t)1 << 28)) / f.s;
    y = (int64_t)WORLD_H * 65536 - (((int64_t)py * SUB + SUB_HALF - f.oy) * ((int64_t)1 << 28)) / f.s;
    return v2(sc_from_q16(q16_sat(x)), sc_from_q16(q16_sat(y)));
}

/* The area from (x0, y0) up to (x1, y1), empty if x1 <= x0 or y1 <= y0. */
static render_area clip_area_of(int32_t x0, int32_t y0, int32_t x1, int32_t y1)
{
    render_area a = { (int16_t)x0, (int16_t)y0, (int16_t)(x1 > x0 ? x1 - x0 : 0), (int16_t)(y1 > y0 ? y1 - y0 : 0) };
    return a;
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

static int32_t pixels_of(render_area a) { return (int32_t)a.w * a.h; }

static render_area join(render_area a, render_area b)
{
    int x0 = mini(a.x, b.x), y0 = mini(a.y, b.y);
    int x1 = maxi(a.x + a.w, b.x + b.w), y1 = maxi(a.y + a.h, b.y + b.h);
    render_area j = { (int16_t)x0, (int16_t)y0, (int16_t)(x1 - x0), (int16_t)(y1 - y0) };
    return j;
}

/* How many pixels joining a and b adds to the pixels they cover; *over:
 * whether they overlap. */
static inline Q16_INLINE int32_t join_cost(render_area a, render_area b, int *over)
{
    int32_t ax1 = a.x + a.w, ay1 = a.y + a.h, bx1 = b.x + b.w, by1 = b.y + b.h;
    int32_t mw = mini(ax1, bx1) - maxi(a.x, b.x), mh = mini(ay1, by1) - maxi(a.y, b.y);
    int32_t c = (maxi(ax1, bx1) - mini(a.x, b.x)) * (maxi(ay1, by1) - mini(a.y, b.y)) - pixels_of(a) - pixels_of(b);
    *over = mw > 0 && mh > 0;
    return *over ? c + mw * mh : c;
}

/* Whether a lies within b. */
static inline Q16_INLINE int inside(render_area a, render_area b)
{
    return a.x >= b.x && a.y >= b.y && a.x + a.w <= b.x + b.w && a.y + a.h <= b.y + b.h;
}

/* The pieces of a outside b (which overlaps it), at most four, onto the
 * pending stack: the rows above b and below, and beside it left and right. */
static int cut_out(render_area *pend, int np, render_area a, render_area b)
{
    int y0 = maxi(a.y, b.y), y1 = mini(a.y + a.h, b.y + b.h);
    pend[np++] = clip_area_of(a.x, a.y, a.x + a.w, y0);
    pend[np++] = clip_area_of(a.x, y1, a.x + a.w, a.y + a.h);
    pend[np++] = clip_area_of(a.x, y0, b.x, y1);
    pend[np++] = clip_area_of(b.x + b.w, y0, a.x + a.w, y1);
    return np;
}

/* The pieces still to be added at most, and the cuts made at most for one
 * area added, after which what overlaps is joined: a join leaves one area
 * less in the list, so the adding ends. */
#define PENDING 12
#define CUTS 4

/* Adds area a to the list of n (at most cap): joined with the area whose
 * join adds the fewest pixels, as long as that is at most RENDER_AREA_COST
 * or the list is full, else less what other areas already cover, so that
 * no pixel is flushed twice; an empty area adds nothing. */
static void add_area(render_area *list, uint8_t *n, int cap, render_area a)
{
    render_area pend[PENDING];
    int np = 0, cuts = 0;
    pend[np++] = a;
    while (np > 0) {
        int i, best = -1, over = -1;
        int32_t cost = INT32_MAX;
        a = pend[--np];
        if (a.w <= 0 || a.h <= 0) continue;
        for (i = 0; i < *n; i++) {
            int o;
            int32_t c = join_cost(list[i], a, &o);
            if (o && inside(a, list[i])) break;
            if (c < cost) {
                cost = c;
                best = i;
            }
            if (over < 0 && o) over = i;
        }
        if (i < *n) continue; /* covered already */
        if (best >= 0 && (cost <= RENDER_AREA_COST || *n == cap || (over >= 0 && (np + 4 > PENDING || cuts++ >= CUTS)))) {
            pend[np++] = join(list[best], a);
            list[best] = list[--*n];
        } else if (over >= 0) {
            np = cut_out(pend, np, a, list[over]);
        } else {
            list[(*n)++] = a;
        }
    }
}

/* Area a less the areas in the list, added to it in pieces (a whole
 * frame: the shapes' areas first, then the rest of the display around
 * them, so that a narrow area's bands hold more of its rows and its
 * shapes are set up again less often); where the pieces would be too
 * many, the list is a alone. Returns the index of the first piece. */
static Q16_NOINLINE int add_around(render_memory *m, render_area a)
{
    render_area pend[PENDING], all = a;
    int np = 0, n = m->nareas;
    pend[np++] = a;
    while (np > 0) {
        int i, over = 0;
        a = pend[--np];
        if (a.w <= 0 || a.h <= 0) continue;
        for (i = 0; i < n && !over; i++) join_cost(a, m->area[i], &over);
        if (!over && m->nareas < RENDER_AREAS) {
            m->area[m->nareas++] = a;
        } else if (over && np + 4 <= PENDING) {
            np = cut_out(pend, np, a, m->area[i - 1]);
        } else {
            m->area[0] = all;
            m->nareas = 1;
            return 1;
        }
    }
    return n;
}

/* The pixels shape sh may touch (its box is inclusive). */
static render_area shape_area(const display *d, const shape *sh)
{
    return clip_area(d, sh->x0, sh->y0, sh->x1 + 1, sh->y1 + 1);
}

/* Adds box to the run of boxes being joined, or, where the join would add
 * more than RENDER_AREA_COST pixels, the run to the list and starts
 * another with box: a body's shapes come one after another along it, so
 * most boxes join the run at the cost of one test. */
static void add_to_run(render_memory *m, render_area *run, render_area box)
{
    int over;
    if (run->w > 0 && join_cost(*run, box, &over) <= RENDER_AREA_COST) {
        *run = join(*run, box);
        return;
    }
    add_area(m->area, &m->nareas, RENDER_AREAS, *run);
    *run = box;
}

/* Where each shape that moved (one of its points did, or it is new or
 * gone) was and is now, added to the areas. A shape none of whose points
 * moved is the same shape as the last frame's at its index, and so are
 * its pixels, unless one that moved covers them. Each such shape's two
 * boxes, joined, are written over the last frame's boxes from the first
 * on (none of which is read again: all are written anew once the frame
 * is drawn), for narrowing the bands (band_span). Returns how many. */
static int add_moved(const frame *f, const display *d, const uint8_t *moved, render_memory *m)
{
    int i, k = 0, n = maxi(f->nshapes, m->nshapes);
    render_area run = { 0, 0, 0, 0 };
    for (i = 0; i < n; i++) {
        const shape *sh = &f->shapes[i];
        render_area was, is;
        if (i < f->nshapes && i < m->nshapes && !moved[sh->pa] && !moved[sh->pb]) continue;
        is = i < f->nshapes ? shape_area(d, sh) : m->box[i];
        was = i < m->nshapes ? m->box[i] : is;
        add_to_run(m, &run, was);
        add_to_run(m, &run, is);
        m->box[k++] = was.w <= 0 || was.h <= 0 ? is : is.w <= 0 || is.h <= 0 ? was : join(was, is);
    }
    add_area(m->area, &m->nareas, RENDER_AREAS, run);
    return k;
}

/* The band to draw into next, the other one of two, once no transfer
 * reads it any more. */
static rgb565 *next_band(const display *d, const rgb565 *last)
{
    rgb565 *b = d->band2 && last == d->band ? d->band2 : d->band;
    if (d->band_busy)
        while (d->band_busy(b)) {}
    return b;
}

/* What changed this frame, for narrowing a band to it: a box for each
 * shape that moved, where it was and is joined; none (n < 0) when
 * everything is drawn (a whole frame, the overlay come or gone). */
typedef struct {
    const frame *f;
    render_area *box;
    int n;
} changes;

/* The boxes of c that reach into area a, moved to the front: how many. */
static int boxes_in(const changes *c, render_area a)
{
    int i, k = 0;
    for (i = 0; i < c->n; i++) {
        render_area b = c->box[i];
        if (b.w > 0 && b.x < a.x + a.w && b.x + b.w > a.x && b.y < a.y + a.h && b.y + b.h > a.y) {
            c->box[i] = c->box[k];
            c->box[k++] = b;
        }
    }
    return k;
}

/* The columns x0 .. x1 - 1 of area a that rows y0 .. y1 - 1 of it change
 * in: where the n boxes from b reach into those rows; empty (x1 <= x0)
 * where none does. */
static void band_span(const render_area *b, int n, render_area a, int y0, int y1, int *x0, int *x1)
{
    const render_area *end = b + n;
    int lo = a.x + a.w, hi = a.x;
    for (; b != end; b++)
        if (b->y < y1 && b->y + b->h > y0) {
            lo = mini(lo, b->x);
            hi = maxi(hi, b->x + b->w);
        }
    *x0 = maxi(lo, a.x);
    *x1 = mini(hi, a.x + a.w);
}

/* Draws area a of the frame into the bands: RENDER_SPAN_ROWS rows at a
 * time (from the area's top), narrowed to the columns that changed in
 * those rows, as many of them a band as it holds at that width; flushes
 * each band, adding the pixels flushed to *pixels. What is flushed is the
 * same whatever the bands' size: only how it is cut into bands differs.
 * bare: the area holds no shape (a whole frame's rest around them), so
 * none is tried. last: the band flushed last, returned for the next area. */
static rgb565 *draw_area(const changes *c, const display *d, render_area a, int bare, rgb565 *last, uint32_t *pixels)
{
    target t;
    int band_px = d->band_lines * d->width, nb = c->n >= 0 ? boxes_in(c, a) : -1, gy, x0 = a.x, x1 = a.x + a.w;
    int n = bare ? 0 : c->f->nshapes;
    for (gy = a.y; gy < a.y + a.h; gy += RENDER_SPAN_ROWS) {
        int gy1 = mini(gy + RENDER_SPAN_ROWS, a.y + a.h), fit, rows;
        if (nb >= 0) band_span(c->box, nb, a, gy, gy1, &x0, &x1);
        if (x1 <= x0) continue;
        fit = band_px / (x1 - x0);
        t.x0 = x0;
        t.x1 = x1;
        t.stride = x1 - x0;
        t.bx = x0;
        for (t.y0 = gy; t.y0 < gy1; t.y0 += rows) {
            rows = mini(fit, gy1 - t.y0);
            t.y1 = t.y0 + rows;
            t.buf = last = next_band(d, last);
            t.by = t.y0;
            draw_clip(c->f, &t, n);
            d->flush(x0, t.y0, t.stride, rows, t.buf);
            *pixels += (uint32_t)(t.stride * rows);
        }
    }
    return last;
}

void render_frame(const sim_world *w, const display *d, const char *const *lines, int nlines, render_memory *m)
{
    frame f;
    render_area overlay;
    changes c;
    uint8_t moved[POOL_POINTS];
    rgb565 *band = 0;
    int i, any = 0, bare = RENDER_AREAS; /* the areas from this one on hold no shape */
    int full = m->width != d->width || m->height != d->height || m->npoints != w->npoints ||
               m->nbodies != w->nbodies;
    fit(&f, d->width, d->height);
    /* Which balls moved on screen since the last frame drawn. */
    for (i = 0; i < w->npoints; i++) {
        spt s = to_screen(&f, w->pt[i].pos);
        int32_t r = to_px_len(&f, w->pt[i].radius);
        moved[i] = s.x != m->sx[i] || s.y != m->sy[i] || r != m->sr[i];
        any |= moved[i];
        m->sx[i] = s.x;
        m->sy[i] = s.y;
        m->sr[i] = r;
    }
    m->nareas = 0;
    m->pixels = 0;
    /* A scene at rest costs this much and no more. */
    if (!full && !any && m->help == (nlines > 0)) return;
    frame_begin(&f, w, lines, nlines, m, full);
    overlay = nlines > 0 ? clip_area(d, f.bx0, f.by0, f.bx0 + f.bw, f.by0 + f.bh) : clip_area(d, 0, 0, 0, 0);
    c.f = &f;
    c.box = m->box;
    c.n = -1;
    if (full) {
        render_area run = { 0, 0, 0, 0 };
        for (i = 0; i < f.nshapes; i++) add_to_run(m, &run, shape_area(d, &f.shapes[i]));
        add_area(m->area, &m->nareas, RENDER_AREAS, run);
        bare = add_around(m, clip_area(d, 0, 0, d->width, d->height));
    } else {
        c.n = add_moved(&f, d, moved, m);
        /* The overlay too where it came or went, its area drawn whole, as
         * a new frame is. */
        if (m->help != (nlines > 0)) {
            add_area(m->area, &m->nareas, RENDER_AREAS, nlines > 0 ? overlay : m->overlay);
            c.n = -1;
        }
    }
    for (i = 0; i < m->nareas; i++) band = draw_area(&c, d, m->area[i], i >= bare, band, &m->pixels);
    /* What this frame showed, for the next. */
    m->width = (int16_t)d->width;
    m->height = (int16_t)d->height;
    m->npoints = w->npoints;
    m->nbodies = w->nbodies;
    m->nshapes = (uint8_t)f.nshapes;
    for (i = 0; i < f.nshapes; i++) m->box[i] = shape_area(d, &f.shapes[i]);
    m->help = nlines > 0;
    m->overlay = overlay;
}
