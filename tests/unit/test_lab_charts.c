/* test_lab_charts.c: checks lab_charts on small CSVs: every chart written
 * with its title and series, colour and marker by what they show, the
 * Pareto marks and their legend row, and bad input refused. */
#define _POSIX_C_SOURCE 200809L
#include "test.h"
#include "../../host/lab/lab_charts.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char svg[1 << 16];        /* the chart last read back */
static char out_text[1 << 12];   /* what the last run printed on stdout */
static char err_text[1 << 12];   /* and on stderr */

static const char *const charts[] = { "cost-error-host.svg", "cost-error-target.svg",
                                      "deviation.svg", "stick-iterations.svg", "substeps.svg",
                                      "springs.svg", "cost-error-methods.svg" };
#define NCHARTS 7

/* ---- the inputs ---- */

/* Two scenes, costs and errors chosen so that the front is known. Over the
 * scenes (mean ns, worst error): q16 exact 1 (200, 5), 2 (300, 2), 3 (400,
 * 3: behind 2); fast 1 (150, 8); early stop (350, 1); 2 x 6 substeps (500,
 * 1: behind the early stop); float exact 1 (1000, 9: behind fast 1). Taking
 * the worst cost instead of the mean would put exact 1 behind exact 2. */
static const char SWEEP[] =
    "scalar,solve,iterations,substeps,still,scene,stick_max_units,ns_per_frame,solves_per_frame,method\n"
    "q16,exact,1,1,0,A,5,100,1,plain\n"
    "q16,exact,1,1,0,B,1,300,1,plain\n"
    "q16,exact,2,1,0,A,2,300,2,plain\n"
    "q16,exact,2,1,0,B,2,300,2,plain\n"
    "q16,exact,3,1,0,A,3,400,3,plain\n"
    "q16,exact,3,1,0,B,1,400,3,plain\n"
    "q16,fast,1,1,0,A,8,150,1,plain\n"
    "q16,fast,1,1,0,B,8,150,1,plain\n"
    "q16,fast,2,1,0.015625,A,1,350,2,plain\n"
    "q16,fast,2,1,0.015625,B,0.5,350,2,plain\n"
    "q16,fast,6,2,0,A,1,500,12,plain\n"
    "q16,fast,6,2,0,B,1,500,12,plain\n"
    "q16,fast,2,1,0.015625,A,0.4,380,2,alternate\n"
    "q16,fast,2,1,0.015625,B,0.4,380,2,alternate\n"
    "\n"
    "float,exact,1,1,0,A,9,1000,1,plain\r\n";

static const char DEVIATION[] =
    "scene,frame,q16_max,q16_rms,float_max,float_rms\n"
    "Chain2,0,1,1,1,1\n"
    "Chain3,0,0.001,0,0.002,0\n"
    "Chain3,1,0.01,0,0.02,0\n"
    "Wheel6,0,0,0,0.001,0\n"
    "Wheel6,1,0.1,0,0.2,0\n"
    "RagDoll,0,0.001,0,0.001,0\n"
    "RagDoll,1,1,0,2,0\n";

static const char SPRINGS[] =
    "model,iterations,sag\n"
    "seed,1,0.04\n"
    "seed,2,0.02\n"
    "corrected,1,0.003\n"
    "corrected,2,0.003\n"
    "once,1,0.003\n"
    "once,2,0.003\n";

static const char CONSTRAINTS[] =
    "scene,run,first_frame_over_1_unit,stick_max_units,stick_max_rel,stick_rms_rel\n"
    "A,q16,1,0.5,0,0\n"
    "B,q16,1,2,0,0\n"
    "A,float,1,1.5,0,0\n"
    "A,reference,-1,0.0001,0,0\n";

/* Physics points: m0 q16 and float, m4 q16; the other rows are not. */
static const char TARGET[] =
    "core,scalar,scene,what,instructions\n"
    "cortex-m0,q16,mul,op,85\n"
    "cortex-m0,q16,A,physics,1000\n"
    "cortex-m0,q16,B,physics,3000\n"
    "cortex-m0,float,A,physics,20000\n"
    "cortex-m0,q16,A,render,99999\n"
    "cortex-m4,q16,A,physics,800\n"
    "cortex-m4,q16,A,physics-peak,5000\n";

