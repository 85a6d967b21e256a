/* test_physics.c: properties of the physics that hold in every scalar build
 * (this file is compiled as Q16.16, float and double): free fall, stick
 * lengths, spring give, staying in the window, no creep at rest. */
#include "test.h"
#include "../../firmware/game.h"
#include "../../firmware/scene.h"
#include "../../firmware/config.h"
#include "../../host/units.h"

#include <math.h>

static game g;
static sim_world w;

/* One least significant bit of the scalar, in world units, near 1000. */
#if SCALAR == SCALAR_Q16
#define LSB (1.0 / 65536.0)
#elif SCALAR == SCALAR_FLOAT
#define LSB 6.1e-5 /* float's spacing at 1024 */
#else
#define LSB 1.2e-13
#endif

static double link_strain(const sim_world *wo, const sim_link *l)
{
    double dx = units(wo->pt[l->a].pos.x) - units(wo->pt[l->b].pos.x);
    double dy = units(wo->pt[l->a].pos.y) - units(wo->pt[l->b].pos.y);
    return fabs(sqrt(dx * dx + dy * dy) - units(l->rest)) / units(l->rest);
}

/* Largest |length - rest| / rest over the sticks (springs = 0) or the links
 * of spring bodies (springs = 1). */
static double strain(const sim_world *wo, int springs)
{
    double worst = 0;
    int b, i;
    for (b = 0; b < wo->nbodies; b++) {
        const sim_body *body = &wo->body[b];
        for (i = body->first_link; i < body->first_link + body->nlinks; i++) {
            const sim_link *l = &wo->ln[i];
            int is_stick = l->restitution == STICK_RESTITUTION;
            if (springs ? (body->kind == BODY_SPRINGS && !is_stick) : is_stick) {
                double s = link_strain(wo, l);
                if (s > worst) worst = s;
            }
        }
    }
    return worst;
}

/* Every ball wholly inside the window, every coordinate finite. The edges
 * are computed in the scalar itself, as the physics computes them: in float
 * 1024 - 16.0000002 rounds to 1008, which is the edge the model means. */
static int inside(const sim_world *wo)
{
    int i;
    for (i = 0; i < wo->npoints; i++) {
        const sim_point *p = &wo->pt[i];
        if (!isfinite(units(p->pos.x)) || !isfinite(units(p->pos.y)) || p->pos.x < p->radius ||
            p->pos.y < p->radius || p->pos.x > sc_sub(SC_INT(WORLD_W), p->radius) ||
            p->pos.y > sc_sub(SC_INT(WORLD_H), p->radius))
            return 0;
    }
    return 1;
}

static void free_fall_matches_the_closed_form(void)
{
    /* Verlet with damping c and gravity g from rest: v_n = c v_(n-1) - g, so
     * v_n = -g (1 - c^n) / (1 - c) and, summing, the drop after n frames is
     * g / (1 - c) * (n - c (1 - c^n) / (1 - c)). The constants are the ones
     * the scalar can hold, so only the arithmetic's own error is left. In
     * Q16.16 each damped product rounds towards zero by under 1 LSB (the
     * sums are exact), so the speed is off by at most n LSB and the position
     * by n (n + 1) / 2. In floating point two roundings a step (product and
     * sum), each within an LSB at these magnitudes, double that. */
    int level;
    for (level = 0; level < SCALE_LEVELS; level++) {
        scalar scale = scene_scale(level);
        double gq = units(sc_mul(SIM_GRAVITY, scale)), c = units(SIM_DAMPING);
        int n;
        world_clear(&w, scale);
        world_begin_body(&w, BODY_STICKS);
        world_add_point(&w, v2(SC_INT(300), SC_INT(700)), sc_mul(BALL_RADIUS, scale));
        for (n = 1; n <= 85; n++) {
            double drop = gq / (1 - c) * (n - c * (1 - pow(c, n)) / (1 - c));
            double bound = (SCALAR == SCALAR_Q16 ? n * (n + 1) / 2.0 : n * (n + 1.0)) * LSB;
            world_step(&w, SIM_ITERATIONS);
            CHECK_NEAR(units(w.pt[0].pos.y), 700 - drop, bound);
            CHECK(units(w.pt[0].pos.x) == 300);
        }
        /* and it did fall far: over 300 units (times the scale) in 85 frames */
        CHECK(700 - units(w.pt[0].pos.y) > 300 * units(scale));
    }
}

/* Presses `buttons` on this frame, then steps; held buttons count once, so
 * a press needs a frame without it before the next. */
static void step(uint32_t buttons) { game_step(&g, buttons); }

static void start(scene_id s, int level)
{
    int i;
    game_init(&g, 7, s);
    for (i = 0; i < level; i++) {
        step(BTN_SCALE_DOWN);
        step(0);
    }
}

