/* script.c: parses button scripts. Every error names the item or line and
 * the column, and the script is left as it was before the failed call. */
#include "script.h"
#include "../firmware/io.h"
#include "../firmware/config.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* The words of the core's button table, in bit order. */
#define BUTTON_WORD(name, word, help) word,
static const char *const names[BUTTON_COUNT] = { BUTTON_TABLE(BUTTON_WORD) };
#undef BUTTON_WORD
#define BUTTON_WORD(name, word, help) " " word
#define BUTTON_WORDS BUTTON_TABLE(BUTTON_WORD) /* " help restart ...", for messages */

uint32_t script_button(const char *name, size_t len)
{
    size_t i;
    for (i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strlen(names[i]) == len && memcmp(names[i], name, len) == 0) return 1u << i;
    return 0;
}

const char *script_button_name(uint32_t bit)
{
    size_t i;
    for (i = 0; i < sizeof names / sizeof names[0]; i++)
        if (bit == 1u << i) return names[i];
    return "?";
}

static void fail(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

/* A coordinate "D[.D...]" (units, up to 9 decimals) at p, within [0, hi]
 * units, as Q16.16 rounded to nearest. Returns the end, or NULL with
 * *decimals set if the only fault was a tenth decimal or more. */
static const char *coordinate(const char *p, const char *end, uint32_t hi, int32_t *q, int *decimals)
{
    uint64_t whole = 0, frac = 0, scale = 1;
    const char *start = p;
    for (; p < end && *p >= '0' && *p <= '9'; p++) {
        whole = whole * 10 + (uint64_t)(*p - '0');
        if (whole > hi) return NULL;
    }
    if (p == start) return NULL;
    if (p < end && *p == '.') {
        const char *d = ++p;
        for (; p < end && *p >= '0' && *p <= '9'; p++) {
            if (scale == 1000000000u) {
                while (p < end && *p >= '0' && *p <= '9') p++;
                *decimals = p == end;
                return NULL;
            }
            frac = frac * 10 + (uint64_t)(*p - '0');
            scale *= 10;
        }
        if (p == d) return NULL;
    }
    whole = whole * 65536 + (frac * 65536 + scale / 2) / scale;
    if (whole > (uint64_t)hi * 65536) return NULL;
    *q = (int32_t)whole;
    return p;
}

/* Parses "F" then ':' or spaces, then a button, "drag X Y" or "release",
 * from p (up to end). Returns 0 or -1 with a message that starts with
 * `where` and gives the column. */
static int parse_event(script *s, const char *p, const char *end, const char *where, const char *line,
                       char *err, size_t errlen)
{
    const char *q = p, *word;
    uint64_t f = 0;
    script_event ev = { 0, 0, SCRIPT_BUTTONS, 0, 0 };
    while (q < end && (*q == ' ' || *q == '\t')) q++;
    p = q; /* columns below point at the frame number itself */
    if (q == end || *q < '0' || *q > '9') {
        fail(err, errlen, "%s, column %d: expected a frame number, found '%.*s'", where,
             (int)(q - line) + 1, (int)(end - q), q);
        return -1;
    }
    for (; q < end && *q >= '0' && *q <= '9'; q++) {
        f = f * 10 + (uint64_t)(*q - '0');
        if (f > SCRIPT_MAX_FRAME) {
            fail(err, errlen, "%s, column %d: frame number is over the limit %u", where,
                 (int)(p - line) + 1, SCRIPT_MAX_FRAME);
            return -1;
        }
    }
    if (f == 0) {
        fail(err, errlen, "%s, column %d: frame 0 is before the first frame (frames start at 1)",
             where, (int)(p - line) + 1);
        return -1;
    }
    /* "F:name" or "F name" (or "F: name"), in a file and inline alike. */
    if (q < end && *q == ':') {
        q++;
        while (q < end && (*q == ' ' || *q == '\t')) q++;
    } else if (q < end && (*q == ' ' || *q == '\t')) {
        while (q < end && (*q == ' ' || *q == '\t')) q++;
    } else {
        fail(err, errlen, "%s, column %d: expected ':' or a space after the frame number", where,
             (int)(q - line) + 1);
        return -1;
    }
    while (end > q && (end[-1] == ' ' || end[-1] == '\t' || end[-1] == '\r')) end--;
    /* A false alarm of the analyzer, which loses through read_line that it
     * writes every byte before the terminator that end is at most: */
    /* NOLINTNEXTLINE(clang-analyzer-core.UndefinedBinaryOperatorResult) */
    for (word = q; q < end && *q != ' ' && *q != '\t'; q++) {}
    if (q - word == 4 && memcmp(word, "drag", 4) == 0) {
        /* drag X Y: the pointer pressed (or moved) at world units (X, Y) */
        int k;
        ev.kind = SCRIPT_DRAG;
        for (k = 0; k < 2; k++) {
            const char *at, *num;
            int decimals = 0;
            if (q == end || (*q != ' ' && *q != '\t')) {
                fail(err, errlen, "%s, column %d: drag wants X and Y in units (drag X Y)", where,
                     (int)(q - line) + 1);
                return -1;
            }
            while (q < end && (*q == ' ' || *q == '\t')) q++;
            num = q;
            while (q < end && *q != ' ' && *q != '\t') q++;
            at = coordinate(num, q, k == 0 ? WORLD_W : WORLD_H, k == 0 ? &ev.x : &ev.y, &decimals);
            if (decimals) {
                fail(err, errlen, "%s, column %d: drag %s '%.*s' has more than 9 decimals (the limit)", where,
                     (int)(num - line) + 1, k == 0 ? "X" : "Y", (int)(q - num), num);
                return -1;
            }
            if (num == q || at != q) {
                fail(err, errlen, "%s, column %d: drag %s '%.*s' is not a number of units from 0 to %d "
                     "(up to 9 decimals)", where, (int)(num - line) + 1, k == 0 ? "X" : "Y",
                     (int)(q - num), num, k == 0 ? WORLD_W : WORLD_H);
                return -1;
            }
        }
        while (q < end && (*q == ' ' || *q == '\t')) q++;
        if (q != end) {
            fail(err, errlen, "%s, column %d: unexpected '%.*s' after drag X Y", where, (int)(q - line) + 1,
                 (int)(end - q), q);
            return -1;
        }
    } else if (q - word == 7 && memcmp(word, "release", 7) == 0 && q == end) {
        ev.kind = SCRIPT_RELEASE;
    } else {
        ev.buttons = script_button(word, (size_t)(end - word));
        if (!ev.buttons) {
            fail(err, errlen, "%s, column %d: unknown button '%.*s' (expected one of%s, or drag X Y, "
                 "release)", where, (int)(word - line) + 1, (int)(end - word), word, BUTTON_WORDS);
            return -1;
        }
    }
    if (s->n > 0 && f < s->ev[s->n - 1].frame) {
        fail(err, errlen, "%s, column %d: frame %u comes before frame %u above it (frames must "
             "not decrease)", where, (int)(p - line) + 1, (unsigned)f,
             (unsigned)s->ev[s->n - 1].frame);
        return -1;
    }
    if (s->n == SCRIPT_MAX_EVENTS) {
        fail(err, errlen, "%s: more than %d events", where, SCRIPT_MAX_EVENTS);
        return -1;
    }
    ev.frame = (uint32_t)f;
    s->ev[s->n++] = ev;
    return 0;
}

int script_parse_inline(script *s, const char *text, char *err, size_t errlen)
{
    const char *p = text;
    int item = 1, n0 = s->n;
    char where[64];
    for (;;) {
        const char *end = strchr(p, ',');
        if (!end) end = p + strlen(p);
        snprintf(where, sizeof where, "--script item %d", item);
        if (parse_event(s, p, end, where, text, err, errlen) < 0) {
            s->n = n0;
            return -1;
        }
        if (!*end) return 0;
        p = end + 1;
        item++;
    }
}

/* Reads one line (without its newline) into buf. Returns its length, -1 at
 * the end of the file, -2 for a line too long, or -3 with *col set to the
 * column of a byte that is not text: a NUL or another control character, a
 * CR before the end of the line, or bytes that are not UTF-8. It stops
 * there, so an endless binary stream (/dev/zero) ends the read at once. */
static int read_line(FILE *f, char *buf, int size, int *col)
{
    int c, n = 0, more = 0, lead = 0; /* UTF-8 bytes still due; where the character began */
    *col = 0;
    while ((c = getc(f)) != EOF && c != '\n') {
        int cont = (c & 0xC0) == 0x80;
        int never = (c < 32 && c != '\t' && c != '\r') || c == 127 || c == 0xC0 || c == 0xC1 || c > 0xF4;
        if (n == size - 1) return -2;
        buf[n++] = (char)c;
        if (n > 1 && buf[n - 2] == '\r') *col = n - 1;
        else if (cont != (more > 0)) *col = cont ? n : lead; /* stray, or the character cut short */
        else if (never) *col = n;
        if (*col) return -3;
        if (cont) {
            more--;
        } else {
            more = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
            lead = n;
        }
    }
    if (more > 0) {
        *col = lead;
        return -3;
    }
    if (c == EOF && n == 0) return -1;
    buf[n] = '\0';
    return n;
}

int script_parse_file(script *s, const char *path, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    char line[512], where[600];
    int lineno = 0, n0 = s->n, len, col;
    if (!f) {
        fail(err, errlen, "cannot read script file %s: %s", path, strerror(errno));
        return -1;
    }
    while ((len = read_line(f, line, (int)sizeof line, &col)) != -1) {
        char *p = line, *hash;
        lineno++;
        snprintf(where, sizeof where, "%s:%d", path, lineno);
        /* A UTF-8 byte-order mark (some editors write one) is not part of
         * the first line; columns count from after it. */
        if (lineno == 1 && len >= 3 && memcmp(line, "\xEF\xBB\xBF", 3) == 0) {
            memmove(line, line + 3, (size_t)len - 2);
            len -= 3;
        }
        if (len == -2) {
            fail(err, errlen, "%s: line longer than %d characters", where, (int)sizeof line - 1);
            goto bad;
        }
        if (len == -3) {
            fail(err, errlen, "%s, column %d: byte 0x%02x is not text (a binary file?)", where, col,
                 (unsigned char)line[col - 1]);
            goto bad;
        }
        hash = strchr(line, '#');
        if (hash) *hash = '\0';
        while (*p == ' ' || *p == '\t' || *p == '\r') p++;
        if (!*p) continue;
        if (parse_event(s, line, line + strlen(line), where, line, err, errlen) < 0) goto bad;
    }
    if (ferror(f)) {
        fail(err, errlen, "cannot read script file %s: %s", path, strerror(errno));
        goto bad;
    }
    fclose(f);
    return 0;
bad:
    fclose(f);
    s->n = n0;
    return -1;
}

script_step script_at(script *s, uint32_t f)
{
    script_step st = { 0, SCRIPT_BUTTONS, 0, 0 };
    while (s->next < s->n && s->ev[s->next].frame < f) s->next++;
    for (; s->next < s->n && s->ev[s->next].frame == f; s->next++) {
        const script_event *e = &s->ev[s->next];
        st.buttons |= e->buttons;
        if (e->kind != SCRIPT_BUTTONS) {
            /* the last pointer event of the frame is where it ends up */
            st.pointer = e->kind;
            st.x = e->x;
            st.y = e->y;
        }
    }
    return st;
}
