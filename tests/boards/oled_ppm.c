/* oled_ppm.c: a QEMU screen dump of the Stellaris board's OLED (a P6 PPM
 * of 512 x 256, every panel pixel a 4 x 4 block of grey 17 L) to a PNG.
 * Usage: oled_ppm DUMP.ppm OUT.png [--full]
 *        oled_ppm --diff BOARD.png HOST.png
 * Without --full the PNG is the panel itself, 128 x 64, one pixel a panel
 * pixel: the same bytes the host writes for `--size 128x64 --gray4` when
 * the pictures agree. With --full it keeps the dump's size, for docs/.
 * A dump that is not such a picture is named with the first place it
 * breaks the pattern, exit status 2, and no PNG.
 * --diff says where two grey PNGs of this project's writer differ (the
 * board test's message when their bytes do): exit 0 if no pixel does, 1
 * if some do, 2 if a file cannot be read as such a PNG. It decodes only
 * what host/png.c writes: 8-bit RGB, deflate in stored or fixed-Huffman
 * blocks. */
#include "../../host/png.h"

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

/* ---- reading back this project's PNGs ---- */

#define MAX_PNG (1u << 20)

typedef struct {
    const uint8_t *p;
    size_t n, pos;   /* in bits */
} bits;

static int bit(bits *b)
{
    int v;
    if (b->pos >= 8 * b->n) return -1;
    v = (b->p[b->pos / 8] >> (b->pos % 8)) & 1;
    b->pos++;
    return v;
}

/* n bits, least significant first (DEFLATE's extra bits and header). */
static int take(bits *b, int n)
{
    int v = 0, i, x;
    for (i = 0; i < n; i++) {
        if ((x = bit(b)) < 0) return -1;
        v |= x << i;
    }
    return v;
}

/* A fixed-Huffman literal/length symbol: codes are sent first bit first. */
static int fixed_litlen(bits *b)
{
    int code = 0, len, x;
    for (len = 1; len <= 9; len++) {
        if ((x = bit(b)) < 0) return -1;
        code = code << 1 | x;
        if (len == 7 && code <= 0x17) return 256 + code;
        if (len == 8 && code >= 0x30 && code <= 0xBF) return code - 0x30;
        if (len == 8 && code >= 0xC0 && code <= 0xC7) return 280 + code - 0xC0;
        if (len == 9 && code >= 0x190) return 144 + code - 0x190;
    }
    return -1;
}

/* Inflates a zlib stream of stored and fixed blocks into out (cap bytes);
 * returns the length, or -1. */
static long inflate_fixed(const uint8_t *z, size_t n, uint8_t *out, size_t cap)
{
    static const int len_base[29] = { 3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31,
                                      35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258 };
    static const int len_extra[29] = { 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2,
                                       3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0 };
    static const int dist_base[30] = { 1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193,
                                       257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145,
                                       8193, 12289, 16385, 24577 };
    static const int dist_extra[30] = { 0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6,
                                        7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13 };
    bits b = { z, n, 16 }; /* past the zlib header */
    size_t o = 0;
    int last;
    if (n < 2 || (z[0] & 0x0F) != 8) return -1;
    do {
        int type;
        last = take(&b, 1);
        type = take(&b, 2);
        if (last < 0 || type < 0) return -1;
        if (type == 0) {
            size_t at = (b.pos + 7) / 8, len;
            if (at + 4 > n) return -1;
            len = (size_t)z[at] | (size_t)z[at + 1] << 8;
            if (at + 4 + len > n || o + len > cap) return -1;
            memcpy(out + o, z + at + 4, len);
            o += len;
            b.pos = 8 * (at + 4 + len);
            continue;
        }
        if (type != 1) return -1; /* dynamic Huffman: not this project's writer */
        for (;;) {
            int sym = fixed_litlen(&b), len, d, dist, extra, i;
            if (sym < 0 || sym > 285) return -1;
            if (sym < 256) {
                if (o == cap) return -1;
                out[o++] = (uint8_t)sym;
                continue;
            }
            if (sym == 256) break;
            sym -= 257;
            if ((extra = take(&b, len_extra[sym])) < 0) return -1;
            len = len_base[sym] + extra;
            d = 0;
            for (i = 0; i < 5; i++) {
                int x = bit(&b);
                if (x < 0) return -1;
                d = d << 1 | x;
            }
            if (d > 29 || (extra = take(&b, dist_extra[d])) < 0) return -1;
            dist = dist_base[d] + extra;
            if ((size_t)dist > o || o + (size_t)len > cap) return -1;
            for (; len > 0; len--, o++) out[o] = out[o - (size_t)dist];
        }
    } while (!last);
    return (long)o;
}

