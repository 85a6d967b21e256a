/* ragdoll.c: Woody's rule-based AI. It looks at where his limbs touch the
 * ground and answers with impulses to chosen points, all scaled. */
#include "ragdoll.h"
#include "config.h"

static vec2 pos(const sim_world *w, int b, int part)
{
    return w->pt[w->body[b].first_point + part].pos;
}

int ragdoll_untwist(sim_world *w, int b)
{
    sim_point *p = &w->pt[w->body[b].first_point], t;
    vec2 sh = v2_sub(p[RD_RSHLDR].pos, p[RD_LSHLDR].pos), hip = v2_sub(p[RD_RHIP].pos, p[RD_LHIP].pos);
    /* In 256-unit steps, so that the products stay small in Q16.16 (a
     * product by 1/256 is exact; a division would cost a library call),
     * and all 32-bit (sc_mul_small): this runs every frame. */
    scalar per_unit = SC_RATIO(1, 256);
    sh = v2(sc_mul_small(sh.x, per_unit), sc_mul_small(sh.y, per_unit));
    hip = v2(sc_mul_small(hip.x, per_unit), sc_mul_small(hip.y, per_unit));
    if (sc_add(sc_mul_small(sh.x, hip.x), sc_mul_small(sh.y, hip.y)) >= 0) return 0;
    t = p[RD_LHIP];
    p[RD_LHIP] = p[RD_RHIP];
    p[RD_RHIP] = t;
    return 1;
}

/* Woody's points and the ball radius R of the predicates (seed): the
 * foot's, which scales. Looked up once a pose, not once a predicate. */
typedef struct {
    const sim_point *p;
    scalar r;
} ground;

static ground ground_of(const sim_world *w, int b)
{
    ground g;
    g.p = &w->pt[w->body[b].first_point];
    g.r = g.p[RD_LFOOT].radius;
    return g;
}

/* Within one R of the bottom: the ball's underside at most R above y = 0.
 * A height within the window less a radius: no saturation needed. Up to
 * 20 of these a pose, so inline. */
static inline Q16_INLINE int down(const ground *g, int part)
{
    return sc_sub_in(g->p[part].pos.y, g->r) <= g->r;
}

/* Underside between 1.5 R and 3 R above the bottom (docs/toy.md: tipping);
 * 3 R as a sum, which is the product's value, without its long multiply. */
static int raised(const ground *g, int part)
{
    scalar r = g->r;
    scalar h = sc_sub(g->p[part].pos.y, r);
    return h >= sc_add(r, sc_half(r)) && h <= sc_add(r, sc_add(r, r));
}

static vec2 mid(vec2 a, vec2 b) { return v2(sc_half(sc_add(a.x, b.x)), sc_half(sc_add(a.y, b.y))); }

/* The lean from vertical of the line from the gut (mid-pelvis) to the
 * sternum, in turn units, positive with the head to the right; from the
 * positions now, or (old = 1) a frame ago. */
static int32_t lean(const sim_world *w, int b, int old)
{
    const sim_point *p = &w->pt[w->body[b].first_point];
    vec2 st = old ? p[RD_STERNUM].old : p[RD_STERNUM].pos;
    vec2 gut = old ? mid(p[RD_LHIP].old, p[RD_RHIP].old) : mid(p[RD_LHIP].pos, p[RD_RHIP].pos);
    vec2 u = v2_sub(st, gut);
    return q16_atan2(sc_to_q16(u.x), sc_to_q16(u.y));
}

static int within(int32_t a, int32_t limit) { return a <= limit && a >= -limit; }

/* The pose, given the lean now (which the AI goes on to use). */
static ragdoll_pose pose_leaning(const sim_world *w, int b, int32_t tilt)
{
    ground g = ground_of(w, b);
    int lfoot = down(&g, RD_LFOOT), rfoot = down(&g, RD_RFOOT);
    /* standing: about vertical (seed) with both feet down */
    if (lfoot && rfoot && within(tilt, AI_UPRIGHT)) return POSE_STANDING;
    if (down(&g, RD_LHAND) && down(&g, RD_LELBOW)) return POSE_ON_LEFT_SIDE;
    if (down(&g, RD_RHAND) && down(&g, RD_RELBOW)) return POSE_ON_RIGHT_SIDE;
    if (lfoot && raised(&g, RD_RFOOT)) return POSE_TIPPING_LEFT;
    if (rfoot && raised(&g, RD_LFOOT)) return POSE_TIPPING_RIGHT;
    /* Beyond the original: both feet down but leaning is tipping too, so that he
     * hops back rather than flinging himself from his feet. */
    if (lfoot && rfoot && within(tilt, AI_TIP_LIMIT))
        return tilt < 0 ? POSE_TIPPING_LEFT : POSE_TIPPING_RIGHT;
    {
        /* Anything else touching the ground is lying some other way. */
        int i, n = w->body[b].npoints;
        for (i = 0; i < n; i++)
            if (down(&g, i)) return POSE_LYING;
    }
    return POSE_AIRBORNE;
}

