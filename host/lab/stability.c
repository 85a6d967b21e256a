/* stability.c: make stability: where the integrators, the relaxations and
 * Q16.16 itself break. Each part writes a CSV to
 * build/stability/ with a copy beside its SVG maps or charts in docs/, and
 * prints its boundary figures. The kernels are in stability_kernels.c; the
 * range and degenerate probes run the firmware's world through lab_api. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "lab.h"
#include "stability_kernels.h"
#include "svg.h"

#define OUT_DIR "build/stability"
#define DOC_DIR "docs"

static const char *const scalar_names[3] = { "q16", "float", "double" };
static const char *const scalar_titles[3] = { "Q16.16", "float", "double" };
static const lab_api *const variants[3] = { &lab_api_q16, &lab_api_float, &lab_api_double };

static void die(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("stability: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    exit(2);
}

static void make_dir(const char *d)
{
    if (mkdir(d, 0777) != 0 && errno != EEXIST) die("%s: %s", d, strerror(errno));
}

/* A CSV written to build/stability/NAME.tmp, renamed when complete, then
 * copied to docs/stability-NAME the same way, so neither is ever half done. */
typedef struct { FILE *f; char name[64], path[128], tmp[136]; } csv;

static void csv_open(csv *c, const char *name, const char *header)
{
    memset(c, 0, sizeof *c);   /* a fresh one: callers pass it uninitialised */
    snprintf(c->name, sizeof c->name, "%s", name);
    snprintf(c->path, sizeof c->path, "%s/%s", OUT_DIR, name);
    snprintf(c->tmp, sizeof c->tmp, "%s.tmp", c->path);
    if (!(c->f = fopen(c->tmp, "w"))) die("cannot write %s: %s", c->tmp, strerror(errno));
    fprintf(c->f, "%s\n", header);
}

static void finish(FILE *f, const char *tmp, const char *path)
{
    int bad = ferror(f);
    if (fclose(f) != 0) bad = 1;
    if (bad || rename(tmp, path) != 0) {
        int e = errno;
        remove(tmp);
        die("cannot write %s: %s", path, strerror(e));
    }
    printf("written: %s\n", path);
}

static void csv_close(csv *c)
{
    char doc[160], tmp[168], buf[1 << 14];
    FILE *in, *out;
    size_t n;
    finish(c->f, c->tmp, c->path);
    snprintf(doc, sizeof doc, "%s/stability-%s", DOC_DIR, c->name);
    snprintf(tmp, sizeof tmp, "%s.tmp", doc);
    if (!(in = fopen(c->path, "rb"))) die("cannot read %s: %s", c->path, strerror(errno));
    if (!(out = fopen(tmp, "wb"))) die("cannot write %s: %s", tmp, strerror(errno));
    while ((n = fread(buf, 1, sizeof buf, in)) > 0) fwrite(buf, 1, n, out);
    if (ferror(in)) die("cannot read %s", c->path);
    fclose(in);
    finish(out, tmp, doc);
}

static void write_map(const char *name, const svg_map *m)
{
    char path[128], err[256];
    snprintf(path, sizeof path, "%s/%s", DOC_DIR, name);
    if (svg_write_map(path, m, err, sizeof err) != 0) die("%s", err);
    printf("written: %s\n", path);
}

static void write_chart(const char *name, const svg_chart *c, const svg_series *s, int ns)
{
    char path[128], err[256];
    snprintf(path, sizeof path, "%s/%s", DOC_DIR, name);
    if (svg_write_chart(path, c, s, ns, err, sizeof err) != 0) die("%s", err);
    printf("written: %s\n", path);
}

/* Every map's three classes read alike: holds in green, breaking slowly
 * (grows, stalls) in orange, breaks (blows up, diverges) in dark red. They
 * differ in lightness as well as hue, so they stay apart under the common
 * colour vision deficiencies, and in grey. */
static const char *const class_colours[3] = { "#009E73", "#E69F00", "#8E1B10" };

/* ---- integrators ------------------------------------------------------- */

/* omega_max dt 0.05..2.5 against the motion lost per step, 0..0.5, on an
 * 8-mass chain for 2000 steps: long enough that explicit Euler's slowest
 * growth on the grid, (1 + 0.05^2) a step, shows (x12 between the halves). */
