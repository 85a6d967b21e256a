/* bench.c: the benchmark on the QEMU boards without a panel (bench.h):
 * drawn on a 320 x 240 display whose flush only counts the pixels, as a
 * panel would be sent them. */
#include "bench.h"
#include "../board.h"
#include "../hal.h"

#define DISPLAY_W 320
#define DISPLAY_H 240
#define BAND_LINES 2

static rgb565 bands[2][DISPLAY_W * BAND_LINES];

static void flush(int x, int y, int w, int h, const rgb565 *px)
{
    (void)x;
    (void)y;
    (void)px;
    bench_flushed += (uint32_t)w * (uint32_t)h;
}

display hal_display(void)
{
    display d = { DISPLAY_W, DISPLAY_H, BAND_LINES, bands[0], bands[1], flush, 0 };
    return d;
}

int main(void)
{
    display d = hal_display();
    bench_game(&d);
    board_exit(0);
    return 0;
}
