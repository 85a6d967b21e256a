/* step.c: one frame of the world: the rates of a step, the Verlet move,
 * the grabbed point, the collisions, the relaxation (passes.c) and the
 * settle; world_solve and the firmware's solver. */
#include "internal.h"

#if !WORLD_LAB_METHODS
_Static_assert(SIM_SWEEP == SWEEP_FORWARD && SIM_WALLS == WALLS_EACH_LINK && SIM_WALL_MASS <= 1 && SIM_EXTRA == 0 &&
                   SIM_SHOCK == SHOCK_NONE,
               "the lab's methods are built in only with WORLD_LAB_METHODS (the lab's builds)");
#endif

/* The held body's passes may have left it torn (held_strain) only where
 * their last moved an end by more than this (units, at every scale;
 * relax). */
#ifndef HAND_TORN_HINT
#define HAND_TORN_HINT SC_RATIO(1, 4)
#endif

/* The solver's per-frame values for steps of 1/n frame: gravity acts n^2
 * times less per step, speeds and thresholds are n times less, and the
 * damping per step is 1 - (1 - d) / n (to first order in 1 - d, d^(1/n)).
 * One step a frame takes them as they are, with no division. */
static step_rates rates_of(const sim_world *w, const sim_solver *s, int n)
{
    step_rates r;
    r.gravity = sc_mul(s->gravity, w->scale);
    r.vmax = sc_mul(SIM_MAX_SPEED, w->scale);
    r.slow = sc_mul(SIM_BOUNCE_MIN, w->scale);
    r.damping = s->damping;
    r.still = s->still;
    r.still_ragdoll = s->still_ragdoll;
    r.torn_hint = HAND_TORN_HINT;
    r.settle = s->settle;
    r.rigid = sc_mul(s->rigid, w->scale);
    r.hand = sc_mul(w->hand.accel, w->scale);
    r.steps = n;
#if WORLD_LAB_METHODS
    r.methods = s->sweep != SWEEP_FORWARD || s->walls != WALLS_EACH_LINK || s->extra || s->shock != SHOCK_NONE ||
                s->wall_mass > 1;
#else
    r.methods = 0; /* the solver's method fields are the lab's alone */
#endif
    if (n > 1) {
        scalar ns = SC_INT(n);
        r.gravity = sc_div(r.gravity, sc_mul(ns, ns));
        r.vmax = sc_div(r.vmax, ns);
        r.slow = sc_div(r.slow, ns);
        r.still = sc_div(r.still, ns);
        r.still_ragdoll = sc_div(r.still_ragdoll, ns);
        r.torn_hint = sc_div(r.torn_hint, ns);
        r.settle = sc_div(r.settle, ns);
        r.rigid = sc_div(r.rigid, ns);
        r.hand = sc_div(r.hand, sc_mul(ns, ns));
        r.damping = sc_sub(SC_INT(1), sc_div(sc_sub(SC_INT(1), r.damping), ns));
    }
    return r;
}

/* The hand's motion of the held ball along one axis this step: from u,
 * the motion it has, towards the pointer d away, changing by at most a and
 * never faster than vmax. Within reach it steps onto the pointer exactly;
 * else it heads for the fastest motion v from which steps slowing by a stop
 * within d, v (v + a) / 2a = d (d taken at most 600 units, so that 2 a d
 * stays in Q16.16's range for a up to 24). */
static scalar hand_axis(scalar u, scalar d, scalar a, scalar vmax)
{
    int away = d < 0;
    scalar v, half = sc_half(a);
    if (away) {
        d = sc_neg(d);
        u = sc_neg(u);
    }
    if (d <= a && sc_between(sc_sub(d, u), sc_neg(a), a)) v = d;
    else {
        v = sc_sub(sc_sqrt(sc_add(sc_mul(sc_add(a, a), sc_min(d, SC_INT(600))), sc_mul(half, half))), half);
        v = sc_clamp(sc_clamp(v, sc_sub(u, a), sc_add(u, a)), sc_neg(vmax), vmax);
    }
    return away ? sc_neg(v) : v;
}

/* Where the hand takes the held ball p this step, inside the window: the
 * rigid hand straight for the pointer at the speed cap, the others by
 * hand_axis from u, the motion the ball would have of itself. */
