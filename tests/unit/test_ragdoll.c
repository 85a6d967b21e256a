/* test_ragdoll.c: Woody's AI. The acceptance test: after an impulse
 * at frame 60 he is standing near the middle by frame 1260, at every scale. */
#include "test.h"
#include "../../firmware/game.h"
#include "../../firmware/config.h"
#include "../../host/units.h"

#include <stdlib.h>

static game g;


static const sim_point *part(int i) { return &g.world.pt[g.world.body[0].first_point + i]; }

/* Standing as docs/toy.md defines it, measured here independently of the AI's
 * own predicates: both feet within one radius of the ground, the head at
 * least 250 units (times the scale) above them. */
static int standing_tall(double scale)
{
    const sim_point *lf = part(RD_LFOOT), *rf = part(RD_RFOOT), *head = part(RD_HEAD);
    double r = units(lf->radius);
    double feet = units(lf->pos.y) > units(rf->pos.y) ? units(lf->pos.y) : units(rf->pos.y);
    return units(lf->pos.y) - r <= r && units(rf->pos.y) - r <= r && units(head->pos.y) - feet >= 250.0 * scale;
}

/* The acceptance script, "1:scale_down[,3:scale_down],60:impulse": the
 * buttons for frame f when the scale goes `level` steps down. */
static uint32_t script(uint32_t f, int level)
{
    if ((f == 1 && level >= 1) || (f == 3 && level >= 2)) return BTN_SCALE_DOWN;
    return f == 60 ? BTN_IMPULSE : 0;
}

/* Runs the script to frame 1260 and judges the end. */
static int accepted(uint32_t seed, int level, double *sternum_off)
{
    uint32_t f;
    game_init(&g, seed, SCENE_ragdoll);
    for (f = 1; f <= 1260; f++) game_step(&g, script(f, level));
    *sternum_off = units(part(RD_STERNUM)->pos.x) - WORLD_W / 2.0;
    return g.scale_level == level && standing_tall(units(scene_scale(level))) &&
           *sternum_off <= 200 && *sternum_off >= -200;
}

static void stands_up_near_the_middle_at_every_scale(void)
{
    /* The acceptance is seeds 1..10; RAGDOLL_SEEDS=200 widens the
     * run to see the rate (the bound stays 9 in 10). */
    const char *env = getenv("RAGDOLL_SEEDS");
    uint32_t seeds = env && atoi(env) >= 10 ? (uint32_t)atoi(env) : 10;
    int level;
    for (level = 0; level < SCALE_LEVELS; level++) {
        uint32_t ok = 0, seed;
        for (seed = 1; seed <= seeds; seed++) {
            double off;
            int a = accepted(seed, level, &off);
            ok += a;
            if (!a) fprintf(stderr, "    scale level %d seed %u: not standing in the middle (sternum %+.1f)\n",
                            level, (unsigned)seed, off);
        }
        fprintf(stderr, "    scale level %d: %u of %u seeds standing near the middle\n", level,
                (unsigned)ok, (unsigned)seeds);
        CHECK_MSG(ok * 10 >= seeds * 9, "scale level %d: %u of %u seeds stood up near the middle", level,
                  (unsigned)ok, (unsigned)seeds);
    }
}

static void the_impulse_knocks_him_down_first(void)
{
    /* Without this the acceptance could pass by never falling: in most of
     * the seeds the blow at frame 60 must lay him low (head under 200
     * units, times the scale; standing it is at 468). */
    int level;
    for (level = 0; level < SCALE_LEVELS; level++) {
        uint32_t seed;
        int fell = 0;
        for (seed = 1; seed <= 10; seed++) {
            double lowest = 1e9, scale = units(scene_scale(level));
            uint32_t f;
            game_init(&g, seed, SCENE_ragdoll);
            for (f = 1; f <= 600; f++) {
                game_step(&g, script(f, level));
                if (f > 60 && units(part(RD_HEAD)->pos.y) < lowest) lowest = units(part(RD_HEAD)->pos.y);
            }
            fell += lowest < 200 * scale;
        }
        fprintf(stderr, "    scale level %d: knocked down in %d of 10 seeds\n", level, fell);
        CHECK_MSG(fell >= 5, "scale level %d: knocked down in only %d of 10 seeds", level, fell);
    }
}

TEST_SUITE(ragdoll, TEST(the_impulse_knocks_him_down_first), TEST(stands_up_near_the_middle_at_every_scale));
