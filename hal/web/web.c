/* web.c: the browser as one more board: the core's display and buttons for a
 * canvas, exported to the page's script (hal/web/hal.js), which owns the loop.
 * The module holds the core in three scalars (hal/core_api.h); every export
 * speaks to the one chosen by use(), Q16.16 unless told. */
#include "../hal.h"
#include "../core_api.h"
#include "../../firmware/crc32.h"
#include "../../firmware/scene.h"
#include "../../firmware/sound.h"

#define EXPORT(name) __attribute__((export_name(#name)))
#define IMPORT(name) __attribute__((import_module("env"), import_name(#name)))

/* The widest canvas the page may ask for (it clamps to this), and the band:
 * 8 rows of 4096 pixels, 64 KB, plus the same band as RGBA for the canvas. */
#define WEB_MAX_SIDE 4096
#define WEB_BAND_LINES 8

static const core_api *const cores[3] = { &core_api_q16, &core_api_float, &core_api_double };
static const core_api *core = &core_api_q16;
static rgb565 band[WEB_MAX_SIDE * WEB_BAND_LINES];
static uint32_t rgba[WEB_MAX_SIDE * WEB_BAND_LINES];
static int width = 640, height = 480;
static uint32_t frame_crc;
/* A frame's sound, for the page to queue on Web Audio, and the CRC-32 of
 * every sample since init, as the host's --sound-crc prints it. */
static int16_t samples[SOUND_FRAME];
static uint32_t sound_crc;
static int to_canvas;   /* 1: each rectangle goes to the canvas; 0: it is folded into the CRC */

/* The rectangles whole_crc's frame flushed, in order (the first WEB_RECTS
 * of them; nrects counts them all): a test folds the canvas read back in
 * the same order to hold it against that CRC. */
#define WEB_RECTS 4096
static int16_t rects[WEB_RECTS][4];
static int nrects, keep_rects;

/* The page puts the RGBA rectangle w x h at (x, y) of the canvas (hal.js). */
IMPORT(rect) void js_rect(int x, int y, int w, int h);

/* Every flushed rectangle is folded into the frame's CRC, as the boards and
 * the host do (hal/programs/demo.c, host --crc-at), so any frame drawn can be
 * checked. Live, it is also widened to 8-bit RGBA, alpha opaque, bytes in
 * canvas order: the canvas keeps the rest of the picture. */
static void flush(int x, int y, int w, int h, const rgb565 *px)
{
    int i, n = w * h;
    frame_crc = crc32_add_area(frame_crc, x, y, w, h, px);
    if (keep_rects && nrects++ < WEB_RECTS) {
        rects[nrects - 1][0] = (int16_t)x;
        rects[nrects - 1][1] = (int16_t)y;
        rects[nrects - 1][2] = (int16_t)w;
        rects[nrects - 1][3] = (int16_t)h;
    }
    if (!to_canvas) return;
    for (i = 0; i < n; i++) {
        uint32_t p = band[i], r = p >> 11, gr = (p >> 5) & 63u, b = p & 31u;
        r = (r << 3) | (r >> 2);
        gr = (gr << 2) | (gr >> 4);
        b = (b << 3) | (b >> 2);
        rgba[i] = 0xFF000000u | (b << 16) | (gr << 8) | r;
    }
    js_rect(x, y, w, h);
}

display hal_display(void)
{
    display d = { width, height, WEB_BAND_LINES, band, 0, flush, 0 };
    return d;
}
/* The rest of hal.h is the page's: it owns time and pictures. */

/* The core's tables of names, for the page's keys, script items, scene
 * check and status line. */
#define BUTTON_WORD(name, word, help) word,
static const char *const button_words[BUTTON_COUNT] = { BUTTON_TABLE(BUTTON_WORD) };
#undef BUTTON_WORD
#define SCENE_NAME(id, label, shape, n) #id,
static const char *const scene_names[SCENE_COUNT] = { SCENE_TABLE(SCENE_NAME) };
#undef SCENE_NAME
#define SOUND_LABEL(name, label) label,
static const char *const sound_labels[SOUND_COUNT] = { SOUND_TABLE(SOUND_LABEL) };
#undef SOUND_LABEL

