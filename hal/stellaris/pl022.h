/* pl022.h: the LM3S6965's SSI0 (an ARM PL022) as a byte-wide SPI master,
 * with the OLED's data/command line (GPIO PC7) beside it. */
#ifndef BS_PL022_H
#define BS_PL022_H

#include <stddef.h>
#include <stdint.h>

void pl022_init(void);
/* Sends n bytes as commands (data = 0) or display data (data = 1); the
 * data/command line changes only once the previous bytes are out. */
void pl022_send(int data, const uint8_t *p, size_t n);
/* Bytes sent since reset, for the SPI figures in docs/board.md. */
extern uint32_t pl022_bytes;

#endif
