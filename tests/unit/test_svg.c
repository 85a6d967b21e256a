/* test_svg.c: checks the SVG chart writer: the Pareto front, what a chart
 * and a map contain, each series its own look, legends that list only what
 * is drawn, bad values skipped, tick labels once each, and file failures. */
#define _POSIX_C_SOURCE 200809L
#include "test.h"
#include "../../host/lab/svg.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char err[1024];
static char svg[1 << 16]; /* the file last read back */

static int exists(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0;
}

/* Reads path into svg as text: no NUL bytes, at least the XML header. */
static int read_svg(const char *path)
{
    FILE *f = fopen(path, "rb");
    size_t n;
    svg[0] = '\0';
    if (!f) {
        TEST_FAIL("cannot read %s: %s", path, strerror(errno));
        return -1;
    }
    n = fread(svg, 1, sizeof svg - 1, f);
    fclose(f);
    svg[n] = '\0';
    CHECK_MSG(n < sizeof svg - 1, "%s is larger than the test's buffer", path);
    CHECK_MSG(strlen(svg) == n, "%s has a NUL byte", path);
    CHECK_MSG(strncmp(svg, "<?xml", 5) == 0, "%s does not start with <?xml", path);
    CHECK_MSG(n > 7 && strcmp(svg + n - 7, "</svg>\n") == 0, "%s does not end with </svg>", path);
    return 0;
}

/* Tags balance and no number is NaN or infinite, in any spelling. */
static void check_well_formed(void)
{
    char low[sizeof svg];
    size_t i;
    for (i = 0; svg[i]; i++) low[i] = (char)tolower((unsigned char)svg[i]);
    low[i] = '\0';
    CHECK_EQ(test_count(svg, "<"), test_count(svg, ">"));
    CHECK_EQ(test_count(svg, "<g "), test_count(svg, "</g>"));
    CHECK_EQ(test_count(svg, "<text"), test_count(svg, "</text>"));
    CHECK_MSG(!strstr(low, "nan"), "the SVG contains 'nan'");
    CHECK_MSG(!strstr(low, "inf"), "the SVG contains 'inf'");
}

/* ---- the Pareto front ---- */

static void pareto_front_of_a_known_set(void)
{
    static const double cost[] = { 1, 2, 3, 4, 2, 5, 0.5, NAN, 3, INFINITY, 4 };
    static const double error[] = { 5, 3, 4, 1, 3, 1, 9, 0, 3, 0, -INFINITY };
    /* (3, 4) and (3, 3) lie behind (2, 3); (5, 1) behind (4, 1) on cost
     * alone; the equal pair (2, 3) hide neither; non-finite never count. */
    static const unsigned char want[] = { 1, 1, 0, 1, 1, 0, 1, 0, 0, 0, 0 };
    unsigned char got[sizeof want];
    size_t i;
    memset(got, 7, sizeof got);
    svg_pareto(cost, error, (int)sizeof want, got);
    for (i = 0; i < sizeof want; i++)
        CHECK_MSG(got[i] == want[i], "point %zu (%g, %g): on_front %d, want %d", i, cost[i],
                  error[i], got[i], want[i]);
    svg_pareto(cost, error, 0, got); /* nothing to do, and no crash */
}

/* ---- charts ---- */

