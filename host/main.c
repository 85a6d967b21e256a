/* main.c: the host toy. Live in the terminal, or headless with a script,
 * trace, hash and screenshots (the command line of DESIGN.md). */
#define _POSIX_C_SOURCE 200809L
#include "cli.h"
#include "hal_host.h"
#include "png.h"
#include "term.h"
#include "../firmware/game.h"
#include "../firmware/scene.h"
#include "../firmware/config.h"
#include "../hal/crc32.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

_Static_assert(SCALAR == SCALAR_Q16, "the host toy runs the firmware's Q16.16 build");

static game g;
static cli_options opt;
static char trace_tmp[4096];
static FILE *trace_file;

static void drop_trace(void)
{
    if (trace_file) fclose(trace_file);
    trace_file = NULL;
    if (trace_tmp[0]) remove(trace_tmp);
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

/* Draws the toy on the host display at its present size. */
static void draw(void)
{
    hal_display_info d = hal_display();
    game_draw(&g, &d);
}

static double world_units(scalar s) { return (double)s / 65536.0; }

static void trace_frame(uint32_t f)
{
    const sim_world *w = &g.world;
    int b, i;
    for (b = 0; b < w->nbodies; b++)
        for (i = 0; i < w->body[b].npoints; i++) {
            const sim_point *p = &w->pt[w->body[b].first_point + i];
            fprintf(trace_file, "%u,%d,%d,%.5f,%.5f,%.5f\n", (unsigned)f, b, i,
                    world_units(p->pos.x), world_units(p->pos.y), world_units(p->radius));
        }
}

/* Draws the current state at --size and writes it as a PNG at path. */
static int shoot(const char *path, char *err, size_t errlen)
{
    if (host_display_size(opt.width, opt.height) < 0) {
        snprintf(err, errlen, "out of memory for a %dx%d frame", opt.width, opt.height);
        return -1;
    }
    draw();
    return host_write_png(path, err, errlen);
}

static int listed(const cli_frames *l, uint32_t f)
{
    int k;
    for (k = 0; k < l->n; k++)
        if (l->f[k] == f) return 1;
    return 0;
}

/* --crc-at: the CRC-32 of the frame as drawn at --size, band by band in
 * order, the same fold the boards apply in hal/qemu/demo.c. */
static int crc_at(uint32_t f)
{
    if (!listed(&opt.crcs, f)) return 0;
    if (host_display_size(opt.width, opt.height) < 0) return die("out of memory");
    draw();
    printf("crc %u %08x\n", (unsigned)f,
           (unsigned)crc32_end(crc32_add_pixels(crc32_begin(), host_frame(),
                                                (size_t)opt.width * (size_t)opt.height)));
    return 0;
}

static int shots_at(uint32_t f)
{
    char path[4096], err[600];
    if (listed(&opt.shots, f)) {
        snprintf(path, sizeof path, "%s/frame-%06u.png", opt.out, (unsigned)f);
        if (shoot(path, err, sizeof err) < 0) return die("%s", err);
    }
    return crc_at(f);
}

/* A scripted or live screenshot: the frame at --size, named and saved by
 * the HAL, which keeps the result line. Returns 0, or -1 if it failed. */
static int screenshot(void)
{
    if (host_display_size(opt.width, opt.height) < 0) {
        host_screenshot_error("out of memory for the screenshot");
        return -1;
    }
    draw();
    hal_screenshot();
    return host_screenshot_failed() ? -1 : 0;
}

static int needs_out_dir(void)
{
    int k;
    for (k = 0; k < opt.script.n; k++)
        if (opt.script.ev[k].buttons & HAL_BTN_SCREENSHOT) return 1;
    return opt.shots.n > 0;
}

static int headless(void)
{
    uint32_t f;
    int rc;
    if (needs_out_dir()) {
        struct stat st;
        if (stat(opt.out, &st) != 0) return die("--out %s: %s", opt.out, strerror(errno));
        if (!S_ISDIR(st.st_mode)) return die("--out %s: not a directory", opt.out);
        if (access(opt.out, W_OK | X_OK) != 0) return die("--out %s: %s", opt.out, strerror(errno));
    }
    if (opt.trace) {
        snprintf(trace_tmp, sizeof trace_tmp, "%s.tmp", opt.trace);
        trace_file = fopen(trace_tmp, "w");
        if (!trace_file) {
            trace_tmp[0] = '\0';
            return die("--trace %s: %s", opt.trace, strerror(errno));
        }
        fputs("frame,body,point,x,y,r\n", trace_file);
        trace_frame(0);
    }
    host_set_screenshot_dir(opt.out);
    if ((rc = shots_at(0)) != 0) return rc;
    for (f = 1; f <= opt.frames; f++) {
        game_events ev;
        host_set_buttons(script_buttons_at(&opt.script, f));
        ev = game_step(&g, hal_buttons());
        hal_sound((hal_sound_id)ev.sound);
        if (trace_file) trace_frame(f);
        if (ev.screenshot && screenshot() < 0) return die("%s", host_last_screenshot());
        if ((rc = shots_at(f)) != 0) return rc;
        if (ev.quit) break;
    }
    if (trace_file) {
        int bad = ferror(trace_file);
        bad |= fclose(trace_file) != 0;
        trace_file = NULL;
        if (bad) return die("--trace %s: write failed (disk full?)", opt.trace);
        if (rename(trace_tmp, opt.trace) != 0) return die("--trace %s: %s", opt.trace, strerror(errno));
        trace_tmp[0] = '\0';
    }
    if (opt.hash) printf("hash %08x\n", (unsigned)game_hash(&g));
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
    static const char *const scale_names[SCALE_LEVELS] = { "1", "4/5", "16/25" };
    char err[256], info[256], status[512];
    double fps_t0 = seconds(), phys_us = 0;
    int fps = 0, frames = 0, shot_shown = 0;
    if (term_open(err, sizeof err) < 0) return die("%s (use --headless --frames N)", err);
    host_set_paced(1);
    host_set_screenshot_dir(opt.out);
    for (;;) {
        int cols, rows, w, h;
        double t0, t1;
        game_events ev;
        host_set_buttons(term_read_buttons());
        t0 = seconds();
        ev = game_step(&g, hal_buttons());
        t1 = seconds();
        phys_us = phys_us * 0.9 + (t1 - t0) * 1e6 * 0.1;
        hal_sound((hal_sound_id)ev.sound);
        if (ev.quit) break;
        if (ev.screenshot) {
            screenshot(); /* a failure is shown, and the toy goes on */
            shot_shown = 180; /* show the result for three seconds */
        }
        term_size(&cols, &rows);
        term_fit(cols, rows, 4, 3, &w, &h);
        if (w < 4 || h < 4 || host_display_size(w, h) < 0) {
            term_draw(NULL, 0, 0, "terminal too small");
        } else {
            draw();
            snprintf(info, sizeof info, "%s  scale %s  %d fps  physics %.1f us  sound %s",
                     scene_label((scene_id)g.scene), scale_names[g.scale_level], fps, phys_us,
                     host_last_sound());
            host_status_line(status, sizeof status, info, shot_shown > 0);
            term_draw(host_frame(), w, h, status);
        }
        if (shot_shown > 0) shot_shown--;
        frames++;
        if (t1 - fps_t0 >= 1.0) {
            fps = frames;
            frames = 0;
            fps_t0 = t1;
        }
        hal_wait_frame();
    }
    term_close();
    return 0;
}

int main(int argc, char **argv)
{
    char err[1200];
    if (cli_parse(&opt, argc, argv, err, sizeof err) < 0) {
        fprintf(stderr, "ballspring: %s\n", err);
        return 2;
    }
    host_set_seed(opt.seed);
    host_set_gray4(opt.gray4);
    game_init(&g, hal_seed(), (scene_id)opt.scene);
    return opt.headless ? headless() : live();
}
