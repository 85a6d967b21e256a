/* wav.h: the toy's sound as a WAV file (PCM, 16-bit, mono), written through
 * outfile.h: to a temporary renamed into place when complete, or in place
 * on a FIFO or a device. */
#ifndef BS_WAV_H
#define BS_WAV_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "outfile.h"

/* The header's 32-bit sizes hold at most this many 16-bit samples (the
 * RIFF size is 36 bytes more than theirs): 4 GiB of sound. */
#define WAV_MAX_SAMPLES ((UINT32_MAX - 36u) / 2u)

typedef struct {
    outfile o;
    FILE *f;                /* o.f while open, else NULL */
    const char *path;
    uint32_t rate, samples; /* samples a second; written so far */
    int overflow;           /* more than WAV_MAX_SAMPLES were given */
} wav_file;

/* Opens path with a header for `rate` samples a second. Returns 0, or -1
 * with a message naming the file in err. A stream that cannot seek back
 * (a FIFO, a terminal) gets the header of a stream of unknown length, all
 * ones in both sizes, as a pipe's readers expect. */
int wav_open(wav_file *w, const char *path, uint32_t rate, char *err, size_t errlen);
/* Appends n samples (little-endian whatever the host's order). */
void wav_write(wav_file *w, const int16_t *s, int n);
/* Puts the lengths in the header and puts the file in place. Returns 0,
 * or -1 with a message (and no file left behind). */
int wav_close(wav_file *w, char *err, size_t errlen);
/* Removes the temporary (a run that failed); nothing if not open. */
void wav_drop(wav_file *w);

#endif