static void chart_has_title_escaped_labels_and_one_group_per_series(void)
{
    static const char *const names[] = { "c.svg" };
    static const double x[] = { 1, 2, 3, 4 }, y[] = { 10, 20, 15, 30 };
    svg_series s[] = {
        { "fast & <exact>", x, y, 4, SVG_LINE_POINTS, NULL, 0, 0 },
        { "\"float\"", x, y, 3, SVG_POINTS, NULL, 0, 0 },
        { "line only", x, y, 3, SVG_LINE, NULL, 0, 0 },
        { NULL, x, y, 2, SVG_POINTS, NULL, 0, 0 },
    };
    svg_chart c = { "Cost & error", "time per frame (us)", "error <max> (units)", 0, 0, 0, 0, NULL, 0, NULL };
    const char *path;
    if (test_make_tmpdir("svg") < 0) return;
    path = test_tmp_path("c.svg");
    CHECK_MSG(svg_write_chart(path, &c, s, 4, err, sizeof err) == 0, "%s", err);
    if (read_svg(path) == 0) {
        check_well_formed();
        CHECK_STR_HAS(svg, "Cost &amp; error");
        CHECK_STR_HAS(svg, "fast &amp; &lt;exact&gt;");
        CHECK_STR_HAS(svg, "&quot;float&quot;");
        CHECK_STR_HAS(svg, "time per frame (us)");
        CHECK_STR_HAS(svg, "error &lt;max&gt; (units)");
        CHECK_MSG(!strstr(svg, "<exact>") && !strstr(svg, "<max>"), "a label is not escaped");
        /* Line and points: one polyline, a circle a point. */
        CHECK_EQ(test_count(test_svg_group(svg, "series-0"), "<polyline"), 1);
        CHECK_EQ(test_count(test_svg_group(svg, "series-0"), "<circle"), 4);
        /* Points only, the second shape (a square polygon). */
        CHECK_EQ(test_count(test_svg_group(svg, "series-1"), "<polyline"), 0);
        CHECK_EQ(test_count(test_svg_group(svg, "series-1"), "<polygon"), 3);
        /* Line only: no markers. */
        CHECK_EQ(test_count(test_svg_group(svg, "series-2"), "<polyline"), 1);
        CHECK_EQ(test_count(test_svg_group(svg, "series-2"), "<polygon") + test_count(test_svg_group(svg, "series-2"), "<circle"), 0);
        CHECK_EQ(test_count(test_svg_group(svg, "series-3"), "<polygon"), 2);
        /* Three labelled series in the legend, the unlabelled one not. */
        CHECK_EQ(test_count(test_svg_group(svg, "legend"), "<text"), 3);
        CHECK_STR_HAS(svg, "#0072B2");
        CHECK_STR_HAS(svg, "#E69F00");
    }
    test_remove_tmpdir(names, 1);
}

static void chart_skips_values_it_cannot_draw(void)
{
    static const char *const names[] = { "bad.svg", "none.svg", "one.svg", "flat.svg" };
    /* On log axes only (1, 1), (10, 100) and (1e-3, 5e-2) can be drawn. */
    static const double x[] = { 1, NAN, INFINITY, -1, 0, 10, 3, -INFINITY, 1e-3, 1e300 };
    static const double y[] = { 1, 2, 3, 4, 5, 100, NAN, 7, 5e-2, 1 };
    static const double flat_x[] = { 3, 3, 3 }, flat_y[] = { 0, 0, 0 }, nan_y[] = { NAN, NAN, NAN };
    static const unsigned char mark[] = { 1, 1, 1, 1, 1, 0, 1, 1, 1, 1 };
    svg_series s = { "sparse", x, y, 10, SVG_LINE_POINTS, mark, 0, 0 };
    svg_chart c = { "Bad values", "cost", "error", 1, 1, 320, 200, NULL, 0, NULL };
    const char *path;
    if (test_make_tmpdir("svg") < 0) return;
    path = test_tmp_path("bad.svg");
    CHECK_MSG(svg_write_chart(path, &c, &s, 1, err, sizeof err) == 0, "%s", err);
    if (read_svg(path) == 0) {
        check_well_formed();
        CHECK_EQ(test_count(test_svg_group(svg, "series-0"), "<circle"), 3);
        CHECK_EQ(test_count(test_svg_group(svg, "series-0"), "class=\"mark\""), 2); /* (10, 100) is not marked */
        CHECK_EQ(test_count(test_svg_group(svg, "series-0"), "<polyline"), 1);
    }
    /* Nothing drawable at all: still a chart with axes, no series marks. */
    s = (svg_series){ "nothing", x, nan_y, 3, SVG_LINE_POINTS, NULL, 0, 0 };
    path = test_tmp_path("none.svg");
    CHECK_MSG(svg_write_chart(path, &c, &s, 1, err, sizeof err) == 0, "%s", err);
    if (read_svg(path) == 0) {
        check_well_formed();
        CHECK_EQ(test_count(test_svg_group(svg, "series-0"), "<circle") + test_count(test_svg_group(svg, "series-0"), "<polyline"), 0);
        CHECK_STR_HAS(svg, ">1<"); /* a log axis always shows a power of ten */
        CHECK_EQ(test_count(svg, "id=\"legend\""), 0); /* nothing drawn, nothing listed */
    }
    /* One point, and all points equal (zero on a linear axis): both draw. */
    c.xlog = c.ylog = 0;
    s = (svg_series){ "one", flat_x, flat_y, 1, SVG_POINTS, NULL, 0, 0 };
    path = test_tmp_path("one.svg");
    CHECK_MSG(svg_write_chart(path, &c, &s, 1, err, sizeof err) == 0, "%s", err);
    if (read_svg(path) == 0) {
        check_well_formed();
        CHECK_EQ(test_count(test_svg_group(svg, "series-0"), "<circle"), 1);
    }
    s.n = 3;
    s.style = SVG_LINE_POINTS;
    path = test_tmp_path("flat.svg");
    CHECK_MSG(svg_write_chart(path, &c, &s, 1, err, sizeof err) == 0, "%s", err);
    if (read_svg(path) == 0) {
        check_well_formed();
        CHECK_EQ(test_count(test_svg_group(svg, "series-0"), "<circle"), 3);
        CHECK_EQ(test_count(test_svg_group(svg, "series-0"), "<polyline"), 1);
    }
    test_remove_tmpdir(names, 4);
}

