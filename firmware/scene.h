/* scene.h: the scenes of the toy (their table is scene_table.h): their
 * names, their scales, their builders, the random impulse, and the
 * repairs after a step. */
#ifndef BS_SCENE_H
#define BS_SCENE_H

#include <stdint.h>
#include "scalar.h"
#include "rng.h"
#include "scene_table.h"
#include "world.h"

typedef enum { SHAPE_CHAIN, SHAPE_WHEEL, SHAPE_RAGDOLL } scene_shape;

#define SCENE_ID(id, label, shape, n) SCENE_##id,
typedef enum { SCENE_TABLE(SCENE_ID) SCENE_COUNT } scene_id;
#undef SCENE_ID

/* The scene's name as the original writes it ("Chain2" ... "RagDoll"). */
const char *scene_label(scene_id s);
/* The scale factor of a level (config.h: 1, 4/5, 16/25), and its label. */
scalar scene_scale(int level);
const char *scene_scale_label(int level);
/* Empties the world and builds scene s at the given scale (1, 4/5, 16/25). */
void scene_build(sim_world *w, scene_id s, scalar scale);
/* Puts body b's rim back in order round its hub if it is a stick wheel of
 * scene s whose rim a hand has knotted; returns whether it did. */
int scene_untangle(sim_world *w, scene_id s, int b);
/* The repairs after a step, every knot of a body that no relaxation
 * undoes: Woody's twisted torso (ragdoll_untwist) and a stick wheel's
 * knotted rim (scene_untangle). game_step calls it after each step. */
void scene_repair(sim_world *w, scene_id s);
/* The toy's random impulse: every body hit, `speed` units per frame. */
void scene_impulse(sim_world *w, rng_state *rng, scalar speed);

#endif
