/* term.c - PC host terminal front end: raw-mode keyboard and mouse to logical
 * buttons and a pointer, and flicker-free drawing of an RGB565 framebuffer
 * in colour half blocks (24-bit, or xterm's 256), centred, with text over it. */

/* termios extras, sigaction and TIOCGWINSZ are POSIX/BSD, not ISO C. */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE

#include "term.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

/* Enter: alternate screen so the user's scrollback survives, hidden cursor,
 * autowrap off so writing the last column (or the bottom-right cell) can never
 * scroll the screen, mouse reports of presses, drags and releases (1000,
 * 1002) in SGR form (1006, which terminals without it ignore), then a clean
 * page. */
static const char SEQ_ENTER[] =
    "\x1b[?1049h\x1b[?25l\x1b[?7l\x1b[?1000h\x1b[?1002h\x1b[?1006h\x1b[0m\x1b[2J\x1b[H";
/* Leave: a leading ESC aborts any escape sequence a signal cut in half, end
 * any synchronized-update block, then undo SEQ_ENTER in reverse. */
static const char SEQ_LEAVE[] =
    "\x1b\x1b[?2026l\x1b[0m\x1b[?1006l\x1b[?1002l\x1b[?1000l\x1b[?7h\x1b[?25h\x1b[?1049l";

/* Signals whose default action would kill us with the terminal still raw:
 * the asked-for ends, SIGPIPE (a --sound-out FIFO's reader gone), and the
 * faults (SIGABRT from a failed check among them). */
static const int EXIT_SIGNALS[] = { SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE,
                                    SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL };
#define N_EXIT_SIGNALS ((int)(sizeof EXIT_SIGNALS / sizeof EXIT_SIGNALS[0]))

/* Everything below is touched from signal handlers, hence sig_atomic_t for
 * the flags; the termios and sigaction copies are only written while the
 * relevant signals are blocked. */
static volatile sig_atomic_t g_active;    /* terminal is in our mode */
static volatile sig_atomic_t g_redraw;    /* screen content is unknown: clear before next frame */
static struct termios g_saved_tio;        /* settings to restore */
static struct sigaction g_old_exit[N_EXIT_SIGNALS];
static struct sigaction g_old_winch;
static struct sigaction g_old_tstp;
static int g_atexit_done;

/* Input bytes of an escape sequence that was cut off at the end of a read;
 * kept for one more call in case the rest is still in flight. */
#define CARRY_MAX 32
static unsigned char g_carry[CARRY_MAX];
static int g_carry_len;

/* Frame buffer for term_draw, grown on demand and kept for reuse. It is never
 * freed in term_close because that must stay async-signal-safe; it remains
 * reachable, so LeakSanitizer does not report it. */
static char *g_frame;
static size_t g_frame_cap;
static int g_last_cols = -1, g_last_rows = -1, g_last_w = -1, g_last_h = -1;
/* What each cell shows now (colours of its upper and lower half, packed by
 * cell_of), so that a frame sends only the cells that changed; and the
 * status line last sent. */
static uint32_t *g_cells;
static size_t g_cells_cap;
static char *g_status;
static size_t g_status_cap;
static long long g_bytes;                   /* written, for term_bytes_written */
static int g_truecolor = 1;                 /* 24-bit colour, else xterm's 256 */
static int g_ox, g_oy;                      /* the picture's top-left cell */
/* The text over the picture (term_set_text), whether it changed since it
 * was drawn, and the box it was last drawn in (cells: x, y, w, h). */
#define TEXT_LINES 24
#define TEXT_CHARS 80
static char g_text[TEXT_LINES][TEXT_CHARS];
static int g_ntext, g_text_dirty;
static int g_box[4];

/* write() the whole buffer, retrying on EINTR (SIGWINCH can interrupt) and
 * partial writes; gives up silently on real errors such as a hung-up tty. */
static void write_all(const char *p, size_t n)
{
    while (n > 0) {
        ssize_t r = write(STDOUT_FILENO, p, n);
        if (r < 0) {
            if (errno == EINTR)
                continue;
            return;
        }
        p += r;
        n -= (size_t)r;
    }
}

/* Raw variant of the given settings. ISIG stays on on purpose so Ctrl-C still
 * raises SIGINT and goes through the restoring handler; ICRNL is off so Enter
 * arrives as '\r'; IXON is off so Ctrl-S cannot freeze the output; OPOST stays
 * on so anything printed to stderr still gets sane newlines. VMIN=VTIME=0
 * makes read() return at once with whatever is there. */
static struct termios raw_from(const struct termios *orig)
{
    struct termios t = *orig;
    t.c_lflag &= ~(tcflag_t)(ECHO | ICANON | IEXTEN);
    t.c_iflag &= ~(tcflag_t)(IXON | ICRNL | INLCR | IGNCR | ISTRIP);
    t.c_cc[VMIN] = 0;
    t.c_cc[VTIME] = 0;
    return t;
}

