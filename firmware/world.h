/* world.h: points, links and bodies in a static pool, and one physics step:
 * Verlet integration, edge collision, Gauss-Seidel relaxation. */
#ifndef BS_WORLD_H
#define BS_WORLD_H

#include <stdint.h>
#include "link.h"
#include "pool.h"
#include "io.h"

typedef enum { BODY_SPRINGS, BODY_STICKS, BODY_RAGDOLL } body_kind;

typedef struct {
    vec2 pos, old;   /* Verlet keeps the last position instead of a velocity */
    scalar radius;
} sim_point;

typedef enum { LINK_SPRING, LINK_STICK } link_kind;

typedef struct {
    uint8_t a, b;         /* point indices */
    uint8_t kind;         /* link_kind, from the restitution it was built with */
    scalar rest;          /* rest length d */
    link_inv inv_rest;    /* 1 / d, for the fast solve (link.h) */
    scalar restitution;   /* r: 1 for a stick, below 1 for a spring */
} sim_link;

typedef struct {
    uint8_t first_point, npoints, first_link, nlinks;
    uint8_t nsprings;     /* its first nsprings links are springs, the rest sticks */
    uint8_t kind;         /* body_kind */
    scalar hit;           /* fastest edge impact in the last step, units/frame */
} sim_body;

/* How the pointer's hand moves the ball it holds (world_grab). */
typedef enum {
    HAND_RIGID,   /* of infinite mass, at the speed cap straight for the pointer */
    HAND_LIMITED, /* of infinite mass, its motion changing by at most `accel` a
                   * frame, braking in time to stop at the pointer */
    HAND_SOFT     /* the same motion given to a ball that keeps its mass: the
                   * passes move it like any other */
} hand_kind;

typedef struct {
    uint8_t kind;         /* hand_kind */
    scalar accel;         /* units per frame per frame per axis at scale 1 */
    uint8_t passes;       /* the held body's stick passes at most; 0: the
                           * solver's iterations */
    uint8_t strained;     /* a stick of the held ball strained after the
                           * last step: the hand then speeds up no more */
    uint8_t yielding;     /* the walls the hand gives way to in this step's
                           * passes, 0 for none (world/step.c) */
    vec2 motion;          /* a hand of infinite mass: its motion in the last
                           * step, which pushes on the ball do not change */
} sim_hand;

typedef struct sim_world {
    sim_point pt[POOL_POINTS];
    sim_link ln[POOL_LINKS];
    sim_body body[POOL_BODIES];
    uint8_t npoints, nlinks, nbodies;
    scalar scale;         /* 1, 4/5 or 16/25: scales gravity */
    uint16_t solves;      /* link solves in the last step: its cost */
    scalar widest;        /* the largest ball's radius (world_add_point) */
    uint8_t grabbed;      /* the point a pointer holds, or WORLD_NONE */
    vec2 grab_at;         /* where it holds it */
    sim_hand hand;        /* how it follows (config.h SIM_HAND) */
} sim_world;

#define WORLD_NONE 255u

_Static_assert(POOL_POINTS <= 255 && POOL_LINKS <= 255, "indices are uint8_t");

void world_clear(sim_world *w, scalar scale);
/* Builders: open a body, add its points and links, and it closes itself as
 * the next body opens. Links take the current distance as rest length. */
void world_begin_body(sim_world *w, body_kind kind);
uint8_t world_add_point(sim_world *w, vec2 p, scalar radius);
void world_add_link(sim_world *w, uint8_t a, uint8_t b, scalar restitution);

/* How a frame's links are relaxed. Springs are soft: one pass per frame,
 * before the sticks, gives them a stiffness that does not depend on how
 * many passes the sticks get (their restitution is then per frame). The
 * original's model relaxes them in every pass with the sticks, which makes
 * their stiffness 1 - (1 - r)^n for n passes; it is kept for the labs. */
