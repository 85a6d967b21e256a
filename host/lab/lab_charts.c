/* lab_charts.c: the lab's SVG charts in docs/, drawn from the CSVs of lab
 * accuracy, lab bench and make bench-target (host side, stdio and math). */
#include "lab_charts.h"
#include "svg.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_NAMES  24 /* distinct scalars, solves, cores, models or methods in a file */
#define MAX_SERIES 42 /* in one chart: as many as svg.c draws distinct */

/* ---- CSV: a whole file split in place, columns looked up by name ---- */

/* The lab writes plain CSV (no quotes, no commas inside a field). Row 0 is
 * the header; blank lines are skipped but counted, so a message gives the
 * line an editor shows. text is NULL for an optional file that is absent. */
typedef struct {
    char path[512], *text, **cell; /* row r, column c: cell[r * ncols + c] */
    int *line, nrows, ncols;
} csv_table;

static int csv_fail(const csv_table *t, int row, const char *msg)
{
    fprintf(stderr, "lab charts: %s:%d: %s\n", t->path, t->line[row], msg);
    return -1;
}

static int file_fail(const char *path, const char *why)
{
    fprintf(stderr, "lab charts: cannot read %s: %s\n", path, why);
    return -1;
}

/* The file into t->text (read to the end: a size from ftell is no good for
 * a directory or a pipe); 1 when it is absent and optional. */
static int slurp(csv_table *t, int optional)
{
    FILE *f = fopen(t->path, "rb");
    size_t n = 0, cap = 0, got = 1;
    int en = 0;
    if (!f) return optional && errno == ENOENT ? 1 : file_fail(t->path, strerror(errno));
    errno = 0;
    while (got > 0 && !en) {
        if (n + 1 >= cap) { /* room for the text and its '\0' */
            char *grown = realloc(t->text, cap = cap ? 2 * cap : 1 << 16);
            if (!grown) {
                en = ENOMEM;
                break;
            }
            t->text = grown;
        }
        got = fread(t->text + n, 1, cap - 1 - n, f);
        n += got;
    }
    if (!en && ferror(f)) en = errno ? errno : EIO;
    fclose(f);
    if (en) return file_fail(t->path, strerror(en));
    t->text[n] = '\0';
    return strlen(t->text) == n ? 0 : file_fail(t->path, "not text (a NUL byte)");
}

/* dir/name into t: 0, 1 (optional and absent) or -1 after a message. */
static int csv_read(csv_table *t, const char *dir, const char *name, int optional)
{
    int lines = 1, line = 0, rc;
    char *p, *next;
    snprintf(t->path, sizeof t->path, "%s/%s", dir, name);
    if ((rc = slurp(t, optional)) != 0) return rc;
    t->ncols = 1;
    for (p = t->text; *p && *p != '\n'; p++) t->ncols += *p == ',';
    for (p = t->text; *p; p++) lines += *p == '\n';
    t->cell = malloc(sizeof *t->cell * (size_t)lines * (size_t)t->ncols);
    t->line = malloc(sizeof *t->line * (size_t)lines);
    if (!t->cell || !t->line) return file_fail(t->path, "out of memory");
    for (p = t->text; p; p = next) {
        size_t len;
        int c = 0;
        char *q, *comma;
        line++;
        if ((next = strchr(p, '\n'))) *next++ = '\0';
        if ((len = strlen(p)) > 0 && p[len - 1] == '\r') p[--len] = '\0';
        if (len == 0) continue;
        t->line[t->nrows] = line;
        for (q = p; q; q = comma ? comma + 1 : NULL, c++) {
            if ((comma = strchr(q, ','))) *comma = '\0';
            if (c < t->ncols) t->cell[t->nrows * t->ncols + c] = q;
        }
        if (c != t->ncols) {
            char msg[80];
            snprintf(msg, sizeof msg, "%d fields where the header has %d", c, t->ncols);
            return csv_fail(t, t->nrows, msg);
        }
        t->nrows++;
    }
    return t->nrows ? 0 : file_fail(t->path, "empty, no header");
}

static void csv_free(csv_table *t)
{
    free(t->text);
    free(t->cell);
    free(t->line);
}

