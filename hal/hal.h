/* hal.h: the one boundary between the portable core and a platform. A board
 * (or the PC) implements these; the core includes nothing else of it. */
#ifndef BS_HAL_H
#define BS_HAL_H

#include <stdint.h>

/* Logical buttons, as a bitmask of those held down now. */
enum {
    HAL_BTN_HELP = 1u << 0,
    HAL_BTN_RESTART = 1u << 1,
    HAL_BTN_NEXT = 1u << 2,
    HAL_BTN_IMPULSE = 1u << 3,
    HAL_BTN_SCREENSHOT = 1u << 4,
    HAL_BTN_QUIT = 1u << 5,
    HAL_BTN_SCALE_UP = 1u << 6,
    HAL_BTN_SCALE_DOWN = 1u << 7
};

/* Sound events (seed: the original's six sounds). */
typedef enum {
    HAL_SOUND_NONE, HAL_SOUND_THUMP, HAL_SOUND_BOING, HAL_SOUND_UMPH,
    HAL_SOUND_HOP, HAL_SOUND_OK, HAL_SOUND_OW
} hal_sound_id;

/* RGB565: 5 bits red (high), 6 green, 5 blue. */
typedef uint16_t hal_pixel;

/* The display as the core sees it: its size, a caller-owned band buffer of
 * band_lines full-width rows (so no platform needs a whole frame in RAM),
 * and the flush that takes a drawn band: `lines` rows for display rows
 * y0 .. y0 + lines - 1. The core is handed this and calls nothing by name,
 * so its objects link against no platform symbol at all. */
typedef struct {
    int width, height, band_lines;
    hal_pixel *band;
    void (*flush)(int y0, int lines);
} hal_display_info;

hal_display_info hal_display(void);

uint32_t hal_buttons(void);        /* logical buttons held now */
uint32_t hal_seed(void);           /* seed for the core's PRNG */
void hal_wait_frame(void);         /* pace to 60 Hz (or return at once) */
void hal_sound(hal_sound_id s);    /* optional: may do nothing */
void hal_screenshot(void);         /* optional: save the last whole frame */
void hal_log(const char *msg);     /* optional: one line of text */

#endif
