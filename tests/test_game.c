/* test_game.c: the toy as a main loop sees it: the pool's sizes, buttons,
 * scale, sounds, the state hash, and the band renderer on the host HAL. */
#include "test.h"
#include "../firmware/game.h"
#include "../firmware/scene.h"
#include "../firmware/config.h"
#include "../host/hal_host.h"

#include <stdlib.h>
#include <string.h>

static game g, h;

static void the_pool_fits_the_largest_scene_exactly(void)
{
    /* Independently of the table: Wheel6 is two wheels of 7 points and 12
     * links; the ragdoll has 14 points (FACTS.md) and 32 links. */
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
        game_step(&g, HAL_BTN_NEXT);
        game_step(&g, 0);
    }
}

static void a_held_button_acts_once(void)
{
    int i;
    game_init(&g, 1, SCENE_chain2);
    for (i = 0; i < 10; i++) game_step(&g, HAL_BTN_NEXT);
    CHECK_EQ(g.scene, SCENE_chain3);
    game_step(&g, 0);
    game_step(&g, HAL_BTN_NEXT);
    CHECK_EQ(g.scene, SCENE_chain4);
}

static void scale_steps_by_four_fifths_between_one_and_16_25(void)
{
    /* Problem 5.1: down to 16/25 and no further, up to 1 and no further,
     * and each change relaunches the bodies at the new size. */
    static const int expect[] = { 1, 2, 2, 1, 0, 0 };
    static const uint32_t press[] = { HAL_BTN_SCALE_DOWN, HAL_BTN_SCALE_DOWN, HAL_BTN_SCALE_DOWN,
                                      HAL_BTN_SCALE_UP, HAL_BTN_SCALE_UP, HAL_BTN_SCALE_UP };
    int i;
    CHECK_NEAR((double)game_scale(1) / 65536, 0.8, 1.0 / 65536);
    CHECK_NEAR((double)game_scale(2) / 65536, 0.64, 1.0 / 65536);
    game_init(&g, 1, SCENE_wheel4);
    for (i = 0; i < 60; i++) game_step(&g, 0);
    for (i = 0; i < 6; i++) {
        sim_world fresh;
        game_step(&g, press[i]);
        game_step(&g, 0);
        CHECK_EQ(g.scale_level, expect[i]);
        if (i == 1 || i == 4) {
            /* two frames after a relaunch: as built at that scale, two steps on */
            scene_build(&fresh, SCENE_wheel4, game_scale(expect[i]));
            world_step(&fresh, SIM_ITERATIONS);
            world_step(&fresh, SIM_ITERATIONS);
            CHECK(memcmp(fresh.pt, g.world.pt, sizeof fresh.pt[0] * fresh.npoints) == 0);
        }
    }
    /* sizes scale too: the wheel's radius at 16/25 */
    game_init(&g, 1, SCENE_wheel4);
    game_step(&g, HAL_BTN_SCALE_DOWN);
    game_step(&g, 0);
    game_step(&g, HAL_BTN_SCALE_DOWN);
    CHECK_NEAR((double)g.world.ln[4].rest / 65536, 0.64 * WHEEL_RADIUS, 0.01);
    CHECK_NEAR((double)g.world.pt[0].radius / 65536, 0.64 * 20, 0.001);
}

static void requests_come_back_as_events(void)
{
    game_events ev;
    game_init(&g, 1, SCENE_chain2);
    ev = game_step(&g, HAL_BTN_QUIT | HAL_BTN_SCREENSHOT);
    CHECK(ev.quit && ev.screenshot);
    ev = game_step(&g, HAL_BTN_QUIT | HAL_BTN_SCREENSHOT);
    CHECK(!ev.quit && !ev.screenshot);
    game_step(&g, HAL_BTN_HELP);
    CHECK(g.help);
    game_step(&g, 0);
    game_step(&g, HAL_BTN_HELP);
    CHECK(!g.help);
}

