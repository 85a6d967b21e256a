/* crc32.h: CRC-32 (IEEE 802.3, the one zlib and PNG use), bitwise and
 * table-free for small flash: every port folds its frames the same way. */
#ifndef BS_CRC32_H
#define BS_CRC32_H

#include <stddef.h>
#include <stdint.h>

/* Continue crc (start with crc32_begin()) over n bytes; finish with
 * crc32_end(). */
static inline uint32_t crc32_begin(void) { return 0xFFFFFFFFu; }
uint32_t crc32_add(uint32_t crc, const uint8_t *p, size_t n);
static inline uint32_t crc32_end(uint32_t crc) { return ~crc; }

/* RGB565 pixels as little-endian byte pairs, whatever the host's order. */
uint32_t crc32_add_pixels(uint32_t crc, const uint16_t *px, size_t n);

/* A flushed rectangle as a frame's CRC covers it, row by row: each row's
 * x, y and w as little-endian 16-bit words, then its w pixels; so that
 * the CRC depends on the rectangles the core draws, not on how many rows
 * of them a port's band holds at a time. */
uint32_t crc32_add_area(uint32_t crc, int x, int y, int w, int h, const uint16_t *px);

#endif
