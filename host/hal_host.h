/* hal_host.h: the PC's side of hal/hal.h, plus what only the host needs: a
 * whole frame assembled from the bands, and the inputs the loop feeds in. */
#ifndef BS_HAL_HOST_H
#define BS_HAL_HOST_H

#include <stddef.h>
#include <stdint.h>
#include "../hal/hal.h"

/* Size the display (and its frame). Returns 0 if it was that size already,
 * 1 if its frame is new (to be drawn whole: game_redraw), -1 if out of
 * memory. */
int host_display_size(int w, int h);
/* Lines per band (8 unless set); the frame must not depend on it. */
int host_band_lines(int lines);
const rgb565 *host_frame(void);
/* What the core flushed since host_flushed_reset(): the CRC-32 the boards
 * print for a frame (crc32_add_area over each flush, in order), and the
 * pixel count. */
void host_flushed_reset(void);
uint32_t host_flushed_crc(void);
uint32_t host_flushed_pixels(void);
int host_frame_width(void);

/* Live runs pace frames at 60 Hz; headless ones do not wait. */
void host_set_paced(int paced);
/* Where hal_screenshot() writes screenshot-NNN.png (never overwriting). */
void host_set_screenshot_dir(const char *dir);
/* With gray4 set, every PNG is the 16-grey picture a board's panel shows
 * (firmware/gray4.h); host_write_png writes the frame as a PNG either way. */
void host_set_gray4(int on);
int host_write_png(const char *path, char *err, size_t errlen);
/* The last screenshot's result line. */
const char *host_last_screenshot(void);
/* 0 if the last hal_screenshot() wrote its file. */
int host_screenshot_failed(void);
/* Records a screenshot that failed before hal_screenshot() could run. */
void host_screenshot_error(const char *why);
/* The live view's status line: info (body, scale, speed, sound), then the
 * last screenshot's result if show_shot, else the key hints. A failed
 * screenshot goes first, so a narrow terminal still shows why. */
void host_status_line(char *buf, size_t len, const char *info, int show_shot);

#endif
