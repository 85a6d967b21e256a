/* crc32.c: CRC-32 over bytes and over RGB565 pixels, shared by the boards'
 * display HAL and the host's --crc-at, so their frame checksums agree. */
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
