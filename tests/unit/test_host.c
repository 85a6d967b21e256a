/* test_host.c: checks the host side: button scripts (inline and file), the
 * command line parser, the PNG writer (structure, CRCs, pixels, failures)
 * and the screenshot result the live status line shows. */
#define _POSIX_C_SOURCE 200809L
#include "test.h"
#include "../../hal/hal.h"
#include "../../firmware/crc32.h"
#include "../../firmware/scene.h"
#include "../../host/cli.h"
#include "../../host/hal_host.h"
#include "../../host/outfile.h"
#include "../../host/png.h"
#include "../../host/script.h"
#include "../../host/term.h"

#include <errno.h>
#include <stdint.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

/* 65536 events each: far too big for the stack. */
static script sc;
static cli_options opt;
static char err[2048];

static void script_reset(void)
{
    sc.n = 0;
    sc.next = 0;
}

/* ---- temporary files ---- */


static const char *write_tmp(const char *name, const void *data, size_t len)
{
    const char *path = test_tmp_path(name);
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(data, 1, len, f) != len || fclose(f) != 0) TEST_FAIL("cannot write %s", path);
    return path;
}

static int exists(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0;
}

/* ---- inline scripts ---- */

static void inline_scripts_parse(void)
{
    script_reset();
    CHECK_EQ(script_parse_inline(&sc, "60:impulse", err, sizeof err), 0);
    CHECK_EQ(sc.n, 1);
    CHECK_EQ(sc.ev[0].frame, 60);
    CHECK_EQ(sc.ev[0].buttons, BTN_IMPULSE);

    script_reset();
    CHECK_EQ(script_parse_inline(&sc, "1:scale_down,60:impulse", err, sizeof err), 0);
    CHECK_EQ(sc.n, 2);
    CHECK_EQ(sc.ev[0].frame, 1);
    CHECK_EQ(sc.ev[0].buttons, BTN_SCALE_DOWN);
    CHECK_EQ(sc.ev[1].frame, 60);
    CHECK_EQ(sc.ev[1].buttons, BTN_IMPULSE);

    /* Spaces before the frame (as after a comma in prose) are allowed. */
    script_reset();
    CHECK_EQ(script_parse_inline(&sc, " 5:help,  7:quit", err, sizeof err), 0);
    CHECK_EQ(sc.n, 2);
    CHECK_EQ(sc.ev[0].frame, 5);
    CHECK_EQ(sc.ev[0].buttons, BTN_HELP);
    CHECK_EQ(sc.ev[1].frame, 7);
    CHECK_EQ(sc.ev[1].buttons, BTN_QUIT);

    /* The largest frame allowed is accepted. */
    script_reset();
    CHECK_EQ(script_parse_inline(&sc, "100000000:help", err, sizeof err), 0);
    CHECK_EQ(sc.n, 1);
    CHECK_EQ(sc.ev[0].frame, 100000000);

    /* A second call appends. */
    script_reset();
    CHECK_EQ(script_parse_inline(&sc, "2:next", err, sizeof err), 0);
    CHECK_EQ(script_parse_inline(&sc, "3:restart", err, sizeof err), 0);
    CHECK_EQ(sc.n, 2);
    CHECK_EQ(sc.ev[1].buttons, BTN_RESTART);
}

/* Every name maps to its own HAL bit (taken from hal.h, not from script.c). */
static void every_button_name(void)
{
    static const struct { const char *name; uint32_t bit; } b[] = {
        { "help", BTN_HELP }, { "restart", BTN_RESTART }, { "next", BTN_NEXT },
        { "impulse", BTN_IMPULSE }, { "screenshot", BTN_SCREENSHOT }, { "quit", BTN_QUIT },
        { "scale_up", BTN_SCALE_UP }, { "scale_down", BTN_SCALE_DOWN }
    };
    size_t i;
    for (i = 0; i < sizeof b / sizeof b[0]; i++) {
        char text[64];
        snprintf(text, sizeof text, "%u:%s", (unsigned)i + 1, b[i].name);
        script_reset();
        CHECK_MSG(script_parse_inline(&sc, text, err, sizeof err) == 0, "'%s': %s", text, err);
        CHECK_MSG(sc.n == 1 && sc.ev[0].buttons == b[i].bit && sc.ev[0].frame == i + 1, "'%s' parsed wrong", text);
        CHECK_EQ(script_button(b[i].name, strlen(b[i].name)), b[i].bit);
        CHECK(strcmp(script_button_name(b[i].bit), b[i].name) == 0);
    }
    /* Prefixes, upper case and longer names are not buttons. */
    CHECK_EQ(script_button("imp", 3), 0);
    CHECK_EQ(script_button("HELP", 4), 0);
    CHECK_EQ(script_button("helpx", 5), 0);
    CHECK_EQ(script_button("", 0), 0);
}

static void buttons_at_ors_same_frame(void)
{
    uint32_t f, want;
    script_reset();
    CHECK_EQ(script_parse_inline(&sc, "3:help,3:next,5:quit,9:impulse,9:impulse", err, sizeof err), 0);
    for (f = 1; f <= 12; f++) {
        uint32_t got = script_at(&sc, f).buttons;
        want = f == 3 ? (BTN_HELP | BTN_NEXT) : f == 5 ? BTN_QUIT : f == 9 ? BTN_IMPULSE : 0;
        CHECK_MSG(got == want, "frame %u: got 0x%x, want 0x%x", f, got, want);
    }
    /* Skipping frames still finds later events (5 and 7 are never asked). */
    script_reset();
    CHECK_EQ(script_parse_inline(&sc, "5:help,7:quit,8:next", err, sizeof err), 0);
    CHECK_EQ(script_at(&sc, 2).buttons, 0);
    CHECK_EQ(script_at(&sc, 8).buttons, BTN_NEXT);
    CHECK_EQ(script_at(&sc, 9).buttons, 0);
}

/* text must fail; the message must contain every part given. */
static void expect_inline_error(const char *text, const char *part1, const char *part2, const char *part3)
{
    int rc, n0;
    script_reset();
    /* One good event first: a failure must leave it, and only it. */
    CHECK_EQ(script_parse_inline(&sc, "1:help", err, sizeof err), 0);
    n0 = sc.n;
    err[0] = '\0';
    rc = script_parse_inline(&sc, text, err, sizeof err);
    CHECK_MSG(rc == -1, "'%s' should be rejected, gave %d", text, rc);
    CHECK_MSG(sc.n == n0, "'%s': event count %d after a failed parse, want %d", text, sc.n, n0);
    CHECK_MSG(sc.ev[0].frame == 1 && sc.ev[0].buttons == BTN_HELP, "'%s' clobbered event 0", text);
    if (part1) CHECK_STR_HAS(err, part1);
    if (part2) CHECK_STR_HAS(err, part2);
    if (part3) CHECK_STR_HAS(err, part3);
}

static void malformed_inline_scripts(void)
{
    /* Columns are 1-based positions in the whole --script text. */
    expect_inline_error("60impulse", "item 1", "column 3", "':'");
    expect_inline_error("10:help,20impulse", "item 2", "column 11", "':'");
    expect_inline_error("10:help,20:jump", "item 2", "column 12", "'jump'");
    expect_inline_error("10:Help", "item 1", "column 4", "'Help'");
    expect_inline_error("10:", "item 1", "column 4", "unknown button");
    expect_inline_error(",", "item 1", "column 1", NULL);
    expect_inline_error("", "item 1", "column 1", NULL);
    expect_inline_error("60:impulse,", "item 2", "column 12", NULL);
    expect_inline_error("60:impulse,,70:help", "item 2", "column 12", NULL);
    expect_inline_error("0:help", "item 1", "column 1", "frame 0");
    expect_inline_error("10:help,0:help", "item 2", "column 9", "frame 0");
    expect_inline_error("abc:help", "item 1", "column 1", "'abc:help'");
    expect_inline_error("10:help,x5:help", "item 2", "column 9", NULL);
    expect_inline_error("-5:help", "item 1", "column 1", NULL);
    expect_inline_error("60:help,30:help", "item 2", "column 9", "30");
    expect_inline_error("10:help,20:next,15:quit", "item 3", "column 17", "15");
    expect_inline_error("100000001:help", "item 1", "column 1", "limit");
    expect_inline_error("99999999999999999999999:help", "item 1", "column 1", "limit");
    /* 2^32 + 1 must not wrap around to frame 1. */
    expect_inline_error("4294967297:help", "item 1", NULL, NULL);
    /* The good event at frame 1 is above: a later call may not go back. */
    script_reset();
    CHECK_EQ(script_parse_inline(&sc, "5:help", err, sizeof err), 0);
    CHECK_EQ(script_parse_inline(&sc, "3:help", err, sizeof err), -1);
    CHECK_EQ(sc.n, 1);
}

