/* display.h: the toy's display on the Stellaris board: the core's bands
 * rectangles turned into 16 greys and sent to the SSD0323 where they changed. */
#ifndef BS_DISPLAY_H
#define BS_DISPLAY_H

#include "../hal.h"

#define DISPLAY_BAND_LINES 8

/* The display as firmware/io.h describes it: 128 x 64, bands of 8 lines. */
display display_info(void);
/* Makes the next frame go out whole (at power-up the panel's memory holds
 * anything). */
void display_invalidate(void);

#endif
