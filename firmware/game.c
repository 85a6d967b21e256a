/* game.c: buttons to actions (help, restart, next, impulse, scale), the
 * ragdoll's AI, sounds, and the state hash that proves runs repeat. */
#include "game.h"
#include "scene.h"
#include "render.h"
#include "config.h"

static const scalar scales[SCALE_LEVELS] = { SC_INT(1), SC_RATIO(4, 5), SC_RATIO(16, 25) };

scalar game_scale(int level) { return scales[level]; }

static void launch(game *g)
{
    scene_build(&g->world, (scene_id)g->scene, scales[g->scale_level]);
    ragdoll_ai_reset(&g->ai);
}

void game_init(game *g, uint32_t seed, scene_id first)
{
    q16_rng_seed(&g->rng, seed);
    g->frame = 0;
    g->held = 0;
    g->scene = (uint8_t)first;
    g->scale_level = 0;
    g->help = 0;
    launch(g);
}

/* Space (seed): every body is hit at a random angle in [0, pi], upwards,
 * at a random one of its balls, so that it flies off spinning (and Woody
 * is knocked over rather than lifted bodily). */
static void impulse(game *g)
{
    sim_world *w = &g->world;
    scalar speed = sc_mul(IMPULSE_SPEED, w->scale);
    int b;
    for (b = 0; b < w->nbodies; b++) {
        uint32_t a = (uint32_t)q16_rng_range(&g->rng, 0, (int32_t)(Q16_TURN / 2u));
        int at = (int)q16_rng_range(&g->rng, 0, w->body[b].npoints - 1);
        world_hit(w, b, at, v2(sc_mul(speed, sc_cos(a)), sc_mul(speed, sc_sin(a))));
    }
    ragdoll_ai_reset(&g->ai);
}

static uint8_t louder(uint8_t a, uint8_t b) { return a > b ? a : b; }

game_events game_step(game *g, uint32_t buttons)
{
    game_events ev = { 0, 0, HAL_SOUND_NONE };
    uint32_t pressed = buttons & ~g->held;
    sim_world *w = &g->world;
    int b;
    g->held = buttons;

    if (pressed & HAL_BTN_QUIT) ev.quit = 1;
    if (pressed & HAL_BTN_SCREENSHOT) ev.screenshot = 1;
    if (pressed & HAL_BTN_HELP) g->help = (uint8_t)!g->help;
    if (pressed & HAL_BTN_NEXT) {
        g->scene = (uint8_t)((g->scene + 1) % SCENE_COUNT);
        launch(g);
    } else if (pressed & HAL_BTN_RESTART) {
        launch(g);
    }
    /* Problem 5.1: 4/5 per press between 1 and 16/25, relaunching. */
    if ((pressed & HAL_BTN_SCALE_UP) && g->scale_level > 0) {
        g->scale_level--;
        launch(g);
    }
    if ((pressed & HAL_BTN_SCALE_DOWN) && g->scale_level < SCALE_LEVELS - 1) {
        g->scale_level++;
        launch(g);
    }
    if (pressed & HAL_BTN_IMPULSE) impulse(g);

    world_step(w, SIM_ITERATIONS);
    for (b = 0; b < w->nbodies; b++)
        if (w->body[b].kind == BODY_RAGDOLL) ragdoll_untwist(w, b);

    for (b = 0; b < w->nbodies; b++) {
        if (w->body[b].hit < sc_mul(SOUND_MIN_SPEED, w->scale)) continue;
        ev.sound = louder(ev.sound, w->body[b].kind == BODY_SPRINGS ? HAL_SOUND_BOING
                                    : w->body[b].kind == BODY_STICKS ? HAL_SOUND_THUMP
                                                                     : HAL_SOUND_OW);
    }
    for (b = 0; b < w->nbodies; b++) {
        if (w->body[b].kind != BODY_RAGDOLL) continue;
        switch (ragdoll_ai_step(&g->ai, w, b, &g->rng)) {
        case AI_FLING: ev.sound = louder(ev.sound, HAL_SOUND_UMPH); break;
        case AI_HOP:
        case AI_SHUFFLE: ev.sound = louder(ev.sound, HAL_SOUND_HOP); break;
        case AI_OK: ev.sound = louder(ev.sound, HAL_SOUND_OK); break;
        case AI_NONE: break;
        }
    }
    g->frame++;
    return ev;
}

void game_draw(const game *g, const hal_display_info *d)
{
    static const char *help[] = {
        "Ball and Spring Toy",
        "HELP        show or hide this",
        "RESTART     restart this body",
        "NEXT        next body type",
        "IMPULSE     random impulse",
        "SCREENSHOT  save a picture",
        "SCALE UP    bigger (to 1)",
        "SCALE DOWN  smaller (to 16/25)",
        "QUIT        leave the toy",
    };
    render_frame(&g->world, d, help, g->help ? (int)(sizeof help / sizeof help[0]) : 0);
}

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
    for (i = 0; i < w->npoints; i++) {
        h = fnv_word(h, sc_bits(w->pt[i].pos.x));
        h = fnv_word(h, sc_bits(w->pt[i].pos.y));
        h = fnv_word(h, sc_bits(w->pt[i].old.x));
        h = fnv_word(h, sc_bits(w->pt[i].old.y));
    }
    return h;
}
