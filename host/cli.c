/* cli.c: command-line parsing for the host program. Numbers are checked
 * digit by digit (no silent wrap-around), and every message says which
 * argument was wrong. */
#include "cli.h"
#include "../firmware/scene.h"
#include "../firmware/io.h"
#include "../firmware/sound.h"
#include "wav.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static int fail(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
    return -1;
}

/* A decimal number in [lo, hi] from s up to the character `stop`; *end set. */
static int number(const char *s, char stop, uint64_t lo, uint64_t hi, uint64_t *v, const char **end)
{
    uint64_t x = 0;
    const char *p = s;
    if (*p < '0' || *p > '9') return -1;
    for (; *p >= '0' && *p <= '9'; p++) {
        x = x * 10 + (uint64_t)(*p - '0');
        if (x > hi) return -1;
    }
    if (*p != stop || x < lo) return -1;
    *v = x;
    if (end) *end = p;
    return 0;
}

/* Appends "F[,F...]" (the value of option `name`, argument i) to l. */
static int frames(cli_frames *l, const char *name, int i, const char *v, char *err, size_t errlen)
{
    const char *p = v;
    int item = 1;
    for (;;) {
        const char *e = strchr(p, ',');
        uint64_t x;
        if (l->n == CLI_MAX_FRAMES)
            return fail(err, errlen, "argument %d: %s lists more than %d frames", i, name, CLI_MAX_FRAMES);
        if (number(p, e ? ',' : '\0', 0, SCRIPT_MAX_FRAME, &x, NULL) < 0)
            return fail(err, errlen, "argument %d: %s item %d '%.*s' is not a frame number from 0 to %u", i,
                        name, item, e ? (int)(e - p) : (int)strlen(p), p, SCRIPT_MAX_FRAME);
        if (l->n > 0 && x < l->f[l->n - 1])
            return fail(err, errlen, "argument %d: %s item %d: frame %u comes before frame %u (frames must "
                        "not decrease)", i, name, item, (unsigned)x, (unsigned)l->f[l->n - 1]);
        l->f[l->n++] = (uint32_t)x;
        if (!e) return 0;
        p = e + 1;
        item++;
    }
}

#define SCENE_NAME(id, label, shape, n) #id,
static const char *const scene_names[SCENE_COUNT] = { SCENE_TABLE(SCENE_NAME) };
#undef SCENE_NAME
#define SCENE_NAME(id, label, shape, n) " " #id
#define SCENE_NAMES SCENE_TABLE(SCENE_NAME) /* " chain2 chain3 ...", for messages */
#define BUTTON_WORD(name, word, help) word " "
#define BUTTON_WORDS BUTTON_TABLE(BUTTON_WORD)