#define INT_MASSES 8
#define INT_STEPS 2000
#define INT_NX 50
#define INT_NY 51
#define INT_STEP 0.05 /* the grid's step: a boundary is drawn between two cells */

static const char *const int_names[STAB_INTEGRATORS] = { "euler", "symplectic", "verlet" };
static const char *const int_titles[STAB_INTEGRATORS] = { "Explicit Euler", "Symplectic Euler",
                                                          "The original's Verlet" };
static const char *const energy_names[3] = { "stable", "grows", "blows_up" };

/* Linear theory on the highest mode, d = 1 - loss: explicit Euler's
 * eigenvalues have |l|^2 = d + (w dt)^2, stable below sqrt(1 - d); the
 * symplectic pair (one recurrence) l^2 - (1 + d - (w dt)^2) l + d = 0,
 * stable (Jury) while (w dt)^2 < 2 (1 + d): 2 undamped, sqrt(3) at d = 1/2. */
static double int_theory(int m, double loss)
{
    return m == STAB_EULER ? sqrt(loss) : sqrt(2 * (2 - loss));
}

/* The largest omega dt of a row's unbroken stable run from the left; 0
 * when its first cell is already unstable. */
static double last_stable(const unsigned char *row, const double *xs, int nx)
{
    int i;
    for (i = 0; i < nx && row[i] == 0; i++) {}
    return i ? xs[i - 1] : 0;
}

static void integrators(void)
{
    static unsigned char cls[STAB_INTEGRATORS][2][INT_NY * INT_NX];
    static double xs[INT_NX], ys[INT_NY], bound[STAB_INTEGRATORS][2][INT_NY], edge[INT_NY];
    static const double report[] = { 0, 0.01, 0.1, 0.25, 0.5 };
    csv c;
    int m, s, i, j, r;
    for (i = 0; i < INT_NX; i++) xs[i] = INT_STEP * (i + 1);
    for (j = 0; j < INT_NY; j++) ys[j] = 0.01 * j;
    csv_open(&c, "integrators.csv", "integrator,scalar,omega_dt,loss,class,energy_ratio");
    for (m = 0; m < STAB_INTEGRATORS; m++)
        for (s = 0; s < 2; s++) {
            for (j = 0; j < INT_NY; j++) {
                for (i = 0; i < INT_NX; i++) {
                    stab_chain_result res = stab_chain(m, s, INT_MASSES, xs[i], ys[j], INT_STEPS);
                    cls[m][s][j * INT_NX + i] = (unsigned char)res.cls;
                    fprintf(c.f, "%s,%s,%.2f,%.2f,%s,%.4g\n", int_names[m], scalar_names[s], xs[i], ys[j],
                            energy_names[res.cls], res.ratio);
                }
                bound[m][s][j] = last_stable(&cls[m][s][j * INT_NX], xs, INT_NX);
            }
        }
    csv_close(&c);
    for (m = 0; m < STAB_INTEGRATORS; m++)
        for (s = 0; s < 2; s++) {
            static const char *const names[3] = { "stable", "energy x2 (grows)", "blows up" };
            static double theory[INT_NY];
            char title[128], file[64], tlabel[64];
            svg_curve curves[2] = { { "measured edge", edge, ys, INT_NY, 0 },
                                    { tlabel, theory, ys, INT_NY, 1 } };
            svg_map map = { title, "omega_max dt (highest mode, one step)", "damping: motion lost a step (1 - d)",
                            0, 0, 800, 500, INT_NX, INT_NY, xs, ys, cls[m][s], 3, names, class_colours, curves,
                            2 };
            /* The theory's edge, held at the map's left side where it is
             * nearer 0 than the first cell (Euler undamped: never stable). */
            for (j = 0; j < INT_NY; j++) {
                edge[j] = bound[m][s][j] + INT_STEP / 2;
                theory[j] = fmax(int_theory(m, ys[j]), xs[0] - INT_STEP / 2);
            }
            snprintf(tlabel, sizeof tlabel, "theory: %s", m == STAB_EULER ? "sqrt(1 - d)" : "sqrt(2 (1 + d))");
            snprintf(title, sizeof title, "%s, %s: 8-mass chain, %d steps", int_titles[m], scalar_titles[s],
                     INT_STEPS);
            snprintf(file, sizeof file, "stability-%s-%s.svg", int_names[m], scalar_names[s]);
            write_map(file, &map);
        }
    printf("\nIntegrators: the largest stable omega_max dt (grid 0.05), %d masses, %d steps\n", INT_MASSES,
           INT_STEPS);
    printf("%-18s %6s %8s %8s %8s   (stable up to; the next cell 0.05 on is not)\n", "integrator", "loss",
           "theory", "q16", "float");
    for (m = 0; m < STAB_INTEGRATORS; m++)
        for (r = 0; r < (int)(sizeof report / sizeof report[0]); r++) {
            j = (int)lround(report[r] / 0.01);
            printf("%-18s %6.2f %8.3f %8.2f %8.2f\n", int_titles[m], ys[j], int_theory(m, ys[j]), bound[m][0][j],
                   bound[m][1][j]);
        }
    for (m = 0; m < STAB_INTEGRATORS; m++) {
        int differ = 0, grows[2] = { 0, 0 };
        for (s = 0; s < 2; s++)
            for (i = 0; i < INT_NX * INT_NY; i++) grows[s] += cls[m][s][i] == STAB_GROWS;
        for (i = 0; i < INT_NX * INT_NY; i++) differ += cls[m][0][i] != cls[m][1][i];
        printf("%-18s cells where q16 and float differ: %d of %d; 'grows' cells q16 %d, float %d\n", int_titles[m],
               differ, INT_NX * INT_NY, grows[0], grows[1]);
    }
    for (s = 0; s < 2; s++) {
        int differ = 0;
        for (i = 0; i < INT_NX * INT_NY; i++) differ += cls[STAB_SYMPLECTIC][s][i] != cls[STAB_VERLET][s][i];
        printf("symplectic Euler against Verlet, %s: %d cells differ (one recurrence, v = x - x_old)\n",
               scalar_names[s], differ);
    }
}

