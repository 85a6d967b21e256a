/* background.h: the sky and the hills drawn into a band (the gradients
 * and the ground's edge from background.c): static inline, for the band
 * loop (render.c) runs it on every row of every band. */
#ifndef BS_RENDER_BACKGROUND_H
#define BS_RENDER_BACKGROUND_H

#include "draw.h"

static Q16_NOINLINE rgb565 sky_colour(const frame *f, int y)
{
    uint32_t t = ((uint32_t)clampi(y * SUB + SUB_HALF - f->sky0, 0, f->sky_span) * f->sky_inv) >> 16;
    return sky_shade(t);
}

static Q16_NOINLINE rgb565 ground_colour(const frame *f, int y)
{
    uint32_t t = ((uint32_t)clampi(y * SUB + SUB_HALF - f->ground0, 0, f->ground_span) * f->ground_inv) >> 16;
    return ground_shade(t);
}

/* One row where the hills' edge may cross it: the knots' segments whose
 * edge lies wholly below or above the row join into runs of one colour;
 * the segments it crosses are worked out pixel by pixel, antialiased. */
static inline void hills_row(const frame *f, const target *t, int y)
{
    rgb565 sky = sky_colour(f, y), grass = ground_colour(f, y), *row = at(t, t->x0, y);
    int32_t top = y * SUB, bottom = top + SUB;
    unsigned per = (unsigned)f->shift - 4; /* a segment is 2^per columns */
    int x = t->x0, run = x, kind = -1, k;
    for (k = x >> per; x < t->x1; k++) {
        int end = mini((k + 1) << per, t->x1), c;
        int32_t ya = f->knot[k], yb = f->knot[k + 1];
        c = mini(ya, yb) >= bottom ? 0 : maxi(ya, yb) <= top ? 1 : 2;
        if (c != kind && kind >= 0) fill(row + (run - t->x0), x - run, kind ? grass : sky);
        if (c == 2) {
            /* the edge at a column's centre, e = ya + floor(n / 2^shift),
             * n stepping by a column's share of yb - ya: below the row
             * (sky) where n >= below, above it (grass) where n < above */
            unsigned sh = (unsigned)f->shift;
            int32_t n = (yb - ya) * (x * SUB + SUB_HALF - (k << sh)), dn = (yb - ya) * SUB;
            int32_t below = (bottom - ya) * (INT32_C(1) << sh), above = (top - ya + 1) * (INT32_C(1) << sh);
            rgb565 *p = row + (x - t->x0), *pe = row + (end - t->x0);
            for (; p != pe; p++, n += dn)
                *p = n >= below ? sky : n < above ? grass : mix(sky, grass, (bottom - ya - asr(n, sh)) * COVER_PER_SUB);
            kind = -1;
        } else if (c != kind) {
            run = x;
            kind = c;
        }
        x = end;
    }
    if (kind >= 0) fill(row + (run - t->x0), x - run, kind ? grass : sky);
}

/* Sky brighter towards the horizon, and green hills darker towards the
 * bottom: one colour a row, in runs; where the clip is the buffer's whole
 * width, the rows of one colour (the gradient's steps are rows apart) in
 * one run. */
static inline void draw_background(const frame *f, const target *t)
{
    int y, n, w = t->x1 - t->x0, whole = w == t->stride;
    for (y = t->y0; y < t->y1; y += n) {
        rgb565 c;
        n = 1;
        if (y >= f->hill0 && y <= f->hill1) {
            hills_row(f, t, y);
            continue;
        }
        c = y < f->hill0 ? sky_colour(f, y) : ground_colour(f, y);
        if (whole)
            while (y + n < t->y1 && (y + n < f->hill0 ? y < f->hill0 && sky_colour(f, y + n) == c
                                                      : y + n > f->hill1 && ground_colour(f, y + n) == c))
                n++;
        fill(at(t, t->x0, y), n * w, c);
    }
}

#endif
