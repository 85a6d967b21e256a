/* scene.c: builders for chains, wheels and the ragdoll, shared by the toy,
 * the tests and the labs. Sizes are the original's (config.h), times the scale factor. */
#include "scene.h"
#include "world.h"
#include "ragdoll.h"
#include "config.h"
#include "rom.h"

#define SCENE_LABEL(id, label, shape, n) label,
#define SCENE_FORM(id, label, shape, n) { SHAPE_##shape, n },
static const char *const labels[SCENE_COUNT] = { SCENE_TABLE(SCENE_LABEL) };
static const struct { uint8_t shape, n; } forms[SCENE_COUNT] = { SCENE_TABLE(SCENE_FORM) };
#undef SCENE_LABEL
#undef SCENE_FORM

const char *scene_label(scene_id s) { return labels[s]; }

#define SCALE_FACTOR(n, d, label) SC_RATIO(n, d),
#define SCALE_LABEL(n, d, label) label,
static const scalar scales[SCALE_LEVELS] = { SCALE_TABLE(SCALE_FACTOR) };
static const char *const scale_labels[SCALE_LEVELS] = { SCALE_TABLE(SCALE_LABEL) };
#undef SCALE_FACTOR
#undef SCALE_LABEL

scalar scene_scale(int level) { return scales[level]; }
const char *scene_scale_label(int level) { return scale_labels[level]; }

/* A point at (cx, cy) + scale * (ox, oy), the offsets in whole units. */
static vec2 at(vec2 c, scalar scale, scalar ox, scalar oy)
{
    return v2_add(c, v2(sc_mul(ox, scale), sc_mul(oy, scale)));
}

/* n points in a straight line through c, rising to the right by CHAIN_TILT. */
static void chain(sim_world *w, body_kind kind, int n, vec2 c, scalar scale,
                  scalar restitution)
{
    scalar ux = sc_cos(CHAIN_TILT), uy = sc_sin(CHAIN_TILT);
    int i;
    world_begin_body(w, kind);
    for (i = 0; i < n; i++) {
        /* offset of point i from the middle, in link lengths: i - (n-1)/2 */
        scalar t = sc_half(SC_INT((2 * i - (n - 1)) * CHAIN_LINK_LENGTH));
        uint8_t p = world_add_point(w, at(c, scale, sc_mul(t, ux), sc_mul(t, uy)),
                                    sc_mul(BALL_RADIUS, scale));
        if (i > 0) world_add_link(w, (uint8_t)(p - 1), p, restitution);
    }
}

/* n rim points around a hub at c, the first straight up (a diamond for 4). */
static void wheel(sim_world *w, body_kind kind, int n, vec2 c, scalar scale,
                  scalar restitution)
{
    scalar r = sc_mul(BALL_RADIUS, scale);
    uint8_t hub, first = 0;
    int i;
    world_begin_body(w, kind);
    for (i = 0; i < n; i++) {
        uint32_t a = Q16_TURN / 4u + (uint32_t)i * Q16_TURN / (uint32_t)n;
        uint8_t p = world_add_point(w, at(c, scale, sc_mul(SC_INT(WHEEL_RADIUS), sc_cos(a)),
                                          sc_mul(SC_INT(WHEEL_RADIUS), sc_sin(a))), r);
        if (i == 0) first = p;
        else world_add_link(w, (uint8_t)(p - 1), p, restitution);
    }
    world_add_link(w, (uint8_t)(first + n - 1), first, restitution);
    hub = world_add_point(w, c, r);
    for (i = 0; i < n; i++) world_add_link(w, (uint8_t)(first + i), hub, restitution);
}

/* A stick wheel's rim in order round its hub, as wheel() builds it
 * (counter-clockwise) or mirrored: consecutive rim balls turn one way.
 * A hand that drags a ball through the hub can leave one between two
 * others, and no relaxation undoes that knot (the sticks are then 30% off
 * for good). Its balls look alike, so the rim is put back in order by
 * handing them their places round the hub in turn, motion and all (each
 * ball takes the position and the old position of the place it gets),
 * the way the majority of the rim turns, and ball 0 keeping its own. In
 * whole units, from their positions: the cross products fit 32 bits. */