/* ---- relaxation --------------------------------------------------------- */

/* omega 0..2.2 by 0.05; two views: a 16-link chain after 1..32 passes, and
 * chains of 2..16 links after 32 passes. The maps are Q16.16's cells; the
 * titles count the cells where float differs. */
#define REL_NX 45
#define REL_STEP 0.05
#define REL_MIN_LINKS 2
#define REL_NL (STAB_MAX_LINKS - REL_MIN_LINKS + 1)

static const char *const rel_names[STAB_RELAXERS] = { "jacobi", "gauss-seidel" };
static const char *const rel_titles[STAB_RELAXERS] = { "Jacobi", "Gauss-Seidel" };
static const char *const relax_names[3] = { "converged", "stalled", "diverged" };

/* The smallest omega of a row that diverges, NAN when none. */
static double first_diverged(const unsigned char *row, const double *xs)
{
    int i;
    for (i = 0; i < REL_NX; i++)
        if (row[i] == STAB_DIVERGED) return xs[i];
    return NAN;
}

static void relaxation(void)
{
    static double xs[REL_NX], passes_y[STAB_MAX_PASSES], links_y[REL_NL];
    /* [method][scalar][view 0: passes, 1: links] cells, rows of REL_NX */
    static unsigned char cls[STAB_RELAXERS][2][2][STAB_MAX_PASSES * REL_NX];
    static double bound[STAB_RELAXERS][2][2][STAB_MAX_PASSES], edge[STAB_MAX_PASSES];
    double res[STAB_MAX_PASSES + 1];
    csv c;
    int m, s, v, i, j, n, k;
    for (i = 0; i < REL_NX; i++) xs[i] = REL_STEP * i;
    for (k = 0; k < STAB_MAX_PASSES; k++) passes_y[k] = k + 1;
    for (n = 0; n < REL_NL; n++) links_y[n] = n + REL_MIN_LINKS;
    csv_open(&c, "relaxation.csv", "method,scalar,links,passes,omega,class,residual_ratio");
    for (m = 0; m < STAB_RELAXERS; m++)
        for (s = 0; s < 2; s++)
            for (n = REL_MIN_LINKS; n <= STAB_MAX_LINKS; n++)
                for (i = 0; i < REL_NX; i++) {
                    stab_relax(m, s, n, xs[i], STAB_MAX_PASSES, res);
                    for (k = 1; k <= STAB_MAX_PASSES; k++) {
                        int cl = stab_relax_classify(res, k);
                        if (n == STAB_MAX_LINKS) cls[m][s][0][(k - 1) * REL_NX + i] = (unsigned char)cl;
                        if (k == STAB_MAX_PASSES) cls[m][s][1][(n - REL_MIN_LINKS) * REL_NX + i] = (unsigned char)cl;
                        if (n == STAB_MAX_LINKS || k == STAB_MAX_PASSES)
                            fprintf(c.f, "%s,%s,%d,%d,%.2f,%s,%.4g\n", rel_names[m], scalar_names[s], n, k, xs[i],
                                    relax_names[cl], res[k] / res[0]);
                    }
                }
    csv_close(&c);
    for (m = 0; m < STAB_RELAXERS; m++)
        for (v = 0; v < 2; v++) {
            static const char *const names[3] = { "converged (1e-3)", "stalled", "diverged" };
            static double theory[STAB_MAX_PASSES];
            int ny = v == 0 ? STAB_MAX_PASSES : REL_NL, differ = 0;
            const double *ys = v == 0 ? passes_y : links_y;
            char title[160], file[64], tlabel[64];
            svg_curve curves[2] = { { "measured: first diverging", edge, ys, ny, 0 }, { tlabel, theory, ys, ny, 1 } };
            svg_map map = { title, "restitution omega (over-relaxation above 1)",
                            v == 0 ? "passes (16 links)" : "links (32 passes)", 0, 0, 860, 500, REL_NX, ny, xs, ys,
                            cls[m][STAB_Q16][v], 3, names, class_colours, curves, 2 };
            for (s = 0; s < 2; s++)
                for (j = 0; j < ny; j++) bound[m][s][v][j] = first_diverged(&cls[m][s][v][j * REL_NX], xs);
            for (i = 0; i < ny * REL_NX; i++) differ += cls[m][0][v][i] != cls[m][1][v][i];
            /* The theory's limit in each row: SOR's 2 for Gauss-Seidel, the
             * chain's own for Jacobi (n links in the links view, 16 in the
             * passes view). */
            for (j = 0; j < ny; j++) {
                edge[j] = bound[m][STAB_Q16][v][j] - REL_STEP / 2;
                theory[j] = m == STAB_JACOBI ? stab_jacobi_limit(v == 0 ? STAB_MAX_LINKS : (int)links_y[j]) : 2.0;
            }
            if (m != STAB_JACOBI) snprintf(tlabel, sizeof tlabel, "theory: 2 (SOR)");
            else if (v == 0) snprintf(tlabel, sizeof tlabel, "theory: 2 / (1 + cos(pi / %d))", STAB_MAX_LINKS + 1);
            else snprintf(tlabel, sizeof tlabel, "theory: 2 / (1 + cos(pi / (n + 1)))");
            snprintf(title, sizeof title, "%s, Q16.16 (float differs in %d of %d cells)", rel_titles[m], differ,
                     ny * REL_NX);
            snprintf(file, sizeof file, "stability-relax-%s-%s.svg", rel_names[m], v == 0 ? "passes" : "links");
            write_map(file, &map);
        }
    printf("\nRelaxation: the smallest diverging omega (grid 0.05); theory: Jacobi 2 / (1 + cos(pi / (n + 1))),"
           " Gauss-Seidel 2\n");
    printf("%-13s %6s %6s %8s %8s %8s   (diverges from; 0.05 below does not)\n", "method", "links", "passes",
           "theory", "q16", "float");
    for (m = 0; m < STAB_RELAXERS; m++) {
        static const int at_links[] = { 2, 4, 8, 16 }, at_passes[] = { 1, 4, 11, 32 };
        for (k = 0; k < 4; k++) {
            int row = at_links[k] - REL_MIN_LINKS;
            printf("%-13s %6d %6d %8.3f %8.2f %8.2f\n", rel_titles[m], at_links[k], STAB_MAX_PASSES,
                   m == STAB_JACOBI ? stab_jacobi_limit(at_links[k]) : 2.0, bound[m][0][1][row], bound[m][1][1][row]);
        }
        for (k = 0; k < 4; k++)
            printf("%-13s %6d %6d %8.3f %8.2f %8.2f\n", rel_titles[m], STAB_MAX_LINKS, at_passes[k],
                   m == STAB_JACOBI ? stab_jacobi_limit(STAB_MAX_LINKS) : 2.0, bound[m][0][0][at_passes[k] - 1],
                   bound[m][1][0][at_passes[k] - 1]);
    }
    /* Where each converges at all: the omega range of converged cells after 32 passes. */
    for (m = 0; m < STAB_RELAXERS; m++)
        for (n = REL_MIN_LINKS; n <= STAB_MAX_LINKS; n += 2) {
            const unsigned char *row = &cls[m][STAB_Q16][1][(n - REL_MIN_LINKS) * REL_NX];
            double lo = NAN, hi = NAN;
            for (i = 0; i < REL_NX; i++)
                if (row[i] == STAB_CONVERGED) {
                    if (isnan(lo)) lo = xs[i];
                    hi = xs[i];
                }
            if (isnan(lo)) printf("%-13s %2d links, 32 passes: converged for no omega\n", rel_titles[m], n);
            else printf("%-13s %2d links, 32 passes: converged for omega %.2f..%.2f (q16)\n", rel_titles[m], n, lo, hi);
        }
}

