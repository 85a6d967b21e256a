/* display.c: the band flush for the SSD0323: each RGB565 band becomes grey
 * levels (firmware/gray4.h, the same conversion as the host's --gray4),
 * packed two pixels a byte, and only the rectangle that changed is sent.
 *
 * A copy of what the panel shows (4 KB: 64 rows of 64 bytes) is kept, so
 * the comparison is exact: a band whose bytes all match sends nothing,
 * otherwise the rows and byte columns from its first to its last change go
 * out through one window. The core draws whole bands today; when it
 * flushes rectangles instead, the flush takes (x, y, w, h) and the same
 * window call sends it. */
#include "display.h"
#include "ssd0323.h"
#include "../../firmware/gray4.h"

#define ROW_BYTES (SSD0323_W / 2)

static hal_pixel band[SSD0323_W * DISPLAY_BAND_LINES];
static uint8_t shown[SSD0323_H][ROW_BYTES];
static int whole = 1;

void display_invalidate(void) { whole = 1; }

static void flush(int y0, int lines)
{
    uint8_t packed[DISPLAY_BAND_LINES][ROW_BYTES];
    int x, y, bx0 = ROW_BYTES, bx1 = -1, y_first = -1, y_last = -1;
    for (y = 0; y < lines; y++) {
        const hal_pixel *src = &band[y * SSD0323_W];
        for (x = 0; x < ROW_BYTES; x++) {
            uint8_t b = (uint8_t)(gray4_level(src[2 * x], 2 * x, y0 + y) << 4 |
                                  gray4_level(src[2 * x + 1], 2 * x + 1, y0 + y));
            packed[y][x] = b;
            if (whole || b != shown[y0 + y][x]) {
                if (x < bx0) bx0 = x;
                if (x > bx1) bx1 = x;
                if (y_first < 0) y_first = y;
                y_last = y;
            }
        }
    }
    if (y_first < 0) return;          /* nothing changed in this band */
    ssd0323_window(2 * bx0, 2 * bx1 + 1, y0 + y_first, y0 + y_last);
    for (y = y_first; y <= y_last; y++) {
        ssd0323_data(&packed[y][bx0], (size_t)(bx1 - bx0 + 1));
        for (x = bx0; x <= bx1; x++) shown[y0 + y][x] = packed[y][x];
    }
    if (y0 + lines >= SSD0323_H) whole = 0;
}

hal_display_info display_info(void)
{
    hal_display_info d = { SSD0323_W, SSD0323_H, DISPLAY_BAND_LINES, band, flush };
    return d;
}
