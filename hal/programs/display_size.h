/* display_size.h: the display the board programs (demo.c, bench.c) draw
 * on, unless the port's flags name another: 320 x 240 on the 32-bit
 * boards (a port with less RAM names a smaller one, and the host is given
 * the same), in two bands of two rows, one drawn while the other is sent.
 * A port whose panel is fed by the processor (no DMA: nothing to overlap)
 * names one band of the same bytes, BANDS 1 and twice the rows. */
#ifndef BS_DISPLAY_SIZE_H
#define BS_DISPLAY_SIZE_H

#ifndef DISPLAY_W
#define DISPLAY_W 320
#define DISPLAY_H 240
#endif
#ifndef BAND_LINES
#define BAND_LINES 2
#endif
#ifndef BANDS
#define BANDS 2
#endif

#endif
