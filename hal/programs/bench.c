/* bench.c: the benchmark on the QEMU boards without a panel (bench.h):
 * drawn on a display (320 x 240, or the port's smaller one) whose flush
 * only counts the pixels, as a panel would be sent them. */
#include "bench.h"
#include "../board.h"
#include "../hal.h"

/* The display: 320 x 240 on the 32-bit boards; a port with less RAM
 * names a smaller one. */
#ifndef DISPLAY_W
#define DISPLAY_W 320
#define DISPLAY_H 240
#endif
#ifndef BAND_LINES
#define BAND_LINES 2
#endif
/* Bands as the port's demo has them (demo.c). */
#ifndef BANDS
#define BANDS 2
#endif

static rgb565 bands[BANDS][DISPLAY_W * BAND_LINES];

static void flush(int x, int y, int w, int h, const rgb565 *px)
{
    (void)x;
    (void)y;
    (void)px;
    bench_flushed += (uint32_t)w * (uint32_t)h;
}

display hal_display(void)
{
    display d = { DISPLAY_W, DISPLAY_H, BAND_LINES, bands[0], BANDS > 1 ? bands[BANDS - 1] : 0, flush, 0 };
    return d;
}

int main(void)
{
    display d = hal_display();
#ifdef PROFILE_SCENE
    profile_scene(&d);
#else
    bench_game(&d);
#endif
    board_exit(0);
    return 0;
}
