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
    int k;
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
     * it keeps that much of the throw. The hand speeds the ball up by
     * SIM_HAND_ACCEL a frame, so the pointer jumps 940 units ahead and the
     * ball, at the cap well before it gets there, is let go on the way (the
     * hand brakes as it nears the pointer). */
    game_init(&g, 1, SCENE_chain2);
    run(120);
    press_on(2);
    drag_to(60, 300, 30);
    run(60);
    game_point_world(&g, v2(SC_INT(1000), SC_INT(300)), 1);
    for (k = 0; k < 100 && units(pt(2)->pos.x) < 650; k++) game_step(&g, 0);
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

/* The worst stick of the scene's stick body (all of Woody's sticks) off its
 * length, relative. */
static double worst_stick(void);

/* Runs n frames with the pointer at (x, y), held; whether point i stayed
 * inside the window in every one, and the worst stick in any (*worst). */
static int held_inside(int i, double x, double y, int n, double *worst)
{
    int inside = 1;
    game_point_world(&g, v2(from_units(x), from_units(y)), 1);
    while (n-- > 0) {
        const sim_point *p = pt(i);
        game_step(&g, 0);
        inside = inside && units(p->pos.x) >= units(p->radius) - 1e-4 && units(p->pos.y) >= units(p->radius) - 1e-4 &&
                 units(p->pos.x) <= WORLD_W - units(p->radius) + 1e-4 && units(p->pos.y) <= WORLD_H - units(p->radius) + 1e-4;
        *worst = fmax(*worst, worst_stick());
    }
    return inside;
}

/* A pointer off the window holds the ball at its edge: a chain's end goes
 * into the corners. A wheel's rim ball cannot (its rim's corners are wider
 * than the window's): pressed there, it stops where the wheel meets the
 * walls, the wheel whole. */
static void the_window_holds_a_grabbed_ball(void)
{
    const sim_point *p;
    double worst = 0;
    game_init(&g, 1, SCENE_chain4);
    run(120);
    press_on(4);
    CHECK_EQ(g.world.grabbed, 4);
    p = pt(4);
    drag_to(1000, 760, 30);
    CHECK(held_inside(4, 1300, 900, 60, &worst)); /* off the window altogether */
    CHECK_NEAR(units(p->pos.x), WORLD_W - units(p->radius), 1e-4);
    CHECK_NEAR(units(p->pos.y), WORLD_H - units(p->radius), 1e-4);
    CHECK(held_inside(4, -200, -100, 90, &worst));
    CHECK_NEAR(units(p->pos.x), units(p->radius), 1e-4);
    CHECK_NEAR(units(p->pos.y), units(p->radius), 1e-4);
    CHECK_MSG(worst <= 0.05, "chain: sticks %.2f%% off", 100 * worst);

    worst = 0;
    game_init(&g, 1, SCENE_wheel5);
    run(120);
    press_on(6);
    CHECK_EQ(g.world.grabbed, 6);
    drag_to(1000, 760, 30);
    CHECK(held_inside(6, 1300, 900, 60, &worst));
    CHECK(held_inside(6, -200, -100, 90, &worst));
    CHECK_MSG(worst <= 0.05, "wheel: sticks %.2f%% off", 100 * worst);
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
            /* held 2 s after the half second the hand may take to get
             * there: he hangs, and does not fling himself out of the hand */
            lifted = 1;
            for (f = 0; f < 30 + 120; f++) {
                game_step(&g, 0);
                if (f >= 30) lifted &= units(pt(RD_HEAD)->pos.y) >= top - 1e-3;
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
        CHECK_MSG(ok == 10, "scale level %d: %d of 10 seeds stood up in the middle after the drop", level, ok);
    }
}

/* The hand catches up with a pointer that stops: within half a second of
 * the pointer's jump 150 units away, whatever it holds (Woody by the head,
 * a hand or a foot, a chain's ball, a wheel's), the ball is on the pointer
 * within 1e-3 units, and stays there. */
static void the_held_ball_reaches_a_still_pointer_within_half_a_second(void)
{
    static const struct { int scene, point; } held[] = {
        { SCENE_ragdoll, RD_HEAD }, { SCENE_ragdoll, RD_LHAND }, { SCENE_ragdoll, RD_RFOOT },
        { SCENE_chain4, 4 }, { SCENE_wheel6, 7 },
    };
    int k, f;
    for (k = 0; k < (int)(sizeof held / sizeof held[0]); k++) {
        double x, y, worst = 0;
        int reached = -1;
        game_init(&g, 1, (scene_id)held[k].scene);
        run(120);
        press_on(held[k].point);
        CHECK_EQ(g.world.grabbed, held[k].point);
        x = units(pt(held[k].point)->pos.x);
        y = units(pt(held[k].point)->pos.y) + 150;
        game_point_world(&g, v2(from_units(x), from_units(y)), 1);
        for (f = 1; f <= 90; f++) {
            double d;
            game_step(&g, 0);
            d = hypot(units(pt(held[k].point)->pos.x) - x, units(pt(held[k].point)->pos.y) - y);
            if (reached < 0 && d <= 1e-3) reached = f;
            if (reached >= 0) worst = fmax(worst, d);
        }
        CHECK_MSG(reached >= 0 && reached <= 30, "scene %d point %d: on the pointer after %d frames",
                  held[k].scene, held[k].point, reached);
        CHECK_MSG(worst <= 1e-3, "scene %d point %d: %.4f units off the pointer once there", held[k].scene,
                  held[k].point, worst);
    }
}

