/* demo.c: the firmware's main loop on every QEMU board: the demo script
 * (compiled in from tests/demo.script), frame CRCs, the final hash and the
 * measured stack peak, all printed through semihosting. */
#include "board.h"
#include "../crc32.h"
#include "../hal.h"
#include "demo_script.h"   /* generated from tests/demo.script: demo[] */
#include "../../firmware/game.h"

#ifndef DEMO_CRC_EVERY
#define DEMO_CRC_EVERY 180
#endif
#define DISPLAY_W 320
#define DISPLAY_H 240
#define BAND_LINES 8

static game g;
static hal_pixel band[DISPLAY_W * BAND_LINES];
static uint32_t frame_crc;
static uint32_t held;      /* demo buttons for this frame */

static void flush(int y0, int lines)
{
    (void)y0; /* bands come in order, top to bottom */
    frame_crc = crc32_add_pixels(frame_crc, band, (uint32_t)lines * DISPLAY_W);
}

hal_display_info hal_display(void)
{
    hal_display_info d = { DISPLAY_W, DISPLAY_H, BAND_LINES, band, flush };
    return d;
}

uint32_t hal_buttons(void) { return held; }
uint32_t hal_seed(void) { return 1; }   /* the host's default seed */
void hal_wait_frame(void) {}            /* no pacing: run as fast as it can */
void hal_sound(hal_sound_id s) { (void)s; }
void hal_screenshot(void) {}
void hal_log(const char *msg) { board_write(msg); board_write("\n"); }

/* The stack is painted at reset (startup code); the deepest word that lost
 * the paint marks the peak. */
#define STACK_PAINT 0x5AC4C0DEu
static uint32_t stack_peak(void)
{
    /* Bottom and top are distinct objects to C, which leaves comparing
     * their addresses undefined; as integers they are plain addresses. */
    uint32_t n = (uint32_t)(((uintptr_t)board_stack_top - (uintptr_t)board_stack_bottom) / 4u), i = 0;
    while (i < n && board_stack_bottom[i] == STACK_PAINT) i++;
    return (n - i) * 4u;
}

int main(void)
{
    uint32_t f;
    int next = 0;
    game_init(&g, hal_seed(), SCENE_chain2);
    /* The frame limit is the watchdog: the loop ends whatever the script. */
    for (f = 1; f <= DEMO_FRAMES; f++) {
        hal_display_info d;
        game_events ev;
        held = 0;
        while (next < DEMO_EVENTS && demo[next].frame == f) held |= demo[next++].buttons;
        ev = game_step(&g, hal_buttons());
        if (f == 1 || f % DEMO_CRC_EVERY == 0) {
            d = hal_display();
            frame_crc = crc32_begin();
            game_draw(&g, &d);
            board_write("crc ");
            board_put_dec(f);
            board_write(" ");
            board_put_hex(crc32_end(frame_crc));
            board_write("\n");
        }
        if (ev.quit) break;
    }
    board_write("hash ");
    board_put_hex(game_hash(&g));
    board_write("\nstack ");
    board_put_dec(stack_peak());
    board_write("\n");
    board_exit(0);
    return 0;
}