static void landing_makes_the_material_sound(void)
{
    /* Falling from the start, the spring body lands first with a Boing or
     * the stick body with a Thump: both are heard within two seconds. */
    int f, boing = 0, thump = 0;
    game_init(&g, 1, SCENE_chain3);
    for (f = 0; f < 120; f++) {
        game_events ev = game_step(&g, 0);
        boing |= ev.sound == HAL_SOUND_BOING;
        thump |= ev.sound == HAL_SOUND_THUMP;
    }
    CHECK(boing || thump);
    CHECK(g.world.body[0].kind == BODY_SPRINGS && g.world.body[1].kind == BODY_STICKS);
}

static uint32_t run_hash(uint32_t seed, scene_id s)
{
    int f;
    game_init(&g, seed, s);
    for (f = 1; f <= 600; f++) game_step(&g, f == 60 || f == 300 ? HAL_BTN_IMPULSE : 0);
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
    /* One LSB anywhere in a point changes it. */
    uint32_t a;
    game_init(&g, 1, SCENE_chain2);
    a = game_hash(&g);
    memcpy(&h, &g, sizeof g);
    h.world.pt[3].old.y += 1;
    CHECK(game_hash(&h) != a);
    memcpy(&h, &g, sizeof g);
    h.world.pt[0].pos.x -= 1;
    CHECK(game_hash(&h) != a);
}

static void draw(void)
{
    hal_display_info d = hal_display();
    game_draw(&g, &d);
}

static hal_pixel at(int x, int y) { return host_frame()[y * host_frame_width() + x]; }
static int red(hal_pixel p) { return p >> 11; }
static int green(hal_pixel p) { return (p >> 5) & 63; }
static int blue(hal_pixel p) { return p & 31; }

static void frames_do_not_depend_on_the_band_height(void)
{
    static const int bands[] = { 1, 7, 16, 240 };
    hal_pixel *first = malloc(320 * 240 * sizeof *first);
    int i;
    game_init(&g, 1, SCENE_ragdoll);
    game_step(&g, HAL_BTN_HELP);
    CHECK(first != NULL);
    for (i = 0; i < 4 && first; i++) {
        host_band_lines(bands[i]);
        CHECK_EQ(host_display_size(320, 240), 0);
        draw();
        if (i == 0) memcpy(first, host_frame(), 320 * 240 * sizeof *first);
        else CHECK_MSG(memcmp(first, host_frame(), 320 * 240 * sizeof *first) == 0,
                       "bands of %d lines drew another picture", bands[i]);
    }
    free(first);
    host_band_lines(16);
}

static void the_picture_shows_sky_ground_and_the_bodies(void)
{
    int sizes[][2] = { { 640, 480 }, { 97, 61 }, { 1, 1 }, { 800, 200 },
                       { 4096, 3072 }, { 4096, 1 }, { 1, 3072 }, { 333, 2011 } };
    int i, scene;
    /* any size draws, under ASan and UBSan: springs, sticks and Woody */
    for (scene = 0; scene < 2; scene++) {
        game_init(&g, 1, scene ? SCENE_ragdoll : SCENE_wheel4);
        for (i = 0; i < 90; i++) game_step(&g, i == 10 ? HAL_BTN_IMPULSE : 0); /* tumbling */
        for (i = 0; i < 8; i++) {
            CHECK_EQ(host_display_size(sizes[i][0], sizes[i][1]), 0);
            draw();
        }
    }
    game_init(&g, 1, SCENE_wheel4);
    CHECK_EQ(host_display_size(640, 480), 0);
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
            hal_pixel p = at(x, y);
            if (k == 0) /* steel: grey, all channels close */
                CHECK(abs(red(p) * 2 - green(p)) < 12 && abs(blue(p) - red(p)) < 6);
            else /* wood: red over blue */
                CHECK(red(p) > blue(p) + 6);
        }
    }
}

TEST_SUITE(game, TEST(the_pool_fits_the_largest_scene_exactly), TEST(next_walks_the_seed_order_and_wraps),
           TEST(a_held_button_acts_once), TEST(scale_steps_by_four_fifths_between_one_and_16_25),
           TEST(requests_come_back_as_events), TEST(landing_makes_the_material_sound),
           TEST(same_seed_same_hash_other_seeds_differ), TEST(the_hash_covers_the_state),
           TEST(frames_do_not_depend_on_the_band_height), TEST(the_picture_shows_sky_ground_and_the_bodies));