/* Mask of every signal we handle, so setup and teardown are never
 * interrupted half-way by one of our own handlers. */
static void our_signals(sigset_t *set)
{
    int i;
    sigemptyset(set);
    for (i = 0; i < N_EXIT_SIGNALS; i++)
        sigaddset(set, EXIT_SIGNALS[i]);
    sigaddset(set, SIGWINCH);
    sigaddset(set, SIGTSTP);
}

/* Restores the terminal, and with it the handlers that were there before
 * term_open (the program's, which remove its temporaries, or the default),
 * then raises the signal again: blocked while this handler runs, it is
 * taken by those as soon as this returns, so the program ends as the
 * signal says (its status 128 + the signal's number). */
static void on_exit_signal(int sig)
{
    term_close();
    raise(sig);
}

/* A sanitizer that stops the program does not raise a signal: it calls
 * back before it exits, and the terminal is restored there too. */
#if defined(__SANITIZE_ADDRESS__)
#define TERM_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define TERM_SANITIZED 1
#endif
#endif
#ifdef TERM_SANITIZED
void __sanitizer_set_death_callback(void (*callback)(void));
#endif

static void on_winch(int sig)
{
    (void)sig;
    /* term_size asks the kernel each time, so only the stale screen needs
     * handling: the next term_draw clears once. */
    g_redraw = 1;
}

static void on_tstp(int sig)
{
    int saved_errno = errno;
    struct sigaction dfl, mine;
    struct termios raw;
    sigset_t set;

    (void)sig;
    if (!g_active) {
        errno = saved_errno;
        return;
    }
    /* Hand the shell a normal terminal while we are stopped. */
    write_all(SEQ_LEAVE, sizeof SEQ_LEAVE - 1);
    tcsetattr(STDIN_FILENO, TCSADRAIN, &g_saved_tio);

    /* Stop for real: default action, unblock (we are inside its handler),
     * re-raise. Execution resumes here after SIGCONT. */
    memset(&dfl, 0, sizeof dfl);
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(SIGTSTP, &dfl, &mine);
    sigemptyset(&set);
    sigaddset(&set, SIGTSTP);
    sigprocmask(SIG_UNBLOCK, &set, NULL);
    raise(SIGTSTP);
    sigprocmask(SIG_BLOCK, &set, NULL);
    sigaction(SIGTSTP, &mine, NULL);

    /* The user may have changed settings with stty meanwhile; those become
     * the ones restored at exit. */
    tcgetattr(STDIN_FILENO, &g_saved_tio);
    raw = raw_from(&g_saved_tio);
    tcsetattr(STDIN_FILENO, TCSADRAIN, &raw);
    write_all(SEQ_ENTER, sizeof SEQ_ENTER - 1);
    g_redraw = 1;
    errno = saved_errno;
}

static void set_err(char *err, unsigned long errlen, const char *msg, int e)
{
    if (err == NULL || errlen == 0)
        return;
    if (e != 0)
        snprintf(err, (size_t)errlen, "%s: %s", msg, strerror(e));
    else
        snprintf(err, (size_t)errlen, "%s", msg);
}

int term_open(char *err, unsigned long errlen)
{
    sigset_t block, prev;
    struct sigaction sa;
    struct termios raw;
    int i;

    if (g_active)
        return 0;
    if (!isatty(STDIN_FILENO)) {
        set_err(err, errlen, "term: stdin is not a terminal", 0);
        return -1;
    }
    if (!isatty(STDOUT_FILENO)) {
        set_err(err, errlen, "term: stdout is not a terminal", 0);
        return -1;
    }

    g_truecolor = term_truecolor(getenv("COLORTERM"), getenv("TERM"));

    /* Until everything is in place a signal would find a half-set-up state;
     * blocked signals are simply delivered once we unblock at the end. */
    our_signals(&block);
    sigprocmask(SIG_BLOCK, &block, &prev);

    if (tcgetattr(STDIN_FILENO, &g_saved_tio) != 0) {
        set_err(err, errlen, "term: tcgetattr", errno);
        sigprocmask(SIG_SETMASK, &prev, NULL);
        return -1;
    }
    raw = raw_from(&g_saved_tio);
    if (tcsetattr(STDIN_FILENO, TCSAFLUSH, &raw) != 0) {
        set_err(err, errlen, "term: tcsetattr", errno);
        sigprocmask(SIG_SETMASK, &prev, NULL);
        return -1;
    }

    memset(&sa, 0, sizeof sa);
    /* Block all our signals inside any handler so e.g. SIGTERM cannot
     * interrupt the SIGINT restore. */
    sa.sa_mask = block;
    sa.sa_handler = on_exit_signal;
    for (i = 0; i < N_EXIT_SIGNALS; i++) {
        sigaction(EXIT_SIGNALS[i], NULL, &g_old_exit[i]);
        /* Ignored when we came (nohup): left ignored. */
        if (g_old_exit[i].sa_handler != SIG_IGN)
            sigaction(EXIT_SIGNALS[i], &sa, NULL);
    }
    /* SA_RESTART so a resize does not make the caller's read()/write() fail. */
    sa.sa_flags = SA_RESTART;
    sa.sa_handler = on_winch;
    sigaction(SIGWINCH, &sa, &g_old_winch);
    sa.sa_handler = on_tstp;
    sigaction(SIGTSTP, &sa, &g_old_tstp);

    if (!g_atexit_done) {
        /* Covers a normal exit() or return from main without term_close. */
        atexit(term_close);
#ifdef TERM_SANITIZED
        __sanitizer_set_death_callback(term_close);
#endif
        g_atexit_done = 1;
    }

    write_all(SEQ_ENTER, sizeof SEQ_ENTER - 1);
    g_carry_len = 0;
    g_redraw = 1;
    g_active = 1;
    sigprocmask(SIG_SETMASK, &prev, NULL);
    return 0;
}

