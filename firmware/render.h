/* render.h: draws the world into the display's band buffer, only where the
 * picture changed, scaled from 1024 x 768 world units to the display. */
#ifndef BS_RENDER_H
#define BS_RENDER_H

#include "world.h"
#include "io.h"

/* A rectangle of display pixels; word-aligned, so that a copy is two
 * words (the M0 copies a struct of halfwords with a call to memcpy). */
typedef struct { int16_t x, y, w, h; } __attribute__((aligned(4))) render_area;

/* A frame's shapes at most: the largest scene's (pool.h); a world with
 * more draws the first so many. */
#define RENDER_SHAPES POOL_SHAPES

/* What a frame flushes: where each shape that moved was and is, the boxes
 * joined into at most RENDER_AREAS areas, two of them wherever the join
 * adds at most RENDER_AREA_COST pixels (what an area of its own costs in
 * pixels' worth: every shape it touches set up again in each of its bands,
 * and the panel's window command; of the pixels a join adds, the
 * narrowing below leaves out many), else cut so that none overlap. A
 * whole frame is the shapes' boxes joined the same way, then the rest of
 * the display cut around them into areas that hold no shape. */
#define RENDER_AREAS 16
#define RENDER_AREA_COST 1024

/* An area is drawn this many rows at a time, each time only across the
 * columns that the shapes that moved reach in those rows (and that many
 * rows cut into as many bands as they need at that width). */
#ifndef RENDER_SPAN_ROWS
#define RENDER_SPAN_ROWS 16
#endif

/* The ground's edge is kept at most at this many knots across. */
#define RENDER_KNOTS 130

/* Whether the balls kept are drawn once into a store (2.4 KB of RAM) and
 * copied, or worked out wherever they are drawn: the same picture, the
 * store far cheaper to draw from. A port short of RAM sets it to 0. */
#ifndef RENDER_SPRITE_STORE
#define RENDER_SPRITE_STORE 1
#endif
/* Balls drawn once and kept, to be copied wherever a ball of the radius
 * and material is (see render.c): a small one of either material and a
 * big one, at most this many pixels a side, their pixels in one store. */
#define RENDER_SPRITE_SMALL 16
#define RENDER_SPRITE_BIG 24
#define RENDER_SPRITES 3
#define RENDER_SPRITE_ROWS (2 * RENDER_SPRITE_SMALL + RENDER_SPRITE_BIG)
#define RENDER_SPRITE_PX (2 * RENDER_SPRITE_SMALL * RENDER_SPRITE_SMALL + RENDER_SPRITE_BIG * RENDER_SPRITE_BIG)
typedef struct {
    int32_t r;                     /* radius (1/16 pixel); < 0: none kept */
    uint8_t mat, half, side;       /* material; the centre pixel (half, half); pixels a row */
    uint8_t row0;                  /* its first row in the store */
    uint16_t px0;                  /* and its first pixel */
} render_sprite;

/* What the renderer remembers of the frame it drew last, to draw the next
 * one where it differs and nowhere else. */
typedef struct {
    int16_t width, height;          /* of the display; 0: draw everything */
    int32_t knot[RENDER_KNOTS];     /* the ground's edge for that size (SUB) */
    int32_t knot_lo, knot_hi;       /* its highest and lowest point */
    uint8_t npoints, nbodies, help; /* of the world, and the overlay shown */
    int32_t sx[POOL_POINTS], sy[POOL_POINTS], sr[POOL_POINTS]; /* each ball on screen */
    render_area box[RENDER_SHAPES]; /* the pixels each shape covered */
    uint8_t nshapes;
    render_area overlay;            /* and the overlay */
    render_area area[RENDER_AREAS]; /* what the last draw flushed, in order */
    uint8_t nareas;
    uint32_t pixels;                /* pixels the last draw flushed */
#if RENDER_SPRITE_STORE
    render_sprite sprite[RENDER_SPRITES]; /* the balls it keeps (whatever the frame) */
    /* each sprite row's first pixel drawn, first opaque, last opaque,
     * last drawn; each pixel's colour where opaque, else its cover */
    int8_t sprite_row[RENDER_SPRITE_ROWS][4];
    rgb565 sprite_px[RENDER_SPRITE_PX];
#endif
} render_memory;

/* Sets m up, keeping nothing: its first call. */
void render_init(render_memory *m);

/* Makes the next frame draw everything (a new scene, a new display). The
 * balls kept stay: they depend on their radius and material alone. */
void render_forget(render_memory *m);

/* The world position (units, y up) that pixel (px, py) of d shows: the
 * drawing's fit-and-centre transform backwards. */
vec2 render_world_at(const display *d, int px, int py);

/* Draws on d what changed since the frame m remembers (everything after
 * render_forget, or on a display of another size), in rectangles that
 * each fill at most the band handed to d->flush, and remembers this one.
 * With nlines > 0 the help overlay lists the lines. A frame drawn so over
 * the last one is the same picture as one drawn whole. */
void render_frame(const sim_world *w, const display *d, const char *const *lines, int nlines,
                  render_memory *m);

#endif
