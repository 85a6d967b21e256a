/* ragdoll.h: Woody's rule-based AI (docs/toy.md): predicates on where his
 * hands, elbows and feet are (woody_points.h names them); impulses as actions. */
#ifndef BS_RAGDOLL_H
#define BS_RAGDOLL_H

#include <stdint.h>
#include "world.h"
#include "rng.h"
#include "woody_points.h"

typedef enum {
    POSE_AIRBORNE,      /* nothing below touches: wait */
    POSE_STANDING,
    POSE_ON_LEFT_SIDE, POSE_ON_RIGHT_SIDE,
    POSE_TIPPING_LEFT, POSE_TIPPING_RIGHT,
    POSE_LYING          /* down some other way: on its back, head first */
} ragdoll_pose;

typedef enum {
    AI_NONE, AI_FLING, AI_HOP, AI_SHUFFLE, AI_OK
} ragdoll_action;

typedef struct {
    int16_t wait;       /* frames until the next attempt */
    uint8_t content;    /* standing in the middle: said Ok already */
} ragdoll_ai;

/* Woody's torso is a braced quadrilateral, and lengths alone cannot tell it
 * from its crossed twin: a blow that drives one hip past the other leaves
 * a knot whose sticks no relaxation brings back (the stress test found his
 * shoulder-to-hip sticks 14% long for good). Whichever way he faces, his
 * hips lie the way his shoulders do; after a step in which they do not,
 * they trade places and the relaxation takes it from there. Returns
 * whether it untwisted him. */
int ragdoll_untwist(sim_world *w, int b);

/* What Woody (body b of w) is doing now. */
ragdoll_pose ragdoll_pose_of(const sim_world *w, int b);

/* Start (or restart, after an outside impulse) the first-attempt wait. */
void ragdoll_ai_reset(ragdoll_ai *ai);
/* One frame of AI: when the wait is over, look and act. Returns what it did. */
ragdoll_action ragdoll_ai_step(ragdoll_ai *ai, sim_world *w, int b, rng_state *rng);

#endif
