/* svg.c: writes line/scatter charts and stability maps as SVG, with ticks,
 * legend and grid, from arrays of doubles; deterministic output (%.2f). */
#include "svg.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Okabe and Ito's eight colours, told apart under the common colour vision
 * deficiencies ("Color Universal Design", 2008). */
static const char *const SVG_PALETTE[] = { "#0072B2", "#E69F00", "#009E73", "#D55E00",
                                           "#CC79A7", "#56B4E9", "#F0E442", "#000000" };
#define SVG_NCOLOURS 8
#define SVG_NSHAPES  5 /* circle, then the polygons of marker() */

/* Layout, pixels. SVG has no text metrics without a renderer, so label
 * widths are estimated at a generous mean advance for 12 px sans-serif. */
#define SVG_CHAR_PX  7.0
#define SVG_MARGIN_L 78.0 /* y tick labels and the y label */
#define SVG_MARGIN_T 40.0 /* the title */
#define SVG_MARGIN_B 52.0 /* x tick labels and the x label */
#define SVG_MARGIN_R 16.0
#define SVG_ROW_PX   18.0 /* one legend row */
#define SVG_MIN_PLOT 40.0 /* the plot keeps this size even in a tiny picture */

#define SVG_MAX_ABS   1e100 /* larger magnitudes are skipped: spans could overflow */
#define SVG_MAX_TICKS 24

typedef struct {
    int log;
    double lo, hi; /* the range in axis units: log10(v) on a log axis */
    double p0, p1; /* the pixel positions of lo and hi */
} axis;

/* ---- axes ---- */

/* v in axis units, or NAN when v cannot be drawn on this axis. */
static double ax_unit(int log, double v)
{
    if (!isfinite(v) || fabs(v) > SVG_MAX_ABS || (log && v <= 0)) return NAN;
    return log ? log10(v) : v;
}

static double ax_px(const axis *a, double u)
{
    return a->p0 + (u - a->lo) / (a->hi - a->lo) * (a->p1 - a->p0);
}

static void range_add(double *lo, double *hi, double u)
{
    if (isnan(u)) return;
    *lo = fmin(*lo, u);
    *hi = fmax(*hi, u);
}

/* The range from the data's [lo, hi] (lo > hi: no data) plus a margin, so
 * no point sits on the frame. A log range spans at least a decade, so some
 * power of ten is labelled; a single value, or a span too thin for the tick
 * arithmetic, gets +-10 %. */
static void ax_range(axis *a, double lo, double hi, double margin)
{
    if (!(lo <= hi)) lo = 0, hi = 1;
    if (a->log && hi - lo < 1) {
        double c = (lo + hi) / 2;
        lo = c - 0.5, hi = c + 0.5;
    } else if (!a->log && (hi - lo < 1e-100 || hi - lo <= 1e-12 * fmax(fabs(lo), fabs(hi)))) {
        double h = fabs(lo) > 1e-100 ? 0.1 * fabs(lo) : 1;
        lo -= h, hi += h;
    }
    a->lo = lo - margin * (hi - lo);
    a->hi = hi + margin * (hi - lo);
}

/* Linear ticks every 1, 2 or 5 times a power of ten, a sixth of the span or
 * a little more (3 to 7 ticks); log ticks at powers of ten, at most ten. */
static int make_ticks(const axis *a, double *u, char (*text)[32])
{
    int n = 0;
    if (a->log) {
        int k0 = (int)ceil(a->lo), k1 = (int)floor(a->hi), step = (k1 - k0) / 10 + 1;
        for (int k = k0; k <= k1; k += step, n++) {
            u[n] = k;
            if (k >= -3 && k <= 3) snprintf(text[n], 32, "%.*f", k < 0 ? -k : 0, pow(10, k));
            else snprintf(text[n], 32, "1e%d", k);
        }
        return n;
    }
    double raw = (a->hi - a->lo) / 6, p = pow(10, floor(log10(raw))), m = raw / p;
    double step = (m <= 1 ? 1 : m <= 2 ? 2 : m <= 5 ? 5 : 10) * p, first = ceil(a->lo / step);
    int dec = step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9);
    /* An integer times the step: 0 is exact (never "-0" or 1e-17), and a
     * NaN step, which ax_range rules out anyway, would fail the test. */
    for (; n < SVG_MAX_TICKS && (first + n) * step <= a->hi; n++) {
        u[n] = (first + n) * step;
        if (step >= 1e5 || step < 1e-4) snprintf(text[n], 32, "%g", u[n]);
        else snprintf(text[n], 32, "%.*f", dec, u[n]);
    }
    return n;
}

