/* shapes.c: the frame's shapes taken from the world: for each body its
 * balls, its sticks (an end under an opaque ball cut off) or springs, and
 * Woody's eyes; and what the background and the overlay need. */
#include "draw.h"
#include "../config.h"
#include "../woody_points.h"

/* disc_cover2 of a ball, the last one's taken over for the same radius */
static int32_t cover2_of(frame *f, int32_t r, int32_t lin)
{
    if (f->cover_r != r) {
        f->cover_r = r;
        f->cover2 = disc_cover2(r, lin);
    }
    return f->cover2;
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
    for (b = 0; b < w->nbodies; b++) {
        f->body_shapes[b] = f->nshapes;
        add_body(f, w, &w->body[b], m);
    }
    f->body_shapes[w->nbodies] = f->nshapes;
    f->kept = m;
    overlay_layout(f, lines, nlines);
}
