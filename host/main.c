/* main.c: the host toy. Live in the terminal, or headless with a script,
 * trace, hash and screenshots (the command line of README.md). */
#define _POSIX_C_SOURCE 200809L
#include "cli.h"
#include "hal_host.h"
#include "outfile.h"
#include "png.h"
#include "term.h"
#include "wav.h"
#include "../firmware/crc32.h"
#include "../firmware/sound.h"
#include "../hal/core_api.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>


/* The core in the scalar --scalar names (hal/core_api.h). */
static const core_api *core = &core_api_q16;

static const core_api *host_core(int kind)
{
    if (kind == CLI_FLOAT) return &core_api_float;
    if (kind == CLI_DOUBLE) return &core_api_double;
    return &core_api_q16;
}
static cli_options opt;
static outfile trace_out;
static FILE *trace_file;        /* trace_out.f while the trace is open */
static wav_file sound_file;
static uint32_t sound_crc;
static int pictures;            /* PNGs written by this run */

static void drop_trace(void)
{
    outfile_drop(&trace_out);
    trace_file = NULL;
    wav_drop(&sound_file);
}


/* One message, exit status 2, and no half-written trace left behind. */
static int die(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "ballspring: ");
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    drop_trace();
    return 2;
}

/* Opens --sound-out if given; 0, or a die() status. */
static int sound_open(void)
{
    char err[4200];
    sound_crc = crc32_begin();
    if (opt.sound_out && wav_open(&sound_file, opt.sound_out, SOUND_RATE, err, sizeof err) < 0)
        return die("%s", err);
    return 0;
}

/* The frame's sound: into the WAV and the samples' CRC. */
static void sound_frame(void)
{
    int16_t s[SOUND_FRAME];
    core->sound(s);
    sound_crc = crc32_add_pixels(sound_crc, (const uint16_t *)s, SOUND_FRAME);
    if (sound_file.f) wav_write(&sound_file, s, SOUND_FRAME);
}

static int sound_close(void)
{
    char err[4200];
    if (wav_close(&sound_file, err, sizeof err) < 0) return die("%s", err);
    return 0;
}

/* The frame last drawn, its size and what its draw flushed: a frame asked
 * for twice (a screenshot and a CRC at one frame) is drawn once. */
static uint32_t drawn_frame = UINT32_MAX, drawn_crc;
static int drawn_w, drawn_h;

/* Draws the toy at w x h: what changed since the last draw, or all of it
 * with --redraw full or on a new frame buffer. Returns 0, or -1 if out of
 * memory. */
static int draw(int w, int h)
{
    display d;
    int made = host_display_size(w, h);
    uint32_t frame = core->state().frame;
    if (made < 0) return -1;
    if (frame == drawn_frame && w == drawn_w && h == drawn_h && made == 0) return 0;
    if (made || opt.redraw_full) core->redraw();
    d = hal_display();
    host_flushed_reset();
    core->draw(&d);
    drawn_frame = frame;
    drawn_w = w;
    drawn_h = h;
    drawn_crc = host_flushed_crc();
    return 0;
}

static void trace_frame(uint32_t f)
{
    int i, n = core->state().npoints;
    for (i = 0; i < n; i++) {
        core_ball p = core->ball(i);
        fprintf(trace_file, "%u,%d,%d,%.5f,%.5f,%.5f\n", (unsigned)f, p.body, p.index, p.x, p.y, p.r);
    }
}

/* Draws the current state at --size and writes it as a PNG at path. */
static int shoot(const char *path, char *err, size_t errlen)
{
    if (draw(opt.width, opt.height) < 0) {
        snprintf(err, errlen, "out of memory for a %dx%d frame", opt.width, opt.height);
        return -1;
    }
    return host_write_png(path, err, errlen);
}

static int listed(const cli_frames *l, uint32_t f)
{
    int k;
    for (k = 0; k < l->n; k++)
        if (l->f[k] == f) return 1;
    return 0;
}

/* --crc-at: the CRC-32 of what the frame's draw at --size flushed, each
 * rectangle's place and pixels in order, as the boards fold their flushes
 * (hal/programs/demo.c). */
static int crc_at(uint32_t f)
{
    if (!listed(&opt.crcs, f)) return 0;
    if (draw(opt.width, opt.height) < 0) return die("out of memory");
    printf("crc %u %08x\n", (unsigned)f, (unsigned)drawn_crc);
    return 0;
}