static vec2 hand_to(const sim_world *w, const sim_point *p, vec2 u, const step_rates *r)
{
    vec2 to = clamp_to_window(p, w->grab_at), d = v2_sub(to, p->old);
    scalar vmax = r->vmax, least = sc_neg(vmax);
    if (w->hand.kind == HAND_RIGID) d = v2(sc_clamp(d.x, least, vmax), sc_clamp(d.y, least, vmax));
    else {
        /* while the held ball's sticks are strained (held_strain), no
         * faster than the hand already moves, or a quarter of the cap */
        scalar slow = sc_half(sc_half(vmax));
        scalar cx = w->hand.strained ? sc_min(vmax, sc_max(sc_max(u.x, sc_neg(u.x)), slow)) : vmax;
        scalar cy = w->hand.strained ? sc_min(vmax, sc_max(sc_max(u.y, sc_neg(u.y)), slow)) : vmax;
        d = v2(hand_axis(u.x, d.x, r->hand, cx), hand_axis(u.y, d.y, r->hand, cy));
    }
    return clamp_to_window(p, v2_add(p->old, d));
}

/* Verlet with friction (the original): s' = s + 0.99 (s - s_old) + a, the
 * motion capped per axis. The damping product rounds towards zero so that
 * motion dies out exactly. The grabbed point then goes where the hand takes
 * it (hand_to): a pointer can jump across the window in a frame, and what
 * the ball pulls could not follow. pos - old is then its motion, which a
 * release keeps. */
static void move(sim_world *w, const step_rates *r)
{
    scalar vmax = r->vmax, least = sc_neg(vmax);
    int i;
    for (i = 0; i < w->npoints; i++) {
        sim_point *p = &w->pt[i];
        vec2 d = v2_sub(p->pos, p->old);
        d = v2(sc_clamp(d.x, least, vmax), sc_clamp(d.y, least, vmax));
        p->old = p->pos;
        p->pos.x = sc_add(p->pos.x, sc_mul_damp(d.x, r->damping));
        p->pos.y = sc_sub(sc_add(p->pos.y, sc_mul_damp(d.y, r->damping)), r->gravity);
    }
    if (w->grabbed != WORLD_NONE) {
        sim_point *p = &w->pt[w->grabbed];
        /* A hand of infinite mass carries the motion it gave; a soft one
         * starts from what damping, gravity and the passes left the ball. */
        vec2 u = w->hand.kind == HAND_SOFT ? v2_sub(p->pos, p->old) : w->hand.motion;
        p->pos = hand_to(w, p, v2(sc_clamp(u.x, least, vmax), sc_clamp(u.y, least, vmax)), r);
        w->hand.motion = v2_sub(p->pos, p->old);
    }
}

/* Every ball off the edges it crossed (walls.c), Woody's as a rigid
 * body's too (rigid.c) unless a pointer holds him away from the walls
 * (`near`, held_walls); the bodies' fastest impacts add to body->hit. */
static void collide(sim_world *w, const step_rates *r, unsigned near)
{
    int i, b;
    for (b = 0; b < w->nbodies; b++) {
        sim_body *body = &w->body[b];
        if (r->rigid > 0 && body->kind == BODY_RAGDOLL && (!body_grabbed(w, body) || near)) {
            collide_rigid(w, body, r);
            continue;
        }
        for (i = body->first_point; i < body->first_point + body->npoints; i++)
            body->hit = sc_max(body->hit, collide_walls(&w->pt[i], r->slow));
    }
}

/* A point that moved by no more than SIM_SETTLE in a coordinate this frame
 * stays where it was. At rest, gravity and the rounding of the link solve
 * can otherwise settle into small cycles that never die out (creep, the
 * reason for config.h's SIM_SETTLE). Motion this slow does not show. */
static void settle(sim_point *p, scalar hold)
{
    scalar dx = sc_sub(p->pos.x, p->old.x), dy = sc_sub(p->pos.y, p->old.y), r = p->radius;
    /* A bounce reflects the old position beyond the edge: never held there. */
    if (sc_between(dx, sc_neg(hold), hold) && sc_between(p->old.x, r, sc_sub(SC_INT(WORLD_W), r)))
        p->pos.x = p->old.x;
    if (sc_between(dy, sc_neg(hold), hold) && sc_between(p->old.y, r, sc_sub(SC_INT(WORLD_H), r)))
        p->pos.y = p->old.y;
}

/* How far the held body's sticks are off their lengths after the passes,
 * as bits: HELD_STRAINED, a stick of the held ball off by more than about
 * 0.8% (its square off by more than 2^-HAND_STRAIN_SHIFT of the rest's),
 * which keeps the hand from speeding up in the next step (hand_to); and
 * HELD_TORN, any of its sticks off by more than about 3%
 * (2^-HAND_TORN_SHIFT), which lets the hand go for this one (relax). In
 * 1/32 units and 32-bit integers (a Q16.16 product would cost the M0 a
 * 64-bit multiply): the passes leave every ball inside the window, across
 * which a squared length is below 2^31. */
