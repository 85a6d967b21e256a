/* test_game.c: the toy as a main loop sees it: the pool's sizes, buttons,
 * scale, sounds, the state hash, and the band renderer on the host HAL. */
#include "test.h"
#include "../../firmware/game.h"
#include "../../firmware/scene.h"
#include "../../firmware/config.h"
#include "../../host/hal_host.h"

#include <stdlib.h>
#include <string.h>

static game g, h;

static void the_pool_fits_the_largest_scene_exactly(void)
{
    /* Independently of the table: Wheel6 is two wheels of 7 points and 12
     * links; the ragdoll has 14 points (docs/toy.md) and 32 links. */
    static const int points[SCENE_COUNT] = { 4, 6, 8, 10, 12, 14, 14 };
    static const int links[SCENE_COUNT] = { 2, 4, 6, 16, 20, 24, 32 };
    int s;
    CHECK_EQ(POOL_POINTS, 14);
    CHECK_EQ(POOL_LINKS, 32);
    CHECK_EQ(POOL_BODIES, 2);
    for (s = 0; s < SCENE_COUNT; s++) {
        game_init(&g, 1, (scene_id)s);
        CHECK_EQ(g.world.npoints, points[s]);
        CHECK_EQ(g.world.nlinks, links[s]);
        CHECK_EQ(g.world.nbodies, s == SCENE_ragdoll ? 1 : 2);
    }
}

static void next_walks_the_seed_order_and_wraps(void)
{
    static const char *const order[] = { "Chain2", "Chain3", "Chain4", "Wheel4", "Wheel5",
                                         "Wheel6", "RagDoll", "Chain2" };
    int i;
    game_init(&g, 1, SCENE_chain2);
    for (i = 0; i < 8; i++) {
        CHECK_MSG(strcmp(scene_label((scene_id)g.scene), order[i]) == 0, "step %d: %s, not %s", i,
                  scene_label((scene_id)g.scene), order[i]);
        game_step(&g, BTN_NEXT);
        game_step(&g, 0);
    }
}

static void a_held_button_acts_once(void)
{
    int i;
    game_init(&g, 1, SCENE_chain2);
    for (i = 0; i < 10; i++) game_step(&g, BTN_NEXT);
    CHECK_EQ(g.scene, SCENE_chain3);
    game_step(&g, 0);
    game_step(&g, BTN_NEXT);
    CHECK_EQ(g.scene, SCENE_chain4);
}

static void scale_steps_by_four_fifths_between_one_and_16_25(void)
{
    /* The scale (docs/toy.md, "Controls and scale"): down to 16/25 and no further, up to 1 and no further,
     * and each change relaunches the bodies at the new size. */
    static const int expect[] = { 1, 2, 2, 1, 0, 0 };
    static const uint32_t press[] = { BTN_SCALE_DOWN, BTN_SCALE_DOWN, BTN_SCALE_DOWN,
                                      BTN_SCALE_UP, BTN_SCALE_UP, BTN_SCALE_UP };
    int i;
    CHECK_NEAR((double)scene_scale(1) / 65536, 0.8, 1.0 / 65536);
    CHECK_NEAR((double)scene_scale(2) / 65536, 0.64, 1.0 / 65536);
    game_init(&g, 1, SCENE_wheel4);
    for (i = 0; i < 60; i++) game_step(&g, 0);
    for (i = 0; i < 6; i++) {
        sim_world fresh;
        game_step(&g, press[i]);
        game_step(&g, 0);
        CHECK_EQ(g.scale_level, expect[i]);
        if (i == 1 || i == 4) {
            /* two frames after a relaunch: as built at that scale, two steps on */
            scene_build(&fresh, SCENE_wheel4, scene_scale(expect[i]));
            world_step(&fresh, SIM_ITERATIONS);
            world_step(&fresh, SIM_ITERATIONS);
            CHECK(memcmp(fresh.pt, g.world.pt, sizeof fresh.pt[0] * fresh.npoints) == 0);
        }
    }
    /* sizes scale too: the wheel's radius at 16/25 */
    game_init(&g, 1, SCENE_wheel4);
    game_step(&g, BTN_SCALE_DOWN);
    game_step(&g, 0);
    game_step(&g, BTN_SCALE_DOWN);
    CHECK_NEAR((double)g.world.ln[4].rest / 65536, 0.64 * WHEEL_RADIUS, 0.01);
    CHECK_NEAR((double)g.world.pt[0].radius / 65536, 0.64 * 20, 0.001);
}