static void log_ticks_label_every_power_of_ten(void)
{
    static const char *const names[] = { "log.svg", "lin.svg" };
    static const double x[] = { 1e-3, 1e-1, 1e2 }, y[] = { 1e2, 1, 1e-3 };
    static const char *const powers[] = { ">0.001<", ">0.01<", ">0.1<", ">1<", ">10<", ">100<" };
    static const double lx[] = { 0, 10 }, ly[] = { -0.3, 0.7 };
    svg_series s = { "decades", x, y, 3, SVG_LINE_POINTS, NULL, 0, 0 };
    svg_chart c = { "Log", "x", "y", 1, 1, 0, 0, NULL, 0, NULL };
    const char *path;
    int i;
    if (test_make_tmpdir("svg") < 0) return;
    path = test_tmp_path("log.svg");
    CHECK_MSG(svg_write_chart(path, &c, &s, 1, err, sizeof err) == 0, "%s", err);
    if (read_svg(path) == 0) {
        check_well_formed();
        for (i = 0; i < 6; i++) CHECK_EQ(test_count(svg, powers[i]), 2); /* on x and on y */
        CHECK_MSG(!strstr(svg, ">1000<") && !strstr(svg, ">0.0001<"), "a tick outside the data");
    }
    /* Linear: steps of 2 over 0..10, of 0.2 over -0.3..0.7, and no "-0". */
    s = (svg_series){ "linear", lx, ly, 2, SVG_LINE, NULL, 0, 0 };
    c.xlog = c.ylog = 0;
    path = test_tmp_path("lin.svg");
    CHECK_MSG(svg_write_chart(path, &c, &s, 1, err, sizeof err) == 0, "%s", err);
    if (read_svg(path) == 0) {
        check_well_formed();
        CHECK_STR_HAS(svg, ">0<");
        CHECK_STR_HAS(svg, ">2<");
        CHECK_STR_HAS(svg, ">10<");
        CHECK_STR_HAS(svg, ">-0.2<");
        CHECK_STR_HAS(svg, ">0.0<");
        CHECK_STR_HAS(svg, ">0.6<");
        CHECK_MSG(!strstr(svg, ">-0<") && !strstr(svg, ">-0.0<"), "a tick printed as minus zero");
    }
    test_remove_tmpdir(names, 2);
}

/* ---- maps ---- */