void term_close(void)
{
    sigset_t block, prev;
    int i;

    /* Blocking first makes the check-and-clear of g_active atomic with
     * respect to our handlers, so restoring never runs twice or half. */
    our_signals(&block);
    sigprocmask(SIG_BLOCK, &block, &prev);
    if (g_active) {
        g_active = 0;
        write_all(SEQ_LEAVE, sizeof SEQ_LEAVE - 1);
        /* TCSAFLUSH drops keys typed but never read, so they do not spill
         * into the shell after we exit. */
        tcsetattr(STDIN_FILENO, TCSAFLUSH, &g_saved_tio);
        for (i = 0; i < N_EXIT_SIGNALS; i++)
            sigaction(EXIT_SIGNALS[i], &g_old_exit[i], NULL);
        sigaction(SIGWINCH, &g_old_winch, NULL);
        sigaction(SIGTSTP, &g_old_tstp, NULL);
    }
    sigprocmask(SIG_SETMASK, &prev, NULL);
}

void term_size(int *cols, int *rows)
{
    struct winsize ws;
    int c = 80, r = 24;

    /* Asking every time (instead of caching on SIGWINCH) means a resize is
     * picked up by the very next call with no race against the handler. */
    if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0 && ws.ws_row > 0) {
        c = ws.ws_col;
        r = ws.ws_row;
    }
    if (cols)
        *cols = c;
    if (rows)
        *rows = r;
}

/* First numeric parameter of a CSI sequence, or -1 if it has none. Held
 * at CSI_PARAM_MAX, as map_mouse holds its numbers, so that any run of
 * digits typed or pasted is one key code no key has. */
#define CSI_PARAM_MAX 100000
static int csi_first_param(const unsigned char *p, int n)
{
    int v = -1, i;
    for (i = 0; i < n && p[i] >= '0' && p[i] <= '9'; i++)
        v = v >= CSI_PARAM_MAX ? CSI_PARAM_MAX : (v < 0 ? 0 : v) * 10 + (p[i] - '0');
    return v;
}

/* An SGR mouse report, ESC [ < b ; x ; y M (pressed, or moved while
 * pressed) or m (released), into in; anything else of the form (other
 * buttons, the wheel, missing numbers) is ignored. */
static void map_mouse(const unsigned char *params, int np, unsigned char fin, term_input *in)
{
    int v[3] = { 0, 0, 0 }, k = 0, digits = 0, i;
    for (i = 1; i < np; i++) {
        if (params[i] >= '0' && params[i] <= '9') {
            if (v[k] > 100000)
                return;
            v[k] = v[k] * 10 + (params[i] - '0');
            digits++;
        } else if (params[i] == ';' && digits > 0 && k < 2) {
            k++;
            digits = 0;
        } else {
            return;
        }
    }
    if (k != 2 || digits == 0 || v[1] < 1 || v[2] < 1)
        return;
    /* The left button only: 0 pressed, 32 moved with it held. */
    if ((v[0] & ~32) != 0)
        return;
    in->mouse = 1;
    in->col = v[1] - 1;
    in->row = v[2] - 1;
    if (fin == 'M') {
        in->down = 1;
    } else {
        in->down = 0;
        in->released = 1;
    }
}

/* A key by its name in the key map (io.h KEY_TABLE, whose names are the
 * browser's): its button, or the loop's or a setting's action, into in. */
static void press(term_input *in, const char *name)
{
    static const key_row rows[KEY_ROWS] = { KEY_TABLE(KEY_ROW) };
    int i;
    if (!name) return;
    for (i = 0; i < KEY_ROWS && strcmp(rows[i].key, name) != 0; i++) {}
    if (i == KEY_ROWS) return;
    switch ((key_kind)rows[i].kind) {
    case KEY_BUTTON: in->buttons |= 1u << rows[i].index; break;
    case KEY_LOOP:
        if (rows[i].index == LOOP_PAUSE) in->pause++;
        else if (rows[i].index == LOOP_STEP) in->step++;
        else in->defaults++;
        break;
    case KEY_LESS: in->setting[rows[i].index]--; break;
    case KEY_MORE: in->setting[rows[i].index]++; break;
    }
}