ragdoll_pose ragdoll_pose_of(const sim_world *w, int b) { return pose_leaning(w, b, lean(w, b, 0)); }

void ragdoll_ai_reset(ragdoll_ai *ai)
{
    ai->wait = AI_FIRST_WAIT;
    ai->content = 0;
}

/* Every action is one leap: an impulse to every point that sets the body's
 * motion to a rigid one, dv_i = v + w x r_i about the centre of mass, with
 *   v = (drift, lift): the centre's new velocity;
 *   w = lean * turn: the spin that brings it upright while in the air.
 * Under the 0.99 damping a spin w turns the body by w (1 - 0.99^T) / 0.01 in
 * a flight of T frames, so turn = 0.01 / (1 - 0.99^T) for the flight that
 * lift gives (config.h lists the pairs). The body's present motion (from
 * pos - old: its centre's velocity vel and the lean's turn since a frame
 * ago) is subtracted, so the result does not depend on it. The lean now
 * is the pose's, worked out once a frame. */
_Static_assert(AI_MAX_TURN <= 2 * 65536, "leap's target within q16_turn_to_rad's domain");

static void leap(sim_world *w, int b, int32_t now, vec2 vel, scalar lift, scalar turn, scalar drift)
{
    int32_t before = lean(w, b, 1);
    int32_t target = now > AI_MAX_TURN ? AI_MAX_TURN : now < -AI_MAX_TURN ? -AI_MAX_TURN : now;
    /* spin, counter-clockwise positive: leaning right wants a CCW turn */
    scalar spin = sc_sub(sc_mul_small(sc_from_q16(q16_turn_to_rad(target)), turn),
                         sc_from_q16(q16_turn_to_rad((int16_t)(before - now))));
    world_push_rigid(w, b, v2(sc_sub(drift, vel.x), sc_sub(sc_mul_small(lift, w->scale), vel.y)), spin);
}

/* Sideways speed that carries the body to the middle: a push v travels
 * v / (1 - 0.99) = 100 v before the damping stops it. Capped. */
static scalar drift_home(const sim_world *w, int b)
{
    scalar x = pos(w, b, RD_STERNUM).x;
    scalar v = sc_div_count(sc_sub(SC_INT(WORLD_W / 2), x), 100);
    scalar cap = sc_mul_small(AI_WALK_SPEED, w->scale);
    return sc_max(sc_neg(cap), sc_min(cap, v));
}

ragdoll_action ragdoll_ai_step(ragdoll_ai *ai, sim_world *w, int b, rng_state *rng)
{
    int32_t tilt;
    ragdoll_pose pose;
    vec2 vel;
    ragdoll_action act = AI_NONE;

    if (ai->wait > 0) { /* most frames: nothing to look at yet */
        ai->wait--;
        return AI_NONE;
    }
    tilt = lean(w, b, 0);
    pose = pose_leaning(w, b, tilt);
    if (pose == POSE_AIRBORNE) return AI_NONE; /* look again next frame */
    vel = world_centre_velocity(w, b);
    switch (pose) {
    case POSE_STANDING: {
        /* In the middle and still: content. The floor has no friction, so
         * standing in the middle while sliding calls for a shuffle too. */
        scalar off = sc_sub(pos(w, b, RD_STERNUM).x, SC_INT(WORLD_W / 2));
        scalar reach = sc_mul_small(AI_CENTRE_TOLERANCE, w->scale);
        scalar vx = vel.x, still = sc_mul_small(w->scale, AI_STILL_SPEED);
        if (sc_sub(off, reach) <= 0 && sc_add(off, reach) >= 0 && vx <= still && vx >= sc_neg(still)) {
            if (!ai->content) act = AI_OK;
            ai->content = 1;
        } else {
            /* Shuffle: a small hop towards the middle, staying upright. */
            leap(w, b, tilt, vel, AI_SHUFFLE_LIFT, AI_SHUFFLE_TURN, drift_home(w, b));
            act = AI_SHUFFLE;
            ai->content = 0;
        }
        break;
    }
    case POSE_TIPPING_LEFT:
    case POSE_TIPPING_RIGHT:
        /* Hop to right itself, unless tipping too far: then let it fall. */
        if (within(tilt, AI_TIP_LIMIT)) {
            leap(w, b, tilt, vel, AI_HOP_LIFT, AI_HOP_TURN, drift_home(w, b));
            act = AI_HOP;
        }
        ai->content = 0;
        break;
    default:
        /* On a side or lying: fling himself up, turning upright in the air. */
        leap(w, b, tilt, vel, AI_FLING_LIFT, AI_FLING_TURN, drift_home(w, b));
        act = AI_FLING;
        ai->content = 0;
        break;
    }
    if (act != AI_NONE || ai->content) ai->wait = (int16_t)rng_range(rng, AI_RETRY_MIN, AI_RETRY_MAX);
    return act;
}