static const char *const inputs[] = { "sweep.csv", "deviation.csv", "springs.csv",
                                      "constraints.csv", "target.csv", "out.txt", "err.txt" };

/* ---- files ---- */

static int exists(const char *name)
{
    struct stat st;
    return lstat(test_tmp_path(name), &st) == 0;
}

static void put_file(const char *name, const char *text)
{
    FILE *f = fopen(test_tmp_path(name), "wb");
    if (!f) {
        TEST_FAIL("cannot write %s: %s", test_tmp_path(name), strerror(errno));
        return;
    }
    fputs(text, f);
    fclose(f);
}

/* name into buf as text, "" when it cannot be read. */
static void get_file(const char *name, char *buf, size_t size)
{
    FILE *f = fopen(test_tmp_path(name), "rb");
    size_t n = f ? fread(buf, 1, size - 1, f) : 0;
    if (f) fclose(f);
    buf[n] = '\0';
}

/* A fresh private directory holding every input, target.csv too. */
static int make_inputs(void)
{
    if (test_make_tmpdir("charts") < 0) return -1;
    put_file("sweep.csv", SWEEP);
    put_file("deviation.csv", DEVIATION);
    put_file("springs.csv", SPRINGS);
    put_file("constraints.csv", CONSTRAINTS);
    put_file("target.csv", TARGET);
    return 0;
}

/* The inputs and the charts; the removal fails if the writer left anything
 * else (a .tmp) behind. */
static void remove_tmpdir(void)
{
    int i;
    for (i = 0; i < (int)(sizeof inputs / sizeof inputs[0]); i++) unlink(test_tmp_path(inputs[i]));
    test_remove_tmpdir(charts, NCHARTS);
}

/* lab_charts on the directory (inputs and charts alike), what it prints on
 * stdout and stderr caught in out_text and err_text. */