/* The name of the key a CSI sequence reports, or NULL. */
static const char *map_csi(const unsigned char *params, int np, unsigned char fin)
{
    int p1 = csi_first_param(params, np);

    /* Modifier variants (ESC [ 1 ; 2 A for Shift-Up, ...) map like the plain key. */
    switch (fin) {
    case 'A':
        return "ArrowUp";
    case 'B':
        return "ArrowDown";
    case '~':
        return p1 == 11 ? "F1" : NULL;
    case 'P':
        /* xterm reports modified F1 as ESC [ 1 ; m P. */
        return (p1 == 1 || p1 < 0) ? "F1" : NULL;
    default:
        return NULL;
    }
}

/* The name of the key a byte is (a printable character is its own), or
 * NULL. */
static const char *map_byte(unsigned char c)
{
    static char one[2];
    if (c == 0x7f || c == 0x08) return "Backspace";
    if (c == '\r' || c == '\n') return "Enter";
    if (c < 0x20 || c > 0x7e) return NULL;
    one[0] = (char)c;
    one[1] = '\0';
    return one;
}

/* Decodes the escape sequence at b[0] (b[0] == ESC, n >= 2, b[1] is '[' or
 * 'O'). Returns the bytes consumed, or 0 if the sequence is cut off. */
static int decode_escape(const unsigned char *b, int n, term_input *in)
{
    int j = 2, pend;
    if (b[1] == 'O') {
        /* SS3: F1 and the arrows in application-cursor mode. */
        if (n < 3)
            return 0;
        press(in, b[2] == 'P' ? "F1" : b[2] == 'A' ? "ArrowUp" : b[2] == 'B' ? "ArrowDown" : NULL);
        return 3;
    }
    /* CSI. The Linux console sends F1..F5 as ESC [ [ A..E, which a plain CSI
     * parser would misread as final byte '[' followed by a stray 'A'. */
    if (n >= 3 && b[2] == '[') {
        if (n < 4)
            return 0;
        if (b[3] == 'A')
            press(in, "F1");
        return 4;
    }
    while (j < n && b[j] >= 0x30 && b[j] <= 0x3f)   /* parameter bytes */
        j++;
    pend = j;
    while (j < n && b[j] >= 0x20 && b[j] <= 0x2f)   /* intermediate bytes */
        j++;
    if (j >= n)
        return 0;
    if (b[j] < 0x40 || b[j] > 0x7e)
        return j;   /* malformed: drop the prefix, re-decode the odd byte */
    if (pend > 2 && b[2] == '<' && (b[j] == 'M' || b[j] == 'm') && j == pend)
        map_mouse(b + 2, pend - 2, b[j], in);
    else
        press(in, map_csi(b + 2, pend - 2, b[j]));
    return j + 1;
}

/* Decodes b[0..n); an escape sequence cut off at the end is saved in g_carry.
 * A press and a release in one read report the press now and the release
 * at the next read, so that the quickest click still reaches a frame. */
term_input term_parse(const unsigned char *bytes, int count)
{
    term_input in;
    int i = 0, n;
    static term_input pending;   /* a release held back for the next read */
    unsigned char b[CARRY_MAX + 4096];

    memset(&in, 0, sizeof in);
    /* What the last call left cut off comes first. */
    n = g_carry_len;
    memcpy(b, g_carry, (size_t)n);
    g_carry_len = 0;
    if (count > (int)sizeof b - n)
        count = (int)sizeof b - n;
    memcpy(b + n, bytes, (size_t)count);
    n += count;

    if (pending.mouse) {
        in.mouse = 1;
        in.col = pending.col;
        in.row = pending.row;
        in.down = pending.down;
        pending.mouse = 0;
    }
    while (i < n) {
        if (b[i] != 0x1b) {
            press(&in, map_byte(b[i]));
            i++;
        } else if (i + 1 >= n || (b[i + 1] != '[' && b[i + 1] != 'O')) {
            /* A lone Esc, or Esc before an ordinary key (Alt+key): the byte
             * after it is then decoded on its own. */
            press(&in, "Escape");
            i++;
        } else {
            term_input was = in;
            int used = decode_escape(b + i, n - i, &in);
            if (used == 0) {
                if (n - i <= CARRY_MAX) {
                    memcpy(g_carry, b + i, (size_t)(n - i));
                    g_carry_len = n - i;
                }
                break;
            }
            /* Released after a press in this same read: report the press. */
            if (in.mouse && !in.down && was.mouse && was.down && !was.released) {
                pending = in;
                pending.buttons = 0;
                in.down = 1;
                in.col = was.col;
                in.row = was.row;
                in.released = 0;
            }
            i += used;
        }
    }
    in.released = 0;
    return in;
}