int cli_parse(cli_options *o, int argc, char **argv, char *err, size_t errlen)
{
    int i;
    o->headless = 0;
    o->frames = 0;
    o->scene = SCENE_chain2;
    o->seed = 1;
    o->hash = 0;
    o->redraw_full = 0;
    o->trace = NULL;
    o->out = ".";
    o->shots.n = 0;
    o->crcs.n = 0;
    o->width = 640;
    o->height = 480;
    o->gray4 = 0;
    o->keys = KEYS_KEYBOARD;
    o->scalar = CLI_Q16;
    o->quiet = 0;
    o->sound_out = NULL;
    o->sound_crc = 0;
    o->help = 0;
    o->version = 0;
    o->script.n = 0;
    o->script.next = 0;

    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        uint64_t x;
        int takes = strcmp(a, "--frames") == 0 || strcmp(a, "--scene") == 0 ||
                    strcmp(a, "--seed") == 0 || strcmp(a, "--script") == 0 ||
                    strcmp(a, "--script-file") == 0 || strcmp(a, "--trace") == 0 ||
                    strcmp(a, "--screenshot-at") == 0 || strcmp(a, "--crc-at") == 0 ||
                    strcmp(a, "--out") == 0 || strcmp(a, "--redraw") == 0 ||
                    strcmp(a, "--size") == 0 || strcmp(a, "--sound-out") == 0 ||
                    strcmp(a, "--keys") == 0 || strcmp(a, "--scalar") == 0;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            o->help = 1;
            return 0;
        }
        if (strcmp(a, "--version") == 0) {
            o->version = 1;
            return 0;
        }
        if (takes && !v) return fail(err, errlen, "argument %d: %s needs a value", i, a);
        if (strcmp(a, "--quiet") == 0) {
            o->quiet = 1;
            continue;
        }
        if (strcmp(a, "--sound-crc") == 0) {
            o->sound_crc = 1;
            continue;
        }
        if (strcmp(a, "--headless") == 0) {
            o->headless = 1;
            continue;
        }
        if (strcmp(a, "--hash") == 0) {
            o->hash = 1;
            continue;
        }
        if (strcmp(a, "--gray4") == 0) {
            if (o->gray4) return fail(err, errlen, "argument %d: --gray4 given twice", i);
            o->gray4 = 1;
            continue;
        }
        if (!takes) return fail(err, errlen, "argument %d: unknown option '%s' (see --help)", i, a);
        i++;
        if (strcmp(a, "--frames") == 0) {
            if (number(v, '\0', 1, SCRIPT_MAX_FRAME, &x, NULL) < 0)
                return fail(err, errlen, "argument %d: --frames '%s' is not a whole number from 1 to %u",
                            i, v, SCRIPT_MAX_FRAME);
            o->frames = (uint32_t)x;
        } else if (strcmp(a, "--seed") == 0) {
            if (number(v, '\0', 0, UINT32_MAX, &x, NULL) < 0)
                return fail(err, errlen, "argument %d: --seed '%s' is not a whole number from 0 to %u",
                            i, v, UINT32_MAX);
            o->seed = (uint32_t)x;
        } else if (strcmp(a, "--scene") == 0) {
            int s;
            for (s = 0; s < SCENE_COUNT && strcmp(v, scene_names[s]) != 0; s++) {}
            if (s == SCENE_COUNT)
                return fail(err, errlen, "argument %d: unknown scene '%s' (expected%s)", i, v,
                            SCENE_NAMES);
            o->scene = s;
        } else if (strcmp(a, "--script") == 0) {
            char msg[400];
            if (script_parse_inline(&o->script, v, msg, sizeof msg) < 0)
                return fail(err, errlen, "argument %d: %s", i, msg);
        } else if (strcmp(a, "--script-file") == 0) {
            char msg[800];
            if (script_parse_file(&o->script, v, msg, sizeof msg) < 0)
                return fail(err, errlen, "argument %d: %s", i, msg);
        } else if (strcmp(a, "--trace") == 0) {
            o->trace = v;
        } else if (strcmp(a, "--out") == 0) {
            o->out = v;
        } else if (strcmp(a, "--keys") == 0) {
            static const char *const kinds[] = { [KEYS_KEYBOARD] = "keyboard", [KEYS_GAMEPAD] = "gamepad",
                                                 [KEYS_WORDS] = "words" };
            int k;
            for (k = 0; k < 3 && strcmp(v, kinds[k]) != 0; k++) {}
            if (k == 3)
                return fail(err, errlen, "argument %d: --keys '%s' is not keyboard, gamepad or words", i, v);
            o->keys = k;
        } else if (strcmp(a, "--scalar") == 0) {
            static const char *const kinds[] = { [CLI_Q16] = "q16", [CLI_FLOAT] = "float", [CLI_DOUBLE] = "double" };
            int k;
            for (k = 0; k < 3 && strcmp(v, kinds[k]) != 0; k++) {}
            if (k == 3)
                return fail(err, errlen, "argument %d: --scalar '%s' is not q16, float or double", i, v);
            o->scalar = k;
        } else if (strcmp(a, "--sound-out") == 0) {
            o->sound_out = v;
        } else if (strcmp(a, "--redraw") == 0) {
            if (strcmp(v, "full") != 0 && strcmp(v, "changed") != 0)
                return fail(err, errlen, "argument %d: --redraw '%s' is not 'full' or 'changed'", i, v);
            o->redraw_full = strcmp(v, "full") == 0;
        } else if (strcmp(a, "--size") == 0) {
            const char *p;
            uint64_t w, h;
            if (number(v, 'x', 1, CLI_MAX_SIZE, &w, &p) < 0 || number(p + 1, '\0', 1, CLI_MAX_SIZE, &h, NULL) < 0)
                return fail(err, errlen, "argument %d: --size '%s' is not WxH with each side from 1 to %d",
                            i, v, CLI_MAX_SIZE);
            o->width = (int)w;
            o->height = (int)h;
        } else if (frames(strcmp(a, "--crc-at") == 0 ? &o->crcs : &o->shots, a, i, v, err, errlen) < 0) {
            return -1;
        }
    }
    if (o->headless && o->frames == 0)
        return fail(err, errlen, "--headless needs --frames N");
    if (!o->headless && (o->frames || o->hash || o->trace || o->shots.n || o->crcs.n || o->sound_crc))
        return fail(err, errlen, "--frames, --hash, --trace, --screenshot-at, --crc-at and --sound-crc need "
                    "--headless");
    if (o->headless) {
        int k, shoots = o->shots.n > 0;
        for (k = 0; k < o->script.n; k++)
            if (o->script.ev[k].buttons & BTN_SCREENSHOT) shoots = 1;
        if (o->gray4 && !shoots)
            return fail(err, errlen, "--gray4 changes screenshots, and this run takes none (add "
                        "--screenshot-at F or a scripted screenshot)");
        if (o->sound_out && (uint64_t)o->frames * SOUND_FRAME > WAV_MAX_SAMPLES)
            return fail(err, errlen, "--sound-out with --frames %u: a WAV file holds at most 4 GiB, %u frames "
                        "of sound (its header's sizes are 32-bit)", o->frames,
                        (unsigned)(WAV_MAX_SAMPLES / SOUND_FRAME));
        if (o->script.n > 0 && o->script.ev[o->script.n - 1].frame > o->frames)
            return fail(err, errlen, "script frame %u is beyond --frames %u",
                        o->script.ev[o->script.n - 1].frame, o->frames);
        for (k = 0; k < o->shots.n; k++)
            if (o->shots.f[k] > o->frames)
                return fail(err, errlen, "--screenshot-at frame %u is beyond --frames %u", o->shots.f[k], o->frames);
        for (k = 0; k < o->crcs.n; k++)
            if (o->crcs.f[k] > o->frames)
                return fail(err, errlen, "--crc-at frame %u is beyond --frames %u", o->crcs.f[k], o->frames);
    }
    return 0;
}

