/* wav.h: the toy's sound as a WAV file (PCM, 16-bit, mono), written to
 * PATH.tmp and renamed to PATH only once complete. */
#ifndef BS_WAV_H
#define BS_WAV_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

typedef struct {
    FILE *f;
    const char *path;
    char tmp[4096];
    uint32_t rate, samples; /* samples a second; written so far */
} wav_file;

/* Creates PATH.tmp with a header for `rate` samples a second. Returns 0, or
 * -1 with a message naming the file in err. */
int wav_open(wav_file *w, const char *path, uint32_t rate, char *err, size_t errlen);
/* Appends n samples (little-endian whatever the host's order). */
void wav_write(wav_file *w, const int16_t *s, int n);
/* Puts the lengths in the header and renames PATH.tmp to PATH. Returns 0,
 * or -1 with a message (and no file left behind). */
int wav_close(wav_file *w, char *err, size_t errlen);
/* Removes PATH.tmp (a run that failed); nothing if not open. */
void wav_drop(wav_file *w);

#endif