term_input term_read_input(void)
{
    unsigned char buf[4096];
    int n, got = 0;
    term_input none;

    /* Without raw mode read() would block until a whole line is typed. */
    if (!g_active) {
        memset(&none, 0, sizeof none);
        return none;
    }

    n = 0;
    while (n < (int)sizeof buf) {
        ssize_t r = read(STDIN_FILENO, buf + n, sizeof buf - (size_t)n);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0)
            break;
        n += (int)r;
        got = 1;
    }
    /* A partial sequence that gained nothing over a whole poll interval is
     * not going to complete (e.g. Alt+[ typed by hand): discard it. A
     * release held back from the last read still comes. */
    if (!got)
        g_carry_len = 0;
    return term_parse(buf, n);
}

static char *put_str(char *p, const char *s)
{
    while (*s)
        *p++ = *s++;
    return p;
}

static char *put_uint(char *p, unsigned v)
{
    char tmp[12];
    int n = 0;
    do {
        tmp[n++] = (char)('0' + v % 10);
        v /= 10;
    } while (v);
    while (n)
        *p++ = tmp[--n];
    return p;
}

int term_truecolor(const char *colorterm, const char *term)
{
    size_t n = term ? strlen(term) : 0;
    if (colorterm && (strcmp(colorterm, "truecolor") == 0 || strcmp(colorterm, "24bit") == 0))
        return 1;
    /* terminfo's convention for direct colour: xterm-direct, foot-direct... */
    return n >= 7 && strcmp(term + n - 7, "-direct") == 0;
}

/* xterm's 256 colours are a 6 x 6 x 6 cube (levels 0, 95, 135, ..., 255)
 * and 24 greys (8, 18, ..., 238). Colours are compared in OKLab, where a
 * distance is about what the eye sees: a plain RGB distance sends a sky's
 * gradient through greys and neighbouring hues. */
static int xterm_level(int i, int k)
{
    if (i >= 232) return 8 + 10 * (i - 232);
    k = k == 0 ? (i - 16) / 36 : k == 1 ? (i - 16) / 6 % 6 : (i - 16) % 6;
    return k ? 55 + 40 * k : 0;
}

static double cube_root(double v)
{
    double r = v > 1 ? v : 1;
    int k;
    if (v <= 0) return 0;
    for (k = 0; k < 40; k++) r = (2 * r + v / (r * r)) / 3;
    return r;
}

static double srgb_linear(int v)
{
    double c = v / 255.0, r = c;
    int k;
    if (c <= 0.04045) return c / 12.92;
    /* ((c + 0.055) / 1.055)^2.4 as x^2 times x^0.4, the fifth root by Newton */
    c = (c + 0.055) / 1.055;
    for (k = 0; k < 40; k++) r = (4 * r + c * c / (r * r * r * r)) / 5;
    return c * c * r;
}

static void oklab(int r8, int g8, int b8, double lab[3])
{
    double r = srgb_linear(r8), g = srgb_linear(g8), b = srgb_linear(b8);
    double l = cube_root(0.4122214708 * r + 0.5363325363 * g + 0.0514459929 * b);
    double m = cube_root(0.2119034982 * r + 0.6806995451 * g + 0.1073969566 * b);
    double s = cube_root(0.0883024619 * r + 0.2817188376 * g + 0.6299787005 * b);
    lab[0] = 0.2104542553 * l + 0.7936177850 * m - 0.0040720468 * s;
    lab[1] = 1.9779984951 * l - 2.4285922050 * m + 0.4505937099 * s;
    lab[2] = 0.0259040371 * l + 0.7827717662 * m - 0.8086757660 * s;
}

static double lab_dist2(const double a[3], const double b[3])
{
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
}

/* Where v (0..255) lies between two palette levels, in linear light (where
 * pixels side by side add up): the lower level's place in levels[], and
 * how far towards the next, in 16ths. */
static void bracket(int v, const int *levels, int n, uint8_t *at, uint8_t *frac)
{
    double x = srgb_linear(v), lo, hi;
    int j = 0;
    while (j + 2 < n && srgb_linear(levels[j + 1]) <= x) j++;
    lo = srgb_linear(levels[j]);
    hi = srgb_linear(levels[j + 1]);
    *at = (uint8_t)j;
    *frac = (uint8_t)(x <= lo ? 0 : x >= hi ? 16 : (x - lo) / (hi - lo) * 16 + 0.5);
}

/* For each RGB565 colour, found once: the nearest palette colour; whether
 * that is a grey, and so the picture's pixels of it mix two greys, else
 * colours of the cube; and the levels each channel mixes (bracket). */
