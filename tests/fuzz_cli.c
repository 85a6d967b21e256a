/* fuzz_cli.c: libFuzzer harness for the command-line parser (host/cli.c).
 * The input is split into argv words: a NUL ends a word (so a word may be
 * empty), whitespace separates words too. cli_parse must either succeed with
 * every option inside its documented limits, or fail with one line naming an
 * argument that exists. The parser prints nothing itself. --script-file opens
 * only the fixtures below: its value is looked up by name, and any other
 * value becomes "", which cannot be opened (no /dev/stdin, no /dev/zero). */
#define _GNU_SOURCE   /* memfd_create */
#include "../host/cli.h"
#include "../firmware/scene.h"
#include "../firmware/io.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#define CHECK(cond, ...)                                                       \
    do {                                                                       \
        if (!(cond)) {                                                         \
            fprintf(stderr, "fuzz_cli: " __VA_ARGS__);                         \
            fputc('\n', stderr);                                               \
            abort();                                                           \
        }                                                                      \
    } while (0)

/* Script files by name: files in memory, opened by descriptor. */
static struct {
    const char *name, *text;
    size_t len;
    char path[64];
} fixture[] = {
    { "good", "# a comment\n10 impulse\n20\tnext  # and another\n20 help\r\n", 0, "" },
    { "bad", "10 impulse\n5 next\n", 0, "" },
    { "binary", "1 help\0\n", 8, "" },
    { "long", NULL, 0, "" },   /* a line of 600 characters: too long */
};
#define NFIXTURES (int)(sizeof fixture / sizeof fixture[0])

static void make_fixtures(void)
{
    int k;
    for (k = 0; k < NFIXTURES; k++) {
        int fd = memfd_create(fixture[k].name, 0);
        FILE *f = fd < 0 ? NULL : fdopen(fd, "w");   /* kept open: the path is its descriptor */
        CHECK(f != NULL, "no memory file");
        if (fixture[k].text) fwrite(fixture[k].text, 1, fixture[k].len ? fixture[k].len : strlen(fixture[k].text), f);
        else fprintf(f, "%0600d\n", 0);
        CHECK(fflush(f) == 0, "cannot write a fixture");
        snprintf(fixture[k].path, sizeof fixture[k].path, "/proc/self/fd/%d", fd);
    }
}

static const char *script_path(const char *name)
{
    int k;
    for (k = 0; k < NFIXTURES; k++)
        if (strcmp(name, fixture[k].name) == 0) return fixture[k].path;
    return "";
}

static cli_options o;   /* holds a 512 KB script */

static void check_frames(const cli_frames *l, const char *what)
{
    int k;
    CHECK(l->n >= 0 && l->n <= CLI_MAX_FRAMES, "%s: %d frames", what, l->n);
    for (k = 0; k < l->n; k++)
        CHECK(l->f[k] <= o.frames, "%s: frame %u beyond --frames %u", what, (unsigned)l->f[k],
              (unsigned)o.frames);
}

