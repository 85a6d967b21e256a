/* gamepad.c: the five keys on GPIO inputs with pull-ups, active low:
 * PE0..PE3 are up, down, left, right; PF1 is select. */
#include "gamepad.h"

#include "lm3s6965.h"

void gamepad_init(void)
{
    RCGC2 |= (1u << 4) | (1u << 5);           /* ports E and F */
    GPIO_DIR(PORT_E) &= ~0x0Fu;
    GPIO_PUR(PORT_E) |= 0x0Fu;
    GPIO_DEN(PORT_E) |= 0x0Fu;
    GPIO_DIR(PORT_F) &= ~0x02u;
    GPIO_PUR(PORT_F) |= 0x02u;
    GPIO_DEN(PORT_F) |= 0x02u;
}

uint32_t gamepad_read(void)
{
    /* The masked data addresses read PE0..PE3 alone and PF1 alone. */
    uint32_t e = ~GPIO_DATA(PORT_E, 0x0Fu) & 0x0Fu;
    uint32_t f = ~GPIO_DATA(PORT_F, 0x02u) & 0x02u;
    return e | (f ? KEY_SELECT : 0);
}