static int paeth(int a, int b, int c)
{
    int p = a + b - c, pa = abs(p - a), pb = abs(p - b), pc = abs(p - c);
    return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

/* Reads a PNG of this project's writer into grey bytes (red channel; the
 * three must agree). Returns 0, or -1 with why. */
static int read_png(const char *path, uint8_t *grey, int *w, int *h, const char **why)
{
    static uint8_t file[MAX_PNG], z[MAX_PNG], raw[MAX_PNG];
    size_t n, at = 8, zn = 0, stride, i;
    long rn;
    int x, y;
    FILE *f = fopen(path, "rb");
    *why = "cannot open";
    if (!f) return -1;
    n = fread(file, 1, sizeof file, f);
    fclose(f);
    *why = "not a PNG of 8-bit RGB";
    if (n < 8 || memcmp(file, "\211PNG\r\n\032\n", 8) != 0) return -1;
    *w = *h = 0;
    while (at + 12 <= n) {
        size_t len = (size_t)file[at] << 24 | (size_t)file[at + 1] << 16 | (size_t)file[at + 2] << 8 | file[at + 3];
        const uint8_t *type = file + at + 4, *data = file + at + 8;
        if (at + 12 + len > n) return -1;
        if (memcmp(type, "IHDR", 4) == 0) {
            if (len != 13 || data[8] != 8 || data[9] != 2 || data[12] != 0) return -1;
            *w = data[0] << 24 | data[1] << 16 | data[2] << 8 | data[3];
            *h = data[4] << 24 | data[5] << 16 | data[6] << 8 | data[7];
        } else if (memcmp(type, "IDAT", 4) == 0) {
            if (zn + len > sizeof z) return -1;
            memcpy(z + zn, data, len);
            zn += len;
        }
        at += 12 + len;
    }
    if (*w != PANEL_W || *h != PANEL_H) {
        *why = "not 128 x 64";
        return -1;
    }
    stride = 1 + 3 * (size_t)*w;
    rn = inflate_fixed(z, zn, raw, sizeof raw);
    *why = "its pixel data does not inflate (stored and fixed blocks only)";
    if (rn != (long)(stride * (size_t)*h)) return -1;
    for (y = 0; y < *h; y++) {
        uint8_t *row = raw + (size_t)y * stride, *up = y ? row - stride : NULL;
        for (i = 1; i < stride; i++) {
            int a = i > 3 ? row[i - 3] : 0, b = up ? up[i] : 0, c = up && i > 3 ? up[i - 3] : 0, v = row[i];
            switch (row[0]) {
            case 0: break;
            case 1: v += a; break;
            case 2: v += b; break;
            case 3: v += (a + b) / 2; break;
            case 4: v += paeth(a, b, c); break;
            default: *why = "unknown row filter"; return -1;
            }
            row[i] = (uint8_t)v;
        }
        for (x = 0; x < *w; x++) {
            const uint8_t *p = row + 1 + 3 * x;
            if (p[0] != p[1] || p[1] != p[2]) {
                *why = "not grey";
                return -1;
            }
            grey[y * *w + x] = p[0];
        }
    }
    return 0;
}

static int diff(const char *a_path, const char *b_path)
{
    static uint8_t a[PANEL_W * PANEL_H], b[PANEL_W * PANEL_H];
    const char *why;
    int w, h, x, y, n = 0, fx = 0, fy = 0, x0 = PANEL_W, x1 = -1, y0 = PANEL_H, y1 = -1;
    if (read_png(a_path, a, &w, &h, &why) < 0) return fail(a_path, why);
    if (read_png(b_path, b, &w, &h, &why) < 0) return fail(b_path, why);
    for (y = 0; y < PANEL_H; y++)
        for (x = 0; x < PANEL_W; x++) {
            if (a[y * PANEL_W + x] == b[y * PANEL_W + x]) continue;
            if (n++ == 0) fx = x, fy = y;
            if (x < x0) x0 = x;
            if (x > x1) x1 = x;
            if (y < y0) y0 = y;
            if (y > y1) y1 = y;
        }
    if (n == 0) {
        printf("no pixel differs\n");
        return 0;
    }
    printf("%d pixels differ, in columns %d..%d, rows %d..%d; the first at (%d, %d): level %d against %d\n", n,
           x0, x1, y0, y1, fx, fy, a[fy * PANEL_W + fx] / 17, b[fy * PANEL_W + fx] / 17);
    return 1;
}

int main(int argc, char **argv)
{
    static uint8_t rgb[DUMP_H][DUMP_W][3], full[DUMP_H * DUMP_W], panel[PANEL_H * PANEL_W];
    char msg[200], err[600];
    int w, h, maxval, x, y, full_size;
    FILE *f;
    if (argc == 4 && strcmp(argv[1], "--diff") == 0) return diff(argv[2], argv[3]);
    if (argc < 3 || argc > 4 || (argc == 4 && strcmp(argv[3], "--full") != 0)) {
        fprintf(stderr, "usage: oled_ppm DUMP.ppm OUT.png [--full] | oled_ppm --diff BOARD.png HOST.png\n");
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
