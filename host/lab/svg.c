/* svg.c: writes line/scatter charts and stability maps as SVG, with ticks,
 * legend and grid, from arrays of doubles; deterministic output (%.2f). */
#include "svg.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Okabe and Ito's colours, told apart under the common colour vision
 * deficiencies ("Color Universal Design", 2008), less their yellow, which is
 * too light for a marker on white; ordered so that the two blues and the
 * two oranges meet only in charts of six series or more, and then with
 * different markers. */
static const char *const SVG_PALETTE[SVG_NCOLOURS] = { "#0072B2", "#E69F00", "#009E73", "#D55E00",
                                                       "#CC79A7", "#000000", "#56B4E9" };
/* A map's classes by default: the same colours and the yellow. */
static const char *const SVG_MAP_PALETTE[] = { "#0072B2", "#E69F00", "#009E73", "#D55E00",
                                               "#CC79A7", "#56B4E9", "#F0E442", "#000000" };
#define SVG_MAP_NCLASS 8
/* A line without markers tells itself apart by its dashes instead. */
static const char *const SVG_DASHES[SVG_NSHAPES] = { "", "7 3", "2 2", "9 3 2 3", "4 2 1 2 1 2",
                                                     "12 2 4 2" };
#define SVG_REF_COLOUR "#555555"
#define SVG_REF_DASH   "6 4"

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
#define SVG_MAX_TICKS 32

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

/* v = m 10^k as a tick label: plain decimals when every label of the axis
 * is (plain), else 10 and the power in superscript digits, times m when
 * m is not 1 ("2x10" and "-6" raised, in UTF-8). */
static void log_label(char *out, int m, int k, int plain)
{
    static const char *const sup[10] = { "\u2070", "\u00b9", "\u00b2", "\u00b3", "\u2074",
                                         "\u2075", "\u2076", "\u2077", "\u2078", "\u2079" };
    char digits[16];
    const char *d;
    size_t n;
    if (plain) {
        if (k >= 0) snprintf(out, 32, "%.0f", m * pow(10, k));
        else snprintf(out, 32, "%.*f", -k, m * pow(10, k));
        return;
    }
    if (m == 1) n = (size_t)snprintf(out, 32, "10%s", k < 0 ? "\u207b" : "");
    else n = (size_t)snprintf(out, 32, "%d\u00d710%s", m, k < 0 ? "\u207b" : "");
    snprintf(digits, sizeof digits, "%d", k < 0 ? -k : k);
    for (d = digits; *d && n < 24; d++) n += (size_t)snprintf(out + n, 32 - n, "%s", sup[*d - '0']);
}

/* Log ticks: at 1, 2 and 5 times each power of ten over up to 2.5 decades,
 * so that a short axis still has several labels; over more, at powers of
 * ten, at most about ten of them. Each value once. Linear ticks every 1, 2
 * or 5 times a power of ten, a sixth of the span or a little more (3 to 7
 * ticks). */
