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
 * row after row, w to a row, at the start of the band (h <= band_lines). A
 * panel with its own frame memory gets only the pixels that changed. The
 * core is handed this and calls nothing by name, so its objects link
 * against no platform symbol at all. */
typedef struct {
    int width, height, band_lines;
    rgb565 *band;
    void (*flush)(int x, int y, int w, int h);
} display;

/* A pointer (a mouse, a touch screen) as a platform reports it each frame:
 * where it is in display pixels, and whether it is pressed. A platform
 * without one reports none. */
typedef struct {
    int x, y;
    uint8_t down;
} pointer;

/* The logical buttons, one table for every place that names them: the bit
 * (in this order), the word scripts use, and the help line. X(NAME, word,
 * help). */
#define BUTTON_TABLE(X)                                                        \
    X(HELP, "help", "HELP        show or hide this")                          \
    X(RESTART, "restart", "RESTART     restart this body")                    \
    X(NEXT, "next", "NEXT        next body type")                             \
    X(IMPULSE, "impulse", "IMPULSE     random impulse")                       \
    X(SCREENSHOT, "screenshot", "SCREENSHOT  save a picture")                 \
    X(QUIT, "quit", "QUIT        leave the toy")                              \
    X(SCALE_UP, "scale_up", "SCALE UP    bigger (to 1)")                      \
    X(SCALE_DOWN, "scale_down", "SCALE DOWN  smaller (to 16/25)")

#define BUTTON_INDEX(name, word, help) BUTTON_INDEX_##name,
enum { BUTTON_TABLE(BUTTON_INDEX) BUTTON_COUNT };
#undef BUTTON_INDEX
/* Buttons held down now, as a bitmask: BTN_HELP ... BTN_SCALE_DOWN. */
#define BUTTON_BIT(name, word, help) BTN_##name = 1u << BUTTON_INDEX_##name,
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
