/* font.h: a 5x7 bitmap font covering printable ASCII, for on-screen text.
 * Freestanding: table lookup only, no libc. */
#ifndef BS_FONT_H
#define BS_FONT_H

#include <stdint.h>

#define FONT_W 5 /* glyph cell width in pixels, without spacing */
#define FONT_H 7 /* glyph height in pixels */

/* Row `row` (0 = top) of the glyph for character c, 5 bits: bit 4 is the
 * leftmost pixel. Characters outside 32..126 draw as '?'. Lower-case letters
 * have their own glyphs. Rows outside 0..FONT_H-1 are blank (0). */
uint8_t font_row(char c, int row);

#endif