#define RIM_MAX 8
int scene_untangle(sim_world *w, scene_id s, int b)
{
    const sim_body *body = &w->body[b];
    sim_point *p = &w->pt[body->first_point], place[RIM_MAX];
    int32_t x[RIM_MAX], y[RIM_MAX], turn[RIM_MAX];
    int n = body->npoints - 1, i, j, ccw = 0, cw = 0, order[RIM_MAX];
    if ((unsigned)s >= SCENE_COUNT || forms[s].shape != SHAPE_WHEEL || body->kind != BODY_STICKS || n < 3 || n > RIM_MAX)
        return 0;
    if (w->grabbed >= body->first_point && w->grabbed < body->first_point + body->npoints) return 0;
    for (i = 0; i < n; i++) { /* inside the window, so positive */
        x[i] = (int32_t)((uint32_t)sc_to_q16(p[i].pos.x) >> 16) - (int32_t)((uint32_t)sc_to_q16(p[n].pos.x) >> 16);
        y[i] = (int32_t)((uint32_t)sc_to_q16(p[i].pos.y) >> 16) - (int32_t)((uint32_t)sc_to_q16(p[n].pos.y) >> 16);
    }
    for (i = 0; i < n; i++) {
        int32_t c = x[i] * y[(i + 1) % n] - y[i] * x[(i + 1) % n];
        ccw += c > 0;
        cw += c < 0;
    }
    if (ccw == 0 || cw == 0) return 0; /* in order, one way round or the other */
    /* the places by their angle round the hub, in the way most of the rim turns */
    for (i = 0; i < n; i++) {
        turn[i] = q16_atan2(sc_to_q16(sc_sub(p[i].pos.y, p[n].pos.y)), sc_to_q16(sc_sub(p[i].pos.x, p[n].pos.x)));
        if (cw > ccw) turn[i] = -turn[i];
        for (j = i; j > 0 && turn[order[j - 1]] > turn[i]; j--) order[j] = order[j - 1];
        order[j] = i;
        place[i] = p[i];
    }
    for (j = 0; order[j] != 0; j++) {}
    for (i = 0; i < n; i++) {
        const sim_point *q = &place[order[(j + i) % n]];
        p[i].pos = q->pos;
        p[i].old = q->old;
    }
    return 1;
}

void scene_repair(sim_world *w, scene_id s)
{
    int b;
    for (b = 0; b < w->nbodies; b++)
        if (w->body[b].kind == BODY_RAGDOLL) ragdoll_untwist(w, b);
        else scene_untangle(w, s, b);
}

/* Woody's points (config.h's dimensions), offsets from the sternum, x to
 * the left limbs negative, in point order. */
#define SHOULDER_X (RAGDOLL_COLLAR_W / 2)
#define HIP_X (RAGDOLL_PELVIS_W / 2)
#define ELBOW_Y (-RAGDOLL_COLLAR_H - RAGDOLL_ARM_DROP)
static const CORE_ROM int16_t woody_layout[RAGDOLL_POINTS][2] = {
    { 0, RAGDOLL_NECK },                                          /* head */
    { 0, 0 },                                                     /* sternum */
    { -SHOULDER_X, -RAGDOLL_COLLAR_H }, { SHOULDER_X, -RAGDOLL_COLLAR_H },
    { -SHOULDER_X - RAGDOLL_ELBOW_OUT, ELBOW_Y }, { SHOULDER_X + RAGDOLL_ELBOW_OUT, ELBOW_Y },
    { -SHOULDER_X, ELBOW_Y - RAGDOLL_LIMB }, { SHOULDER_X, ELBOW_Y - RAGDOLL_LIMB }, /* hands */
    { -HIP_X, -RAGDOLL_TORSO }, { HIP_X, -RAGDOLL_TORSO },
    { -HIP_X - RAGDOLL_KNEE_OUT, -RAGDOLL_TORSO - RAGDOLL_LIMB },  /* knees */
    { HIP_X + RAGDOLL_KNEE_OUT, -RAGDOLL_TORSO - RAGDOLL_LIMB },
    { -HIP_X - RAGDOLL_FOOT_OUT, -RAGDOLL_TORSO - 2 * RAGDOLL_LIMB }, /* feet */
    { HIP_X + RAGDOLL_FOOT_OUT, -RAGDOLL_TORSO - 2 * RAGDOLL_LIMB },
};

/* Bones are sticks; the stance springs hold the elbows, knees, hips, head
 * and feet in place so that it can stand. The leg springs cross from one leg
 * to the other: a spring along a straight limb (hip to foot, say) resists
 * bending only to second order, and he folded up under his own weight.
 * Those along the limbs stay for large bends: without them a hard landing
 * could fold his shins up behind him and leave him kneeling for good. */
