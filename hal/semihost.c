/* semihost.c: output and exit for the QEMU boards, over each port's
 * semihosting call (board_semihost, in its startup code), and the stack
 * peak they report. */
#include <stdint.h>
#include "board.h"

#define SYS_WRITE0 0x04
#define SYS_EXIT 0x18
#define ADP_STOPPED_APPLICATION_EXIT 0x20026
#define ADP_STOPPED_RUNTIME_ERROR 0x20023

void board_write(const char *s) { board_semihost(SYS_WRITE0, s); }

void board_put_dec(uint32_t v)
{
    char s[11];
    int i = 10;
    s[i] = '\0';
    do s[--i] = (char)('0' + v % 10u); while ((v /= 10u) != 0);
    board_write(&s[i]);
}

void board_put_hex(uint32_t v)
{
    char s[9];
    int i;
    for (i = 7; i >= 0; i--, v >>= 4) s[i] = "0123456789abcdef"[v & 15u];
    s[8] = '\0';
    board_write(s);
}

void board_exit(int status)
{
    /* On 32-bit targets the parameter is the reason code itself. */
    board_semihost(SYS_EXIT, (const void *)(uintptr_t)(status == 0 ? ADP_STOPPED_APPLICATION_EXIT
                                                                    : ADP_STOPPED_RUNTIME_ERROR));
    for (;;) {}
}

uint32_t board_stack_peak(void)
{
    /* Bottom and top are distinct objects to C, which leaves comparing
     * their addresses undefined; as integers they are plain addresses. */
    uint32_t n = (uint32_t)(((uintptr_t)board_stack_top - (uintptr_t)board_stack_bottom) / 4u), i = 0;
    while (i < n && board_stack_bottom[i] == BOARD_STACK_PAINT) i++;
    return (n - i) * 4u;
}
