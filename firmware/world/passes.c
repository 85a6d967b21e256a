/* passes.c: the relaxation: one link's correction, fast or exact, and the
 * Gauss-Seidel passes over a body's springs and sticks that the firmware's
 * solver takes (the lab's other ways round are in lab_methods.c). */
#include "internal.h"

/* The exact correction of link l: c v as v (|v| - d) / |v| with one
 * rounding (sc_muldiv), a square root and two divisions. Coincident points
 * give no direction to push along: they are pushed apart along one of the
 * link's own, the same in every build (a stick of no length would
 * otherwise stay so for good). 0 for a link of no length at rest. */
Q16_NOINLINE int link_exact(const sim_link *l, scalar r, scalar vx, scalar vy, scalar *cx, scalar *cy)
{
    scalar len = v2_len(v2(vx, vy)), k;
    if (len == 0) {
        /* A direction of the link's own, from its point indices, so that a
         * body collapsed to one point opens out instead of onto a line. */
        uint32_t angle = ((uint32_t)l->a * 40503u + (uint32_t)l->b * 9973u) & (Q16_TURN - 1u);
        k = sc_neg(sc_half(sc_mul(r, l->rest)));
        *cx = sc_mul(k, sc_cos(angle));
        *cy = sc_mul(k, sc_sin(angle));
        return l->rest != 0;
    }
    k = sc_half(sc_mul(r, sc_sub(len, l->rest)));
    *cx = sc_muldiv(vx, k, len);
    *cy = sc_muldiv(vy, k, len);
    return 1;
}

/* The grabbed end (the pointer's: infinite mass) stays; the other end
 * takes the whole correction, and stays in the window. c is the share p0
 * would lose and p1 gain. */
Q16_NOINLINE void link_update_held(sim_point *p0, sim_point *p1, int p0_held, scalar cx, scalar cy)
{
    sim_point *free = p0_held ? p1 : p0;
    scalar kx = sc_add_in(cx, cx), ky = sc_add_in(cy, cy);
    if (!p0_held) {
        kx = sc_neg(kx);
        ky = sc_neg(ky);
    }
    free->pos = clamp_to_window(free, v2(sc_add_in(free->pos.x, kx), sc_add_in(free->pos.y, ky)));
}

/* Where a hand that gives way to `walls` lets its ball go along one axis,
 * v clamped: at `at`, where it put the ball, or from there away from the
 * walls it gives way to, inside the window's [lo, hi]. */
static scalar room_axis(scalar v, scalar at, unsigned walls, unsigned lo_wall, unsigned hi_wall, scalar lo, scalar hi)
{
    return sc_clamp(v, walls & hi_wall ? lo : at, walls & lo_wall ? hi : at);
}

static vec2 room(const sim_world *w, const sim_point *p, vec2 v)
{
    vec2 at = v2_add(p->old, w->hand.motion);
    unsigned walls = w->hand.yielding;
    scalar r = p->radius;
    return v2(room_axis(v.x, at.x, walls, YIELD_LEFT, YIELD_RIGHT, r, sc_sub_in(SC_INT(WORLD_W), r)),
              room_axis(v.y, at.y, walls, YIELD_FLOOR, YIELD_TOP, r, sc_sub_in(SC_INT(WORLD_H), r)));
}

/* What of v lies beyond [-k, k]. */
static scalar beyond(scalar v, scalar k)
{
    return v > k ? sc_sub(v, k) : v < sc_neg(k) ? sc_add(v, k) : 0;
}

/* A held link's update while the hand gives way (sim_hand.yielding): the
 * plain update, p0 -= c and p1 += c, but the held end kept to its room
 * (above), the free end taking what the held one could not move, and the
 * held end, within its room, what the window did not let the free one.
 * Of its share the held end takes only what lies beyond 1/128 of the
 * link's length on each axis: the small pulls and pushes by which a body
 * hangs or stands under the hand, which the hand holds, not the walls'
 * (his weight would take the ball off a still pointer); what a crush asks
 * past them, it gives way to. */
Q16_NOINLINE void link_update_giving(sim_world *w, sim_point *p0, sim_point *p1, int p0_held, scalar cx, scalar cy,
                                     scalar rest)
{
    sim_point *held = p0_held ? p0 : p1, *free = p0_held ? p1 : p0;
    vec2 dh = p0_held ? v2(sc_neg(cx), sc_neg(cy)) : v2(cx, cy), h, hc, f, fc;
    scalar k = sc_halves(rest, HAND_HOLD_SHIFT);
    h = v2_add(held->pos, v2(beyond(dh.x, k), beyond(dh.y, k)));
    hc = room(w, held, h);
    /* the free end's share and what the held one did not move of its own */
    f = v2_sub(v2_add(free->pos, v2_sub(hc, held->pos)), v2_add(dh, dh));
    fc = clamp_to_window(free, f);
    free->pos = fc;
    held->pos = room(w, held, v2_sub(hc, v2_sub(f, fc)));
}

