/* hal.h: what a platform provides to its main loop, in the core's own types
 * (firmware/io.h). The core includes nothing of it; main loops call it. */
#ifndef BS_HAL_H
#define BS_HAL_H

#include "../firmware/io.h"

/* The platform's display: its size, its band buffer and its flush. */
display hal_display(void);
/* Paces the loop to 60 Hz (returns at once where nothing waits). */
void hal_wait_frame(void);
/* Saves the last whole frame drawn (only where there is somewhere to). */
void hal_screenshot(void);

#endif
