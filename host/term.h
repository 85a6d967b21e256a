/* term.h - PC host terminal front end: raw keyboard input mapped to logical buttons,
 * and an RGB565 framebuffer drawn in ANSI colour half blocks, the help's text, a status line. */
#ifndef BS_TERM_H
#define BS_TERM_H

#include <stdint.h>

/* Keys map to what the key map of firmware/io.h says (BTN_* and the rest). */
#include "../firmware/io.h"

/* Enters raw mode (no echo, non-canonical, non-blocking reads), the alternate
 * screen, hides the cursor, and installs handlers so that SIGINT, SIGTERM, SIGHUP,
 * SIGQUIT, SIGPIPE and the faults restore the terminal, then take the signal
 * as the handlers before term_open would have (so the program's own removal
 * of its temporaries runs, and the exit status is the signal's); atexit and
 * a sanitizer's end restore it too. Returns 0, or -1 with a message in err if stdin/stdout is
 * not a terminal (err may be NULL). Calling it while already open is a no-op. */
int term_open(char *err, unsigned long errlen);

/* Restores everything term_open changed. Idempotent and safe to call from a
 * signal handler (only write(), tcsetattr(), sigaction(), sigprocmask()). */
void term_close(void);

/* Current terminal size in character cells; falls back to 80x24. */
void term_size(int *cols, int *rows);

/* What the terminal was given since the last read, by the key map (io.h
 * KEY_TABLE): the logical buttons pressed, the loop's keys and the
 * settings' (each setting's steps up less its steps down), and the
 * mouse's last report (the left button: pressed, dragged or released), in
 * 0-based character cells. */
typedef struct {
    uint32_t buttons;
    int mouse;           /* a mouse report came */
    int col, row;        /* where */
    int down;            /* the left button is held */
    int released;        /* (while decoding: a release came) */
    int pause, step;     /* the loop's own keys, s and '.': times pressed */
    int defaults;        /* the settings back to the defaults: times pressed */
    int setting[SETTING_COUNT]; /* steps up less steps down, each setting */
} term_input;

/* Reads all pending input without blocking (nothing if the terminal is not
 * open). */
term_input term_read_input(void);
/* The decoding term_read_input does, on bytes given: keys and SGR mouse
 * reports; a sequence cut off at the end waits for the next call's bytes. */
term_input term_parse(const unsigned char *b, int n);

/* Draws a w x h RGB565 image (row-major, top row first) centred in the rows
 * above the last, two pixel rows per text row, sending only the cells that
 * changed since the last call, with the text of term_set_text over it,
 * then a one-row status line on the last row (when it changed) (truncated
 * to the terminal width; status may be NULL). The caller sizes the image to
 * fit: w <= cols, h <= 2*(rows-1); anything outside is clipped. Colours are
 * 24-bit if the terminal says it has them, else xterm's 256. */
void term_draw(const rgb565 *image, int w, int h, const char *status);
/* Text shown in a box centred over the picture from the next term_draw on
 * (the help), until called again; n = 0 takes it away. Lines are copied
 * (up to 24 of 79 characters). */
void term_set_text(const char *const *lines, int n);
/* The cell (0-based) where the last term_draw put the picture's top-left,
 * to map a mouse cell to a picture pixel. */
void term_origin(int *col, int *row);
/* 1 if COLORTERM and TERM (either may be NULL) say the terminal takes
 * 24-bit colour (COLORTERM truecolor or 24bit, or a TERM ending -direct). */
int term_truecolor(const char *colorterm, const char *term);
/* The xterm 256-colour palette index nearest to an RGB565 colour, by a
 * perceptual distance (OKLab); and the index for the colour at pixel (x, y)
 * of a picture, dithered by that place between the nearest and the colour
 * on its other side (ordered, the same every frame). */
int term_xterm256(uint16_t c);
int term_xterm256_at(uint16_t c, int x, int y);
/* Bytes term_draw has written so far (the live view reports its rate). */
long long term_bytes_written(void);

/* Largest w x h with aspect aw:ah such that w <= cols, h <= 2*(rows-1) and h
 * is even. Yields 0x0 if nothing fits or the aspect is not positive. */
void term_fit(int cols, int rows, int aw, int ah, int *w, int *h);

#endif
