/* core_api.c: one build of the core (firmware/game.h) behind the table of
 * core_api.h; compiled once per scalar, and the Makefile keeps only that
 * scalar's table global. Freestanding like the core: the host and the web
 * page link it alike. */
#include "core_api.h"
#include "../firmware/config.h"
#include "../firmware/game.h"
#include "../firmware/scene.h"

#if SCALAR == SCALAR_Q16
#define CORE_API core_api_q16
#elif SCALAR == SCALAR_FLOAT
#define CORE_API core_api_float
#else
#define CORE_API core_api_double
#endif

_Static_assert(CORE_HELP_LINES == GAME_HELP_LINES && CORE_HELP_CHARS == GAME_HELP_CHARS,
               "the help's lines are game.h's");
_Static_assert(CORE_SCALE_LEVELS == SCALE_LEVELS, "the scales are config.h's");

static game g;

static double units_of(scalar s)
{
#if SCALAR == SCALAR_Q16
    return (double)s / 65536.0;
#else
    return (double)s;
#endif
}


static core_events step(uint32_t buttons)
{
    game_events ev = game_step(&g, buttons);
    core_events out;
    out.quit = ev.quit;
    out.screenshot = ev.screenshot;
    out.sound = ev.sound;
    return out;
}

static void point(const display *d, const pointer *p) { game_point(&g, d, p); }
static void point_world(int32_t x, int32_t y, int down) { game_point_world(&g, v2(sc_from_q16(x), sc_from_q16(y)), down); }
static void release(void) { game_point_world(&g, g.pointer_at, 0); }
static void draw(const display *d) { game_draw(&g, d); }
static void redraw(void) { game_redraw(&g); }
static void help_style(keys_id keys, int overlay) { game_help_style(&g, keys, overlay); }
static int help_lines(char lines[CORE_HELP_LINES][CORE_HELP_CHARS]) { return game_help_lines(&g, lines); }
static void sound(int16_t *samples) { game_sound(&g, samples); }
static uint32_t hash(void) { return game_hash(&g); }

static core_state state(void)
{
    core_state s;
    s.frame = g.frame;
    s.held = g.held;
    s.scene = g.scene;
    s.scale_level = g.scale_level;
    s.help = g.help;
    s.held_ball = g.world.grabbed;
    s.nbodies = g.world.nbodies;
    s.npoints = g.world.npoints;
    return s;
}

static core_ball ball(int i)
{
    const sim_world *w = &g.world;
    const sim_point *p = &w->pt[i];
    core_ball out;
    int b = 0;
    while (b + 1 < w->nbodies && i >= w->body[b + 1].first_point) b++;
    out.body = b;
    out.index = i - w->body[b].first_point;
    out.x = units_of(p->pos.x);
    out.y = units_of(p->pos.y);
    out.r = units_of(p->radius);
    return out;
}

static double stick_error(void)
{
    const sim_world *w = &g.world;
    double worst = 0;
    int i;
    for (i = 0; i < w->nlinks; i++) {
        const sim_link *l = &w->ln[i];
        double dx, dy, e;
        if (l->restitution < STICK_RESTITUTION) continue;
        dx = units_of(w->pt[l->a].pos.x) - units_of(w->pt[l->b].pos.x);
        dy = units_of(w->pt[l->a].pos.y) - units_of(w->pt[l->b].pos.y);
        e = __builtin_sqrt(dx * dx + dy * dy) - units_of(l->rest);
        if (e < 0) e = -e;
        if (e > worst) worst = e;
    }
    return worst;
}

static const char *label(int scene) { return scene_label((scene_id)scene); }

static void init(uint32_t seed, int scene) { game_init(&g, seed, (scene_id)scene); }
static int32_t setting(int which) { return game_setting(&g, which); }
static int set(int which, int32_t value) { return game_set(&g, which, value); }
static void defaults(void) { game_defaults(&g); }

static int32_t setting_default(int which)
{
    sim_settings d;
    world_settings_default(&d);
    return which >= 0 && which < SETTING_COUNT ? d.value[which] : 0;
}

static core_setting_info setting_info(int which)
{
#define SETTING_INFO(name, word, decimals, lo, hi, step) { word, decimals, lo, hi, step },
    static const core_setting_info info[SETTING_COUNT] = { SETTING_TABLE(SETTING_INFO) };
#undef SETTING_INFO
    core_setting_info none = { 0, 0, 0, 0, 0 };
    return which >= 0 && which < SETTING_COUNT ? info[which] : none;
}

const core_api CORE_API = {
    SCALAR_NAME, init, step, point, point_world, release, draw, redraw, help_style, help_lines,
    sound, hash, state, ball, stick_error, label, scene_scale_label, setting, setting_default, set, defaults, setting_info,
};