/* The columns named in want, into col, or a message naming the first missing. */
static int csv_cols(const csv_table *t, const char *const *want, int n, int *col)
{
    int k;
    for (k = 0; k < n; k++) {
        char msg[96];
        for (col[k] = 0; col[k] < t->ncols && strcmp(t->cell[col[k]], want[k]) != 0; col[k]++) {}
        if (col[k] < t->ncols) continue;
        snprintf(msg, sizeof msg, "no column '%s' in the header", want[k]);
        return csv_fail(t, 0, msg);
    }
    return 0;
}

static const char *csv_str(const csv_table *t, int r, int c) { return t->cell[r * t->ncols + c]; }

/* inf and nan are numbers here (a run that blew up): the writer skips them. */
static int csv_num(const csv_table *t, int r, int c, double *v)
{
    const char *s = csv_str(t, r, c);
    char *end, msg[160];
    *v = strtod(s, &end);
    if (end != s && *end == '\0') return 0;
    snprintf(msg, sizeof msg, "%s '%.40s' is not a number", t->cell[c], s);
    return csv_fail(t, r, msg);
}

/* Series follow the order in which their names first appear in the file. */
typedef struct { const char *name[MAX_NAMES]; int n; } names;

static int csv_name(const csv_table *t, int r, int c, names *l, int *id)
{
    const char *s = csv_str(t, r, c);
    for (*id = 0; *id < l->n; ++*id)
        if (strcmp(l->name[*id], s) == 0) return 0;
    if (l->n == MAX_NAMES) {
        char msg[96];
        snprintf(msg, sizeof msg, "more than %d different values in column %s", MAX_NAMES,
                 t->cell[c]);
        return csv_fail(t, r, msg);
    }
    l->name[l->n] = s;
    return l->n++, 0;
}

/* ---- series and writing ---- */

/* ns series of up to cap points each, in one block, with labels and marks:
 * series k's x at xy[2k cap ..], its y at xy[(2k + 1) cap ..]. */
typedef struct {
    svg_series s[MAX_SERIES];
    char label[MAX_SERIES][64];
    double *xy;
    unsigned char *mark;
    int ns, cap;
} series_set;

/* set_free is due after this, whatever it returns. */
static int set_init(series_set *set, const csv_table *t, int ns, int cap, svg_style style)
{
    size_t n = (size_t)ns * (size_t)cap + 1;
    int k;
    set->ns = ns;
    set->cap = cap;
    set->xy = malloc(sizeof(double) * 2 * n);
    set->mark = calloc(n, 1);
    if (ns > MAX_SERIES) return csv_fail(t, 0, "too many series for one chart");
    if (!set->xy || !set->mark) return file_fail(t->path, "out of memory");
    for (k = 0; k < ns; k++) {
        set->label[k][0] = '\0';
        set->s[k] = (svg_series){ set->label[k], set->xy + (size_t)(2 * k) * (size_t)cap,
                                  set->xy + (size_t)(2 * k + 1) * (size_t)cap, 0, style, NULL, 0, 0 };
    }
    return 0;
}

static void set_free(series_set *set)
{
    free(set->xy);
    free(set->mark);
}

static void set_add(series_set *set, int k, double x, double y, int mark)
{
    size_t i = (size_t)set->s[k].n++, cap = (size_t)set->cap;
    set->xy[2 * (size_t)k * cap + i] = x;
    set->xy[(2 * (size_t)k + 1) * cap + i] = y;
    set->mark[(size_t)k * cap + i] = (unsigned char)mark;
}

/* Series k in colour c and marker m (svg.c's indices). */
static void series_look(series_set *set, int k, int c, int m)
{
    set->s[k].colour = c + 1;
    set->s[k].shape = m + 1;
}

/* The non-empty series into out_dir/name. out_dir is NULL in the checking
 * pass, which writes nothing. */
static int set_write(const series_set *set, const char *out_dir, const char *name,
                     const svg_chart *c)
{
    svg_series kept[MAX_SERIES];
    char path[600], err[700];
    int n = 0, k;
    if (!out_dir) return 0;
    for (k = 0; k < set->ns; k++)
        if (set->s[k].n > 0) kept[n++] = set->s[k];
    snprintf(path, sizeof path, "%s/%s", out_dir, name);
    if (svg_write_chart(path, c, kept, n, err, sizeof err) < 0) {
        fprintf(stderr, "lab charts: %s\n", err);
        return -1;
    }
    printf("written: %s\n", path);
    return 0;
}

