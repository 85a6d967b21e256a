/* test_lab.c: the lab's invariants 
 * and the firmware default it chose, through the three lab_api builds. No
 * timings: only what must hold whatever the machine. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "test.h"
#include "../../host/lab/lab.h"
#include "../../firmware/config.h"
#include "../../firmware/scene.h"

static const lab_api *const all[3] = { &lab_api_q16, &lab_api_float, &lab_api_double };

/* The lab's fixed script (host/lab/lab.c): an impulse every 1.5 s. */
static lab_spec script(int scene, uint32_t seed, int frames)
{
    lab_spec s;
    memset(&s, 0, sizeof s);
    s.scene = scene;
    s.seed = seed;
    s.frames = frames;
    s.impulse_every = 90;
    s.iterations = SIM_ITERATIONS;
    s.solve = SIM_LINK_SOLVE;
    s.springs = SIM_SPRINGS;
    s.substeps = 1;
    s.still = SIM_CONVERGED / 65536.0;
    return s;
}

static double worst(const double *x, int n)
{
    double m = 0;
    int i;
    for (i = 0; i < n; i++) m = fmax(m, x[i]);
    return m;
}

/* Two runs of one build are the same run: zero deviation, bit for bit. */
static void each_build_against_itself_deviates_by_nothing(void)
{
    enum { FRAMES = 400 };
    size_t n = (size_t)(FRAMES + 1) * POOL_POINTS * 2;
    double *a = calloc(n, sizeof *a), *b = calloc(n, sizeof *b);
    int v, s;
    for (v = 0; v < 3; v++)
        for (s = 0; s < SCENE_COUNT; s += 3) {
            lab_spec spec = script(s, 7, FRAMES);
            lab_trace ta = { a, NULL, NULL, NULL, NULL, NULL }, tb = { b, NULL, NULL, NULL, NULL, NULL };
            int pa = all[v]->run(&spec, &ta), pb = all[v]->run(&spec, &tb);
            CHECK_EQ(pa, pb);
            CHECK_MSG(memcmp(a, b, sizeof *a * (size_t)(FRAMES + 1) * (size_t)pa * 2) == 0,
                      "%s %s: two runs differ", all[v]->name, scene_label((scene_id)s));
        }
    free(a);
    free(b);
}

/* At rest Q16.16 does not move by one LSB in any direction in 60 s. */
static void q16_creep_is_exactly_zero(void)
{
    int s, k;
    for (s = 0; s < SCENE_COUNT; s++) {
        double d[4];
        lab_api_q16.creep(s, 1500, 3600, d);
        for (k = 0; k < 4; k++)
            CHECK_MSG(d[k] == 0, "%s crept %.9f units (direction %d of +x -x +y -y)", scene_label((scene_id)s), d[k], k);
    }
}

/* Truncating the damping loses under 1 LSB of speed a frame, so after n
 * frames the height is off by at most n (n + 1) / 2 LSB; double is exact
 * to its rounding. */
static void free_fall_matches_the_closed_form(void)
{
    int n = 200;
    double q = lab_api_q16.free_fall(700, n), dbl = lab_api_double.free_fall(700, n);
    CHECK_MSG(q <= n * (n + 1) / 2.0 / 65536.0, "q16 free fall off by %.6f units", q);
    CHECK_MSG(q > 0, "q16 free fall exactly on the closed form: the check would not see an error");
    CHECK_MSG(dbl <= 1e-9, "double free fall off by %.3g units", dbl);
}

static int finite_all(const double *x, int n)
{
    int i;
    for (i = 0; i < n; i++)
        if (!isfinite(x[i])) return 0;
    return 1;
}

/* Every number the lab reports is finite, in every build. */
static void every_metric_is_finite(void)
{
    enum { FRAMES = 600 };
    static double xy[(FRAMES + 1) * POOL_POINTS * 2], smax[FRAMES + 1], srms[FRAMES + 1], srel[FRAMES + 1],
        pmax[FRAMES + 1], solves[FRAMES + 1], energy[FRAMES + 1];
    int v, s;
    for (v = 0; v < 3; v++) {
        double creep[4];
        for (s = 0; s < SCENE_COUNT; s++) {
            lab_spec spec = script(s, 7, FRAMES);
            lab_trace t = { xy, smax, srms, srel, pmax, solves };
            int np = all[v]->run(&spec, &t);
            CHECK_MSG(finite_all(xy, (FRAMES + 1) * np * 2) && finite_all(smax, FRAMES + 1) &&
                          finite_all(srms, FRAMES + 1) && finite_all(srel, FRAMES + 1) &&
                          finite_all(pmax, FRAMES + 1) && finite_all(solves, FRAMES + 1),
                      "%s %s: a metric is not finite", all[v]->name, scene_label((scene_id)s));
        }
        all[v]->spin(6, 0.02, FRAMES, SIM_ITERATIONS, LINK_FAST, energy);
        CHECK_MSG(finite_all(energy, FRAMES + 1) && energy[0] > 0, "%s: spin energy", all[v]->name);
        all[v]->creep(SCENE_wheel6, 300, 300, creep);
        CHECK_MSG(finite_all(creep, 4), "%s: creep", all[v]->name);
        CHECK(isfinite(all[v]->free_fall(700, 200)));
        CHECK(isfinite(all[v]->spring_sag(150, 4, SPRINGS_ONCE, 0.3, 300)));
    }
}