static struct { uint8_t near, grey, at[3], frac[3], found; } g_pick[65536];
static double g_palette[256][3];

static void pick(uint16_t c)
{
    static const int cube[6] = { 0, 95, 135, 175, 215, 255 };
    static int greys[26];
    int r = (c >> 11 & 0x1f) * 255 / 31, g = (c >> 5 & 0x3f) * 255 / 63, b = (c & 0x1f) * 255 / 31;
    int v[3] = { r, g, b }, i, near = 16;
    double lab[3], best = 1e9;
    if (!g_palette[255][0]) {
        for (i = 16; i < 256; i++) oklab(xterm_level(i, 0), xterm_level(i, 1), xterm_level(i, 2), g_palette[i]);
        greys[0] = 0;
        for (i = 0; i < 24; i++) greys[i + 1] = 8 + 10 * i;
        greys[25] = 255;
    }
    oklab(r, g, b, lab);
    for (i = 16; i < 256; i++)
        if (lab_dist2(lab, g_palette[i]) < best) {
            best = lab_dist2(lab, g_palette[i]);
            near = i;
        }
    g_pick[c].near = (uint8_t)near;
    g_pick[c].grey = near >= 232 || (xterm_level(near, 0) == xterm_level(near, 1) &&
                                     xterm_level(near, 1) == xterm_level(near, 2));
    if (g_pick[c].grey) bracket((r * 2126 + g * 7152 + b * 722) / 10000, greys, 26, &g_pick[c].at[0], &g_pick[c].frac[0]);
    else
        for (i = 0; i < 3; i++) bracket(v[i], cube, 6, &g_pick[c].at[i], &g_pick[c].frac[i]);
    g_pick[c].found = 1;
}

int term_xterm256(uint16_t c)
{
    if (!g_pick[c].found) pick(c);
    return g_pick[c].near;
}

/* Ordered dithering (Bayer, 4 x 4): each channel takes its upper level
 * where its share passes the pixel's threshold, so a 4 x 4 block mixes the
 * levels in the colour's own proportion, a gradient reads as one, and the
 * index depends on the colour and the place alone: a still picture stays
 * still. */
int term_xterm256_at(uint16_t c, int x, int y)
{
    static const uint8_t bayer[4][4] = { { 0, 8, 2, 10 }, { 12, 4, 14, 6 }, { 3, 11, 1, 9 }, { 15, 7, 13, 5 } };
    int t = bayer[y & 3][x & 3], q[3], k;
    if (!g_pick[c].found) pick(c);
    if (g_pick[c].grey) {
        k = g_pick[c].at[0] + (g_pick[c].frac[0] > t);
        return k == 0 ? 16 : k == 25 ? 231 : 232 + k - 1;
    }
    for (k = 0; k < 3; k++) q[k] = g_pick[c].at[k] + (g_pick[c].frac[k] > t);
    return 16 + 36 * q[0] + 6 * q[1] + q[2];
}

static char *put_rgb(char *p, uint16_t c)
{
    /* Replicate the top bits into the low ones so 0x1f/0x3f map to 255. */
    unsigned r = (c >> 11) & 0x1f, g = (c >> 5) & 0x3f, b = c & 0x1f;
    p = put_uint(p, (r << 3) | (r >> 2));
    *p++ = ';';
    p = put_uint(p, (g << 2) | (g >> 4));
    *p++ = ';';
    return put_uint(p, (b << 3) | (b >> 2));
}

static char *put_goto(char *p, int row, int col)
{
    *p++ = '\x1b';
    *p++ = '[';
    p = put_uint(p, (unsigned)row);
    *p++ = ';';
    p = put_uint(p, (unsigned)col);
    *p++ = 'H';
    return p;
}

/* A cell as one word: the upper colour, and the lower one or "none" (the
 * odd last row, on the default background). Never 0xFFFFFFFF, which marks
 * a cell whose content is unknown. */
static uint32_t cell_of(uint16_t up, long lo)
{
    return (uint32_t)up << 17 | (lo < 0 ? 0x10000u : (uint32_t)lo);
}

long long term_bytes_written(void) { return g_bytes; }