/* A parse that succeeded: every field within what README and cli.h say. */
static void check_options(int argc, char **argv)
{
    int k, trace_ok = o.trace == NULL, out_ok = strcmp(o.out, ".") == 0;
    /* --help and --version end the parse where they stand: what came
     * before was checked, nothing after was read, and nothing runs. */
    CHECK(o.help == 0 || o.help == 1, "help %d", o.help);
    CHECK(o.version == 0 || o.version == 1, "version %d", o.version);
    if (o.help || o.version) {
        int seen = 0;
        for (k = 1; k < argc; k++)
            seen |= strcmp(argv[k], o.help ? "--help" : "--version") == 0 || (o.help && strcmp(argv[k], "-h") == 0);
        CHECK(seen, "help %d, version %d without the option", o.help, o.version);
        return;
    }
    CHECK(o.keys >= KEYS_KEYBOARD && o.keys <= KEYS_WORDS, "keys %d", o.keys);
    CHECK(o.headless || !o.sound_crc, "--sound-crc without --headless");
    CHECK(o.headless == 0 || o.headless == 1, "headless %d", o.headless);
    CHECK(o.hash == 0 || o.hash == 1, "hash %d", o.hash);
    CHECK(o.headless ? o.frames >= 1 && o.frames <= SCRIPT_MAX_FRAME
                     : o.frames == 0 && !o.hash && !o.trace && !o.shots.n && !o.crcs.n,
          "headless %d with frames %u", o.headless, (unsigned)o.frames);
    CHECK(o.scene >= 0 && o.scene < SCENE_COUNT, "scene %d", o.scene);
    CHECK(o.width >= 1 && o.width <= CLI_MAX_SIZE && o.height >= 1 && o.height <= CLI_MAX_SIZE,
          "size %dx%d", o.width, o.height);
    check_frames(&o.shots, "--screenshot-at");
    check_frames(&o.crcs, "--crc-at");
    CHECK(o.script.n >= 0 && o.script.n <= SCRIPT_MAX_EVENTS, "%d script events", o.script.n);
    for (k = 0; k < o.script.n; k++) {
        const script_event *e = &o.script.ev[k];
        CHECK(e->frame >= 1 && (!o.headless || e->frame <= o.frames), "script frame %u", (unsigned)e->frame);
        CHECK(k == 0 || e[-1].frame <= e->frame, "script frames decrease at event %d", k);
        if (e->kind != SCRIPT_BUTTONS)   /* a drag or a release: the pointer, no button */
            CHECK(e->buttons == 0 && (e->kind == SCRIPT_DRAG || e->kind == SCRIPT_RELEASE), "script event %d: "
                  "pointer event %d with buttons %#x", k, e->kind, (unsigned)e->buttons);
        else
            CHECK(e->buttons != 0 && (e->buttons & (e->buttons - 1)) == 0 && e->buttons <= BTN_SCALE_DOWN,
                  "script buttons %#x", (unsigned)e->buttons);
    }
    for (k = 1; k < argc; k++) {   /* the paths are argument words */
        trace_ok |= o.trace == argv[k];
        out_ok |= o.out == argv[k];
    }
    CHECK(trace_ok && out_ok, "--trace or --out not taken from the arguments");
}

/* A parse that failed: one line, naming an argument 1..argc-1 if any. */
static void check_message(const char *err, int argc)
{
    int n;
    CHECK(err[0] != '\0', "failed without a message");
    CHECK(strchr(err, '\n') == NULL, "message of more than one line: '%s'", err);
    if (sscanf(err, "argument %d:", &n) == 1)
        CHECK(n >= 1 && n < argc, "message names argument %d of %d: '%s'", n, argc - 1, err);
}

static int is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *words = malloc(size + 1), **argv = malloc((size + 3) * sizeof *argv), *w = NULL;
    char err[512];
    size_t i;
    int argc = 1;

    if (!fixture[0].path[0]) make_fixtures();
    argv[0] = "ballspring";
    memcpy(words, data, size);
    for (i = 0; i <= size; i++) {
        char c = i < size ? words[i] : ' ';   /* the end closes the last word */
        if (c == '\0') {                      /* ends a word, even an empty one */
            argv[argc++] = w ? w : &words[i];
            w = NULL;
        } else if (is_space(c)) {
            if (w) argv[argc++] = w;
            words[i] = '\0';
            w = NULL;
        } else if (!w) {
            w = &words[i];
        }
    }
    argv[argc] = NULL;
    for (i = 2; i < (size_t)argc; i++)
        if (strcmp(argv[i - 1], "--script-file") == 0) argv[i] = (char *)script_path(argv[i]);

    err[0] = '\0';
    if (cli_parse(&o, argc, argv, err, sizeof err) == 0) check_options(argc, argv);
    else check_message(err, argc);
    free(argv);
    free(words);
    return 0;
}