/* The worst stick of the scene's stick body (all of Woody's sticks) off its
 * length, relative. */
static double worst_stick(void)
{
    const sim_world *w = &g.world;
    double worst = 0;
    int i;
    for (i = 0; i < w->nlinks; i++) {
        const sim_link *l = &w->ln[i];
        double dx, dy;
        if (l->kind != LINK_STICK) continue;
        dx = units(w->pt[l->a].pos.x) - units(w->pt[l->b].pos.x);
        dy = units(w->pt[l->a].pos.y) - units(w->pt[l->b].pos.y);
        worst = fmax(worst, fabs(sqrt(dx * dx + dy * dy) - units(l->rest)) / units(l->rest));
    }
    return worst;
}

/* Near a wall the hand gives way only to what the wall pushes, not to what
 * hangs from it: Woody held by a hand under the top left corner, his body
 * swinging along the left wall and his feet up at the ceiling, with the
 * pointer then 150 units higher, still there: the hand is on it within
 * half a second and stays (it used to give way to his weight and stop
 * short, 29 units off at scale 1), at every scale. */
static void the_held_ball_reaches_a_still_pointer_near_a_corner(void)
{
    int level, k, f;
    for (level = 0; level < SCALE_LEVELS; level++) {
        double worst = 0;
        int reached = -1;
        game_init(&g, 1, SCENE_ragdoll);
        for (k = 0; k < level; k++) game_step(&g, BTN_SCALE_DOWN);
        run(120);
        press_on(RD_LHAND);
        CHECK_EQ(g.world.grabbed, RD_LHAND);
        drag_to(120, 550, 60);
        run(120);
        game_point_world(&g, v2(SC_INT(120), SC_INT(700)), 1);
        for (f = 1; f <= 90; f++) {
            double d;
            game_step(&g, 0);
            d = hypot(units(pt(RD_LHAND)->pos.x) - 120, units(pt(RD_LHAND)->pos.y) - 700);
            if (reached < 0 && d <= 1e-3) reached = f;
            if (reached >= 0) worst = fmax(worst, d);
        }
        CHECK_MSG(reached >= 0 && reached <= 30, "scale level %d: on the pointer after %d frames", level, reached);
        CHECK_MSG(worst <= 1e-3, "scale level %d: %.4f units off the pointer once there", level, worst);
    }
}

/* Bones hold in a hand: Woody yanked across the window and back by his
 * head, a hand and a foot, and whirled round faster than the speed cap by
 * the head; a chain's and a wheel's ball the same: in every frame held and
 * the second after the release, every stick within 5% of its length, and
 * within 0.5% once settled 5 s after, at every scale. */
static void sticks_hold_while_dragged_at_any_speed(void)
{
    static const struct { int scene, point; } held[] = {
        { SCENE_ragdoll, RD_HEAD }, { SCENE_ragdoll, RD_LHAND }, { SCENE_ragdoll, RD_LFOOT },
        { SCENE_chain3, 3 }, { SCENE_wheel5, 6 },
    };
    int k, f, level, whirl;
    for (level = 0; level < SCALE_LEVELS; level++)
        for (k = 0; k < (int)(sizeof held / sizeof held[0]); k++)
            for (whirl = 0; whirl < 2; whirl++) {
                double held_worst = 0, settled = 0;
                int i;
                game_init(&g, 1, (scene_id)held[k].scene);
                for (i = 0; i < level; i++) game_step(&g, BTN_SCALE_DOWN);
                run(120);
                press_on(held[k].point);
                CHECK_EQ(g.world.grabbed, held[k].point);
                for (f = 0; f < 160; f++) {
                    /* across in a frame and back; or round a circle of 200
                     * units at 31 units a frame */
                    double a = 6.283185307179586 * f / 40;
                    double x = whirl ? 512 + 200 * cos(a) : f < 80 ? 950 : 80, y = whirl ? 420 + 200 * sin(a) : 700;
                    game_point_world(&g, v2(from_units(x), from_units(y)), 1);
                    game_step(&g, 0);
                    held_worst = fmax(held_worst, worst_stick());
                }
                release();
                for (f = 0; f < 360; f++) {
                    run(1);
                    if (f < 60) held_worst = fmax(held_worst, worst_stick());
                    if (f >= 300) settled = fmax(settled, worst_stick());
                }
                CHECK_MSG(held_worst <= 0.05 && settled <= 0.005,
                          "scale level %d, scene %d point %d %s: sticks %.2f%% off in the hand, %.3f%% settled",
                          level, held[k].scene, held[k].point, whirl ? "whirled" : "yanked", 100 * held_worst,
                          100 * settled);
            }
}

TEST_SUITE(grab, TEST(a_press_grabs_the_nearest_ball_within_reach), TEST(a_chain_held_by_one_end_hangs_straight_down),
           TEST(a_throw_keeps_the_pointers_motion), TEST(the_window_holds_a_grabbed_ball),
           TEST(scale_and_scene_changes_drop_the_grab), TEST(the_hash_covers_the_pointer),
           TEST(woody_lifted_by_the_head_and_dropped_gets_up),
           TEST(the_held_ball_reaches_a_still_pointer_within_half_a_second),
           TEST(the_held_ball_reaches_a_still_pointer_near_a_corner),
           TEST(sticks_hold_while_dragged_at_any_speed));
