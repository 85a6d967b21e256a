/* gray4.h: an RGB565 pixel to one of 16 grey levels, as a 4-bit panel shows
 * it; the one conversion both the boards and the host's --gray4 use. */
#ifndef BS_GRAY4_H
#define BS_GRAY4_H

#include <stdint.h>

/* Luminance with the Rec. 601 weights (77 + 150 + 29 = 256) over the
 * channels widened to 8 bits by bit replication, so white is 255 and black
 * 0; then 16 levels by ordered dithering on a 4 x 4 Bayer matrix indexed by
 * the pixel's absolute display position. Rounding alone would band the sky
 * into a few flat stripes; the matrix spreads each step over a fixed
 * pattern that stays put while the bodies move, and the mean level of a
 * 4 x 4 block is the luminance's true 15/255 share. Level L is shown as
 * grey 17 L in 8 bits. */
static inline unsigned gray4_level(uint16_t pixel, int x, int y)
{
    static const uint8_t bayer[4][4] = {
        { 0, 8, 2, 10 }, { 12, 4, 14, 6 }, { 3, 11, 1, 9 }, { 15, 7, 13, 5 },
    };
    unsigned r5 = (unsigned)pixel >> 11, g6 = ((unsigned)pixel >> 5) & 63u, b5 = (unsigned)pixel & 31u;
    unsigned r = (r5 << 3) | (r5 >> 2), g = (g6 << 2) | (g6 >> 4), b = (b5 << 3) | (b5 >> 2);
    unsigned lum = (77u * r + 150u * g + 29u * b) >> 8;               /* 0..255 */
    unsigned threshold = 16u * bayer[(unsigned)y & 3u][(unsigned)x & 3u] + 8u; /* 8..248 */
    return (lum * 15u + threshold) / 255u;                              /* 0..15 */
}

#endif