static void map_draws_cells_legend_and_curves(void)
{
    static const char *const names[] = { "map.svg" };
    static const double xs[] = { 0.1, 1, 10 }, ys[] = { 4, 8 };
    /* Classes 0 and 2 only: class 1 is named but no cell has it. */
    static const unsigned char cls[] = { 0, 0, 2, /* y = 4 */ 2, 2, 9 /* no class: blank */ };
    static const char *const cnames[] = { "stable", "grows", "blows up & <stops>" };
    static const char *const colours[] = { "#009E73", "#E69F00", "#8E1B10" };
    static const double bx[] = { 0.1, 1, NAN, 10 }, by[] = { 6, 5, 5, 7 }, tx[] = { 2, 2 }, ty[] = { 4, 8 };
    static const double none[] = { NAN, NAN };
    svg_curve curves[] = { { "edge", bx, by, 4, 0 }, { "nowhere", none, none, 2, 0 }, { "theory", tx, ty, 2, 1 } };
    svg_map m = { "Stability", "dt (s)", "iterations", 1, 0, 0, 0, 3, 2, xs, ys, cls,
                  3, cnames, colours, curves, 3 };
    const char *path;
    if (test_make_tmpdir("svg") < 0) return;
    path = test_tmp_path("map.svg");
    CHECK_MSG(svg_write_map(path, &m, err, sizeof err) == 0, "%s", err);
    if (read_svg(path) == 0) {
        char legend[1 << 14];
        check_well_formed();
        snprintf(legend, sizeof legend, "%s", test_svg_group(svg, "legend"));
        CHECK_STR_HAS(svg, "Stability");
        /* The legend names what the map shows, and only that. */
        CHECK_STR_HAS(legend, ">stable<");
        CHECK_STR_HAS(legend, "blows up &amp; &lt;stops&gt;");
        CHECK_MSG(!strstr(legend, "grows"), "a class no cell has is in the legend");
        CHECK_STR_HAS(legend, ">edge<");
        CHECK_STR_HAS(legend, ">theory<");
        CHECK_MSG(!strstr(legend, "nowhere"), "a curve with nothing drawn is in the legend");
        CHECK_EQ(test_count(legend, "<text"), 4);
        /* The given colours, on cells and in the legend; class 1's nowhere. */
        CHECK_EQ(test_count(test_svg_group(svg, "cells"), "#009E73"), 1);
        CHECK_EQ(test_count(test_svg_group(svg, "cells"), "#8E1B10"), 2);
        CHECK_EQ(test_count(svg, "#E69F00"), 0);
        CHECK_EQ(test_count(legend, "fill=\"#8E1B10\""), 1);
        /* Runs of a class merge: (0, 0) (2) in one row, (2, 2) in the other. */
        CHECK_EQ(test_count(test_svg_group(svg, "cells"), "<rect"), 3);
        /* Each curve: a white halo and the black line over it, the NaN
         * point skipped; the theory dashed, the edge not; the empty one
         * not drawn at all. */
        CHECK_EQ(test_count(test_svg_group(svg, "curve-0"), "<polyline"), 2);
        CHECK_EQ(test_count(test_svg_group(svg, "curve-0"), ","), 6);
        CHECK_EQ(test_count(test_svg_group(svg, "curve-0"), "stroke-dasharray"), 0);
        CHECK_EQ(test_count(svg, "id=\"curve-1\""), 0);
        CHECK_EQ(test_count(test_svg_group(svg, "curve-2"), "stroke-dasharray"), 1);
        CHECK_EQ(test_count(test_svg_group(svg, "curve-2"), "stroke=\"#ffffff\""), 1);
        CHECK_EQ(test_count(legend, "stroke-dasharray"), 1);
        CHECK_STR_HAS(svg, ">0.1<");
        CHECK_STR_HAS(svg, ">10<");
    }
    test_remove_tmpdir(names, 1);
    m.nclass = 9;
    CHECK_EQ(svg_write_map("/tmp/never.svg", &m, err, sizeof err), -1);
    CHECK_STR_HAS(err, "/tmp/never.svg");
    CHECK_STR_HAS(err, "1 to 8 classes");
    CHECK(!exists("/tmp/never.svg"));
}

/* ---- looks and legends ---- */

/* How the element at p looks: "circle", or a polygon's corners relative to
 * their mean (so its shape, wherever it is drawn), or a line's dashes. */
static void shape_of(const char *p, char *out, size_t size)
{
    double x[16], y[16], mx = 0, my = 0;
    int n = 0, used, i;
    const char *q;
    out[0] = '\0';
    if (strncmp(p, "<circle", 7) == 0) {
        snprintf(out, size, "circle");
        return;
    }
    if (strncmp(p, "<polygon", 8) == 0 && (q = strstr(p, "points=\""))) {
        size_t len = 0;
        for (q += 8; n < 16 && sscanf(q, "%lf,%lf%n", &x[n], &y[n], &used) == 2; n++, q += used) {}
        for (i = 0; i < n; i++) mx += x[i] / n, my += y[i] / n;
        for (i = 0; i < n && len < size; i++)
            len += (size_t)snprintf(out + len, size - len, "%.1f,%.1f ", x[i] - mx + 0.0, y[i] - my + 0.0);
        return;
    }
    if ((q = strstr(p, "stroke-dasharray=\"")) && q < strchr(p, '>')) {
        snprintf(out, size, "dash %.*s", (int)strcspn(q + 18, "\""), q + 18);
        return;
    }
    snprintf(out, size, "solid");
}

