/* script.h: button scripts for headless runs: "F:button,F:button" inline or
 * one "F button" per line in a file; parsing reports what and where. */
#ifndef BS_SCRIPT_H
#define BS_SCRIPT_H

#include <stddef.h>
#include <stdint.h>

#define SCRIPT_MAX_EVENTS 65536
#define SCRIPT_MAX_FRAME 100000000u

typedef struct {
    uint32_t frame;    /* 1 is the first frame stepped */
    uint32_t buttons;  /* BTN_* bits */
} script_event;

typedef struct {
    script_event ev[SCRIPT_MAX_EVENTS];
    int n;
    int next;          /* cursor for script_buttons_at */
} script;

/* The BTN_* bit for a lower-case button name of len chars, or 0. */
uint32_t script_button(const char *name, size_t len);
/* The lower-case name of a single BTN_* bit. */
const char *script_button_name(uint32_t bit);

/* Append the events of "F:button,F:button" to s. 0, or -1 with err set. */
int script_parse_inline(script *s, const char *text, char *err, size_t errlen);
/* Append the events of a script file to s. 0, or -1 with err set. */
int script_parse_file(script *s, const char *path, char *err, size_t errlen);
/* Buttons pressed at frame f; frames must be asked in increasing order. */
uint32_t script_buttons_at(script *s, uint32_t f);

#endif
