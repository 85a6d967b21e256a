/* png.h: a minimal PNG writer for RGB565 frames (host side only).
 * Self-contained encoder (CRC-32, Adler-32, zlib, fixed-Huffman DEFLATE). */
#ifndef BS_PNG_H
#define BS_PNG_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* Writes w x h RGB565 pixels (row-major, top row first) as an 8-bit RGB PNG.
 * Returns 0 on success; on failure returns -1, writes a one-line reason
 * (naming the path and the cause, e.g. "cannot write out/a.png: No space
 * left on device") into err, and leaves no file at path.
 * w and h must be in 1..8192. */
int png_write(const char *path, const uint16_t *rgb565, int w, int h, char *err, size_t errlen);

/* The same for w x h grey bytes, each written to all three channels (the
 * boards' 16-grey panels: --gray4, and the board test's screen dumps). */
int png_write_grey(const char *path, const uint8_t *grey, int w, int h, char *err, size_t errlen);

/* The same encoder into a caller's stdio stream, for tests: returns 0 or -1
 * (ferror/fwrite failure, bad size, or out of memory). The stream is flushed
 * but not closed. */
int png_write_stream(FILE *f, const uint16_t *rgb565, int w, int h);

#endif
