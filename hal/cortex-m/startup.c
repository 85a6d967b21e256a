/* startup.c: reset and vectors for the Cortex-M boards under QEMU (M0, M3,
 * M4F): copy .data, clear .bss, paint the stack, run the demo; semihosting
 * through BKPT 0xAB. The board folder supplies board_early_init. */
#include <stdint.h>
#include "../board.h"

extern uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[];
int main(void);
void board_early_init(void);

long board_semihost(int op, const void *arg)
{
    register long r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

/* SysTick, counting the processor clock down from 2^24 - 1; under QEMU's
 * -icount its clock is virtual time, a fixed number of ns per instruction. */
#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)

void board_timer_start(void)
{
    SYST_RVR = 0xFFFFFFu;
    SYST_CVR = 0;
    SYST_CSR = 5u; /* enable, processor clock, no interrupt */
}

/* Up-counting view of the down-counter; 24 bits, callers take differences
 * modulo 2^24 over intervals shorter than a wrap. */
uint32_t board_ticks(void) { return (0u - SYST_CVR) & 0xFFFFFFu; }
const uint32_t board_tick_mask = 0xFFFFFFu;

void board_spin(uint32_t n)
{
    /* two instructions per turn: subs and a taken bne */
    __asm__ volatile(".syntax unified\n1:\tsubs %0, %0, #1\n\tbne 1b" : "+l"(n) : : "cc");
}

/* Words from one linker symbol to another. The symbols are distinct
 * objects to C, which leaves comparing or subtracting their addresses
 * undefined; as integers they are plain addresses. */
static uint32_t words(const uint32_t *from, const uint32_t *to)
{
    return (uint32_t)(((uintptr_t)to - (uintptr_t)from) / sizeof *from);
}

void reset_handler(void)
{
    uint32_t *p, *sp, i;
    board_early_init(); /* before anything the compiler might make float */
    for (i = 0; i < words(__data_start, __data_end); i++) __data_start[i] = __data_load[i];
    for (i = 0; i < words(__bss_start, __bss_end); i++) __bss_start[i] = 0;
    /* Paint the stack below this frame, leaving a little headroom. */
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    for (p = board_stack_bottom; p < sp - 16; p++) *p = BOARD_STACK_PAINT;
    board_exit(main());
}

static void fault(void)
{
    board_write("fault\n");
    board_exit(3);
}

extern uint32_t board_stack_top[];
__attribute__((section(".vectors"), used)) static const void *const vectors[16] = {
    board_stack_top, reset_handler, fault, fault, fault, fault, fault, 0,
    0, 0, 0, fault, fault, 0, fault, fault,
};