static void sticks_keep_their_length_and_springs_give(void)
{
    /* Chains and wheels under an impulse every fourth frame, at every scale:
     * after the relaxation every stick is within 1% of its length, while the
     * spring body beside it squashes and stretches by 5% or more. */
    int s, level;
    for (level = 0; level < SCALE_LEVELS; level++) {
        for (s = 0; s < SCENE_ragdoll; s++) {
            double sticks = 0, springs = 0;
            int f;
            start((scene_id)s, level);
            for (f = 1; f <= 1200; f++) {
                double st, sp;
                step(f % 4 == 0 ? BTN_IMPULSE : 0);
                st = strain(&g.world, 0);
                sp = strain(&g.world, 1);
                if (st > sticks) sticks = st;
                if (sp > springs) springs = sp;
            }
            if (level == 0)
                fprintf(stderr, "    %s: sticks %.4f, springs %.4f at most\n", scene_label((scene_id)s), sticks,
                        springs);
            CHECK_MSG(sticks <= 0.01, "%s at scale level %d: a stick strained %.4f", scene_label((scene_id)s),
                      level, sticks);
            CHECK_MSG(springs >= 0.05 && springs >= 5 * sticks,
                      "%s at scale level %d: springs strained only %.4f (sticks %.4f)",
                      scene_label((scene_id)s), level, springs, sticks);
        }
    }
}

static void the_ragdolls_bones_keep_their_length_standing(void)
{
    /* Landing on his feet from the start and standing; then, after the
     * impulse at frame 60 and his getting up, standing again at the end. */
    int level;
    for (level = 0; level < SCALE_LEVELS; level++) {
        double early = 0, late = 0;
        int f;
        start(SCENE_ragdoll, level);
        for (f = 1; f <= 1260; f++) {
            double st;
            step(f == 60 ? BTN_IMPULSE : 0);
            st = strain(&g.world, 0);
            if (f < 60 && st > early) early = st;
            if (f > 1200 && st > late) late = st;
        }
        CHECK_MSG(early <= 0.01 && late <= 0.01, "scale level %d: bones strained %.4f, then %.4f", level,
                  early, late);
    }
}

static void no_point_leaves_the_window_in_a_storm(void)
{
    /* Random presses: impulses most of all, scale changes, next, restart. */
    uint32_t lcg = 12345, held = 0;
    int s, f;
    for (s = 0; s < SCENE_COUNT; s++) {
        int bad = 0;
        game_init(&g, (uint32_t)s + 1, (scene_id)s);
        for (f = 0; f < 3000; f++) {
            uint32_t r, b = 0;
            lcg = lcg * 1664525u + 1013904223u;
            r = lcg >> 24;
            if (r < 120) b |= BTN_IMPULSE;
            if (r >= 250) b |= BTN_SCALE_DOWN;
            if (r >= 244 && r < 250) b |= BTN_SCALE_UP;
            if (r == 243 && g.scene != SCENE_ragdoll) b |= BTN_RESTART;
            b &= ~held; /* release before pressing again */
            held = b;
            step(b);
            if (!inside(&g.world)) bad++;
        }
        CHECK_MSG(bad == 0, "%s: %d frames with a point outside the window", scene_label((scene_id)s), bad);
        CHECK(g.scene == s);
    }
}

static void a_body_at_rest_does_not_creep(void)
{
    /* Settle for 25 s, then watch 10 s. Q16.16 must not move at all (the
     * damping rounds towards zero, slow impacts do not bounce, and 1 LSB
     * motions are held); double by under 1e-3 units. Float has too few bits
     * at these coordinates for the hold (its spacing near 700 is 6e-5, more
     * than the 1.5e-5 held): it must only stay under the 1 unit that would
     * show (make accuracy measures it). */
    int s, level;
    for (level = 0; level < SCALE_LEVELS; level++)
    for (s = 0; s < SCENE_COUNT; s++) {
        scalar before[POOL_POINTS][2];
        double moved = 0;
        int f, i;
        start((scene_id)s, level);
        for (f = 0; f < 1500; f++) step(0);
        for (i = 0; i < g.world.npoints; i++) {
            before[i][0] = g.world.pt[i].pos.x;
            before[i][1] = g.world.pt[i].pos.y;
        }
        for (f = 0; f < 600; f++) {
            step(0);
            for (i = 0; i < g.world.npoints; i++) {
                double m = fabs(units(g.world.pt[i].pos.x) - units(before[i][0])) +
                           fabs(units(g.world.pt[i].pos.y) - units(before[i][1]));
                if (m > moved) moved = m;
            }
        }
        if (SCALAR == SCALAR_Q16)
            CHECK_MSG(moved == 0, "%s at scale level %d crept %.6f units", scene_label((scene_id)s), level, moved);
        else if (SCALAR == SCALAR_DOUBLE)
            CHECK_MSG(moved < 1e-3, "%s at scale level %d crept %.6f units", scene_label((scene_id)s), level, moved);
        else
            CHECK_MSG(moved < 1, "%s at scale level %d crept %.6f units", scene_label((scene_id)s), level, moved);
    }
}

