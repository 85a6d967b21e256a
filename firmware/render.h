/* render.h: draws the world into the HAL's band buffer, band by band, scaled
 * from 1024 x 768 world units to whatever size the display reports. */
#ifndef BS_RENDER_H
#define BS_RENDER_H

#include "world.h"
#include "io.h"

/* Draws one frame on d, band by band; with nlines > 0 the help overlay
 * lists the lines. */
void render_frame(const sim_world *w, const display *d, const char *const *lines, int nlines);

#endif
