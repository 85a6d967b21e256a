/* pl022.c: SSI0 of the LM3S6965 driven by polling: 8-bit frames, SPI mode
 * 3, the receive FIFO drained as it fills; PC7 selects data or command. */
#include "pl022.h"

#include "lm3s6965.h"

uint32_t pl022_bytes;

void pl022_init(void)
{
    RCGC1 |= RCGC1_SSI0;
    RCGC2 |= PIN(0) | PIN(2) | PIN(3);       /* ports A, C, D */
    /* PA2, PA3, PA5: the SSI's clock, frame and transmit pins. */
    GPIO_AFSEL(PORT_A) |= PIN(2) | PIN(3) | PIN(5);
    GPIO_DEN(PORT_A) |= PIN(2) | PIN(3) | PIN(5);
    /* PC7: the OLED's data/command line, an output. */
    GPIO_DIR(PORT_C) |= PIN(7);
    GPIO_DEN(PORT_C) |= PIN(7);
    /* PD0 selects the OLED when high and the SD card, on the same SSI,
     * when low; it is high after reset under QEMU, driven high here. */
    GPIO_DIR(PORT_D) |= PIN(0);
    GPIO_DEN(PORT_D) |= PIN(0);
    GPIO_DATA(PORT_D, PIN(0)) = PIN(0);
    /* Disabled while set up; the clock divided by 2 (CPSR, SCR 0); 8-bit
     * frames, Motorola SPI with SPO = SPH = 1 (mode 3, as the SSD0323
     * samples on the rising edge with the clock idle high). */
    SSI_CR1 = 0;
    SSI_CPSR = 2;
    SSI_CR0 = 0xC7u;
    SSI_CR1 = 0x02u;
}

/* Every byte sent clocks one in: unread, they fill the receive FIFO and
 * the transmitter stalls after 16 bytes. */
static void drain(void)
{
    while (SSI_SR & SR_RNE) (void)SSI_DR;
}

static void set_dc(int data)
{
    static int now = -1;
    if (data == now) return;
    while (SSI_SR & (SR_BSY | SR_RNE)) drain();
    GPIO_DATA(PORT_C, PIN(7)) = data ? PIN(7) : 0;
    now = data;
}

void pl022_send(int data, const uint8_t *p, size_t n)
{
    set_dc(data);
    pl022_bytes += (uint32_t)n;
    while (n--) {
        while (!(SSI_SR & SR_TNF)) drain();
        SSI_DR = *p++;
        drain();
    }
}
