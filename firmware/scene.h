/* scene.h: the scene table (the seven body types, in the seed's order) and
 * the pool capacities derived from it at compile time. */
#ifndef BS_SCENE_H
#define BS_SCENE_H

#include <stdint.h>
#include "scalar.h"

#define CHAIN_POINTS(n) (n)
#define CHAIN_LINKS(n) ((n) - 1)
#define WHEEL_POINTS(n) ((n) + 1)   /* rim points and the hub */
#define WHEEL_LINKS(n) (2 * (n))    /* rim and spokes */
#define RAGDOLL_POINTS 14
#define RAGDOLL_LINKS 32            /* 17 sticks, 15 stance springs */

/* X(id, label, points, links, bodies): a spring body and a stick body for
 * every type but the ragdoll. */
#define SCENE_TABLE(X)                                                         \
    X(chain2, "Chain2", 2 * CHAIN_POINTS(2), 2 * CHAIN_LINKS(2), 2)            \
    X(chain3, "Chain3", 2 * CHAIN_POINTS(3), 2 * CHAIN_LINKS(3), 2)            \
    X(chain4, "Chain4", 2 * CHAIN_POINTS(4), 2 * CHAIN_LINKS(4), 2)            \
    X(wheel4, "Wheel4", 2 * WHEEL_POINTS(4), 2 * WHEEL_LINKS(4), 2)            \
    X(wheel5, "Wheel5", 2 * WHEEL_POINTS(5), 2 * WHEEL_LINKS(5), 2)            \
    X(wheel6, "Wheel6", 2 * WHEEL_POINTS(6), 2 * WHEEL_LINKS(6), 2)            \
    X(ragdoll, "RagDoll", RAGDOLL_POINTS, RAGDOLL_LINKS, 1)

#define SCENE_ID(id, label, points, links, bodies) SCENE_##id,
typedef enum { SCENE_TABLE(SCENE_ID) SCENE_COUNT } scene_id;
#undef SCENE_ID

/* The largest scene sizes the pool: sizeof a union of one char array per
 * scene is the maximum, and it is a constant expression. */
#define SCENE_POINTS(id, label, points, links, bodies) char id[points];
#define SCENE_LINKS(id, label, points, links, bodies) char id[links];
#define SCENE_BODIES(id, label, points, links, bodies) char id[bodies];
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

/* The scene's name as the seed writes it ("Chain2" ... "RagDoll"). */
const char *scene_label(scene_id s);
/* The scale factor of a level (config.h: 1, 4/5, 16/25), and its label. */
scalar scene_scale(int level);
const char *scene_scale_label(int level);
/* Empties the world and builds scene s at the given scale (1, 4/5, 16/25). */
void scene_build(struct sim_world *w, scene_id s, scalar scale);

#endif
