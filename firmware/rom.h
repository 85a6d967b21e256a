/* rom.h: where the core's constant tables are read from. On most cores
 * const data stays in flash and is read like RAM. An AVR's flash is an
 * address space of its own, read by other instructions, and const data is
 * copied into its few kilobytes of RAM at start-up unless marked for
 * flash: such a port defines CORE_ROM as its compiler's qualifier for
 * flash (avr-gcc's __flash, in its GNU C modes), and the big tables take
 * it. Elsewhere it is nothing. Only tables read by index take it; a
 * pointer into one would need the qualifier as well. */
#ifndef BS_ROM_H
#define BS_ROM_H

#ifndef CORE_ROM
#define CORE_ROM
#endif

#endif
