/* core_api.h: the toy's core as a table of functions, for a platform that
 * runs it in more than one scalar: the same firmware sources built once per
 * scalar (hal/core_api.c), each build's names kept to itself, only its
 * table left global (core_api_q16, core_api_float, core_api_double). Every
 * type here is the same in every build: positions come out as doubles in
 * world units, and a script's pointer goes in as Q16.16. */
#ifndef BS_CORE_API_H
#define BS_CORE_API_H

#include <stdint.h>
#include "../firmware/io.h"

/* The help's lines, as game.h counts them (checked in core_api.c). */
#define CORE_HELP_LINES (1 + BUTTON_COUNT)
#define CORE_HELP_CHARS 32
/* The scales, config.h's SCALE_LEVELS (checked there too). */
#define CORE_SCALE_LEVELS 3
/* The solver's settings (io.h SETTING_TABLE). */
#define CORE_SETTINGS SETTING_COUNT

/* What the settings' table (io.h) says of one: its word, the decimals of
 * its unit, the range the core takes and a key's step; word NULL for no
 * such setting. */
typedef struct {
    const char *word;
    int decimals;
    int32_t lo, hi, step;
} core_setting_info;

typedef struct {
    uint8_t quit, screenshot;
    uint8_t sound;          /* sound_id, the loudest of the frame */
} core_events;

/* What the platform's loop reads of the game between steps. */
typedef struct {
    uint32_t frame;         /* frames stepped since init */
    uint32_t held;          /* buttons held in the last step */
    int scene;              /* scene_id */
    int scale_level;        /* 0: 1, 1: 4/5, 2: 16/25 */
    int help;               /* the help shown */
    int held_ball;          /* the ball the pointer holds, or 255 */
    int nbodies, npoints;
} core_state;

/* One ball: its body, its place in the body, its centre and radius in
 * world units (y up). */
typedef struct {
    int body, index;
    double x, y, r;
} core_ball;

typedef struct {
    const char *scalar;     /* "q16", "float" or "double" */
    void (*init)(uint32_t seed, int scene);
    core_events (*step)(uint32_t buttons);
    /* game_point: at pixel p of d (NULL: no pointer); or at a world place
     * in Q16.16 units, as scripts give it; or let go where it is. */
    void (*point)(const display *d, const pointer *p);
    void (*point_world)(int32_t x, int32_t y, int down);
    void (*release)(void);
    void (*draw)(const display *d);
    void (*redraw)(void);
    void (*help_style)(keys_id keys, int overlay);
    int (*help_lines)(char lines[CORE_HELP_LINES][CORE_HELP_CHARS]);
    void (*sound)(int16_t *samples);
    uint32_t (*hash)(void);
    core_state (*state)(void);
    /* Ball i of the world, 0 <= i < npoints, in body order. */
    core_ball (*ball)(int i);
    /* The worst stick's error: the largest |length - rest| over the
     * sticks (restitution 1), world units. */
    double (*stick_error)(void);
    const char *(*scene_label)(int scene);
    const char *(*scale_label)(int level);
    /* The solver's settings (io.h SETTING_TABLE, in its units): one's
     * value, its default (config.h), setting it (0, or -1 refused: out of
     * the table's range, nothing changed), and all back to the defaults.
     * They hold across restarts and scenes; init starts at the defaults. */
    int32_t (*setting)(int which);
    int32_t (*setting_default)(int which);
    int (*set)(int which, int32_t value);
    void (*defaults)(void);
    core_setting_info (*setting_info)(int which);
} core_api;



extern const core_api core_api_q16, core_api_float, core_api_double;

#endif
