/* board.c: the Arduino Mega 2560 (ATmega2560, 16 MHz, 8 KB of RAM) under
 * QEMU, for the shared demo and benchmark: text out on USART0, Timer1 as
 * the benchmark's counter, the stack painted before main. There is no
 * semihosting: the exit is a line on USART0 and a sleep that never ends,
 * and whoever runs the board stops it once that line has come.
 * avr-libc's start-up code sets the stack, copies .data and clears .bss. */
#include <stdint.h>
#include <avr/io.h>
#include <avr/interrupt.h>
#include <avr/sleep.h>
#include "../board.h"

static void put(char c)
{
    while (!(UCSR0A & (1u << UDRE0))) {}
    UDR0 = (uint8_t)c;
}

void board_write(const char *s)
{
    while (*s) put(*s++);
}

void board_exit(int status)
{
    board_write("exit ");
    board_put_dec((uint32_t)status);
    board_write("\n");
    while (!(UCSR0A & (1u << TXC0))) {} /* the last byte out */
    cli();
    for (;;) sleep_mode();
}

/* Timer1 counts the processor clock; its overflows, counted in the
 * interrupt, are its upper 16 bits. */
static volatile uint16_t overflows;

ISR(TIMER1_OVF_vect) { overflows++; }

void board_timer_start(void)
{
    TCCR1A = 0;
    TCNT1 = 0;
    overflows = 0;
    TIMSK1 = 1u << TOIE1;
    TCCR1B = 1u << CS10; /* no prescaler */
    sei();
}

uint32_t board_ticks(void)
{
    uint8_t sreg = SREG;
    uint16_t lo, hi;
    cli();
    lo = TCNT1;
    hi = overflows;
    /* an overflow not yet served belongs to a count that has wrapped */
    if ((TIFR1 & (1u << TOV1)) && lo < 0x8000u) hi++;
    SREG = sreg;
    return (uint32_t)hi << 16 | lo;
}

const uint32_t board_tick_mask = 0xFFFFFFFFu;

void board_spin(uint32_t n)
{
    /* n / 2 turns of four instructions: a 24-bit count down (the Z flag
     * stays clear through sbci while any byte is nonzero) and a taken brne */
    uint32_t turns = n >> 1;
    __asm__ volatile("1: subi %A0, 1\n\tsbci %B0, 0\n\tsbci %C0, 0\n\tbrne 1b" : "+d"(turns));
}

/* Before main (avr-libc runs constructors after .data and .bss are set):
 * the serial port on, and the stack painted from the end of .bss to a
 * little below this frame. */
__attribute__((constructor)) static void board_start(void)
{
    uint8_t here;
    uint8_t *p = (uint8_t *)board_stack_bottom;
    UCSR0B = 1u << TXEN0;
    while ((uintptr_t)p + 4u * 8u < (uintptr_t)&here) {
        *(uint32_t *)(void *)p = BOARD_STACK_PAINT;
        p += 4;
    }
}