static int make_ticks(const axis *a, double *u, char (*text)[32])
{
    int n = 0;
    if (a->log) {
        static const int mant[3] = { 1, 2, 5 };
        int dense = a->hi - a->lo <= 2.5, k0 = (int)floor(a->lo), k1 = (int)ceil(a->hi);
        int first = (int)ceil(a->lo), step = dense ? 1 : (int)((a->hi - a->lo) / 10) + 1, plain = 1;
        int km[SVG_MAX_TICKS][2], k, i;
        for (k = k0; k <= k1; k++)
            for (i = 0; i < (dense ? 3 : 1) && n < SVG_MAX_TICKS; i++) {
                double v = k + log10(mant[i]);
                if (v < a->lo - 1e-9 || v > a->hi + 1e-9 || (!dense && (k - first) % step != 0)) continue;
                u[n] = v;
                km[n][0] = mant[i];
                km[n++][1] = k;
                plain = plain && k >= -3 && k <= 4;
            }
        for (i = 0; i < n; i++) log_label(text[i], km[i][0], km[i][1], plain);
    } else {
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

/* Marker shape k (a circle, or square, triangle, diamond, triangle down,
 * cross, in units of r, sized to look about as heavy as the circle) at
 * (x, y). */
static void marker(FILE *f, int k, double x, double y, double r, const char *attrs)
{
    static const double corners[SVG_NSHAPES - 1][24] = {
        { -.9, -.9, .9, -.9, .9, .9, -.9, .9 },
        { 0, -1.3, 1.15, .7, -1.15, .7 },
        { 0, -1.3, 1.3, 0, 0, 1.3, -1.3, 0 },
        { 0, 1.3, 1.15, -.7, -1.15, -.7 },
        { -.4, -1.2, .4, -1.2, .4, -.4, 1.2, -.4, 1.2, .4, .4, .4,
          .4, 1.2, -.4, 1.2, -.4, .4, -1.2, .4, -1.2, -.4, -.4, -.4 }
    };
    static const int ncorners[SVG_NSHAPES - 1] = { 4, 3, 4, 3, 12 };
    int i;
    if (k == 0) {
        fprintf(f, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\"%s/>\n", x, y, r, attrs);
        return;
    }
    fputs("<polygon points=\"", f);
    for (i = 0; i < ncorners[k - 1]; i++)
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
    int n = make_ticks(a, u, label), i, k, m;
    fputs("<path stroke=\"#dddddd\" d=\"", f);
    for (i = 0; i < n; i++) seg(f, a, is_x, u[i], base, across);
    fputs("\"/>\n<path stroke=\"#333333\" d=\"", f);
    for (i = 0; i < n; i++) seg(f, a, is_x, u[i], base, out);
    for (k = (int)floor(a->lo); a->log && a->hi - a->lo <= 10 && k < a->hi; k++)
        for (m = 2; m <= 9; m++)
            if (k + log10(m) > a->lo && k + log10(m) < a->hi)
                seg(f, a, is_x, k + log10(m), base, out * 0.6);
    fprintf(f, "\"/>\n<g id=\"%s\">\n", is_x ? "xticks" : "yticks");
    for (i = 0; i < n; i++) {
        if (is_x) text(f, ax_px(a, u[i]), base + 18, " text-anchor=\"middle\"", label[i]);
        else text(f, base - 8, ax_px(a, u[i]) + 4, " text-anchor=\"end\"", label[i]);
    }
    fputs("</g>\n", f);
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

/* The legend: rows of a sample and a label, then the lines of a note. */
typedef struct {
    int rows, notes;
    double width; /* with the gap to the plot */
} legend;

/* A row of label: its sample is 24 pixels wide, its text 12 pixels. */
static void legend_row(legend *l, const char *label)
{
    l->width = fmax(l->width, 12 + 44 + SVG_CHAR_PX * (double)strlen(label));
    l->rows++;
}

/* The note's lines, in 11-pixel text from the sample's left edge; a line
 * that starts with a tab is indented (SVG would fold spaces). */
static void legend_note(legend *l, const char *note)
{
    const char *p;
    for (p = note; p && *p;) {
        size_t len = strcspn(p, "\n");
        l->width = fmax(l->width, 12 + 16 + 10 * (*p == '\t') + SVG_CHAR_PX * 0.92 * (double)len);
        l->notes++;
        p += len + (p[len] == '\n');
    }
}

static double legend_y(int i) { return SVG_MARGIN_T + 4 + SVG_ROW_PX * (i + 0.5); }

/* Opens the legend group with its box; each row is a sample drawn by the
 * caller at (ax->p1 + 20 .. + 44, legend_y(i)) and a legend_label. */
static void legend_box(FILE *f, const axis *ax, const legend *l)
{
    fprintf(f, "<g id=\"legend\">\n<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" "
               "fill=\"#ffffff\" stroke=\"#999999\"/>\n",
            ax->p1 + 12, SVG_MARGIN_T, l->width - 12,
            8 + SVG_ROW_PX * l->rows + (l->notes ? 6 + 15 * l->notes : 0));
}

static void legend_label(FILE *f, const axis *ax, int i, const char *label)
{
    text(f, ax->p1 + 52, legend_y(i) + 4, "", label);
}

/* The note under the rows, one text a line. */
static void legend_note_text(FILE *f, const axis *ax, const legend *l, const char *note)
{
    char line[256];
    int i = 0;
    const char *p;
    for (p = note; p && *p; i++) {
        size_t len = strcspn(p, "\n");
        int indent = *p == '\t';
        snprintf(line, sizeof line, "%.*s", (int)(len - (size_t)indent < 255 ? len - (size_t)indent : 255),
                 p + indent);
        text(f, ax->p1 + 20 + 10 * indent, SVG_MARGIN_T + 8 + SVG_ROW_PX * l->rows + 6 + 15 * i + 11,
             " font-size=\"11\" fill=\"#333333\"", line);
        p += len + (p[len] == '\n');
    }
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
    int drawable = 0, i;
    for (i = 0; i < n; i++) drawable += point_px(ax, ay, x[i], y[i], &px, &py);
    if (drawable < 2) return;
    fputs("<polyline fill=\"none\" points=\"", f);
    for (i = 0; i < n; i++) /* drawable counts down, so the last point has no space */
        if (point_px(ax, ay, x[i], y[i], &px, &py))
            fprintf(f, "%.2f,%.2f%s", px, py, --drawable ? " " : "");
    fprintf(f, "\"%s/>\n", attrs);
}

/* How series k looks: its colour, marker and the stroke of its line. */
typedef struct {
    const char *colour;
    int shape, markers, line;
    char stroke[96];
} look;

static look look_of(const svg_series *s, int k)
{
    look l;
    const char *dash;
    l.colour = s->style == SVG_REFERENCE ? SVG_REF_COLOUR
             : SVG_PALETTE[(s->colour > 0 ? s->colour - 1 : k) % SVG_NCOLOURS];
    l.shape = (s->shape > 0 ? s->shape - 1 : k) % SVG_NSHAPES;
    l.markers = s->style == SVG_POINTS || s->style == SVG_LINE_POINTS;
    l.line = s->style != SVG_POINTS;
    dash = s->style == SVG_REFERENCE ? (s->shape > 0 ? SVG_DASHES[l.shape] : SVG_REF_DASH)
         : s->style == SVG_LINE ? SVG_DASHES[l.shape] : "";
    snprintf(l.stroke, sizeof l.stroke, " stroke=\"%s\" stroke-width=\"1.5\"%s%s%s", l.colour,
             *dash ? " stroke-dasharray=\"" : "", dash, *dash ? "\"" : "");
    return l;
}

/* What of series s these axes draw: 1 when anything, and *marked when a
 * marked point among them. */
static int series_drawn(const axis *ax, const axis *ay, const svg_series *s, int *marked)
{
    double px, py;
    int points = 0, i;
    for (i = 0; i < s->n; i++)
        if (point_px(ax, ay, s->x[i], s->y[i], &px, &py)) {
            points++;
            if (s->mark && s->mark[i] && s->style != SVG_LINE && s->style != SVG_REFERENCE)
                *marked = 1;
        }
    return s->style == SVG_POINTS || s->style == SVG_LINE_POINTS ? points > 0 : points > 1;
}

/* Series k in its look. With marks, the marked points are drawn large and
 * outlined; with fade, the others faded, so the marked ones stand out. */
static void draw_series(FILE *f, const axis *ax, const axis *ay, const svg_series *s, int k,
                        int fade)
{
    look l = look_of(s, k);
    int i;
    fprintf(f, "<g id=\"series-%d\" fill=\"%s\">\n", k, l.colour);
    if (l.line) polyline(f, ax, ay, s->x, s->y, s->n, l.stroke);
    for (i = 0; l.markers && i < s->n; i++) {
        double px, py;
        int marked = s->mark && s->mark[i];
        if (!point_px(ax, ay, s->x[i], s->y[i], &px, &py)) continue;
        marker(f, l.shape, px, py, marked ? 5.5 : 3.5,
               marked ? " class=\"mark\" stroke=\"#000000\" stroke-width=\"1.5\""
               : s->mark && fade ? " fill-opacity=\"0.45\"" : "");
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
    const svg_chart *c = job->c;
    const char *mark_label = c->mark_label ? c->mark_label : "marked";
    axis ax = { c->xlog, 0, 0, 0, 0 }, ay = { c->ylog, 0, 0, 0, 0 };
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    int w = c->width, h = c->height, marked = 0, row = 0;
    legend leg = { 0, 0, 0 };
    int k, i, dummy;
    for (k = 0; k < job->ns; k++) {
        const svg_series *s = &job->s[k];
        for (i = 0; i < s->n; i++) {
            double ux = ax_unit(ax.log, s->x[i]), uy = ax_unit(ay.log, s->y[i]);
            if (isnan(ux) || isnan(uy)) continue;
            range_add(&xlo, &xhi, ux);
            range_add(&ylo, &yhi, uy);
        }
    }
    ax_range(&ax, xlo, xhi, 0.05);
    ax_range(&ay, ylo, yhi, 0.05);
    /* What is drawn depends only on the ranges, not on the plot's place. */
    for (k = 0; k < job->ns; k++)
        if (series_drawn(&ax, &ay, &job->s[k], &marked) && job->s[k].label)
            legend_row(&leg, job->s[k].label);
    if (marked) legend_row(&leg, mark_label);
    legend_note(&leg, c->note);
    place(&w, &h, leg.width, &ax, &ay);
    begin(f, w, h, c->title);
    draw_axes(f, &ax, &ay, c->xlabel, c->ylabel);
    for (k = 0; k < job->ns; k++) draw_series(f, &ax, &ay, &job->s[k], k, c->fade);
    draw_frame(f, &ax, &ay);
    if (leg.rows + leg.notes == 0) {
        fputs("</svg>\n", f);
        return;
    }
    legend_box(f, &ax, &leg);
    for (k = 0, dummy = 0; k < job->ns; k++) {
        const svg_series *s = &job->s[k];
        look l = look_of(s, k);
        char attrs[48];
        if (!s->label || !series_drawn(&ax, &ay, s, &dummy)) continue;
        if (l.line) fprintf(f, "<path%s d=\"M%.2f %.2fh24\"/>\n", l.stroke, ax.p1 + 20, legend_y(row));
        snprintf(attrs, sizeof attrs, " fill=\"%s\"", l.colour);
        if (l.markers) marker(f, l.shape, ax.p1 + 32, legend_y(row), 3.5, attrs);
        legend_label(f, &ax, row++, s->label);
    }
    if (marked) {
        fprintf(f, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"5.50\" class=\"mark-key\" fill=\"#bbbbbb\" "
                   "stroke=\"#000000\" stroke-width=\"1.5\"/>\n",
                ax.p1 + 32, legend_y(row));
        legend_label(f, &ax, row++, mark_label);
    }
    legend_note_text(f, &ax, &leg, c->note);
    fputs("</g>\n</svg>\n", f);
}

/* ---- maps ---- */

/* Cell i's extent along one axis in axis units: halfway to the nearest
 * drawable centres either side, mirrored at the ends, half a unit (half a
 * decade on a log axis) when alone. 0 when centre i cannot be drawn. */
static int cell_span(const double *v, int n, int log, int i, double *lo, double *hi)
{
    double c = ax_unit(log, v[i]), prev = NAN, next = NAN, dl, dh;
    int k;
    if (isnan(c)) return 0;
    for (k = i - 1; k >= 0 && isnan(prev); k--) prev = ax_unit(log, v[k]);
    for (k = i + 1; k < n && isnan(next); k++) next = ax_unit(log, v[k]);
    dl = (c - prev) / 2;
    dh = (next - c) / 2;
    if (isnan(dl)) dl = isnan(dh) ? 0.5 : dh;
    if (isnan(dh)) dh = dl;
    *lo = fmin(c - dl, c + dh); /* the centres may run downwards */
    *hi = fmax(c - dl, c + dh);
    return 1;
}

static void cells_range(const double *v, int n, int log, double *lo, double *hi)
{
    double a, b;
    int i;
    for (i = 0; i < n; i++)
        if (cell_span(v, n, log, i, &a, &b)) range_add(lo, hi, a), range_add(lo, hi, b);
}

static const char *class_colour(const svg_map *m, int c)
{
    return m->class_colours && m->class_colours[c] ? m->class_colours[c] : SVG_MAP_PALETTE[c];
}

/* One rectangle per run of a class along a row: smaller files, and no
 * hairline seams between cells where renderers antialias. present[c] is
 * set for each class drawn. */
static void draw_cells(FILE *f, const axis *ax, const axis *ay, const svg_map *m, int *present)
{
    int i, j, e;
    if (f) fputs("<g id=\"cells\" shape-rendering=\"crispEdges\">\n", f);
    for (j = 0; j < m->ny; j++) {
        const unsigned char *row = m->cls + (size_t)j * (size_t)m->nx;
        double y0, y1, x0, x1, a, b;
        if (!cell_span(m->ys, m->ny, m->ylog, j, &y0, &y1)) continue;
        for (i = 0, e = 1; i < m->nx; i = e, e = i + 1) {
            double l, r, t;
            if (row[i] >= m->nclass || !cell_span(m->xs, m->nx, m->xlog, i, &x0, &x1)) continue;
            for (; e < m->nx && row[e] == row[i]; e++) {
                if (!cell_span(m->xs, m->nx, m->xlog, e, &a, &b)) break;
                x0 = fmin(x0, a);
                x1 = fmax(x1, b);
            }
            present[row[i]] = 1;
            if (!f) continue;
            l = ax_px(ax, x0);
            r = ax_px(ax, x1);
            t = ax_px(ay, y1);
            fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"%s\"/>\n",
                    l, t, r - l, ax_px(ay, y0) - t, class_colour(m, row[i]));
        }
    }
    if (f) fputs("</g>\n", f);
}

static const char *class_name(const svg_map *m, int c, char *buf)
{
    if (m->class_names && m->class_names[c]) return m->class_names[c];
    snprintf(buf, 24, "class %d", c);
    return buf;
}

/* The halo under the line, then the line: it shows on any cell colour. */
#define CURVE_HALO " stroke=\"#ffffff\" stroke-width=\"4.5\" stroke-linejoin=\"round\""
#define CURVE_SOLID " stroke=\"#000000\" stroke-width=\"2\""
#define CURVE_DASHED " stroke=\"#000000\" stroke-width=\"2\" stroke-dasharray=\"7 4\""

static int curve_drawn(const axis *ax, const axis *ay, const svg_curve *c)
{
    double px, py;
    int points = 0, i;
    for (i = 0; c->x && c->y && i < c->n; i++) points += point_px(ax, ay, c->x[i], c->y[i], &px, &py);
    return points > 1;
}

static void map_body(FILE *f, const void *arg)
{
    const svg_map *m = arg;
    axis ax = { m->xlog, 0, 0, 0, 0 }, ay = { m->ylog, 0, 0, 0, 0 };
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    int w = m->width, h = m->height, present[SVG_MAP_NCLASS] = { 0 }, row = 0;
    legend leg = { 0, 0, 0 };
    char buf[24];
    int k, i;
    cells_range(m->xs, m->nx, ax.log, &xlo, &xhi);
    cells_range(m->ys, m->ny, ay.log, &ylo, &yhi);
    for (k = 0; k < m->ncurves; k++)
        for (i = 0; m->curves[k].x && m->curves[k].y && i < m->curves[k].n; i++) {
            double ux = ax_unit(ax.log, m->curves[k].x[i]), uy = ax_unit(ay.log, m->curves[k].y[i]);
            if (isnan(ux) || isnan(uy)) continue;
            range_add(&xlo, &xhi, ux);
            range_add(&ylo, &yhi, uy);
        }
    ax_range(&ax, xlo, xhi, 0); /* no margin: the cells fill the plot */
    ax_range(&ay, ylo, yhi, 0);
    draw_cells(NULL, &ax, &ay, m, present); /* which classes show, for the legend */
    {
        int c; /* a block of its own: the curve loops' c is a curve */
        for (c = 0; c < m->nclass; c++)
            if (present[c]) legend_row(&leg, class_name(m, c, buf));
    }
    for (k = 0; k < m->ncurves; k++)
        if (curve_drawn(&ax, &ay, &m->curves[k]))
            legend_row(&leg, m->curves[k].label ? m->curves[k].label : "boundary");
    place(&w, &h, leg.width, &ax, &ay);
    begin(f, w, h, m->title);
    draw_axes(f, &ax, &ay, m->xlabel, m->ylabel);
    draw_cells(f, &ax, &ay, m, present);
    for (k = 0; k < m->ncurves; k++) {
        const svg_curve *c = &m->curves[k];
        if (!curve_drawn(&ax, &ay, c)) continue;
        fprintf(f, "<g id=\"curve-%d\">\n", k);
        polyline(f, &ax, &ay, c->x, c->y, c->n, CURVE_HALO);
        polyline(f, &ax, &ay, c->x, c->y, c->n, c->dashed ? CURVE_DASHED : CURVE_SOLID);
        fputs("</g>\n", f);
    }
    draw_frame(f, &ax, &ay);
    legend_box(f, &ax, &leg);
    {
        int c;
        for (c = 0; c < m->nclass; c++) {
            if (!present[c]) continue;
            fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"24\" height=\"12\" fill=\"%s\"/>\n",
                    ax.p1 + 20, legend_y(row) - 6, class_colour(m, c));
            legend_label(f, &ax, row++, class_name(m, c, buf));
        }
    }
    for (k = 0; k < m->ncurves; k++) {
        const svg_curve *c = &m->curves[k];
        if (!curve_drawn(&ax, &ay, c)) continue;
        fprintf(f, "<path%s d=\"M%.2f %.2fh24\"/>\n<path%s d=\"M%.2f %.2fh24\"/>\n", CURVE_HALO,
                ax.p1 + 20, legend_y(row), c->dashed ? CURVE_DASHED : CURVE_SOLID, ax.p1 + 20,
                legend_y(row));
        legend_label(f, &ax, row++, c->label ? c->label : "boundary");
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
    FILE *f;
    if (!tmp) return fail(err, errlen, path, strerror(ENOMEM));
    memcpy(tmp, path, len);
    memcpy(tmp + len, ".tmp", 5);
    errno = 0;
    f = fopen(tmp, "w");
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
    chart_job job = { c, s, ns };
    int k;
    if (err && errlen > 0) err[0] = '\0';
    if (!path || !*path) return fail(err, errlen, path, "empty file name");
    if (!c || ns < 0 || (ns > 0 && !s)) return fail(err, errlen, path, "no chart given");
    for (k = 0; k < ns; k++)
        if (s[k].n < 0 || (s[k].n > 0 && (!s[k].x || !s[k].y)))
            return fail(err, errlen, path, "a series has no data arrays");
    return write_file(path, chart_body, &job, err, errlen);
}

int svg_write_map(const char *path, const svg_map *m, char *err, size_t errlen)
{
    if (err && errlen > 0) err[0] = '\0';
    if (!path || !*path) return fail(err, errlen, path, "empty file name");
    if (!m || m->nx <= 0 || m->ny <= 0 || !m->xs || !m->ys || !m->cls)
        return fail(err, errlen, path, "no map cells given");
    if (m->nclass < 1 || m->nclass > SVG_MAP_NCLASS)
        return fail(err, errlen, path, "a map needs 1 to 8 classes");
    if (m->ncurves < 0 || (m->ncurves > 0 && !m->curves))
        return fail(err, errlen, path, "no curves given");
    return write_file(path, map_body, m, err, errlen);
}

/* O(n^2), which is nothing for the few hundred runs of a benchmark. */
void svg_pareto(const double *cost, const double *error, int n, unsigned char *on_front)
{
    int i, k;
    for (i = 0; i < n; i++) {
        on_front[i] = isfinite(cost[i]) && isfinite(error[i]);
        for (k = 0; k < n && on_front[i]; k++)
            if (isfinite(cost[k]) && isfinite(error[k]) && cost[k] <= cost[i] &&
                error[k] <= error[i] && (cost[k] < cost[i] || error[k] < error[i]))
                on_front[i] = 0;
    }
}