static void coincident_points_stay_finite(void)
{
    /* A zero-length link has no direction: it must be skipped, not divided
     * by (UBSan would catch an integer division by zero). */
    int f;
    world_clear(&w, SC_INT(1));
    world_begin_body(&w, BODY_STICKS);
    world_add_point(&w, v2(SC_INT(500), SC_INT(400)), BALL_RADIUS);
    world_add_point(&w, v2(SC_INT(500), SC_INT(400)), BALL_RADIUS);
    world_add_link(&w, 0, 1, STICK_RESTITUTION);
    CHECK(w.ln[0].rest == 0);
    for (f = 0; f < 3000; f++) world_step(&w, SIM_ITERATIONS);
    CHECK(inside(&w));
    CHECK(w.pt[0].pos.x == w.pt[1].pos.x && w.pt[0].pos.y == w.pt[1].pos.y);
    CHECK(units(w.pt[0].pos.y) == units(BALL_RADIUS)); /* came to rest on the floor */
}

static void a_bounce_reflects_at_the_time_of_impact(void)
{
    /* A point crossing the floor is put where its path met y = r, and its
     * old position is reflected there, so its speed is kept, upwards. */
    scalar r = BALL_RADIUS;
    world_clear(&w, SC_INT(1));
    world_begin_body(&w, BODY_STICKS);
    world_add_point(&w, v2(SC_INT(400), SC_INT(24)), r);
    world_push(&w, 0, v2(SC_INT(4), SC_INT(-8))); /* moving right 4, down 8 */
    world_step(&w, SIM_ITERATIONS);
    /* it moved by 0.99 * (4, -8) + (0, -0.2) = (3.96, -8.12): it reached
     * y = 20 after 4 / 8.12 of the step, at x = 400 + 3.96 * 4 / 8.12 */
    CHECK_NEAR(units(w.pt[0].pos.y), 20, 2 * LSB);
    CHECK_NEAR(units(w.pt[0].pos.x), 400 + 3.96 * 4 / 8.12, 64 * LSB);
    CHECK_NEAR(units(w.pt[0].pos.y) - units(w.pt[0].old.y), 8.12, 64 * LSB);
    CHECK_NEAR(units(w.pt[0].pos.x) - units(w.pt[0].old.x), 3.96, 64 * LSB);
    CHECK_NEAR(units(w.body[0].hit), 8.12, 64 * LSB);
}

static void the_fast_link_solve_follows_its_formula(void)
{
    /* Within its reach (e = |v|^2 / d^2 - 1 within 1/2) the fast solve's
     * per-end correction is r e / 4 times v (the first term of the exact
     * r (1 - d / |v|) / 2), with e computed from the link's rounded 1/d
     * (relative error di) and Q14 squares (to 1e-4), the products rounded;
     * outside it, it must decline and leave the link to
     * the exact solve. Its difference from the exact solve is the series'
     * remainder, at most 0.078 r |v| (at e = -1/2), which the passes
     * converge away (sticks_keep_their_length_and_springs_give). */
    uint32_t lcg = 99;
    int i, used = 0, declined = 0;
    double worst_exact = 0;
    for (i = 0; i < 20000; i++) {
        double rest = 20 + (lcg = lcg * 1664525u + 1013904223u) % 1500 / 10.0;
        double ang = (lcg = lcg * 1664525u + 1013904223u) % 6283 / 1000.0;
        double stretch = 0.6 + (lcg = lcg * 1664525u + 1013904223u) % 8000 / 10000.0;
        double r = units(i % 2 ? STICK_RESTITUTION : STANCE_RESTITUTION); /* a stick, Woody's springs */
#if SCALAR == SCALAR_Q16
        scalar vx = (scalar)lround(rest * stretch * cos(ang) * 65536), vy = (scalar)lround(rest * stretch * sin(ang) * 65536);
        scalar sd = (scalar)lround(rest * 65536), sr = (scalar)lround(r * 65536);
        double di = fabs((double)link_inv_of(sd) * (double)sd / 68719476736.0 - 1);
        double quant = r * (0.625 * di + 2.5e-5) + 1e-5; /* of k */
#else
        scalar vx = (scalar)(rest * stretch * cos(ang)), vy = (scalar)(rest * stretch * sin(ang)), sd = (scalar)rest, sr = (scalar)r;
        double quant = 1e-6;
#endif
        double len = sqrt(units(vx) * units(vx) + units(vy) * units(vy)), e = len * len / (units(sd) * units(sd)) - 1;
        scalar kx, ky;
        int fast = link_fast(vx, vy, link_inv_of(sd), sr, &kx, &ky);
        if (e < -0.51 || e > 0.51) {
            CHECK_MSG(!fast, "e = %.3f: the fast solve should decline", e);
            declined += !fast;
        } else if (e > -0.49 && e < 0.49) {
            double k = units(sr) * e / 4, bound = quant * len + 2 * LSB;
            CHECK_MSG(fast, "e = %.3f: the fast solve declined", e);
            if (fast) {
                double exact = units(sr) * (1 - units(sd) / len) / 2;
                used++;
                CHECK_NEAR(units(kx), k * units(vx), bound);
                CHECK_NEAR(units(ky), k * units(vy), bound);
                CHECK_MSG(fabs(k - exact) <= 0.078 * units(sr), "e = %.3f: remainder %.4f", e, fabs(k - exact));
                if (fabs(k - exact) > worst_exact) worst_exact = fabs(k - exact);
            }
        }
    }
    fprintf(stderr, "    fast solve: %d used, %d declined; largest remainder from exact %.4f r|v|\n", used,
            declined, worst_exact);
    CHECK(used > 5000 && declined > 2000);
}

