/* lab.c: speed against accuracy, the physics in Q16.16, float and double in
 * one process (lab.h).
 *   lab bench [REPEATS]   host time per physics frame: build/bench/host.csv
 *   lab accuracy          deviation, constraints, energy, creep, free fall,
 *                         the iteration, solve and substep sweep, springs,
 *                         and the default they choose: build/accuracy/ (CSV)
 *   lab hand              the pointer's hands side by side: build/accuracy/hand.csv
 *                         (lab accuracy runs it too, its rows also in sweep.csv)
 *   lab charts            the SVG charts in docs/ from those CSVs (lab_charts.c)
 * Tables go to stdout; a CSV is written beside its name and renamed when
 * complete, so no half-written file is left. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include "lab.h"
#include "lab_charts.h"
#include "../../firmware/config.h"
#include "../../firmware/scene.h"

static const lab_api *const variants[3] = { &lab_api_q16, &lab_api_float, &lab_api_double };
enum { Q16, FLT, DBL };

#define SCENE_LABEL(id, label, shape, n) label,
static const char *const scene_names[SCENE_COUNT] = { SCENE_TABLE(SCENE_LABEL) };
#undef SCENE_LABEL

/* The fixed script of every accuracy run: 30 s with an impulse every 1.5 s. */
#define RUN_FRAMES 1800
#define RUN_IMPULSE 90
#define RUN_SEED 7

