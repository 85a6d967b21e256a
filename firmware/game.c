/* game.c: buttons to actions (help, restart, next, impulse, scale), the
 * ragdoll's AI, sounds, and the state hash that proves runs repeat. */
#include "game.h"
#include "scene.h"
#include "render.h"
#include "config.h"

static void launch(game *g)
{
    scene_build(&g->world, (scene_id)g->scene, scene_scale(g->scale_level));
    world_apply_springs(&g->world, &g->settings);
    ragdoll_ai_reset(&g->ai);
    render_forget(&g->drawn);
}

void game_init(game *g, uint32_t seed, scene_id first)
{
    rng_seed(&g->rng, seed);
    g->frame = 0;
    g->held = 0;
    g->scene = (uint8_t)first;
    g->scale_level = 0;
    g->help = 0;
    g->keys = KEYS_KEYBOARD;
    g->help_overlay = 1;
    g->pointer_down = 0;
    g->pointer_was_down = 0;
    g->pointer_at = v2(0, 0);
    sound_init(&g->voice);
    render_init(&g->drawn);
    world_settings_default(&g->settings);
    launch(g);
}

int game_set(game *g, int which, int32_t value)
{
    if (world_settings_set(&g->settings, which, value) < 0) return -1;
    world_apply_springs(&g->world, &g->settings);
    return 0;
}

int32_t game_setting(const game *g, int which)
{
    return which >= 0 && which < SETTING_COUNT ? g->settings.value[which] : 0;
}

void game_defaults(game *g)
{
    world_settings_default(&g->settings);
    world_apply_springs(&g->world, &g->settings);
}

static void impulse(game *g)
{
    scene_impulse(&g->world, &g->rng, sc_mul(IMPULSE_SPEED, g->world.scale));
    ragdoll_ai_reset(&g->ai);
}

static uint8_t louder(uint8_t a, uint8_t b) { return a > b ? a : b; }

void game_point_world(game *g, vec2 at, int down)
{
    g->pointer_at = at;
    g->pointer_down = (uint8_t)(down != 0);
}

void game_point(game *g, const display *d, const pointer *p)
{
    if (p) game_point_world(g, render_world_at(d, p->x, p->y), p->down);
    else g->pointer_down = 0;
}

/* The ball nearest to `at` whose centre is within twice its radius, or
 * WORLD_NONE. */
static int nearest_ball(const sim_world *w, vec2 at)
{
    int i, best = (int)WORLD_NONE;
    scalar best_d = 0;
    for (i = 0; i < w->npoints; i++) {
        scalar d = v2_len(v2_sub(w->pt[i].pos, at));
        if (d <= sc_add(w->pt[i].radius, w->pt[i].radius) && (best == (int)WORLD_NONE || d < best_d)) {
            best = i;
            best_d = d;
        }
    }
    return best;
}

/* A press grabs, a release lets go (a relaunch has let go already); while
 * held, the ball is where the pointer is. Woody waits in a hand, and after
 * it starts over as after a knock. */
static void grab(game *g)
{
    sim_world *w = &g->world;
    int pressed = g->pointer_down && !g->pointer_was_down;
    g->pointer_was_down = g->pointer_down;
    if (pressed) {
        int i = nearest_ball(w, g->pointer_at);
        if (i != (int)WORLD_NONE) world_grab(w, i, g->pointer_at);
    }
    if (w->grabbed == WORLD_NONE) return;
    if (w->body[world_body_of(w, w->grabbed)].kind == BODY_RAGDOLL) ragdoll_ai_reset(&g->ai);
    if (g->pointer_down) world_grab(w, w->grabbed, g->pointer_at);
    else world_release(w);
}