/* "F:name" and "F name" alike, inline and in files; pointer events. */
static void both_forms_and_pointer_events(void)
{
    static const char text[] = "10:help\n20 drag 512 384.5\n21:drag 0.25 768\n 30 release\n";
    static const char *const names[] = { "forms.txt" };
    script_step st;
    script_reset();
    CHECK_MSG(script_parse_inline(&sc, "5 impulse,6:next, 7  drag 100 200.125,8:release", err, sizeof err) == 0,
              "%s", err);
    CHECK_EQ(sc.n, 4);
    CHECK_EQ(sc.ev[0].buttons, BTN_IMPULSE);
    CHECK_EQ(sc.ev[1].buttons, BTN_NEXT);
    CHECK_EQ(sc.ev[2].kind, SCRIPT_DRAG);
    CHECK_EQ(sc.ev[2].x, 100 * 65536);
    CHECK_EQ(sc.ev[2].y, 200 * 65536 + 8192);
    CHECK_EQ(sc.ev[2].buttons, 0);
    CHECK_EQ(sc.ev[3].kind, SCRIPT_RELEASE);
    st = script_at(&sc, 7);
    CHECK(st.pointer == SCRIPT_DRAG && st.x == 100 * 65536 && st.buttons == 0);
    st = script_at(&sc, 8);
    CHECK_EQ(st.pointer, SCRIPT_RELEASE);
    if (test_make_tmpdir("host") < 0) return;
    script_reset();
    CHECK_MSG(script_parse_file(&sc, write_tmp("forms.txt", text, sizeof text - 1), err, sizeof err) == 0, "%s",
              err);
    CHECK_EQ(sc.n, 4);
    CHECK_EQ(sc.ev[0].buttons, BTN_HELP);
    CHECK(sc.ev[1].kind == SCRIPT_DRAG && sc.ev[1].x == 512 * 65536 && sc.ev[1].y == 384 * 65536 + 32768);
    /* 0.25 exactly; the window's far edge is in range */
    CHECK(sc.ev[2].kind == SCRIPT_DRAG && sc.ev[2].x == 16384 && sc.ev[2].y == 768 * 65536);
    CHECK_EQ(sc.ev[3].kind, SCRIPT_RELEASE);
    test_remove_tmpdir(names, 1);
    /* Two pointer events in one frame: the last is where it ends up. */
    script_reset();
    CHECK_EQ(script_parse_inline(&sc, "4:drag 1 2,4:drag 3 4", err, sizeof err), 0);
    st = script_at(&sc, 4);
    CHECK(st.pointer == SCRIPT_DRAG && st.x == 3 * 65536 && st.y == 4 * 65536);
    /* Decimals round to the nearest 1/65536. */
    script_reset();
    CHECK_EQ(script_parse_inline(&sc, "1:drag 0.000007 0.99999999", err, sizeof err), 0);
    CHECK_EQ(sc.ev[0].x, 0);
    CHECK_EQ(sc.ev[0].y, 65536);
}

static void malformed_pointer_events(void)
{
    expect_inline_error("5:drag", "item 1", "column 7", "drag X Y");
    expect_inline_error("5:drag 10", "item 1", "column 10", "drag X Y");
    expect_inline_error("5:drag ten 20", "item 1", "column 8", "X 'ten'");
    expect_inline_error("5:drag 10 2x", "item 1", "column 11", "Y '2x'");
    expect_inline_error("5:drag 1025 20", "item 1", "column 8", "from 0 to 1024");
    expect_inline_error("5:drag 10 768.001", "item 1", "column 11", "from 0 to 768");
    expect_inline_error("5:drag -1 20", "item 1", "column 8", "'-1'");
    expect_inline_error("5:drag 1. 20", "item 1", "column 8", "'1.'");
    expect_inline_error("5:drag .5 20", "item 1", "column 8", "'.5'");
    expect_inline_error("5:drag 1 2 3", "item 1", "column 12", "after drag X Y");
    expect_inline_error("5:release now", "item 1", "column 3", "'release now'");
    expect_inline_error("5:drag 1.1234567890 2", "item 1", "column 8", NULL);
}

/* ---- the terminal's keys and mouse reports ---- */

static term_input feed(const char *bytes)
{
    return term_parse((const unsigned char *)bytes, (int)strlen(bytes));
}

/* The colour a terminal is sent: 24-bit only where it says so, else the
 * nearest of xterm's 256 (checked against the palette's own values). */
static void terminal_colours(void)
{
    CHECK(term_truecolor("truecolor", "xterm-256color"));
    CHECK(term_truecolor("24bit", NULL));
    CHECK(term_truecolor(NULL, "xterm-direct"));
    CHECK(!term_truecolor(NULL, "xterm-256color"));
    CHECK(!term_truecolor("", "screen"));
    CHECK(!term_truecolor(NULL, NULL));
    CHECK_EQ(term_xterm256(0x0000), 16);                    /* black: the cube's corner */
    CHECK_EQ(term_xterm256(0xFFFF), 231);                   /* white */
    CHECK_EQ(term_xterm256(0xF800), 196);                   /* pure red: 16 + 36 * 5 */
    CHECK_EQ(term_xterm256(0x07E0), 46);                    /* pure green: 16 + 6 * 5 */
    CHECK_EQ(term_xterm256(0x001F), 21);                    /* pure blue */
    CHECK_EQ(term_xterm256((uint16_t)(16 << 11 | 32 << 5 | 16)), 244); /* mid grey (132): grey 12 is 128 */
}

/* The palette's value of channel k (0 red, 1 green, 2 blue) of index i. */
static int palette_level(int i, int k)
{
    int q;
    if (i >= 232) return 8 + 10 * (i - 232);
    q = k == 0 ? (i - 16) / 36 : k == 1 ? (i - 16) / 6 % 6 : (i - 16) % 6;
    return q ? 55 + 40 * q : 0;
}

static uint16_t rgb565_of(int r, int g, int b) { return (uint16_t)((r >> 3) << 11 | (g >> 2) << 5 | (b >> 3)); }

