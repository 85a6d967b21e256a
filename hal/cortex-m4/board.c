/* board.c: MPS2 AN386 (Cortex-M4F) specifics: the FPU is off at reset and
 * must be enabled before the first float instruction (the float build). */
#include <stdint.h>

#define CPACR (*(volatile uint32_t *)0xE000ED88u)

void board_early_init(void)
{
    CPACR |= 0xFu << 20; /* CP10 and CP11: full access */
    __asm__ volatile("dsb\n\tisb" ::: "memory");
}