/* ---- Q16.16 range -------------------------------------------------------- */

#define RANGE_MAX_VALUES 24
typedef struct {
    const char *name, *title, *xlabel;
    int frames;
    int by_sticks;   /* charted and judged by the stick error, not by the
                      * distance from double (bounces part the scalars) */
    int n;
    double v[RANGE_MAX_VALUES];
} range_kind;

/* Values up to and past Q16.16's 32767 (and float's 2^24 = 16.8 million,
 * where its step between numbers reaches one unit). The wheel's far rim is
 * at 612 + X, so Q16.16 should hold at 32100 and overflow at 32200. */
static const range_kind kinds[LAB_RANGE_KINDS] = {
    { "coordinate", "A stick wheel spinning at coordinate +X for 600 frames", "coordinate offset X (units)", 600, 0,
      21, { 1, 10, 100, 1e3, 3e3, 1e4, 1.6e4, 2e4, 3e4, 3.2e4, 3.21e4, 3.22e4, 3.3e4, 1e5, 3e5, 1e6, 3e6, 8e6,
            1.7e7, 3e7, 1e8 } },
    { "speed", "Wheel6 thrown at speed X, free space, 60 frames", "speed X (units per frame)", 60, 0, 18,
      { 0.1, 1, 3, 10, 20, 24, 30, 100, 1e3, 1e4, 3e4, 3.3e4, 1e5, 1e6, 1e9, 1e12, 1e20, 1e30 } },
    { "impulse", "Wheel6 hit by a blow of X (world_hit), free space, 60 frames", "blow X (units per frame)", 60, 0,
      20, { 0.1, 1, 3, 10, 20, 24, 30, 100, 1e3, 3e3, 1e4, 2e4, 2.3e4, 2.5e4, 3e4, 1e5, 1e6, 1e9, 1e20, 1e30 } },
    { "scale", "Wheel6 built and run at scale X in the window, 300 frames", "scale factor X", 300, 1, 22,
      { 0.005, 0.01, 0.015, 0.019, 0.0196, 0.02, 0.03, 0.05, 0.1, 0.3, 0.64, 1, 1.5, 2, 2.5, 3, 3.2, 3.5, 4, 10,
        30, 100 } },
};