void term_draw(const rgb565 *image, int w, int h, const char *status)
{
    int cols, rows, dw, trows, x, y, ty;
    int box[4] = { 0, 0, 0, 0 };
    size_t slen = status ? strlen(status) : 0, need, ncells;
    char *p;
    /* -1 = terminal state unknown/default, forcing the first escape. */
    long fg = -1, bg = -1;
    const char *shown = status ? status : "";

    term_size(&cols, &rows);
    if (w < 0 || h < 0 || image == NULL)
        w = h = 0;
    /* Clip defensively: with autowrap off, cells past the edge would all pile
     * up in the last column, and rows past the bottom would be lost anyway. */
    dw = w < cols ? w : cols;
    trows = (h + 1) / 2;
    if (trows > rows - 1)
        trows = rows - 1 > 0 ? rows - 1 : 0;
    /* The picture centred in the rows above the status line. */
    g_ox = (cols - dw) / 2;
    g_oy = (rows - 1 - trows) / 2;
    if (g_oy < 0)
        g_oy = 0;
    /* The text's box, centred the same way and cut to the screen. */
    if (g_ntext > 0) {
        int longest = 0, i;
        for (i = 0; i < g_ntext; i++)
            if ((int)strlen(g_text[i]) > longest)
                longest = (int)strlen(g_text[i]);
        box[2] = longest + 4 < cols ? longest + 4 : cols;
        box[3] = g_ntext + 2 < rows - 1 ? g_ntext + 2 : rows - 1;
        box[0] = (cols - box[2]) / 2;
        box[1] = (rows - 1 - box[3]) / 2;
    }

    /* Worst case per cell: a cursor move (12), "\x1b[38;2;255;255;255;48;2;
     * 255;255;255m" (36) and the 3-byte glyph; status bytes copied verbatim. */
    need = (size_t)dw * (size_t)trows * 52 + (size_t)trows * 16 + slen + 128 +
                  (size_t)(g_box[3] + box[3]) * (size_t)(g_box[2] + box[2] + 40);
    if (need > g_frame_cap) {
        char *nb = realloc(g_frame, need);
        if (nb == NULL)
            return;
        g_frame = nb;
        g_frame_cap = need;
    }

    p = g_frame;
    /* Terminals that know synchronized output show the frame atomically;
     * others ignore the unknown private mode. */
    p = put_str(p, "\x1b[?2026h");

    /* A resize (or a changed image size) leaves old cells where this frame
     * will not paint, so wipe once and send every cell; otherwise only the
     * cells whose colours changed. */
    ncells = (size_t)dw * (size_t)trows;
    if (ncells > g_cells_cap) {
        uint32_t *nc = realloc(g_cells, ncells * sizeof *nc);
        if (nc == NULL)
            return;
        g_cells = nc;
        g_cells_cap = ncells;
        g_redraw = 1;
    }
    if (g_redraw || cols != g_last_cols || rows != g_last_rows || w != g_last_w || h != g_last_h) {
        g_redraw = 0;
        p = put_str(p, "\x1b[0m\x1b[2J");
        g_last_cols = cols;
        g_last_rows = rows;
        g_last_w = w;
        g_last_h = h;
        memset(g_cells, 0xFF, ncells * sizeof *g_cells);
        if (g_status)
            g_status[0] = '\x01'; /* no status line matches: send it again */
        g_text_dirty = 1;
        g_box[2] = 0;           /* the wipe took the old box away */
    }
    if (memcmp(box, g_box, sizeof box) != 0)
        g_text_dirty = 1;
    if (g_text_dirty && g_box[2] > 0) {
        /* Take the old box away: blank it, and let the picture's cells
         * under it be sent again. */
        p = put_str(p, "\x1b[0m");
        for (y = g_box[1]; y < g_box[1] + g_box[3]; y++) {
            p = put_goto(p, y + 1, g_box[0] + 1);
            for (x = 0; x < g_box[2]; x++)
                *p++ = ' ';
            for (x = g_box[0]; x < g_box[0] + g_box[2]; x++)
                if (x >= g_ox && x < g_ox + dw && y >= g_oy && y < g_oy + trows)
                    g_cells[(size_t)(y - g_oy) * (size_t)dw + (size_t)(x - g_ox)] = 0xFFFFFFFFu;
        }
    }

    for (ty = 0; ty < trows; ty++) {
        const uint16_t *up = image + (size_t)(2 * ty) * (size_t)w;
        const uint16_t *lo = (2 * ty + 1 < h) ? up + w : NULL;
        int at = -1;   /* the column the cursor is at in this row, if known */
        for (x = 0; x < dw; x++) {
            /* The colours as sent: RGB565, or a palette index dithered by
             * the pixel's place. */
            long want_fg = g_truecolor ? up[x] : term_xterm256_at(up[x], x, 2 * ty);
            long want_bg = !lo ? -2 : g_truecolor ? lo[x] : term_xterm256_at(lo[x], x, 2 * ty + 1);   /* -2: odd last row, default background */
            uint32_t cell = cell_of(up[x], lo ? lo[x] : -2);
            int cf, cb;
            if (box[2] > 0 && g_ox + x >= box[0] && g_ox + x < box[0] + box[2] && g_oy + ty >= box[1] &&
                g_oy + ty < box[1] + box[3])
                continue;   /* under the text */
            if (g_cells[(size_t)ty * (size_t)dw + (size_t)x] == cell)
                continue;
            g_cells[(size_t)ty * (size_t)dw + (size_t)x] = cell;
            if (at != x)
                p = put_goto(p, g_oy + ty + 1, g_ox + x + 1);
            cf = want_fg != fg;
            cb = want_bg != bg;
            if (cf || cb) {
                p = put_str(p, "\x1b[");
                if (cf) {
                    p = put_str(p, g_truecolor ? "38;2;" : "38;5;");
                    p = g_truecolor ? put_rgb(p, (uint16_t)want_fg) : put_uint(p, (unsigned)want_fg);
                }
                if (cb) {
                    if (cf)
                        *p++ = ';';
                    if (want_bg < 0)
                        p = put_str(p, "49");
                    else {
                        p = put_str(p, g_truecolor ? "48;2;" : "48;5;");
                        p = g_truecolor ? put_rgb(p, (uint16_t)want_bg) : put_uint(p, (unsigned)want_bg);
                    }
                }
                *p++ = 'm';
                fg = want_fg;
                bg = want_bg;
            }
            p = put_str(p, "\xe2\x96\x80");   /* U+2580 UPPER HALF BLOCK */
            at = x + 1;
        }
    }

    /* The text, when it changed: light on dark blue (a palette colour
     * every colour terminal has), a space and a blank row around it. */
    if (g_text_dirty && box[2] > 0) {
        p = put_str(p, "\x1b[0;97;48;5;18m");
        for (y = 0; y < box[3]; y++) {
            const char *line = y >= 1 && y - 1 < g_ntext ? g_text[y - 1] : "";
            int len = (int)strlen(line);
            p = put_goto(p, box[1] + y + 1, box[0] + 1);
            for (x = 0; x < box[2]; x++) {
                int i = x - 2;
                *p++ = i >= 0 && i < len && x < box[2] - 1 ? line[i] : ' ';
            }
        }
        p = put_str(p, "\x1b[0m");
    }
    g_text_dirty = 0;
    memcpy(g_box, box, sizeof box);

    /* Status line, when it changed: erase first (erasing after a
     * full-width line would wipe the last character), then the text cut to
     * the width. Control bytes become '?' so they cannot move the cursor or
     * start escapes; UTF-8 is passed through, one column per character
     * (wide glyphs are not special-cased). */
    if (g_status == NULL || strcmp(g_status, shown) != 0) {
        size_t i;
        int col = 0;
        if (g_status == NULL || slen + 1 > g_status_cap) {
            char *ns = realloc(g_status, slen + 1);
            if (ns == NULL)
                return;
            g_status = ns;
            g_status_cap = slen + 1;
        }
        memcpy(g_status, shown, slen + 1);
        p = put_goto(p, rows > 1 ? rows : 1, 1);
        p = put_str(p, "\x1b[0m\x1b[K");
        for (i = 0; i < slen; i++) {
            unsigned char c = (unsigned char)status[i];
            int cont = (c & 0xc0) == 0x80;
            if (!cont) {
                if (col >= cols)
                    break;
                col++;
            }
            *p++ = (c < 0x20 || c == 0x7f) ? '?' : (char)c;
        }
    }
    p = put_str(p, "\x1b[?2026l");
    g_bytes += (long long)(p - g_frame);
    write_all(g_frame, (size_t)(p - g_frame));
}