void cli_usage(FILE *f)
{
#define BUTTON_DOES(name, word, does) does,
    static const char *const does[BUTTON_COUNT] = { BUTTON_TABLE(BUTTON_DOES) };
#undef BUTTON_DOES
#define KEY_NAME(name, keyboard, gamepad) [BUTTON_INDEX_##name] = (keyboard),
    static const char *const keys[BUTTON_COUNT] = { KEY_TABLE(KEY_NAME) };
#undef KEY_NAME
    int i;
    fprintf(f,
            "usage: ballspring [OPTION...]        the toy, live in the terminal (q quits)\n"
            "       ballspring --headless --frames N [OPTION...]   a run without the terminal\n"
            "\n"
            "  --scene NAME         the first body:%s (default chain2)\n"
            "  --seed S             the random seed, 0 to %u (default 1)\n"
            "  --size WxH           screenshots and CRCs, each side 1 to %d (default 640x480)\n"
            "  --out DIR            where screenshots go (default ., the current directory)\n"
            "  --sound-out FILE     write the sound as a WAV file (16-bit mono, %d Hz)\n"
            "  --headless           no terminal: run frames 1 to N as fast as possible\n"
            "  --frames N           with --headless: how many, 1 to %u\n"
            "  --script \"F:button,...\"  press a button at frame F (or \"F button\"); buttons:\n"
            "                       %s\n"
            "                       and drag X Y, release (the pointer, world units,\n"
            "                       up to 9 decimals)\n"
            "  --script-file FILE   the same, one \"F button\" a line, # comments\n"
            "  --trace FILE         headless: CSV frame,body,point,x,y,r for frames 0 to N\n"
            "  --hash               headless: print hash XXXXXXXX, the state's FNV-1a\n"
            "  --screenshot-at F,.. headless: DIR/frame-FFFFFF.png after frame F (0 to N)\n"
            "  --crc-at F,...       headless: print crc F XXXXXXXX, the frame's CRC-32\n"
            "  --sound-crc          headless: print sound XXXXXXXX, the samples' CRC-32\n"
            "  --gray4              PNGs in the 16 greys of a board's panel\n"
            "  --keys KIND          the keys the help names in pictures: keyboard (default),\n"
            "                       gamepad (the Stellaris board's) or words (script words)\n"
            "  --scalar KIND        the core's arithmetic: q16 (Q16.16, default, as the\n"
            "                       boards run it), float or double\n"
            "  --redraw full|changed  draw every frame whole, or what changed (default)\n"
            "  --quiet              no summary line on stderr after a headless run\n"
            "  --help, --version    print this, or the version, and exit\n"
            "\n"
            "Bad arguments exit 2. The keys, live:\n",
            SCENE_NAMES, UINT32_MAX, CLI_MAX_SIZE, SOUND_RATE, SCRIPT_MAX_FRAME, BUTTON_WORDS);
    for (i = 0; i < BUTTON_COUNT; i++) fprintf(f, "  %-13s%s\n", keys[i], does[i]);
    fprintf(f, "  %-13s%s\n", "mouse", "grab a ball, throw it");
    fprintf(f, "  %-13s%s\n", "s", "pause, go on");
    fprintf(f, "  %-13s%s\n", ".", "one step (while paused)");
}