static const char *verdict(const lab_probe *p, double dev, int by_sticks)
{
    if (!p->finite || p->saturated) return "overflow";
    if (!p->inside) return "leaves window";
    if (p->moved == 0) return "frozen";
    if (!(p->stick_end <= 0.01)) return "sticks over 1%";
    if (!by_sticks && !(dev <= 1)) return "error over 1 unit";
    return "ok";
}

static double deviation(const lab_probe *a, const lab_probe *b)
{
    double m = 0;
    int i;
    for (i = 0; i < a->npoints; i++) {
        double d = hypot(a->xy[2 * i] - b->xy[2 * i], a->xy[2 * i + 1] - b->xy[2 * i + 1]);
        if (!(d == d)) return INFINITY;
        m = fmax(m, d);
    }
    return m;
}

#define SHOWN_MIN 1e-6 /* the charts' floor: smaller values are drawn there */

/* Why a run counts as broken, a verdict of verdict() above at a time. */
static const struct { const char *verdict, *why; } broken_why[] = {
    { "overflow", "a value past Q16.16's 32767, or not finite" },
    { "leaves window", "a ball ends outside the window" },
    { "frozen", "no ball moves at all" },
    { "sticks over 1%", "a stick ends over 1% off its length" },
    { "error over 1 unit", "over a unit from the double run" },
};

