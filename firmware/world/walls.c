/* walls.c: the window's edges: a ball's bounce off them after the Verlet
 * move, and a link update that meets them (the window as a wall of
 * infinite mass). */
#include "internal.h"

/* A point's coordinate on an axis (0: x, 1: y), to write each edge's
 * bounce once for both axes. */
static scalar *coord(vec2 *v, int axis) { return axis ? &v->y : &v->x; }

/* Bounce p's coordinate on `axis` off the edge at `edge` (lo: the point
 * must stay at or above it; otherwise at or below). Time of impact, as the
 * original does: put the point where its path met the edge, and reflect
 * the motion by reflecting the old position. Returns the impact speed, 0 if
 * none. */
static scalar bounce(sim_point *p, int axis, scalar edge, int lo, scalar slow)
{
    scalar *pos = coord(&p->pos, axis), *old = coord(&p->old, axis);
    scalar *opos = coord(&p->pos, !axis), *oold = coord(&p->old, !axis);
    scalar v = sc_sub(*pos, *old);
    scalar ov = sc_sub(*opos, *oold);
    int crossed = lo ? *pos < edge : *pos > edge;
    if (!crossed) return 0;
    /* Fraction of the step taken before touching; a point that started
     * beyond the edge (pushed there by relaxation) is taken as touching now. */
    if (lo ? *old >= edge : *old <= edge) {
        scalar t = sc_div_frac(sc_sub(*old, edge), sc_sub(*old, *pos));
        *opos = sc_add(*oold, sc_mul(ov, t));
    }
    *pos = edge;
    *oold = sc_sub(*opos, ov);   /* the other axis keeps its motion */
    /* Reflected: edge - (-v). Slower than `slow` (a resting ball sinking by
     * one frame's gravity), the impact is inelastic instead, as in most
     * engines: reflecting it would make a resting ball hop forever by a
     * hair, and the relaxation turn the hops into creep. */
    *old = sc_sub(v, slow) < 0 && sc_add(v, slow) > 0 ? edge : sc_add(edge, v);
    return v < 0 ? sc_neg(v) : v;
}

scalar collide_walls(sim_point *p, scalar slow)
{
    scalar r = p->radius;
    scalar hx, hy;
    if (sc_between(p->pos.x, r, sc_sub_in(SC_INT(WORLD_W), r)) &&
        sc_between(p->pos.y, r, sc_sub_in(SC_INT(WORLD_H), r)))
        return 0; /* the common case: nothing crossed */
    hy = bounce(p, 1, r, 1, slow);
    hy = sc_max(hy, bounce(p, 1, sc_sub(SC_INT(WORLD_H), r), 0, slow));
    hx = bounce(p, 0, r, 1, slow);
    hx = sc_max(hx, bounce(p, 0, sc_sub(SC_INT(WORLD_W), r), 0, slow));
    return sc_max(hx, hy);
}

/* correct_at_edges across one axis: ends a and b, each held to its
 * [lo, hi]; what a could not move, b moves instead. */
static inline Q16_INLINE void edge_axis(scalar *a, scalar *b, scalar lo0, scalar hi0, scalar lo1, scalar hi1)
{
    scalar kept = sc_sub_in(sc_clamp(*a, lo0, hi0), *a), nb = sc_add_in(*b, kept), cb = sc_clamp(nb, lo1, hi1);
    *b = cb;
    *a = sc_clamp(sc_add_in(sc_add_in(*a, kept), sc_sub_in(cb, nb)), lo0, hi0);
}

/* A link update near the edges, after the plain one put p0 and p1 where
 * the correction takes them. The window is a wall of infinite mass: what
 * an end could not move into it, the other end moves instead, so a body
 * pressed against an edge still gets its full correction (and every ball
 * stays inside). With both ends inside, this changes nothing. Sums of
 * coordinates and corrections stay far inside the scalar's range. */
static Q16_NOINLINE void correct_at_edges_now(sim_point *p0, sim_point *p1)
{
    scalar r0 = p0->radius, r1 = p1->radius;
    scalar x0 = sc_sub_in(SC_INT(WORLD_W), r0), x1 = sc_sub_in(SC_INT(WORLD_W), r1);
    scalar y0 = sc_sub_in(SC_INT(WORLD_H), r0), y1 = sc_sub_in(SC_INT(WORLD_H), r1);
    /* Each axis on its own, and not at all where both ends are inside
     * across it. */
    if (!sc_between(p0->pos.x, r0, x0) || !sc_between(p1->pos.x, r1, x1))
        edge_axis(&p0->pos.x, &p1->pos.x, r0, x0, r1, x1);
    if (!sc_between(p0->pos.y, r0, y0) || !sc_between(p1->pos.y, r1, y1))
        edge_axis(&p0->pos.y, &p1->pos.y, r0, y0, r1, y1);
}

