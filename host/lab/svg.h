/* svg.h: line, scatter and stability-map charts written as SVG files, for
 * the benchmark and stability results (host side only, no dependencies). */
#ifndef BS_SVG_H
#define BS_SVG_H

#include <stddef.h>

typedef enum { SVG_LINE, SVG_POINTS, SVG_LINE_POINTS } svg_style;

/* n points (x[i], y[i]). mark is optional: n flags, the points to draw
 * emphasised (e.g. the Pareto front). A NULL label leaves the series out of
 * the legend. */
typedef struct {
    const char *label;
    const double *x, *y;
    int n;
    svg_style style;
    const unsigned char *mark;
} svg_series;

/* Axis labels carry their units, e.g. "time per frame (us)". xlog/ylog pick
 * log axes; width and height are pixels, 0 for 640 x 480. */
typedef struct {
    const char *title, *xlabel, *ylabel;
    int xlog, ylog;
    int width, height;
} svg_chart;

/* An nx by ny grid of cells, cell (i, j) of class cls[j * nx + i], at centres
 * xs[i], ys[j]; classes 0..nclass-1 (at most 8) are named in the legend, and
 * a cell of a larger class is left blank. The boundary polyline (bx, by, nb
 * points, NULL and 0 for none) is drawn over the cells. */
typedef struct {
    const char *title, *xlabel, *ylabel;
    int xlog, ylog;
    int width, height;
    int nx, ny;
    const double *xs, *ys;
    const unsigned char *cls;
    int nclass;
    const char *const *class_names;
    const double *bx, *by;
    int nb;
    const char *boundary_label;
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