static void requests_come_back_as_events(void)
{
    game_events ev;
    game_init(&g, 1, SCENE_chain2);
    ev = game_step(&g, BTN_QUIT | BTN_SCREENSHOT);
    CHECK(ev.quit && ev.screenshot);
    ev = game_step(&g, BTN_QUIT | BTN_SCREENSHOT);
    CHECK(!ev.quit && !ev.screenshot);
    game_step(&g, BTN_HELP);
    CHECK(g.help);
    game_step(&g, 0);
    game_step(&g, BTN_HELP);
    CHECK(!g.help);
}

/* Moves body b of g down by `units` (position and last position alike, so
 * it keeps its speed of zero): it then lands before the other body. */
static void lower_body(int b, int units)
{
    const sim_body *body = &g.world.body[b];
    int i;
    for (i = 0; i < body->npoints; i++) {
        sim_point *p = &g.world.pt[body->first_point + i];
        p->pos.y = sc_sub(p->pos.y, SC_INT(units));
        p->old.y = sc_sub(p->old.y, SC_INT(units));
    }
}

/* Chain3 falling from the start for two seconds, body `lowered` (or none, -1)
 * 200 units nearer the ground: the first sound, its frame and how many
 * bodies hit the ground hard enough to sound in it, and whether a Boing
 * and a Thump were heard at all. */
typedef struct { int frame, sound, bodies, boing, thump; } landing;

static landing land(int lowered)
{
    landing l = { -1, SOUND_NONE, 0, 0, 0 };
    int f, b;
    game_init(&g, 1, SCENE_chain3);
    if (lowered >= 0) lower_body(lowered, 200);
    for (f = 0; f < 120; f++) {
        game_events ev = game_step(&g, 0);
        if (ev.sound != SOUND_NONE && l.frame < 0) {
            l.frame = f;
            l.sound = ev.sound;
            for (b = 0; b < g.world.nbodies; b++) l.bodies += g.world.body[b].hit >= SOUND_MIN_SPEED;
        }
        l.boing |= ev.sound == SOUND_BOING;
        l.thump |= ev.sound == SOUND_THUMP;
    }
    return l;
}

static void landing_makes_the_material_sound(void)
{
    /* Body 0 is the spring chain, body 1 the stick chain, side by side at
     * one height: they land in the same frame, and the louder sound of the
     * two, the Boing, is the frame's. Lowered, either lands first alone and
     * is heard first with its own sound; the other's comes later. */
    landing both, springs, sticks;
    game_init(&g, 1, SCENE_chain3);
    CHECK(g.world.body[0].kind == BODY_SPRINGS && g.world.body[1].kind == BODY_STICKS);
    CHECK(SOUND_BOING > SOUND_THUMP);
    both = land(-1);
    springs = land(0);
    sticks = land(1);
    CHECK_MSG(both.frame > 0 && both.bodies == 2 && both.sound == SOUND_BOING,
              "side by side: sound %d at frame %d from %d bodies", both.sound, both.frame, both.bodies);
    CHECK_MSG(springs.frame > 0 && springs.frame < both.frame && springs.bodies == 1 &&
                  springs.sound == SOUND_BOING,
              "springs lowered: sound %d at frame %d from %d bodies (together: %d)", springs.sound,
              springs.frame, springs.bodies, both.frame);
    CHECK_MSG(springs.thump, "springs lowered: the sticks' Thump never came");
    CHECK_MSG(sticks.frame > 0 && sticks.frame < both.frame && sticks.bodies == 1 &&
                  sticks.sound == SOUND_THUMP,
              "sticks lowered: sound %d at frame %d from %d bodies (together: %d)", sticks.sound,
              sticks.frame, sticks.bodies, both.frame);
    CHECK_MSG(sticks.boing, "sticks lowered: the springs' Boing never came");
}

