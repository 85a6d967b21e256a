/* svg.h: line, scatter and stability-map charts written as SVG files, for
 * the benchmark and stability results (host side only, no dependencies). */
#ifndef BS_SVG_H
#define BS_SVG_H

#include <stddef.h>

/* SVG_REFERENCE is a line that is not data (a limit, a threshold): dark
 * grey and dashed, so it never takes a colour the series use. */
typedef enum { SVG_LINE, SVG_POINTS, SVG_LINE_POINTS, SVG_REFERENCE } svg_style;

/* The writer's colours and markers: series k takes colour k % SVG_NCOLOURS
 * and marker k % SVG_NSHAPES (a dash pattern for a line without markers),
 * so no two of the first SVG_NCOLOURS x SVG_NSHAPES (42) series look alike. */
#define SVG_NCOLOURS 7
#define SVG_NSHAPES  6

/* n points (x[i], y[i]). mark is optional: n flags, the points to draw
 * emphasised (e.g. the Pareto front). A NULL label leaves the series out of
 * the legend, and so does a series with nothing drawn. colour and shape,
 * when not 0, are 1 + the index of the colour and of the marker to use
 * instead of series k's own: a chart that shows two things at once (colour
 * the scalar, marker the method) sets both. */
typedef struct {
    const char *label;
    const double *x, *y;
    int n;
    svg_style style;
    const unsigned char *mark;
    int colour, shape;
} svg_series;

/* Axis labels carry their units, e.g. "time per frame (us)". xlog/ylog pick
 * log axes; width and height are pixels, 0 for 640 x 480. mark_label names
 * the marked points in the legend (a row shown only when a drawn point is
 * marked; NULL: "marked"); fade draws the unmarked points of a series with
 * marks faded. note is text under the legend, lines split at '\n'. */
typedef struct {
    const char *title, *xlabel, *ylabel;
    int xlog, ylog;
    int width, height;
    const char *mark_label;
    int fade;
    const char *note;
} svg_chart;

/* A line over a map (a measured edge, a theory), drawn black on a white
 * halo so that it shows on any cell; dashed tells a second one apart. */
typedef struct {
    const char *label;
    const double *x, *y;
    int n;
    int dashed;
} svg_curve;

/* An nx by ny grid of cells, cell (i, j) of class cls[j * nx + i], at centres
 * xs[i], ys[j]; classes 0..nclass-1 (at most 8) in colour class_colours[c]
 * (NULL: the palette's), and a cell of a larger class is left blank. The
 * legend names only the classes some cell has and the curves drawn. */
typedef struct {
    const char *title, *xlabel, *ylabel;
    int xlog, ylog;
    int width, height;
    int nx, ny;
    const double *xs, *ys;
    const unsigned char *cls;
    int nclass;
    const char *const *class_names;
    const char *const *class_colours;
    const svg_curve *curves;
    int ncurves;
} svg_map;

/* Write the chart or the map to path. Points that cannot be drawn (not
 * finite, beyond +-1e100, or <= 0 on a log axis) are skipped. The file is
 * written beside path and renamed over it when complete. Returns 0, or -1
 * with a one-line reason naming path in err (leaving no file behind). */
int svg_write_chart(const char *path, const svg_chart *c, const svg_series *s, int ns,
                    char *err, size_t errlen);
int svg_write_map(const char *path, const svg_map *m, char *err, size_t errlen);

/* on_front[i] = 1 when point i is on the lower-left Pareto front of
 * (cost, error): no other point has cost <= and error <= with one strictly
 * less. Points with a non-finite value are never on it and hide no other. */
void svg_pareto(const double *cost, const double *error, int n, unsigned char *on_front);

#endif
