/* hal_host.c: hal/hal.h on a PC. The rectangles the core flushes are copied
 * into a whole frame, which the terminal view and the PNG writer read. */
#define _POSIX_C_SOURCE 200809L
#include "hal_host.h"
#include "png.h"
#include "../firmware/crc32.h"
#include "../firmware/gray4.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

static rgb565 *frame, *band;
/* The frame's CRC covers each flush row by row, so the host's --crc-at and
 * the boards fold the same rectangles whatever their bands' rows. */
static int fw, fh, band_lines = 8;
static uint32_t flushed_crc, flushed_pixels;
static int paced;
static const char *shot_dir = ".";
static char shot_msg[4800];
static int shot_failed;
static int gray4;

int host_display_size(int w, int h)
{
    rgb565 *f, *b;
    if (w == fw && h == fh && frame) return 0;
    f = malloc((size_t)w * (size_t)h * sizeof *f);
    b = malloc((size_t)w * (size_t)band_lines * sizeof *b);
    if (!f || !b) {
        free(f);
        free(b);
        return -1;
    }
    free(frame);
    free(band);
    frame = f;
    band = b;
    fw = w;
    fh = h;
    return 1;
}

int host_band_lines(int lines)
{
    int w = fw, h = fh;
    band_lines = lines;
    fw = fh = 0; /* force the buffers to be made again */
    return w ? host_display_size(w, h) : 0; /* 1: a new frame */
}

const rgb565 *host_frame(void) { return frame; }
int host_frame_width(void) { return fw; }

static void flush(int x, int y, int w, int h, const rgb565 *px)
{
    int row;
    for (row = 0; row < h; row++)
        memcpy(frame + (size_t)(y + row) * (size_t)fw + (size_t)x, px + (size_t)row * (size_t)w,
               (size_t)w * sizeof *px);
    flushed_crc = crc32_add_area(flushed_crc, x, y, w, h, px);
    flushed_pixels += (uint32_t)w * (uint32_t)h;
}

void host_flushed_reset(void)
{
    flushed_crc = crc32_begin();
    flushed_pixels = 0;
}
uint32_t host_flushed_crc(void) { return crc32_end(flushed_crc); }
uint32_t host_flushed_pixels(void) { return flushed_pixels; }

display hal_display(void)
{
    display d = { fw, fh, band_lines, band, 0, flush, 0 };
    return d;
}

void host_set_paced(int p) { paced = p; }

void hal_wait_frame(void)
{
    static struct timespec next;
    struct timespec now;
    if (!paced) return;
    clock_gettime(CLOCK_MONOTONIC, &now);
    if (next.tv_sec == 0 || now.tv_sec > next.tv_sec + 1) next = now; /* start, or fell behind */
    next.tv_nsec += 1000000000L / 60;
    if (next.tv_nsec >= 1000000000L) {
        next.tv_nsec -= 1000000000L;
        next.tv_sec++;
    }
    /* A resize signal cuts the sleep short: sleep again to the same deadline. */
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, NULL) == EINTR) {}
}

void host_set_screenshot_dir(const char *dir) { shot_dir = dir; }
void host_set_gray4(int on) { gray4 = on; }

int host_write_png(const char *path, char *err, size_t errlen)
{
    uint8_t *grey;
    int x, y, rc;
    if (!gray4) return png_write(path, frame, fw, fh, err, errlen);
    grey = malloc((size_t)fw * (size_t)fh);
    if (!grey) {
        snprintf(err, errlen, "cannot write %s: out of memory", path);
        return -1;
    }
    for (y = 0; y < fh; y++)
        for (x = 0; x < fw; x++)
            grey[(size_t)y * (size_t)fw + (size_t)x] =
                (uint8_t)(17u * gray4_level(frame[(size_t)y * (size_t)fw + (size_t)x], x, y));
    rc = png_write_grey(path, grey, fw, fh, err, errlen);
    free(grey);
    return rc;
}
const char *host_last_screenshot(void) { return shot_msg; }
int host_screenshot_failed(void) { return shot_failed; }

void host_screenshot_error(const char *why)
{
    snprintf(shot_msg, sizeof shot_msg, "%s", why);
    shot_failed = 1;
}

void hal_screenshot(void)
{
    char path[4096], err[600];
    struct stat st;
    int n;
    /* Any failure to stat ends the search: a free name, or a directory
     * that cannot be used, which png_write then names with its reason. */
    for (n = 1; n < 1000; n++) {
        snprintf(path, sizeof path, "%s/screenshot-%03d.png", shot_dir, n);
        if (stat(path, &st) != 0) break;
    }
    shot_failed = 1;
    if (n == 1000) {
        snprintf(shot_msg, sizeof shot_msg, "no free name screenshot-001..999.png in %s", shot_dir);
    } else if (host_write_png(path, err, sizeof err) < 0) {
        snprintf(shot_msg, sizeof shot_msg, "%s", err);
    } else {
        snprintf(shot_msg, sizeof shot_msg, "saved %s", path);
        shot_failed = 0;
    }
}

void host_status_line(char *buf, size_t len, const char *info, int show_shot)
{
    if (show_shot && shot_failed)
        snprintf(buf, len, "%s  %s", shot_msg, info);
    else
        snprintf(buf, len, "%s  %s", info, show_shot ? shot_msg : "h: help  s: pause  q: quit");
}