/* ---- drawing primitives ---- */

/* XML's special characters escaped; control characters, which XML 1.0
 * forbids, as spaces. */
static void put_text(FILE *f, const char *s)
{
    for (; s && *s; s++) {
        switch (*s) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        default: fputc((unsigned char)*s < 0x20 ? ' ' : *s, f);
        }
    }
}

static void text(FILE *f, double x, double y, const char *attrs, const char *s)
{
    fprintf(f, "<text x=\"%.2f\" y=\"%.2f\"%s>", x, y, attrs);
    put_text(f, s);
    fputs("</text>\n", f);
}

/* Marker shape k (a circle, or square, triangle, diamond, triangle down, in
 * units of r, sized to look about as heavy as the circle) at (x, y). */
static void marker(FILE *f, int k, double x, double y, double r, const char *attrs)
{
    static const double corners[4][8] = { { -.9, -.9, .9, -.9, .9, .9, -.9, .9 },
                                          { 0, -1.3, 1.15, .7, -1.15, .7 },
                                          { 0, -1.3, 1.3, 0, 0, 1.3, -1.3, 0 },
                                          { 0, 1.3, 1.15, -.7, -1.15, -.7 } };
    if (k == 0) {
        fprintf(f, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\"%s/>\n", x, y, r, attrs);
        return;
    }
    fputs("<polygon points=\"", f);
    for (int i = 0; i < (k % 2 ? 4 : 3); i++)
        fprintf(f, "%s%.2f,%.2f", i ? " " : "", x + corners[k - 1][2 * i] * r,
                y + corners[k - 1][2 * i + 1] * r);
    fprintf(f, "\"%s/>\n", attrs);
}

/* ---- the picture: frame, axes, legend ---- */

/* The picture's size, and the plot's place in it, the legend to its right. */
static void place(int *w, int *h, double legend_w, axis *ax, axis *ay)
{
    if (*w <= 0) *w = 640;
    if (*h <= 0) *h = 480;
    ax->p0 = SVG_MARGIN_L;
    ax->p1 = fmax(SVG_MARGIN_L + SVG_MIN_PLOT, *w - SVG_MARGIN_R - legend_w);
    ay->p0 = fmax(SVG_MARGIN_T + SVG_MIN_PLOT, *h - SVG_MARGIN_B);
    ay->p1 = SVG_MARGIN_T;
}

static void begin(FILE *f, int w, int h, const char *title)
{
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
               "viewBox=\"0 0 %d %d\" font-family=\"sans-serif\" font-size=\"12\">\n<title>",
            w, h, w, h);
    put_text(f, title);
    fprintf(f, "</title>\n<rect width=\"%d\" height=\"%d\" fill=\"#ffffff\"/>\n", w, h);
    text(f, w / 2.0, 24, " text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\"", title);
}

/* A path segment at u on axis a, starting at base on the other axis and
 * running d pixels along it. */
static void seg(FILE *f, const axis *a, int is_x, double u, double base, double d)
{
    if (is_x) fprintf(f, "M%.2f %.2fv%.2f", ax_px(a, u), base, d);
    else fprintf(f, "M%.2f %.2fh%.2f", base, ax_px(a, u), d);
}

/* One axis: light grid lines across the plot (from base, across pixels),
 * tick marks out of it, minor ones at 2..9 x 10^k on a log axis of up to
 * ten decades, and the tick labels. */
