/* shapes.c: the frame's shapes taken from the world: for each body its
 * balls, its sticks (an end under an opaque ball cut off) or springs, and
 * Woody's eyes; and what the background and the overlay need. */
#include "draw.h"
#include "../config.h"
#include "../woody_points.h"
#include "../q16.h"

/* disc_cover2 of a ball, the last one's taken over for the same radius */
static int32_t cover2_of(frame *f, int32_t r, int32_t lin)
{
    if (f->cover_r != r) {
        f->cover_r = r;
        f->cover2 = disc_cover2(r, lin);
    }
    return f->cover2;
}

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
static inline Q16_INLINE void add_bar(frame *f, spt a, spt b, int32_t hw, rgb565 colour, int hide_a, int hide_b,
                                      int32_t cover2)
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
    if (steep(sh, br->ux, br->uy)) {
        int32_t per = (INT32_C(1) << 24) / absi(br->uy);
        br->slope = br->ux * 1024 / br->uy;
        br->halfw = ((hw + SUB_HALF) * per >> 12) + 4 + (sh->y1 - sh->y0) / 64;
        if (!colour && hw >= SUB) wood_prepare(br, (uint32_t)per);
    }
    f->nshapes++;
}

void frame_add_bar(frame *f, spt a, spt b, int32_t hw, rgb565 colour, int hide_a, int hide_b, int32_t cover2)
{
    add_bar(f, a, b, hw, colour, hide_a, hide_b, cover2);
}

/* Each link drawn and each ball has its place in the frame's shapes, drawn
 * or not, so that a shape keeps its index from frame to frame while the
 * world keeps its links; pa, pb: the points it is drawn from, by which
 * render.c tells whether it moved. */
static void place(frame *f, int at, int pa, int pb)
{
    shape *sh = &f->shapes[at];
    if (f->nshapes == at) {
        sh->kind = SHAPE_NONE;
        sh->x0 = sh->y0 = INT32_MAX;
        sh->x1 = sh->y1 = INT32_MIN;
        f->nshapes++;
    }
    sh->pa = (uint8_t)pa;
    sh->pb = (uint8_t)pb;
}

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
        lin[i] = i > 0 && r[i] == r[i - 1] ? lin[i - 1] : rim_lin(r[i]);
    }
    for (i = b->first_link; i < b->first_link + b->nlinks; i++) {
        const sim_link *l = &w->ln[i];
        spt pa = s[l->a - b->first_point], pb = s[l->b - b->first_point];
        int32_t rr = r[l->a - b->first_point];
        int at = f->nshapes;
        if (at >= SHAPES_MAX) {
            f->short_of_room = 1; /* a world larger than the scenes' */
            return;
        }
        if (b->kind == BODY_SPRINGS)
            frame_add_coil(f, &s[l->a - b->first_point], &s[l->b - b->first_point], rr * 2 / 3, f->coil_hw);
        else if (l->kind == LINK_STICK) {
            int ia = l->a - b->first_point, ib = l->b - b->first_point;
            /* the reach of the stick's end, and 1/16 pixel for the rounding
             * of its unit vector, which can only shorten distances */
            int32_t reach = rr * 3 / 4 + SUB_HALF + 1;
            int hide_a = disc_covers(r[ia], lin[ia], reach), hide_b = disc_covers(r[ib], lin[ib], reach);
            int32_t cover2 = hide_a ? cover2_of(f, r[ia], lin[ia]) : 0;
            if (hide_b) cover2 = hide_a ? mini(cover2, cover2_of(f, r[ib], lin[ib])) : cover2_of(f, r[ib], lin[ib]);
            add_bar(f, pa, pb, rr * 3 / 4, 0, hide_a, hide_b, cover2);
            /* an end its ball does not hide, under a ball drawn from a
             * sprite, leaves out what that paints over (bar_ends_of) */
            if (RENDER_SPRITE_STORE && f->nshapes > at && f->shapes[at].s.b.wout == 0 &&
                ((!hide_a && sprite_kept(r[ia])) || (!hide_b && sprite_kept(r[ib]))))
                f->shapes[at].s.b.wout = 1;
        } else {
            continue; /* the ragdoll's stance springs are muscles: not drawn */
        }
        place(f, at, l->a, l->b);
    }
    for (i = 0; i < b->npoints; i++) {
        int at = f->nshapes;
        if (at >= SHAPES_MAX) {
            f->short_of_room = 1;
            return;
        }
        add_disc(f, s[i], r[i], b->kind == BODY_SPRINGS ? MAT_STEEL : MAT_WOOD);
        place(f, at, b->first_point + i, b->first_point + i);
    }
    if (b->kind == BODY_RAGDOLL && b->npoints > RD_HEAD && f->nshapes + 2 <= SHAPES_MAX) {
        /* two eyes on the head, looking the way the neck leans, on the
         * head as it is drawn */
        spt h = sprite_kept(r[RD_HEAD]) ? sprite_at(s[RD_HEAD]) : s[RD_HEAD];
        int32_t e = r[RD_HEAD] / 3;
        spt le = { h.x - e, h.y - e / 2 }, re = { h.x + e, h.y - e / 2 };
        int at = f->nshapes;
        add_disc(f, le, e / 2, MAT_STEEL);
        place(f, at, b->first_point + RD_HEAD, b->first_point + RD_HEAD);
        add_disc(f, re, e / 2, MAT_STEEL);
        place(f, at + 1, b->first_point + RD_HEAD, b->first_point + RD_HEAD);
    }
}

/* knots: whether m's knots are to be worked out (the display's size, or
 * everything, is new); else they are the last frame's, for this size. */
void frame_begin(frame *f, const sim_world *w, const char *const *lines, int nlines, render_memory *m, int knots)
{
    int b;
    coil_wire(f);
    background_begin(f, m, knots);
    f->nshapes = 0;
    f->cover_r = -1;
    f->cut_hw = -1;
    f->short_of_room = 0;
    for (b = 0; b < w->nbodies; b++) add_body(f, w, &w->body[b], m);
    f->kept = m;
    overlay_layout(f, lines, nlines);
}