/* A stick wheel whose rim a hand knotted (two rim balls traded places, as
 * dragging one through the hub leaves them) is put back in order: to the
 * very positions it was built at, while a wheel in order, or mirrored, is
 * left alone; and in the game the knotted wheel's sticks come back within
 * 1%, where without it they stay some 30% off. */
static void a_knotted_wheel_is_put_back_in_order(void)
{
    static sim_world wheel;
    const sim_body *body;
    sim_point built[POOL_POINTS], t;
    int i, b = 1, f;
    scene_build(&wheel, SCENE_wheel5, SC_INT(1));
    body = &wheel.body[b];
    CHECK_EQ(body->kind, BODY_STICKS);
    for (i = 0; i < wheel.npoints; i++) built[i] = wheel.pt[i];
    CHECK_EQ(scene_untangle(&wheel, SCENE_wheel5, b), 0);
    /* mirrored round the hub: in order the other way round */
    for (i = 0; i < body->npoints; i++) {
        sim_point *p = &wheel.pt[body->first_point + i];
        p->pos.x = sc_sub(sc_add(wheel.pt[body->first_point + body->npoints - 1].pos.x,
                                 wheel.pt[body->first_point + body->npoints - 1].pos.x), p->pos.x);
        p->old = p->pos;
    }
    CHECK_EQ(scene_untangle(&wheel, SCENE_wheel5, b), 0);
    /* knotted: rim balls 1 and 2 trade places */
    for (i = 0; i < wheel.npoints; i++) wheel.pt[i] = built[i];
    t = wheel.pt[body->first_point + 1];
    wheel.pt[body->first_point + 1] = wheel.pt[body->first_point + 2];
    wheel.pt[body->first_point + 2] = t;
    CHECK_EQ(scene_untangle(&wheel, SCENE_wheel5, b), 1);
    for (i = 0; i < body->npoints; i++) {
        CHECK(wheel.pt[body->first_point + i].pos.x == built[body->first_point + i].pos.x);
        CHECK(wheel.pt[body->first_point + i].pos.y == built[body->first_point + i].pos.y);
    }
    /* the spring wheel and the other scenes' bodies are not its to touch */
    CHECK_EQ(scene_untangle(&wheel, SCENE_wheel5, 0), 0);
    CHECK_EQ(scene_untangle(&wheel, SCENE_chain4, b), 0);
    /* in the game: knotted in the air, the wheel comes back */
    start(SCENE_wheel5, 0);
    for (f = 0; f < 30; f++) step(0);
    body = &g.world.body[b];
    t = g.world.pt[body->first_point + 1];
    g.world.pt[body->first_point + 1] = g.world.pt[body->first_point + 2];
    g.world.pt[body->first_point + 2] = t;
    for (f = 0; f < 300; f++) step(0);
    CHECK_MSG(strain(&g.world, 0) <= 0.01, "the knotted wheel's sticks: %.4f", strain(&g.world, 0));
}

TEST_SUITE(physics, TEST(the_fast_link_solve_follows_its_formula), TEST(free_fall_matches_the_closed_form), TEST(a_bounce_reflects_at_the_time_of_impact),
           TEST(sticks_keep_their_length_and_springs_give), TEST(the_ragdolls_bones_keep_their_length_standing),
           TEST(no_point_leaves_the_window_in_a_storm),
           TEST(a_body_at_rest_does_not_creep), TEST(coincident_points_stay_finite),
           TEST(a_knotted_wheel_is_put_back_in_order));