/* The colour of attribute name in the tag at p, "" when none. */
static void attr_of(const char *p, const char *name, char *out, size_t size)
{
    char key[32];
    const char *q, *end = strchr(p, '>');
    snprintf(key, sizeof key, " %s=\"", name);
    out[0] = '\0';
    if ((q = strstr(p, key)) && end && q < end) snprintf(out, size, "%.*s", (int)strcspn(q + strlen(key), "\""), q + strlen(key));
}

/* Two looks the same: the same words, the same numbers within 0.2 pixel
 * (the file rounds coordinates to 0.01, so corners move by that). */
static int looks_same(const char *a, const char *b)
{
    while (*a && *b) {
        char *ea, *eb;
        double x = strtod(a, &ea), y = strtod(b, &eb);
        if (ea != a && eb != b) {
            if (fabs(x - y) > 0.2) return 0;
            a = ea, b = eb;
        } else if (*a++ != *b++) return 0;
    }
    return *a == *b;
}

/* Series k's look from its group: colour, then the marker (points) or the
 * line's dashes (a line alone). */
static void series_look(int k, char *out, size_t size)
{
    char id[24], colour[32], shape[160];
    const char *g, *el;
    snprintf(id, sizeof id, "series-%d", k);
    g = test_svg_group(svg, id);
    attr_of(g, "fill", colour, sizeof colour);
    if ((el = strstr(g, "<circle")) || (el = strstr(g, "<polygon"))) shape_of(el, shape, sizeof shape);
    else if ((el = strstr(g, "<polyline"))) {
        attr_of(el, "stroke", colour, sizeof colour);
        shape_of(el, shape, sizeof shape);
    } else shape[0] = '\0';
    snprintf(out, size, "%s %s", colour, shape);
}

/* Legend row i's look: the sample before its text, read as series_look. */
static void legend_look(const char *legend, int i, char *out, size_t size)
{
    char colour[32] = "", shape[160] = "", seg[2048];
    const char *p = legend, *t, *el;
    int r;
    for (r = 0; r < i && p; r++) p = strstr(p + 1, "<text");
    if (!p || !(t = strstr(p + 1, "<text"))) {
        out[0] = '\0';
        return;
    }
    snprintf(seg, sizeof seg, "%.*s", (int)(t - p), p);
    for (el = seg; (el = strchr(el, '<')); el++) {
        if (strncmp(el, "<circle", 7) == 0 || strncmp(el, "<polygon", 8) == 0) {
            attr_of(el, "fill", colour, sizeof colour);
            shape_of(el, shape, sizeof shape);
            break;
        }
        if (strncmp(el, "<path", 5) == 0) {
            attr_of(el, "stroke", colour, sizeof colour);
            shape_of(el, shape, sizeof shape);
        }
    }
    snprintf(out, size, "%s %s", colour, shape);
}

/* 24 series of points and 24 lines: no two look alike, consecutive ones
 * differ in colour and marker both, and each legend row is drawn as its
 * series is, in order. */