/* The key map (firmware/io.h KEY_TABLE), whose key names are the
 * browser's own KeyboardEvent.key: a row's key, what it does (kind
 * key_kind, index the button's, loop action's or setting's) and the
 * help's name of it; the loop actions' words. */
static const key_row keys[KEY_ROWS] = { KEY_TABLE(KEY_ROW) };
#define LOOP_DOES(name, does) does,
static const char *const loop_does[LOOP_COUNT] = { LOOP_TABLE(LOOP_DOES) };
#undef LOOP_DOES
#define BUTTON_DOES(name, word, does) does,
static const char *const button_does[BUTTON_COUNT] = { BUTTON_TABLE(BUTTON_DOES) };
#undef BUTTON_DOES
static int row(int i) { return i < 0 || i >= KEY_ROWS ? 0 : i; }
EXPORT(key_count) int web_key_count(void) { return KEY_ROWS; }
EXPORT(key_name) const char *web_key_name(int i) { return keys[row(i)].key; }
EXPORT(key_shown) const char *web_key_shown(int i) { return keys[row(i)].shown; }
EXPORT(key_kind) int web_key_kind(int i) { return keys[row(i)].kind; }
EXPORT(key_index) int web_key_index(int i) { return keys[row(i)].index; }
EXPORT(loop_does) const char *web_loop_does(int i) { return loop_does[i < 0 || i >= LOOP_COUNT ? 0 : i]; }
EXPORT(button_does) const char *web_button_does(int i) { return button_does[i < 0 || i >= BUTTON_COUNT ? 0 : i]; }

/* The solver's settings (io.h SETTING_TABLE, in its units) of the core in
 * use: the table's word, decimals and range, the value, the default;
 * set returns 0, or -1 when the core refuses the value (nothing changed). */
EXPORT(setting_count) int web_setting_count(void) { return CORE_SETTINGS; }
EXPORT(setting_name) const char *web_setting_name(int i) { return core->setting_info(i).word; }
EXPORT(setting_decimals) int web_setting_decimals(int i) { return core->setting_info(i).decimals; }
EXPORT(setting_lo) int32_t web_setting_lo(int i) { return core->setting_info(i).lo; }
EXPORT(setting_hi) int32_t web_setting_hi(int i) { return core->setting_info(i).hi; }
EXPORT(setting_step) int32_t web_setting_step(int i) { return core->setting_info(i).step; }
EXPORT(setting) int32_t web_setting(int i) { return core->setting(i); }
EXPORT(setting_default) int32_t web_setting_default(int i) { return core->setting_default(i); }
EXPORT(set) int web_set(int i, int32_t value) { return core->set(i, value); }
EXPORT(defaults) void web_defaults(void) { core->defaults(); }

EXPORT(button_count) int web_button_count(void) { return BUTTON_COUNT; }
EXPORT(button_name) const char *web_button_name(int i) { return button_words[i]; }
EXPORT(button_bit) uint32_t web_button_bit(int i) { return 1u << i; }
EXPORT(sound_name) const char *web_sound_name(int i) { return sound_labels[i]; }
EXPORT(scene_count) int web_scene_count(void) { return SCENE_COUNT; }
EXPORT(scene_name) const char *web_scene_name(int i) { return scene_names[i]; }
EXPORT(scene_label) const char *web_scene_label(int i) { return core->scene_label(i); }
EXPORT(max_side) int web_max_side(void) { return WEB_MAX_SIDE; }
EXPORT(rgba) uint32_t *web_rgba(void) { return rgba; }

/* The core the exports below speak to: 0 Q16.16, 1 float, 2 double; its
 * name. Each keeps its own game; the sound's CRC is the platform's, one. */
EXPORT(use) void web_use(int i) { core = cores[i < 0 || i > 2 ? 0 : i]; }
EXPORT(scalar_name) const char *web_scalar_name(void) { return core->scalar; }

EXPORT(init) void web_init(uint32_t seed, int scene)
{
    core->init(seed, scene);
    sound_crc = crc32_begin();
}

/* One 60 Hz step. The events come back packed: bit 0 quit, bit 1
 * screenshot, bits 8..15 the sound. */
EXPORT(step) uint32_t web_step(uint32_t buttons_held)
{
    core_events ev = core->step(buttons_held);
    return (uint32_t)ev.quit | (uint32_t)ev.screenshot << 1 | (uint32_t)ev.sound << 8;
}

