/* web.c: the browser as one more board: the core's display and buttons for a
 * canvas, exported to the page's script (hal/web/hal.js), which owns the loop. */
#include "../crc32.h"
#include "../hal.h"
#include "../../firmware/game.h"
#include "../../firmware/scene.h"

#define EXPORT(name) __attribute__((export_name(#name)))
#define IMPORT(name) __attribute__((import_module("env"), import_name(#name)))

/* The widest canvas the page may ask for (it clamps to this), and the band:
 * 16 rows of 4096 pixels, 128 KB, plus the same band as RGBA for the canvas. */
#define WEB_MAX_SIDE 4096
#define WEB_BAND_LINES 16

static game g;
static hal_pixel band[WEB_MAX_SIDE * WEB_BAND_LINES];
static uint32_t rgba[WEB_MAX_SIDE * WEB_BAND_LINES];
static int width = 640, height = 480;
static uint32_t held;
static uint32_t frame_crc;
static int to_canvas;   /* 1: each band goes to the canvas; 0: it is folded into the CRC */

/* The page puts the RGBA band at display row y0 (hal.js). */
IMPORT(band) void js_band(int y0, int lines);

/* Every band is folded into the frame's CRC, as the boards and the host do
 * (hal/qemu/demo.c, host --crc-at), so any frame drawn can be checked. Live,
 * it is also widened to 8-bit RGBA, alpha opaque, bytes in canvas order. */
static void flush(int y0, int lines)
{
    int i, n = lines * width;
    frame_crc = crc32_add_pixels(frame_crc, band, (size_t)n);
    if (!to_canvas) return;
    for (i = 0; i < n; i++) {
        uint32_t p = band[i], r = p >> 11, gr = (p >> 5) & 63u, b = p & 31u;
        r = (r << 3) | (r >> 2);
        gr = (gr << 2) | (gr >> 4);
        b = (b << 3) | (b >> 2);
        rgba[i] = 0xFF000000u | (b << 16) | (gr << 8) | r;
    }
    js_band(y0, lines);
}

hal_display_info hal_display(void)
{
    hal_display_info d = { width, height, WEB_BAND_LINES, band, flush };
    return d;
}

uint32_t hal_buttons(void) { return held; }
/* The rest of hal.h is the page's: it owns time, sound and pictures. */

/* The script names of the buttons, in the order of host/script.c, and
 * their bits: the page maps keys and script items through this table. */
static const struct { const char *name; uint32_t bit; } buttons[] = {
    { "help", HAL_BTN_HELP }, { "restart", HAL_BTN_RESTART }, { "next", HAL_BTN_NEXT },
    { "impulse", HAL_BTN_IMPULSE }, { "screenshot", HAL_BTN_SCREENSHOT }, { "quit", HAL_BTN_QUIT },
    { "scale_up", HAL_BTN_SCALE_UP }, { "scale_down", HAL_BTN_SCALE_DOWN },
};

#define SCENE_NAME(id, label, points, links, bodies) #id,
static const char *const scene_names[SCENE_COUNT] = { SCENE_TABLE(SCENE_NAME) };
#undef SCENE_NAME

EXPORT(button_count) int web_button_count(void) { return (int)(sizeof buttons / sizeof buttons[0]); }
EXPORT(button_name) const char *web_button_name(int i) { return buttons[i].name; }
EXPORT(button_bit) uint32_t web_button_bit(int i) { return buttons[i].bit; }
EXPORT(scene_count) int web_scene_count(void) { return SCENE_COUNT; }
EXPORT(scene_name) const char *web_scene_name(int i) { return scene_names[i]; }
EXPORT(scene_label) const char *web_scene_label(int i) { return scene_label((scene_id)i); }
EXPORT(max_side) int web_max_side(void) { return WEB_MAX_SIDE; }
EXPORT(rgba) uint32_t *web_rgba(void) { return rgba; }

EXPORT(init) void web_init(uint32_t seed, int scene) { game_init(&g, seed, (scene_id)scene); }

/* One 60 Hz step. The events come back packed: bit 0 quit, bit 1
 * screenshot, bits 8..15 the sound. */
EXPORT(step) uint32_t web_step(uint32_t buttons_held)
{
    game_events ev;
    held = buttons_held;
    ev = game_step(&g, hal_buttons());
    return (uint32_t)ev.quit | (uint32_t)ev.screenshot << 1 | (uint32_t)ev.sound << 8;
}

static int clamp_side(int v) { return v < 1 ? 1 : v > WEB_MAX_SIDE ? WEB_MAX_SIDE : v; }

/* Draws the frame at w x h (the page keeps within 1 .. WEB_MAX_SIDE; the
 * band's bound is kept here too), to the canvas or only into the CRC;
 * returns the frame's CRC-32. */
EXPORT(draw) uint32_t web_draw(int w, int h, int canvas)
{
    hal_display_info d;
    width = clamp_side(w);
    height = clamp_side(h);
    to_canvas = canvas;
    frame_crc = crc32_begin();
    d = hal_display();
    game_draw(&g, &d);
    return crc32_end(frame_crc);
}

EXPORT(hash) uint32_t web_hash(void) { return game_hash(&g); }
EXPORT(frame) uint32_t web_frame(void) { return g.frame; }
EXPORT(scene) int web_scene(void) { return g.scene; }
EXPORT(scale_level) int web_scale_level(void) { return g.scale_level; }