/* ---- the sweep ---- */

/* One configuration over its scenes: the summed host time, the worst stick. */
typedef struct {
    int scalar, solve, method, n;
    double iterations, substeps, still, ns_sum, worst;
} config;

static int config_cmp(const void *pa, const void *pb)
{
    const config *a = pa, *b = pb;
    double d[] = { a->method - b->method, a->scalar - b->scalar, a->solve - b->solve, a->still - b->still,
                   a->substeps - b->substeps, a->iterations - b->iterations };
    int i;
    for (i = 0; i < 6; i++)
        if (d[i] != 0) return d[i] < 0 ? -1 : 1;
    return 0;
}

/* The sweep's configurations, sorted so that each line's points run in
 * order. One measured twice (the 1 x 12 row of the substep sweep repeats 12
 * passes) is merged. *cfg is the caller's to free, even on failure. */
static int sweep_configs(const csv_table *t, names *sc, names *so, names *me, config **cfg, int *n)
{
    static const char *const cols[] = { "scalar", "solve", "iterations", "substeps", "still",
                                        "stick_max_units", "ns_per_frame", "method" };
    int c[8], i, r;
    *n = 0;
    if (!(*cfg = malloc(sizeof **cfg * (size_t)t->nrows)))
        return file_fail(t->path, "out of memory");
    if (csv_cols(t, cols, 8, c) < 0) return -1;
    for (r = 1; r < t->nrows; r++) {
        config k = { 0, 0, 0, 0, 0, 0, 0, 0, -INFINITY };
        double err, ns;
        if (csv_name(t, r, c[7], me, &k.method) ||
            csv_name(t, r, c[0], sc, &k.scalar) || csv_name(t, r, c[1], so, &k.solve) ||
            csv_num(t, r, c[2], &k.iterations) || csv_num(t, r, c[3], &k.substeps) ||
            csv_num(t, r, c[4], &k.still) || csv_num(t, r, c[5], &err) || csv_num(t, r, c[6], &ns))
            return -1;
        for (i = 0; i < *n && config_cmp(&(*cfg)[i], &k) != 0; i++) {}
        if (i == *n) (*cfg)[(*n)++] = k;
        (*cfg)[i].ns_sum += ns;
        (*cfg)[i].n++;
        if (isnan(err) || err > (*cfg)[i].worst) (*cfg)[i].worst = err; /* a NaN stays */
    }
    qsort(*cfg, (size_t)*n, sizeof **cfg, config_cmp);
    return 0;
}

#define STICK_LABEL "worst stick error over the scenes (units)"

/* Every configuration, host cost against stick error, the front marked:
 * the plain passes by scalar and solve, the early stop and the substeps
 * apart. */
