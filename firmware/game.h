/* game.h: the toy as a platform's main loop drives it: init with a seed, one
 * 60 Hz step given the buttons held, draw; requests come back as events. */
#ifndef BS_GAME_H
#define BS_GAME_H

#include <stdint.h>
#include "world.h"
#include "ragdoll.h"
#include "../hal/hal.h"

typedef struct {
    sim_world world;
    ragdoll_ai ai;
    q16_rng rng;
    uint32_t frame;         /* frames stepped since init */
    uint32_t held;          /* buttons held last frame, to see presses */
    uint8_t scene;          /* scene_id */
    uint8_t scale_level;    /* 0: 1, 1: 4/5, 2: 16/25 */
    uint8_t help;           /* overlay shown */
} game;

typedef struct {
    uint8_t quit, screenshot;
    uint8_t sound;          /* hal_sound_id, the loudest of the frame */
} game_events;

void game_init(game *g, uint32_t seed, scene_id first);
game_events game_step(game *g, uint32_t buttons);
void game_draw(const game *g, const hal_display_info *d);

/* The scale factor of a level: 1, 4/5, 16/25. */
scalar game_scale(int level);

/* FNV-1a 32 over the simulation state, serialised value by value so that
 * every platform gets the same number for the same run: everything of the
 * game that shapes what comes next (frame, scene, scale level, PRNG, held
 * buttons, help flag, the AI's wait and content, each point's positions).
 * Left out, as the same run cannot differ in them without differing in
 * the above: what launch() rebuilds from the scene and the scale level
 * (radii, links, bodies, the world's scale and widest ball), and what each
 * step recomputes before it is read (body hits, the solve count). */
uint32_t game_hash(const game *g);

#endif
