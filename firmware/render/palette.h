/* palette.h: every colour the toy draws, in one place: the balls, the
 * sticks, the springs, the sky and hills, and the help overlay. */
#ifndef BS_RENDER_PALETTE_H
#define BS_RENDER_PALETTE_H

#include "../io.h"

/* 8-bit channels to RGB565: rgb for values worked out as the frame is
 * drawn, RGB for constants (in tables). */
static inline rgb565 rgb(int r, int g, int b)
{
    return (rgb565)((((unsigned)r >> 3) << 11) | (((unsigned)g >> 2) << 5) | ((unsigned)b >> 3));
}
#define RGB(r, g, b) ((rgb565)((((unsigned)(r) >> 3) << 11) | (((unsigned)(g) >> 2) << 5) | ((unsigned)(b) >> 3)))

/* ---- balls */

/* The outline round a ball of steel and one of wood. */
#define OUTLINE_STEEL RGB(40, 44, 52)
#define OUTLINE_WOOD RGB(96, 58, 28)
/* What the shading darkens to just inside the outline. */
#define RIM_SHADOW RGB(60, 40, 20)
/* The shading by i = t / 4 of 0..63, t the distance from the highlight in
 * 256ths of the ball's (from the middle of its range, 4 i + 2): steel
 * lighter towards the highlight, bluish; wood in two shades, for the end
 * grain's rings. */
#define SHADE_V(i) (250 - (INT32_C(4) * (i) + 2) * 190 / 256)
#define SHADE_K(i) (256 - (INT32_C(4) * (i) + 2) * 110 / 256)
#define STEEL_SHADE(i) RGB(SHADE_V(i), SHADE_V(i), SHADE_V(i) + 12 > 255 ? 255 : SHADE_V(i) + 12)
#define WOOD_SHADE(i) RGB(222 * SHADE_K(i) / 256, 160 * SHADE_K(i) / 256, 92 * SHADE_K(i) / 256)
#define WOOD_RING_SHADE(i) RGB(204 * SHADE_K(i) / 256, 142 * SHADE_K(i) / 256, 83 * SHADE_K(i) / 256)

/* ---- sticks: wood in two stripes of grain (0, 1), each with its darker
 * side line (edge 1) */
#define STICK_WOOD(grain, edge) RGB(214 - (grain) * 22 - (edge) * 60, 150 - (grain) * 18 - (edge) * 60, \
                                    84 - (grain) * 10 - (edge) * 30)

/* ---- springs: the wire at its full width, and lighter as it thins (thin
 * of span), to (96, 98, 110) at the thinnest */
static inline rgb565 coil_shade(int thin, int span)
{
    return rgb(34 + 62 * thin / span, 34 + 64 * thin / span, 38 + 72 * thin / span);
}

/* ---- background, t of 0..255 down each gradient */

/* the sky, from (80, 150, 225) at the top to (190, 230, 250) at the
 * ground's mean height */
static inline rgb565 sky_shade(uint32_t t)
{
    return rgb((int)(80 + t * 110 / 256), (int)(150 + t * 80 / 256), (int)(225 + t * 25 / 256));
}

/* the hills, from (120, 190, 40) at their highest to (60, 130, 20) at the
 * world's bottom */
static inline rgb565 ground_shade(uint32_t t)
{
    return rgb((int)(120 - t * 60 / 256), (int)(190 - t * 60 / 256), (int)(40 - t * 20 / 256));
}

/* ---- the help overlay: dark glass, a title, the lines */
#define HELP_GLASS RGB(16, 20, 40)
#define HELP_TITLE RGB(255, 220, 120)
#define HELP_TEXT RGB(235, 235, 235)

#endif