static void draw_ticks(FILE *f, const axis *a, int is_x, double base, double across)
{
    double u[SVG_MAX_TICKS], out = is_x ? 5 : -5;
    char label[SVG_MAX_TICKS][32];
    int n = make_ticks(a, u, label);
    fputs("<path stroke=\"#dddddd\" d=\"", f);
    for (int i = 0; i < n; i++) seg(f, a, is_x, u[i], base, across);
    fputs("\"/>\n<path stroke=\"#333333\" d=\"", f);
    for (int i = 0; i < n; i++) seg(f, a, is_x, u[i], base, out);
    for (int k = (int)floor(a->lo); a->log && a->hi - a->lo <= 10 && k < a->hi; k++)
        for (int m = 2; m <= 9; m++)
            if (k + log10(m) > a->lo && k + log10(m) < a->hi)
                seg(f, a, is_x, k + log10(m), base, out * 0.6);
    fputs("\"/>\n", f);
    for (int i = 0; i < n; i++) {
        if (is_x) text(f, ax_px(a, u[i]), base + 18, " text-anchor=\"middle\"", label[i]);
        else text(f, base - 8, ax_px(a, u[i]) + 4, " text-anchor=\"end\"", label[i]);
    }
}

/* Grid and ticks, to be drawn over by the data, and the axis labels. */
static void draw_axes(FILE *f, const axis *ax, const axis *ay, const char *xlabel,
                      const char *ylabel)
{
    double l = ax->p0, r = ax->p1, b = ay->p0, t = ay->p1;
    char rot[96];
    draw_ticks(f, ax, 1, b, t - b);
    draw_ticks(f, ay, 0, l, r - l);
    text(f, (l + r) / 2, b + 42, " text-anchor=\"middle\"", xlabel);
    snprintf(rot, sizeof rot, " text-anchor=\"middle\" transform=\"rotate(-90 %.2f %.2f)\"", l - 58,
             (t + b) / 2);
    text(f, l - 58, (t + b) / 2, rot, ylabel);
}

/* The frame, after the data, so map cells do not cover it. */
static void draw_frame(FILE *f, const axis *ax, const axis *ay)
{
    fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"none\" "
               "stroke=\"#333333\"/>\n",
            ax->p0, ay->p1, ax->p1 - ax->p0, ay->p0 - ay->p1);
}

/* The legend's width with its gap, for rows of at most maxlen bytes. */
static double legend_width(int rows, size_t maxlen)
{
    return rows > 0 ? 12 + 44 + SVG_CHAR_PX * (double)maxlen : 0;
}

static double legend_y(int i) { return SVG_MARGIN_T + 4 + SVG_ROW_PX * (i + 0.5); }

/* Opens the legend group with its box; each row is a sample drawn by the
 * caller at (ax->p1 + 20 .. + 44, legend_y(i)) and a legend_label. */
static void legend_box(FILE *f, const axis *ax, int rows, size_t maxlen)
{
    fprintf(f, "<g id=\"legend\">\n<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" "
               "fill=\"#ffffff\" stroke=\"#999999\"/>\n",
            ax->p1 + 12, SVG_MARGIN_T, legend_width(rows, maxlen) - 12, 8 + SVG_ROW_PX * rows);
}

static void legend_label(FILE *f, const axis *ax, int i, const char *label)
{
    text(f, ax->p1 + 52, legend_y(i) + 4, "", label);
}

/* ---- charts ---- */

/* (x, y) in pixels, or 0 when the point cannot be drawn on these axes. */
static int point_px(const axis *ax, const axis *ay, double x, double y, double *px, double *py)
{
    double ux = ax_unit(ax->log, x), uy = ax_unit(ay->log, y);
    if (isnan(ux) || isnan(uy)) return 0;
    *px = ax_px(ax, ux);
    *py = ax_px(ay, uy);
    return 1;
}

/* The drawable points joined in order, stepping over the others. */
static void polyline(FILE *f, const axis *ax, const axis *ay, const double *x, const double *y,
                     int n, const char *attrs)
{
    double px, py;
    int drawable = 0;
    for (int i = 0; i < n; i++) drawable += point_px(ax, ay, x[i], y[i], &px, &py);
    if (drawable < 2) return;
    fputs("<polyline fill=\"none\" points=\"", f);
    for (int i = 0; i < n; i++) /* drawable counts down, so the last point has no space */
        if (point_px(ax, ay, x[i], y[i], &px, &py))
            fprintf(f, "%.2f,%.2f%s", px, py, --drawable ? " " : "");
    fprintf(f, "\"%s/>\n", attrs);
}

