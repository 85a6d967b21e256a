/* game.h: the toy as a platform's main loop drives it: init with a seed, one
 * 60 Hz step given the buttons held, draw; requests come back as events. */
#ifndef BS_GAME_H
#define BS_GAME_H

#include <stdint.h>
#include "world.h"
#include "scene.h"
#include "ragdoll.h"
#include "io.h"
#include "render.h"
#include "sound.h"

typedef struct {
    sim_world world;
    ragdoll_ai ai;
    rng_state rng;
    uint32_t frame;         /* frames stepped since init */
    uint32_t held;          /* buttons held last frame, to see presses */
    uint8_t scene;          /* scene_id */
    uint8_t scale_level;    /* 0: 1, 1: 4/5, 2: 16/25 */
    uint8_t help;           /* the help shown */
    uint8_t keys;           /* keys_id: the keys the help names */
    uint8_t help_overlay;   /* game_draw draws the help (else the platform) */
    uint8_t pointer_down;   /* the pointer pressed, this frame and the last */
    uint8_t pointer_was_down;
    vec2 pointer_at;        /* where, in world units */
    render_memory drawn;    /* the last frame drawn, to draw only changes */
    sound_voice voice;      /* the sound playing */
    sim_settings settings;  /* the solver's, as the platform set them */
} game;

typedef struct {
    uint8_t quit, screenshot;
    uint8_t sound;          /* sound_id, the loudest of the frame */
} game_events;

/* Starts scene `first` with the PRNG seeded; the help names the keyboard's
 * keys, drawn over the picture. */
void game_init(game *g, uint32_t seed, scene_id first);
game_events game_step(game *g, uint32_t buttons);

/* Setting `which` (io.h SETTING_TABLE) to `value`, in the table's unit,
 * from the next step on: 0, or -1 if the core does not take it (the
 * setting then stays as it was). game_init starts with the firmware's
 * (config.h), and so does game_defaults. */
int game_set(game *g, int which, int32_t value);
int32_t game_setting(const game *g, int which);
void game_defaults(game *g);

/* The pointer for the next game_step: pressed (or not) at pixel p of d,
 * mapped to the world as the drawing maps it; NULL: no pointer. A press
 * grabs the nearest ball within twice its radius, which then follows the
 * pointer until it is let go, and keeps its last motion (a throw). */
void game_point(game *g, const display *d, const pointer *p);
/* The same at a world position (units, y up), as scripts give it. */
void game_point_world(game *g, vec2 at, int down);
/* Draws what changed on d since the last game_draw (everything after init,
 * a new scene, a restart, a scale change, a new display size, or
 * game_redraw). */
void game_draw(game *g, const display *d);
/* The help: a title, then a line a button this platform has a key for,
 * the key and what it does (the key map, io.h: KEY_TABLE or PAD_TABLE). With overlay 0
 * game_draw never draws it, and the platform shows game_help_lines as it
 * likes (the terminal as text). */
#define GAME_HELP_LINES (1 + BUTTON_COUNT)
#define GAME_HELP_CHARS 32
void game_help_style(game *g, keys_id keys, int overlay);
/* The help's lines, each NUL-terminated; returns how many. */
int game_help_lines(const game *g, char lines[GAME_HELP_LINES][GAME_HELP_CHARS]);
/* Makes the next game_draw draw the whole frame. */
void game_redraw(game *g);
/* The sound of the frame just stepped, SOUND_FRAME samples into the
 * platform's buffer (silence but for the events game_step reported). */
void game_sound(game *g, int16_t *samples);

/* FNV-1a 32 over the simulation state, serialised value by value so that
 * every platform gets the same number for the same run: everything of the
 * game that shapes what comes next (frame, scene, scale level, PRNG, held
 * buttons, help flag, the AI's wait and content, the pointer and the ball
 * it holds, each point's positions). Left out, as the same run cannot
 * differ in them without differing in the above: what launch() rebuilds
 * from the scene and the scale level (radii, links, bodies, the world's
 * scale and widest ball), what each step recomputes before it is read
 * (body hits, the solve count, where the held ball is held), and what
 * the last drawing and the sound remember (they change pictures and
 * samples, never the run). The solver's settings are left out too, so
 * that a run at the defaults hashes as it always has: other settings show
 * in the positions from the next step on. */
uint32_t game_hash(const game *g);

#endif