static void many_series_each_look_their_own_in_chart_and_legend(void)
{
    static const char *const names[] = { "pts.svg", "lines.svg" };
    static double x[2] = { 1, 2 }, y[24][2];
    static char label[24][16];
    static char look[24][200];
    svg_series s[24];
    svg_chart c = { "Many", "x", "y", 0, 0, 900, 700, NULL, 0, NULL };
    int style, k, j;
    if (test_make_tmpdir("svg") < 0) return;
    for (style = 0; style < 2; style++) {
        const char *path = test_tmp_path(names[style]);
        char legend[1 << 14], row[200];
        for (k = 0; k < 24; k++) {
            y[k][0] = k, y[k][1] = k + 0.5;
            snprintf(label[k], sizeof label[k], "series %d", k);
            s[k] = (svg_series){ label[k], x, y[k], 2, style ? SVG_LINE : SVG_POINTS, NULL, 0, 0 };
        }
        CHECK_MSG(svg_write_chart(path, &c, s, 24, err, sizeof err) == 0, "%s", err);
        if (read_svg(path) != 0) continue;
        snprintf(legend, sizeof legend, "%s", test_svg_group(svg, "legend"));
        CHECK_EQ(test_count(legend, "<text"), 24);
        for (k = 0; k < 24; k++) {
            series_look(k, look[k], sizeof look[k]);
            CHECK_MSG(strlen(look[k]) > 9, "%s: series %d has no look: '%s'", names[style], k, look[k]);
            for (j = 0; j < k; j++)
                CHECK_MSG(!looks_same(look[j], look[k]), "%s: series %d and %d look alike: %s", names[style], j,
                          k, look[k]);
            if (k > 0) {
                char a[32], b[32];
                sscanf(look[k - 1], "%31s", a);
                sscanf(look[k], "%31s", b);
                CHECK_MSG(strcmp(a, b) != 0, "%s: series %d and %d share colour %s", names[style], k - 1, k, a);
                CHECK_MSG(!looks_same(strchr(look[k - 1], ' '), strchr(look[k], ' ')),
                          "%s: series %d and %d share a marker", names[style], k - 1, k);
            }
            legend_look(legend, k, row, sizeof row);
            CHECK_MSG(looks_same(row, look[k]), "%s: legend row %d is '%s', its series '%s'", names[style], k, row,
                      look[k]);
        }
    }
    test_remove_tmpdir(names, 2);
}

/* The legend lists what is drawn: a series with nothing drawable has no
 * row; the row for the marks comes only with a drawn marked point; the
 * note follows the rows; a reference line is grey and dashed. */
static void legend_lists_only_what_is_drawn(void)
{
    static const char *const names[] = { "l.svg" };
    static const double x[] = { 1, 2, 3 }, y[] = { 1, 4, 9 }, bad[] = { -1, 0, NAN };
    static const unsigned char mark[] = { 0, 1, 0 }, mark_bad[] = { 1, 1, 1 };
    svg_series s[] = {
        { "data", x, y, 3, SVG_LINE_POINTS, mark, 0, 0 },
        { "undrawable", x, bad, 3, SVG_POINTS, mark_bad, 0, 0 },
        { "one point line", x, y, 1, SVG_LINE, NULL, 0, 0 },
        { "limit", x, y, 2, SVG_REFERENCE, NULL, 0, 0 },
    };
    svg_chart c = { "Legend", "x", "y", 0, 1, 0, 0, "outlined: chosen", 0, "first line\n\tsecond, indented" };
    const char *path;
    char legend[1 << 14];
    if (test_make_tmpdir("svg") < 0) return;
    path = test_tmp_path("l.svg");
    CHECK_MSG(svg_write_chart(path, &c, s, 4, err, sizeof err) == 0, "%s", err);
    if (read_svg(path) == 0) {
        check_well_formed();
        snprintf(legend, sizeof legend, "%s", test_svg_group(svg, "legend"));
        CHECK_STR_HAS(legend, ">data<");
        CHECK_STR_HAS(legend, ">limit<");
        CHECK_MSG(!strstr(legend, "undrawable") && !strstr(legend, "one point line"),
                  "a series with nothing drawn has a legend row");
        CHECK_EQ(test_count(legend, "class=\"mark-key\""), 1);
        CHECK_STR_HAS(legend, ">outlined: chosen<");
        CHECK_STR_HAS(legend, ">first line<");
        CHECK_STR_HAS(legend, ">second, indented<");
        CHECK_EQ(test_count(legend, "<text"), 5);
        CHECK_EQ(test_count(svg, "class=\"mark\""), 1);
        /* Unmarked points not faded unless asked. */
        CHECK_EQ(test_count(svg, "fill-opacity"), 0);
        CHECK_STR_HAS(test_svg_group(svg, "series-3"), "stroke=\"#555555\"");
        CHECK_STR_HAS(test_svg_group(svg, "series-3"), "stroke-dasharray");
    }
    /* Without a drawn marked point, no row for the marks; with fade, the
     * unmarked points of a marked series are faded. */
    s[0].mark = NULL;
    c.fade = 1;
    CHECK_MSG(svg_write_chart(path, &c, s, 2, err, sizeof err) == 0, "%s", err);
    if (read_svg(path) == 0) {
        CHECK_EQ(test_count(svg, "mark-key"), 0);
        CHECK_MSG(!strstr(svg, "outlined: chosen"), "the marks' row without a drawn mark");
    }
    s[0].mark = mark;
    CHECK_MSG(svg_write_chart(path, &c, s, 1, err, sizeof err) == 0, "%s", err);
    if (read_svg(path) == 0) CHECK_EQ(test_count(test_svg_group(svg, "series-0"), "fill-opacity"), 2);
    test_remove_tmpdir(names, 1);
}