/* Series k in colour k and shape k. With marks, the marked points are drawn
 * large and outlined and the others faded, so the marked ones stand out. */
static void draw_series(FILE *f, const axis *ax, const axis *ay, const svg_series *s, int k)
{
    const char *colour = SVG_PALETTE[k % SVG_NCOLOURS];
    char attrs[48];
    fprintf(f, "<g id=\"series-%d\" fill=\"%s\">\n", k, colour);
    snprintf(attrs, sizeof attrs, " stroke=\"%s\" stroke-width=\"1.5\"", colour);
    if (s->style != SVG_POINTS) polyline(f, ax, ay, s->x, s->y, s->n, attrs);
    for (int i = 0; s->style != SVG_LINE && i < s->n; i++) {
        double px, py;
        int marked = s->mark && s->mark[i];
        if (!point_px(ax, ay, s->x[i], s->y[i], &px, &py)) continue;
        marker(f, k % SVG_NSHAPES, px, py, marked ? 5.5 : 3.5,
               marked ? " class=\"mark\" stroke=\"#000000\" stroke-width=\"1.5\""
               : s->mark ? " fill-opacity=\"0.45\"" : "");
    }
    fputs("</g>\n", f);
}

typedef struct {
    const svg_chart *c;
    const svg_series *s;
    int ns;
} chart_job;

static void chart_body(FILE *f, const void *arg)
{
    const chart_job *job = arg;
    axis ax = { job->c->xlog, 0, 0, 0, 0 }, ay = { job->c->ylog, 0, 0, 0, 0 };
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    int rows = 0, w = job->c->width, h = job->c->height;
    size_t maxlen = 0;
    for (int k = 0; k < job->ns; k++) {
        const svg_series *s = &job->s[k];
        for (int i = 0; i < s->n; i++) {
            double ux = ax_unit(ax.log, s->x[i]), uy = ax_unit(ay.log, s->y[i]);
            if (isnan(ux) || isnan(uy)) continue;
            range_add(&xlo, &xhi, ux);
            range_add(&ylo, &yhi, uy);
        }
        rows += s->label != NULL;
        if (s->label && strlen(s->label) > maxlen) maxlen = strlen(s->label);
    }
    ax_range(&ax, xlo, xhi, 0.05);
    ax_range(&ay, ylo, yhi, 0.05);
    place(&w, &h, legend_width(rows, maxlen), &ax, &ay);
    begin(f, w, h, job->c->title);
    draw_axes(f, &ax, &ay, job->c->xlabel, job->c->ylabel);
    for (int k = 0; k < job->ns; k++) draw_series(f, &ax, &ay, &job->s[k], k);
    draw_frame(f, &ax, &ay);
    if (rows) legend_box(f, &ax, rows, maxlen);
    for (int k = 0, i = 0; k < job->ns; k++) {
        const svg_series *s = &job->s[k];
        const char *colour = SVG_PALETTE[k % SVG_NCOLOURS];
        char attrs[32];
        if (!s->label) continue;
        if (s->style != SVG_POINTS)
            fprintf(f, "<path stroke=\"%s\" stroke-width=\"1.5\" d=\"M%.2f %.2fh24\"/>\n", colour,
                    ax.p1 + 20, legend_y(i));
        snprintf(attrs, sizeof attrs, " fill=\"%s\"", colour);
        if (s->style != SVG_LINE) marker(f, k % SVG_NSHAPES, ax.p1 + 32, legend_y(i), 3.5, attrs);
        legend_label(f, &ax, i++, s->label);
    }
    fputs(rows ? "</g>\n</svg>\n" : "</svg>\n", f);
}

/* ---- maps ---- */

/* Cell i's extent along one axis in axis units: halfway to the nearest
 * drawable centres either side, mirrored at the ends, half a unit (half a
 * decade on a log axis) when alone. 0 when centre i cannot be drawn. */
