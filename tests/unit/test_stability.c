/* test_stability.c: the facts the stability maps show (make stability),
 * each one backed by theory or by the arithmetic: the integrators' and the
 * relaxations' limits, Q16.16's range, the degenerate starts. */
#include <math.h>
#include <string.h>
#include "test.h"
#include "../../host/lab/lab.h"
#include "../../host/lab/stability_kernels.h"

static const lab_api *const all[3] = { &lab_api_q16, &lab_api_float, &lab_api_double };
static const char *const scalar_names[2] = { "q16", "float" };

/* ---- integrators ---- */

/* Undamped, explicit Euler's eigenvalues have |l|^2 = 1 + (w dt)^2: the
 * energy gains at every step size, however small. */
static void explicit_euler_gains_energy_at_every_step_size(void)
{
    int s, i;
    for (s = 0; s < 2; s++)
        for (i = 1; i <= 50; i++) {
            stab_chain_result r = stab_chain(STAB_EULER, s, 8, 0.05 * i, 0, 2000);
            CHECK_MSG(r.cls != STAB_STABLE && r.ratio > 1, "%s, omega dt %.2f: class %d, energy ratio %g",
                      scalar_names[s], 0.05 * i, r.cls, r.ratio);
        }
}

/* With damping d, |l|^2 = d + (w dt)^2: stable below sqrt(1 - d). */
static void damped_explicit_euler_holds_below_the_root_of_the_loss(void)
{
    int s;
    for (s = 0; s < 2; s++) {
        CHECK_EQ(stab_chain(STAB_EULER, s, 8, 0.45, 0.25, 2000).cls, STAB_STABLE);
        CHECK(stab_chain(STAB_EULER, s, 8, 0.55, 0.25, 2000).cls != STAB_STABLE);
    }
}

/* A single oscillator (n = 1: omega = sqrt(2 k)) under the original's Verlet
 * and symplectic Euler: stable up to omega dt = 2, beyond it the roots of
 * l^2 - (2 - (w dt)^2) l + 1 leave the unit circle. */
static void verlet_on_one_oscillator_holds_to_omega_dt_2(void)
{
    int m, s;
    for (m = STAB_SYMPLECTIC; m <= STAB_VERLET; m++)
        for (s = 0; s < 2; s++) {
            stab_chain_result in = stab_chain(m, s, 1, 1.9, 0, 2000), out = stab_chain(m, s, 1, 2.1, 0, 2000);
            CHECK_MSG(in.cls == STAB_STABLE, "%s %d at 1.9: class %d", scalar_names[s], m, in.cls);
            CHECK_MSG(out.cls == STAB_BLOWS_UP, "%s %d at 2.1: class %d", scalar_names[s], m, out.cls);
        }
    /* Damped, the edge moves in to sqrt(2 (1 + d)): sqrt(3) = 1.73 at d = 1/2. */
    CHECK_EQ(stab_chain(STAB_VERLET, STAB_FLOAT, 8, 1.70, 0.5, 2000).cls, STAB_STABLE);
    CHECK(stab_chain(STAB_VERLET, STAB_FLOAT, 8, 1.75, 0.5, 2000).cls != STAB_STABLE);
}

/* x' = x + d (x - x_old) + a is v' = d v + a, x' = x + v' with v = x - x_old:
 * in integers the two are one computation, bit for bit. */
static void symplectic_euler_and_verlet_are_one_recurrence(void)
{
    static const double h[] = { 0.3, 1.2, 1.95, 2.3 }, loss[] = { 0, 0.01, 0.3 };
    unsigned i, j;
    for (i = 0; i < sizeof h / sizeof h[0]; i++)
        for (j = 0; j < sizeof loss / sizeof loss[0]; j++) {
            stab_chain_result a = stab_chain(STAB_SYMPLECTIC, STAB_Q16, 8, h[i], loss[j], 2000);
            stab_chain_result b = stab_chain(STAB_VERLET, STAB_Q16, 8, h[i], loss[j], 2000);
            CHECK_EQ(a.cls, b.cls);
            CHECK_EQ(a.steps, b.steps);
            CHECK_MSG(a.ratio == b.ratio || (isinf(a.ratio) && isinf(b.ratio)), "%g against %g", a.ratio, b.ratio);
        }
}

/* Past the range, Q16.16 blows up where float only grows: 32768 units is
 * 3300 times the start, float's 1e38 is out of reach in 2000 steps. */
static void q16_saturates_where_float_still_grows(void)
{
    stab_chain_result q = stab_chain(STAB_EULER, STAB_Q16, 8, 0.2, 0, 2000);
    stab_chain_result f = stab_chain(STAB_EULER, STAB_FLOAT, 8, 0.2, 0, 2000);
    CHECK_EQ(q.cls, STAB_BLOWS_UP);
    CHECK_EQ(f.cls, STAB_GROWS);
}

/* ---- relaxation ---- */

static stab_relax_class relax(stab_relaxer m, stab_scalar s, int links, double omega)
{
    double r[STAB_MAX_PASSES + 1];
    stab_relax(m, s, links, omega, STAB_MAX_PASSES, r);
    return stab_relax_classify(r, STAB_MAX_PASSES);
}

