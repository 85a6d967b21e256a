/* test_svg.c: checks the SVG chart writer: the Pareto front, what a chart
 * and a map contain, bad values skipped, tick labels, and file failures. */
#define _POSIX_C_SOURCE 200809L
#include "test.h"
#include "../host/lab/svg.h"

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
    memset(got, 7, sizeof got);
    svg_pareto(cost, error, (int)sizeof want, got);
    for (size_t i = 0; i < sizeof want; i++)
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
        { "fast & <exact>", x, y, 4, SVG_LINE_POINTS, NULL },
        { "\"float\"", x, y, 3, SVG_POINTS, NULL },
        { "line only", x, y, 3, SVG_LINE, NULL },
        { NULL, x, y, 2, SVG_POINTS, NULL },
    };
    svg_chart c = { "Cost & error", "time per frame (us)", "error <max> (units)", 0, 0, 0, 0 };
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
    svg_series s = { "sparse", x, y, 10, SVG_LINE_POINTS, mark };
    svg_chart c = { "Bad values", "cost", "error", 1, 1, 320, 200 };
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
    s = (svg_series){ "nothing", x, nan_y, 3, SVG_LINE_POINTS, NULL };
    path = test_tmp_path("none.svg");
    CHECK_MSG(svg_write_chart(path, &c, &s, 1, err, sizeof err) == 0, "%s", err);
    if (read_svg(path) == 0) {
        check_well_formed();
        CHECK_EQ(test_count(test_svg_group(svg, "series-0"), "<circle") + test_count(test_svg_group(svg, "series-0"), "<polyline"), 0);
        CHECK_STR_HAS(svg, ">1<"); /* a log axis always shows a power of ten */
    }
    /* One point, and all points equal (zero on a linear axis): both draw. */
    c.xlog = c.ylog = 0;
    s = (svg_series){ "one", flat_x, flat_y, 1, SVG_POINTS, NULL };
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
    svg_series s = { "decades", x, y, 3, SVG_LINE_POINTS, NULL };
    svg_chart c = { "Log", "x", "y", 1, 1, 0, 0 };
    const char *path;
    if (test_make_tmpdir("svg") < 0) return;
    path = test_tmp_path("log.svg");
    CHECK_MSG(svg_write_chart(path, &c, &s, 1, err, sizeof err) == 0, "%s", err);
    if (read_svg(path) == 0) {
        check_well_formed();
        for (int i = 0; i < 6; i++) CHECK_EQ(test_count(svg, powers[i]), 2); /* on x and on y */
        CHECK_MSG(!strstr(svg, ">1000<") && !strstr(svg, ">0.0001<"), "a tick outside the data");
    }
    /* Linear: steps of 2 over 0..10, of 0.2 over -0.3..0.7, and no "-0". */
    s = (svg_series){ "linear", lx, ly, 2, SVG_LINE, NULL };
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

static void map_draws_cells_legend_and_boundary(void)
{
    static const char *const names[] = { "map.svg" };
    static const double xs[] = { 0.1, 1, 10 }, ys[] = { 4, 8 };
    static const unsigned char cls[] = { 0, 0, 1, /* y = 4 */ 1, 1, 9 /* no class: blank */ };
    static const char *const cnames[] = { "stable", "blows up & <stops>" };
    static const double bx[] = { 0.1, 1, NAN, 10 }, by[] = { 6, 5, 5, 7 };
    svg_map m = { "Stability", "dt (s)", "iterations", 1, 0, 0, 0, 3, 2, xs, ys, cls,
                  2, cnames, bx, by, 4, "edge" };
    const char *path;
    if (test_make_tmpdir("svg") < 0) return;
    path = test_tmp_path("map.svg");
    CHECK_MSG(svg_write_map(path, &m, err, sizeof err) == 0, "%s", err);
    if (read_svg(path) == 0) {
        check_well_formed();
        CHECK_STR_HAS(svg, "Stability");
        CHECK_STR_HAS(test_svg_group(svg, "legend"), "stable");
        CHECK_STR_HAS(test_svg_group(svg, "legend"), "blows up &amp; &lt;stops&gt;");
        CHECK_STR_HAS(test_svg_group(svg, "legend"), "edge");
        /* Runs of a class merge: (0, 0) (1) in one row, (1, 1) in the other. */
        CHECK_EQ(test_count(test_svg_group(svg, "cells"), "<rect"), 3);
        CHECK_EQ(test_count(test_svg_group(svg, "boundary"), "<polyline"), 1);
        CHECK_EQ(test_count(test_svg_group(svg, "boundary"), ","), 3); /* the NaN point skipped */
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

/* ---- files ---- */

static void missing_directory_fails_and_leaves_nothing(void)
{
    static const char *const names[] = { "" };
    static const double x[] = { 1, 2 };
    svg_series s = { "a", x, x, 2, SVG_LINE, NULL };
    svg_chart c = { "t", "x", "y", 0, 0, 0, 0 };
    svg_map m = { "t", "x", "y", 0, 0, 0, 0, 2, 1, x, x, (const unsigned char *)"\0\1", 2, NULL,
                  NULL, NULL, 0, NULL };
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
    svg_series s = { "a", x, x, 3, SVG_POINTS, NULL };
    svg_chart c = { "first", "x", "y", 0, 0, 0, 0 };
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
    svg_series s = { "a", x, y, 3, SVG_LINE_POINTS, NULL };
    svg_chart c = { "same", "x", "y", 1, 0, 0, 0 };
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
           TEST(map_draws_cells_legend_and_boundary),
           TEST(missing_directory_fails_and_leaves_nothing),
           TEST(success_replaces_the_file_and_leaves_no_tmp),
           TEST(output_is_deterministic));
