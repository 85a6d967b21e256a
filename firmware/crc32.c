/* crc32.c: CRC-32 over bytes, RGB565 pixels and flushed rectangles, shared
 * by the boards' displays and the host's --crc-at, so their checksums agree. */
#include "crc32.h"

static uint32_t crc32_byte(uint32_t crc, uint8_t b)
{
    int k;
    crc ^= b;
    for (k = 0; k < 8; k++) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    return crc;
}

uint32_t crc32_add(uint32_t crc, const uint8_t *p, size_t n)
{
    while (n--) crc = crc32_byte(crc, *p++);
    return crc;
}

uint32_t crc32_add_pixels(uint32_t crc, const uint16_t *px, size_t n)
{
    while (n--) {
        crc = crc32_byte(crc, (uint8_t)(*px & 0xFFu));
        crc = crc32_byte(crc, (uint8_t)(*px++ >> 8));
    }
    return crc;
}

uint32_t crc32_add_area(uint32_t crc, int x, int y, int w, int h, const uint16_t *px)
{
    int row;
    for (row = 0; row < h; row++) {
        uint16_t head[3];
        head[0] = (uint16_t)x;
        head[1] = (uint16_t)(y + row);
        head[2] = (uint16_t)w;
        crc = crc32_add_pixels(crc, head, 3);
        crc = crc32_add_pixels(crc, px + (size_t)row * (size_t)w, (size_t)w);
    }
    return crc;
}