static int chart_host(const csv_table *t, const char *out)
{
    svg_chart ch = { "Stick error against host cost (every configuration of the sweep)",
                     "host time per physics frame (ns, mean over the scenes)", STICK_LABEL,
                     1, 1, 820, 520, "outlined: on the Pareto front", 1,
                     "faded: another configuration is\nboth cheaper and more accurate" };
    names sc = { { NULL }, 0 }, so = { { NULL }, 0 }, me = { { NULL }, 0 };
    series_set set = { .xy = NULL };
    config *cfg;
    double *ce = NULL; /* n costs, n errors, then n front flags */
    int n, rc = sweep_configs(t, &sc, &so, &me, &cfg, &n), plain = sc.n * so.n;
    /* The passes alone (the methods, sorted after them, have their chart). */
    while (n > 0 && cfg[n - 1].method != 0) n--;
    if (rc == 0) rc = set_init(&set, t, plain + 2 * sc.n, n, SVG_POINTS);
    if (rc == 0 && !(ce = malloc((2 * sizeof(double) + 1) * (size_t)n + 1)))
        rc = file_fail(t->path, "out of memory");
    if (rc == 0) {
        unsigned char *front = (unsigned char *)(ce + 2 * n);
        int i, v, s, k;
        for (i = 0; i < n; i++) ce[i] = cfg[i].ns_sum / cfg[i].n, ce[n + i] = cfg[i].worst;
        svg_pareto(ce, ce + n, n, front);
        for (v = 0; v < sc.n; v++) {
            for (s = 0; s < so.n; s++)
                snprintf(set.label[v * so.n + s], 64, "%s %s", sc.name[v], so.name[s]);
            snprintf(set.label[plain + v], 64, "%s early stop", sc.name[v]);
            snprintf(set.label[plain + sc.n + v], 64, "%s substeps > 1", sc.name[v]);
        }
        for (k = 0; k < set.ns; k++) set.s[k].mark = set.mark + (size_t)k * (size_t)n;
        /* Colour the scalar, marker the method (each solve, the early stop,
         * the substeps), when there are colours and markers enough; else
         * each series its own. */
        if (sc.n <= SVG_NCOLOURS && so.n + 2 <= SVG_NSHAPES)
            for (v = 0; v < sc.n; v++) {
                for (s = 0; s < so.n; s++) series_look(&set, v * so.n + s, v, s);
                series_look(&set, plain + v, v, so.n);
                series_look(&set, plain + sc.n + v, v, so.n + 1);
            }
        for (i = 0; i < n; i++) {
            const config *g = &cfg[i];
            k = g->still > 0 ? plain + g->scalar
              : g->substeps > 1 ? plain + sc.n + g->scalar : g->scalar * so.n + g->solve;
            /* svg_pareto (svg.c, out of the analyzer's sight) set front[0 .. n):
             * NOLINTNEXTLINE(clang-analyzer-core.CallAndMessage) */
            set_add(&set, k, ce[i], ce[n + i], front[i]);
        }
        rc = set_write(&set, out, "cost-error-host.svg", &ch);
    }
    set_free(&set);
    free(cfg);
    free(ce);
    return rc;
}

/* Without the early stop, worst stick error against the passes (one
 * substep, a line per scalar and solve) or, at equal work, against the
 * substeps (the fast solve, substeps x passes = 12, a line per scalar). */
static int chart_sweep_lines(const csv_table *t, const char *out, int by_substeps)
{
    static const svg_chart ch[2] = {
        { "Stick error against passes (one substep, no early stop)",
          "passes over the sticks per frame", STICK_LABEL, 0, 1, 720, 480, NULL, 0, NULL },
        { "Substeps against passes at equal work (substeps x passes = 12)",
          "substeps per frame (each of 12 / substeps passes)", STICK_LABEL, 0, 0, 720, 480,
          NULL, 0, NULL }
    };
    names sc = { { NULL }, 0 }, so = { { NULL }, 0 }, me = { { NULL }, 0 };
    series_set set = { .xy = NULL };
    config *cfg;
    int n, rc = sweep_configs(t, &sc, &so, &me, &cfg, &n), per = by_substeps ? 1 : so.n;
    if (rc == 0 && (rc = set_init(&set, t, sc.n * per, n, SVG_LINE_POINTS)) == 0) {
        int k, i;
        for (k = 0; k < set.ns; k++)
            /* NOLINTNEXTLINE(clang-analyzer-core.DivideZero): set.ns is sc.n * per, so per > 0 here */
            snprintf(set.label[k], 64, "%s%s%s", sc.name[k / per], by_substeps ? "" : " ",
                     by_substeps ? "" : so.name[k % per]);
        /* Colour the scalar, marker the solve, as on the cost chart. */
        if (sc.n <= SVG_NCOLOURS && per <= SVG_NSHAPES)
            for (k = 0; k < set.ns; k++) series_look(&set, k, k / per, k % per);
        for (i = 0; i < n; i++) {
            const config *g = &cfg[i];
            if (g->still != 0 || g->method != 0) continue;
            if (!by_substeps && g->substeps == 1)
                set_add(&set, g->scalar * per + g->solve, g->iterations, g->worst, 0);
            if (by_substeps && strcmp(so.name[g->solve], "fast") == 0 &&
                g->substeps * g->iterations == 12)
                set_add(&set, g->scalar, g->substeps, g->worst, 0);
        }
        rc = set_write(&set, out, by_substeps ? "substeps.svg" : "stick-iterations.svg",
                       &ch[by_substeps]);
    }
    set_free(&set);
    free(cfg);
    return rc;
}

