/* toy.c: the toy on the Stellaris LM3S6965 board: the five keys play it,
 * the OLED shows it at 60 Hz, and every press is logged for the host.
 *
 * Keys: as the key map's gamepad has them (firmware/io.h PAD_TABLE: the
 * arrows, select, and select held for a second, 60 frames, for the help as
 * well). A board does not quit or save screenshots.
 *
 * Each press is written over semihosting as "button F NAME", with NAME as
 * in the host's scripts and F the number of the frame whose game_step
 * first saw the button held: frames count game_step calls from 1 at boot,
 * as the host's headless loop numbers them, so the host's `--script
 * "F:NAME,..."` replays the run exactly and `--screenshot-at F` is the
 * picture on the panel after frame F.
 *
 * What the port relies on, as QEMU 7.2 models the board (lm3s6965evb):
 * - 256 KB of flash at 0, 64 KB of SRAM at 0x20000000 (link.ld).
 * - The OLED is an SSD0323 on SSI0, a PL022 at 0x40008000, written with
 *   8-bit frames in SPI mode 3; the receive FIFO must be read as it fills
 *   or the port stalls after 16 bytes (pl022.c).
 * - GPIO PC7 is the OLED's data (high) or command (low) line; PD0 high
 *   selects the OLED rather than the SD card on the same port (and reads
 *   high from reset).
 * - The controller needs no set-up in QEMU; a column window (0x15, in
 *   bytes of two pixels) and a row window (0x75) take the data bytes
 *   that follow row by row, the left pixel in a byte's high nibble; of
 *   the remap bits only vertical increment has an effect (ssd0323.c).
 * - The keys are PE0..PE3 (up, down, left, right) and PF1 (select),
 *   0 when pressed, and every line reads 0 until its key has been
 *   pressed and released once (gamepad.c, keys_to_buttons below).
 * - SysTick counts a 12.5 MHz core clock in real time (virtual time
 *   under -icount).
 * - Semihosting (BKPT 0xAB) writes to QEMU's standard error. */
#include "display.h"
#include "gamepad.h"
#include "lm3s6965.h"
#include "ssd0323.h"
#include "../board.h"
#include "../hal.h"
#include "../../firmware/game.h"

#define HELP_HOLD_FRAMES 60

/* SysTick counts the 12.5 MHz core clock down from 2^24 - 1, free, with
 * no interrupt; frames are due every 208333 counts (1/60 s) after the one
 * before, so a frame that runs late, or a wrap QEMU reports late on a
 * loaded host, is made up by the next ones instead of being lost. */
#define CORE_HZ 12500000u
#define FRAME_TICKS (CORE_HZ / 60u)
#define CATCH_UP_FRAMES 4   /* further behind than this, start afresh */

/* Between frames the core sleeps (WFI) rather than spin, woken by timer 0
 * of the general-purpose timers, periodic at 60 Hz: its interrupt is
 * enabled in the NVIC while PRIMASK stays set, so it pends, which ends a
 * WFI, and is never taken (the vector table has no entry for it). Under
 * QEMU a sleeping core leaves the host's CPU to others. */

static game g;

/* The frame being drawn and the last frame wholly on the panel: equal
 * between frames; and the SysTick counts gone by since pacing began (the
 * board's own clock, 12.5 MHz, wrapping at 2^32). The board test reads
 * them through QEMU's monitor to know which frame a screen dump shows, and
 * to count frames against the board's time rather than the host's. */
volatile struct { uint32_t drawing, shown, ticks; } board_frame;

display hal_display(void) { return display_info(); }
/* The host's default seed, so that the host replays a run of the board. */
#define BOARD_SEED 1

static uint32_t last_count, ahead; /* counts since the last frame was due */

