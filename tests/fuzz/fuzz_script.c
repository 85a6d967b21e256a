/* fuzz_script.c: libFuzzer harness for the button-script parser (host/script.c).
 * The input is parsed as an inline --script text (up to its first NUL), then
 * as a script file appended to the same script. Each parse either succeeds,
 * adding events whose frames are 1..SCRIPT_MAX_FRAME, never decrease and hold
 * one known button, or fails with a message that starts with where it failed
 * (the item, or the file and line) and leaves the script as it was. Last,
 * script_at must return what the events say, frame by frame. */
#define _GNU_SOURCE   /* memfd_create */
#include "../../host/script.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#define CHECK(cond, ...)                                                       \
    do {                                                                       \
        if (!(cond)) {                                                         \
            fprintf(stderr, "fuzz_script: " __VA_ARGS__);                      \
            fputc('\n', stderr);                                               \
            abort();                                                           \
        }                                                                      \
    } while (0)

static script s;   /* 512 KB: too big for the stack */

/* The events from `from` on are sorted by frame, in range, each one known
 * button or a pointer event (a drag inside the window, a release). */
static void check_events(int from)
{
    int i;
    CHECK(s.n >= 0 && s.n <= SCRIPT_MAX_EVENTS, "%d events", s.n);
    for (i = from; i < s.n; i++) {
        uint32_t b = s.ev[i].buttons;
        CHECK(s.ev[i].frame >= 1 && s.ev[i].frame <= SCRIPT_MAX_FRAME, "event %d: frame %u", i,
              (unsigned)s.ev[i].frame);
        CHECK(i == 0 || s.ev[i - 1].frame <= s.ev[i].frame, "event %d: frame %u after %u", i,
              (unsigned)s.ev[i].frame, (unsigned)s.ev[i - 1].frame);
        if (s.ev[i].kind != SCRIPT_BUTTONS) {
            CHECK(b == 0 && (s.ev[i].kind == SCRIPT_RELEASE ||
                             (s.ev[i].x >= 0 && s.ev[i].x <= 1024 * 65536 && s.ev[i].y >= 0 &&
                              s.ev[i].y <= 768 * 65536)),
                  "event %d: pointer event %d at %d, %d with buttons %#x", i, s.ev[i].kind, s.ev[i].x, s.ev[i].y,
                  (unsigned)b);
            continue;
        }
        CHECK(b != 0 && (b & (b - 1)) == 0 && strcmp(script_button_name(b), "?") != 0,
              "event %d: buttons %#x", i, (unsigned)b);
        CHECK(script_button(script_button_name(b), strlen(script_button_name(b))) == b,
              "event %d: button name round trip", i);
    }
}

/* A failed parse: a message that starts with `where`, and no events added. */
static void check_failure(const char *err, const char *where, int n0)
{
    CHECK(err[0] != '\0', "failed without a message");
    CHECK(strncmp(err, where, strlen(where)) == 0, "message '%s' does not start with '%s'", err, where);
    CHECK(s.n == n0, "failed parse left %d events, had %d", s.n, n0);
}

/* The file the script parser reads: a file in memory, named by its
 * descriptor, so no run touches the disk or leaves anything behind. */
static int fd = -1;
static char path[64];

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char err[256], where[80];
    char *text = malloc(size + 1);   /* exactly sized, for ASan */
    uint32_t f, last;
    int i, n0;

    if (fd < 0) {
        fd = memfd_create("fuzz_script", 0);
        CHECK(fd >= 0, "no memory file");
        snprintf(path, sizeof path, "/proc/self/fd/%d", fd);
    }
    memcpy(text, data, size);
    text[size] = '\0';
    s.n = 0;
    s.next = 0;

    err[0] = '\0';
    if (script_parse_inline(&s, text, err, sizeof err) == 0) check_events(0);
    else check_failure(err, "--script item ", 0);

    CHECK(ftruncate(fd, 0) == 0 && pwrite(fd, data, size, 0) == (ssize_t)size, "cannot write the file");
    n0 = s.n;
    err[0] = '\0';
    snprintf(where, sizeof where, "%s:", path);
    if (script_parse_file(&s, path, err, sizeof err) == 0) check_events(n0 > 0 ? n0 - 1 : 0);
    else check_failure(err, where, n0);

    /* Each frame with events: the OR of their buttons; the frame before it,
     * if it has none, nothing. Frames are asked in increasing order. */
    for (i = 0, last = 0; i < s.n; last = f) {
        uint32_t want = 0;
        script_step st;
        int pointer = SCRIPT_BUTTONS;
        f = s.ev[i].frame;
        if (f - 1 > last) {
            st = script_at(&s, f - 1);
            CHECK(st.buttons == 0 && st.pointer == SCRIPT_BUTTONS, "frame %u: events without events", f - 1);
        }
        for (; i < s.n && s.ev[i].frame == f; i++) {
            want |= s.ev[i].buttons;
            if (s.ev[i].kind != SCRIPT_BUTTONS) pointer = s.ev[i].kind;
        }
        st = script_at(&s, f);
        CHECK(st.buttons == want && st.pointer == pointer, "frame %u: events other than the script's", f);
    }
    free(text);
    return 0;
}