/* v as %g, its exponent without '+' and leading zeros: 1.7e7, not 1.7e+07. */
static const char *short_g(char *buf, double v)
{
    char *e, *d;
    snprintf(buf, 32, "%g", v);
    if ((e = strchr(buf, 'e')) != NULL) {
        d = e + 1 + (e[1] == '-');
        if (*d == '+') memmove(d, d + 1, strlen(d));
        while (*d == '0' && d[1]) memmove(d, d + 1, strlen(d));
    }
    return buf;
}

/* The range chart's note: each verdict its charted runs (Q16.16, float)
 * meet, from the smallest X up, where, and why that is broken; for the
 * scale's frozen runs, why they freeze. Lines split at '\n', the
 * explanations indented by a tab. */
static void range_note(char *note, size_t size, int k, const range_kind *rk,
                       const char *const vd[3][RANGE_MAX_VALUES])
{
    enum { NB = sizeof broken_why / sizeof broken_why[0] };
    double lo[NB], hi[NB];
    int done[NB] = { 0 };
    int b, c, s, i, shown;
    size_t n = (size_t)snprintf(note, size, "broken, as each run ends:");
    for (b = 0; b < NB; b++) {
        lo[b] = INFINITY, hi[b] = -INFINITY;
        for (s = 0; s < 2; s++)
            for (i = 0; i < rk->n; i++)
                if (strcmp(vd[s][i], broken_why[b].verdict) == 0)
                    lo[b] = fmin(lo[b], rk->v[i]), hi[b] = fmax(hi[b], rk->v[i]);
    }
    for (shown = 0;; shown++) {
        char a[32], z[32];
        b = -1;
        for (c = 0; c < NB; c++)
            if (!done[c] && lo[c] <= hi[c] && (b < 0 || lo[c] < lo[b])) b = c;
        if (b < 0 && !shown) snprintf(note, size, "no run broken: every one ends ok");
        if (b < 0 || n >= size) break;
        done[b] = 1;
        if (lo[b] == hi[b])
            n += (size_t)snprintf(note + n, size - n, "\n%s at %s:\n\t%s", broken_why[b].verdict,
                                  short_g(a, lo[b]), broken_why[b].why);
        else
            n += (size_t)snprintf(note + n, size - n, "\n%s, %s to %s:\n\t%s", broken_why[b].verdict,
                                  short_g(a, lo[b]), short_g(z, hi[b]), broken_why[b].why);
        if (k == LAB_RANGE_SCALE && strcmp(broken_why[b].verdict, "frozen") == 0 && n < size)
            n += (size_t)snprintf(note + n, size - n,
                                  ": gravity,\n\t0.2 x scale a frame, is under the\n\tsettle hold's 1/256 unit,"
                                  " so the\n\twheel hangs in the air, its sticks\n\tas exact as they were built");
    }
}

