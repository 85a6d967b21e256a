/* board.h: what each QEMU port supplies to the shared board code: output
 * and exit through semihosting, and a cycle counter for the benchmark. */
#ifndef BS_BOARD_H
#define BS_BOARD_H

#include <stdint.h>

void board_write(const char *s);          /* semihosting SYS_WRITE0 */
void board_exit(int status);              /* semihosting SYS_EXIT; no return */
/* Where the stack may grow, for painting it and measuring the peak. */
extern uint32_t board_stack_bottom[], board_stack_top[];

#endif
