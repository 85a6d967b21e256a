/* demo.c: the firmware's main loop on every QEMU board: the demo script
 * (compiled in from tests/demo.script), frame CRCs, the final hash, the
 * sound's CRC and the measured stack peak, all printed through semihosting. */
#include "../board.h"
#include "../../firmware/crc32.h"
#include "../hal.h"
#include "display_size.h"
#include "demo_script.h"   /* generated from tests/demo.script: demo[] */
#include "../../firmware/game.h"

#ifndef DEMO_CRC_EVERY
#define DEMO_CRC_EVERY 180
#endif

static game g;
static rgb565 bands[BANDS][DISPLAY_W * BAND_LINES];
static uint32_t frame_crc;
/* A frame's sound, as a board would hand it to its PWM or DAC. */
static int16_t samples[SOUND_FRAME];

/* The flush as a DMA transfer would take it: the rectangle is only noted
 * (at most one a band), and sent, here folded into the frame's CRC, when
 * the core asks for its band back, or at the end of the frame; so a band
 * the core drew into while its transfer was pending would show in the CRC. */
static struct { int x, y, w, h; const rgb565 *px; } sending[2];
static int nsending;

static void send_first(void)
{
    frame_crc = crc32_add_area(frame_crc, sending[0].x, sending[0].y, sending[0].w, sending[0].h, sending[0].px);
    sending[0] = sending[1];
    nsending--;
}

static void flush(int x, int y, int w, int h, const rgb565 *px)
{
    if (nsending == 2) send_first(); /* the core never has three going */
    sending[nsending].x = x;
    sending[nsending].y = y;
    sending[nsending].w = w;
    sending[nsending].h = h;
    sending[nsending].px = px;
    nsending++;
}

/* The transfers go in order: the band's is done when every one before it is. */
static int band_busy(const rgb565 *px)
{
    int i;
    for (i = 0; i < nsending; i++)
        if (sending[i].px == px) {
            send_first();
            return 1;
        }
    return 0;
}

display hal_display(void)
{
    display d = { DISPLAY_W, DISPLAY_H, BAND_LINES, bands[0], BANDS > 1 ? bands[BANDS - 1] : 0, flush, band_busy };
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
            while (nsending > 0) send_first();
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
