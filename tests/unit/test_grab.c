/* test_grab.c: the pointer's grab and throw: what a press takes hold of, a
 * chain hanging from one ball, a throw, the window's hold, what lets go,
 * and Woody lifted by the head and dropped. */
#include "test.h"
#include "../../firmware/game.h"
#include "../../firmware/config.h"
#include "../../host/units.h"

#include <math.h>

static game g;

static const sim_point *pt(int i) { return &g.world.pt[i]; }

static void run(int frames)
{
    while (frames-- > 0) game_step(&g, 0);
}

/* Moves the held pointer from where it is to (x, y) over n frames. */
static void drag_to(double x, double y, int n)
{
    double x0 = units(g.pointer_at.x), y0 = units(g.pointer_at.y);
    int k;
    for (k = 1; k <= n; k++) {
        game_point_world(&g, v2(from_units(x0 + (x - x0) * k / n), from_units(y0 + (y - y0) * k / n)), 1);
        game_step(&g, 0);
    }
}

/* Presses the pointer on point i where it is now. */
static void press_on(int i)
{
    game_point_world(&g, pt(i)->pos, 1);
    game_step(&g, 0);
}

static void release(void)
{
    game_point_world(&g, g.pointer_at, 0);
    game_step(&g, 0);
}

static void a_press_grabs_the_nearest_ball_within_reach(void)
{
    const sim_point *p;
    game_init(&g, 1, SCENE_chain3);
    run(120);
    p = pt(4); /* the middle ball of the stick chain */
    /* A little off its centre, within twice its radius: that ball. */
    game_point_world(&g, v2(sc_add(p->pos.x, SC_INT(30)), p->pos.y), 1);
    game_step(&g, 0);
    CHECK_EQ(g.world.grabbed, 4);
    release();
    CHECK_EQ(g.world.grabbed, WORLD_NONE);
    /* Empty sky: nothing. */
    game_point_world(&g, v2(SC_INT(512), SC_INT(700)), 1);
    game_step(&g, 0);
    CHECK_EQ(g.world.grabbed, WORLD_NONE);
    /* Just beyond twice the radius: nothing either. */
    release();
    game_point_world(&g, v2(sc_add(pt(4)->pos.x, SC_INT(41)), pt(4)->pos.y), 1);
    game_step(&g, 0);
    CHECK_EQ(g.world.grabbed, WORLD_NONE);
    /* Dragging the pointer onto a ball while pressed does not grab it: only
     * a press does. */
    game_point_world(&g, pt(4)->pos, 1);
    game_step(&g, 0);
    CHECK_EQ(g.world.grabbed, WORLD_NONE);
}

static void a_chain_held_by_one_end_hangs_straight_down(void)
{
    int i;
    game_init(&g, 1, SCENE_chain4);
    run(120);
    press_on(4); /* the stick chain's first ball */
    CHECK_EQ(g.world.grabbed, 4);
    drag_to(683, 700, 60);
    run(900); /* the swing dies out */
    CHECK_NEAR(units(pt(4)->pos.x), 683, 1e-3);
    CHECK_NEAR(units(pt(4)->pos.y), 700, 1e-3);
    for (i = 5; i < 8; i++) {
        double dx = units(pt(i)->pos.x) - units(pt(i - 1)->pos.x);
        double dy = units(pt(i)->pos.y) - units(pt(i - 1)->pos.y);
        /* Each ball under the one above, a link length down. The swing dies
         * out until the settle hold stops it: a link at angle t off the
         * vertical pulls its ball back by about g sin t a frame, and below
         * SIM_SETTLE that is held still, so a link may rest up to
         * L SIM_SETTLE / g across (2.9 units on a 150-unit link). The
         * length is the stick's, within 0.1%. */
        double across = CHAIN_LINK_LENGTH * units(SIM_SETTLE) / units(SIM_GRAVITY);
        CHECK_MSG(fabs(dx) <= across && fabs(-dy - CHAIN_LINK_LENGTH) <= 0.15,
                  "ball %d: %.3f across (at most %.3f), %.3f down", i, dx, across, -dy);
    }
    /* The spring chain, left alone, lies on the floor all the while. */
    CHECK(units(pt(0)->pos.y) < 30 && units(pt(3)->pos.y) < 30);
}

static void a_throw_keeps_the_pointers_motion(void)
{
    double vx, vy;
    game_init(&g, 1, SCENE_chain2);
    run(120);
    press_on(2);
    CHECK_EQ(g.world.grabbed, 2);
    drag_to(500, 400, 40);
    drag_to(700, 400, 20); /* 10 units a frame to the right */
    release();
    vx = units(sc_sub(pt(2)->pos.x, pt(2)->old.x));
    vy = units(sc_sub(pt(2)->pos.y, pt(2)->old.y));
    CHECK_MSG(vx > 5, "thrown right at 10 units a frame, moving %.3f, %.3f", vx, vy);
    run(10);
    CHECK(units(pt(2)->pos.x) > 700);
    /* A throw faster than the speed cap is capped like any motion: the
     * step moves the ball by the cap at most (a copy stepped without the
     * stick passes, which then correct its position as any other's), and
     * it keeps that much of the throw. */
    game_init(&g, 1, SCENE_chain2);
    run(120);
    press_on(2);
    drag_to(300, 300, 30);
    drag_to(900, 300, 2);
    release();
    {
        sim_world free_flight = g.world;
        world_step(&free_flight, 0);
        vx = units(sc_sub(free_flight.pt[2].pos.x, free_flight.pt[2].old.x));
        CHECK_MSG(vx <= units(SIM_MAX_SPEED), "a throw at 300 units a frame steps %.6f a frame", vx);
    }
    run(1);
    vx = units(sc_sub(pt(2)->pos.x, pt(2)->old.x));
    CHECK_MSG(vx > 0.9 * units(SIM_MAX_SPEED), "a throw at 300 units a frame moves %.3f a frame", vx);
}