/* One Gauss-Seidel pass over links [l, end) (docs/toy.md):
 * c = r (1 - d/|v|), p0 -= c v / 2, p1 += c v / 2, with v = p0 - p1.
 * Fast, while the link is within about 12% of its length: with
 * e = |v|^2 / d^2 - 1, 1 - d/|v| = 1 - (1 + e)^(-1/2) = e/2 - 3e^2/8 + ...,
 * and the first term alone, c = r e / 2, needs only products, with 1/d
 * kept per link (link.h). It has the exact solve's zero and sign, so the
 * passes still converge to the rest length; a stretch d (1 + s) becomes
 * about d (1 - 3 s^2 / 2) in one pass instead of d. Past its reach, the
 * exact solve. The rare paths are out of line, so that the common one keeps
 * its values in the registers of a small core. Returns whether any end
 * moved by more than `still` in a coordinate. */
static inline Q16_INLINE int run_pass(sim_world *w, const sim_link *l, const sim_link *end, int fast,
                                      const inner_box *in, scalar still, int grabbed, scalar over)
{
    scalar least = sc_neg(still);
    int moved = 0;
    for (; l < end; l++) {
        sim_point *p0 = &w->pt[l->a], *p1 = &w->pt[l->b];
        scalar cx, cy;
        if (!link_correction(l, p0, p1, fast, over ? over : l->restitution, &cx, &cy)) continue;
        moved = moved || moves_more(cx, cy, least, still);
        if (grabbed >= 0 && (l->a == grabbed || l->b == grabbed)) {
            if (w->hand.yielding) link_update_giving(w, p0, p1, l->a == grabbed, cx, cy, l->rest);
            else link_update_held(p0, p1, l->a == grabbed, cx, cy);
        }
        else link_update(p0, p1, in, cx, cy);
    }
    return moved;
}

/* The passes of every frame: no end grabbed, so no test for one. */
int pass_free(sim_world *w, const sim_link *l, const sim_link *end, int fast, const inner_box *in, scalar still,
              scalar over)
{
    return run_pass(w, l, end, fast, in, still, -1, over);
}

Q16_NOINLINE int pass_grabbed(sim_world *w, const sim_link *l, const sim_link *end, int fast, const inner_box *in,
                              scalar still, int grabbed, scalar over)
{
    return run_pass(w, l, end, fast, in, still, grabbed, over);
}

/* A body's springs once, then up to s->iterations passes over its sticks
 * (the held body's up to w->hand.passes, if fewer), until one moves no end
 * by more than the body's `still`; the held body's last pass against
 * r->torn_hint instead, for what it returns. */
static inline Q16_INLINE int relax_body(sim_world *w, const sim_solver *s, const step_rates *r, const inner_box *in,
                                        const sim_body *body)
{
    int fast = s->solve == LINK_FAST, it;
    const sim_link *sticks = relax_springs(w, s, body, in, fast), *end = &w->ln[body->first_link + body->nlinks];
    int held = body_held(w, body), passes = s->iterations;
    scalar still = body->kind == BODY_RAGDOLL ? r->still_ragdoll : r->still;
    if (held && w->hand.passes > 0 && w->hand.passes < passes) passes = w->hand.passes;
    for (it = 0; it < passes; it++) {
        /* the rigid hand's passes as they were, plain */
        scalar over = held && w->hand.kind == HAND_RIGID ? 0 : over_of(s, body, it);
        w->solves = (uint16_t)(w->solves + (end - sticks));
        if (!(held ? pass_grabbed(w, sticks, end, fast, in, it == passes - 1 ? r->torn_hint : still, w->grabbed, over)
                   : pass_free(w, sticks, end, fast, in, still, over)))
            return 0;
    }
    return held;
}

/* Bodies share no links, so relaxing them one after another is the same
 * Gauss-Seidel sweep as interleaving their passes. */
int relax_bodies(sim_world *w, const sim_solver *s, const step_rates *r, const sim_body *only)
{
    inner_box in = inner_of(w);
    int b, moved = 0;
    for (b = 0; b < w->nbodies; b++)
        if (!only || only == &w->body[b]) moved |= relax_body(w, s, r, &in, &w->body[b]);
    return moved;
}