static int run_charts(void)
{
    static const char *const names[2] = { "out.txt", "err.txt" };
    int saved[2], rc, k;
    fflush(stdout);
    fflush(stderr);
    for (k = 0; k < 2; k++) {
        int fd = open(test_tmp_path(names[k]), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        saved[k] = dup(k + 1);
        if (fd < 0 || saved[k] < 0 || dup2(fd, k + 1) < 0)
            TEST_FAIL("capturing output: %s", strerror(errno));
        if (fd >= 0) close(fd);
    }
    rc = lab_charts(test_tmpdir, test_tmpdir, test_tmpdir);
    fflush(stdout);
    fflush(stderr);
    for (k = 0; k < 2; k++) {
        if (saved[k] >= 0) dup2(saved[k], k + 1), close(saved[k]);
    }
    get_file("out.txt", out_text, sizeof out_text);
    get_file("err.txt", err_text, sizeof err_text);
    return rc;
}

/* Reads the chart: a whole SVG, no NaN or infinity printed. */
static int read_chart(const char *name)
{
    get_file(name, svg, sizeof svg);
    if (strncmp(svg, "<?xml", 5) != 0 || !strstr(svg, "</svg>\n")) {
        TEST_FAIL("%s is not a whole SVG", name);
        return -1;
    }
    CHECK_MSG(!strstr(svg, "nan") && !strstr(svg, "inf"), "%s prints a NaN or infinity", name);
    return 0;
}

/* The fill colour of group id in svg. */
static const char *group_colour(const char *id)
{
    static char colour[2][32];
    static int turn;
    const char *g = test_svg_group(svg, id), *q = strstr(g, " fill=\"");
    char *out = colour[turn ^= 1];
    out[0] = '\0';
    if (q) snprintf(out, 32, "%.*s", (int)strcspn(q + 7, "\""), q + 7);
    return out;
}

static void check_no_charts(void)
{
    int i;
    for (i = 0; i < NCHARTS; i++) CHECK_MSG(!exists(charts[i]), "%s was written", charts[i]);
}

/* ---- cases ---- */

static void every_chart_is_written_with_its_title_and_series(void)
{
    static const char *const titles[NCHARTS] = {
        "Stick error against host cost", "Stick error against target cost",
        "Largest distance of a point from the double run", "Stick error against passes",
        "Substeps against passes at equal work (substeps x passes = 12)",
        "Spring sag against passes", "Methods against the wall's shock"
    };
    /* q16 exact, q16 fast, float exact, q16 early stop, q16 substeps; two
     * cores and three (core, scalar) points; 3 scenes x 2 scalars; three
     * (no float fast); q16; 3 models; the plain early stop and one method. */
    static const int series[NCHARTS] = { 5, 3, 6, 3, 1, 3, 2 };
    static const char *const units[NCHARTS] = { "(ns", "(units)", "(units)",
                                                "(units)", "(units)", "(%)", "(ns" };
    int i, k;
    if (make_inputs() < 0) return;
    CHECK_EQ(run_charts(), 0);
    CHECK_MSG(err_text[0] == '\0', "stderr: %s", err_text);
    for (i = 0; i < NCHARTS; i++) {
        CHECK_STR_HAS(out_text, charts[i]);
        if (read_chart(charts[i]) < 0) continue;
        CHECK_STR_HAS(svg, titles[i]);
        CHECK_MSG(test_count(svg, "<g id=\"series-") == series[i], "%s: %d series, want %d", charts[i],
                  test_count(svg, "<g id=\"series-"), series[i]);
        CHECK_STR_HAS(svg, units[i]);
    }
    /* A legend row a point: colour the core, marker the scalar. */
    if (read_chart("cost-error-target.svg") == 0) {
        static const char *const rows[3] = { ">cortex-m0 q16<", ">cortex-m0 float<", ">cortex-m4 q16<" };
        char legend[1 << 13];
        snprintf(legend, sizeof legend, "%s", test_svg_group(svg, "legend"));
        CHECK_EQ(test_count(legend, "<text"), 3);
        for (k = 0; k < 3; k++) {
            char id[16];
            snprintf(id, sizeof id, "series-%d", k);
            CHECK_STR_HAS(legend, rows[k]);
            CHECK_MSG(test_count(test_svg_group(svg, id), "<circle") + test_count(test_svg_group(svg, id), "<polygon") == 1,
                      "%s is not one point", id);
        }
        CHECK_EQ(test_count(test_svg_group(svg, "series-0"), "<circle"), 1);  /* m0 q16 */
        CHECK_EQ(test_count(test_svg_group(svg, "series-1"), "<polygon"), 1); /* m0 float */
        CHECK_EQ(test_count(test_svg_group(svg, "series-2"), "<circle"), 1);  /* m4 q16 */
        CHECK(strcmp(group_colour("series-0"), group_colour("series-1")) == 0);
        CHECK(strcmp(group_colour("series-0"), group_colour("series-2")) != 0);
    }
    if (read_chart("deviation.svg") == 0) {
        CHECK_STR_HAS(test_svg_group(svg, "legend"), "RagDoll float");
        CHECK(!strstr(svg, "Chain2"));
    }
    remove_tmpdir();
}

static void pareto_front_of_a_tiny_sweep_is_marked(void)
{
    /* Series in order: q16 exact (1 and 2 on the front), q16 fast (1),
     * float exact (behind), q16 early stop (on it), q16 substeps (behind). */
    static const int marks[] = { 2, 1, 0, 1, 0 };
    char id[16];
    int k;
    if (make_inputs() < 0) return;
    CHECK_EQ(run_charts(), 0);
    if (read_chart("cost-error-host.svg") == 0) {
        CHECK_EQ(test_count(svg, "class=\"mark\""), 4);
        for (k = 0; k < 5; k++) {
            snprintf(id, sizeof id, "series-%d", k);
            CHECK_MSG(test_count(test_svg_group(svg, id), "class=\"mark\"") == marks[k], "%s: %d marked, want %d", id,
                      test_count(test_svg_group(svg, id), "class=\"mark\""), marks[k]);
        }
        CHECK_EQ(test_count(test_svg_group(svg, "series-0"), "<circle"), 3);
        /* Colour the scalar, marker the method: q16 exact and q16 fast one
         * colour, q16 exact and float exact one marker, and no two alike. */
        CHECK(strcmp(group_colour("series-0"), group_colour("series-1")) == 0);
        CHECK(strcmp(group_colour("series-0"), group_colour("series-2")) != 0);
        CHECK_EQ(test_count(test_svg_group(svg, "series-2"), "<circle"), 1);
        CHECK_EQ(test_count(test_svg_group(svg, "series-1"), "<polygon"), 1);
        /* The outlined points have their legend row, the faded ones a note. */
        CHECK_STR_HAS(test_svg_group(svg, "legend"), ">outlined: on the Pareto front<");
        CHECK_EQ(test_count(test_svg_group(svg, "legend"), "mark-key"), 1);
        CHECK_STR_HAS(test_svg_group(svg, "legend"), "faded: ");
        CHECK_EQ(test_count(test_svg_group(svg, "legend"), "<text"), 5 + 1 + 2);
    }
    remove_tmpdir();
}

static void no_target_csv_skips_that_chart_alone(void)
{
    int i;
    if (make_inputs() < 0) return;
    unlink(test_tmp_path("target.csv"));
    unlink(test_tmp_path("constraints.csv")); /* needed only with target.csv */
    CHECK_EQ(run_charts(), 0);
    CHECK_STR_HAS(out_text, "target.csv (make bench-target): cost-error-target.svg not drawn");
    CHECK(!exists("cost-error-target.svg"));
    for (i = 0; i < NCHARTS; i++)
        if (i != 1) CHECK_MSG(exists(charts[i]), "%s was not written", charts[i]);
    remove_tmpdir();
}

/* One line on stderr, naming want; nothing written at all. */
static void check_refused(int rc, const char *want)
{
    CHECK_EQ(rc, 2);
    CHECK_STR_HAS(err_text, want);
    CHECK_EQ(test_count(err_text, "\n"), 1);
    CHECK_MSG(!strstr(out_text, "written"), "stdout: %s", out_text);
    check_no_charts();
}

static void missing_file_is_named_and_nothing_written(void)
{
    char want[300]; /* tmp_path's buffers turn over inside run_charts */
    int rc;
    if (make_inputs() < 0) return;
    unlink(test_tmp_path("deviation.csv"));
    rc = run_charts();
    snprintf(want, sizeof want, "cannot read %s: %s\n", test_tmp_path("deviation.csv"),
             strerror(ENOENT));
    check_refused(rc, want);
    put_file("deviation.csv", DEVIATION);
    unlink(test_tmp_path("constraints.csv")); /* target.csv is there, so it is needed */
    rc = run_charts();
    snprintf(want, sizeof want, "cannot read %s", test_tmp_path("constraints.csv"));
    check_refused(rc, want);
    remove_tmpdir();
}

static void missing_column_names_the_file_and_line(void)
{
    if (make_inputs() < 0) return;
    put_file("sweep.csv",
             "scalar,solve,iterations,substeps,still,scene,stick_max_units,solves_per_frame\n"
             "q16,exact,1,1,0,A,5,1\n");
    check_refused(run_charts(), "sweep.csv:1: no column 'ns_per_frame'");
    put_file("sweep.csv", SWEEP);
    put_file("target.csv", "core,scalar,scene,instructions\ncortex-m0,q16,A,1000\n");
    check_refused(run_charts(), "target.csv:1: no column 'what'");
    remove_tmpdir();
}

static void bad_number_names_the_file_and_line(void)
{
    if (make_inputs() < 0) return;
    put_file("springs.csv", "model,iterations,sag\nseed,1,0.04\n\nseed,2,0.0x2\n");
    check_refused(run_charts(), "springs.csv:4: sag '0.0x2' is not a number");
    put_file("springs.csv", SPRINGS);
    /* The optional file, read last, still stops every chart. */
    put_file("target.csv", "core,scalar,scene,what,instructions\ncortex-m0,q16,A,physics,\n");
    check_refused(run_charts(), "target.csv:2: instructions '' is not a number");
    put_file("target.csv", TARGET);
    put_file("deviation.csv", "scene,frame,q16_max,q16_rms,float_max,float_rms\nChain3,0,1,1\n");
    check_refused(run_charts(), "deviation.csv:2: 4 fields where the header has 6");
    remove_tmpdir();
}

TEST_SUITE(lab_charts,
           TEST(every_chart_is_written_with_its_title_and_series),
           TEST(pareto_front_of_a_tiny_sweep_is_marked),
           TEST(no_target_csv_skips_that_chart_alone),
           TEST(missing_file_is_named_and_nothing_written),
           TEST(missing_column_names_the_file_and_line),
           TEST(bad_number_names_the_file_and_line));