game_events game_step(game *g, uint32_t buttons)
{
    game_events ev = { 0, 0, SOUND_NONE };
    uint32_t pressed = buttons & ~g->held;
    sim_world *w = &g->world;
    int b;
    g->held = buttons;

    if (pressed & BTN_QUIT) ev.quit = 1;
    if (pressed & BTN_SCREENSHOT) ev.screenshot = 1;
    if (pressed & BTN_HELP) g->help = (uint8_t)!g->help;
    if (pressed & BTN_NEXT) {
        g->scene = (uint8_t)((g->scene + 1) % SCENE_COUNT);
        launch(g);
    } else if (pressed & BTN_RESTART) {
        launch(g);
    }
    /* The scale of the original's exercise (docs/toy.md, "Controls and
     * scale"): 4/5 per press between 1 and 16/25, relaunching. */
    if ((pressed & BTN_SCALE_UP) && g->scale_level > 0) {
        g->scale_level--;
        launch(g);
    }
    if ((pressed & BTN_SCALE_DOWN) && g->scale_level < SCALE_LEVELS - 1) {
        g->scale_level++;
        launch(g);
    }
    if (pressed & BTN_IMPULSE) impulse(g);
    grab(g);

    world_solve(w, &g->settings.solver);
    scene_repair(w, (scene_id)g->scene);

    for (b = 0; b < w->nbodies; b++) {
        if (w->body[b].hit < sc_mul(SOUND_MIN_SPEED, w->scale)) continue;
        ev.sound = louder(ev.sound, w->body[b].kind == BODY_SPRINGS ? SOUND_BOING
                                    : w->body[b].kind == BODY_STICKS ? SOUND_THUMP
                                                                     : SOUND_OW);
    }
    for (b = 0; b < w->nbodies; b++) {
        if (w->body[b].kind != BODY_RAGDOLL) continue;
        switch (ragdoll_ai_step(&g->ai, w, b, &g->rng)) {
        case AI_FLING: ev.sound = louder(ev.sound, SOUND_UMPH); break;
        case AI_HOP:
        case AI_SHUFFLE: ev.sound = louder(ev.sound, SOUND_HOP); break;
        case AI_OK: ev.sound = louder(ev.sound, SOUND_OK); break;
        case AI_NONE: break;
        }
    }
    g->frame++;
    sound_start(&g->voice, (sound_id)ev.sound);
    return ev;
}

void game_help_style(game *g, keys_id keys, int overlay)
{
    g->keys = (uint8_t)keys;
    g->help_overlay = (uint8_t)(overlay != 0);
}

static int length(const char *s)
{
    int n = 0;
    while (s[n]) n++;
    return n;
}

/* Appends s to line at *n, within GAME_HELP_CHARS - 1 characters. */
static void append(char *line, int *n, const char *s)
{
    while (*s && *n < GAME_HELP_CHARS - 1) line[(*n)++] = *s++;
    line[*n] = '\0';
}

/* The keys of button b the help names on this kind of platform (the key
 * map, io.h), one space between two, into line. */
static void button_keys(char *line, keys_id keys, int b)
{
    /* The keyboard's rows for buttons alone, each as the help names it:
     * the help has no line for the loop's keys or the settings'. */
#define HELP_ROW(kind, name, key, shown) HELP_ROW_##kind(name, shown)
#define HELP_ROW_BUTTON(name, shown) { BUTTON_INDEX_##name, shown },
#define HELP_ROW_LOOP(name, shown)
#define HELP_ROW_LESS(name, shown)
#define HELP_ROW_MORE(name, shown)
    static const struct { uint8_t button; const char *shown; } keyboard[] = { KEY_TABLE(HELP_ROW) };
#undef HELP_ROW
#undef HELP_ROW_BUTTON
#undef HELP_ROW_LOOP
#undef HELP_ROW_LESS
#undef HELP_ROW_MORE
#define PAD_NAME(name, key, shown) [BUTTON_INDEX_##name] = (shown),
    static const char *const pad[BUTTON_COUNT] = { PAD_TABLE(PAD_NAME) };
#undef PAD_NAME
    int i, len = 0;
    if (keys == KEYS_GAMEPAD) {
        if (pad[b]) append(line, &len, pad[b]);
        return;
    }
    for (i = 0; i < (int)(sizeof keyboard / sizeof keyboard[0]); i++) {
        if (keyboard[i].button != b || !keyboard[i].shown[0]) continue;
        if (len) append(line, &len, " ");
        append(line, &len, keyboard[i].shown);
    }
}

