/* ssd0323.c: commands of the SSD0323 sent over the PL022 with the data/
 * command line low; the pixel bytes with it high. */
#include "ssd0323.h"
#include "pl022.h"

void ssd0323_init(void)
{
    /* The usual power-up of a 128 x 64 panel: display off, horizontal
     * address increment (remap bit 2 clear; the other remap bits depend
     * on how a panel is wired), start line and offset 0, 64 rows
     * multiplexed, normal mode, the drive timing, display on. QEMU's model
     * needs none of it and accepts all of it. */
    static const uint8_t init[] = {
        0xAE,             /* display off */
        0xA0, 0x52,       /* remap: horizontal increment, nibbles and COM as wired */
        0xA1, 0x00,       /* display start line */
        0xA2, 0x00,       /* display offset */
        0xA8, 0x3F,       /* multiplex ratio: 64 rows */
        0xA4,             /* normal display */
        0xB1, 0x22,       /* phase length */
        0xB2, 0x46,       /* row period */
        0xB3, 0x91,       /* display clock */
        0xBC, 0x10,       /* precharge voltage */
        0xBE, 0x1C,       /* VCOMH */
        0xAF,             /* display on */
    };
    pl022_init();
    pl022_send(0, init, sizeof init);
}

void ssd0323_window(int x0, int x1, int y0, int y1)
{
    /* Column addresses count bytes (two pixels); rows count rows. */
    uint8_t cmd[6] = { 0x15, (uint8_t)(x0 / 2), (uint8_t)(x1 / 2), 0x75, (uint8_t)y0, (uint8_t)y1 };
    pl022_send(0, cmd, sizeof cmd);
}

void ssd0323_data(const uint8_t *p, size_t n) { pl022_send(1, p, n); }
