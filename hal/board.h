/* board.h: what each QEMU port supplies to the shared board code: output
 * and exit through semihosting, and a counter for the benchmark. */
#ifndef BS_BOARD_H
#define BS_BOARD_H

#include <stdint.h>

/* The port's semihosting call: operation and parameter block, as the ARM
 * and RISC-V semihosting specifications define them. */
long board_semihost(int op, const void *arg);

/* Text out and the exit (hal/semihost.c, or the port's own where it has no
 * semihosting), numbers out (hal/board.c). */
void board_write(const char *s);          /* SYS_WRITE0 */
void board_put_dec(uint32_t v);
void board_put_hex(uint32_t v);           /* eight lower-case digits */
void board_exit(int status);              /* SYS_EXIT; does not return */
/* The benchmark's timer: board_ticks() counts up (wrapping) at a rate the
 * benchmark calibrates with board_spin(n), a loop of exactly 2 n
 * instructions, so ticks convert to instructions under QEMU's -icount. */
void board_timer_start(void);
uint32_t board_ticks(void);
extern const uint32_t board_tick_mask;   /* the counter's width */
void board_spin(uint32_t n);

/* Where the stack may grow, for painting it and measuring the peak: the
 * startup code fills it with BOARD_STACK_PAINT below its own frame, and the
 * deepest word that lost the paint marks the peak. */
extern uint32_t board_stack_bottom[], board_stack_top[];
#define BOARD_STACK_PAINT 0x5AC4C0DEu
/* Bytes of stack used at the deepest, so far (hal/board.c). */
uint32_t board_stack_peak(void);

#endif