/* A palette level in linear light, where pixels side by side add up. */
static double linear_of(int v)
{
    double c = v / 255.0;
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

/* Without 24-bit colour a sky's gradient reads as one: dithered by place,
 * each 4 x 4 block's light follows it in steps less than half the nearest
 * colour's bands and never falls back by more than 1%, and in every channel
 * it comes to the colour asked for much closer than the nearest palette
 * colour alone; no pixel takes a hue off the gradient (red above blue), and
 * a pixel gets the same index on every call and in every block (nothing
 * shimmers). */
static void terminal_256_gradient(void)
{
    int s, x, y, k, off_hue = 0, still = 1, back = 0;
    double last = 0, last_plain = 0, worst = 0, worst_plain = 0, jump = 0, jump_plain = 0;
    for (s = 0; s <= 64; s++) {
        int want[3] = { 40 + 110 * s / 64, 80 + 110 * s / 64, 160 + 80 * s / 64 };
        uint16_t c = rgb565_of(want[0], want[1], want[2]);
        double mean[3] = { 0, 0, 0 }, plain_rgb[3], luma, luma_plain;
        int plain = term_xterm256(c);
        for (y = 0; y < 4; y++)
            for (x = 0; x < 4; x++) {
                int i = term_xterm256_at(c, x, y);
                if (i != term_xterm256_at(c, x + 4, y + 8)) still = 0;
                if (palette_level(i, 0) > palette_level(i, 2)) off_hue++;
                for (k = 0; k < 3; k++) mean[k] += linear_of(palette_level(i, k)) / 16;
            }
        for (k = 0; k < 3; k++) {
            double have = linear_of((c >> (k == 0 ? 11 : k == 1 ? 5 : 0) & (k == 1 ? 63 : 31)) * 255 / (k == 1 ? 63 : 31));
            plain_rgb[k] = linear_of(palette_level(plain, k));
            worst = fmax(worst, fabs(mean[k] - have));
            worst_plain = fmax(worst_plain, fabs(plain_rgb[k] - have));
        }
        luma = 0.2126 * mean[0] + 0.7152 * mean[1] + 0.0722 * mean[2];
        luma_plain = 0.2126 * plain_rgb[0] + 0.7152 * plain_rgb[1] + 0.0722 * plain_rgb[2];
        if (s > 0) {
            jump = fmax(jump, fabs(luma - last));
            jump_plain = fmax(jump_plain, fabs(luma_plain - last_plain));
            if (luma < last * 0.99) back++;
        }
        last = luma;
        last_plain = luma_plain;
    }
    printf("    256 colours along a sky: light steps %.4f (nearest alone %.4f), off by %.4f (%.4f)\n", jump, jump_plain,
           worst, worst_plain);
    CHECK(jump < jump_plain / 2);
    CHECK_EQ(back, 0);
    CHECK(worst < worst_plain / 2);
    CHECK_EQ(off_hue, 0);
    CHECK(still);
}

/* The loop's own keys: s pauses (each press counted), '.' steps; neither is
 * a button of the core. */
static void terminal_pause_and_step(void)
{
    term_input in = feed("s");
    CHECK(in.pause == 1 && in.step == 0 && in.buttons == 0);
    in = feed("S.");
    CHECK(in.pause == 1 && in.step == 1 && in.buttons == 0);
    in = feed("..n");
    CHECK(in.pause == 0 && in.step == 2 && in.buttons == BTN_NEXT);
}

static void terminal_mouse_reports(void)
{
    /* Reports that are no pointer (see the end). */
    static const char *const bad[] = {
        "\x1b[<2;5;5M", "\x1b[<1;5;5M", "\x1b[<64;5;5M", "\x1b[<65;5;5M", "\x1b[<0;5M", "\x1b[<0;;5M",
        "\x1b[<;5;5M", "\x1b[<0;5;5;5M", "\x1b[<0;0;5M", "\x1b[<0;99999999999;5M", "\x1b[<0;5;5X",
        "\x1b[0;5;5M", "\x1b[<0:5;5M",
    };
    size_t k;
    term_input in;
    in = feed(" ");
    CHECK(in.buttons == BTN_IMPULSE && !in.mouse);
    /* Pressed at cell (12, 7) (1-based in the report), dragged, released. */
    in = feed("\x1b[<0;12;7M");
    CHECK(in.mouse && in.down && in.col == 11 && in.row == 6 && in.buttons == 0);
    in = feed("\x1b[<32;40;3M");
    CHECK(in.mouse && in.down && in.col == 39 && in.row == 2);
    in = feed("\x1b[<0;41;3m");
    CHECK(in.mouse && !in.down && in.col == 40);
    /* Keys and a report in one read. */
    in = feed("n\x1b[<0;5;5Mq");
    CHECK(in.buttons == (BTN_NEXT | BTN_QUIT) && in.mouse && in.down && in.col == 4);
    feed("\x1b[<0;5;5m");
    /* A click within one read: the press now, the release next time. */
    in = feed("\x1b[<0;9;9M\x1b[<0;9;9m");
    CHECK(in.mouse && in.down && in.col == 8);
    in = feed("");
    CHECK(in.mouse && !in.down && in.col == 8);
    in = feed("");
    CHECK(!in.mouse);
    /* Cut off anywhere, it completes with the next bytes. */
    in = feed("\x1b[<0;2");
    CHECK(!in.mouse && in.buttons == 0);
    in = feed("0;30M");
    CHECK(in.mouse && in.down && in.col == 19 && in.row == 29);
    in = feed("\x1b[");
    CHECK(!in.mouse && in.buttons == 0);
    in = feed("<0;20;30m");
    CHECK(in.mouse && !in.down);
    /* Not the left button, the wheel, or malformed: no pointer, and no key
     * from the bytes of the report either. */
    for (k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        in = feed(bad[k]);
        CHECK_MSG(!in.mouse && in.buttons == 0, "bad report %zu: mouse %d, buttons %#x", k, in.mouse,
                  (unsigned)in.buttons);
    }
    /* Letters where the numbers go end the sequence; what follows is keys. */
    in = feed("\x1b[<0;a;bM");
    CHECK(!in.mouse);
}

/* ---- script files ---- */

static void script_file_parses_comments_blanks_crlf(void)
{
    static const char text[] = "# a script for the test\n"
                               "\n"
                               "10 help\n"
                               "   \t\n"
                               "  20\timpulse   # trailing comment\r\n"
                               "\r\n"
                               "20 next\r\n"
                               "# 25 quit (commented out)\n"
                               "30 quit"; /* no final newline */
    static const char *const names[] = { "ok.txt" };
    const char *path;
    if (test_make_tmpdir("host") < 0) return;
    path = write_tmp("ok.txt", text, sizeof text - 1);
    script_reset();
    CHECK_MSG(script_parse_file(&sc, path, err, sizeof err) == 0, "%s", err);
    CHECK_EQ(sc.n, 4);
    CHECK_EQ(sc.ev[0].frame, 10);
    CHECK_EQ(sc.ev[0].buttons, BTN_HELP);
    CHECK_EQ(sc.ev[1].frame, 20);
    CHECK_EQ(sc.ev[1].buttons, BTN_IMPULSE);
    CHECK_EQ(sc.ev[2].frame, 20);
    CHECK_EQ(sc.ev[2].buttons, BTN_NEXT);
    CHECK_EQ(sc.ev[3].frame, 30);
    CHECK_EQ(sc.ev[3].buttons, BTN_QUIT);
    CHECK_EQ(script_at(&sc, 20).buttons, BTN_IMPULSE | BTN_NEXT);
    test_remove_tmpdir(names, 1);
}

/* path's content must fail with PATH:LINE and each given part. */
static void expect_file_error(const char *name, const char *text, size_t len, int line, const char *part1,
                              const char *part2)
{
    const char *path = write_tmp(name, text, len);
    char where[300];
    int rc;
    script_reset();
    CHECK_EQ(script_parse_inline(&sc, "1:help", err, sizeof err), 0);
    err[0] = '\0';
    rc = script_parse_file(&sc, path, err, sizeof err);
    CHECK_MSG(rc == -1, "%s should be rejected, gave %d", name, rc);
    CHECK_MSG(sc.n == 1, "%s: event count %d after a failed parse, want 1", name, sc.n);
    if (line > 0) {
        snprintf(where, sizeof where, "%s:%d", path, line);
        CHECK_STR_HAS(err, where);
    } else {
        CHECK_STR_HAS(err, path);
    }
    if (part1) CHECK_STR_HAS(err, part1);
    if (part2) CHECK_STR_HAS(err, part2);
}

static void script_file_errors(void)
{
    static const char *const names[] = { "button.txt", "colon.txt", "order.txt", "zero.txt", "huge.txt",
                                         "crlf.txt" };
    if (test_make_tmpdir("host") < 0) return;
    expect_file_error("button.txt", "10 help\n# note\n20 jump\n", 23, 3, "column 4", "'jump'");
    expect_file_error("colon.txt", "10help\n", 7, 1, "column 3", NULL);
    expect_file_error("order.txt", "\n\n50 help\n  40 next\n", 20, 4, "column", "40");
    expect_file_error("zero.txt", "0 help\n", 7, 1, "column 1", "frame 0");
    expect_file_error("huge.txt", "123456789012 help\n", 18, 1, "column 1", NULL);
    expect_file_error("crlf.txt", "5 help\r\n6 bogus\r\n", 17, 2, "column 3", "'bogus'");
    test_remove_tmpdir(names, 6);
}

static void script_file_missing_or_unreadable(void)
{
    static const char *const names[] = { "absent.txt", "plain.txt", "locked.txt" };
    char path[300];
    const char *plain;
    if (test_make_tmpdir("host") < 0) return;
    snprintf(path, sizeof path, "%s/absent.txt", test_tmpdir);
    script_reset();
    CHECK_EQ(script_parse_file(&sc, path, err, sizeof err), -1);
    CHECK_STR_HAS(err, path);
    CHECK_STR_HAS(err, "No such file");
    /* A directory opens on Linux but cannot be read: still a named error. */
    CHECK_EQ(script_parse_file(&sc, test_tmpdir, err, sizeof err), -1);
    CHECK_STR_HAS(err, test_tmpdir);
    CHECK_STR_HAS(err, "Is a directory");
    /* A path through a regular file fails to open, even for root. */
    plain = write_tmp("plain.txt", "10 help\n", 8);
    snprintf(path, sizeof path, "%s/x", plain);
    CHECK_EQ(script_parse_file(&sc, path, err, sizeof err), -1);
    CHECK_STR_HAS(err, path);
    CHECK_STR_HAS(err, "Not a directory");
    /* Mode 000 stops everyone but root, who reads it anyway. */
    if (geteuid() != 0) {
        const char *locked = write_tmp("locked.txt", "10 help\n", 8);
        chmod(locked, 0);
        CHECK_EQ(script_parse_file(&sc, locked, err, sizeof err), -1);
        CHECK_STR_HAS(err, locked);
        CHECK_STR_HAS(err, "Permission denied");
    }
    /* An endless stream of NULs is named at its first byte, and the read
     * ends there rather than running on for ever. */
    if (access("/dev/zero", R_OK) == 0) {
        CHECK_EQ(script_parse_file(&sc, "/dev/zero", err, sizeof err), -1);
        CHECK_STR_HAS(err, "/dev/zero:1, column 1: byte 0x00");
    }
    CHECK_EQ(sc.n, 0);
    test_remove_tmpdir(names, 3);
}

static void script_file_binary_rejected(void)
{
    static const char *const names[] = { "ctrl.txt", "nul1.txt", "nul2.txt", "nuls.txt", "esc.txt", "ff.txt",
                                         "stray.txt", "cut.txt", "cut_eol.txt", "overlong.txt", "cr.txt" };
    static const char ctrl[] = "10 help\x01\n";
    static const char nul_mid[] = "10 help\0\x7f\x45LF\x02\n"; /* a NUL hides the rest of the line */
    static const char nul_line[] = "10 help\n\0\0\0\0\n20 next\n";
    static const char esc[] = "10 \x1b[31mhelp\n";
    char nuls[600];
    if (test_make_tmpdir("host") < 0) return;
    memset(nuls, 0, sizeof nuls);
    /* Each is named by line, column and the byte itself. */
    expect_file_error("ctrl.txt", ctrl, sizeof ctrl - 1, 1, "column 8", "byte 0x01");
    expect_file_error("esc.txt", esc, sizeof esc - 1, 1, "column 4", "byte 0x1b");
    /* NUL bytes are what marks a binary file most surely. */
    expect_file_error("nul1.txt", nul_mid, sizeof nul_mid - 1, 1, "column 8", "byte 0x00");
    expect_file_error("nul2.txt", nul_line, sizeof nul_line - 1, 2, "column 1", "byte 0x00");
    expect_file_error("nuls.txt", nuls, sizeof nuls, 1, "column 1", "byte 0x00");
    /* Bytes that are not UTF-8 would reach the message raw otherwise. */
    expect_file_error("ff.txt", "10 h\xff" "elp\n", 9, 1, "column 5", "byte 0xff");
    expect_file_error("stray.txt", "# caf\x80\n", 7, 1, "column 6", "byte 0x80");
    expect_file_error("cut.txt", "# \xe2\x82!\n", 6, 1, "column 3", "byte 0xe2");
    expect_file_error("cut_eol.txt", "10 help\n# \xe2\x82\n", 13, 2, "column 3", "byte 0xe2");
    expect_file_error("overlong.txt", "# \xc0\xaf\n", 5, 1, "column 3", "byte 0xc0");
    /* A CR ends a line only just before its newline (old Mac files). */
    expect_file_error("cr.txt", "10 help\r20 next\r", 16, 1, "column 8", "byte 0x0d");
    test_remove_tmpdir(names, 11);
}

/* UTF-8 in comments is text, and a CR before the newline is allowed. */
static void script_file_utf8_comments(void)
{
    static const char text[] = "# Woody \xe2\x80\x94 caf\xc3\xa9 \xf0\x9d\x84\x9e\r\n10 help # \xc3\xa9\n";
    static const char *const names[] = { "utf8.txt" };
    const char *path;
    if (test_make_tmpdir("host") < 0) return;
    path = write_tmp("utf8.txt", text, sizeof text - 1);
    script_reset();
    CHECK_MSG(script_parse_file(&sc, path, err, sizeof err) == 0, "%s", err);
    CHECK_EQ(sc.n, 1);
    CHECK_EQ(sc.ev[0].buttons, BTN_HELP);
    test_remove_tmpdir(names, 1);
}

/* ---- command line ---- */

/* cli_parse on "ballspring" followed by the given arguments (NULL ends).
 * They reach it as an array, not a variadic list, where a NULL that is a
 * plain 0 would be read as a pointer (undefined; cppcheck varFuncNullUB). */
static int cli_list(const char *const *args)
{
    char *argv[32];
    int argc = 0;
    argv[argc++] = (char *)"ballspring";
    while (*args && argc < 31) argv[argc++] = (char *)*args++;
    argv[argc] = NULL;
    err[0] = '\0';
    return cli_parse(&opt, argc, argv, err, sizeof err);
}
#define cli(...) cli_list((const char *const[]){ __VA_ARGS__ })

static void cli_defaults(void)
{
    /* Garbage first, so defaults must really be set by the parser. */
    memset(&opt, 0x5A, sizeof opt);
    CHECK_EQ(cli(NULL), 0);
    CHECK_EQ(opt.headless, 0);
    CHECK_EQ(opt.frames, 0);
    CHECK_EQ(opt.seed, 1);
    CHECK_EQ(opt.width, 640);
    CHECK_EQ(opt.height, 480);
    CHECK_EQ(opt.scene, SCENE_chain2);
    CHECK_EQ(opt.hash, 0);
    CHECK(opt.trace == NULL);
    CHECK_EQ(opt.shots.n, 0);
    CHECK_EQ(opt.script.n, 0);
    CHECK_EQ(opt.script.next, 0);
}

static void cli_every_option(void)
{
    static const char *const names[] = { "s.txt" };
    static const char *const scenes[] = { "chain2", "chain3", "chain4", "wheel4", "wheel5", "wheel6", "ragdoll" };
    static const int ids[] = { SCENE_chain2, SCENE_chain3, SCENE_chain4, SCENE_wheel4, SCENE_wheel5,
                               SCENE_wheel6, SCENE_ragdoll };
    const char *file;
    size_t i;
    if (test_make_tmpdir("host") < 0) return;
    file = write_tmp("s.txt", "500 quit\n", 9);
    CHECK_MSG(cli("--headless", "--frames", "600", "--scene", "wheel5", "--seed", "4294967295", "--hash",
                  "--trace", "t.csv", "--out", "shots", "--size", "320x240", "--screenshot-at", "0,10,600",
                  "--script", "60:impulse,61:next", "--script-file", file, NULL) == 0, "%s", err);
    CHECK_EQ(opt.headless, 1);
    CHECK_EQ(opt.frames, 600);
    CHECK_EQ(opt.scene, SCENE_wheel5);
    CHECK_EQ(opt.seed, 4294967295u);
    CHECK_EQ(opt.hash, 1);
    CHECK(opt.trace && strcmp(opt.trace, "t.csv") == 0);
    CHECK(opt.out && strcmp(opt.out, "shots") == 0);
    CHECK_EQ(opt.width, 320);
    CHECK_EQ(opt.height, 240);
    CHECK_EQ(opt.shots.n, 3);
    CHECK_EQ(opt.shots.f[0], 0);
    CHECK_EQ(opt.shots.f[1], 10);
    CHECK_EQ(opt.shots.f[2], 600);
    /* Inline and file events append in command-line order. */
    CHECK_EQ(opt.script.n, 3);
    CHECK_EQ(opt.script.ev[0].frame, 60);
    CHECK_EQ(opt.script.ev[0].buttons, BTN_IMPULSE);
    CHECK_EQ(opt.script.ev[1].buttons, BTN_NEXT);
    CHECK_EQ(opt.script.ev[2].frame, 500);
    CHECK_EQ(opt.script.ev[2].buttons, BTN_QUIT);
    for (i = 0; i < sizeof scenes / sizeof scenes[0]; i++) {
        CHECK_MSG(cli("--scene", scenes[i], NULL) == 0, "%s", err);
        CHECK_EQ(opt.scene, ids[i]);
    }
    /* The limits themselves are accepted. */
    CHECK_MSG(cli("--seed", "0", "--size", "1x1", NULL) == 0, "%s", err);
    CHECK_EQ(opt.seed, 0);
    CHECK_EQ(opt.width, 1);
    CHECK_MSG(cli("--size", "4096x4096", "--headless", "--frames", "100000000", NULL) == 0, "%s", err);
    CHECK_EQ(opt.width, 4096);
    CHECK_EQ(opt.frames, 100000000);
    /* Parsing again starts from the defaults, not from the last run. */
    CHECK_EQ(cli(NULL), 0);
    CHECK_EQ(opt.script.n, 0);
    CHECK_EQ(opt.shots.n, 0);
    CHECK_EQ(opt.width, 640);
    test_remove_tmpdir(names, 1);
}

/* The parse (its result rc) must have failed with a one-line message
 * holding each given part; line is the caller's, for the report. */
static void expect_cli_error(int line, int rc, const char *p1, const char *p2)
{
    int before = test_failed_checks;
    CHECK_MSG(rc == -1, "cli_parse gave %d, want -1", rc);
    CHECK_MSG(strchr(err, '\n') == NULL, "message is not one line: %s", err);
    if (p1) CHECK_STR_HAS(err, p1);
    if (p2) CHECK_STR_HAS(err, p2);
    if (test_failed_checks != before) TEST_FAIL("(the call at line %d)", line);
    test_failed_checks = before + (test_failed_checks != before);
}
#define EXPECT_CLI_ERROR(call, p1, p2) expect_cli_error(__LINE__, (call), (p1), (p2))

static void cli_errors_name_the_argument(void)
{
    EXPECT_CLI_ERROR(cli("--bogus", NULL), "argument 1", "'--bogus'");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "10", "-x", NULL), "argument 4", "'-x'");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", NULL), "argument 2", "--frames");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "10", "--size", NULL), "argument 4", "--size");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "0", NULL), "argument 3", "'0'");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "abc", NULL), "argument 3", "'abc'");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "-5", NULL), "argument 3", "'-5'");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "10x", NULL), "argument 3", "'10x'");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "", NULL), "argument 3", "--frames");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "100000001", NULL), "argument 3", "'100000001'");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "18446744073709551617", NULL), "argument 3",
                     "'18446744073709551617'");
    EXPECT_CLI_ERROR(cli("--seed", "4294967296", NULL), "argument 2", "'4294967296'");
    EXPECT_CLI_ERROR(cli("--seed", "-1", NULL), "argument 2", "'-1'");
    EXPECT_CLI_ERROR(cli("--scene", "chain9", NULL), "argument 2", "'chain9'");
    EXPECT_CLI_ERROR(cli("--scene", "Chain2", NULL), "argument 2", "'Chain2'");
    EXPECT_CLI_ERROR(cli("--seed", "5", "--size", "0x10", NULL), "argument 4", "'0x10'");
    EXPECT_CLI_ERROR(cli("--size", "10x0", NULL), "argument 2", "'10x0'");
    EXPECT_CLI_ERROR(cli("--size", "5000x10", NULL), "argument 2", "'5000x10'");
    EXPECT_CLI_ERROR(cli("--size", "10x5000", NULL), "argument 2", "'10x5000'");
    EXPECT_CLI_ERROR(cli("--size", "0x240", NULL), "argument 2", "from 1 to 4096");
    EXPECT_CLI_ERROR(cli("--size", "4097x480", NULL), "argument 2", "'4097x480'");
    EXPECT_CLI_ERROR(cli("--size", "640x4097", NULL), "argument 2", "'640x4097'");
    EXPECT_CLI_ERROR(cli("--size", "99999999999999999999x1", NULL), "argument 2", "'99999999999999999999x1'");
    EXPECT_CLI_ERROR(cli("--size", "640*480", NULL), "argument 2", "'640*480'");
    EXPECT_CLI_ERROR(cli("--size", "640x", NULL), "argument 2", "'640x'");
    EXPECT_CLI_ERROR(cli("--size", "640x480x2", NULL), "argument 2", "'640x480x2'");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "10", "--screenshot-at", "0,x,5", NULL), "argument 5",
                     "item 2 'x'");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "10", "--screenshot-at", "3,", NULL), "argument 5", "item 2");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "10", "--screenshot-at", "-1", NULL), "argument 5",
                     "item 1 '-1'");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "10", "--screenshot-at", "99999999999999999999", NULL),
                     "argument 5", "item 1 '99999999999999999999'");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "10", "--script", "5:help,6:jump", NULL), "argument 5",
                     "item 2");
    CHECK_STR_HAS(err, "'jump'");
    EXPECT_CLI_ERROR(cli("--script-file", "/nonexistent/bs-script.txt", NULL), "argument 2",
                     "/nonexistent/bs-script.txt");
}

