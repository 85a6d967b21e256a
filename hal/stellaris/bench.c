/* bench.c: the Stellaris board's benchmark under QEMU's -icount: the one
 * every board runs (hal/programs/bench.h), drawn on the OLED, and then the
 * board's own costs: instructions per physics frame and per drawn frame
 * (128 x 64, grey conversion and SPI included), SPI bytes per frame, and
 * the stack peak. */
#include "display.h"
#include "ssd0323.h"
#include "pl022.h"
#include "../board.h"
#include "../programs/bench.h"
#include "../../firmware/game.h"

static game g;

static uint32_t since(uint32_t t0) { return (board_ticks() - t0) & board_tick_mask; }

/* The OLED's flush, counting what it is handed for bench_game. */
static void (*oled_flush)(int x, int y, int w, int h, const rgb565 *px);
static void counted_flush(int x, int y, int w, int h, const rgb565 *px)
{
    bench_flushed += (uint32_t)w * (uint32_t)h;
    oled_flush(x, y, w, h, px);
}

/* Runs frames first..last of the game as it stands, with an impulse at
 * frame `hit` (0: none), and prints the mean step, the mean draw and the
 * SPI bytes per frame over them. */
static void measure(const char *what, display *d, uint32_t frames, uint32_t hit)
{
    uint64_t step = 0, draw = 0;
    uint32_t f, bytes0 = pl022_bytes, most = 0;
    for (f = 1; f <= frames; f++) {
        uint32_t t0, b0 = pl022_bytes;
        t0 = board_ticks();
        game_step(&g, f == hit ? BTN_IMPULSE : 0);
        step += since(t0);
        t0 = board_ticks();
        game_draw(&g, d);
        draw += since(t0);
        if (pl022_bytes - b0 > most) most = pl022_bytes - b0;
    }
    board_write(what);
    board_write(": step ");
    board_put_dec(bench_instructions(step, frames));
    board_write(" draw ");
    board_put_dec(bench_instructions(draw, frames));
    board_write(" spi-bytes ");
    board_put_dec((pl022_bytes - bytes0) / frames);
    board_write(" most ");
    board_put_dec(most);
    board_write("\n");
}

int main(void)
{
    display d = display_info(), counted = d;
    uint32_t t0;
    ssd0323_init();
    oled_flush = d.flush;
    counted.flush = counted_flush;
    display_invalidate();
    bench_game(&counted);

    /* Chain2 from the start, then at rest (it is still by frame 600). */
    game_init(&g, 1, SCENE_chain2);
    display_invalidate();
    measure("chain2 frames 1-600", &d, 600, 0);
    measure("chain2 at rest", &d, 120, 0);
    /* Every frame drawn and sent whole, for comparison. */
    {
        uint32_t f, b0 = pl022_bytes;
        uint64_t draw = 0;
        for (f = 0; f < 60; f++) {
            display_invalidate();
            game_redraw(&g);
            t0 = board_ticks();
            game_draw(&g, &d);
            draw += since(t0);
        }
        board_write("whole screen: draw ");
        board_put_dec(bench_instructions(draw, 60));
        board_write(" spi-bytes ");
        board_put_dec((pl022_bytes - b0) / 60);
        board_write("\n");
    }
    /* Woody: standing after 300 frames, then knocked over at frame 301 and
     * back on his feet by frame 450 (as the host's pictures show). */
    game_init(&g, 1, SCENE_ragdoll);
    display_invalidate();
    measure("ragdoll frames 1-300", &d, 300, 0);
    measure("ragdoll knocked over and getting up, frames 301-450", &d, 150, 1);
    measure("ragdoll standing, frames 451-750", &d, 300, 0);

    board_write("stack ");
    board_put_dec(board_stack_peak());
    board_write("\n");
    board_exit(0);
    return 0;
}

void board_early_init(void) {}