void hal_wait_frame(void)
{
    for (;;) {
        uint32_t now = SYST_CVR, gone = (last_count - now) & 0xFFFFFFu;
        ahead += gone;
        board_frame.ticks += gone;
        last_count = now;
        if (ahead >= FRAME_TICKS) break;
        /* A tick pending since the check ends the WFI at once. */
        __asm__ volatile("wfi" ::: "memory");
        GPTM_ICR = 1u;                        /* the time-out */
        NVIC_ICPR0 = 1u << IRQ_TIMER0A;       /* and its pending state */
    }
    ahead -= FRAME_TICKS;
    if (ahead > CATCH_UP_FRAMES * FRAME_TICKS) ahead = 0;
}

static void pacing_start(void)
{
    __asm__ volatile("cpsid i" ::: "memory"); /* no interrupt is ever taken */
    RCGC1 |= RCGC1_TIMER0;
    GPTM_CTL = 0;
    GPTM_CFG = 0;                             /* one 32-bit timer */
    GPTM_TAMR = 2u;                           /* periodic */
    GPTM_TAILR = FRAME_TICKS - 1u;
    GPTM_IMR = 1u;                            /* time-out raises the line */
    NVIC_ISER0 = 1u << IRQ_TIMER0A;
    SYST_RVR = 0xFFFFFFu;
    SYST_CVR = 0;
    SYST_CSR = 5u; /* enable, core clock, no interrupt */
    last_count = SYST_CVR;
    GPTM_CTL = 1u;
}

/* Keys to buttons. The lines read pressed from reset until a key's first
 * release, so a key counts only once it has been seen up. No debounce
 * filter: the keys are sampled once a frame, 16.7 ms apart, longer than a
 * contact bounces (a few ms), so a bounce can delay a press by a frame but
 * not make two. */
/* The key map's gamepad (firmware/io.h PAD_TABLE) names the keys; select
 * held for HELP_HOLD_FRAMES is a key of its own, down for the one frame it
 * gets there (one press). */
#define KEY_SELECT_HOLD (KEY_ALL + 1u)

static uint32_t keys_to_buttons(uint32_t raw)
{
    static uint32_t seen_up, select_held;
    uint32_t keys, b = 0;
    seen_up |= ~raw & KEY_ALL;
    keys = raw & seen_up;
    if (keys & KEY_SELECT) {
        if (++select_held == HELP_HOLD_FRAMES) keys |= KEY_SELECT_HOLD;
    } else {
        select_held = 0;
    }
#define PAD_BUTTON(name, key, shown) if (keys & KEY_##key) b |= BTN_##name;
    PAD_TABLE(PAD_BUTTON)
#undef PAD_BUTTON
    return b;
}

/* The script names of the BTN_* bits, lowest bit first (the core's table). */
#define BUTTON_WORD(name, word, help) word,
static const char *const button_names[BUTTON_COUNT] = { BUTTON_TABLE(BUTTON_WORD) };
#undef BUTTON_WORD

static void log_presses(uint32_t frame, uint32_t pressed)
{
    int i;
    for (i = 0; i < BUTTON_COUNT; i++) {
        if (!(pressed & (1u << i))) continue;
        board_write("button ");
        board_put_dec(frame);
        board_write(" ");
        board_write(button_names[i]);
        board_write("\n");
    }
}

int main(void)
{
    uint32_t frame = 0, held = 0;
    display d;
    ssd0323_init();
    gamepad_init();
    display_invalidate();
    game_init(&g, BOARD_SEED, SCENE_chain2);
    game_help_style(&g, KEYS_GAMEPAD, 1);
    d = hal_display();
    board_write("stellaris: 128x64 OLED, 60 Hz\n");
    pacing_start();
    for (;;) {
        uint32_t buttons;
        frame++;
        buttons = keys_to_buttons(gamepad_read());
        log_presses(frame, buttons & ~held);
        held = buttons;
        (void)game_step(&g, buttons); /* sounds: none on this board */
        board_frame.drawing = frame;
        game_draw(&g, &d);
        board_frame.shown = frame;
        hal_wait_frame();
    }
}

/* Nothing to do before .data and .bss are set up: no FPU, and the core
 * clock QEMU gives the part at reset is the one SysTick is paced by. */
void board_early_init(void) {}
