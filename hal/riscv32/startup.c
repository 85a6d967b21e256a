/* startup.c: RISC-V (rv32imac) reset for QEMU's virt machine: clear .bss,
 * paint the stack, run the demo; semihosting through the slli/ebreak/srai
 * sequence the RISC-V semihosting spec defines. */
#include <stdint.h>
#include "../board.h"

extern uint32_t __bss_start[], __bss_end[];
int main(void);

long board_semihost(int op, const void *arg)
{
    register long a0 __asm__("a0") = op;
    register const void *a1 __asm__("a1") = arg;
    /* Uncompressed and in one page, or the debugger will not see it. */
    __asm__ volatile(".option push\n\t.option norvc\n\t.balign 16\n\t"
                     "slli x0, x0, 0x1f\n\tebreak\n\tsrai x0, x0, 7\n\t.option pop"
                     : "+r"(a0) : "r"(a1) : "memory");
    return a0;
}

/* minstret: under QEMU's -icount it counts retired instructions exactly. */
void board_timer_start(void) {}

uint32_t board_ticks(void)
{
    uint32_t v;
    __asm__ volatile(".option push\n\t.option arch, +zicsr\n\tcsrr %0, minstret\n\t.option pop" : "=r"(v));
    return v;
}

const uint32_t board_tick_mask = 0xFFFFFFFFu;

void board_spin(uint32_t n)
{
    /* two instructions per turn: addi and a taken bnez */
    __asm__ volatile("1: addi %0, %0, -1\n\tbnez %0, 1b" : "+r"(n));
}

void reset_c(void);
void reset_c(void)
{
    /* The two symbols are distinct objects to C, which leaves comparing
     * their addresses undefined; as integers they are plain addresses. */
    uint32_t *p, *sp, i, bss = (uint32_t)(((uintptr_t)__bss_end - (uintptr_t)__bss_start) / 4u);
    /* QEMU loads .data in place (all of it is RAM); only .bss to clear. */
    for (i = 0; i < bss; i++) __bss_start[i] = 0;
    __asm__ volatile("mv %0, sp" : "=r"(sp));
    for (p = board_stack_bottom; p < sp - 16; p++) *p = BOARD_STACK_PAINT;
    board_exit(main());
}