/* The labels of an axis's ticks, in order, each once; n of them. */
static int tick_labels(const char *group, char (*label)[32], int max)
{
    int n = 0;
    const char *p;
    for (p = test_svg_group(svg, group); (p = strstr(p, "<text")) && n < max; p++) {
        const char *a = strchr(p, '>');
        if (!a) break;
        snprintf(label[n++], 32, "%.*s", (int)strcspn(a + 1, "<"), a + 1);
    }
    return n;
}

/* A log axis of two decades is labelled at 1, 2 and 5 times each power of
 * ten, each value once; a wide one at powers, all in one notation. */
static void log_axes_label_each_tick_once(void)
{
    static const char *const names[] = { "dense.svg" };
    static const double x[] = { 150, 15000 }, y[] = { 0.7, 20 }, wide_y[] = { 1e-6, 1 };
    static const char *const want_x[] = { "200", "500", "1000", "2000", "5000", "10000" };
    static const char *const want_y[] = { "1", "2", "5", "10", "20" };
    svg_series s = { "d", x, y, 2, SVG_POINTS, NULL, 0, 0 };
    svg_chart c = { "Dense", "x", "y", 1, 1, 0, 0, NULL, 0, NULL };
    char label[SVG_NSHAPES * 8][32];
    const char *path;
    int n, i, j;
    if (test_make_tmpdir("svg") < 0) return;
    path = test_tmp_path("dense.svg");
    CHECK_MSG(svg_write_chart(path, &c, &s, 1, err, sizeof err) == 0, "%s", err);
    if (read_svg(path) == 0) {
        n = tick_labels("xticks", label, 48);
        CHECK_EQ(n, 6);
        for (i = 0; i < n && i < 6; i++) CHECK_MSG(strcmp(label[i], want_x[i]) == 0, "x tick %d: '%s', want '%s'", i, label[i], want_x[i]);
        n = tick_labels("yticks", label, 48);
        CHECK_EQ(n, 5);
        for (i = 0; i < n && i < 5; i++) CHECK_MSG(strcmp(label[i], want_y[i]) == 0, "y tick %d: '%s', want '%s'", i, label[i], want_y[i]);
    }
    /* Six decades: powers of ten, superscript, each once. */
    s.y = wide_y;
    CHECK_MSG(svg_write_chart(path, &c, &s, 1, err, sizeof err) == 0, "%s", err);
    if (read_svg(path) == 0) {
        static const char *const want[] = { "10\u207b\u2076", "10\u207b\u2075", "10\u207b\u2074", "10\u207b\u00b3",
                                            "10\u207b\u00b2", "10\u207b\u00b9", "10\u2070" };
        n = tick_labels("yticks", label, 48);
        CHECK_EQ(n, 7);
        for (i = 0; i < n && i < 7; i++) CHECK_MSG(strcmp(label[i], want[i]) == 0, "y tick %d: '%s', want '%s'", i, label[i], want[i]);
        for (i = 0; i < n; i++)
            for (j = 0; j < i; j++) CHECK_MSG(strcmp(label[i], label[j]) != 0, "'%s' labelled twice", label[i]);
    }
    test_remove_tmpdir(names, 1);
}

/* ---- files ---- */