static uint32_t run_hash(uint32_t seed, scene_id s)
{
    int f;
    game_init(&g, seed, s);
    for (f = 1; f <= 600; f++) game_step(&g, f == 60 || f == 300 ? BTN_IMPULSE : 0);
    return game_hash(&g);
}

static void same_seed_same_hash_other_seeds_differ(void)
{
    int s;
    for (s = 0; s < SCENE_COUNT; s++) {
        uint32_t a = run_hash(5, (scene_id)s), b = run_hash(5, (scene_id)s), c = run_hash(6, (scene_id)s);
        CHECK_EQ(a, b);
        CHECK_MSG(a != c, "%s: seeds 5 and 6 gave the same hash %08x", scene_label((scene_id)s), a);
    }
}

static void the_hash_covers_the_state(void)
{
    /* Each field game_hash covers (game.h), changed alone in a running
     * ragdoll game, changes it: the last bit of each point coordinate, and
     * every field of the game and of Woody's AI. */
    uint32_t a;
    int f, i, field;
    game_init(&g, 1, SCENE_ragdoll);
    for (f = 0; f < 90; f++) game_step(&g, f == 30 ? BTN_IMPULSE : 0);
    a = game_hash(&g);
    memcpy(&h, &g, sizeof g);
    CHECK_EQ(game_hash(&h), a);
    for (i = 0; i < g.world.npoints; i++)
        for (field = 0; field < 4; field++) {
            memcpy(&h, &g, sizeof g);
            switch (field) {
            case 0: h.world.pt[i].pos.x += 1; break;
            case 1: h.world.pt[i].pos.y -= 1; break;
            case 2: h.world.pt[i].old.x -= 1; break;
            default: h.world.pt[i].old.y += 1; break;
            }
            CHECK_MSG(game_hash(&h) != a, "point %d, coordinate %d: same hash", i, field);
        }
    for (field = 0; field < 8; field++) {
        memcpy(&h, &g, sizeof g);
        switch (field) {
        case 0: h.frame++; break;
        case 1: h.scene = SCENE_wheel6; break;
        case 2: h.scale_level = 1; break;
        case 3: h.rng.s ^= 1u << 31; break;
        case 4: h.held ^= BTN_SCALE_DOWN; break;
        case 5: h.help = (uint8_t)!h.help; break;
        case 6: h.ai.wait = (int16_t)(h.ai.wait + 1); break;
        default: h.ai.content = (uint8_t)!h.ai.content; break;
        }
        CHECK_MSG(game_hash(&h) != a, "game field %d: same hash", field);
    }
}

/* The whole frame, whatever was drawn before. */
static void draw(void)
{
    display d = hal_display();
    game_redraw(&g);
    game_draw(&g, &d);
}

static rgb565 at(int x, int y) { return host_frame()[y * host_frame_width() + x]; }
static int red(rgb565 p) { return p >> 11; }
static int green(rgb565 p) { return (p >> 5) & 63; }
static int blue(rgb565 p) { return p & 31; }

static void frames_do_not_depend_on_the_band_height(void)
{
    static const int bands[] = { 1, 7, 16, 240 };
    rgb565 *first = malloc(320 * 240 * sizeof *first);
    int i;
    game_init(&g, 1, SCENE_ragdoll);
    game_step(&g, BTN_HELP);
    CHECK(first != NULL);
    for (i = 0; i < 4 && first; i++) {
        host_band_lines(bands[i]);
        CHECK(host_display_size(320, 240) >= 0);
        draw();
        if (i == 0) memcpy(first, host_frame(), 320 * 240 * sizeof *first);
        else CHECK_MSG(memcmp(first, host_frame(), 320 * 240 * sizeof *first) == 0,
                       "bands of %d lines drew another picture", bands[i]);
    }
    free(first);
    host_band_lines(8);
}

