/* sound.c: the synthesiser: a tone (triangle, square, saw, or a triangle
 * with noise) sliding in pitch, with vibrato, under a decaying envelope. */
#include "sound.h"

enum { WAVE_KNOCK, WAVE_TRIANGLE, WAVE_SQUARE, WAVE_SAW };

/* A pitch in Hz as the phase step per sample, worked out by the compiler. */
#define STEP(hz) ((uint32_t)(((uint64_t)(hz) << 32) / SOUND_RATE))
/* The slide from one pitch to another over a sound of `frames` frames. */
#define GLIDE(from, to, frames) \
    ((int32_t)(((int64_t)STEP(to) - (int64_t)STEP(from)) / ((int64_t)(frames) * SOUND_FRAME)))

typedef struct {
    uint32_t step;
    int32_t glide;
    int16_t peak;       /* of 32767 */
    uint8_t frames;     /* length, 1/60 s */
    uint8_t wave;
    uint8_t decay;      /* the envelope falls by 1/2^decay a sample */
    uint8_t wobble;     /* vibrato depth, in 1/32 of the pitch */
} shape;

/* X(from Hz, to Hz, frames, wave, decay, wobble, peak). Wood knocks low
 * and short; a spring wobbles up; Woody grunts down (Umph), chirps up
 * (Hop), rises content (Ok) and falls hurt (Ow). A decay of d is a time
 * constant of 2^d samples; each sound lasts about four of them. */
#define SHAPE(from, to, frames, wave, decay, wobble, peak) \
    { STEP(from), GLIDE(from, to, frames), peak, frames, wave, decay, wobble }
static const shape shapes[SOUND_COUNT] = {
    [SOUND_THUMP] = SHAPE(140, 70, 8, WAVE_KNOCK, 8, 0, 20000),
    [SOUND_BOING] = SHAPE(190, 260, 30, WAVE_TRIANGLE, 11, 6, 16000),
    [SOUND_UMPH] = SHAPE(170, 110, 10, WAVE_SQUARE, 9, 0, 9000),
    [SOUND_HOP] = SHAPE(420, 900, 6, WAVE_TRIANGLE, 9, 0, 14000),
    [SOUND_OK] = SHAPE(330, 500, 16, WAVE_SAW, 10, 0, 11000),
    [SOUND_OW] = SHAPE(1100, 550, 20, WAVE_SAW, 10, 2, 11000),
};
/* The vibrato's rate, 14 Hz: a spring's wobble. */
#define LFO_STEP STEP(14)
/* Samples of fade-in, so that no sound starts with a click. */
#define ATTACK_SHIFT 5

void sound_init(sound_voice *v)
{
    v->id = SOUND_NONE;
    v->left = 0;
}

void sound_start(sound_voice *v, sound_id id)
{
    const shape *s = &shapes[id];
    if (id == SOUND_NONE || (v->left > 0 && v->id > id)) return;
    v->id = (uint8_t)id;
    v->phase = 0;
    v->step = s->step;
    v->glide = s->glide;
    v->lfo = 0;
    v->noise = 0x9E3779B9u;
    v->amp = (int32_t)s->peak << 8;
    v->t = 0;
    v->left = (uint16_t)(s->frames * SOUND_FRAME);
    v->wave = s->wave;
    v->decay = s->decay;
    v->wobble = s->wobble;
}

/* The waveform at a phase, -32768 to 32767, 0 at phase 0. */
static int32_t wave_at(sound_voice *v)
{
    uint32_t p = v->phase;
    int32_t t = (int32_t)((p + 0x40000000u) >> 15), tri = t < 65536 ? t - 32768 : 98303 - t;
    switch (v->wave) {
    case WAVE_SQUARE: return p < 0x80000000u ? 24000 : -24000;
    case WAVE_SAW: return (int32_t)((p + 0x80000000u) >> 16) - 32768;
    case WAVE_KNOCK:
        v->noise ^= v->noise << 13;
        v->noise ^= v->noise >> 17;
        v->noise ^= v->noise << 5;
        return (3 * tri + ((int32_t)(v->noise >> 16) - 32768)) / 4;
    default: return tri;
    }
}

void sound_fill(sound_voice *v, int16_t *out, int n)
{
    int i;
    for (i = 0; i < n; i++) {
        int32_t amp, lfo;
        uint32_t step;
        if (v->left == 0) {
            out[i] = 0;
            continue;
        }
        amp = v->amp >> 8;
        if (v->t < (1u << ATTACK_SHIFT)) amp = amp * v->t >> ATTACK_SHIFT;
        out[i] = (int16_t)(wave_at(v) * amp >> 15);
        /* The vibrato: the step swings by wobble/32 of itself. */
        lfo = (int32_t)((v->lfo + 0x40000000u) >> 15);
        lfo = (lfo < 65536 ? lfo - 32768 : 98303 - lfo) >> 8;
        step = v->step + (uint32_t)((int32_t)(v->step >> 12) * lfo * v->wobble);
        v->phase += step;
        v->lfo += LFO_STEP;
        v->step = (uint32_t)((int32_t)v->step + v->glide);
        v->amp -= v->amp >> v->decay;
        v->t++;
        v->left--;
    }
}
