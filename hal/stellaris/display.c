/* display.c: the flush for the SSD0323: each rectangle the core draws
 * becomes grey levels (firmware/gray4.h, the same conversion as the host's
 * --gray4), packed two pixels a byte, and only the bytes that changed are
 * sent.
 *
 * A copy of what the panel shows (4 KB: 64 rows of 64 bytes) is kept: it
 * gives the other half of a byte when a rectangle starts or ends on an odd
 * column (the panel takes whole bytes), and it makes the comparison exact,
 * so a rectangle whose bytes all match sends nothing, and otherwise the
 * rows and byte columns from its first to its last change go out through
 * one window. */
#include "display.h"
#include "ssd0323.h"
#include "../../firmware/gray4.h"

#define ROW_BYTES (SSD0323_W / 2)

static rgb565 band[SSD0323_W * DISPLAY_BAND_LINES];
static uint8_t shown[SSD0323_H][ROW_BYTES];
static int whole = 1;

void display_invalidate(void) { whole = 1; }

/* The level of pixel px of row y of the rectangle at x (w wide), or the
 * level the panel shows there if px is outside it. */
static unsigned level_at(const rgb565 *row, int x, int w, int px, int y)
{
    if (px < x || px >= x + w) return px & 1 ? shown[y][px / 2] & 15u : (unsigned)shown[y][px / 2] >> 4;
    return gray4_level(row[px - x], px, y);
}

/* Rows of the rectangle, at most DISPLAY_BAND_LINES of them, from band_rows. */
static void flush_rows(const rgb565 *band_rows, int x, int y, int w, int h)
{
    uint8_t packed[DISPLAY_BAND_LINES][ROW_BYTES];
    int bx, row, b0 = x / 2, b1 = (x + w - 1) / 2, bx0 = ROW_BYTES, bx1 = -1, y_first = -1, y_last = -1;
    for (row = 0; row < h; row++) {
        const rgb565 *src = &band_rows[row * w];
        for (bx = b0; bx <= b1; bx++) {
            uint8_t b = (uint8_t)(level_at(src, x, w, 2 * bx, y + row) << 4 | level_at(src, x, w, 2 * bx + 1, y + row));
            packed[row][bx] = b;
            if (whole || b != shown[y + row][bx]) {
                if (bx < bx0) bx0 = bx;
                if (bx > bx1) bx1 = bx;
                if (y_first < 0) y_first = row;
                y_last = row;
            }
        }
    }
    if (y_first >= 0) {
        ssd0323_window(2 * bx0, 2 * bx1 + 1, y + y_first, y + y_last);
        for (row = y_first; row <= y_last; row++) {
            ssd0323_data(&packed[row][bx0], (size_t)(bx1 - bx0 + 1));
            for (bx = bx0; bx <= bx1; bx++) shown[y + row][bx] = packed[row][bx];
        }
    }
}

/* A rectangle narrower than the panel comes in more rows than the band's
 * lines: they are packed and sent that many at a time. */
static void flush(int x, int y, int w, int h, const rgb565 *px)
{
    int r;
    (void)px; /* the one band */
    for (r = 0; r < h; r += DISPLAY_BAND_LINES)
        flush_rows(&band[r * w], x, y + r, w, h - r < DISPLAY_BAND_LINES ? h - r : DISPLAY_BAND_LINES);
    /* The whole panel went out (the first frame draws it all, in order). */
    if (whole && x == 0 && w == SSD0323_W && y + h >= SSD0323_H) whole = 0;
}

display display_info(void)
{
    display d = { SSD0323_W, SSD0323_H, DISPLAY_BAND_LINES, band, 0, flush, 0 };
    return d;
}