static int cell_span(const double *v, int n, int log, int i, double *lo, double *hi)
{
    double c = ax_unit(log, v[i]), prev = NAN, next = NAN;
    if (isnan(c)) return 0;
    for (int k = i - 1; k >= 0 && isnan(prev); k--) prev = ax_unit(log, v[k]);
    for (int k = i + 1; k < n && isnan(next); k++) next = ax_unit(log, v[k]);
    double dl = (c - prev) / 2, dh = (next - c) / 2;
    if (isnan(dl)) dl = isnan(dh) ? 0.5 : dh;
    if (isnan(dh)) dh = dl;
    *lo = fmin(c - dl, c + dh); /* the centres may run downwards */
    *hi = fmax(c - dl, c + dh);
    return 1;
}

static void cells_range(const double *v, int n, int log, double *lo, double *hi)
{
    double a, b;
    for (int i = 0; i < n; i++)
        if (cell_span(v, n, log, i, &a, &b)) range_add(lo, hi, a), range_add(lo, hi, b);
}

/* One rectangle per run of a class along a row: smaller files, and no
 * hairline seams between cells where renderers antialias. */
static void draw_cells(FILE *f, const axis *ax, const axis *ay, const svg_map *m)
{
    fputs("<g id=\"cells\" shape-rendering=\"crispEdges\">\n", f);
    for (int j = 0; j < m->ny; j++) {
        const unsigned char *row = m->cls + (size_t)j * (size_t)m->nx;
        double y0, y1, x0, x1, a, b;
        if (!cell_span(m->ys, m->ny, m->ylog, j, &y0, &y1)) continue;
        for (int i = 0, e = 1; i < m->nx; i = e, e = i + 1) {
            if (row[i] >= m->nclass || !cell_span(m->xs, m->nx, m->xlog, i, &x0, &x1)) continue;
            for (; e < m->nx && row[e] == row[i]; e++) {
                if (!cell_span(m->xs, m->nx, m->xlog, e, &a, &b)) break;
                x0 = fmin(x0, a);
                x1 = fmax(x1, b);
            }
            double l = ax_px(ax, x0), r = ax_px(ax, x1), t = ax_px(ay, y1);
            fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"%s\"/>\n",
                    l, t, r - l, ax_px(ay, y0) - t, SVG_PALETTE[row[i]]);
        }
    }
    fputs("</g>\n", f);
}

static const char *class_name(const svg_map *m, int c, char *buf)
{
    if (m->class_names && m->class_names[c]) return m->class_names[c];
    snprintf(buf, 24, "class %d", c);
    return buf;
}

static void map_body(FILE *f, const void *arg)
{
    const svg_map *m = arg;
    axis ax = { m->xlog, 0, 0, 0, 0 }, ay = { m->ylog, 0, 0, 0, 0 };
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    int boundary = m->nb > 0 && m->bx && m->by, rows = m->nclass + boundary;
    int w = m->width, h = m->height;
    const char *blabel = m->boundary_label ? m->boundary_label : "boundary";
    size_t maxlen = boundary ? strlen(blabel) : 0;
    char buf[24];
    cells_range(m->xs, m->nx, ax.log, &xlo, &xhi);
    cells_range(m->ys, m->ny, ay.log, &ylo, &yhi);
    for (int i = 0; boundary && i < m->nb; i++) {
        double ux = ax_unit(ax.log, m->bx[i]), uy = ax_unit(ay.log, m->by[i]);
        if (isnan(ux) || isnan(uy)) continue;
        range_add(&xlo, &xhi, ux);
        range_add(&ylo, &yhi, uy);
    }
    for (int c = 0; c < m->nclass; c++)
        if (strlen(class_name(m, c, buf)) > maxlen) maxlen = strlen(class_name(m, c, buf));
    ax_range(&ax, xlo, xhi, 0); /* no margin: the cells fill the plot */
    ax_range(&ay, ylo, yhi, 0);
    place(&w, &h, legend_width(rows, maxlen), &ax, &ay);
    begin(f, w, h, m->title);
    draw_axes(f, &ax, &ay, m->xlabel, m->ylabel);
    draw_cells(f, &ax, &ay, m);
    if (boundary) {
        fputs("<g id=\"boundary\">\n", f);
        polyline(f, &ax, &ay, m->bx, m->by, m->nb, " stroke=\"#000000\" stroke-width=\"2\"");
        fputs("</g>\n", f);
    }
    draw_frame(f, &ax, &ay);
    legend_box(f, &ax, rows, maxlen);
    for (int c = 0; c < m->nclass; c++) {
        fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"24\" height=\"12\" fill=\"%s\"/>\n",
                ax.p1 + 20, legend_y(c) - 6, SVG_PALETTE[c]);
        legend_label(f, &ax, c, class_name(m, c, buf));
    }
    if (boundary) {
        fprintf(f, "<path stroke=\"#000000\" stroke-width=\"2\" d=\"M%.2f %.2fh24\"/>\n",
                ax.p1 + 20, legend_y(m->nclass));
        legend_label(f, &ax, m->nclass, blabel);
    }
    fputs("</g>\n</svg>\n", f);
}

