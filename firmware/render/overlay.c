/* overlay.c: the help overlay, its lines in the font on dark glass in the
 * middle of the display. */
#include "draw.h"
#include "../font.h"

/* A line of text at (x, y), each font pixel k x k (k is 1 or 2), clipped:
 * only the glyph rows inside the clip are looked at. */
static void text(const target *t, int x, int y, int k, const char *str, rgb565 colour)
{
    int ks = k - 1, row, y0 = maxi(y, t->y0), y1 = mini(y + FONT_H * k, t->y1);
    for (row = y0; row < y1; row++) {
        const char *c;
        int cx;
        rgb565 *p = at(t, t->x0, row);
        for (c = str, cx = x; *c && cx < t->x1; c++, cx += (FONT_W + 1) * k) {
            unsigned bits = font_row(*c, (row - y) >> ks);
            int col;
            if (!bits || cx + FONT_W * k <= t->x0) continue;
            for (col = 0; col < FONT_W * k; col++)
                if ((bits >> (FONT_W - 1 - (col >> ks))) & 1u && cx + col >= t->x0 && cx + col < t->x1)
                    p[cx + col - t->x0] = colour;
        }
    }
}

/* Dark glass at three quarters: a quarter of what is under it (two pixels
 * a word, each channel shifted down two bits with its neighbours' bits
 * masked off) plus three quarters of the glass colour. */
static void darken(rgb565 *p, int n, rgb565 glass)
{
    uint32_t g = ((uint32_t)glass >> 2 & 0x39E7u) * 3u;
    uint32_t gg = g | g << 16;
    pixel_pair *w;
    if (n <= 0) return;
    if ((uintptr_t)p & 2u) { *p = (rgb565)((*p >> 2 & 0x39E7u) + g); p++; n--; }
    for (w = (pixel_pair *)(void *)p; n >= 2; n -= 2, w++) *w = (*w >> 2 & 0x39E739E7u) + gg;
    if (n) { p = (rgb565 *)(void *)w; *p = (rgb565)((*p >> 2 & 0x39E7u) + g); }
}

void overlay_layout(frame *f, const char *const *lines, int n)
{
    int longest = 0, i;
    f->lines = lines;
    f->nlines = n;
    f->k = f->height >= 480 ? 2 : 1;
    f->lh = (FONT_H + 3) * f->k;
    for (i = 0; i < n; i++) {
        int len = 0;
        while (lines[i][len]) len++;
        if (len > longest) longest = len;
    }
    f->bw = longest * (FONT_W + 1) * f->k + 8 * f->k;
    f->bh = n * f->lh + 6 * f->k;
    /* Lines closer together where they would not fit (a board's panel). */
    if (f->bh > f->height) {
        f->lh = (FONT_H + 1) * f->k;
        f->bh = n * f->lh + 6 * f->k;
    }
    f->bx0 = (f->width - f->bw) / 2;
    f->by0 = (f->height - f->bh) / 2;
}

Q16_NOINLINE void draw_overlay(const frame *f, const target *t)
{
    int y, i, x0 = clampi(f->bx0, t->x0, t->x1), x1 = clampi(f->bx0 + f->bw, t->x0, t->x1);
    for (y = clampi(f->by0, t->y0, t->y1); y < clampi(f->by0 + f->bh, t->y0, t->y1); y++)
        darken(at(t, x0, y), x1 - x0, HELP_GLASS);
    for (i = 0; i < f->nlines; i++)
        text(t, f->bx0 + 4 * f->k, f->by0 + 4 * f->k + i * f->lh, f->k, f->lines[i],
             i == 0 ? HELP_TITLE : HELP_TEXT);
}
