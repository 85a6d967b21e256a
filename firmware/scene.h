/* scene.h: the scene table (the seven body types, in the original's order) and
 * the pool capacities derived from it at compile time. */
#ifndef BS_SCENE_H
#define BS_SCENE_H

#include <stdint.h>
#include "scalar.h"
#include "rng.h"

/* X(id, label, shape, n): every scene of the toy in the order "next" walks
 * through them, with the name scripts and --scene use (id), the name the
 * original shows (label), and its shape: a chain of n balls, a wheel of n
 * sides, or Woody. Chains and wheels come as a spring body and a stick body
 * side by side. */
#define SCENE_TABLE(X)                                                         \
    X(chain2, "Chain2", CHAIN, 2)                                              \
    X(chain3, "Chain3", CHAIN, 3)                                              \
    X(chain4, "Chain4", CHAIN, 4)                                              \
    X(wheel4, "Wheel4", WHEEL, 4)                                              \
    X(wheel5, "Wheel5", WHEEL, 5)                                              \
    X(wheel6, "Wheel6", WHEEL, 6)                                              \
    X(ragdoll, "RagDoll", RAGDOLL, 14)

typedef enum { SHAPE_CHAIN, SHAPE_WHEEL, SHAPE_RAGDOLL } scene_shape;

/* A scene's points, links and bodies, from its shape and n. */
#define SHAPE_POINTS_CHAIN(n) (2 * (n))
#define SHAPE_LINKS_CHAIN(n) (2 * ((n) - 1))
#define SHAPE_BODIES_CHAIN(n) 2
#define SHAPE_POINTS_WHEEL(n) (2 * ((n) + 1))   /* rim points and the hub */
#define SHAPE_LINKS_WHEEL(n) (2 * 2 * (n))      /* rim and spokes */
#define SHAPE_BODIES_WHEEL(n) 2
#define SHAPE_POINTS_RAGDOLL(n) (n)             /* Woody's 14 points */
#define SHAPE_LINKS_RAGDOLL(n) 32               /* 17 sticks, 15 stance springs */
#define SHAPE_BODIES_RAGDOLL(n) 1
#define SCENE_POINTS_OF(shape, n) SHAPE_POINTS_##shape(n)
#define SCENE_LINKS_OF(shape, n) SHAPE_LINKS_##shape(n)
#define SCENE_BODIES_OF(shape, n) SHAPE_BODIES_##shape(n)
#define RAGDOLL_POINTS SHAPE_POINTS_RAGDOLL(14)
#define RAGDOLL_LINKS SHAPE_LINKS_RAGDOLL(14)

#define SCENE_ID(id, label, shape, n) SCENE_##id,
typedef enum { SCENE_TABLE(SCENE_ID) SCENE_COUNT } scene_id;
#undef SCENE_ID

/* The largest scene sizes the pool: sizeof a union of one char array per
 * scene is the maximum, and it is a constant expression. */
#define SCENE_POINTS(id, label, shape, n) char id[SCENE_POINTS_OF(shape, n)];
#define SCENE_LINKS(id, label, shape, n) char id[SCENE_LINKS_OF(shape, n)];
#define SCENE_BODIES(id, label, shape, n) char id[SCENE_BODIES_OF(shape, n)];
union scene_max_points { SCENE_TABLE(SCENE_POINTS) };
union scene_max_links { SCENE_TABLE(SCENE_LINKS) };
union scene_max_bodies { SCENE_TABLE(SCENE_BODIES) };
#undef SCENE_POINTS
#undef SCENE_LINKS
#undef SCENE_BODIES
#define POOL_POINTS ((int)sizeof(union scene_max_points))
#define POOL_LINKS ((int)sizeof(union scene_max_links))
#define POOL_BODIES ((int)sizeof(union scene_max_bodies))

struct sim_world;

/* The scene's name as the original writes it ("Chain2" ... "RagDoll"). */
const char *scene_label(scene_id s);
/* The scale factor of a level (config.h: 1, 4/5, 16/25), and its label. */
scalar scene_scale(int level);
const char *scene_scale_label(int level);
/* Empties the world and builds scene s at the given scale (1, 4/5, 16/25). */
void scene_build(struct sim_world *w, scene_id s, scalar scale);
/* Puts body b's rim back in order round its hub if it is a stick wheel of
 * scene s whose rim a hand has knotted; returns whether it did. */
int scene_untangle(struct sim_world *w, scene_id s, int b);
/* The toy's random impulse: every body hit, `speed` units per frame. */
void scene_impulse(struct sim_world *w, rng_state *rng, scalar speed);

#endif
