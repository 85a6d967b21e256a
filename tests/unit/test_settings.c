/* test_settings.c: the solver's settings through hal/core_api.h, in the
 * three scalars at once as the compare page sets them: each one changes
 * the motion, the defaults give the firmware's run back bit for bit, and
 * a value outside what the core takes is refused and changes nothing. */
#include "test.h"
#include "../../hal/core_api.h"
#include "../../firmware/scene.h"

#include <string.h>

static const core_api *const cores[3] = { &core_api_q16, &core_api_float, &core_api_double };

#define FRAMES 240

/* The hash after FRAMES frames of the scene begun, with an impulse at 60
 * (the wheels: a body of springs, which the springs' setting reaches). */
static uint32_t run(const core_api *c)
{
    uint32_t f;
    for (f = 1; f <= FRAMES; f++) c->step(f == 60 ? BTN_IMPULSE : 0);
    return c->hash();
}

/* A value of setting k far from its default: the low end of its range,
 * or the high end where the default is the low one. */
static int32_t other(const core_api *c, int k)
{
    core_setting_info info = c->setting_info(k);
    return c->setting_default(k) == info.lo ? info.hi : info.lo;
}

static void each_setting_changes_the_motion(void)
{
    int k, i;
    for (i = 0; i < 3; i++) {
        uint32_t plain;
        cores[i]->init(1, SCENE_wheel5);
        plain = run(cores[i]);
        for (k = 0; k < CORE_SETTINGS; k++) {
            int32_t v = other(cores[i], k);
            cores[i]->init(1, SCENE_wheel5);
            CHECK_EQ(cores[i]->set(k, v), 0);
            CHECK_EQ(cores[i]->setting(k), v);
            CHECK_MSG(run(cores[i]) != plain, "%s: %s %ld moves as the default",
                      cores[i]->scalar, cores[i]->setting_info(k).word, (long)v);
        }
    }
}

static void the_defaults_give_the_firmwares_run_back(void)
{
    int k, i;
    for (i = 0; i < 3; i++) {
        uint32_t plain, again;
        cores[i]->init(1, SCENE_wheel5);
        plain = run(cores[i]);
        cores[i]->init(1, SCENE_wheel5);
        for (k = 0; k < CORE_SETTINGS; k++) CHECK_EQ(cores[i]->set(k, other(cores[i], k)), 0);
        cores[i]->defaults();
        for (k = 0; k < CORE_SETTINGS; k++) CHECK_EQ(cores[i]->setting(k), cores[i]->setting_default(k));
        CHECK_MSG(run(cores[i]) == plain, "%s: the defaults run otherwise", cores[i]->scalar);
        /* Each default given back by hand is the constant itself. */
        cores[i]->init(1, SCENE_wheel5);
        for (k = 0; k < CORE_SETTINGS; k++) {
            CHECK_EQ(cores[i]->set(k, other(cores[i], k)), 0);
            CHECK_EQ(cores[i]->set(k, cores[i]->setting_default(k)), 0);
        }
        again = run(cores[i]);
        CHECK_MSG(again == plain, "%s: the defaults set by hand run otherwise", cores[i]->scalar);
    }
}

static void a_value_out_of_range_is_refused(void)
{
    int k, i;
    for (i = 0; i < 3; i++) {
        const core_api *c = cores[i];
        c->init(1, SCENE_chain2);
        CHECK_EQ(c->set(k = 0, other(c, 0)), 0);
        for (k = 0; k < CORE_SETTINGS; k++) {
            core_setting_info info = c->setting_info(k);
            int32_t now = c->setting(k);
            CHECK_EQ(c->set(k, info.lo - 1), -1);
            CHECK_EQ(c->set(k, info.hi + 1), -1);
            CHECK_EQ(c->setting(k), now);
            CHECK_EQ(c->set(k, info.lo), 0);
            CHECK_EQ(c->set(k, info.hi), 0);
            CHECK_EQ(c->set(k, now), 0);
        }
        CHECK_EQ(c->set(-1, 1), -1);
        CHECK_EQ(c->set(CORE_SETTINGS, 1), -1);
        CHECK(c->setting_info(CORE_SETTINGS).word == NULL);
        /* The passes the brief's controls span: 1 to 32. */
        CHECK_EQ(c->setting_info(0).lo, 1);
        CHECK_EQ(c->setting_info(0).hi, 32);
        CHECK(strcmp(c->setting_info(0).word, "passes") == 0);
    }
}

/* Every setting at its extremes, in every scalar, keeps the world inside
 * the window and its numbers finite: the range is what the core takes. */
static void the_extremes_keep_the_world_in_the_window(void)
{
    int k, i, end, f, s;
    for (i = 0; i < 3; i++)
        for (k = 0; k < CORE_SETTINGS; k++)
            for (end = 0; end < 2; end++)
                for (s = 0; s < SCENE_COUNT; s += 3) {
                    const core_api *c = cores[i];
                    core_setting_info info = c->setting_info(k);
                    c->init(7, s);
                    CHECK_EQ(c->set(k, end ? info.hi : info.lo), 0);
                    for (f = 1; f <= 300; f++) c->step(f % 100 == 50 ? BTN_IMPULSE : 0);
                    for (f = 0; f < c->state().npoints; f++) {
                        core_ball b = c->ball(f);
                        CHECK_MSG(b.x >= b.r - 1e-3 && b.x <= 1024 - b.r + 1e-3 && b.y >= b.r - 1e-3 &&
                                      b.y <= 768 - b.r + 1e-3,
                                  "%s %s %ld, scene %d: ball %d at %g, %g", c->scalar, info.word,
                                  (long)(end ? info.hi : info.lo), s, f, b.x, b.y);
                    }
                }
}

TEST_SUITE(settings, TEST(each_setting_changes_the_motion), TEST(the_defaults_give_the_firmwares_run_back),
           TEST(a_value_out_of_range_is_refused), TEST(the_extremes_keep_the_world_in_the_window));
