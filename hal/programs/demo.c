/* demo.c: the firmware's main loop on every QEMU board: the demo script
 * (compiled in from tests/demo.script), frame CRCs, the final hash, the
 * sound's CRC and the measured stack peak, all printed through semihosting. */
#include "../board.h"
#include "../../firmware/crc32.h"
#include "../hal.h"
#include "demo_script.h"   /* generated from tests/demo.script: demo[] */
#include "../../firmware/game.h"

#ifndef DEMO_CRC_EVERY
#define DEMO_CRC_EVERY 180
#endif
/* The display: 320 x 240 on the 32-bit boards; a port with less RAM
 * names a smaller one (and the host is given the same). */
#ifndef DISPLAY_W
#define DISPLAY_W 320
#define DISPLAY_H 240
#endif
#ifndef BAND_LINES
#define BAND_LINES 8
#endif

static game g;
static rgb565 band[DISPLAY_W * BAND_LINES];
static uint32_t frame_crc;
/* A frame's sound, as a board would hand it to its PWM or DAC. */
static int16_t samples[SOUND_FRAME];

static void flush(int x, int y, int w, int h)
{
    frame_crc = crc32_add_area(frame_crc, x, y, w, h, band);
}

display hal_display(void)
{
    display d = { DISPLAY_W, DISPLAY_H, BAND_LINES, band, flush };
    return d;
}

/* The host's default seed, so that the host's run with no --seed is this one. */
#define DEMO_SEED 1

int main(void)
{
    uint32_t f;
    int next = 0;
    uint32_t sound_crc = crc32_begin();
    game_init(&g, DEMO_SEED, SCENE_chain2);
    /* The frame limit is the watchdog: the loop ends whatever the script. */
    for (f = 1; f <= DEMO_FRAMES; f++) {
        display d;
        game_events ev;
        uint32_t buttons = 0;
        while (next < DEMO_EVENTS && demo[next].frame == f) buttons |= demo[next++].buttons;
        ev = game_step(&g, buttons);
        game_sound(&g, samples);
        sound_crc = crc32_add_pixels(sound_crc, (const uint16_t *)samples, SOUND_FRAME);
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
    board_write("\nsound ");
    board_put_hex(crc32_end(sound_crc));
    board_write("\nstack ");
    board_put_dec(board_stack_peak());
    board_write("\n");
    board_exit(0);
    return 0;
}
