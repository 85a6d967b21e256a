/* oled_ppm.c: a QEMU screen dump of the Stellaris board's OLED (a P6 PPM
 * of 512 x 256, every panel pixel a 4 x 4 block of grey 17 L) to a PNG.
 * Usage: oled_ppm DUMP.ppm OUT.png [--full]
 * Without --full the PNG is the panel itself, 128 x 64, one pixel a panel
 * pixel: the same bytes the host writes for `--size 128x64 --gray4` when
 * the pictures agree. With --full it keeps the dump's size, for docs/.
 * A dump that is not such a picture is named with the first place it
 * breaks the pattern, exit status 2, and no PNG. */
#include "../host/png.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PANEL_W 128
#define PANEL_H 64
#define BLOCK 4
#define DUMP_W (PANEL_W * BLOCK)
#define DUMP_H (PANEL_H * BLOCK)

static int fail(const char *path, const char *why)
{
    fprintf(stderr, "oled_ppm: %s: %s\n", path, why);
    return 2;
}

/* A header number: decimal digits after white space. */
static int header_number(FILE *f, int *v)
{
    int c, n = 0, digits = 0;
    while ((c = getc(f)) == ' ' || c == '\n' || c == '\t' || c == '\r') {}
    for (; c >= '0' && c <= '9' && n < 100000; c = getc(f), digits++) n = n * 10 + (c - '0');
    *v = n;
    return digits > 0 && (c == ' ' || c == '\n' || c == '\t' || c == '\r') ? 0 : -1;
}

int main(int argc, char **argv)
{
    static uint8_t rgb[DUMP_H][DUMP_W][3], full[DUMP_H * DUMP_W], panel[PANEL_H * PANEL_W];
    char msg[200], err[600];
    int w, h, maxval, x, y, full_size;
    FILE *f;
    if (argc < 3 || argc > 4 || (argc == 4 && strcmp(argv[3], "--full") != 0)) {
        fprintf(stderr, "usage: oled_ppm DUMP.ppm OUT.png [--full]\n");
        return 2;
    }
    full_size = argc == 4;
    f = fopen(argv[1], "rb");
    if (!f) return fail(argv[1], "cannot open");
    if (getc(f) != 'P' || getc(f) != '6' || header_number(f, &w) < 0 || header_number(f, &h) < 0 ||
        header_number(f, &maxval) < 0) {
        fclose(f);
        return fail(argv[1], "not a binary PPM (P6) header");
    }
    if (w != DUMP_W || h != DUMP_H || maxval != 255) {
        fclose(f);
        snprintf(msg, sizeof msg, "is %dx%d with maxval %d, expected %dx%d with 255", w, h, maxval, DUMP_W,
                 DUMP_H);
        return fail(argv[1], msg);
    }
    if (fread(rgb, 1, sizeof rgb, f) != sizeof rgb) {
        fclose(f);
        return fail(argv[1], "ends before its pixels do");
    }
    fclose(f);
    for (y = 0; y < DUMP_H; y++)
        for (x = 0; x < DUMP_W; x++) {
            const uint8_t *p = rgb[y][x], *corner = rgb[y - y % BLOCK][x - x % BLOCK];
            if (p[0] != p[1] || p[1] != p[2] || p[0] % 17 != 0) {
                snprintf(msg, sizeof msg, "pixel (%d, %d) is %d,%d,%d, not a grey 17 L", x, y, p[0], p[1], p[2]);
                return fail(argv[1], msg);
            }
            if (p[0] != corner[0]) {
                snprintf(msg, sizeof msg, "pixel (%d, %d) differs from its 4 x 4 block's corner", x, y);
                return fail(argv[1], msg);
            }
            full[y * DUMP_W + x] = p[0];
            if (x % BLOCK == 0 && y % BLOCK == 0) panel[(y / BLOCK) * PANEL_W + x / BLOCK] = p[0];
        }
    if ((full_size ? png_write_grey(argv[2], full, DUMP_W, DUMP_H, err, sizeof err)
                   : png_write_grey(argv[2], panel, PANEL_W, PANEL_H, err, sizeof err)) < 0) {
        fprintf(stderr, "oled_ppm: %s\n", err);
        return 2;
    }
    return 0;
}
