/* wav.c: a RIFF WAVE writer for 16-bit mono PCM: the header first with
 * room for the lengths, the samples, then the lengths put in place. */
#include "wav.h"

#include <errno.h>
#include <string.h>

static void put32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
    p[2] = (unsigned char)(v >> 16);
    p[3] = (unsigned char)(v >> 24);
}

static void put16(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
}

/* The 44-byte header of `samples` samples at `rate`. */
static void header(unsigned char h[44], uint32_t rate, uint32_t samples)
{
    memcpy(h, "RIFF", 4);
    put32(h + 4, 36 + 2 * samples);
    memcpy(h + 8, "WAVEfmt ", 8);
    put32(h + 16, 16);          /* the fmt chunk's size */
    put16(h + 20, 1);           /* PCM */
    put16(h + 22, 1);           /* mono */
    put32(h + 24, rate);
    put32(h + 28, 2 * rate);    /* bytes a second */
    put16(h + 32, 2);           /* bytes a sample */
    put16(h + 34, 16);          /* bits a sample */
    memcpy(h + 36, "data", 4);
    put32(h + 40, 2 * samples);
}

int wav_open(wav_file *w, const char *path, uint32_t rate, char *err, size_t errlen)
{
    unsigned char h[44];
    char why[200];
    w->path = path;
    w->rate = rate;
    w->samples = 0;
    w->overflow = 0;
    w->f = NULL;
    if (outfile_open(&w->o, path, why, sizeof why) < 0) {
        snprintf(err, errlen, "--sound-out %s: %s", path, why);
        return -1;
    }
    w->f = w->o.f;
    header(h, rate, 0);
    if (!w->o.seekable) {
        memset(h + 4, 0xFF, 4);
        memset(h + 40, 0xFF, 4);
    }
    fwrite(h, 1, sizeof h, w->f);
    return 0;
}

void wav_write(wav_file *w, const int16_t *s, int n)
{
    unsigned char b[512];
    int i, k = 0;
    if (w->overflow || n > (int)(WAV_MAX_SAMPLES - w->samples)) {
        w->overflow = 1;
        return;
    }
    for (i = 0; i < n; i++) {
        put16(b + k, (uint16_t)s[i]);
        k += 2;
        if (k == (int)sizeof b || i == n - 1) {
            fwrite(b, 1, (size_t)k, w->f);
            k = 0;
        }
    }
    w->samples += (uint32_t)n;
}

int wav_close(wav_file *w, char *err, size_t errlen)
{
    unsigned char h[44];
    char why[200];
    if (!w->f) return 0;
    if (w->overflow) {
        wav_drop(w);
        snprintf(err, errlen, "--sound-out %s: the sound grew past the 4 GiB a WAV file's header can "
                 "describe (%u samples)", w->path, (unsigned)WAV_MAX_SAMPLES);
        return -1;
    }
    if (w->o.seekable) {
        header(h, w->rate, w->samples);
        errno = 0;
        if (fflush(w->f) != 0 || fseek(w->f, 0, SEEK_SET) != 0 || fwrite(h, 1, sizeof h, w->f) != sizeof h) {
            snprintf(why, sizeof why, "%s", strerror(errno ? errno : EIO));
            wav_drop(w);
            snprintf(err, errlen, "--sound-out %s: %s", w->path, why);
            return -1;
        }
    }
    w->f = NULL;
    if (outfile_close(&w->o, why, sizeof why) < 0) {
        snprintf(err, errlen, "--sound-out %s: %s", w->path, why);
        return -1;
    }
    return 0;
}

void wav_drop(wav_file *w)
{
    if (!w->f) return;
    w->f = NULL;
    outfile_drop(&w->o);
}
