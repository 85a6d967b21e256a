/* sound.h: the six sound events as samples, made from a few integers each
 * (no recordings), one frame's worth at a time into a platform's buffer. */
#ifndef BS_SOUND_H
#define BS_SOUND_H

#include <stdint.h>
#include "io.h"

/* Samples per second and per 60 Hz frame: 7680 = 60 x 128, so a frame is a
 * whole number of samples and every platform cuts the sound alike. */
#define SOUND_RATE 7680
#define SOUND_FRAME 128

/* One voice: the sound playing, where it is, and what it does next. */
typedef struct {
    uint32_t phase, step;   /* the tone, 2^32 a cycle; step per sample */
    int32_t glide;          /* step's change per sample (a pitch slide) */
    uint32_t lfo;           /* the vibrato's phase */
    uint32_t noise;         /* xorshift32, for a knock's rattle */
    int32_t amp;            /* loudness, 2^23 full scale */
    uint16_t t, left;       /* samples played and still to play */
    uint8_t id, wave, decay, wobble;
} sound_voice;

/* Silence. */
void sound_init(sound_voice *v);
/* Starts sound id, unless a louder one (SOUND_TABLE's order) is playing;
 * SOUND_NONE changes nothing. */
void sound_start(sound_voice *v, sound_id id);
/* The next n samples, signed 16-bit, into out: silence (0) once the sound
 * is over. The same starts give the same samples on every platform. */
void sound_fill(sound_voice *v, int16_t *out, int n);

#endif
