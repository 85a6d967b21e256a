/* cli.h: the host program's command line (the contract in README.md), parsed
 * into one struct; every bad argument is named with its position. */
#ifndef BS_CLI_H
#define BS_CLI_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "script.h"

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
    script script;
} cli_options;

/* --scalar: which build of the core runs (hal/core_api.h). */
enum { CLI_Q16, CLI_FLOAT, CLI_DOUBLE };

/* Fills o from argv. Returns 0, or -1 with a one-line message in err.
 * --help and --version end the parse where they stand (the rest unread). */
int cli_parse(cli_options *o, int argc, char **argv, char *err, size_t errlen);

/* The usage text: every option with its range and default. */
void cli_usage(FILE *f);

#endif