static void cli_errors_between_options(void)
{
    EXPECT_CLI_ERROR(cli("--headless", NULL), "--frames", NULL);
    EXPECT_CLI_ERROR(cli("--hash", NULL), "--headless", NULL);
    EXPECT_CLI_ERROR(cli("--frames", "10", NULL), "--headless", NULL);
    EXPECT_CLI_ERROR(cli("--trace", "t.csv", NULL), "--headless", NULL);
    EXPECT_CLI_ERROR(cli("--screenshot-at", "0", NULL), "--headless", NULL);
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "50", "--script", "60:impulse", NULL), "60", "50");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "50", "--screenshot-at", "0,51", NULL), "51", "50");
    /* Frame lists may not go back, within one option or across two. */
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "50", "--screenshot-at", "0,10,5", NULL), "argument 5",
                     "item 3: frame 5 comes before frame 10");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "50", "--crc-at", "3", "--crc-at", "2", NULL), "argument 7",
                     "--crc-at item 1: frame 2 comes before frame 3");
    CHECK_MSG(cli("--headless", "--frames", "50", "--screenshot-at", "5,5", "--crc-at", "0", NULL) == 0, "%s", err);
    /* The last frame itself is fine for both. */
    CHECK_MSG(cli("--headless", "--frames", "50", "--script", "50:impulse", "--screenshot-at", "50", NULL) == 0,
              "%s", err);
}