/* The methods against the wall's shock: a series each, a point per
 * scalar, host cost against the worst stick (RagDoll's, in every run). */
static int chart_methods(const csv_table *t, const char *out)
{
    svg_chart ch = { "Methods against the wall's shock (each in Q16.16, float and double)",
                     "host time per physics frame (ns, mean over the scenes)", STICK_LABEL,
                     1, 1, 820, 520, NULL, 0, NULL };
    names sc = { { NULL }, 0 }, so = { { NULL }, 0 }, me = { { NULL }, 0 };
    series_set set = { .xy = NULL };
    config *cfg;
    int n, rc = sweep_configs(t, &sc, &so, &me, &cfg, &n);
    if (rc == 0 && (rc = set_init(&set, t, me.n, n, SVG_POINTS)) == 0) {
        int k, i;
        for (k = 0; k < me.n; k++) snprintf(set.label[k], 64, "%s", me.name[k]);
        for (i = 0; i < n; i++) {
            const config *g = &cfg[i];
            /* The passes alone for comparison: with the early stop, one substep.
             * The hands have their chart (chart_hand). */
            if (g->method == 0 && !(g->still > 0 && g->substeps == 1)) continue;
            if (strncmp(me.name[g->method], "hand_", 5) == 0) continue;
            set_add(&set, g->method, g->ns_sum / g->n, g->worst, 0);
        }
        rc = set_write(&set, out, "cost-error-methods.svg", &ch);
    }
    set_free(&set);
    free(cfg);
    return rc;
}

/* ---- the hands ---- */

/* The pointer's hands of lab hand (hand.csv): a point each, the link
 * solves of a held frame (Q16.16's mean over the runs: the M0's cost)
 * against the worst stick while held (any run, scale or scalar), a series
 * per kind; the firmware's outlined. */
#define MAX_HANDS 64
static int chart_hand(const csv_table *t, const char *out)
{
    static const char *const cols[] = { "hand", "accel", "passes", "scalar", "held_rel", "solves", "firmware" };
    svg_chart ch = { "The pointer's hands: worst stick while held against cost",
                     "link solves a held frame (mean over the hand runs, Q16.16)",
                     "worst stick while held and 1 s after (% of its length)", 0, 1, 820, 520,
                     "outlined: the firmware's (config.h)", 1, "5% is the toy's limit" };
    names kinds = { { NULL }, 0 };
    series_set set = { .xy = NULL };
    struct { int kind, ours; double accel, passes, solves, worst; int n; } h[MAX_HANDS];
    int c[7], r, i, k, nh = 0, rc;
    if (!t->text) return 0; /* no hand runs yet */
    if (csv_cols(t, cols, 7, c) < 0) return -1;
    for (r = 1; r < t->nrows; r++) {
        double accel, passes, rel, solves, ours;
        int kind;
        if (csv_name(t, r, c[0], &kinds, &kind) || csv_num(t, r, c[1], &accel) || csv_num(t, r, c[2], &passes) ||
            csv_num(t, r, c[4], &rel) || csv_num(t, r, c[5], &solves) || csv_num(t, r, c[6], &ours))
            return -1;
        for (i = 0; i < nh && !(h[i].kind == kind && h[i].accel == accel && h[i].passes == passes); i++) {}
        if (i == nh) {
            if (nh == MAX_HANDS) return csv_fail(t, r, "too many hands for one chart");
            h[nh].kind = kind, h[nh].accel = accel, h[nh].passes = passes, h[nh].ours = ours != 0;
            h[nh].solves = 0, h[nh].worst = 0, h[nh].n = 0;
            nh++;
        }
        h[i].worst = fmax(h[i].worst, 100 * rel);
        if (strcmp(csv_str(t, r, c[3]), "q16") == 0) h[i].solves += solves, h[i].n++;
    }
    rc = set_init(&set, t, kinds.n, nh, SVG_POINTS);
    if (rc == 0) {
        for (k = 0; k < kinds.n; k++) {
            snprintf(set.label[k], 64, "%s", kinds.name[k]);
            set.s[k].mark = set.mark + (size_t)k * (size_t)nh;
        }
        for (i = 0; i < nh; i++) set_add(&set, h[i].kind, h[i].n ? h[i].solves / h[i].n : 0, h[i].worst, h[i].ours);
        rc = set_write(&set, out, "cost-error-hand.svg", &ch);
    }
    set_free(&set);
    return rc;
}

