/* io.h: what the core takes in and hands out, and so what every platform
 * speaks: the display it draws on, the logical buttons, the sound events. */
#ifndef BS_IO_H
#define BS_IO_H

#include <stdint.h>

/* RGB565: 5 bits red (high), 6 green, 5 blue. */
typedef uint16_t rgb565;

/* The display as the core draws on it: its size, a caller-owned band buffer
 * of band_lines full-width rows (so no platform needs a whole frame in
 * RAM), and the flush that takes a drawn rectangle: w x h pixels at (x, y),
 * row after row, w to a row, at px, the start of a band (w * h <= width *
 * band_lines: a rectangle narrower than the display comes in more rows
 * at a time). A panel with its own frame memory gets only the pixels that
 * changed.
 *
 * band2, when not 0, is a second band of the same size, and flush may then
 * return before the band's pixels are sent (a DMA transfer reads them):
 * the core draws the next rectangle into the other band meanwhile, and
 * before it draws into a band again it asks band_busy whether a transfer
 * still reads it, and waits while one does. Without band_busy every band
 * is free once flush returns. The rectangles come in the same order
 * whatever the bands. The core is handed this and calls nothing by name,
 * so its objects link against no platform symbol at all. */
typedef struct {
    int width, height, band_lines;
    rgb565 *band, *band2;
    void (*flush)(int x, int y, int w, int h, const rgb565 *px);
    int (*band_busy)(const rgb565 *px);
} display;

/* A pointer (a mouse, a touch screen) as a platform reports it each frame:
 * where it is in display pixels, and whether it is pressed. A platform
 * without one reports none. */
typedef struct {
    int x, y;
    uint8_t down;
} pointer;

/* The logical buttons, one table for every place that names them: the bit
 * (in this order), the word scripts use, and what it does, as the help
 * says it beside the key. X(NAME, word, does). */
#define BUTTON_TABLE(X)                                                        \
    X(HELP, "help", "this help")                                              \
    X(RESTART, "restart", "restart")                                          \
    X(NEXT, "next", "next body")                                              \
    X(IMPULSE, "impulse", "impulse")                                          \
    X(SCREENSHOT, "screenshot", "screenshot")                                 \
    X(QUIT, "quit", "quit")                                                   \
    X(SCALE_UP, "scale_up", "bigger")                                         \
    X(SCALE_DOWN, "scale_down", "smaller")

/* The keys that press each button, as the help names them, on each kind of
 * platform: a keyboard (the terminal, host/term.c, and the browser,
 * hal/web/hal.js) and a five-key gamepad (the Stellaris board,
 * hal/stellaris/toy.c); "" where it has none. Short, so that a line of
 * the help fits 128 pixels. K(NAME, keyboard, gamepad). */
#define KEY_TABLE(K)                                                           \
    K(HELP, "h ? F1", "select 1s")                                            \
    K(RESTART, "r Backspace", "left")                                         \
    K(NEXT, "n Enter", "right")                                               \
    K(IMPULSE, "Space", "select")                                             \
    K(SCREENSHOT, "p", "")                                                    \
    K(QUIT, "q Esc", "")                                                      \
    K(SCALE_UP, "Up", "up")                                                   \
    K(SCALE_DOWN, "Down", "down")
/* Which column of KEY_TABLE the help shows; KEYS_WORDS: the script words. */
typedef enum { KEYS_KEYBOARD, KEYS_GAMEPAD, KEYS_WORDS } keys_id;

#define BUTTON_INDEX(name, word, does) BUTTON_INDEX_##name,
enum { BUTTON_TABLE(BUTTON_INDEX) BUTTON_COUNT };
#undef BUTTON_INDEX
/* Buttons held down now, as a bitmask: BTN_HELP ... BTN_SCALE_DOWN. */
#define BUTTON_BIT(name, word, does) BTN_##name = 1u << BUTTON_INDEX_##name,
enum { BUTTON_TABLE(BUTTON_BIT) };
#undef BUTTON_BIT

/* The original's six sounds, in rising priority (a frame reports its
 * loudest), with the names the host shows. X(NAME, label). */
#define SOUND_TABLE(X)                                                         \
    X(NONE, "-") X(THUMP, "Thump") X(BOING, "Boing") X(UMPH, "Umph")           \
    X(HOP, "Hop") X(OK, "Ok") X(OW, "Ow")

#define SOUND_ID(name, label) SOUND_##name,
typedef enum { SOUND_TABLE(SOUND_ID) SOUND_COUNT } sound_id;
#undef SOUND_ID

#endif