int game_help_lines(const game *g, char lines[GAME_HELP_LINES][GAME_HELP_CHARS])
{
#define BUTTON_DOES(name, word, does) does,
    static const char *const does[BUTTON_COUNT] = { BUTTON_TABLE(BUTTON_DOES) };
#undef BUTTON_DOES
#define BUTTON_WORD(name, word, does) word,
    static const char *const words[BUTTON_COUNT] = { BUTTON_TABLE(BUTTON_WORD) };
#undef BUTTON_WORD
    /* Quitting comes last in the help, as it does in a menu. */
    static const uint8_t order[BUTTON_COUNT] = {
        BUTTON_INDEX_HELP, BUTTON_INDEX_RESTART, BUTTON_INDEX_NEXT, BUTTON_INDEX_IMPULSE,
        BUTTON_INDEX_SCREENSHOT, BUTTON_INDEX_SCALE_UP, BUTTON_INDEX_SCALE_DOWN, BUTTON_INDEX_QUIT,
    };
    char key[BUTTON_COUNT][GAME_HELP_CHARS];
    int i, n = 1, col = 0;
    for (i = 0; i < BUTTON_COUNT; i++) {
        int len = 0;
        key[i][0] = '\0';
        if (g->keys == KEYS_WORDS) append(key[i], &len, words[i]);
        else button_keys(key[i], (keys_id)g->keys, i);
        if (length(key[i]) > col) col = length(key[i]);
    }
    i = 0;
    append(lines[0], &i, "Ball and Spring Toy");
    for (i = 0; i < BUTTON_COUNT; i++) {
        int b = order[i], len = 0;
        if (!key[b][0]) continue; /* no key for it here */
        lines[n][0] = '\0';
        append(lines[n], &len, key[b]);
        while (len < col + 2) append(lines[n], &len, " ");
        append(lines[n], &len, does[b]);
        n++;
    }
    return n;
}

void game_draw(game *g, const display *d)
{
    char text[GAME_HELP_LINES][GAME_HELP_CHARS];
    const char *help[GAME_HELP_LINES];
    int i, n = 0;
    if (g->help && g->help_overlay) n = game_help_lines(g, text);
    for (i = 0; i < n; i++) help[i] = text[i];
    render_frame(&g->world, d, help, n, &g->drawn);
}

void game_redraw(game *g) { render_forget(&g->drawn); }

void game_sound(game *g, int16_t *samples) { sound_fill(&g->voice, samples, SOUND_FRAME); }

static uint32_t fnv_word(uint32_t h, uint32_t v)
{
    int i;
    for (i = 0; i < 4; i++) {
        h ^= (v >> (8 * i)) & 0xFFu;   /* little-endian bytes, on any target */
        h *= 16777619u;
    }
    return h;
}

uint32_t game_hash(const game *g)
{
    const sim_world *w = &g->world;
    uint32_t h = 2166136261u;
    int i;
    h = fnv_word(h, g->frame);
    h = fnv_word(h, g->scene);
    h = fnv_word(h, g->scale_level);
    h = fnv_word(h, g->rng.s);
    h = fnv_word(h, g->held);       /* the next press is what is not held */
    h = fnv_word(h, g->help);
    h = fnv_word(h, (uint32_t)(int32_t)g->ai.wait);
    h = fnv_word(h, g->ai.content); /* decides whether he says Ok again */
    h = fnv_word(h, g->pointer_down | (uint32_t)g->pointer_was_down << 1 | (uint32_t)g->world.grabbed << 8);
    h = fnv_word(h, sc_bits(g->pointer_at.x));
    h = fnv_word(h, sc_bits(g->pointer_at.y));
    for (i = 0; i < w->npoints; i++) {
        h = fnv_word(h, sc_bits(w->pt[i].pos.x));
        h = fnv_word(h, sc_bits(w->pt[i].pos.y));
        h = fnv_word(h, sc_bits(w->pt[i].old.x));
        h = fnv_word(h, sc_bits(w->pt[i].old.y));
    }
    return h;
}