static void gauss_seidel_converges_at_1_and_diverges_past_2(void)
{
    int s;
    for (s = 0; s < 2; s++) {
        CHECK_EQ(relax(STAB_GAUSS_SEIDEL, s, 4, 1.0), STAB_CONVERGED);
        CHECK_EQ(relax(STAB_GAUSS_SEIDEL, s, 16, 2.2), STAB_DIVERGED);
        CHECK_EQ(relax(STAB_GAUSS_SEIDEL, s, 4, 2.2), STAB_DIVERGED);
        /* On 16 links omega = 1 is too slow for 32 passes; SOR near its
         * optimum, 2 / (1 + sin(pi / 17)) = 1.69, gets there. */
        CHECK_EQ(relax(STAB_GAUSS_SEIDEL, s, 16, 1.0), STAB_STALLED);
        CHECK_EQ(relax(STAB_GAUSS_SEIDEL, s, 16, 1.7), STAB_CONVERGED);
    }
}

/* The smallest omega on a 0.05 grid that diverges, or 99. */
static double first_divergence(stab_relaxer m, int links)
{
    int i;
    for (i = 0; i <= 44; i++)
        if (relax(m, STAB_FLOAT, links, 0.05 * i) == STAB_DIVERGED) return 0.05 * i;
    return 99;
}

static void jacobi_diverges_before_gauss_seidel(void)
{
    double j16 = first_divergence(STAB_JACOBI, 16), g16 = first_divergence(STAB_GAUSS_SEIDEL, 16);
    CHECK_EQ(relax(STAB_JACOBI, STAB_Q16, 16, 1.1), STAB_DIVERGED);
    CHECK(relax(STAB_GAUSS_SEIDEL, STAB_Q16, 16, 1.1) != STAB_DIVERGED);
    CHECK_MSG(j16 < g16, "Jacobi from %.2f, Gauss-Seidel from %.2f", j16, g16);
    /* Within a grid step or two of the straight chain's limits. */
    CHECK_MSG(j16 > stab_jacobi_limit(16) && j16 <= stab_jacobi_limit(16) + 0.1, "Jacobi, 16 links: from %.2f", j16);
    CHECK_MSG(g16 >= 1.9 && g16 <= 2.0, "Gauss-Seidel, 16 links: from %.2f", g16);
}

/* 2 / (1 + cos(pi / (n + 1))): 1.333 for 2 links, 1.172 for 3. */
static void jacobi_limit_matches_theory_on_short_chains(void)
{
    int n;
    for (n = 2; n <= 3; n++) {
        double w = stab_jacobi_limit(n);
        CHECK_MSG(relax(STAB_JACOBI, STAB_FLOAT, n, w - 0.05) != STAB_DIVERGED, "%d links at %.3f", n, w - 0.05);
        CHECK_MSG(relax(STAB_JACOBI, STAB_FLOAT, n, w + 0.05) == STAB_DIVERGED, "%d links at %.3f", n, w + 0.05);
    }
}

/* ---- the toy's limits, through the three lab builds ---- */

static void coincident_points_open_out_in_every_scalar(void)
{
    int v;
    for (v = 0; v < 3; v++) {
        lab_probe p;
        all[v]->degenerate(LAB_DEGEN_COINCIDENT, 300, NULL, &p);
        CHECK_MSG(p.finite && !p.saturated && p.inside, "%s: finite %d saturated %d inside %d", all[v]->name,
                  p.finite, p.saturated, p.inside);
        /* A stick of no length is pushed apart along a direction of its
         * own (world/passes.c), so a wheel collapsed to its hub opens out. */
        CHECK_MSG(p.recovered >= 0 && p.recovered <= 5, "%s: recovered at frame %d", all[v]->name, p.recovered);
    }
}

/* Folded onto a horizontal line, no correction has a vertical part and the
 * wheels stay flat; onto a slanted one, rounding leaves the line and the
 * sticks passing through zero length amplify it: unfolded in 2 frames. */
static void a_wheel_folded_flat_unfolds_only_off_the_axes(void)
{
    int v;
    for (v = 0; v < 3; v++) {
        lab_probe flat, tilted;
        all[v]->degenerate(LAB_DEGEN_FOLDED, 300, NULL, &flat);
        all[v]->degenerate(LAB_DEGEN_FOLDED_TILTED, 300, NULL, &tilted);
        CHECK_MSG(flat.recovered == -1 && flat.stick_end > 0.5, "%s flat: %d, %g", all[v]->name, flat.recovered,
                  flat.stick_end);
        CHECK_MSG(tilted.recovered >= 0 && tilted.recovered <= 10, "%s tilted: %d", all[v]->name, tilted.recovered);
        CHECK(flat.finite && tilted.finite && flat.inside && tilted.inside);
    }
}