/* Near an edge by the inner box (shrunk by the widest ball) is mostly no
 * more than a body lying on the floor, both ends inside: that is tested
 * first, in a function small enough to save few registers on its way in. */
Q16_NOINLINE void correct_at_edges(sim_point *p0, sim_point *p1)
{
    if (!within_window(p0) || !within_window(p1)) correct_at_edges_now(p0, p1);
}

/* The walls (internal.h YIELD_*) that a hand of infinite mass gives way
 * to this step (step.c): those that a ball of its body is within `near`
 * of, now or at the step's start, the held one too (a body flung against
 * the ball where a wall stops it is crushed between them as much), unless
 * the hand rests on the pointer. */
unsigned held_walls(const sim_world *w, const sim_body *body, scalar near)
{
    const sim_point *held = &w->pt[w->grabbed];
    vec2 m = w->hand.motion, d = v2_sub(clamp_to_window(held, w->grab_at), held->pos);
    unsigned walls = 0;
    int i;
    if (m.x == 0 && m.y == 0 && d.x == 0 && d.y == 0) return 0;
    for (i = body->first_point; i < body->first_point + body->npoints; i++) {
        const sim_point *p = &w->pt[i];
        scalar lo = sc_add_in(p->radius, near);
        scalar x = sc_sub_in(SC_INT(WORLD_W), lo), y = sc_sub_in(SC_INT(WORLD_H), lo);
        if (p->pos.x < lo || p->old.x < lo) walls |= YIELD_LEFT;
        if (p->pos.x > x || p->old.x > x) walls |= YIELD_RIGHT;
        if (p->pos.y < lo || p->old.y < lo) walls |= YIELD_FLOOR;
        if (p->pos.y > y || p->old.y > y) walls |= YIELD_TOP;
    }
    return walls;
}

/* Of `walls` (held_walls), those the hand gives way to this step. Woody
 * folds, and hangs along a wall he does not press: the hand gives way only
 * to the walls it moves towards, or that keep it from a pointer beyond
 * them (Woody held by a hand under a corner, his feet swinging up at the
 * ceiling, would otherwise pull it off the pointer with his weight), and
 * only where a ball within `near` of that wall lies more across it from
 * the held one than along it (or is the held one): held by
 * a hand in a top corner, his head lying along the ceiling, he would
 * otherwise pull the hand down off the pointer, 14 to 106 units, in
 * frame after frame. A chain or a wheel swings its stiffer body into a
 * wall beside a hand that moves along it: the hand gives way to every
 * wall near. */
static scalar mag(scalar v) { return v < 0 ? sc_neg(v) : v; }
unsigned pressed_walls(const sim_world *w, const sim_body *body, unsigned walls, scalar near)
{
    const sim_point *held = &w->pt[w->grabbed];
    vec2 m = w->hand.motion, to = clamp_to_window(held, w->grab_at), at = w->grab_at;
    unsigned facing = 0;
    int i;
    if (body->kind != BODY_RAGDOLL) return walls;
    walls &= ((m.x < 0 || at.x < to.x ? YIELD_LEFT : 0u) | (m.x > 0 || at.x > to.x ? YIELD_RIGHT : 0u) |
              (m.y < 0 || at.y < to.y ? YIELD_FLOOR : 0u) | (m.y > 0 || at.y > to.y ? YIELD_TOP : 0u));
    if (!walls) return 0;
    for (i = body->first_point; i < body->first_point + body->npoints; i++) {
        const sim_point *p = &w->pt[i];
        scalar lo = sc_add_in(p->radius, near);
        scalar x = sc_sub_in(SC_INT(WORLD_W), lo), y = sc_sub_in(SC_INT(WORLD_H), lo);
        scalar ax = mag(sc_sub(p->pos.x, held->pos.x)), ay = mag(sc_sub(p->pos.y, held->pos.y));
        int across_x = i == w->grabbed || ay <= ax, across_y = i == w->grabbed || ax <= ay;
        if (across_x && (p->pos.x < lo || p->old.x < lo)) facing |= YIELD_LEFT;
        if (across_x && (p->pos.x > x || p->old.x > x)) facing |= YIELD_RIGHT;
        if (across_y && (p->pos.y < lo || p->old.y < lo)) facing |= YIELD_FLOOR;
        if (across_y && (p->pos.y > y || p->old.y > y)) facing |= YIELD_TOP;
    }
    return walls & facing;
}