/* ---- PNG ---- */

/* CRC-32 (ISO 3309, reflected polynomial 0xEDB88320), bit by bit: slow and
 * table-free, so it shares nothing with png.c's table version. */
static uint32_t crc32_bits(const uint8_t *p, size_t n)
{
    uint32_t c = 0xFFFFFFFFu;
    size_t i;
    int k;
    for (i = 0; i < n; i++) {
        c ^= p[i];
        for (k = 0; k < 8; k++) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return c ^ 0xFFFFFFFFu;
}

static uint32_t be32(const uint8_t *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* A minimal inflater (RFC 1951) for stored and fixed-Huffman blocks, which
 * is what a fixed-Huffman encoder may emit; anything else fails the test. */
typedef struct {
    const uint8_t *in;
    size_t n, pos;
    unsigned bit;
    int bad;
} bits_in;

static unsigned get_bit(bits_in *b)
{
    unsigned v;
    if (b->pos >= b->n) {
        b->bad = 1;
        return 0;
    }
    v = (b->in[b->pos] >> b->bit) & 1u;
    if (++b->bit == 8) {
        b->bit = 0;
        b->pos++;
    }
    return v;
}

static unsigned get_bits(bits_in *b, unsigned n) /* LSB first */
{
    unsigned v = 0, i;
    for (i = 0; i < n; i++) v |= get_bit(b) << i;
    return v;
}

static unsigned get_code(bits_in *b, unsigned n) /* Huffman codes: MSB first */
{
    unsigned v = 0, i;
    for (i = 0; i < n; i++) v = (v << 1) | get_bit(b);
    return v;
}

/* Fixed literal/length code (RFC 1951 3.2.6): 7 bits for 256..279, 8 for
 * 0..143 and 280..287, 9 for 144..255. */
static int fixed_litlen(bits_in *b)
{
    unsigned c = get_code(b, 7);
    if (c <= 0x17) return 256 + (int)c;
    c = (c << 1) | get_bit(b);
    if (c >= 0x30 && c <= 0xBF) return (int)c - 0x30;
    if (c >= 0xC0 && c <= 0xC7) return 280 + (int)(c - 0xC0);
    c = (c << 1) | get_bit(b);
    return 144 + (int)(c - 0x190);
}

/* Inflates into out (capacity cap); returns the length, or -1. */
static long inflate_raw(bits_in *b, uint8_t *out, size_t cap)
{
    static const unsigned lbase[29] = { 3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51,
                                        59, 67, 83, 99, 115, 131, 163, 195, 227, 258 };
    static const unsigned lext[29] = { 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4,
                                       5, 5, 5, 5, 0 };
    static const unsigned dbase[30] = { 1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193, 257, 385,
                                        513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577 };
    static const unsigned dext[30] = { 0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10,
                                       11, 11, 12, 12, 13, 13 };
    size_t o = 0;
    unsigned final;
    do {
        unsigned type;
        final = get_bit(b);
        type = get_bits(b, 2);
        if (type == 0) { /* stored */
            unsigned len, nlen;
            if (b->bit) { b->bit = 0; b->pos++; }
            if (b->pos + 4 > b->n) return -1;
            len = b->in[b->pos] | (unsigned)b->in[b->pos + 1] << 8;
            nlen = b->in[b->pos + 2] | (unsigned)b->in[b->pos + 3] << 8;
            b->pos += 4;
            if ((len ^ 0xFFFFu) != nlen || b->pos + len > b->n || o + len > cap) return -1;
            memcpy(out + o, b->in + b->pos, len);
            o += len;
            b->pos += len;
        } else if (type == 1) {
            for (;;) {
                int sym = fixed_litlen(b);
                unsigned len, dist;
                int ds;
                if (b->bad || sym > 285) return -1;
                if (sym < 256) {
                    if (o == cap) return -1;
                    out[o++] = (uint8_t)sym;
                    continue;
                }
                if (sym == 256) break;
                len = lbase[sym - 257] + get_bits(b, lext[sym - 257]);
                ds = (int)get_code(b, 5);
                if (ds > 29) return -1;
                dist = dbase[ds] + get_bits(b, dext[ds]);
                if (b->bad || dist > o || o + len > cap) return -1;
                /* 1 <= dist <= o (dbase starts at 1), so out[o - dist] was written:
                 * NOLINTNEXTLINE(clang-analyzer-core.uninitialized.Assign) */
                for (; len > 0; len--, o++) out[o] = out[o - dist];
            }
        } else {
            return -1;
        }
    } while (!final && !b->bad);
    if (b->bad) return -1;
    if (b->bit) { b->bit = 0; b->pos++; }
    return (long)o;
}

static uint32_t adler32_ref(const uint8_t *p, size_t n)
{
    uint32_t a = 1, s = 0;
    size_t i;
    for (i = 0; i < n; i++) {
        a = (a + p[i]) % 65521u;
        s = (s + a) % 65521u;
    }
    return s << 16 | a;
}

static int paeth(int a, int b, int c)
{
    int p = a + b - c, pa = abs(p - a), pb = abs(p - b), pc = abs(p - c);
    return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

/* Parses a whole PNG in memory: signature, chunk CRCs, IHDR, the zlib
 * stream across IDATs, and every pixel against the RGB565 source. */
static void check_png_bytes(const uint8_t *png, size_t len, const uint16_t *px, int w, int h)
{
    static const uint8_t sig[8] = { 0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A };
    size_t pos = 8, zlen = 0, stride = 1 + 3 * (size_t)w, raw_len = stride * (size_t)h;
    uint8_t *z = malloc(len), *raw = malloc(raw_len + 1);
    int nchunks = 0, nidat = 0, seen_iend = 0, bad_px = 0;
    long got;
    bits_in b;
    int x, y, k;
    if (!z || !raw) {
        TEST_FAIL("out of memory");
        free(z);
        free(raw);
        return;
    }
    CHECK_MSG(len >= 8 && memcmp(png, sig, 8) == 0, "bad PNG signature");
    while (pos + 12 <= len && !seen_iend) {
        uint32_t clen = be32(png + pos);
        const uint8_t *type = png + pos + 4;
        if (pos + 12 + clen > len) {
            TEST_FAIL("chunk %d runs past the end", nchunks);
            break;
        }
        /* The CRC covers type and data, not the length field. */
        CHECK_MSG(crc32_bits(type, 4 + clen) == be32(png + pos + 8 + clen), "chunk %d (%.4s) has a bad CRC",
                  nchunks, (const char *)type);
        if (nchunks == 0) {
            CHECK_MSG(memcmp(type, "IHDR", 4) == 0 && clen == 13, "first chunk is not a 13-byte IHDR");
            if (clen == 13) {
                const uint8_t *d = png + pos + 8;
                CHECK_EQ(be32(d), (uint32_t)w);
                CHECK_EQ(be32(d + 4), (uint32_t)h);
                CHECK_EQ(d[8], 8);  /* bit depth */
                CHECK_EQ(d[9], 2);  /* truecolour */
                CHECK_EQ(d[10], 0); /* deflate */
                CHECK_EQ(d[11], 0); /* adaptive filtering */
                CHECK_EQ(d[12], 0); /* no interlace */
            }
        }
        if (memcmp(type, "IDAT", 4) == 0) {
            memcpy(z + zlen, png + pos + 8, clen);
            zlen += clen;
            nidat++;
        }
        if (memcmp(type, "IEND", 4) == 0) {
            CHECK_EQ(clen, 0);
            seen_iend = 1;
        }
        pos += 12 + clen;
        nchunks++;
    }
    CHECK_MSG(seen_iend, "no IEND chunk");
    CHECK_MSG(pos == len, "%zu bytes after IEND", len - pos);
    CHECK_MSG(nidat >= 1, "no IDAT chunk");
    /* zlib: CM 8 (deflate), no preset dictionary, header check digit. */
    CHECK_MSG(zlen >= 6 && (z[0] & 0x0F) == 8 && (z[1] & 0x20) == 0 && ((z[0] << 8) | z[1]) % 31 == 0,
              "bad zlib header");
    if (zlen < 6) goto done;
    b.in = z + 2;
    b.n = zlen - 2;
    b.pos = 0;
    b.bit = 0;
    b.bad = 0;
    got = inflate_raw(&b, raw, raw_len + 1);
    CHECK_MSG(got == (long)raw_len, "inflated %ld bytes, want %zu", got, raw_len);
    if (got != (long)raw_len) goto done;
    CHECK_MSG(b.pos + 4 == b.n, "zlib stream: %zu bytes left after Adler-32", b.n - b.pos);
    if (b.pos + 4 <= b.n) CHECK_EQ(be32(b.in + b.pos), adler32_ref(raw, raw_len));
    /* Undo the filters (all five types, in place), then compare: each
     * channel keeps its 5 or 6 source bits on top and is within 1 of the
     * exact v * 255 / max, with 0 and full scale exact. */
    for (y = 0; y < h; y++) {
        uint8_t *row = raw + (size_t)y * stride + 1, *up = y ? row - stride : NULL;
        int ft = row[-1]; /* NOLINT(clang-analyzer-core.uninitialized.Assign): inflated, raw_len checked */
        CHECK_MSG(ft <= 4, "row %d: filter type %d", y, ft);
        for (k = 0; k < 3 * w; k++) {
            int a = k >= 3 ? row[k - 3] : 0, u = up ? up[k] : 0, c = up && k >= 3 ? up[k - 3] : 0;
            int pred = ft == 1 ? a : ft == 2 ? u : ft == 3 ? (a + u) / 2 : ft == 4 ? paeth(a, u, c) : 0;
            row[k] = (uint8_t)(row[k] + pred);
        }
        for (x = 0; x < w && bad_px < 5; x++) {
            unsigned v = px[(size_t)y * w + x];
            unsigned src[3] = { v >> 11, (v >> 5) & 63u, v & 31u }, bitsn[3] = { 5, 6, 5 };
            for (k = 0; k < 3; k++) {
                unsigned maxv = (1u << bitsn[k]) - 1u, o = row[3 * x + k];
                double exact = src[k] * 255.0 / maxv;
                int ok = (o >> (8 - bitsn[k])) == src[k] && o - exact < 1.0 && exact - o < 1.0 &&
                         (src[k] != 0 || o == 0) && (src[k] != maxv || o == 255);
                if (!ok && bad_px++ < 5)
                    TEST_FAIL("pixel (%d, %d) channel %d: source %u of %u, PNG %u", x, y, k, src[k], maxv, o);
            }
        }
    }
done:
    free(z);
    free(raw);
}

/* A test image: gradients, flat bands (long LZ77 matches) and noise (no
 * matches, so the output spans several 64 KB IDAT chunks). */
static uint16_t *test_image(int w, int h, uint32_t seed)
{
    uint16_t *px = malloc(sizeof *px * (size_t)w * (size_t)h);
    int x, y;
    if (!px) return NULL;
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            uint16_t v;
            seed = seed * 1103515245u + 12345u;
            if (y < h / 3) v = (uint16_t)(((x * 31 / (w > 1 ? w - 1 : 1)) << 11) | ((y & 63) << 5) | (x & 31));
            else if (y < h / 2) v = x < w / 2 ? 0x0000 : 0xFFFF;
            else v = (uint16_t)(seed >> 16);
            px[(size_t)y * w + x] = v;
        }
    return px;
}

static void png_stream_is_valid(void)
{
    static const int sizes[][2] = { { 1, 1 }, { 37, 23 }, { 320, 240 } };
    size_t i;
    for (i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        int w = sizes[i][0], h = sizes[i][1];
        uint16_t *px = test_image(w, h, (uint32_t)i + 7u);
        FILE *f = tmpfile();
        uint8_t *buf = NULL;
        long len;
        if (!px || !f) {
            TEST_FAIL("setup failed");
            free(px);
            if (f) fclose(f);
            continue;
        }
        CHECK_EQ(png_write_stream(f, px, w, h), 0);
        len = ftell(f);
        rewind(f);
        if (len > 0 && (buf = malloc((size_t)len)) != NULL && fread(buf, 1, (size_t)len, f) == (size_t)len)
            check_png_bytes(buf, (size_t)len, px, w, h);
        else
            TEST_FAIL("%dx%d: cannot read back %ld bytes", w, h, len);
        free(buf);
        fclose(f);
        free(px);
    }
}

static void png_stream_rejects_bad_sizes(void)
{
    uint16_t px[4] = { 0 };
    FILE *f = tmpfile();
    if (!f) {
        TEST_FAIL("tmpfile failed");
        return;
    }
    CHECK_EQ(png_write_stream(f, px, 0, 1), -1);
    CHECK_EQ(png_write_stream(f, px, 1, 0), -1);
    CHECK_EQ(png_write_stream(f, px, -2, 2), -1);
    CHECK_EQ(png_write_stream(f, px, 8193, 1), -1);
    CHECK_EQ(png_write_stream(f, NULL, 2, 2), -1);
    CHECK_EQ(ftell(f), 0); /* nothing written for a rejected call */
    fclose(f);
}

static void png_write_file_and_failures(void)
{
    static const char *const names[] = { "ok.png", "ok.png.tmp", "full.png", "full.png.tmp" };
    uint16_t *px = test_image(64, 48, 3);
    char missing[300];
    const char *ok, *full, *full_tmp;
    FILE *f;
    if (!px || test_make_tmpdir("host") < 0) {
        free(px);
        return;
    }
    /* Success: the file is a whole PNG and the .tmp beside it is gone. */
    ok = test_tmp_path("ok.png");
    CHECK_MSG(png_write(ok, px, 64, 48, err, sizeof err) == 0, "%s", err);
    CHECK(!exists(test_tmp_path("ok.png.tmp")));
    f = fopen(ok, "rb");
    CHECK(f != NULL);
    if (f) {
        static uint8_t buf[1 << 16];
        size_t n = fread(buf, 1, sizeof buf, f);
        fclose(f);
        check_png_bytes(buf, n, px, 64, 48);
    }

    /* A directory that does not exist: -1, the path named, no file. */
    snprintf(missing, sizeof missing, "%s/no-such-dir/a.png", test_tmpdir);
    CHECK_EQ(png_write(missing, px, 64, 48, err, sizeof err), -1);
    CHECK_STR_HAS(err, missing);
    CHECK_STR_HAS(err, "No such file");
    CHECK(!exists(missing));

    /* Disk full: the path is a symlink to /dev/full, so every write fails
     * with ENOSPC; png_write must say so, write the device in place and
     * leave the link a link (before, it renamed a file over the link). */
    full = test_tmp_path("full.png");
    full_tmp = test_tmp_path("full.png.tmp");
    if (access("/dev/full", W_OK) != 0) {
        fprintf(stderr, "    note: no writable /dev/full, disk-full case skipped\n");
    } else if (symlink("/dev/full", full) != 0) {
        TEST_FAIL("symlink: %s", strerror(errno));
    } else {
        struct stat st;
        CHECK_EQ(png_write(full, px, 64, 48, err, sizeof err), -1);
        CHECK_STR_HAS(err, "No space left");
        CHECK_STR_HAS(err, full);
        CHECK(lstat(full, &st) == 0 && S_ISLNK(st.st_mode));
        CHECK(stat("/dev/full", &st) == 0 && S_ISCHR(st.st_mode));
        CHECK(!exists(full_tmp));
    }

    /* Bad size: -1 with a reason, and no file. */
    CHECK_EQ(png_write(test_tmp_path("ok.png"), px, 0, 48, err, sizeof err), -1);
    CHECK(err[0] != '\0');
    test_remove_tmpdir(names, 4);
    free(px);
}

/* ---- live screenshots and the status line ---- */

/* A small black frame, as if the core had drawn it. */
static void draw_black(int w, int h)
{
    display d;
    int y;
    CHECK(host_display_size(w, h) >= 0);
    d = hal_display();
    memset(d.band, 0, (size_t)w * (size_t)d.band_lines * sizeof *d.band);
    for (y = 0; y < h; y += d.band_lines) d.flush(0, y, w, h - y < d.band_lines ? h - y : d.band_lines, d.band);
}

static void live_screenshot_result_in_status_line(void)
{
    static const char *const names[] = { "screenshot-001.png", "screenshot-002.png" };
    static const char info[] = "Chain2  scale 1  60 fps";
    char dir[300], not_dir[300], line[512], want[400];
    if (test_make_tmpdir("host") < 0) return;
    snprintf(dir, sizeof dir, "%s", test_tmpdir);
    snprintf(not_dir, sizeof not_dir, "%s/screenshot-001.png", test_tmpdir);
    draw_black(16, 12);

    /* Saved: the result follows the usual status, for as long as it is shown. */
    host_set_screenshot_dir(dir);
    hal_screenshot();
    CHECK_EQ(host_screenshot_failed(), 0);
    CHECK(exists(not_dir));
    host_status_line(line, sizeof line, info, 1);
    snprintf(want, sizeof want, "%s  saved %s", info, not_dir);
    CHECK_MSG(strcmp(line, want) == 0, "'%s', want '%s'", line, want);
    host_status_line(line, sizeof line, info, 0);
    CHECK_MSG(strcmp(line, "Chain2  scale 1  60 fps  h: help  s: pause  q: quit") == 0, "'%s'", line);

    /* --out is a file: the reason, not "no free name"; it comes first. */
    host_set_screenshot_dir(not_dir);
    hal_screenshot();
    CHECK_EQ(host_screenshot_failed(), 1);
    host_status_line(line, sizeof line, info, 1);
    CHECK_MSG(strncmp(line, "cannot write ", 13) == 0, "'%s' should start with the failure", line);
    CHECK_STR_HAS(line, "Not a directory");
    CHECK_STR_HAS(line, info);

    /* (A full disk while a PNG is written: outfile_full_disk_keeps_the_old_file.) */
    host_set_screenshot_dir(dir);

    /* A failure before the HAL could run (no memory for the frame). */
    host_screenshot_error("out of memory for the screenshot");
    host_status_line(line, sizeof line, info, 1);
    CHECK_MSG(strcmp(line, "out of memory for the screenshot  Chain2  scale 1  60 fps") == 0, "'%s'", line);

    /* The next one works again and says so. */
    hal_screenshot();
    CHECK_EQ(host_screenshot_failed(), 0);
    host_status_line(line, sizeof line, info, 1);
    CHECK_STR_HAS(line, "60 fps  saved ");
    CHECK_STR_HAS(line, "screenshot-002.png");
    host_set_screenshot_dir(".");
    test_remove_tmpdir(names, 2);
}


/* ---- output files (host/outfile.c) ---- */

/* How many names a directory holds (. and .. aside), or -1. */
static int entries(const char *dir)
{
    DIR *d = opendir(dir);
    const struct dirent *e;
    int n = 0;
    if (!d) return -1;
    while ((e = readdir(d)) != NULL)
        if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0) n++;
    closedir(d);
    return n;
}

static int file_is(const char *path, const char *want)
{
    char buf[256];
    size_t n;
    FILE *f = fopen(path, "rb");
    if (!f) return 0;
    n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    return strcmp(buf, want) == 0;
}

static int put(const char *path, const char *text)
{
    outfile o;
    char why[200];
    if (outfile_open(&o, path, why, sizeof why) < 0) {
        snprintf(err, sizeof err, "%s", why);
        return -1;
    }
    fputs(text, o.f);
    return outfile_close(&o, err, sizeof err);
}

/* A regular file is replaced whole, by a temporary whose name is new: an
 * old "FILE.tmp" is not touched, and until the close the file is as it was. */
static void outfile_regular_files_replaced_whole(void)
{
    static const char *const names[] = { "a.csv", "a.csv.tmp", "b.csv" };
    const char *a, *atmp;
    outfile o;
    char why[200];
    struct stat st;
    if (test_make_tmpdir("out") < 0) return;
    a = test_tmp_path("a.csv");
    atmp = test_tmp_path("a.csv.tmp");
    write_tmp("a.csv", "old", 3);
    write_tmp("a.csv.tmp", "someone's", 9);
    chmod(a, 0640);
    CHECK_MSG(outfile_open(&o, a, why, sizeof why) == 0, "%s", why);
    fputs("new", o.f);
    fflush(o.f);
    CHECK(file_is(a, "old"));
    CHECK_EQ(entries(test_tmpdir), 3); /* a.csv, a.csv.tmp and the temporary */
    CHECK_MSG(outfile_close(&o, err, sizeof err) == 0, "%s", err);
    CHECK(file_is(a, "new"));
    CHECK(file_is(atmp, "someone's"));
    CHECK(stat(a, &st) == 0 && (st.st_mode & 0777) == 0640);
    CHECK_EQ(entries(test_tmpdir), 2);
    /* Dropped: the temporary goes, the file stays as it was. */
    CHECK(outfile_open(&o, a, why, sizeof why) == 0);
    fputs("half", o.f);
    outfile_drop(&o);
    CHECK(file_is(a, "new"));
    CHECK_EQ(entries(test_tmpdir), 2);
    /* A name not there yet. */
    CHECK_MSG(put(test_tmp_path("b.csv"), "b") == 0, "%s", err);
    CHECK(file_is(test_tmp_path("b.csv"), "b"));
    test_remove_tmpdir(names, 3);
}

/* A symlink to a file: the file replaced, the link kept; a link to nothing
 * refused; a FIFO written in place, never renamed over. */
static void outfile_links_and_fifos(void)
{
    static const char *const names[] = { "target", "link", "dangling", "fifo" };
    const char *link = test_tmp_path("link"), *fifo;
    struct stat st;
    outfile o;
    char why[200];
    pid_t pid;
    int status;
    if (test_make_tmpdir("out") < 0) return;
    link = test_tmp_path("link");
    write_tmp("target", "old", 3);
    CHECK(symlink("target", link) == 0);
    CHECK_MSG(put(link, "new") == 0, "%s", err);
    CHECK(lstat(link, &st) == 0 && S_ISLNK(st.st_mode));
    CHECK(file_is(test_tmp_path("target"), "new"));
    CHECK(symlink("nowhere", test_tmp_path("dangling")) == 0);
    CHECK_EQ(outfile_open(&o, test_tmp_path("dangling"), why, sizeof why), -1);
    CHECK_STR_HAS(why, "symbolic link to nothing");
    CHECK(lstat(test_tmp_path("dangling"), &st) == 0 && S_ISLNK(st.st_mode));
    CHECK(!exists(test_tmp_path("nowhere")));

    fifo = test_tmp_path("fifo");
    if (mkfifo(fifo, 0600) != 0) {
        TEST_FAIL("mkfifo: %s", strerror(errno));
    } else if ((pid = fork()) == 0) {
        /* The reader: exits 0 if it read exactly "through". */
        char buf[32];
        int fd = open(fifo, O_RDONLY);
        ssize_t n = fd < 0 ? -1 : read(fd, buf, sizeof buf);
        _exit(n == 7 && memcmp(buf, "through", 7) == 0 ? 0 : 1);
    } else {
        CHECK_MSG(outfile_open(&o, fifo, why, sizeof why) == 0, "%s", why);
        if (o.f) {
            CHECK_EQ(o.seekable, 0);
            fputs("through", o.f);
            CHECK_MSG(outfile_close(&o, err, sizeof err) == 0, "%s", err);
        }
        CHECK(waitpid(pid, &status, 0) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0);
        CHECK(lstat(fifo, &st) == 0 && S_ISFIFO(st.st_mode));
    }
    test_remove_tmpdir(names, 4);
}

/* A full disk while a regular file is written (the temporary's descriptor
 * made /dev/full's): the error named, the temporary gone, the old file as it was. */
static void outfile_full_disk_keeps_the_old_file(void)
{
    static const char *const names[] = { "keep.png" };
    static char big[65536];
    const char *keep;
    outfile o;
    char why[200];
    int full = open("/dev/full", O_WRONLY);
    if (full < 0) {
        fprintf(stderr, "    note: no /dev/full, disk-full case skipped\n");
        return;
    }
    if (test_make_tmpdir("out") < 0) {
        close(full);
        return;
    }
    keep = test_tmp_path("keep.png");
    write_tmp("keep.png", "old", 3);
    CHECK_MSG(outfile_open(&o, keep, why, sizeof why) == 0, "%s", why);
    if (o.f) {
        CHECK(dup2(full, fileno(o.f)) >= 0);
        fwrite(big, 1, sizeof big, o.f);
        CHECK_EQ(outfile_close(&o, err, sizeof err), -1);
        CHECK_STR_HAS(err, "No space left on device");
    }
    close(full);
    CHECK(file_is(keep, "old"));
    CHECK_EQ(entries(test_tmpdir), 1);
    test_remove_tmpdir(names, 1);
}

/* A path of 4095 characters (the longest there is): its temporary cannot
 * take its name, so a run that fails leaves the old file, and one that
 * succeeds replaces it. */
static void outfile_longest_path(void)
{
    char path[4096], dir[4096];
    size_t n;
    outfile o;
    char why[200];
    if (test_make_tmpdir("out") < 0) return;
    snprintf(dir, sizeof dir, "%s", test_tmpdir);
    /* Directories of 200 characters, then a file name that ends at 4095. */
    while (strlen(dir) + 1 + 200 + 1 + 100 < 4095) {
        n = strlen(dir);
        dir[n] = '/';
        memset(dir + n + 1, 'd', 200);
        dir[n + 201] = '\0';
        CHECK(mkdir(dir, 0700) == 0);
    }
    n = strlen(dir);
    memcpy(path, dir, n);
    path[n] = '/';
    memset(path + n + 1, 'f', 4095 - n - 1);
    path[4095] = '\0';
    CHECK_EQ(strlen(path), 4095);
    {
        FILE *f = fopen(path, "w");
        CHECK(f != NULL);
        if (f) {
            fputs("old", f);
            fclose(f);
        }
    }
    CHECK_MSG(outfile_open(&o, path, why, sizeof why) == 0, "%s", why);
    if (o.f) {
        fputs("half", o.f);
        outfile_drop(&o);
    }
    CHECK(file_is(path, "old"));
    CHECK_MSG(put(path, "new") == 0, "%s", err);
    CHECK(file_is(path, "new"));
    CHECK_EQ(entries(dir), 1);
    {
        char cmd[200];
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", test_tmpdir);
        CHECK(system(cmd) == 0);
    }
}

/* A signal while a temporary is open: the temporary removed, and the
 * program ends by that signal. */
static void outfile_signal_removes_temporaries(void)
{
    static const int sigs[] = { SIGINT, SIGTERM, SIGHUP, SIGPIPE };
    size_t k;
    if (test_make_tmpdir("out") < 0) return;
    for (k = 0; k < sizeof sigs / sizeof sigs[0]; k++) {
        int status;
        pid_t pid = fork();
        if (pid == 0) {
            outfile a, b;
            char why[200];
            signal(sigs[k], SIG_DFL);
            outfile_catch_signals();
            if (outfile_open(&a, test_tmp_path("t.csv"), why, sizeof why) < 0 ||
                outfile_open(&b, test_tmp_path("s.wav"), why, sizeof why) < 0)
                _exit(3);
            fputs("half", a.f);
            fflush(a.f);
            raise(sigs[k]);
            _exit(4);
        }
        CHECK(waitpid(pid, &status, 0) == pid);
        CHECK_MSG(WIFSIGNALED(status) && WTERMSIG(status) == sigs[k], "signal %d: status %#x", sigs[k], status);
        CHECK_MSG(entries(test_tmpdir) == 0, "signal %d left %d files", sigs[k], entries(test_tmpdir));
    }
    test_remove_tmpdir(NULL, 0);
}

/* Two outputs name one file: by name, through a link, and "-". */
static void outfile_same_file_found(void)
{
    static const char *const names[] = { "x", "ln" };
    outfile_id a, b;
    char rel[300];
    if (test_make_tmpdir("out") < 0) return;
    outfile_identify(&a, test_tmp_path("x"));
    snprintf(rel, sizeof rel, "%s/./x", test_tmpdir);
    outfile_identify(&b, rel);
    CHECK(outfile_same(&a, &b)); /* neither there yet: the directory and name */
    write_tmp("x", "", 0);
    CHECK(symlink("x", test_tmp_path("ln")) == 0);
    outfile_identify(&a, test_tmp_path("x"));
    outfile_identify(&b, test_tmp_path("ln"));
    CHECK(outfile_same(&a, &b)); /* there: device and inode */
    outfile_identify(&b, test_tmp_path("y"));
    CHECK(!outfile_same(&a, &b));
    outfile_identify(&a, "-");
    outfile_identify(&b, "-");
    CHECK(outfile_same(&a, &b) || a.chardev);
    outfile_identify(&a, "/dev/null");
    outfile_identify(&b, "/dev/null");
    CHECK(!outfile_same(&a, &b)); /* a character device: sharing it is harmless */
    test_remove_tmpdir(names, 2);
}

/* The terminal's numbers are held, not overflowed (UBSan stopped here). */
static void terminal_huge_parameters(void)
{
    term_input in = feed("\x1b[99999999999A");
    CHECK_EQ(in.buttons, BTN_SCALE_UP);
    in = feed("\x1b[1111111111111111111111~");
    CHECK_EQ(in.buttons, 0); /* no key is 11 when cut short */
    in = feed("\x1b[99999999999;5P");
    CHECK_EQ(in.buttons, 0);
    in = feed("\x1b[11~");
    CHECK_EQ(in.buttons, BTN_HELP);
}

/* A byte-order mark before the first line; "F: name"; the limit of
 * decimals named as the reason. */
static void script_bom_colon_space_decimals(void)
{
    static const char bom[] = "\xEF\xBB\xBF" "10 help\n20: next\n";
    static const char *const names[] = { "bom.txt", "bad.txt" };
    const char *path;
    if (test_make_tmpdir("host") < 0) return;
    path = write_tmp("bom.txt", bom, sizeof bom - 1);
    script_reset();
    CHECK_MSG(script_parse_file(&sc, path, err, sizeof err) == 0, "%s", err);
    CHECK_EQ(sc.n, 2);
    CHECK_EQ(sc.ev[0].buttons, BTN_HELP);
    CHECK_EQ(sc.ev[1].buttons, BTN_NEXT);
    path = write_tmp("bad.txt", "\xEF\xBB\xBF" "10 jump\n", 11);
    script_reset();
    CHECK_EQ(script_parse_file(&sc, path, err, sizeof err), -1);
    CHECK_STR_HAS(err, "bad.txt:1, column 4: unknown button 'jump'");
    script_reset();
    CHECK_MSG(script_parse_inline(&sc, "10: next,12:\thelp", err, sizeof err) == 0, "%s", err);
    CHECK_EQ(sc.n, 2);
    CHECK_EQ(sc.ev[0].buttons, BTN_NEXT);
    script_reset();
    CHECK_EQ(script_parse_inline(&sc, "5:drag 0.1234567891 5", err, sizeof err), -1);
    CHECK_STR_HAS(err, "drag X '0.1234567891' has more than 9 decimals");
    CHECK_EQ(script_parse_inline(&sc, "5:drag 3 0.123456789", err, sizeof err), 0);
    test_remove_tmpdir(names, 2);
}

/* 16.7 M frames of sound fill a WAV's 32-bit sizes: one more is refused. */
static void cli_wav_over_4_gib(void)
{
    CHECK_EQ(cli("--headless", "--frames", "16777215", "--sound-out", "s.wav", NULL), 0);
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "16777216", "--sound-out", "s.wav", NULL), "4 GiB",
                     "16777215 frames");
    CHECK_EQ(cli("--headless", "--frames", "16777216", NULL), 0);
}