static int shots_at(uint32_t f)
{
    char path[4096], err[600];
    if (listed(&opt.shots, f)) {
        if (snprintf(path, sizeof path, "%s/frame-%06u.png", opt.out, (unsigned)f) >= (int)sizeof path)
            return die("--out %s: too long a path for frame-%06u.png", opt.out, (unsigned)f);
        if (shoot(path, err, sizeof err) < 0) return die("%s", err);
        pictures++;
    }
    return crc_at(f);
}

/* A scripted or live screenshot: the frame at --size, named and saved by
 * the HAL, which keeps the result line. Returns 0, or -1 if it failed. */
static int screenshot(void)
{
    if (draw(opt.width, opt.height) < 0) {
        host_screenshot_error("out of memory for the screenshot");
        return -1;
    }
    hal_screenshot();
    if (host_screenshot_failed()) return -1;
    pictures++;
    return 0;
}

static int needs_out_dir(void)
{
    int k;
    for (k = 0; k < opt.script.n; k++)
        if (opt.script.ev[k].buttons & BTN_SCREENSHOT) return 1;
    return opt.shots.n > 0;
}

/* What a headless run did, on stderr, so that stdout stays the numbers. */
static void summary(uint32_t ran)
{
    char files[8800] = "";
    size_t n = 0;
    if (pictures)
        n += (size_t)snprintf(files + n, sizeof files - n, "; %d PNG%s in %s%s", pictures,
                              pictures == 1 ? "" : "s", opt.out,
                              strcmp(opt.out, ".") == 0 ? " (the current directory; --out DIR for another)" : "");
    if (opt.trace && n < sizeof files)
        n += (size_t)snprintf(files + n, sizeof files - n, "; the trace in %s", opt.trace);
    if (opt.sound_out && n < sizeof files)
        snprintf(files + n, sizeof files - n, "; the sound in %s", opt.sound_out);
    fprintf(stderr, "ballspring: ran %u frame%s, %s at the end%s\n", (unsigned)ran, ran == 1 ? "" : "s",
            core->scene_label(core->state().scene), files[0] ? files : "; wrote no file");
}

static int headless(void)
{
    uint32_t f, ran = 0;
    int rc;
    if (needs_out_dir()) {
        struct stat st;
        if (stat(opt.out, &st) != 0) return die("--out %s: %s", opt.out, strerror(errno));
        if (!S_ISDIR(st.st_mode)) return die("--out %s: not a directory", opt.out);
        if (access(opt.out, W_OK | X_OK) != 0) return die("--out %s: %s", opt.out, strerror(errno));
    }
    if (opt.trace) {
        char why[200];
        if (outfile_open(&trace_out, opt.trace, why, sizeof why) < 0) return die("--trace %s: %s", opt.trace, why);
        trace_file = trace_out.f;
        fputs("frame,body,point,x,y,r\n", trace_file);
        trace_frame(0);
    }
    if ((rc = sound_open()) != 0) return rc;
    host_set_screenshot_dir(opt.out);
    if ((rc = shots_at(0)) != 0) return rc;
    for (f = 1; f <= opt.frames; f++) {
        core_events ev;
        script_step st = script_at(&opt.script, f);
        /* A pointer event holds until the next one. */
        if (st.pointer == SCRIPT_DRAG) core->point_world(st.x, st.y, 1);
        if (st.pointer == SCRIPT_RELEASE) core->release();
        ev = core->step(st.buttons);
        ran = f;
        sound_frame();
        if (trace_file) trace_frame(f);
        if (ev.screenshot && screenshot() < 0) return die("%s", host_last_screenshot());
        if ((rc = shots_at(f)) != 0) return rc;
        if (ev.quit) break;
    }
    /* The numbers first: if standard output cannot take them, the run
     * failed, and its files are not put in place. */
    if (opt.hash) printf("hash %08x\n", (unsigned)core->hash());
    if (opt.sound_crc) printf("sound %08x\n", (unsigned)crc32_end(sound_crc));
    errno = 0;
    if (fflush(stdout) != 0 || ferror(stdout)) return die("standard output: %s", strerror(errno ? errno : EIO));
    if (trace_file) {
        char why[200];
        trace_file = NULL;
        if (outfile_close(&trace_out, why, sizeof why) < 0) return die("--trace %s: %s", opt.trace, why);
    }
    if ((rc = sound_close()) != 0) return rc;
    if (!opt.quiet) summary(ran);
    return 0;
}

