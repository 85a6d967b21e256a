/* internal.h: what the world's files (firmware/world/) share and nothing
 * outside needs: a step's rates, the window's tests, and the one link
 * update every pass makes, inline where the passes want it fast. */
#ifndef BS_WORLD_INTERNAL_H
#define BS_WORLD_INTERNAL_H

#include "../world.h"
#include "../config.h"

/* 1 builds in the lab's methods (lab_methods.c: walls in each pass, wall
 * mass, shock, ordered passes, alternate sweeps, extra passes); only the
 * lab's builds and their tests set it, every board image leaves it 0. */
#ifndef WORLD_LAB_METHODS
#define WORLD_LAB_METHODS 0
#endif

/* The points below index n, as a mask (the pool has at most 32). */
#define POINT_MASK(n) ((n) >= 32 ? 0xFFFFFFFFu : (1u << (n)) - 1u)
_Static_assert(POOL_POINTS <= 32, "a step marks points in a 32-bit mask");

/* What one Verlet step moves by: a frame's values, or a substep's
 * (step.c rates_of). */
typedef struct {
    scalar gravity;   /* units per step per step, scaled */
    scalar damping;   /* share of the motion kept per step */
    scalar vmax;      /* the speed cap, units per step per axis, scaled */
    scalar slow;      /* impacts slower than this do not bounce, scaled */
    scalar still;     /* the relaxation's early stop, units per step */
    scalar still_ragdoll; /* the same for Woody */
    scalar torn_hint; /* the held body's last pass moving an end more: it may be torn */
    scalar settle;    /* motion per step held still */
    scalar rigid;     /* rigid_impact's threshold, units per step; 0: none */
    scalar hand;      /* the hand's largest change of motion, units per step per step, scaled */
    int steps;        /* steps a frame */
    int methods;      /* any of the lab's methods is asked for */
} step_rates;

/* Whether the pointer holds one of the body's points. */
static inline int body_grabbed(const sim_world *w, const sim_body *body)
{
    return w->grabbed >= body->first_point && w->grabbed < body->first_point + body->npoints;
}

/* Whether the passes hold one of the body's points: a hand of infinite
 * mass holds it (a soft one leaves the passes alone). */
static inline int body_held(const sim_world *w, const sim_body *body)
{
    return w->hand.kind != HAND_SOFT && body_grabbed(w, body);
}

/* The body a hand of infinite mass holds, or none (0). */
static inline const sim_body *held_body(const sim_world *w)
{
    return w->grabbed == WORLD_NONE || w->hand.kind == HAND_SOFT ? 0 : &w->body[world_body_of(w, w->grabbed)];
}

/* v / 2^n, by halves (a shift only in Q16.16). */
static inline Q16_INLINE scalar sc_halves(scalar v, int n)
{
    for (; n > 0; n--) v = sc_half(v);
    return v;
}

/* ---- the window (walls.c) */

/* The window shrunk by the largest ball in it: a point in it is inside the
 * window whatever its radius. The relaxation's common case, away from the
 * edges, needs no more than that test. */
typedef struct { scalar lo, right, top; } inner_box;

static inline inner_box inner_of(const sim_world *w)
{
    inner_box in;
    scalar r = w->widest;
    in.lo = r;
    in.right = sc_sub(SC_INT(WORLD_W), r);
    in.top = sc_sub(SC_INT(WORLD_H), r);
    return in;
}

/* The nearest position to q with p's ball wholly inside the window. */
static inline Q16_INLINE vec2 clamp_to_window(const sim_point *p, vec2 q)
{
    scalar r = p->radius;
    return v2(sc_clamp(q.x, r, sc_sub_in(SC_INT(WORLD_W), r)), sc_clamp(q.y, r, sc_sub_in(SC_INT(WORLD_H), r)));
}

/* Whether p's ball is wholly inside the window, above the floor first. */
static inline Q16_INLINE int within_window(const sim_point *p)
{
    scalar r = p->radius;
    return p->pos.y >= r && p->pos.x >= r && p->pos.x <= sc_sub_in(SC_INT(WORLD_W), r) &&
           p->pos.y <= sc_sub_in(SC_INT(WORLD_H), r);
}

/* The walls a hand gives way to (sim_hand.yielding), as a mask; those a
 * ball of the held body is near this step, and of those, the ones the
 * hand gives way to (walls.c). */
#define YIELD_LEFT 1u
#define YIELD_RIGHT 2u
#define YIELD_FLOOR 4u
#define YIELD_TOP 8u
unsigned held_walls(const sim_world *w, const sim_body *body, scalar near);
unsigned pressed_walls(const sim_world *w, const sim_body *body, unsigned walls, scalar near);

/* Bounces p off every edge it crossed; the impact speed, 0 if none. */
scalar collide_walls(sim_point *p, scalar slow);
/* A link update near the edges: the window as a wall of infinite mass. */
void correct_at_edges(sim_point *p0, sim_point *p1);

/* ---- a link (passes.c) */

/* The exact correction of link l, r times (see passes.c). */
int link_exact(const sim_link *l, scalar r, scalar vx, scalar vy, scalar *cx, scalar *cy);
/* A link with one end held: the other end takes the whole correction. */
void link_update_held(sim_point *p0, sim_point *p1, int p0_held, scalar cx, scalar cy);
/* The same while the hand gives way to walls (sim_hand.yielding): the
 * held end may take what its share has beyond 2^-HAND_HOLD_SHIFT of the
 * link's length, `rest`, away from them. */