void term_set_text(const char *const *lines, int n)
{
    int i, same = n == g_ntext;
    char *c;
    if (n > TEXT_LINES)
        n = TEXT_LINES;
    for (i = 0; i < n && same; i++)
        same = strncmp(g_text[i], lines[i], TEXT_CHARS - 1) == 0;
    if (same && n == g_ntext)
        return;
    for (i = 0; i < n; i++) {
        strncpy(g_text[i], lines[i], TEXT_CHARS - 1);
        g_text[i][TEXT_CHARS - 1] = '\0';
        /* Control bytes would move the cursor: shown as '?'. */
        for (c = g_text[i]; *c; c++)
            if ((unsigned char)*c < 0x20 || *c == 0x7f)
                *c = '?';
    }
    g_ntext = n;
    g_text_dirty = 1;
}

void term_origin(int *col, int *row)
{
    *col = g_ox;
    *row = g_oy;
}

void term_fit(int cols, int rows, int aw, int ah, int *w, int *h)
{
    long long maxw = cols > 0 ? cols : 0;
    long long maxh = rows > 1 ? 2LL * (rows - 1) : 0;
    long long rw = 0, rh = 0;

    if (aw > 0 && ah > 0 && maxw > 0 && maxh > 1) {
        /* Try using the full width; if that is too tall, use the full
         * (even) height instead. Rounding down keeps both within bounds. */
        rw = maxw;
        rh = maxw * ah / aw;
        rh &= ~1LL;
        if (rh > maxh) {
            rh = maxh & ~1LL;
            rw = rh * aw / ah;
            if (rw > maxw)
                rw = maxw;
        }
        if (rw == 0 || rh == 0)
            rw = rh = 0;
    }
    if (w)
        *w = (int)rw;
    if (h)
        *h = (int)rh;
}