static void crc_at_lists_parse_and_are_checked(void)
{
    CHECK_EQ(cli("--headless", "--frames", "1800", "--crc-at", "1,180,1800", NULL), 0);
    CHECK_EQ(opt.crcs.n, 3);
    CHECK_EQ(opt.crcs.f[0], 1);
    CHECK_EQ(opt.crcs.f[2], 1800);
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "10", "--crc-at", "1,x", NULL), "argument 5", "item 2");
    EXPECT_CLI_ERROR(cli("--headless", "--frames", "10", "--crc-at", "11", NULL), "--crc-at frame 11", "--frames 10");
    EXPECT_CLI_ERROR(cli("--crc-at", "1", NULL), "need --headless", NULL);
}

static void crc32_gives_the_standard_check_value(void)
{
    /* CRC-32/ISO-HDLC of "123456789" is 0xCBF43926 (the catalogue's check
     * value); pixels are folded as little-endian byte pairs. */
    static const uint16_t px[4] = { 0x3231, 0x3433, 0x3635, 0x3837 };
    uint32_t c = crc32_end(crc32_add(crc32_begin(), (const uint8_t *)"123456789", 9));
    CHECK_EQ(c, 0xCBF43926u);
    c = crc32_add_pixels(crc32_begin(), px, 4);
    CHECK_EQ(crc32_end(crc32_add(c, (const uint8_t *)"9", 1)), 0xCBF43926u);
}

