/* ssd0323.h: the SSD0323 OLED controller (128 x 64, 16 greys, two pixels a
 * byte) over SPI: power-up, an address window, pixel data. */
#ifndef BS_SSD0323_H
#define BS_SSD0323_H

#include <stddef.h>
#include <stdint.h>

#define SSD0323_W 128
#define SSD0323_H 64

void ssd0323_init(void);
/* The rectangle columns x0..x1, rows y0..y1 (inclusive) that the next data
 * bytes fill, row by row. Columns go in pairs (a byte is two pixels, the
 * left one in the high nibble): x0 is rounded down to even, x1 up to odd. */
void ssd0323_window(int x0, int x1, int y0, int y1);
/* Packed pixel bytes for the window set last. */
void ssd0323_data(const uint8_t *p, size_t n);

#endif