#ifndef HAND_STRAIN_SHIFT
#define HAND_STRAIN_SHIFT 6
#endif
#ifndef HAND_TORN_SHIFT
#define HAND_TORN_SHIFT 4
#endif
#define HELD_STRAINED 1u
#define HELD_TORN 2u
static int32_t in_32nds(scalar v) { return (int32_t)((uint32_t)sc_to_q16(v) >> 11); }
/* Stick l off its length: HELD_STRAINED past 2^-HAND_STRAIN_SHIFT of
 * its square, and HELD_TORN too past 2^-HAND_TORN_SHIFT. */
static unsigned stick_strain(const sim_point *pt, const sim_link *l)
{
    int32_t dx = in_32nds(pt[l->a].pos.x) - in_32nds(pt[l->b].pos.x);
    int32_t dy = in_32nds(pt[l->a].pos.y) - in_32nds(pt[l->b].pos.y);
    int32_t rest = in_32nds(l->rest), square = rest * rest, off = dx * dx + dy * dy - square;
    if (off < 0) off = -off;
    return off > square >> HAND_TORN_SHIFT ? HELD_STRAINED | HELD_TORN : off > square >> HAND_STRAIN_SHIFT ? HELD_STRAINED : 0;
}
/* all: every stick for HELD_TORN; else only the held ball's, for both. */
static Q16_NOINLINE unsigned held_strain(const sim_world *w, const sim_body *body, int all)
{
    const sim_link *l = &w->ln[body->first_link + body->nsprings], *end = &w->ln[body->first_link + body->nlinks], *k;
    unsigned hand = w->grabbed;
    if (all)
        for (k = l; k < end; k++)
            if (stick_strain(w->pt, k) & HELD_TORN) return HELD_STRAINED | HELD_TORN;
    for (; l < end; l++) {
        unsigned found;
        if (l->a != hand && l->b != hand) continue;
        found = stick_strain(w->pt, l);
        if (found) return found;
    }
    return 0;
}

/* The hand let go of `body` for this step: every other ball of it back
 * where the step found it, and its passes again as a free body's. */
static Q16_NOINLINE void give_way(sim_world *w, const sim_solver *s, const step_rates *r, const sim_body *body)
{
    int i, grabbed = w->grabbed;
    for (i = body->first_point; i < body->first_point + body->npoints; i++)
        if (i != grabbed) w->pt[i].pos = w->pt[i].old;
    w->grabbed = WORLD_NONE;
    relax_bodies(w, s, r, body);
    w->grabbed = (uint8_t)grabbed;
}

/* The passes, and the hand's give as a last resort. A hand of infinite
 * mass can ask the passes for what no body can do, and what it asks
 * changes from frame to frame: Woody held by a hand, his head stopped at
 * a wall and his body swinging on into it; held by a knee, his muscles
 * (the springs, which pass all their pull to the free end of a held one)
 * throwing his hips. Where the passes leave a stick of the held body torn
 * (held_strain), the hand lets go for the step (give_way): every other
 * ball of the body goes back to where the step found it, the step's
 * motion of them lost (a blow his joints take up), and the passes run
 * again as for a free body, the held ball where the hand put it; the hand
 * takes it on from where they leave it. The whole check runs only where
 * the passes' last still moved an end by more than HAND_TORN_HINT: a pass
 * corrects a stick by all it is off, so below that every stick was within
 * a few quarter units (make stress finds the same with the check in every
 * frame); else only the held ball's sticks, for HELD_STRAINED. Returns
 * held_strain's finding. */
static unsigned relax(sim_world *w, const sim_solver *s, const step_rates *r, const sim_body *body)
{
    int moved = relax_bodies(w, s, r, 0);
    unsigned found;
    if (!body || w->hand.kind == HAND_RIGID) return 0; /* the hand of before, as it was */
    found = held_strain(w, body, moved);
    if (found & HELD_TORN) give_way(w, s, r, body);
    return found;
}

/* One Verlet step of the world with its collisions and relaxation. A hand
 * of infinite mass that presses its body into a wall of infinite mass asks
 * the passes for what no body can do: the sticks between them take the
 * difference, crushed. So while a ball of the held body (the held one
 * too) is within a step's largest motion of a wall and the hand is not
 * resting on the pointer (walls.c held_walls), Woody meets the wall as a
 * rigid body, as when free, and the hand gives way to that wall (Woody's,
 * only where it presses him into it: pressed_walls): in the passes the
 * held ball moves away from it by what its links ask past a small hold,
 * never towards it nor along the other axis (passes.c
 * link_update_giving); and the motion the passes leave the ball, where
 * slower than the hand's, is the hand's from then on, so that it presses
 * again only by its bounded change of motion a step. After the passes,
 * the strain of the held body's sticks (held_strain) decides whether the
 * hand lets go for this step (relax) and may speed up in the next
 * (hand_to). */