static void missing_directory_fails_and_leaves_nothing(void)
{
    static const char *const names[] = { "" };
    static const double x[] = { 1, 2 };
    svg_series s = { "a", x, x, 2, SVG_LINE, NULL, 0, 0 };
    svg_chart c = { "t", "x", "y", 0, 0, 0, 0, NULL, 0, NULL };
    svg_map m = { "t", "x", "y", 0, 0, 0, 0, 2, 1, x, x, (const unsigned char *)"\0\1", 2, NULL,
                  NULL, NULL, 0 };
    char path[300];
    if (test_make_tmpdir("svg") < 0) return;
    snprintf(path, sizeof path, "%s/no/such/dir/c.svg", test_tmpdir);
    CHECK_EQ(svg_write_chart(path, &c, &s, 1, err, sizeof err), -1);
    CHECK_STR_HAS(err, path);
    CHECK_STR_HAS(err, strerror(ENOENT));
    CHECK_EQ(svg_write_map(path, &m, err, sizeof err), -1);
    CHECK_STR_HAS(err, path);
    CHECK_EQ(svg_write_chart("", &c, &s, 1, err, sizeof err), -1);
    CHECK_STR_HAS(err, "empty file name");
    /* The directory itself as the path: the tmp opens, the rename fails. */
    CHECK_EQ(svg_write_chart(test_tmpdir, &c, &s, 1, err, sizeof err), -1);
    CHECK_STR_HAS(err, test_tmpdir);
    snprintf(path, sizeof path, "%s.tmp", test_tmpdir);
    CHECK_MSG(!exists(path), "%s was left behind", path);
    test_remove_tmpdir(names, 0);
}

static void success_replaces_the_file_and_leaves_no_tmp(void)
{
    static const char *const names[] = { "r.svg" };
    static const double x[] = { 1, 2, 3 };
    svg_series s = { "a", x, x, 3, SVG_POINTS, NULL, 0, 0 };
    svg_chart c = { "first", "x", "y", 0, 0, 0, 0, NULL, 0, NULL };
    const char *path, *tmp;
    if (test_make_tmpdir("svg") < 0) return;
    path = test_tmp_path("r.svg");
    tmp = test_tmp_path("r.svg.tmp");
    CHECK_MSG(svg_write_chart(path, &c, &s, 1, err, sizeof err) == 0, "%s", err);
    CHECK(exists(path));
    CHECK(!exists(tmp));
    c.title = "second";
    CHECK_MSG(svg_write_chart(path, &c, &s, 1, err, sizeof err) == 0, "%s", err);
    CHECK(!exists(tmp));
    if (read_svg(path) == 0) {
        CHECK_STR_HAS(svg, "second");
        CHECK(!strstr(svg, "first"));
    }
    test_remove_tmpdir(names, 1);
}

/* The same input gives the same bytes: charts can be committed and diffed. */
static void output_is_deterministic(void)
{
    static const char *const names[] = { "a.svg", "b.svg" };
    static const double x[] = { 0.25, 1.0 / 3, 2.5e-4 }, y[] = { 1e-7, 3.14159, 2 };
    svg_series s = { "a", x, y, 3, SVG_LINE_POINTS, NULL, 0, 0 };
    svg_chart c = { "same", "x", "y", 1, 0, 0, 0, NULL, 0, NULL };
    static char first[sizeof svg];
    if (test_make_tmpdir("svg") < 0) return;
    CHECK_MSG(svg_write_chart(test_tmp_path("a.svg"), &c, &s, 1, err, sizeof err) == 0, "%s", err);
    CHECK_MSG(svg_write_chart(test_tmp_path("b.svg"), &c, &s, 1, err, sizeof err) == 0, "%s", err);
    if (read_svg(test_tmp_path("a.svg")) == 0) {
        memcpy(first, svg, sizeof svg);
        if (read_svg(test_tmp_path("b.svg")) == 0) CHECK(strcmp(first, svg) == 0);
    }
    test_remove_tmpdir(names, 2);
}

TEST_SUITE(svg,
           TEST(pareto_front_of_a_known_set),
           TEST(chart_has_title_escaped_labels_and_one_group_per_series),
           TEST(chart_skips_values_it_cannot_draw),
           TEST(log_ticks_label_every_power_of_ten),
           TEST(log_axes_label_each_tick_once),
           TEST(map_draws_cells_legend_and_curves),
           TEST(many_series_each_look_their_own_in_chart_and_legend),
           TEST(legend_lists_only_what_is_drawn),
           TEST(missing_directory_fails_and_leaves_nothing),
           TEST(success_replaces_the_file_and_leaves_no_tmp),
           TEST(output_is_deterministic));
