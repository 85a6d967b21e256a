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

/* Draws the frame's scene into the clip rectangle t. */
static void draw_clip(const frame *f, const target *t)
{
    int i;
    if (t->x0 >= t->x1 || t->y0 >= t->y1) return;
    draw_background(f, t);
    for (i = 0; i < f->nshapes; i++) {
        const shape *sh = &f->shapes[i];
        if (!clip_box(t, sh)) continue;
        if (sh->kind == SHAPE_DISC) draw_ball(f, t, sh);
        else if (sh->kind == SHAPE_BAR && sh->s.b.wout >= 0) draw_wood(t, &sh->s.b, sh->x0, sh->y0, sh->x1, sh->y1);
        else if (sh->kind == SHAPE_BAR) draw_bar(t, &sh->s.b, sh->x0, sh->y0, sh->x1, sh->y1);
        else draw_coil(f, t, sh);
    }
    if (f->nlines > 0) draw_overlay(f, t);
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