/* ---- files ---- */

static int fail(char *err, size_t errlen, const char *path, const char *why)
{
    if (err && errlen > 0)
        snprintf(err, errlen, "cannot write %s: %s", path ? path : "(no path)", why);
    return -1;
}

/* Writes beside path and renames over it, so readers of path only ever see
 * a complete chart (rename within a directory is atomic on POSIX). stdio
 * errors are sticky, so the bodies need no error plumbing: ferror after. */
static int write_file(const char *path, void (*body)(FILE *, const void *), const void *arg,
                      char *err, size_t errlen)
{
    size_t len = strlen(path);
    char *tmp = malloc(len + 5);
    int en = 0;
    if (!tmp) return fail(err, errlen, path, strerror(ENOMEM));
    memcpy(tmp, path, len);
    memcpy(tmp + len, ".tmp", 5);
    errno = 0;
    FILE *f = fopen(tmp, "w");
    if (!f) {
        en = errno ? errno : EIO;
    } else {
        body(f, arg);
        errno = 0;
        if (fflush(f) != 0 || ferror(f)) en = errno ? errno : EIO;
        errno = 0;
        if (fclose(f) != 0 && !en) en = errno ? errno : EIO;
        errno = 0;
        if (!en && rename(tmp, path) != 0) en = errno ? errno : EIO;
        if (en) remove(tmp);
    }
    free(tmp);
    return en ? fail(err, errlen, path, strerror(en)) : 0;
}

int svg_write_chart(const char *path, const svg_chart *c, const svg_series *s, int ns,
                    char *err, size_t errlen)
{
    if (err && errlen > 0) err[0] = '\0';
    if (!path || !*path) return fail(err, errlen, path, "empty file name");
    if (!c || ns < 0 || (ns > 0 && !s)) return fail(err, errlen, path, "no chart given");
    for (int k = 0; k < ns; k++)
        if (s[k].n < 0 || (s[k].n > 0 && (!s[k].x || !s[k].y)))
            return fail(err, errlen, path, "a series has no data arrays");
    chart_job job = { c, s, ns };
    return write_file(path, chart_body, &job, err, errlen);
}

int svg_write_map(const char *path, const svg_map *m, char *err, size_t errlen)
{
    if (err && errlen > 0) err[0] = '\0';
    if (!path || !*path) return fail(err, errlen, path, "empty file name");
    if (!m || m->nx <= 0 || m->ny <= 0 || !m->xs || !m->ys || !m->cls)
        return fail(err, errlen, path, "no map cells given");
    if (m->nclass < 1 || m->nclass > SVG_NCOLOURS)
        return fail(err, errlen, path, "a map needs 1 to 8 classes");
    return write_file(path, map_body, m, err, errlen);
}

/* O(n^2), which is nothing for the few hundred runs of a benchmark. */
void svg_pareto(const double *cost, const double *error, int n, unsigned char *on_front)
{
    for (int i = 0; i < n; i++) {
        on_front[i] = isfinite(cost[i]) && isfinite(error[i]);
        for (int k = 0; k < n && on_front[i]; k++)
            if (isfinite(cost[k]) && isfinite(error[k]) && cost[k] <= cost[i] &&
                error[k] <= error[i] && (cost[k] < cost[i] || error[k] < error[i]))
                on_front[i] = 0;
    }
}