typedef struct {
    uint8_t iterations;   /* Gauss-Seidel passes over the sticks */
    uint8_t solve;        /* LINK_FAST or LINK_EXACT (config.h) */
    uint8_t springs;      /* SPRINGS_ONCE or SPRINGS_EACH_PASS (config.h) */
    uint8_t substeps;     /* Verlet steps per frame, each with its passes;
                           * pos - old is then one substep's motion */
    scalar still;         /* a pass that moves no end by more than this, in
                           * units per axis per frame, is the last; 0: every pass
                           * that still moves something */
    scalar gravity;       /* units per frame per frame at scale 1 */
    scalar damping;       /* share of the motion kept per frame, at most 1 */
    scalar settle;        /* motion per frame held still (settle); 0: none */
    /* The methods the lab weighs against the plain passes (config.h),
     * read only where they are built in (world/lab_methods.c, the lab's
     * builds: WORLD_LAB_METHODS); elsewhere the plain passes take every
     * frame whatever these say: */
    uint8_t sweep;        /* SWEEP_FORWARD, or SWEEP_ALTERNATE: every other
                           * pass runs the links backwards (symmetric
                           * Gauss-Seidel) */
    uint8_t walls;        /* WALLS_EACH_LINK: each link update keeps its
                           * ends inside, what the wall holds back going to
                           * the other end; WALLS_EACH_PASS: Jakobsen's, the
                           * balls put back inside after each pass */
    uint8_t wall_mass;    /* a ball that met a wall this step weighs this
                           * many times the others in its links (mass
                           * scaling); 0 or 1: no scaling; WALL_MASS_INFINITE */
    uint8_t extra;        /* passes beyond `iterations`, taken only while
                           * the last pass moved an end by more than residual */
    scalar heavy_above;   /* wall_mass, shock: a ball at a wall counts when
                           * it moves this fast or faster (units per frame
                           * per axis, scaled); 0: every ball at a wall */
    scalar residual;      /* extra: units per axis per frame */
    uint8_t shock;        /* SHOCK_NONE; in a step with a ball at a wall
                           * (moving at heavy_above or faster): SHOCK_FIRST
                           * or SHOCK_LAST, one pass from the wall outwards
                           * (world/lab_methods.c lab_pass_shock) before the passes or after
                           * passes that did not converge; SHOCK_ORDER, the
                           * passes in that order; SHOCK_EVERY, every pass
                           * such a pass */
    scalar over;          /* successive over-relaxation of the sticks: each
                           * correction times this (below 2); 0: none */
    scalar rigid;         /* Woody's impacts as a rigid body's before the
                           * passes (world/rigid.c rigid_impact), from a rigid
                           * motion this many units per frame into a wall,
                           * scaled; 0: none */
    scalar still_ragdoll; /* `still` for Woody's passes */
} sim_solver;

/* One frame: move every point, bounce it off the edges, then relax the
 * links; the relaxation never moves a ball out of the window. */
void world_solve(sim_world *w, const sim_solver *s);
/* The firmware's solver (config.h) with `iterations` passes. */
sim_solver world_solver(int iterations);
/* world_solve with world_solver(iterations). */
void world_step(sim_world *w, int iterations);

/* The settings a platform may change as the toy runs (io.h SETTING_TABLE,
 * config.h their defaults): each as given, in the table's unit, and what
 * the world makes of them: the solver every frame takes, and the
 * restitution of the spring bodies' springs (Woody's muscles keep theirs:
 * he stands on them). */
typedef struct {
    int32_t value[SETTING_COUNT];
    sim_solver solver;
    scalar springs;
} sim_settings;

/* The firmware's settings, config.h's constants. */
void world_settings_default(sim_settings *s);
/* Setting `which` to `value`: 0, or -1 if the core does not take it (out
 * of the table's range, or no such setting), s then unchanged. */
int world_settings_set(sim_settings *s, int which, int32_t value);
/* The spring bodies' springs to the settings' restitution (after a
 * build, and when the setting changes). */
void world_apply_springs(sim_world *w, const sim_settings *s);

/* Grabs `point` and holds it at `at` (it goes there inside the window, as
 * w->hand says: with the firmware's hand as a point of infinite mass whose
 * motion changes by a bounded step a frame, so that the relaxation can carry
 * the body along), until world_release; its motion then carries on. */
void world_grab(sim_world *w, int point, vec2 at);
void world_release(sim_world *w);

/* The body point `point` belongs to (the bodies' points run in order). */
int world_body_of(const sim_world *w, int point);

/* A point's velocity in units per frame: Verlet's pos - old. */
vec2 world_velocity(const sim_world *w, int point);

/* An impulse under Verlet: move the old position against it, so that the
 * velocity changes by dv units per frame. */
void world_push(sim_world *w, int point, vec2 dv);
/* The centre of body b (all points weigh the same) and its velocity. */
vec2 world_centre(const sim_world *w, int b);
vec2 world_centre_velocity(const sim_world *w, int b);

/* Add a rigid motion to body b: each point's velocity changes by
 * v + spin x (p - centre), spin in radians per frame, counter-clockwise. */
void world_push_rigid(sim_world *w, int b, vec2 v, scalar spin);

/* A blow to point `point` of body b, changing its momentum by n dv (n the
 * body's point count) as a rigid body would take it: the centre speeds up
 * by dv, and the body spins by (r x n dv) / I, r the point's arm from the
 * centre and I the sum of the squared arms. Each axis of dv is capped at
 * the speed cap (SIM_MAX_SPEED, scaled). A body held by a hand of infinite
 * mass only spins, about the held ball, arms and I from there. */
void world_hit(sim_world *w, int b, int point, vec2 dv);

#endif