/* ---- the other files ---- */

/* One (core, scalar) of bench-target's physics rows: at most MAX_NAMES
 * squared, as each column holds at most MAX_NAMES names. */
typedef struct {
    int core, scalar_id;
    const char *scalar;
    double sum, worst;
    int n;
} target_run;

/* The default configuration on each core: instructions per physics frame
 * (make bench-target) against the worst stick error of the same scalar's
 * run in constraints.csv, which lab accuracy runs with that default. */
static int chart_target(const csv_table *tg, const csv_table *cn, const char *out)
{
    static const char *const tcols[] = { "core", "scalar", "what", "instructions" };
    static const char *const ccols[] = { "run", "stick_max_units" };
    svg_chart ch = { "Stick error against target cost (the default configuration)",
                     "instructions per physics frame (mean over the scenes)", STICK_LABEL,
                     1, 0, 760, 480, NULL, 0, NULL };
    target_run p[MAX_NAMES * MAX_NAMES];
    names cores = { { NULL }, 0 }, scalars = { { NULL }, 0 };
    series_set set = { .xy = NULL };
    int tc[4], cc[2], np = 0, rc, i, r;
    if (!tg->text) {
        if (out)
            printf("lab charts: no %s (make bench-target): cost-error-target.svg not drawn\n",
                   tg->path);
        return 0;
    }
    if (csv_cols(tg, tcols, 4, tc) < 0 || csv_cols(cn, ccols, 2, cc) < 0) return -1;
    for (r = 1; r < tg->nrows; r++) {
        double ins;
        int core, scalar;
        if (csv_name(tg, r, tc[0], &cores, &core) < 0 ||
            csv_name(tg, r, tc[1], &scalars, &scalar) < 0 || csv_num(tg, r, tc[3], &ins) < 0)
            return -1;
        /* Not physics-peak (the worst frame), render or op. */
        if (strcmp(csv_str(tg, r, tc[2]), "physics") != 0) continue;
        for (i = 0; i < np && (p[i].core != core || p[i].scalar != scalars.name[scalar]); i++) {}
        if (i == np) p[np++] = (target_run){ core, scalar, scalars.name[scalar], 0, -INFINITY, 0 };
        p[i].sum += ins;
        p[i].n++;
    }
    for (r = 1; r < cn->nrows; r++) {
        double e;
        if (csv_num(cn, r, cc[1], &e) < 0) return -1;
        for (i = 0; i < np; i++)
            if (strcmp(p[i].scalar, csv_str(cn, r, cc[0])) == 0 && (isnan(e) || e > p[i].worst))
                p[i].worst = e;
    }
    /* A series a point, each named: colour the core, marker the scalar. */
    if ((rc = set_init(&set, tg, np, 1, SVG_POINTS)) == 0) {
        for (i = 0; i < np; i++) {
            snprintf(set.label[i], 64, "%s %s", cores.name[p[i].core], p[i].scalar);
            if (cores.n <= SVG_NCOLOURS && scalars.n <= SVG_NSHAPES)
                series_look(&set, i, p[i].core, p[i].scalar_id);
            set_add(&set, i, p[i].sum / p[i].n, p[i].worst, 0);
            if (out && p[i].worst == -INFINITY)
                printf("lab charts: no run %s in %s: its target points are not drawn\n",
                       p[i].scalar, cn->path);
        }
        rc = set_write(&set, out, "cost-error-target.svg", &ch);
    }
    set_free(&set);
    return rc;
}

/* Q16.16 and float against double over the script, in a chain, the largest
 * wheel and the ragdoll. */