/* The largest chain or wheel stick error, relative, with an impulse every
 * 4 frames for 20 s at every scale . */
static double storm(int iterations)
{
    static double rel[1201];
    double m = 0;
    int s, level;
    for (s = 0; s < SCENE_COUNT; s++) {
        if (s == SCENE_ragdoll) continue;
        for (level = 0; level < SCALE_LEVELS; level++) {
            lab_spec spec = script(s, 7, 1200);
            lab_trace t = { NULL, NULL, NULL, rel, NULL, NULL };
            spec.iterations = iterations;
            spec.scale_level = level;
            spec.impulse_every = 4;
            lab_api_q16.run(&spec, &t);
            m = fmax(m, worst(rel, 1201));
        }
    }
    return m;
}

/* Woody's worst bone under the script, seeds 7 to 9, in units. */
static double ragdoll_worst(const lab_api *api, const lab_spec *base)
{
    static double stick[1801];
    double m = 0;
    uint32_t seed;
    for (seed = 7; seed < 10; seed++) {
        lab_spec spec = *base;
        lab_trace t = { NULL, stick, NULL, NULL, NULL, NULL };
        spec.seed = seed;
        api->run(&spec, &t);
        m = fmax(m, worst(stick, 1801));
    }
    return m;
}

/* The worst stick under the script (three seeds) over every scene and
 * scalar with `passes` passes, and the storm's, against the rule's 0.5
 * units and 1%: whether the passes meet the rule. */
static int meets_the_rule(int passes, double *worst_stick)
{
    static double stick[1801];
    int s, v;
    uint32_t seed;
    *worst_stick = 0;
    for (v = 0; v < 3; v++)
        for (s = 0; s < SCENE_COUNT; s++)
            for (seed = 7; seed < 10; seed++) {
                lab_spec spec = script(s, seed, 1800);
                lab_trace t = { NULL, stick, NULL, NULL, NULL, NULL };
                spec.iterations = passes;
                all[v]->run(&spec, &t);
                *worst_stick = fmax(*worst_stick, worst(stick, 1801));
            }
    return *worst_stick < 0.5 && storm(passes) < 0.01;
}

/* The default (config.h) meets the rule the lab chooses by: sticks within
 * 0.5 units under the fixed script (three seeds) in every scene, Woody's
 * bones too, in each of the three scalars; within 1% in the storm; springs
 * whose stretch under a load changes by under 10% from 4 to 16 passes.
 * Fewer passes can meet it too (the rule picks the cheapest): the stress
 * test keeps the sequences whose bones show why the firmware has more
 * (config.h; tests/stress/stress.c). */
static void the_default_meets_its_rule_in_every_scene_and_scalar(void)
{
    double e, sag4, sag16, seed4, seed16;
    CHECK_MSG(meets_the_rule(SIM_ITERATIONS, &e), "a stick off by %.3f units, the storm %.2f%%", e,
              100 * storm(SIM_ITERATIONS));
    sag4 = lab_api_q16.spring_sag(150, 4, SIM_SPRINGS, SPRING_RESTITUTION / 65536.0, 600);
    sag16 = lab_api_q16.spring_sag(150, 16, SIM_SPRINGS, SPRING_RESTITUTION / 65536.0, 600);
    CHECK_MSG(fabs(sag16 - sag4) < 0.1 * sag4, "springs: %.4f at 4 passes, %.4f at 16", sag4, sag16);
    /* The original's model, 0.03 in every pass, fails the same rule. */
    seed4 = lab_api_q16.spring_sag(150, 4, SPRINGS_EACH_PASS, 0.03, 600);
    seed16 = lab_api_q16.spring_sag(150, 16, SPRINGS_EACH_PASS, 0.03, 600);
    CHECK_MSG(fabs(seed16 - seed4) >= 0.1 * seed4, "the original's springs: %.4f at 4 passes, %.4f at 16", seed4, seed16);
}

/* The rule takes 9 passes (make accuracy): 9 meet it, 8 do not (a bone of
 * Woody's in double), so it picks the cheapest. */