static double seconds(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

static int live(void)
{
#define SOUND_LABEL(name, label) label,
    static const char *const sound_names[SOUND_COUNT] = { SOUND_TABLE(SOUND_LABEL) };
#undef SOUND_LABEL
    char err[256], info[256], status[512], note[96] = "";
    double fps_t0 = seconds(), phys_us = 0, phys_shown = 0;
    int fps = 0, frames = 0, shot_shown = 0, note_shown = 0, pic_w = 0, pic_h = 0;
    uint8_t sound = SOUND_NONE;
    int paused = 0;
    uint32_t waiting = 0;   /* buttons pressed while paused */
    /* The help as the terminal's own text, not drawn into the picture. */
    core->help_style(KEYS_KEYBOARD, 0);
    /* The files first, so that a message about one is seen on the
     * terminal rather than wiped with the alternate screen. */
    if (sound_open() != 0) return 2;
    if (term_open(err, sizeof err) < 0) return die("%s (use --headless --frames N)", err);
    host_set_paced(1);
    host_set_screenshot_dir(opt.out);
    for (;;) {
        int cols, rows, w, h;
        double t0, t1;
        core_events ev;
        core_state now = core->state();
        term_input in = term_read_input();
        uint32_t pressed = in.buttons & ~now.held;
        int level = now.scale_level;
        if (in.mouse && pic_w > 0) {
            /* A cell is a pixel across and two down (half blocks): the
             * pointer is at the cell's upper half, on the picture last drawn
             * where it was drawn. */
            int ox, oy;
            display d = { pic_w, pic_h, 0, NULL, NULL };
            pointer p;
            term_origin(&ox, &oy);
            p.x = in.col - ox;
            p.y = 2 * (in.row - oy);
            p.down = (uint8_t)in.down;
            core->point(&d, &p);
        }
        /* Paused (s), the toy stands still but for a single step (.); the
         * buttons pressed meanwhile wait for the next step, but quit. */
        if (in.pause & 1) paused = !paused;
        if (in.step) paused = 1;
        waiting |= in.buttons;
        if (paused && !in.step) {
            if (waiting & BTN_QUIT) break;
            ev = (core_events){ 0, 0, SOUND_NONE };
            t0 = t1 = seconds();
        } else {
            t0 = seconds();
            ev = core->step(waiting);
            t1 = seconds();
            waiting = 0;
            sound_frame();
        }
        now = core->state();
        /* A press that cannot change the scale says why, for three seconds. */
        if ((pressed & BTN_SCALE_UP) && level == 0) {
            snprintf(note, sizeof note, "scale %s is the largest already  ", core->scale_label(0));
            note_shown = 180;
        } else if ((pressed & BTN_SCALE_DOWN) && level == CORE_SCALE_LEVELS - 1) {
            snprintf(note, sizeof note, "scale %s is the smallest already  ", core->scale_label(CORE_SCALE_LEVELS - 1));
            note_shown = 180;
        }
        if (now.help) {
            char lines[CORE_HELP_LINES + 3][CORE_HELP_CHARS];
            const char *text[CORE_HELP_LINES + 3];
            int i, col = 0, n = core->help_lines(lines);
            /* The pointer's line, its words in the column the others use. */
            while (lines[1][col] && !(lines[1][col] == ' ' && lines[1][col + 1] == ' ')) col++;
            while (lines[1][col] == ' ') col++;
            snprintf(lines[n++], CORE_HELP_CHARS, "%-*s%s", col, "mouse", "grab, throw");
            snprintf(lines[n++], CORE_HELP_CHARS, "%-*s%s", col, "s", "pause, go on");
            snprintf(lines[n++], CORE_HELP_CHARS, "%-*s%s", col, ".", "one step");
            for (i = 0; i < n; i++) text[i] = lines[i];
            term_set_text(text, n);
        } else {
            term_set_text(NULL, 0);
        }
        if (t1 > t0) phys_us = phys_us * 0.9 + (t1 - t0) * 1e6 * 0.1;
        if (ev.sound != SOUND_NONE) sound = ev.sound;
        if (ev.quit) break;
        if (ev.screenshot) {
            screenshot(); /* a failure is shown, and the toy goes on */
            shot_shown = 180; /* show the result for three seconds */
        }
        term_size(&cols, &rows);
        term_fit(cols, rows, 4, 3, &w, &h);
        if (w < 4 || h < 4 || draw(w, h) < 0) {
            term_draw(NULL, 0, 0, "terminal too small");
        } else {
            snprintf(info, sizeof info, "%s%s%s  scale %s  %d fps  physics %.1f us  sound %s",
                     paused ? "PAUSED (s: go on, .: one step)  " : "", note_shown > 0 ? note : "", core->scene_label(now.scene), core->scale_label(now.scale_level), fps, phys_shown,
                     sound_names[sound]);
            host_status_line(status, sizeof status, info, shot_shown > 0);
            term_draw(host_frame(), w, h, status);
            pic_w = w;
            pic_h = h;
        }
        if (shot_shown > 0) shot_shown--;
        if (note_shown > 0) note_shown--;
        frames++;
        /* Once a second, so that the status line (and what the terminal is
         * sent) changes no more often. */
        if (t1 - fps_t0 >= 1.0) {
            fps = frames;
            phys_shown = phys_us;
            frames = 0;
            fps_t0 = t1;
        }
        hal_wait_frame();
    }
    term_close();
    return sound_close();
}

/* Two outputs at one file, refused before anything is written: the trace,
 * the WAV, the PNGs, and standard output when it carries numbers. Returns
 * 0 or a die() status. */
static int check_outputs(void)
{
    enum { MAXOUT = 2 + CLI_MAX_FRAMES + 1 };
    static outfile_id id[MAXOUT];
    static char names[CLI_MAX_FRAMES][4200];
    static const char *what[MAXOUT];
    int n = 0, i, j, k, shots = !opt.headless;
    for (k = 0; k < opt.script.n; k++)
        if (opt.script.ev[k].buttons & BTN_SCREENSHOT) shots = 1;
    if (opt.trace) {
        what[n] = "--trace";
        outfile_identify(&id[n++], opt.trace);
    }
    if (opt.sound_out) {
        what[n] = "--sound-out";
        outfile_identify(&id[n++], opt.sound_out);
    }
    for (k = 0; k < opt.shots.n; k++) {
        if (snprintf(names[k], sizeof names[k], "%s/frame-%06u.png", opt.out, (unsigned)opt.shots.f[k]) >=
            (int)sizeof names[k])
            return die("--out %s: too long a path", opt.out);
        what[n] = "--screenshot-at";
        outfile_identify(&id[n++], names[k]);
    }
    if (opt.hash || opt.crcs.n || opt.sound_crc) {
        what[n] = opt.hash ? "--hash" : opt.crcs.n ? "--crc-at" : "--sound-crc";
        outfile_identify(&id[n++], "-");
    }
    for (i = 0; i < n; i++)
        for (j = i + 1; j < n; j++)
            if (outfile_same(&id[i], &id[j]))
                return die("%s and %s both write %s: give each its own file", what[i], what[j],
                           id[j].path[0] == '-' && !id[j].path[1] ? "to standard output" : id[i].path);
    /* A scripted or live screenshot takes the first free DIR/screenshot-NNN.png. */
    if (shots) {
        outfile_id dir;
        outfile_identify(&dir, opt.out);
        for (i = 0; i < n && i < 2; i++) {
            const char *b = id[i].base;
            if (dir.kind == 1 && id[i].ddev == dir.dev && id[i].dino == dir.ino && strncmp(b, "screenshot-", 11) == 0 &&
                strlen(b) == 18 && strcmp(b + 14, ".png") == 0 && b[11] >= '0' && b[11] <= '9' &&
                b[12] >= '0' && b[12] <= '9' && b[13] >= '0' && b[13] <= '9')
                return die("%s %s is where a screenshot may be saved: give it another name", what[i], id[i].path);
        }
    }
    return 0;
}

/* Standard output flushed and closed: a failure there (a full disk, a
 * closed descriptor) is the run's failure. Returns rc, or 2. */
static int close_stdout(int rc)
{
    int en = 0;
    errno = 0;
    if (fflush(stdout) != 0 || ferror(stdout)) en = errno ? errno : EIO;
    errno = 0;
    if (fclose(stdout) != 0 && !en) en = errno ? errno : EIO;
    if (en) {
        fprintf(stderr, "ballspring: standard output: %s\n", strerror(en));
        rc = 2;
    }
    /* stderr too: nowhere left to say it, but the status does. */
    if (fflush(stderr) != 0 || ferror(stderr)) rc = 2;
    return rc;
}

int main(int argc, char **argv)
{
    char err[1200];
    int rc;
    outfile_guard_std_fds();
    outfile_catch_signals();
    if (cli_parse(&opt, argc, argv, err, sizeof err) < 0) {
        fprintf(stderr, "ballspring: %s\n", err);
        return 2;
    }
    if (opt.help) {
        cli_usage(stdout);
        return close_stdout(0);
    }
    if (opt.version) {
        printf("%s\n", CLI_VERSION);
        return close_stdout(0);
    }
    if ((rc = check_outputs()) != 0) return rc;
    host_set_gray4(opt.gray4);
    core = host_core(opt.scalar);
    core->init(opt.seed, opt.scene);
    core->help_style((keys_id)opt.keys, 1);
    return close_stdout(opt.headless ? headless() : live());
}
