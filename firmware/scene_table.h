/* scene_table.h: the scene table (the seven body types, in the original's
 * order) and the points, links and bodies each shape takes: data alone,
 * which the pool's capacities (pool.h) and the scenes (scene.h) expand. */
#ifndef BS_SCENE_TABLE_H
#define BS_SCENE_TABLE_H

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
/* And the shapes it draws: a ball a point and a piece a link, but Woody
 * draws his 17 sticks (not his springs) and two eyes. */
#define SHAPE_DRAWN_CHAIN(n) (SHAPE_POINTS_CHAIN(n) + SHAPE_LINKS_CHAIN(n))
#define SHAPE_DRAWN_WHEEL(n) (SHAPE_POINTS_WHEEL(n) + SHAPE_LINKS_WHEEL(n))
#define SHAPE_DRAWN_RAGDOLL(n) (SHAPE_POINTS_RAGDOLL(n) + 17 + 2)
#define SCENE_DRAWN_OF(shape, n) SHAPE_DRAWN_##shape(n)
#define SCENE_POINTS_OF(shape, n) SHAPE_POINTS_##shape(n)
#define SCENE_LINKS_OF(shape, n) SHAPE_LINKS_##shape(n)
#define SCENE_BODIES_OF(shape, n) SHAPE_BODIES_##shape(n)
#define RAGDOLL_POINTS SHAPE_POINTS_RAGDOLL(14)
#define RAGDOLL_LINKS SHAPE_LINKS_RAGDOLL(14)

#endif