static void die(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("lab: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    exit(2);
}

static void *alloc(size_t n)
{
    void *p = calloc(n ? n : 1, 1);
    if (!p) die("out of memory (%zu bytes)", n);
    return p;
}

static void make_dir(const char *d)
{
    char path[256];
    size_t i, n = strlen(d);
    if (n >= sizeof path) die("%s: path too long", d);
    memcpy(path, d, n + 1);
    for (i = 1; i <= n; i++)
        if (path[i] == '/' || path[i] == 0) {
            char c = path[i];
            path[i] = 0;
            if (mkdir(path, 0777) != 0 && errno != EEXIST) die("%s: %s", path, strerror(errno));
            path[i] = c;
        }
}

/* A CSV being written: to NAME.tmp, renamed over NAME by csv_close. */
typedef struct { FILE *f; char path[256], tmp[260]; } csv;

static void csv_open(csv *c, const char *dir, const char *name, const char *header)
{
    memset(c, 0, sizeof *c);   /* a fresh one: callers pass it uninitialised */
    make_dir(dir);
    if (snprintf(c->path, sizeof c->path, "%s/%s", dir, name) >= (int)sizeof c->path) die("%s: path too long", dir);
    snprintf(c->tmp, sizeof c->tmp, "%s.tmp", c->path);
    c->f = fopen(c->tmp, "w");
    if (!c->f) die("cannot write %s: %s", c->tmp, strerror(errno));
    fprintf(c->f, "%s\n", header);
}

static void csv_close(csv *c)
{
    int bad = ferror(c->f);
    if (fclose(c->f) != 0) bad = 1;
    if (bad || rename(c->tmp, c->path) != 0) {
        int e = errno;
        remove(c->tmp);
        die("cannot write %s: %s", c->path, strerror(e));
    }
    printf("written: %s\n", c->path);
}

static lab_spec spec_default(int scene)
{
    lab_spec s;
    memset(&s, 0, sizeof s);
    s.scene = scene;
    s.seed = RUN_SEED;
    s.frames = RUN_FRAMES;
    s.impulse_every = RUN_IMPULSE;
    s.iterations = SIM_ITERATIONS;
    s.solve = SIM_LINK_SOLVE;
    s.springs = SIM_SPRINGS;
    s.substeps = 1;
    s.still = SIM_CONVERGED / 65536.0;
    return s;
}

static double now_ns(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

static volatile double sink;

/* Nanoseconds per frame of one run of spec in variant v. */
static double time_run(int v, const lab_spec *spec)
{
    double t0 = now_ns();
    sink = variants[v]->bench(spec);
    return (now_ns() - t0) / spec->frames;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *x, int n)
{
    qsort(x, (size_t)n, sizeof *x, cmp_double);
    return n % 2 ? x[n / 2] : (x[n / 2 - 1] + x[n / 2]) / 2;
}

/* ---- lab bench ---------------------------------------------------------- */

#define WARMUP 3

static int bench(int repeats)
{
    static double t[SCENE_COUNT][3][256];
    csv c;
    int r, s, v;
    if (repeats < 30 || repeats > 256) die("bench: repeats %d is not in 30..256", repeats);
    /* Interleaved: every repeat runs every scene in every scalar, so a
     * machine that slows down slows all alike. */
    for (r = 0; r < WARMUP + repeats; r++)
        for (s = 0; s < SCENE_COUNT; s++)
            for (v = 0; v < 3; v++) {
                lab_spec spec = spec_default(s);
                double ns;
                spec.frames = 600;
                ns = time_run(v, &spec);
                if (r >= WARMUP) t[s][v][r - WARMUP] = ns;
            }
    csv_open(&c, "build/bench", "host.csv", "scene,scalar,median_ns,min_ns,max_ns,repeats");
    printf("ns per physics frame, median of %d (min-max), %d warm-up repeats discarded\n", repeats, WARMUP);
    printf("%-8s %22s %22s %22s %9s %9s\n", "scene", "q16", "float", "double", "q16/flt", "q16/dbl");
    for (s = 0; s < SCENE_COUNT; s++) {
        double med[3];
        printf("%-8s", scene_names[s]);
        for (v = 0; v < 3; v++) {
            double lo, hi;
            med[v] = median(t[s][v], repeats); /* sorts: min and max at the ends */
            lo = t[s][v][0];
            hi = t[s][v][repeats - 1];
            printf(" %8.0f (%5.0f-%5.0f)", med[v], lo, hi);
            fprintf(c.f, "%s,%s,%.1f,%.1f,%.1f,%d\n", scene_names[s], variants[v]->name, med[v], lo, hi, repeats);
        }
        printf(" %9.2f %9.2f\n", med[Q16] / med[FLT], med[Q16] / med[DBL]);
    }
    csv_close(&c);
    return 0;
}

/* ---- lab accuracy ------------------------------------------------------- */

#define ACC_DIR "build/accuracy"

/* The runs of one scene in the three scalars and a converged reference
 * (double, exact, passes until no end moves more than 1e-9 units). */
typedef struct {
    int npoints;
    double *xy[4], *stick_max[4], *stick_rel[4], *stick_rms[4];
} scene_runs;

static void run_scene(int s, scene_runs *out)
{
    int v, n = RUN_FRAMES + 1;
    for (v = 0; v < 4; v++) {
        lab_spec spec = spec_default(s);
        lab_trace t = { NULL, NULL, NULL, NULL, NULL, NULL };
        out->xy[v] = alloc(sizeof(double) * (size_t)n * POOL_POINTS * 2);
        out->stick_max[v] = alloc(sizeof(double) * (size_t)n);
        out->stick_rel[v] = alloc(sizeof(double) * (size_t)n);
        out->stick_rms[v] = alloc(sizeof(double) * (size_t)n);
        t.xy = out->xy[v];
        t.stick_max = out->stick_max[v];
        t.stick_rel = out->stick_rel[v];
        t.stick_rms = out->stick_rms[v];
        if (v == 3) {
            spec.iterations = 255;
            spec.solve = LINK_EXACT;
            spec.still = 1e-9;
            spec.no_hold = 1;
        }
        out->npoints = variants[v == 3 ? DBL : v]->run(&spec, &t);
    }
}

static void free_scene(scene_runs *r)
{
    int v;
    for (v = 0; v < 4; v++) {
        free(r->xy[v]);
        free(r->stick_max[v]);
        free(r->stick_rel[v]);
        free(r->stick_rms[v]);
    }
}

/* Max and RMS over the points of their distance from double's, frame f. */
static void deviation(const scene_runs *r, int v, int f, double *max, double *rms)
{
    double m = 0, sq = 0;
    int i;
    for (i = 0; i < r->npoints; i++) {
        const double *a = r->xy[v] + ((size_t)f * (size_t)r->npoints + (size_t)i) * 2;
        const double *b = r->xy[DBL] + ((size_t)f * (size_t)r->npoints + (size_t)i) * 2;
        double d = hypot(a[0] - b[0], a[1] - b[1]);
        m = fmax(m, d);
        sq += d * d;
    }
    *max = m;
    *rms = sqrt(sq / r->npoints);
}

static double worst(const double *x, int n)
{
    double m = 0;
    int i;
    for (i = 0; i < n; i++) m = fmax(m, x[i]);
    return m;
}

static void deviation_and_constraints(void)
{
    static const char *const names[4] = { "q16", "float", "double", "reference" };
    csv dev, sum, per;
    int s, v, f;
    csv_open(&dev, ACC_DIR, "deviation.csv", "scene,frame,q16_max,q16_rms,float_max,float_rms");
    csv_open(&sum, ACC_DIR, "constraints.csv",
             "scene,run,first_frame_over_1_unit,stick_max_units,stick_max_rel,stick_rms_rel");
    csv_open(&per, ACC_DIR, "constraints-frames.csv", "scene,frame,run,stick_max_rel,stick_rms_rel");
    printf("\nDeviation from double (units) and stick error, %d frames, an impulse every %d\n", RUN_FRAMES,
           RUN_IMPULSE);
    printf("%-8s %-9s %10s %12s %12s %12s\n", "scene", "run", "first >1u", "stick max u", "stick max %",
           "stick rms %");
    for (s = 0; s < SCENE_COUNT; s++) {
        scene_runs r;
        int first[3] = { -1, -1, -1 };
        run_scene(s, &r);
        for (f = 0; f <= RUN_FRAMES; f++) {
            double m[2], q[2];
            deviation(&r, Q16, f, &m[0], &q[0]);
            deviation(&r, FLT, f, &m[1], &q[1]);
            if (first[Q16] < 0 && m[0] > 1) first[Q16] = f;
            if (first[FLT] < 0 && m[1] > 1) first[FLT] = f;
            fprintf(dev.f, "%s,%d,%.6g,%.6g,%.6g,%.6g\n", scene_names[s], f, m[0], q[0], m[1], q[1]);
        }
        for (v = 0; v < 4; v++) {
            double rms = 0;
            for (f = 0; f <= RUN_FRAMES; f++) {
                rms = fmax(rms, r.stick_rms[v][f]);
                fprintf(per.f, "%s,%d,%s,%.6g,%.6g\n", scene_names[s], f, names[v], r.stick_rel[v][f], r.stick_rms[v][f]);
            }
            fprintf(sum.f, "%s,%s,%d,%.6g,%.6g,%.6g\n", scene_names[s], names[v], v < 2 ? first[v] : -1,
                    worst(r.stick_max[v], RUN_FRAMES + 1), worst(r.stick_rel[v], RUN_FRAMES + 1), rms);
            printf("%-8s %-9s %10d %12.4f %12.4f %12.4f\n", scene_names[s], names[v], v < 2 ? first[v] : -1,
                   worst(r.stick_max[v], RUN_FRAMES + 1), 100 * worst(r.stick_rel[v], RUN_FRAMES + 1), 100 * rms);
        }
        free_scene(&r);
    }
    csv_close(&dev);
    csv_close(&sum);
    csv_close(&per);
}

static void energy(void)
{
    enum { FRAMES = 6000 };
    static double e[FRAMES + 1];
    csv c;
    int v, solve;
    csv_open(&c, ACC_DIR, "energy.csv", "scalar,solve,frames,energy_start,energy_end,drift_per_1000_frames");
    printf("\nEnergy of a 6-spoke stick wheel spinning in free space (no gravity, damping or walls)\n");
    printf("%-7s %-6s %14s %14s %18s\n", "scalar", "solve", "start", "end", "drift / 1000 fr");
    for (solve = 0; solve < 2; solve++)
        for (v = 0; v < 3; v++) {
            double drift;
            variants[v]->spin(6, 0.02, FRAMES, SIM_ITERATIONS, solve == 0 ? LINK_EXACT : LINK_FAST, e);
            drift = (e[FRAMES] - e[0]) / e[0] / (FRAMES / 1000.0);
            fprintf(c.f, "%s,%s,%d,%.9g,%.9g,%.6g\n", variants[v]->name, solve ? "fast" : "exact", FRAMES, e[0],
                    e[FRAMES], drift);
            printf("%-7s %-6s %14.6f %14.6f %17.4f%%\n", variants[v]->name, solve ? "fast" : "exact", e[0],
                   e[FRAMES], 100 * drift);
        }
    csv_close(&c);
}

static void creep_and_fall(void)
{
    csv c, f;
    int v, s;
    csv_open(&c, ACC_DIR, "creep.csv", "scalar,scene,plus_x,minus_x,plus_y,minus_y");
    printf("\nCreep: largest displacement (units) over 60 s after 25 s at rest, each direction\n");
    printf("%-7s %-8s %10s %10s %10s %10s\n", "scalar", "scene", "+x", "-x", "+y", "-y");
    for (v = 0; v < 3; v++)
        for (s = 0; s < SCENE_COUNT; s++) {
            double d[4];
            variants[v]->creep(s, 1500, 3600, d);
            fprintf(c.f, "%s,%s,%.9g,%.9g,%.9g,%.9g\n", variants[v]->name, scene_names[s], d[0], d[1], d[2], d[3]);
            printf("%-7s %-8s %10.6f %10.6f %10.6f %10.6f\n", variants[v]->name, scene_names[s], d[0], d[1], d[2],
                   d[3]);
        }
    csv_close(&c);
    csv_open(&f, ACC_DIR, "freefall.csv", "scalar,frames,max_error_units");
    printf("\nFree fall from y = 700 against the closed form of the damped recurrence\n");
    for (v = 0; v < 3; v++) {
        double e = variants[v]->free_fall(700, 200);
        fprintf(f.f, "%s,200,%.9g\n", variants[v]->name, e);
        printf("%-7s largest error %.9f units\n", variants[v]->name, e);
    }
    csv_close(&f);
}

/* ---- the sweep and the default ------------------------------------------ */

/* One configuration in every scene: the worst stick error (units) under the
 * fixed script with three seeds, the host time per frame (median of 9 runs
 * of 300), and the link solves a frame takes on average. */
#define SWEEP_SEEDS 3
typedef struct { double err[SCENE_COUNT], ns[SCENE_COUNT], solves[SCENE_COUNT]; } cost_error;

/* The toy's other demand on the sticks: chains and wheels within
 * 1% of their length with an impulse every 4 frames for 20 s, at every
 * scale. The largest relative error over the scales, scene s. */
#define STORM_LIMIT 0.01
static double storm(int v, lab_spec base, int s)
{
    double *rel = alloc(sizeof(double) * 1201), m = 0;
    int level;
    for (level = 0; level < SCALE_LEVELS; level++) {
        lab_spec spec = base;
        lab_trace t = { NULL, NULL, NULL, rel, NULL, NULL };
        spec.scene = s;
        spec.scale_level = level;
        spec.impulse_every = 4;
        spec.frames = 1200;
        variants[v]->run(&spec, &t);
        m = fmax(m, worst(rel, 1201));
    }
    free(rel);
    return m;
}

static cost_error measure(int v, lab_spec base)
{
    cost_error ce;
    double *stick = alloc(sizeof(double) * (RUN_FRAMES + 1)), *solves = alloc(sizeof(double) * (RUN_FRAMES + 1));
    int s, k, f;
    uint32_t seed;
    for (s = 0; s < SCENE_COUNT; s++) {
        lab_spec spec = base;
        double ns[9];
        spec.scene = s;
        ce.err[s] = 0;
        ce.solves[s] = 0;
        /* Impacts differ from script to script (the scenes are chaotic):
         * the worst of three, so that no configuration wins by luck. */
        for (seed = RUN_SEED; seed < RUN_SEED + SWEEP_SEEDS; seed++) {
            lab_trace t = { NULL, stick, NULL, NULL, NULL, solves };
            spec.seed = seed;
            variants[v]->run(&spec, &t);
            ce.err[s] = fmax(ce.err[s], worst(stick, RUN_FRAMES + 1));
            for (f = 1; f <= RUN_FRAMES; f++) ce.solves[s] += solves[f] / RUN_FRAMES / SWEEP_SEEDS;
        }
        spec.seed = RUN_SEED;
        spec.frames = 300;
        for (k = 0; k < 9; k++) ns[k] = time_run(v, &spec);
        ce.ns[s] = median(ns, 9);
    }
    free(stick);
    free(solves);
    return ce;
}

static double mean_of(const double *x)
{
    double m = 0;
    int s;
    for (s = 0; s < SCENE_COUNT; s++) m += x[s] / SCENE_COUNT;
    return m;
}

static double mean_ns(const cost_error *ce) { return mean_of(ce->ns); }

static double worst_err(const cost_error *ce)
{
    return worst(ce->err, SCENE_COUNT);
}

/* The ways against the wall's shock (world.h sim_solver). "firmware" is
 * the firmware's solver, which the pass and substep sweeps vary; "plain"
 * is the passes alone as the firmware had them before (12, plain
 * Gauss-Seidel, the early stop at 1/64 unit), and each method (a) to (e)
 * is that plus what method_spec sets, but the last, which is the
 * firmware's solver at 12 passes. */
#define METHOD_TABLE(X)                                                                   \
    X(firmware, "the firmware's: Woody's rigid impact, sticks over-relaxed by 1.3")      \
    X(plain, "12 plain passes, the firmware's before")                                    \
    X(walls_each_pass, "(a) balls put back inside after each pass (Jakobsen)")            \
    X(alternate, "(b) every other pass backwards (symmetric Gauss-Seidel)")               \
    X(outward, "(b) sticks ordered from the balls at a wall outwards")                    \
    X(mass_4, "(c) a ball at a wall weighs 4 in its sticks")                              \
    X(mass_infinite, "(c) a ball at a wall does not move in its sticks")                  \
    X(shock_first, "(c) a shock propagation pass before the passes")                      \
    X(shock_last, "(c) a shock propagation pass after unconverged passes")                \
    X(shock_every, "(c) every pass a shock propagation pass")                             \
    X(extra_12, "(d) up to 12 passes more while a pass moves an end 1/4 unit")            \
    X(extra_8_16, "(d) 8 passes, up to 16 more while a pass moves an end 1/4 unit")       \
    X(shock_extra, "(e) the shock pass first and up to 12 passes more")                   \
    X(over, "(e) over-relaxed sticks, 1.25 times each correction")                        \
    X(over_extra, "(e) 6 passes over-relaxed by 1.4, up to 26 more while one moves 0.1")  \
    X(shock_over_extra, "(e) the shock pass first, then as over_extra")                   \
    X(over_13, "(e) over-relaxed sticks, 1.3 times each correction")                      \
    X(rigid, "(e) Woody's impact as a rigid body's before the passes")                    \
    X(rigid_over, "(e) the rigid impact and sticks over-relaxed by 1.3, 12 passes")
#define METHOD_ID(name, text) METHOD_##name,
enum { METHOD_TABLE(METHOD_ID) METHODS };
#undef METHOD_ID
#define METHOD_NAME(name, text) #name,
static const char *const method_names[METHODS] = { METHOD_TABLE(METHOD_NAME) };
#undef METHOD_NAME
#define METHOD_TEXT(name, text) text,
static const char *const method_texts[METHODS] = { METHOD_TABLE(METHOD_TEXT) };
#undef METHOD_TEXT

static lab_spec method_spec(int m)
{
    lab_spec s = spec_default(0);
    if (m == METHOD_firmware) return s;
    /* the passes as the firmware had them: 12, the early stop at 1/64, no
     * rigid impact, no over-relaxation (an over-relaxation of 1) */
    s.iterations = 12;
    s.still = 1.0 / 64;
    s.still_ragdoll = -1;
    s.no_rigid = 1;
    s.over = 1;
    if (m == METHOD_walls_each_pass) s.walls = WALLS_EACH_PASS;
    if (m == METHOD_alternate) s.sweep = SWEEP_ALTERNATE;
    if (m == METHOD_outward) s.shock = SHOCK_ORDER;
    if (m == METHOD_mass_4) s.wall_mass = 4;
    if (m == METHOD_mass_infinite) s.wall_mass = WALL_MASS_INFINITE;
    if (m == METHOD_shock_first || m == METHOD_shock_extra) s.shock = SHOCK_FIRST;
    if (m == METHOD_shock_last) s.shock = SHOCK_LAST;
    if (m == METHOD_shock_every) s.shock = SHOCK_EVERY;
    if (m == METHOD_extra_12 || m == METHOD_shock_extra) s.extra = 12;
    if (m == METHOD_extra_8_16) s.iterations = 8, s.extra = 16;
    if (m == METHOD_extra_12 || m == METHOD_extra_8_16 || m == METHOD_shock_extra) s.residual = 0.25;
    if (m == METHOD_over) s.over = 1.25;
    if (m == METHOD_over_extra || m == METHOD_shock_over_extra) s.iterations = 6, s.extra = 26, s.residual = 0.1, s.over = 1.4;
    if (m == METHOD_shock_over_extra) s.shock = SHOCK_FIRST;
    if (m == METHOD_over_13 || m == METHOD_rigid_over) s.over = 1.3;
    if (m == METHOD_rigid || m == METHOD_rigid_over) s.no_rigid = 0;
    return s;
}

static void put(csv *c, int v, const lab_spec *spec, const cost_error *ce, int method)
{
    int s;
    for (s = 0; s < SCENE_COUNT; s++)
        fprintf(c->f, "%s,%s,%d,%d,%.6g,%s,%.6g,%.1f,%.2f,%s\n", variants[v]->name,
                spec->solve == LINK_FAST ? "fast" : "exact", spec->iterations, spec->substeps, spec->still,
                scene_names[s], ce->err[s], ce->ns[s], ce->solves[s], method_names[method]);
}

/* The firmware default: the cheapest variant (by the Q16.16 runs' host
 * time, the firmware's scalar) whose stick error stays under 0.5 units in
 * every scene in each of the three scalars (the spring half of the rule is
 * springs(): once a frame, their stretch does not depend on the passes). */
#define STICK_LIMIT 0.5
typedef struct {
    lab_spec spec;
    cost_error ce;                /* Q16.16's */
    double err3[SCENE_COUNT];     /* the worst stick of Q16.16, float and double */
    double storm[SCENE_COUNT];
    int method;
} candidate;

static candidate candidate_of(const lab_spec *spec, const cost_error *ce, int method)
{
    candidate c;
    int s;
    c.method = method;
    c.spec = *spec;
    c.ce = *ce;
    for (s = 0; s < SCENE_COUNT; s++) {
        c.err3[s] = ce->err[s];
        c.storm[s] = s == SCENE_ragdoll ? 0 : storm(Q16, *spec, s);
    }
    return c;
}

/* The same variant measured in another scalar: its worst sticks count too.
 * Each scalar runs the variants in the same order, so the k-th of one is
 * the k-th of the others. */
static void candidate_also(candidate *c, const cost_error *ce)
{
    int s;
    for (s = 0; s < SCENE_COUNT; s++) c->err3[s] = fmax(c->err3[s], ce->err[s]);
}

/* Adds the variant just measured in scalar v to the candidates: a new one
 * for Q16.16 (the first scalar), the k-th for each other. */
static void candidate_add(candidate *q, int *nq, int *seen, int v, const lab_spec *spec, const cost_error *ce,
                          int method)
{
    if (v == Q16) q[(*nq)++] = candidate_of(spec, ce, method);
    else candidate_also(&q[seen[v]], ce);
    seen[v]++;
}

static int storm_ok(const candidate *c)
{
    int s;
    for (s = 0; s < SCENE_COUNT; s++)
        if (!(c->storm[s] < STORM_LIMIT)) return 0;
    return 1;
}

/* Whether a costs less than b: by host time, but times within 3% of each
 * other (the noise of the machine) count as equal and the one with fewer
 * link solves a frame wins. x picks one scene, or -1 for the mean. */
static int cheaper(const candidate *a, const candidate *b, int x)
{
    double ta = x < 0 ? mean_ns(&a->ce) : a->ce.ns[x], tb = x < 0 ? mean_ns(&b->ce) : b->ce.ns[x];
    double sa = x < 0 ? mean_of(a->ce.solves) : a->ce.solves[x], sb = x < 0 ? mean_of(b->ce.solves) : b->ce.solves[x];
    if (fabs(ta - tb) > 0.03 * fmin(ta, tb)) return ta < tb;
    return sa < sb;
}

static const char *describe(const candidate *c)
{
    static char text[128];
    const lab_spec *sp = &c->spec;
    snprintf(text, sizeof text, "%s solve, %d passes x %d substeps%s%s%s", sp->solve == LINK_FAST ? "fast" : "exact",
             sp->iterations, sp->substeps, sp->still > 0 ? ", early stop" : "", c->method ? ", " : "",
             c->method ? method_names[c->method] : "");
    return text;
}

/* Chooses among the candidates and writes build/accuracy/default.csv. A
 * scene that no candidate keeps within the limit is named and left out of
 * the rule (it cannot decide between them); the choice is the cheapest
 * candidate within the limit in every other scene that also keeps the
 * chains and wheels within 1% in the storm. */
static void choose(const candidate *c, int n)
{
    const candidate *best = NULL, *cheapest[SCENE_COUNT] = { NULL };
    int i, s, reachable[SCENE_COUNT];
    csv out;
    printf("\nDefault: the cheapest variant with sticks within %.1f units in every scene, in every scalar\n",
           STICK_LIMIT);
    for (s = 0; s < SCENE_COUNT; s++) {
        for (i = 0; i < n; i++)
            if (c[i].err3[s] < STICK_LIMIT && (!cheapest[s] || cheaper(&c[i], cheapest[s], s)))
                cheapest[s] = &c[i];
        reachable[s] = cheapest[s] != NULL;
        if (reachable[s])
            printf("  %-8s cheapest within: %s: %.3f units, %.0f ns, %.1f solves\n", scene_names[s],
                   describe(cheapest[s]), cheapest[s]->err3[s], cheapest[s]->ce.ns[s],
                   cheapest[s]->ce.solves[s]);
        else
        {
            int k = 0;
            for (i = 1; i < n; i++)
                if (c[i].err3[s] < c[k].err3[s]) k = i;
            printf("  %-8s none of the %d variants keeps within %.1f units (the best: %.3f, %s)\n", scene_names[s],
                   n, STICK_LIMIT, c[k].err3[s], describe(&c[k]));
        }
    }
    printf("  storm (an impulse every 4 frames, every scale), worst chain or wheel stick:");
    for (i = 0; i < n; i++)
        if (c[i].method == METHOD_firmware && c[i].spec.still > 0 && c[i].spec.iterations >= 6 && c[i].spec.iterations <= 12)
            printf(" %d passes %.2f%%;", c[i].spec.iterations, 100 * worst(c[i].storm, SCENE_COUNT));
    printf("\n");
    for (i = 0; i < n; i++) {
        int ok = storm_ok(&c[i]);
        for (s = 0; s < SCENE_COUNT; s++)
            if (reachable[s] && !(c[i].err3[s] < STICK_LIMIT)) ok = 0;
        if (ok && (!best || cheaper(&c[i], best, -1))) best = &c[i];
    }
    csv_open(&out, ACC_DIR, "default.csv",
             "scene,reachable,solve,iterations,substeps,still,stick_max_units,storm_max_rel,ns_per_frame,solves_per_frame,method");
    if (best) {
        printf("  chosen: %s: %.0f ns and %.1f solves a frame on average\n", describe(best),
               mean_ns(&best->ce), mean_of(best->ce.solves));
        if (best->method != METHOD_firmware)
            printf("  the firmware keeps its own solver with %d passes (config.h): on the boards this one costs\n"
                   "  more than the M0's budget (docs/speed-and-accuracy.md)\n", SIM_ITERATIONS);
        else if (best->spec.iterations != SIM_ITERATIONS)
            printf("  the firmware has %d passes (config.h): the stress test's bones need them\n", SIM_ITERATIONS);
        for (s = 0; s < SCENE_COUNT; s++)
            fprintf(out.f, "%s,%d,%s,%d,%d,%.6g,%.6g,%.6g,%.1f,%.2f,%s\n", scene_names[s], reachable[s],
                    best->spec.solve == LINK_FAST ? "fast" : "exact", best->spec.iterations, best->spec.substeps,
                    best->spec.still, best->err3[s], best->storm[s], best->ce.ns[s], best->ce.solves[s],
                    method_names[best->method]);
    }
    csv_close(&out);
}

static void hand_sweep(csv *sweep_csv);

static void sweep(void)
{
    static const int substeps[] = { 1, 2, 3, 4, 6, 12 };
    static candidate q[2 * 32 + 6 + 32 + METHODS];
    csv c;
    int v, solve, it, k, m, nq = 0, seen[3] = { 0, 0, 0 };
    csv_open(&c, ACC_DIR, "sweep.csv",
             "scalar,solve,iterations,substeps,still,scene,stick_max_units,ns_per_frame,solves_per_frame,method");
    printf("\nSweep: worst stick error over the scenes (units) and mean host time per frame\n");
    for (v = 0; v < 3; v++)
        for (solve = 0; solve < 2; solve++)
            for (it = 1; it <= 32; it++) {
                lab_spec spec = spec_default(0);
                cost_error ce;
                spec.iterations = it;
                spec.solve = solve ? LINK_FAST : LINK_EXACT;
                spec.still = 0;
                spec.still_ragdoll = -1;
                ce = measure(v, spec);
                put(&c, v, &spec, &ce, METHOD_firmware);
                candidate_add(q, &nq, seen, v, &spec, &ce, METHOD_firmware);
                if (it == 1 || it == 4 || it == 8 || it == 12 || it == 16 || it == 32)
                    printf("%-7s %-6s %2d passes: %9.4f units %8.0f ns\n", variants[v]->name,
                           solve ? "fast" : "exact", it, worst_err(&ce), mean_ns(&ce));
            }
    /* Substeps against passes at equal work: s substeps of 12 / s passes. */
    printf("\nSubsteps x passes = 12 (fast solve, every pass)\n");
    for (v = 0; v < 3; v++)
        for (k = 0; k < (int)(sizeof substeps / sizeof substeps[0]); k++) {
            lab_spec spec = spec_default(0);
            cost_error ce;
            spec.substeps = substeps[k];
            spec.iterations = 12 / substeps[k];
            spec.solve = LINK_FAST;
            spec.still = 0;
            spec.still_ragdoll = -1;
            ce = measure(v, spec);
            put(&c, v, &spec, &ce, METHOD_firmware);
            candidate_add(q, &nq, seen, v, &spec, &ce, METHOD_firmware);
            printf("%-7s %2d x %2d: %9.4f units %8.0f ns\n", variants[v]->name, spec.substeps, spec.iterations,
                   worst_err(&ce), mean_ns(&ce));
        }
    /* The firmware's early stop (a pass moving nothing by SIM_CONVERGED ends
     * the frame), at each pass count. */
    printf("\nFast solve with the early stop\n");
    for (v = 0; v < 3; v++)
        for (it = 1; it <= 32; it++) {
            lab_spec spec = spec_default(0);
            cost_error ce;
            spec.iterations = it;
            ce = measure(v, spec);
            put(&c, v, &spec, &ce, METHOD_firmware);
            candidate_add(q, &nq, seen, v, &spec, &ce, METHOD_firmware);
            if (it % 4 == 0)
                printf("%-7s %2d passes: %9.4f units %8.0f ns\n", variants[v]->name, it, worst_err(&ce), mean_ns(&ce));
        }
    /* The methods against the wall's shock, beside the plain passes. */
    printf("\nMethods: the worst stick (RagDoll's, and over every scene) and the mean solves and host time\n");
    for (m = 1; m < METHODS; m++) {
        printf("%s: %s\n", method_names[m], method_texts[m]);
        for (v = 0; v < 3; v++) {
            lab_spec spec = method_spec(m);
            cost_error ce = measure(v, spec);
            put(&c, v, &spec, &ce, m);
            candidate_add(q, &nq, seen, v, &spec, &ce, m);
            printf("%-16s %-7s RagDoll %7.3f units, all %7.3f, %6.1f solves, %6.0f ns\n", method_names[m],
                   variants[v]->name, ce.err[SCENE_ragdoll], worst_err(&ce), ce.solves[SCENE_ragdoll], mean_ns(&ce));
        }
    }
    hand_sweep(&c);
    csv_close(&c);
    choose(q, nq);
}

/* ---- the hand --------------------------------------------------------- */

/* The pointer's hands (world.h sim_hand) side by side: each in every hand
 * run (lab.h LAB_HAND_*) at every scale in the three scalars, with the
 * firmware's solver. A row each in hand.csv; with a sweep's csv, a row each
 * there too (scene "held", the hand's accel in the scene's name). */
static const struct { const char *name; int kind; double accel; int passes; } hands[] = {
    { "rigid", HAND_RIGID, 0, 0 },
    { "limited", HAND_LIMITED, 1, 0 }, { "limited", HAND_LIMITED, 2, 0 }, { "limited", HAND_LIMITED, 4, 0 },
    { "limited", HAND_LIMITED, 8, 0 },
    { "limited", HAND_LIMITED, 1, 8 }, { "limited", HAND_LIMITED, 1, 7 }, { "limited", HAND_LIMITED, 1, 6 },
    { "limited", HAND_LIMITED, 1.25, 8 }, { "limited", HAND_LIMITED, 1.25, 7 }, { "limited", HAND_LIMITED, 1.5, 8 },
    { "limited", HAND_LIMITED, 2, 8 }, { "limited", HAND_LIMITED, 2, 6 },
    { "soft", HAND_SOFT, 1, 0 }, { "soft", HAND_SOFT, 2, 0 }, { "soft", HAND_SOFT, 4, 0 }, { "soft", HAND_SOFT, 8, 0 },
};
#define HANDS ((int)(sizeof hands / sizeof hands[0]))
static const char *const hand_scripts[LAB_HAND_SCRIPTS] = { "corner", "whirl", "whirl-hand", "whirl-foot",
                                                            "yank-head", "yank-hand", "yank-foot", "chain",
                                                            "wheel" };

/* Whether hands[h] is the firmware's (config.h). */
static int firmware_hand(int h)
{
    return hands[h].kind == SIM_HAND && hands[h].accel == SIM_HAND_ACCEL / 65536.0 &&
           (hands[h].passes ? hands[h].passes : SIM_ITERATIONS) == (SIM_HAND_PASSES ? SIM_HAND_PASSES : SIM_ITERATIONS);
}

static void hand_sweep(csv *sweep_csv)
{
    csv c;
    int h, v, k, level;
    csv_open(&c, ACC_DIR, "hand.csv",
             "hand,kind,accel,passes,scalar,script,scale_level,held_rel,held_units,settled_rel,solves,solves_max,reach,"
             "offset,ns_per_frame,firmware");
    printf("\nThe pointer's hand: worst stick held (and 1 s after), settled after, solves a held frame,\n"
           "frames to reach a still pointer, distance left from it (worst over runs, scales, scalars)\n");
    printf("%-8s %5s %6s %9s %9s %8s %8s %6s %8s %8s\n", "hand", "accel", "passes", "held %", "settled %", "solves", "most",
           "reach", "offset", "ns");
    for (h = 0; h < HANDS; h++) {
        double worst = 0, settled = 0, solves = 0, most = 0, offset = 0, ns_all = 0, units_worst[3] = { 0, 0, 0 };
        double ns_scalar[3] = { 0, 0, 0 }, solves_q16 = 0;
        int reach = 0, runs = 0;
        for (v = 0; v < 3; v++)
            for (level = 0; level < SCALE_LEVELS; level++)
                for (k = 0; k < LAB_HAND_SCRIPTS; k++) {
                    lab_spec spec = spec_default(SCENE_ragdoll);
                    lab_hand out;
                    double t0 = now_ns(), ns;
                    spec.scale_level = level;
                    spec.impulse_every = 0;
                    spec.hand_kind = hands[h].kind;
                    spec.hand_accel = hands[h].accel;
                    spec.hand_passes = hands[h].passes;
                    variants[v]->hand(&spec, k, &out);
                    ns = (now_ns() - t0) / (out.held_frames + 520);
                    fprintf(c.f, "%s,%d,%g,%d,%s,%s,%d,%.6g,%.6g,%.6g,%.2f,%.0f,%d,%.6g,%.1f,%d\n", hands[h].name,
                            hands[h].kind, hands[h].accel, hands[h].passes, variants[v]->name, hand_scripts[k], level, out.held_rel,
                            out.held_units, out.settled_rel, out.solves, out.solves_max, out.reach, out.offset, ns,
                            firmware_hand(h));
                    worst = fmax(worst, out.held_rel);
                    units_worst[v] = fmax(units_worst[v], out.held_units);
                    settled = fmax(settled, out.settled_rel);
                    most = fmax(most, out.solves_max);
                    offset = fmax(offset, out.offset);
                    if (reach >= 0) reach = out.reach < 0 ? -1 : (out.reach > reach ? out.reach : reach);
                    if (v == Q16) solves_q16 += out.solves / (SCALE_LEVELS * LAB_HAND_SCRIPTS);
                    solves += out.solves;
                    ns_scalar[v] += ns / (SCALE_LEVELS * LAB_HAND_SCRIPTS);
                    ns_all += ns;
                    runs++;
                }
        printf("%-8s %5g %6d %9.3f %9.3f %8.1f %8.0f %6d %8.3f %8.0f\n", hands[h].name, hands[h].accel,
               hands[h].passes ? hands[h].passes : SIM_ITERATIONS, 100 * worst,
               100 * settled, solves_q16, most, reach, offset, ns_all / runs);
        if (sweep_csv)
            for (v = 0; v < 3; v++)
                fprintf(sweep_csv->f, "%s,%s,%d,1,%.6g,held a=%g,%.6g,%.1f,%.2f,hand_%s\n", variants[v]->name,
                        SIM_LINK_SOLVE == LINK_FAST ? "fast" : "exact", SIM_ITERATIONS, SIM_CONVERGED / 65536.0,
                        hands[h].accel, units_worst[v], ns_scalar[v], solves / runs, hands[h].name);
    }
    csv_close(&c);
}

/* The original's springs inside every pass with r = 0.03, the same with the
 * position-based dynamics correction r' = 1 - (1 - R)^(1/n) for the frame's
 * stiffness R = 1 - 0.97^12, and the firmware's: once a frame, R. */
static void springs(void)
{
    static const char *const models[3] = { "seed", "corrected", "once" };
    double per_frame = 1 - pow(0.97, 12);
    csv c;
    int m, n;
    csv_open(&c, ACC_DIR, "springs.csv", "model,iterations,sag");
    printf("\nA 150-unit spring standing on the floor: compression under its top ball (q16)\n");
    printf("%-10s", "passes");
    for (n = 2; n <= 16; n += 2) printf(" %7d", n);
    printf("\n");
    for (m = 0; m < 3; m++) {
        printf("%-10s", models[m]);
        for (n = 1; n <= 16; n++) {
            double r = m == 0 ? 0.03 : m == 1 ? 1 - pow(1 - per_frame, 1.0 / n) : per_frame;
            double sag = lab_api_q16.spring_sag(150, n, m == 2 ? SPRINGS_ONCE : SPRINGS_EACH_PASS, r, 600);
            fprintf(c.f, "%s,%d,%.6g\n", models[m], n, sag);
            if (n % 2 == 0) printf(" %6.2f%%", 100 * sag);
        }
        printf("\n");
    }
    csv_close(&c);
}

static int accuracy(void)
{
    deviation_and_constraints();
    energy();
    creep_and_fall();
    springs();
    sweep();
    return 0;
}

int main(int argc, char **argv)
{
    if (argc >= 2 && strcmp(argv[1], "bench") == 0) {
        /* Digit by digit, held once past the range: no wrap, no sign. */
        const char *p = argc > 2 ? argv[2] : "31";
        int r = 0;
        if (argc > 3) die("usage: lab bench [REPEATS]");
        for (; *p >= '0' && *p <= '9'; p++)
            if (r <= 256) r = r * 10 + (*p - '0');
        if (*p || r < 30 || r > 256)
            die("bench: repeats '%s' is not a whole number from 30 to 256", argc > 2 ? argv[2] : "31");
        return bench(r);
    }
    if (argc == 2 && strcmp(argv[1], "accuracy") == 0) return accuracy();
    if (argc == 2 && strcmp(argv[1], "hand") == 0) return hand_sweep(NULL), 0;
    if (argc == 2 && strcmp(argv[1], "charts") == 0) return lab_charts(ACC_DIR, "build/bench", "docs");
    die("usage: lab bench [REPEATS] | lab accuracy | lab hand | lab charts");
    return 2;
}