static double distance(const lab_probe *a, const lab_probe *b)
{
    double m = 0;
    int i;
    for (i = 0; i < a->npoints; i++) m = fmax(m, hypot(a->xy[2 * i] - b->xy[2 * i], a->xy[2 * i + 1] - b->xy[2 * i + 1]));
    return m;
}

/* Q16.16 is exact under translation (only differences are multiplied) up
 * to its range: the wheel's far rim, 612 units past the offset, passes
 * 32767 between 32100 and 32200. Float's step between numbers grows with
 * the coordinate: at 10 million it is a unit (a point ends up hundreds of
 * units from double's), at 100 million 8, and the sticks break. */
static void q16_is_exact_under_translation_to_its_range(void)
{
    lab_probe a, b, f, d;
    lab_api_q16.range_probe(LAB_RANGE_COORD, 1, 300, &a);
    lab_api_q16.range_probe(LAB_RANGE_COORD, 32100, 300, &b);
    CHECK(!b.saturated);
    CHECK_MSG(memcmp(a.xy, b.xy, sizeof a.xy) == 0, "q16 at 1 and at 32100 differ by %g", distance(&a, &b));
    lab_api_q16.range_probe(LAB_RANGE_COORD, 32200, 300, &b);
    CHECK(b.saturated);
    lab_api_float.range_probe(LAB_RANGE_COORD, 1e7, 600, &f);
    lab_api_double.range_probe(LAB_RANGE_COORD, 1e7, 600, &d);
    CHECK_MSG(distance(&f, &d) > 1, "float at 1e7: %g units off", distance(&f, &d));
    /* At 1e8 a float's step is 8 units: the 100-unit sticks cannot hold. */
    lab_api_float.range_probe(LAB_RANGE_COORD, 1e8, 600, &f);
    CHECK_MSG(f.stick_end > 0.01, "float at 1e8: sticks %g", f.stick_end);
}

/* Every speed past the cap (config.h SIM_MAX_SPEED, 24) is the same run. */
static void the_speed_cap_makes_any_speed_the_same(void)
{
    int v;
    for (v = 0; v < 3; v++) {
        lab_probe a, b;
        all[v]->range_probe(LAB_RANGE_SPEED, 100, 60, &a);
        all[v]->range_probe(LAB_RANGE_SPEED, 1e30, 60, &b);
        CHECK_MSG(memcmp(a.xy, b.xy, sizeof a.xy) == 0 && b.finite, "%s: 100 and 1e30 differ", all[v]->name);
    }
}

/* world_hit caps each axis of a blow at the speed cap (24 units a frame),
 * so every blow past it is the same, and none can overflow its torque
 * (uncapped, Q16.16's broke past 24,000): Q16.16 follows double. */
static void every_blow_past_the_cap_is_the_same(void)
{
    lab_probe q, big, d;
    lab_api_q16.range_probe(LAB_RANGE_IMPULSE, 30000, 60, &q);
    lab_api_q16.range_probe(LAB_RANGE_IMPULSE, 1e9, 60, &big);
    lab_api_double.range_probe(LAB_RANGE_IMPULSE, 30000, 60, &d);
    CHECK_MSG(memcmp(q.xy, big.xy, sizeof q.xy) == 0 && !big.saturated, "q16: 30000 and 1e9 differ");
    CHECK_MSG(distance(&q, &d) < 1, "at 30000: %g units from double", distance(&q, &d));
}

/* A point that moves by at most SIM_SETTLE (1/256) in a frame is held: below
 * scale 1/(256 x 0.2) = 0.0195 gravity's first frame is under it, and the
 * bodies hang in the air for good. */
static void below_scale_0_0195_the_hold_freezes_the_bodies(void)
{
    int v;
    for (v = 0; v < 3; v++) {
        lab_probe lo, hi;
        all[v]->range_probe(LAB_RANGE_SCALE, 0.019, 120, &lo);
        all[v]->range_probe(LAB_RANGE_SCALE, 0.02, 120, &hi);
        CHECK_MSG(lo.moved == 0 && hi.moved > 0, "%s: moved %g at 0.019, %g at 0.02", all[v]->name, lo.moved,
                  hi.moved);
    }
}

TEST_SUITE(stability,
           TEST(explicit_euler_gains_energy_at_every_step_size),
           TEST(damped_explicit_euler_holds_below_the_root_of_the_loss),
           TEST(verlet_on_one_oscillator_holds_to_omega_dt_2),
           TEST(symplectic_euler_and_verlet_are_one_recurrence),
           TEST(q16_saturates_where_float_still_grows),
           TEST(gauss_seidel_converges_at_1_and_diverges_past_2),
           TEST(jacobi_diverges_before_gauss_seidel),
           TEST(jacobi_limit_matches_theory_on_short_chains),
           TEST(coincident_points_open_out_in_every_scalar),
           TEST(a_wheel_folded_flat_unfolds_only_off_the_axes),
           TEST(q16_is_exact_under_translation_to_its_range),
           TEST(the_speed_cap_makes_any_speed_the_same),
           TEST(every_blow_past_the_cap_is_the_same),
           TEST(below_scale_0_0195_the_hold_freezes_the_bodies));
