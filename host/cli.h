/* cli.h: the host program's command line (the contract in README.md), parsed
 * into one struct; every bad argument is named with its position. */
#ifndef BS_CLI_H
#define BS_CLI_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "script.h"
#include "../firmware/io.h"

#define CLI_MAX_FRAMES 256
#define CLI_MAX_SIZE 4096
/* What --version prints. */
#define CLI_VERSION "ballspring 1.1"

/* A list of frame numbers from "F[,F...]". */
typedef struct {
    uint32_t f[CLI_MAX_FRAMES];
    int n;
} cli_frames;

typedef struct {
    int headless;
    uint32_t frames;          /* headless run length; 0 = not given */
    int scene;                /* scene_id */
    uint32_t seed;
    int hash;
    const char *trace;        /* CSV path or NULL */
    const char *out;          /* screenshot directory */
    cli_frames shots;         /* --screenshot-at */
    cli_frames crcs;          /* --crc-at: print the frame's CRC-32 */
    int width, height;
    int redraw_full;          /* --redraw full: every frame drawn whole */
    int gray4;                /* --gray4: PNGs in a board panel's 16 greys */
    int keys;                 /* keys_id: the keys the help overlay names */
    int scalar;               /* cli_scalar: the core's arithmetic */
    int quiet;                /* --quiet: no summary on stderr */
    const char *sound_out;    /* --sound-out: WAV path or NULL */
    int sound_crc;            /* --sound-crc: print the samples' CRC-32 */
    int help, version;        /* --help, --version: print, exit 0 */
    int32_t set[SETTING_COUNT]; /* --set NAME=VALUE: the solver's settings, */
    uint32_t set_mask;        /* those given (bit per setting) */
    script script;
} cli_options;

/* --scalar: which build of the core runs (hal/core_api.h). */
enum { CLI_Q16, CLI_FLOAT, CLI_DOUBLE };

/* Fills o from argv. Returns 0, or -1 with a one-line message in err.
 * --help and --version end the parse where they stand (the rest unread). */
int cli_parse(cli_options *o, int argc, char **argv, char *err, size_t errlen);

/* A setting's value (io.h SETTING_TABLE) as text, in its unit: "12",
 * "0.25" (up to its decimals), and back; parse gives 0, or -1 for text
 * that is not such a number (the range is the core's to check). */
int cli_setting_parse(const char *s, int decimals, int32_t *value);
void cli_setting_format(char *buf, size_t len, int32_t value, int decimals);

/* The keys the help names for a thing (the key map, io.h KEY_TABLE: kind
 * key_kind, index the button's, loop action's or setting's), one space
 * between two: "h ? F1". */
void cli_keys_of(char *buf, size_t len, int kind, int index);

/* The usage text: every option with its range and default. */
void cli_usage(FILE *f);

#endif