static void range(void)
{
    csv c;
    int k, i, s;
    csv_open(&c, "range.csv", "probe,value,scalar,finite,saturated,inside,moved,stick_err,deviation,verdict");
    printf("\nQ16.16 range: every value's verdict in order, and the ok span (the run of ok values around the\n"
           "toy's own: coordinate 1, speed and blow 10, scale 1)\n");
    for (k = 0; k < LAB_RANGE_KINDS; k++) {
        const range_kind *rk = &kinds[k];
        double y[2][RANGE_MAX_VALUES], line_x[2] = { rk->v[0], rk->v[rk->n - 1] };
        double line_y[2] = { rk->by_sticks ? 0.01 : 1, rk->by_sticks ? 0.01 : 1 };
        unsigned char mark[2][RANGE_MAX_VALUES];
        const char *vd[3][RANGE_MAX_VALUES];
        for (i = 0; i < rk->n; i++) {
            lab_probe p[3];
            for (s = 0; s < 3; s++) variants[s]->range_probe(k, rk->v[i], rk->frames, &p[s]);
            for (s = 0; s < 3; s++) {
                double dev = deviation(&p[s], &p[2]);
                vd[s][i] = verdict(&p[s], dev, rk->by_sticks);
                fprintf(c.f, "%s,%.6g,%s,%d,%d,%d,%.6g,%.6g,%.6g,%s\n", rk->name, rk->v[i], scalar_names[s],
                        p[s].finite, p[s].saturated, p[s].inside, p[s].moved, p[s].stick_end, dev, vd[s][i]);
                if (s < 2) {
                    y[s][i] = fmax(rk->by_sticks ? p[s].stick_end : dev, SHOWN_MIN);
                    mark[s][i] = strcmp(vd[s][i], "ok") != 0;
                }
            }
        }
        for (s = 0; s < 3; s++) {
            /* The ok run around the toy's own value. */
            double own = k == LAB_RANGE_COORD ? 1 : k == LAB_RANGE_SCALE ? 1 : 10;
            int at = 0, lo, hi;
            while (at < rk->n - 1 && rk->v[at] < own) at++;
            /* NOLINTBEGIN(clang-analyzer-core.CallAndMessage): vd[s][0 .. n) is set
             * above; the analyzer assumes n may be 0 there and not here */
            for (lo = at; lo > 0 && strcmp(vd[s][lo - 1], "ok") == 0; lo--) {}
            for (hi = at; hi < rk->n - 1 && strcmp(vd[s][hi + 1], "ok") == 0; hi++) {}
            /* NOLINTEND(clang-analyzer-core.CallAndMessage) */
            printf("%-10s %-6s ok %g..%g;", rk->name, scalar_names[s], rk->v[lo], rk->v[hi]);
            if (lo > 0) printf(" below: %s at %g;", vd[s][lo - 1], rk->v[lo - 1]);
            if (hi < rk->n - 1) printf(" above: %s at %g", vd[s][hi + 1], rk->v[hi + 1]);
            printf("\n");
        }
        {
            char file[64], note[1024];
            svg_series ser[3] = { { "Q16.16", rk->v, y[0], rk->n, SVG_LINE_POINTS, mark[0], 0, 0 },
                                  { "float", rk->v, y[1], rk->n, SVG_LINE_POINTS, mark[1], 0, 0 },
                                  { rk->by_sticks ? "1%: the limit" : "1 unit: visible", line_x, line_y, 2,
                                    SVG_REFERENCE, NULL, 0, 0 } };
            svg_chart ch = { rk->title, rk->xlabel,
                             rk->by_sticks ? "stick error at the end (relative, floor 1e-6)"
                                           : "distance from double (units, floor 1e-6)",
                             1, 1, 880, 540, "outlined: broken, as below", 0, note };
            range_note(note, sizeof note, k, rk, vd);
            snprintf(file, sizeof file, "stability-range-%s.svg", rk->name);
            write_chart(file, &ch, ser, 3);
        }
    }
    csv_close(&c);
}

/* ---- degenerate geometry ------------------------------------------------ */

#define DEG_FRAMES 600
static const char *const deg_names[LAB_DEGEN_KINDS] = { "coincident", "zero-length", "stretched", "diagonal",
                                                        "folded", "folded-30" };
static const char *const deg_titles[LAB_DEGEN_KINDS] = {
    "coincident points", "zero-length sticks", "stretched corner to corner", "a stick as long as the diagonal",
    "wheels folded flat", "folded flat at 30 deg"
};

/* The charts show the first 120 frames (2 s), where every recovery
 * happens; the CSV and the table cover all 600 (10 s). */
#define DEG_SHOWN 120