static const CORE_ROM uint8_t woody_links[RAGDOLL_LINKS][3] = {
    { RD_HEAD, RD_LSHLDR, 0 }, { RD_HEAD, RD_RSHLDR, 0 },
    { RD_LSHLDR, RD_LHAND, 0 }, { RD_RSHLDR, RD_RHAND, 0 },
    { RD_LHIP, RD_LELBOW, 0 }, { RD_RHIP, RD_RELBOW, 0 },
    { RD_LHIP, RD_RKNEE, 0 }, { RD_RHIP, RD_LKNEE, 0 },   /* hips: crossed */
    { RD_LKNEE, RD_RFOOT, 0 }, { RD_RKNEE, RD_LFOOT, 0 }, /* knees: crossed */
    { RD_LHIP, RD_LFOOT, 0 }, { RD_RHIP, RD_RFOOT, 0 },   /* no kneeling */
    { RD_LSHLDR, RD_LKNEE, 0 }, { RD_RSHLDR, RD_RKNEE, 0 },
    { RD_LFOOT, RD_RFOOT, 0 },
    { RD_LKNEE, RD_LFOOT, 1 }, { RD_RKNEE, RD_RFOOT, 1 },
    { RD_LHIP, RD_LKNEE, 1 }, { RD_RHIP, RD_RKNEE, 1 },
    { RD_LELBOW, RD_LHAND, 1 }, { RD_RELBOW, RD_RHAND, 1 },
    { RD_LSHLDR, RD_LELBOW, 1 }, { RD_RSHLDR, RD_RELBOW, 1 },
    { RD_HEAD, RD_STERNUM, 1 },
    { RD_LSHLDR, RD_LHIP, 1 }, { RD_RSHLDR, RD_RHIP, 1 },
    { RD_LHIP, RD_RHIP, 1 },
    { RD_LSHLDR, RD_RHIP, 1 }, { RD_RSHLDR, RD_LHIP, 1 }, /* the cross brace */
    { RD_STERNUM, RD_LSHLDR, 1 }, { RD_STERNUM, RD_RSHLDR, 1 },
    { RD_LSHLDR, RD_RSHLDR, 1 },
};
_Static_assert(sizeof woody_layout / sizeof woody_layout[0] == RAGDOLL_POINTS,
               "scene table and ragdoll layout disagree");
_Static_assert(sizeof woody_links / sizeof woody_links[0] == RAGDOLL_LINKS,
               "scene table and ragdoll links disagree");

static void ragdoll(sim_world *w, vec2 sternum, scalar scale)
{
    uint8_t base = w->npoints;
    int i;
    world_begin_body(w, BODY_RAGDOLL);
    for (i = 0; i < RAGDOLL_POINTS; i++)
        world_add_point(w, at(sternum, scale, SC_INT(woody_layout[i][0]), SC_INT(woody_layout[i][1])),
                        sc_mul(i == RD_HEAD ? HEAD_RADIUS : BALL_RADIUS, scale));
    for (i = 0; i < RAGDOLL_LINKS; i++)
        world_add_link(w, (uint8_t)(base + woody_links[i][0]), (uint8_t)(base + woody_links[i][1]),
                       woody_links[i][2] ? STICK_RESTITUTION : STANCE_RESTITUTION);
}

void scene_build(sim_world *w, scene_id s, scalar scale)
{
    vec2 left = v2(SC_INT(START_LEFT_X), SC_INT(START_Y));
    vec2 right = v2(SC_INT(START_RIGHT_X), SC_INT(START_Y));
    int n = forms[s].n;
    world_clear(w, scale);
    switch ((scene_shape)forms[s].shape) {
    case SHAPE_RAGDOLL: {
        /* the sternum above the ground: legs and torso, a foot, the drop */
        scalar h = sc_mul(sc_add(SC_INT(RAGDOLL_DROP - woody_layout[RD_LFOOT][1]), BALL_RADIUS), scale);
        ragdoll(w, v2(SC_INT(WORLD_W / 2), h), scale);
        break;
    }
    case SHAPE_CHAIN:
        chain(w, BODY_SPRINGS, n, left, scale, SPRING_RESTITUTION);
        chain(w, BODY_STICKS, n, right, scale, STICK_RESTITUTION);
        break;
    case SHAPE_WHEEL:
        wheel(w, BODY_SPRINGS, n, left, scale, SPRING_RESTITUTION);
        wheel(w, BODY_STICKS, n, right, scale, STICK_RESTITUTION);
        break;
    }
}

/* The random impulse (docs/toy.md): every body is hit at a random angle in
 * [0, pi], upwards, at a random one of its balls, so that it flies off
 * spinning (and Woody is knocked over rather than lifted bodily). */
void scene_impulse(sim_world *w, rng_state *rng, scalar speed)
{
    int b;
    for (b = 0; b < w->nbodies; b++) {
        uint32_t a = (uint32_t)rng_range(rng, 0, (int32_t)(Q16_TURN / 2u));
        int at = (int)rng_range(rng, 0, w->body[b].npoints - 1);
        world_hit(w, b, at, v2(sc_mul(speed, sc_cos(a)), sc_mul(speed, sc_sin(a))));
    }
}
