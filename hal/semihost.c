/* semihost.c: text out and the exit for the QEMU boards that have
 * semihosting, over each port's call (board_semihost, in its startup
 * code). */
#include <stdint.h>
#include "board.h"

#define SYS_WRITE0 0x04
#define SYS_EXIT 0x18
#define ADP_STOPPED_APPLICATION_EXIT 0x20026
#define ADP_STOPPED_RUNTIME_ERROR 0x20023

void board_write(const char *s) { board_semihost(SYS_WRITE0, s); }

void board_exit(int status)
{
    /* On 32-bit targets the parameter is the reason code itself. */
    board_semihost(SYS_EXIT, (const void *)(uintptr_t)(status == 0 ? ADP_STOPPED_APPLICATION_EXIT
                                                                    : ADP_STOPPED_RUNTIME_ERROR));
    for (;;) {}
}