static void degenerate(void)
{
    static double err[3][LAB_DEGEN_KINDS][DEG_FRAMES + 1], shown[LAB_DEGEN_KINDS][DEG_SHOWN + 1],
        frames[DEG_SHOWN + 1];
    lab_probe p[3][LAB_DEGEN_KINDS];
    csv c, sum;
    int k, s, f;
    for (f = 0; f <= DEG_SHOWN; f++) frames[f] = f;
    csv_open(&sum, "degenerate-summary.csv", "case,scalar,recovered_frame,finite,saturated,inside,stick_err_end");
    printf("\nDegenerate geometry, %d frames: the frame from which every stick stays within 1%% (-1: never)\n",
           DEG_FRAMES);
    printf("%-33s %-7s %9s %7s %7s %12s\n", "case", "scalar", "recovered", "finite", "inside", "stick err end");
    for (k = 0; k < LAB_DEGEN_KINDS; k++)
        for (s = 0; s < 3; s++) {
            variants[s]->degenerate(k, DEG_FRAMES, err[s][k], &p[s][k]);
            fprintf(sum.f, "%s,%s,%d,%d,%d,%d,%.6g\n", deg_names[k], scalar_names[s], p[s][k].recovered,
                    p[s][k].finite, p[s][k].saturated, p[s][k].inside, p[s][k].stick_end);
            printf("%-33s %-7s %9d %7s %7s %12.4g\n", deg_titles[k], scalar_names[s], p[s][k].recovered,
                   p[s][k].finite && !p[s][k].saturated ? "yes" : "NO", p[s][k].inside ? "yes" : "NO",
                   p[s][k].stick_end);
        }
    csv_close(&sum);
    /* Per frame, one column per case and scalar. */
    {
        char header[1024];
        size_t n = (size_t)snprintf(header, sizeof header, "frame");
        for (k = 0; k < LAB_DEGEN_KINDS; k++)
            for (s = 0; s < 3; s++)
                n += (size_t)snprintf(header + n, sizeof header - n, ",%s_%s", deg_names[k], scalar_names[s]);
        csv_open(&c, "degenerate.csv", header);
        for (f = 0; f <= DEG_FRAMES; f++) {
            fprintf(c.f, "%d", f);
            for (k = 0; k < LAB_DEGEN_KINDS; k++)
                for (s = 0; s < 3; s++) fprintf(c.f, ",%.4g", err[s][k][f]);
            fputc('\n', c.f);
        }
        csv_close(&c);
    }
    for (s = 0; s < 2; s++) {
        /* Six cases, each its colour and dashes, and the limit. */
        svg_series ser[LAB_DEGEN_KINDS + 1];
        double line_x[2] = { 0, DEG_SHOWN }, line_y[2] = { 0.01, 0.01 };
        char title[96], file[64];
        svg_chart ch = { title, "frame (60 frames a second)", "largest stick error (relative, floor 1e-6)", 0, 1,
                         860, 480, NULL, 0, NULL };
        for (k = 0; k < LAB_DEGEN_KINDS; k++) {
            for (f = 0; f <= DEG_SHOWN; f++) shown[k][f] = fmax(err[s][k][f], SHOWN_MIN);
            ser[k] = (svg_series){ deg_titles[k], frames, shown[k], DEG_SHOWN + 1, SVG_LINE, NULL, 0, 0 };
        }
        ser[LAB_DEGEN_KINDS] = (svg_series){ "1%: recovered", line_x, line_y, 2, SVG_REFERENCE, NULL, 0, 0 };
        snprintf(title, sizeof title, "Degenerate starts, %s: stick error over the first %d frames", scalar_titles[s],
                 DEG_SHOWN);
        snprintf(file, sizeof file, "stability-degenerate-%s.svg", scalar_names[s]);
        write_chart(file, &ch, ser, LAB_DEGEN_KINDS + 1);
    }
}

int main(int argc, char **argv)
{
    (void)argv;
    if (argc != 1) die("usage: stability (writes %s/ and %s/stability-*)", OUT_DIR, DOC_DIR);
    make_dir("build");
    make_dir(OUT_DIR);
    make_dir(DOC_DIR);
    integrators();
    relaxation();
    range();
    degenerate();
    return 0;
}
