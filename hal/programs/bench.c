/* bench.c: the benchmark on the QEMU boards without a panel (bench.h):
 * drawn on a display (320 x 240, or the port's smaller one) whose flush
 * only counts the pixels, as a panel would be sent them. */
#include "bench.h"
#include "../board.h"
#include "../hal.h"
#include "display_size.h"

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
