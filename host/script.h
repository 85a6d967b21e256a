/* script.h: scripts for headless runs: buttons and pointer events,
 * "F:button,F:drag X Y" inline or one per line in a file ("F:name" and
 * "F name" in both); parsing reports what and where. */
#ifndef BS_SCRIPT_H
#define BS_SCRIPT_H

#include <stddef.h>
#include <stdint.h>

#define SCRIPT_MAX_EVENTS 65536
#define SCRIPT_MAX_FRAME 100000000u

/* What an event does: press buttons, or press (or move) the pointer at a
 * world position, or let it go. */
enum { SCRIPT_BUTTONS, SCRIPT_DRAG, SCRIPT_RELEASE };

typedef struct {
    uint32_t frame;    /* 1 is the first frame stepped */
    uint32_t buttons;  /* BTN_* bits */
    uint8_t kind;      /* SCRIPT_BUTTONS, SCRIPT_DRAG, SCRIPT_RELEASE */
    int32_t x, y;      /* a drag's world position, Q16.16 units, y up */
} script_event;

/* A frame's events together: the buttons pressed, and the pointer's event
 * if there is one (the last of the frame). */
typedef struct {
    uint32_t buttons;
    uint8_t pointer;   /* SCRIPT_BUTTONS: no pointer event this frame */
    int32_t x, y;
} script_step;

typedef struct {
    script_event ev[SCRIPT_MAX_EVENTS];
    int n;
    int next;          /* cursor for script_at */
} script;

/* The BTN_* bit for a lower-case button name of len chars, or 0. */
uint32_t script_button(const char *name, size_t len);
/* The lower-case name of a single BTN_* bit. */
const char *script_button_name(uint32_t bit);

/* Append the events of "F:button,F:button" to s. 0, or -1 with err set.
 * A drag's X is from 0 to 1024 units and Y from 0 to 768 (the window). */
int script_parse_inline(script *s, const char *text, char *err, size_t errlen);
/* Append the events of a script file to s. 0, or -1 with err set. */
int script_parse_file(script *s, const char *path, char *err, size_t errlen);
/* The events of frame f; frames must be asked in increasing order. */
script_step script_at(script *s, uint32_t f);

#endif