static void the_rules_pick_meets_it_and_one_pass_fewer_does_not(void)
{
    double e9, e8;
    CHECK_MSG(meets_the_rule(9, &e9), "9 passes: a stick off by %.3f units, the storm %.2f%%", e9, 100 * storm(9));
    CHECK_MSG(!meets_the_rule(8, &e8), "8 passes meet the rule: sticks within %.3f units, the storm %.2f%%", e8,
              100 * storm(8));
}

/* Both halves of the firmware's solver are needed: at its passes, without
 * Woody's rigid impact, or with plain Gauss-Seidel instead of the
 * over-relaxed passes, some scalar leaves a bone 0.5 units off or more. */
static void without_either_half_woody_breaks_the_rule(void)
{
    lab_spec no_rigid = script(SCENE_ragdoll, 7, 1800), no_over = no_rigid;
    double e_rigid = 0, e_over = 0;
    int v;
    no_rigid.no_rigid = 1;
    no_over.over = 1;
    for (v = 0; v < 3; v++) {
        e_rigid = fmax(e_rigid, ragdoll_worst(all[v], &no_rigid));
        e_over = fmax(e_over, ragdoll_worst(all[v], &no_over));
    }
    CHECK_MSG(e_rigid >= 0.5, "without the rigid impact: within %.3f units", e_rigid);
    CHECK_MSG(e_over >= 0.5, "without the over-relaxation: within %.3f units", e_over);
}

/* The methods' own path (world/lab_methods.c lab_relax), asked for nothing
 * it changes (one extra pass that never runs), takes the firmware's
 * passes bit for bit. */
static void the_methods_path_without_a_method_is_the_plain_passes(void)
{
    enum { FRAMES = 600 };
    size_t n = (size_t)(FRAMES + 1) * POOL_POINTS * 2;
    double *a = calloc(n, sizeof *a), *b = calloc(n, sizeof *b);
    static const int scenes[2] = { SCENE_wheel6, SCENE_ragdoll };
    int v, k;
    for (v = 0; v < 3; v++)
        for (k = 0; k < 2; k++) {
            lab_spec plain = script(scenes[k], 8, FRAMES), methods = plain;
            lab_trace ta = { a, NULL, NULL, NULL, NULL, NULL }, tb = { b, NULL, NULL, NULL, NULL, NULL };
            int pa, pb;
            methods.extra = 1;
            methods.residual = 1e6;
            pa = all[v]->run(&plain, &ta);
            pb = all[v]->run(&methods, &tb);
            CHECK_EQ(pa, pb);
            CHECK_MSG(memcmp(a, b, sizeof *a * (size_t)(FRAMES + 1) * (size_t)pa * 2) == 0,
                      "%s %s: the methods' path differs from the plain passes", all[v]->name,
                      scene_label((scene_id)scenes[k]));
        }
    free(a);
    free(b);
}

/* What the lab found before the rigid impact (docs/speed-and-accuracy.md,
 * "Methods against the wall's shock"): on the passes as the firmware had them (12, plain,
 * the early stop at 1/64 unit, no rigid impact), the shock pass, 6 passes
 * over-relaxed by 1.4 and up to 26 more while a pass still moves an end by
 * 0.1 unit keep Woody's bones within 0.5 units under the script in every
 * scalar, where the 12 plain passes do not. */
static void over_relaxed_adaptive_passes_hold_woody_within_half_a_unit(void)
{
    int v;
    for (v = 0; v < 3; v++) {
        lab_spec plain = script(SCENE_ragdoll, 7, 1800), best;
        double e_plain, e_best;
        plain.iterations = 12;
        plain.still = 1.0 / 64;
        plain.still_ragdoll = -1;
        plain.no_rigid = 1;
        plain.over = 1;
        best = plain;
        best.iterations = 6;
        best.extra = 26;
        best.residual = 0.1;
        best.over = 1.4;
        best.shock = SHOCK_FIRST;
        e_plain = ragdoll_worst(all[v], &plain);
        e_best = ragdoll_worst(all[v], &best);
        CHECK_MSG(e_best < 0.5, "%s: a bone off by %.3f units", all[v]->name, e_best);
        CHECK_MSG(e_plain >= 0.5, "%s: the plain passes keep within %.3f units", all[v]->name, e_plain);
    }
}

TEST_SUITE(lab, TEST(each_build_against_itself_deviates_by_nothing), TEST(q16_creep_is_exactly_zero),
           TEST(free_fall_matches_the_closed_form), TEST(every_metric_is_finite),
           TEST(the_default_meets_its_rule_in_every_scene_and_scalar),
           TEST(the_rules_pick_meets_it_and_one_pass_fewer_does_not),
           TEST(without_either_half_woody_breaks_the_rule),
           TEST(the_methods_path_without_a_method_is_the_plain_passes),
           TEST(over_relaxed_adaptive_passes_hold_woody_within_half_a_unit));
