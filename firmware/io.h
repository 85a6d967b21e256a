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

/* What a key may do beside pressing a button: the platform's loop
 * (pause, a single step) and the settings back to the defaults, which the
 * core never sees as buttons. X(NAME, does), as the help says it. */
#define LOOP_TABLE(X)                                                          \
    X(PAUSE, "pause, go on") X(STEP, "one step") X(DEFAULTS, "default settings")

/* The key map: every key of a keyboard (the terminal, host/term.c, and
 * the browser, hal/web: both expand this table, the page through the
 * module's exports), a row a key: what it does, a button (BUTTON, NAME of
 * BUTTON_TABLE), the loop (LOOP, NAME of LOOP_TABLE) or a setting a step
 * down or up (LESS or MORE, NAME of SETTING_TABLE); the key's name as the
 * browser's KeyboardEvent.key has it; and as the help shows it, short so
 * that a line of the help fits 128 pixels ("" for one the help leaves
 * out: a capital that does what its small letter does). The help names a
 * thing's keys in the order of their rows. K(kind, NAME, key, shown). */
#define KEY_TABLE(K)                                                           \
    K(BUTTON, HELP, "h", "h") K(BUTTON, HELP, "H", "") K(BUTTON, HELP, "?", "?")  \
    K(BUTTON, HELP, "F1", "F1")                                               \
    K(BUTTON, RESTART, "r", "r") K(BUTTON, RESTART, "R", "")                  \
    K(BUTTON, RESTART, "Backspace", "Backspace")                              \
    K(BUTTON, NEXT, "n", "n") K(BUTTON, NEXT, "N", "") K(BUTTON, NEXT, "Enter", "Enter") \
    K(BUTTON, IMPULSE, " ", "Space")                                          \
    K(BUTTON, SCREENSHOT, "p", "p") K(BUTTON, SCREENSHOT, "P", "")            \
    K(BUTTON, QUIT, "q", "q") K(BUTTON, QUIT, "Q", "") K(BUTTON, QUIT, "Escape", "Esc") \
    K(BUTTON, SCALE_UP, "ArrowUp", "Up") K(BUTTON, SCALE_DOWN, "ArrowDown", "Down") \
    K(LOOP, PAUSE, "s", "s") K(LOOP, PAUSE, "S", "") K(LOOP, STEP, ".", ".")  \
    K(LESS, PASSES, "i", "i") K(MORE, PASSES, "I", "I")                       \
    K(LESS, SUBSTEPS, "u", "u") K(MORE, SUBSTEPS, "U", "U")                   \
    K(LESS, GRAVITY, "g", "g") K(MORE, GRAVITY, "G", "G")                     \
    K(LESS, DAMPING, "d", "d") K(MORE, DAMPING, "D", "D")                     \
    K(LESS, SPRINGS, "k", "k") K(MORE, SPRINGS, "K", "K")                     \
    K(LOOP, DEFAULTS, "0", "0")

/* The five-key gamepad's (the Stellaris board, hal/stellaris/toy.c): the
 * button, the key (SELECT_HOLD: select held for a second) and the help's
 * name of it. P(NAME, key, shown). */
#define PAD_TABLE(P)                                                           \
    P(HELP, SELECT_HOLD, "select 1s") P(RESTART, LEFT, "left")                \
    P(NEXT, RIGHT, "right") P(IMPULSE, SELECT, "select")                      \
    P(SCALE_UP, UP, "up") P(SCALE_DOWN, DOWN, "down")

/* Which keys the help names: the keyboard's, the gamepad's, or instead the
 * script words (KEYS_WORDS). */
typedef enum { KEYS_KEYBOARD, KEYS_GAMEPAD, KEYS_WORDS } keys_id;

#define BUTTON_INDEX(name, word, does) BUTTON_INDEX_##name,
enum { BUTTON_TABLE(BUTTON_INDEX) BUTTON_COUNT };
#undef BUTTON_INDEX
/* Buttons held down now, as a bitmask: BTN_HELP ... BTN_SCALE_DOWN. */
#define BUTTON_BIT(name, word, does) BTN_##name = 1u << BUTTON_INDEX_##name,
enum { BUTTON_TABLE(BUTTON_BIT) };
#undef BUTTON_BIT

/* The solver's settings a platform may change while the toy runs (the
 * page's controls, the terminal's keys), one table for every place that
 * names them: the word the page and the help use, the decimals of its unit
 * (0: a count; 4: ten-thousandths, as config.h writes SC(0, 2000) for
 * 0.2), what the core takes, lo to hi in that unit (anything else it
 * refuses), and a key's step. The defaults are the firmware's, config.h.
 * X(NAME, word, decimals, lo, hi, step). */
#define SETTING_TABLE(X)                                                       \
    X(PASSES, "passes", 0, 1, 32, 1)                                          \
    X(SUBSTEPS, "substeps", 0, 1, 8, 1)                                       \
    X(GRAVITY, "gravity", 4, 0, 10000, 500)                                   \
    X(DAMPING, "damping", 4, 9000, 10000, 50)                                 \
    X(SPRINGS, "springs", 4, 100, 10000, 500)

#define SETTING_INDEX(name, word, decimals, lo, hi, step) SETTING_##name,
enum { SETTING_TABLE(SETTING_INDEX) SETTING_COUNT };
#undef SETTING_INDEX

#define LOOP_INDEX(name, does) LOOP_##name,
enum { LOOP_TABLE(LOOP_INDEX) LOOP_COUNT };
#undef LOOP_INDEX

/* A row of KEY_TABLE, as the platforms expand it:
 *     static const key_row keys[] = { KEY_TABLE(KEY_ROW) };
 * index is the button's, the loop action's or the setting's. */
typedef enum { KEY_BUTTON, KEY_LOOP, KEY_LESS, KEY_MORE } key_kind;
typedef struct {
    uint8_t kind, index;
    const char *key, *shown;
} key_row;
#define KEY_INDEX_BUTTON(name) BUTTON_INDEX_##name
#define KEY_INDEX_LOOP(name) LOOP_##name
#define KEY_INDEX_LESS(name) SETTING_##name
#define KEY_INDEX_MORE(name) SETTING_##name
#define KEY_ROW(kind, name, key, shown) { KEY_##kind, KEY_INDEX_##kind(name), key, shown },
#define KEY_ROW_COUNT(kind, name, key, shown) +1
#define KEY_ROWS (0 KEY_TABLE(KEY_ROW_COUNT))

/* The original's six sounds, in rising priority (a frame reports its
 * loudest), with the names the host shows. X(NAME, label). */
#define SOUND_TABLE(X)                                                         \
    X(NONE, "-") X(THUMP, "Thump") X(BOING, "Boing") X(UMPH, "Umph")           \
    X(HOP, "Hop") X(OK, "Ok") X(OW, "Ow")

#define SOUND_ID(name, label) SOUND_##name,
typedef enum { SOUND_TABLE(SOUND_ID) SOUND_COUNT } sound_id;
#undef SOUND_ID

#endif