static void the_window_holds_a_grabbed_ball(void)
{
    const sim_point *p;
    game_init(&g, 1, SCENE_wheel5);
    run(120);
    press_on(6);
    CHECK_EQ(g.world.grabbed, 6);
    p = pt(6);
    drag_to(1000, 760, 30);
    game_point_world(&g, v2(SC_INT(1300), SC_INT(900)), 1); /* off the window altogether */
    run(60);
    CHECK(units(p->pos.x) <= WORLD_W - units(p->radius) + 1e-4 && units(p->pos.y) <= WORLD_H - units(p->radius) + 1e-4);
    CHECK_NEAR(units(p->pos.x), WORLD_W - units(p->radius), 1e-4);
    game_point_world(&g, v2(SC_INT(-200), SC_INT(-100)), 1);
    run(60);
    CHECK_NEAR(units(p->pos.x), units(p->radius), 1e-4);
    CHECK_NEAR(units(p->pos.y), units(p->radius), 1e-4);
}

static void scale_and_scene_changes_drop_the_grab(void)
{
    static const uint32_t press[] = { BTN_SCALE_DOWN, BTN_SCALE_UP, BTN_NEXT, BTN_RESTART };
    int i;
    for (i = 0; i < 4; i++) {
        game_init(&g, 1, SCENE_chain3);
        if (press[i] == BTN_SCALE_UP) game_step(&g, BTN_SCALE_DOWN);
        run(120);
        press_on(3);
        CHECK_EQ(g.world.grabbed, 3);
        game_step(&g, press[i]);
        CHECK_MSG(g.world.grabbed == WORLD_NONE, "button %#x left ball %d held", (unsigned)press[i], g.world.grabbed);
        /* The pointer still pressed grabs nothing until pressed again. */
        game_point_world(&g, pt(3)->pos, 1);
        run(5);
        CHECK_EQ(g.world.grabbed, WORLD_NONE);
    }
}

static void the_hash_covers_the_pointer(void)
{
    static game a;
    uint32_t h;
    game_init(&g, 1, SCENE_chain2);
    run(60);
    a = g;
    h = game_hash(&g);
    game_point_world(&a, v2(SC_INT(10), SC_INT(10)), 0);
    CHECK(game_hash(&a) != h);
    a = g;
    game_point_world(&a, g.pointer_at, 1);
    CHECK(game_hash(&a) != h);
    a = g;
    world_grab(&a.world, 1, g.pointer_at);
    CHECK(game_hash(&a) != h);
}

static int standing_near_the_middle(double scale)
{
    const sim_point *lf = pt(RD_LFOOT), *rf = pt(RD_RFOOT), *head = pt(RD_HEAD), *st = pt(RD_STERNUM);
    double r = units(lf->radius);
    double feet = units(lf->pos.y) > units(rf->pos.y) ? units(lf->pos.y) : units(rf->pos.y);
    return units(lf->pos.y) - r <= r && units(rf->pos.y) - r <= r && units(head->pos.y) - feet >= 250.0 * scale &&
           fabs(units(st->pos.x) - WORLD_W / 2.0) <= 200;
}

static void woody_lifted_by_the_head_and_dropped_gets_up(void)
{
    int level;
    for (level = 0; level < SCALE_LEVELS; level++) {
        uint32_t seed;
        int ok = 0;
        for (seed = 1; seed <= 10; seed++) {
            double scale = units(scene_scale(level)), top;
            int f, stood = 0, k, lifted;
            game_init(&g, seed, SCENE_ragdoll);
            for (k = 0; k < level; k++) game_step(&g, BTN_SCALE_DOWN);
            run(90);
            press_on(RD_HEAD);
            CHECK_EQ(g.world.grabbed, RD_HEAD);
            top = WORLD_H - units(pt(RD_HEAD)->radius);
            drag_to(300, top, 60); /* up to the top, off to one side */
            /* held 2 s: he hangs, and does not fling himself out of the hand */
            lifted = 1;
            for (f = 0; f < 120; f++) {
                game_step(&g, 0);
                lifted &= units(pt(RD_HEAD)->pos.y) >= top - 1e-3;
            }
            CHECK_MSG(lifted, "scale level %d seed %u: the head left the hand", level, (unsigned)seed);
            CHECK(units(pt(RD_LFOOT)->pos.y) > 100 * scale); /* dangling */
            release();
            for (f = 0; f < 1200 && !stood; f++) {
                game_step(&g, 0);
                stood = standing_near_the_middle(scale);
            }
            ok += stood;
            if (!stood)
                fprintf(stderr, "    scale level %d seed %u: not standing in the middle 20 s after the drop\n",
                        level, (unsigned)seed);
        }
        fprintf(stderr, "    scale level %d: %d of 10 seeds up in the middle\n", level, ok);
        CHECK_MSG(ok >= 9, "scale level %d: %d of 10 seeds stood up in the middle after the drop", level, ok);
    }
}

TEST_SUITE(grab, TEST(a_press_grabs_the_nearest_ball_within_reach), TEST(a_chain_held_by_one_end_hangs_straight_down),
           TEST(a_throw_keeps_the_pointers_motion), TEST(the_window_holds_a_grabbed_ball),
           TEST(scale_and_scene_changes_drop_the_grab), TEST(the_hash_covers_the_pointer),
           TEST(woody_lifted_by_the_head_and_dropped_gets_up));