static void the_picture_shows_sky_ground_and_the_bodies(void)
{
    int sizes[][2] = { { 640, 480 }, { 97, 61 }, { 1, 1 }, { 800, 200 },
                       { 4096, 3072 }, { 4096, 1 }, { 1, 3072 }, { 333, 2011 } };
    int i, scene;
    /* any size draws, under ASan and UBSan: springs, sticks and Woody */
    for (scene = 0; scene < 2; scene++) {
        game_init(&g, 1, scene ? SCENE_ragdoll : SCENE_wheel4);
        for (i = 0; i < 90; i++) game_step(&g, i == 10 ? BTN_IMPULSE : 0); /* tumbling */
        for (i = 0; i < 8; i++) {
            CHECK(host_display_size(sizes[i][0], sizes[i][1]) >= 0);
            draw();
        }
    }
    game_init(&g, 1, SCENE_wheel4);
    CHECK(host_display_size(640, 480) >= 0);
    draw();
    /* sky at the top: blue above red */
    CHECK(blue(at(5, 5)) * 2 > red(at(5, 5)));
    /* ground at the bottom: green dominates */
    CHECK(green(at(5, 475)) > 2 * blue(at(5, 475)) && green(at(5, 475)) > red(at(5, 475)));
    {
        /* the wheels' hubs: 640 / 1024 px per unit, y flipped */
        int k;
        for (k = 0; k < 2; k++) {
            const sim_point *hub = &g.world.pt[k == 0 ? 4 : 9];
            int x = (int)((double)hub->pos.x / 65536 * 0.625);
            int y = (int)((768 - (double)hub->pos.y / 65536) * 0.625);
            rgb565 p = at(x, y);
            if (k == 0) /* steel: grey, all channels close */
                CHECK(abs(red(p) * 2 - green(p)) < 12 && abs(blue(p) - red(p)) < 6);
            else /* wood: red over blue */
                CHECK(red(p) > blue(p) + 6);
        }
    }
}

/* The help names this platform's keys beside what they do, and leaves out
 * the buttons it has no key for. */
static void the_help_names_the_platforms_keys(void)
{
    char lines[GAME_HELP_LINES][GAME_HELP_CHARS];
    int n, i;
    game_init(&g, 1, SCENE_chain2);
    n = game_help_lines(&g, lines);
    CHECK_EQ(n, 1 + BUTTON_COUNT);
    CHECK(strcmp(lines[0], "Ball and Spring Toy") == 0);
    CHECK(strcmp(lines[1], "h ? F1       this help") == 0);
    CHECK(strcmp(lines[4], "Space        impulse") == 0);
    CHECK(strcmp(lines[6], "Up           bigger") == 0);
    CHECK(strcmp(lines[8], "q Esc        quit") == 0);
    game_help_style(&g, KEYS_GAMEPAD, 1);
    n = game_help_lines(&g, lines);
    CHECK_EQ(n, 1 + BUTTON_COUNT - 2); /* no screenshot key, no quit */
    CHECK(strcmp(lines[1], "select 1s  this help") == 0);
    CHECK(strcmp(lines[3], "right      next body") == 0);
    for (i = 0; i < n; i++) {
        CHECK_MSG(strstr(lines[i], "quit") == NULL && strstr(lines[i], "screenshot") == NULL, "%s", lines[i]);
        /* A line fits the board's 128 pixels: 6 a character. */
        CHECK_MSG((int)strlen(lines[i]) * 6 <= 128, "'%s'", lines[i]);
    }
    game_help_style(&g, KEYS_WORDS, 1);
    n = game_help_lines(&g, lines);
    CHECK(strcmp(lines[5], "screenshot  screenshot") == 0);
}

TEST_SUITE(game, TEST(the_help_names_the_platforms_keys), TEST(the_pool_fits_the_largest_scene_exactly), TEST(next_walks_the_seed_order_and_wraps),
           TEST(a_held_button_acts_once), TEST(scale_steps_by_four_fifths_between_one_and_16_25),
           TEST(requests_come_back_as_events), TEST(landing_makes_the_material_sound),
           TEST(same_seed_same_hash_other_seeds_differ), TEST(the_hash_covers_the_state),
           TEST(frames_do_not_depend_on_the_band_height), TEST(the_picture_shows_sky_ground_and_the_bodies));