static void step(sim_world *w, const sim_solver *s, const step_rates *r)
{
    int i;
    unsigned near, strain = 0;
    const sim_body *held = held_body(w);
    move(w, r);
    near = held ? held_walls(w, held, r->vmax) : 0;
    w->hand.yielding = (uint8_t)(near ? pressed_walls(w, held, near, r->vmax) : 0);
    collide(w, r, near);
    if (near) {
        /* Woody's impact moves the held ball only across the walls the
         * hand gives way to. Along the others the hand takes all of him
         * back by what the impact moved that ball, as far as the window
         * lets all of him go, where he is and so how he moves (the hand
         * takes up the blow); then that ball the rest of the way. Moving
         * it back alone tore him by as much; all of him pushed into a
         * wall, by what the wall kept of it. */
        sim_point *p = &w->pt[w->grabbed];
        vec2 at = v2_add(p->old, w->hand.motion), dv = v2(0, 0);
        int hold_x = !(w->hand.yielding & (YIELD_LEFT | YIELD_RIGHT)), hold_y = !(w->hand.yielding & (YIELD_FLOOR | YIELD_TOP));
        if (hold_x) dv.x = sc_sub(at.x, p->pos.x);
        if (hold_y) dv.y = sc_sub(at.y, p->pos.y);
        if (held->kind == BODY_RAGDOLL) {
            int end = held->first_point + held->npoints;
            for (i = held->first_point; i < end; i++) {
                const sim_point *q = &w->pt[i];
                dv.x = sc_clamp(dv.x, sc_sub(q->radius, q->pos.x), sc_sub(sc_sub(SC_INT(WORLD_W), q->radius), q->pos.x));
                dv.y = sc_clamp(dv.y, sc_sub(q->radius, q->pos.y), sc_sub(sc_sub(SC_INT(WORLD_H), q->radius), q->pos.y));
            }
            for (i = held->first_point; i < end; i++) w->pt[i].pos = v2_add(w->pt[i].pos, dv);
        }
        if (hold_x) p->pos.x = at.x;
        if (hold_y) p->pos.y = at.y;
    }
#if WORLD_LAB_METHODS
    if (r->methods) {
        inner_box in = inner_of(w);
        lab_relax(w, s, r, &in);
        if (held) strain = held_strain(w, held, 0) & HELD_STRAINED; /* the speed rule, not the give */
    } else
#endif
        strain = relax(w, s, r, held);
    if (near || (strain & HELD_TORN)) {
        /* per axis, the ball's motion held between none and the hand's */
        vec2 m = w->hand.motion, a = v2_sub(w->pt[w->grabbed].pos, w->pt[w->grabbed].old);
        w->hand.yielding = 0;
        w->hand.motion = v2(sc_clamp(a.x, sc_min(m.x, 0), sc_max(m.x, 0)), sc_clamp(a.y, sc_min(m.y, 0), sc_max(m.y, 0)));
    }
    for (i = 0; i < w->npoints; i++)
        if (i != w->grabbed) settle(&w->pt[i], r->settle);
    w->hand.strained = (uint8_t)(strain != 0);
}

void world_solve(sim_world *w, const sim_solver *s)
{
    int b, k, n = s->substeps > 1 ? s->substeps : 1;
    step_rates r = rates_of(w, s, n);
    for (b = 0; b < w->nbodies; b++) w->body[b].hit = 0;
    w->solves = 0;
    for (k = 0; k < n; k++) step(w, s, &r);
    /* Impacts in units per frame, whatever the step. */
    if (n > 1)
        for (b = 0; b < w->nbodies; b++) w->body[b].hit = sc_mul(w->body[b].hit, SC_INT(n));
}

sim_solver world_solver(int iterations)
{
    sim_solver s = { (uint8_t)iterations, SIM_LINK_SOLVE, SIM_SPRINGS, 1, SIM_CONVERGED, SIM_GRAVITY, SIM_DAMPING,
                     SIM_SETTLE, SIM_SWEEP, SIM_WALLS, SIM_WALL_MASS, SIM_EXTRA, SIM_HEAVY_ABOVE, SIM_RESIDUAL, SIM_SHOCK, SIM_OVER, SIM_RIGID, SIM_CONVERGED_RAGDOLL };
    return s;
}

void world_step(sim_world *w, int iterations)
{
    sim_solver s = world_solver(iterations);
    world_solve(w, &s);
}
