/* pool.h: the capacities of the world's static pool (world.h), sized at
 * compile time by the largest scene of the table (scene_table.h). */
#ifndef BS_POOL_H
#define BS_POOL_H

#include "scene_table.h"

/* sizeof a union of one char array per scene is the largest, and it is a
 * constant expression. */
#define POOL_SCENE_POINTS(id, label, shape, n) char id[SCENE_POINTS_OF(shape, n)];
#define POOL_SCENE_LINKS(id, label, shape, n) char id[SCENE_LINKS_OF(shape, n)];
#define POOL_SCENE_BODIES(id, label, shape, n) char id[SCENE_BODIES_OF(shape, n)];
#define POOL_SCENE_DRAWN(id, label, shape, n) char id[SCENE_DRAWN_OF(shape, n)];
union pool_max_points { SCENE_TABLE(POOL_SCENE_POINTS) };
union pool_max_links { SCENE_TABLE(POOL_SCENE_LINKS) };
union pool_max_bodies { SCENE_TABLE(POOL_SCENE_BODIES) };
union pool_max_drawn { SCENE_TABLE(POOL_SCENE_DRAWN) };
#undef POOL_SCENE_POINTS
#undef POOL_SCENE_LINKS
#undef POOL_SCENE_BODIES
#undef POOL_SCENE_DRAWN
#define POOL_POINTS ((int)sizeof(union pool_max_points))
#define POOL_LINKS ((int)sizeof(union pool_max_links))
#define POOL_BODIES ((int)sizeof(union pool_max_bodies))
/* The shapes the drawing makes of the largest scene (balls, sticks or
 * springs, eyes): what a frame holds while it is drawn. */
#define POOL_SHAPES ((int)sizeof(union pool_max_drawn))

#endif
