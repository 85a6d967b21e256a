/* test_sound.c: the synthesiser heard from outside: silence is silent, the
 * six events differ in loudness and pitch, a louder sound is not cut off. */
#include "test.h"
#include "../../firmware/sound.h"
#include "../../firmware/game.h"

#include <math.h>
#include <string.h>

/* Longest sound to measure: two seconds. */
#define MAX_SAMPLES (2 * SOUND_RATE)
static int16_t buf[MAX_SAMPLES];

/* Plays id from silence until it stops (a frame of zeros), at most two
 * seconds; returns its length in samples, up to its last non-zero one. */
static int play(sound_id id)
{
    sound_voice v;
    int n = 0, last = 0, i;
    sound_init(&v);
    sound_start(&v, id);
    while (n + SOUND_FRAME <= MAX_SAMPLES) {
        int loud = 0;
        sound_fill(&v, buf + n, SOUND_FRAME);
        for (i = 0; i < SOUND_FRAME; i++)
            if (buf[n + i] != 0) {
                loud = 1;
                last = n + i + 1;
            }
        n += SOUND_FRAME;
        if (!loud) break;
    }
    return last;
}

/* Mean square, as a fraction of full scale squared. */
static double energy(int n)
{
    double e = 0;
    int i;
    for (i = 0; i < n; i++) e += (double)buf[i] * buf[i];
    return n > 0 ? e / n / (32768.0 * 32768.0) : 0;
}

/* The frequency (Hz, 5 Hz steps from 40 to 3000) with the most power in
 * the n samples, by a DFT at each. */
static double dominant(int n)
{
    double best = 0, best_p = -1, f;
    for (f = 40; f <= 3000; f += 5) {
        double re = 0, im = 0, w = 2 * 3.14159265358979 * f / SOUND_RATE, p;
        int i;
        for (i = 0; i < n; i++) {
            re += buf[i] * cos(w * i);
            im += buf[i] * sin(w * i);
        }
        p = re * re + im * im;
        if (p > best_p) {
            best_p = p;
            best = f;
        }
    }
    return best;
}

static void silence_is_silent(void)
{
    sound_voice v;
    int i, loud = 0;
    sound_init(&v);
    sound_start(&v, SOUND_NONE);
    memset(buf, 0x55, sizeof buf);
    sound_fill(&v, buf, 60 * SOUND_FRAME);
    for (i = 0; i < 60 * SOUND_FRAME; i++) loud += buf[i] != 0;
    CHECK_EQ(loud, 0);
    /* A sound ends in silence, and stays silent. */
    sound_start(&v, SOUND_OW);
    sound_fill(&v, buf, MAX_SAMPLES);
    for (i = MAX_SAMPLES / 2, loud = 0; i < MAX_SAMPLES; i++) loud += buf[i] != 0;
    CHECK_EQ(loud, 0);
    /* A game that makes no sound: Chain2's first frames, in the air. */
    {
        static game g;
        int f;
        game_init(&g, 1, SCENE_chain2);
        for (f = 0, loud = 0; f < 10; f++) {
            CHECK_EQ(game_step(&g, 0).sound, SOUND_NONE);
            game_sound(&g, buf);
            for (i = 0; i < SOUND_FRAME; i++) loud += buf[i] != 0;
        }
        CHECK_EQ(loud, 0);
    }
}

static void the_six_events_sound_different(void)
{
#define SOUND_LABEL(name, label) label,
    static const char *const names[SOUND_COUNT] = { SOUND_TABLE(SOUND_LABEL) };
#undef SOUND_LABEL
    double e[SOUND_COUNT], f[SOUND_COUNT];
    int len[SOUND_COUNT], a, b;
    for (a = 1; a < SOUND_COUNT; a++) {
        len[a] = play((sound_id)a);
        e[a] = energy(len[a]);
        f[a] = dominant(len[a]);
        printf("    %-6s %5d samples (%.2f s), energy %.4f, dominant %4.0f Hz\n", names[a], len[a],
               (double)len[a] / SOUND_RATE, e[a], f[a]);
        /* Audible (above -30 dB of full scale), short (under a second). */
        CHECK_MSG(e[a] > 0.001, "%s: energy %g", names[a], e[a]);
        CHECK_MSG(len[a] > SOUND_RATE / 20 && len[a] < SOUND_RATE, "%s: %d samples", names[a], len[a]);
    }
    /* Pitches a tenth or more apart, so no two are one sound. */
    for (a = 1; a < SOUND_COUNT; a++)
        for (b = a + 1; b < SOUND_COUNT; b++)
            CHECK_MSG(fabs(f[a] - f[b]) >= 0.1 * (f[a] < f[b] ? f[a] : f[b]), "%s %.0f Hz and %s %.0f Hz",
                      names[a], f[a], names[b], f[b]);
    /* Wood knocks low; the spring rings longer than the knock. */
    CHECK_MSG(f[SOUND_THUMP] < 200, "Thump at %.0f Hz", f[SOUND_THUMP]);
    CHECK(len[SOUND_BOING] > 2 * len[SOUND_THUMP]);
}

static void a_louder_sound_is_not_cut_off(void)
{
    static int16_t alone[40 * SOUND_FRAME], mixed[40 * SOUND_FRAME];
    sound_voice v;
    int i, same;
    sound_init(&v);
    sound_start(&v, SOUND_OW);
    sound_fill(&v, alone, 40 * SOUND_FRAME);
    sound_init(&v);
    sound_start(&v, SOUND_OW);
    sound_fill(&v, mixed, SOUND_FRAME);
    sound_start(&v, SOUND_THUMP); /* softer: ignored */
    sound_fill(&v, mixed + SOUND_FRAME, 39 * SOUND_FRAME);
    CHECK(memcmp(alone, mixed, sizeof alone) == 0);
    /* A louder one takes over at once. */
    sound_init(&v);
    sound_start(&v, SOUND_THUMP);
    sound_fill(&v, mixed, SOUND_FRAME);
    sound_start(&v, SOUND_OW);
    sound_fill(&v, mixed + SOUND_FRAME, 39 * SOUND_FRAME);
    for (i = 0, same = 1; i < 39 * SOUND_FRAME; i++) same &= mixed[SOUND_FRAME + i] == alone[i];
    CHECK(same);
}

static void the_game_sounds_its_events(void)
{
    static game g;
    int f, i, events = 0, loud = 0;
    game_init(&g, 1, SCENE_chain2);
    for (f = 0; f < 300; f++) {
        game_events ev = game_step(&g, 0);
        events += ev.sound != SOUND_NONE;
        game_sound(&g, buf);
        for (i = 0; i < SOUND_FRAME; i++) loud += buf[i] != 0;
    }
    CHECK(events > 0);
    CHECK(loud > events * SOUND_FRAME / 2);
}

TEST_SUITE(sound, TEST(silence_is_silent), TEST(the_six_events_sound_different), TEST(a_louder_sound_is_not_cut_off),
           TEST(the_game_sounds_its_events));
