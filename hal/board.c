/* board.c: what every board's demo and benchmark share above its own
 * board_write: numbers as text, and the stack's peak from its paint. */
#include <stdint.h>
#include "board.h"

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

uint32_t board_stack_peak(void)
{
    /* Bottom and top are distinct objects to C, which leaves comparing
     * their addresses undefined; as integers they are plain addresses. */
    uint32_t n = (uint32_t)(((uintptr_t)board_stack_top - (uintptr_t)board_stack_bottom) / 4u), i = 0;
    while (i < n && board_stack_bottom[i] == BOARD_STACK_PAINT) i++;
    return (n - i) * 4u;
}