static int chart_deviation(const csv_table *t, const char *out)
{
    static const char *const cols[] = { "scene", "frame", "q16_max", "float_max" };
    static const char *const scenes[] = { "Chain3", "Wheel6", "RagDoll" };
    svg_chart ch = { "Largest distance of a point from the double run", "frame (60 a second)",
                     "largest distance from double (units)", 0, 1, 720, 480, NULL, 0, NULL };
    series_set set = { .xy = NULL };
    int c[4], rc = csv_cols(t, cols, 4, c);
    if (rc == 0 && (rc = set_init(&set, t, 6, t->nrows, SVG_LINE)) == 0) {
        int k, r;
        for (k = 0; k < 6; k++) { /* colour the scene; q16 solid, float dashed */
            snprintf(set.label[k], 64, "%s %s", scenes[k / 2], k % 2 ? "float" : "q16");
            series_look(&set, k, k / 2, k % 2);
        }
        for (r = 1; r < t->nrows && rc == 0; r++) {
            double f, q, fl;
            if (csv_num(t, r, c[1], &f) || csv_num(t, r, c[2], &q) || csv_num(t, r, c[3], &fl))
                rc = -1;
            for (k = 0; k < 3 && rc == 0; k++) {
                if (strcmp(csv_str(t, r, c[0]), scenes[k]) != 0) continue;
                set_add(&set, 2 * k, f, q, 0);
                set_add(&set, 2 * k + 1, f, fl, 0);
            }
        }
        if (rc == 0) rc = set_write(&set, out, "deviation.svg", &ch);
    }
    set_free(&set);
    return rc;
}

/* A standing spring's sag against passes, for each spring model. */
static int chart_springs(const csv_table *t, const char *out)
{
    static const char *const cols[] = { "model", "iterations", "sag" };
    svg_chart ch = { "Spring sag against passes (a 150-unit spring on the floor)",
                     "passes over the sticks per frame", "compression under its top ball (%)",
                     0, 0, 720, 480, NULL, 0, NULL };
    names models = { { NULL }, 0 };
    series_set set = { .xy = NULL };
    int c[3], rc = csv_cols(t, cols, 3, c);
    if (rc == 0 && (rc = set_init(&set, t, MAX_NAMES, t->nrows, SVG_LINE_POINTS)) == 0) {
        int r;
        for (r = 1; r < t->nrows && rc == 0; r++) {
            double it, sag;
            int m;
            if (csv_name(t, r, c[0], &models, &m) || csv_num(t, r, c[1], &it) ||
                csv_num(t, r, c[2], &sag)) {
                rc = -1;
                break;
            }
            snprintf(set.label[m], 64, "%s", models.name[m]);
            set_add(&set, m, it, 100 * sag, 0);
        }
        if (rc == 0) rc = set_write(&set, out, "springs.svg", &ch);
    }
    set_free(&set);
    return rc;
}

/* ---- all of them ---- */

enum { SWEEP, DEVIATION, SPRINGS, TARGET, CONSTRAINTS, HAND, NFILES };

int lab_charts(const char *acc_dir, const char *bench_dir, const char *out_dir)
{
    csv_table t[NFILES];
    int rc, pass, k;
    memset(t, 0, sizeof t);
    rc = csv_read(&t[SWEEP], acc_dir, "sweep.csv", 0) ||
         csv_read(&t[DEVIATION], acc_dir, "deviation.csv", 0) ||
         csv_read(&t[SPRINGS], acc_dir, "springs.csv", 0) ||
         csv_read(&t[TARGET], bench_dir, "target.csv", 1) < 0 ||
         csv_read(&t[HAND], acc_dir, "hand.csv", 1) < 0;
    /* constraints.csv is read only for the target chart. */
    if (!rc && t[TARGET].text) rc = csv_read(&t[CONSTRAINTS], acc_dir, "constraints.csv", 0) != 0;
    /* Twice: first checking every file (out NULL, nothing written), so bad
     * input leaves the old charts alone; then writing. */
    for (pass = 0; pass < 2 && !rc; pass++) {
        const char *out = pass ? out_dir : NULL;
        rc = chart_host(&t[SWEEP], out) || chart_target(&t[TARGET], &t[CONSTRAINTS], out) ||
             chart_deviation(&t[DEVIATION], out) || chart_sweep_lines(&t[SWEEP], out, 0) ||
             chart_sweep_lines(&t[SWEEP], out, 1) || chart_springs(&t[SPRINGS], out) ||
             chart_methods(&t[SWEEP], out) || chart_hand(&t[HAND], out);
    }
    for (k = 0; k < NFILES; k++) csv_free(&t[k]);
    return rc ? 2 : 0;
}