TEST_SUITE(host,
           TEST(crc_at_lists_parse_and_are_checked),
           TEST(crc32_gives_the_standard_check_value),
           TEST(inline_scripts_parse),
           TEST(every_button_name),
           TEST(buttons_at_ors_same_frame),
           TEST(malformed_inline_scripts), TEST(both_forms_and_pointer_events),
           TEST(malformed_pointer_events), TEST(terminal_mouse_reports), TEST(terminal_colours), TEST(terminal_256_gradient), TEST(terminal_pause_and_step),
           TEST(script_file_parses_comments_blanks_crlf),
           TEST(script_file_errors),
           TEST(script_file_missing_or_unreadable),
           TEST(script_file_binary_rejected),
           TEST(script_file_utf8_comments),
           TEST(cli_defaults),
           TEST(cli_every_option),
           TEST(cli_errors_name_the_argument),
           TEST(cli_errors_between_options),
           TEST(png_stream_is_valid),
           TEST(png_stream_rejects_bad_sizes),
           TEST(png_write_file_and_failures),
           TEST(live_screenshot_result_in_status_line),
           TEST(outfile_regular_files_replaced_whole), TEST(outfile_links_and_fifos),
           TEST(outfile_full_disk_keeps_the_old_file), TEST(outfile_longest_path),
           TEST(outfile_signal_removes_temporaries), TEST(outfile_same_file_found),
           TEST(terminal_huge_parameters), TEST(script_bom_colon_space_decimals),
           TEST(cli_wav_over_4_gib));
