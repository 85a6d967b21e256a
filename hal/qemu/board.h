/* board.h: what each QEMU port supplies to the shared board code: output
 * and exit through semihosting, and a counter for the benchmark. */
#ifndef BS_BOARD_H
#define BS_BOARD_H

#include <stdint.h>

void board_write(const char *s);          /* semihosting SYS_WRITE0 */
void board_exit(int status);              /* semihosting SYS_EXIT; no return */
/* The benchmark's timer: board_ticks() counts up (wrapping) at a rate the
 * benchmark calibrates with board_spin(n), a loop of exactly 2 n
 * instructions, so ticks convert to instructions under QEMU's -icount. */
void board_timer_start(void);
uint32_t board_ticks(void);
extern const uint32_t board_tick_mask;   /* the counter's width */
void board_spin(uint32_t n);

/* Where the stack may grow, for painting it and measuring the peak. */
extern uint32_t board_stack_bottom[], board_stack_top[];

#endif