void link_update_giving(sim_world *w, sim_point *p0, sim_point *p1, int p0_held, scalar cx, scalar cy, scalar rest);
#ifndef HAND_HOLD_SHIFT
#define HAND_HOLD_SHIFT 7
#endif

/* The correction c of link l between p0 and p1, with restitution r, that
 * p0 loses and p1 gains: the fast solve first where asked (link.h), the
 * exact one past its reach. 0: nothing to correct. Points are inside the
 * window, so their difference cannot leave the scalar's range. */
static inline Q16_INLINE int link_correction(const sim_link *l, const sim_point *p0, const sim_point *p1, int fast,
                                             scalar r, scalar *cx, scalar *cy)
{
    scalar vx = sc_sub_in(p0->pos.x, p1->pos.x), vy = sc_sub_in(p0->pos.y, p1->pos.y);
    return (fast && link_fast(vx, vy, l->inv_rest, r, cx, cy)) || link_exact(l, r, vx, vy, cx, cy);
}

/* Whether a correction moves an end by more than `still` in a coordinate
 * (least is -still). */
static inline Q16_INLINE int moves_more(scalar cx, scalar cy, scalar least, scalar still)
{
    return !sc_between(cx, least, still) || !sc_between(cy, least, still);
}

/* The common link update: p0 -= c, p1 += c, and both ends then checked
 * against the inner box, one axis at a time, which keeps few values live;
 * an end out of it goes through correct_at_edges. Corrections are shorter
 * than the link, so the sums cannot leave the scalar's range. */
static inline Q16_INLINE void link_update(sim_point *p0, sim_point *p1, const inner_box *in, scalar cx, scalar cy)
{
    int out;
    p0->pos.x = sc_sub_in(p0->pos.x, cx);
    p1->pos.x = sc_add_in(p1->pos.x, cx);
    out = !sc_between(p0->pos.x, in->lo, in->right) || !sc_between(p1->pos.x, in->lo, in->right);
    p0->pos.y = sc_sub_in(p0->pos.y, cy);
    p1->pos.y = sc_add_in(p1->pos.y, cy);
    out = out || !sc_between(p0->pos.y, in->lo, in->top) || !sc_between(p1->pos.y, in->lo, in->top);
    if (out) correct_at_edges(p0, p1);
}

/* ---- the passes (passes.c) */

/* One pass over links [l, end), no end grabbed; over, when not 0, is
 * every link's r instead of its own. Returns whether any end moved by more
 * than `still` in a coordinate. */
int pass_free(sim_world *w, const sim_link *l, const sim_link *end, int fast, const inner_box *in, scalar still,
              scalar over);
/* The same while the pointer holds point `grabbed` still; over as for
 * pass_free, the held end's links too (the free end then takes over times
 * the whole correction, which still converges for over below 2). */
int pass_grabbed(sim_world *w, const sim_link *l, const sim_link *end, int fast, const inner_box *in, scalar still,
                 int grabbed, scalar over);
/* Every body's passes, the plain ones the firmware's solver takes (only
 * `only`'s, if not 0); whether the held body's last moved an end by more
 * than r->torn_hint (a pass that moves none by more than the body's
 * `still` ends them). */
int relax_bodies(sim_world *w, const sim_solver *s, const step_rates *r, const sim_body *only);

/* The over-relaxation of pass `it` of a body's sticks, 0 for none: none
 * with springs relaxed in every pass with the sticks, and none in a chain's
 * or a wheel's first pass. A chain at rest converges in that pass, plain,
 * and so rests as the plain passes keep it (over-relaxed from the first,
 * it creeps). Woody, who stands on muscles, does not; his passes are
 * over-relaxed from the first. */
static inline scalar over_of(const sim_solver *s, const sim_body *body, int it)
{
    if (s->springs == SPRINGS_EACH_PASS || (it == 0 && body->kind != BODY_RAGDOLL)) return 0;
    return s->over;
}

/* A body's springs, once, before its sticks (SPRINGS_ONCE); returns the
 * first link the stick passes take (the springs too with
 * SPRINGS_EACH_PASS) and counts the solves. */
static inline const sim_link *relax_springs(sim_world *w, const sim_solver *s, const sim_body *body,
                                            const inner_box *in, int fast)
{
    const sim_link *first = &w->ln[body->first_link], *sticks = first + body->nsprings;
    if (s->springs == SPRINGS_EACH_PASS) sticks = first;
    else if (body_held(w, body)) pass_grabbed(w, first, sticks, fast, in, 0, w->grabbed, 0);
    else pass_free(w, first, sticks, fast, in, 0, 0);
    w->solves = (uint16_t)(w->solves + (sticks - first));
    return sticks;
}

/* ---- Woody's rigid impact (rigid.c) */

/* Woody's collisions: as every body's, then his impact as a rigid body's. */
void collide_rigid(sim_world *w, sim_body *body, const step_rates *rates);

/* ---- the lab's methods (lab_methods.c, WORLD_LAB_METHODS) */

/* Every body's passes with the methods the solver asks for. */
void lab_relax(sim_world *w, const sim_solver *s, const step_rates *r, const inner_box *in);

#endif
