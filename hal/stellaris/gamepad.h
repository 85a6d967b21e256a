/* gamepad.h: the LM3S6965 evaluation board's five keys (up, down, left,
 * right on port E, select on port F), read as a bit mask, 1 = pressed. */
#ifndef BS_GAMEPAD_H
#define BS_GAMEPAD_H

#include <stdint.h>

enum { KEY_UP = 1u << 0, KEY_DOWN = 1u << 1, KEY_LEFT = 1u << 2, KEY_RIGHT = 1u << 3,
       KEY_SELECT = 1u << 4, KEY_ALL = 0x1Fu };

void gamepad_init(void);
/* The keys held now, as the lines read: a key QEMU has not yet seen
 * pressed and released reads as held (the caller masks those). */
uint32_t gamepad_read(void);

#endif