/* The sound of the step just taken: SOUND_FRAME samples at SOUND_RATE.
 * Called once a step, heard or not, so the sound keeps time with the toy. */
EXPORT(sound) const int16_t *web_sound(void)
{
    core->sound(samples);
    sound_crc = crc32_add_pixels(sound_crc, (const uint16_t *)samples, SOUND_FRAME);
    return samples;
}
EXPORT(sound_crc) uint32_t web_sound_crc(void) { return crc32_end(sound_crc); }
EXPORT(sound_rate) int web_sound_rate(void) { return SOUND_RATE; }
EXPORT(sound_frame) int web_sound_frame(void) { return SOUND_FRAME; }

static int clamp_side(int v) { return v < 1 ? 1 : v > WEB_MAX_SIDE ? WEB_MAX_SIDE : v; }

/* The pointer for the next step: pressed or not at canvas pixel (x, y) of a
 * w x h canvas; or at a world position in Q16.16 units, as scripts give it;
 * or let go where it is. */
EXPORT(point) void web_point(int x, int y, int down, int w, int h)
{
    display d = { w, h, 0, 0, 0, 0, 0 };
    pointer p = { x, y, (uint8_t)(down != 0) };
    core->point(&d, &p);
}
EXPORT(point_world) void web_point_world(int32_t x, int32_t y, int down) { core->point_world(x, y, down); }
EXPORT(point_release) void web_point_release(void) { core->release(); }

/* Draws what changed since the last draw at w x h (all of it on a new size
 * or after redraw; the page keeps within 1 .. WEB_MAX_SIDE, and so does
 * this), to the canvas or only into the CRC; returns the CRC-32 of what it
 * flushed, as the host's --crc-at prints it. */
EXPORT(redraw) void web_redraw(void) { core->redraw(); }
EXPORT(draw) uint32_t web_draw(int w, int h, int canvas)
{
    display d;
    width = clamp_side(w);
    height = clamp_side(h);
    to_canvas = canvas;
    frame_crc = crc32_begin();
    d = hal_display();
    core->draw(&d);
    return crc32_end(frame_crc);
}

/* The CRC-32 of the whole frame at w x h as a full redraw flushes it, for a
 * test to hold against the canvas; the canvas is not touched. */
EXPORT(whole_crc) uint32_t web_whole_crc(int w, int h)
{
    uint32_t crc;
    core->redraw();
    nrects = 0;
    keep_rects = 1;
    crc = web_draw(w, h, 0);
    keep_rects = 0;
    return crc;
}
/* How many rectangles that frame flushed (more than WEB_RECTS: not all
 * kept), and rectangle i's x, y, w or h (k 0 to 3). */
EXPORT(whole_rects) int web_whole_rects(void) { return nrects; }
EXPORT(whole_rect) int web_whole_rect(int i, int k) { return i >= 0 && i < WEB_RECTS && k >= 0 && k < 4 ? rects[i][k] : 0; }

/* For a test of the pointer: the ball held (255: none), and where ball i
 * is, world units in Q16.16 (truncated). */
EXPORT(held) int web_held(void) { return core->state().held_ball; }
EXPORT(ball_x) int32_t web_ball_x(int i) { return (int32_t)(core->ball(i).x * 65536.0); }
EXPORT(ball_y) int32_t web_ball_y(int i) { return (int32_t)(core->ball(i).y * 65536.0); }

/* For the compare page: how many balls, each one's centre and radius in
 * world units, and the worst stick's error (hal/core_api.h). */
EXPORT(balls) int web_balls(void) { return core->state().npoints; }
EXPORT(ball_wx) double web_ball_wx(int i) { return core->ball(i).x; }
EXPORT(ball_wy) double web_ball_wy(int i) { return core->ball(i).y; }
EXPORT(ball_r) double web_ball_r(int i) { return core->ball(i).r; }
EXPORT(stick_error) double web_stick_error(void) { return core->stick_error(); }

EXPORT(hash) uint32_t web_hash(void) { return core->hash(); }
EXPORT(frame) uint32_t web_frame(void) { return core->state().frame; }
EXPORT(scene) int web_scene(void) { return core->state().scene; }
EXPORT(scale_level) int web_scale_level(void) { return core->state().scale_level; }
