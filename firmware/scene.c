/* scene.c: builders for chains, wheels and the ragdoll, shared by the toy,
 * the tests and the labs. Sizes are the seed's, times the scale factor. */
#include "scene.h"
#include "world.h"
#include "ragdoll.h"
#include "config.h"

#define SCENE_LABEL(id, label, points, links, bodies) label,
static const char *const labels[SCENE_COUNT] = { SCENE_TABLE(SCENE_LABEL) };
#undef SCENE_LABEL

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

/* Woody, from FACTS.md: torso 170, collar bone 90 wide and 40 high, pelvis 42
 * wide, limb segments 100, neck 78, elbows out 15, feet out 5. Offsets from
 * the sternum, x to the left limbs negative, in point order. */
static const int16_t woody_layout[RAGDOLL_POINTS][2] = {
    { 0, 78 },                  /* head: the neck */
    { 0, 0 },                   /* sternum */
    { -45, -40 }, { 45, -40 },  /* shoulders: collar bone 90 x 40 */
    { -60, -138 }, { 60, -138 },/* elbows: out 15, upper arm 100 */
    { -45, -238 }, { 45, -238 },/* hands: forearm 100 */
    { -21, -170 }, { 21, -170 },/* hips: torso 170, pelvis 42 */
    { -23, -270 }, { 23, -270 },/* knees: thigh 100 */
    { -26, -370 }, { 26, -370 },/* feet: shin 100, out 5 in all */
};

/* Bones are sticks; the stance springs hold the elbows, knees, hips, head
 * and feet in place so that it can stand. The leg springs cross from one leg
 * to the other: a spring along a straight limb (hip to foot, say) resists
 * bending only to second order, and he folded up under his own weight.
 * Those along the limbs stay for large bends: without them a hard landing
 * could fold his shins up behind him and leave him kneeling for good. */
static const uint8_t woody_links[RAGDOLL_LINKS][3] = {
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
    int n;
    world_clear(w, scale);
    if (s == SCENE_ragdoll) {
        /* the sternum above the ground: legs and torso, a foot, the drop */
        scalar h = sc_mul(sc_add(SC_INT(RAGDOLL_DROP - woody_layout[RD_LFOOT][1]), BALL_RADIUS), scale);
        ragdoll(w, v2(SC_INT(WORLD_W / 2), h), scale);
    } else if (s <= SCENE_chain4) {
        n = 2 + (int)(s - SCENE_chain2);
        chain(w, BODY_SPRINGS, n, left, scale, SPRING_RESTITUTION);
        chain(w, BODY_STICKS, n, right, scale, STICK_RESTITUTION);
    } else {
        n = 4 + (int)(s - SCENE_wheel4);
        wheel(w, BODY_SPRINGS, n, left, scale, SPRING_RESTITUTION);
        wheel(w, BODY_STICKS, n, right, scale, STICK_RESTITUTION);
    }
}
