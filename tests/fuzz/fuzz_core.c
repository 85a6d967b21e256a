/* fuzz_core.c: libFuzzer harness for the Q16.16 core fed arbitrary buttons.
 * The first HEADER bytes pick the seed (0-3, little-endian), the scene (4),
 * presses of scale_down (5) and a display (6, 7: width and height less 1; 8:
 * band lines); every later pair of bytes is one frame (up to MAX_FRAMES): its
 * buttons (BTN_* bits, so every combination is pressed) and the pointer (0:
 * up; else pressed at a point of a 16 x 16 grid over the window and around
 * it, so presses, drags, throws and releases all come). After each game_step:
 * every ball wholly inside the window, the pool holding exactly the scene's
 * points, links and bodies, no coordinate at a Q16.16 saturation value, and
 * the events those of the buttons pressed. Last, one frame is drawn into a
 * band buffer of exactly its size (ASan sees a stray write), band by band. */
#include "../../firmware/game.h"
#include "../../firmware/config.h"

#include <stdio.h>
#include <stdlib.h>

#define CHECK(cond, ...)                                                       \
    do {                                                                       \
        if (!(cond)) {                                                         \
            fprintf(stderr, "fuzz_core: " __VA_ARGS__);                        \
            fputc('\n', stderr);                                               \
            abort();                                                           \
        }                                                                      \
    } while (0)

enum { HEADER = 9, MAX_FRAMES = 4096 };

#define SCENE_SIZE(id, label, shape, n) \
    { SCENE_POINTS_OF(shape, n), SCENE_LINKS_OF(shape, n), SCENE_BODIES_OF(shape, n) },
static const struct { int points, links, bodies; } size_of[SCENE_COUNT] = { SCENE_TABLE(SCENE_SIZE) };
#undef SCENE_SIZE

#define U(v) ((v) / 65536.0)   /* Q16.16 to units, for messages */

static int saturated(q16 v) { return v == Q16_MAX || v == Q16_MIN; }

static void check_world(const game *g, uint32_t frame)
{
    const sim_world *w = &g->world;
    int i;
    CHECK(g->scene < SCENE_COUNT && g->scale_level < SCALE_LEVELS, "frame %u: scene %d, scale level %d",
          frame, g->scene, g->scale_level);
    CHECK(w->npoints == size_of[g->scene].points && w->nlinks == size_of[g->scene].links &&
          w->nbodies == size_of[g->scene].bodies, "frame %u: %d points, %d links, %d bodies in %s",
          frame, w->npoints, w->nlinks, w->nbodies, scene_label((scene_id)g->scene));
    for (i = 0; i < w->npoints; i++) {
        const sim_point *p = &w->pt[i];
        q16 r = p->radius;
        CHECK(p->pos.x >= r && p->pos.x <= SC_INT(WORLD_W) - r && p->pos.y >= r &&
              p->pos.y <= SC_INT(WORLD_H) - r, "frame %u: point %d at (%.5f, %.5f), old (%.5f, %.5f), "
              "radius %.5f: not inside the window", frame, i, U(p->pos.x), U(p->pos.y), U(p->old.x),
              U(p->old.y), U(r));
        CHECK(!saturated(p->old.x) && !saturated(p->old.y), "frame %u: point %d's old position "
              "(%.5f, %.5f) is saturated", frame, i, U(p->old.x), U(p->old.y));
    }
}

static game g;
static uint32_t frame;

static void step(uint32_t buttons)
{
    uint32_t pressed = buttons & ~g.held;
    game_events ev = game_step(&g, buttons);
    frame++;
    CHECK(g.frame == frame, "frame %u counted as %u", frame, g.frame);
    CHECK(ev.quit == !!(pressed & BTN_QUIT) && ev.screenshot == !!(pressed & BTN_SCREENSHOT) &&
          ev.sound <= SOUND_OW, "frame %u: events %d %d %d for buttons %#x", frame, ev.quit,
          ev.screenshot, ev.sound, (unsigned)buttons);
    check_world(&g, frame);
}

/* The display's flush: every rectangle inside the display and the band, and
 * a first frame that covers the display once. */
static display disp;
static long flushed;

static void flush(int x, int y, int w, int h, const rgb565 *px)
{
    CHECK(px == disp.band, "a flush from %p, not the one band", (const void *)px);
    CHECK(x >= 0 && y >= 0 && w >= 1 && h >= 1 && w * h <= disp.width * disp.band_lines && x + w <= disp.width &&
          y + h <= disp.height, "flush of %dx%d at %d,%d on a %dx%d display in bands of %d", w, h, x, y,
          disp.width, disp.height, disp.band_lines);
    flushed += (long)w * h;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t i;
    int k;
    if (size < HEADER) return 0;
    game_init(&g, (uint32_t)data[0] | (uint32_t)data[1] << 8 | (uint32_t)data[2] << 16 |
                  (uint32_t)data[3] << 24, (scene_id)(data[4] % SCENE_COUNT));
    frame = 0;
    check_world(&g, 0);
    for (k = 0; k < data[5] % SCALE_LEVELS; k++) {
        step(BTN_SCALE_DOWN);
        step(0);
    }
    for (i = HEADER; i + 1 < size && i < HEADER + 2 * MAX_FRAMES; i += 2) {
        int p = data[i + 1];
        game_point_world(&g, v2(SC_INT((p & 15) * 80 - 88), SC_INT((p >> 4) * 60 - 66)), p != 0);
        step(data[i]);
    }

    disp.width = 1 + data[6];
    disp.height = 1 + data[7];
    disp.band_lines = 1 + data[8] % 16;
    disp.band = malloc((size_t)disp.width * (size_t)disp.band_lines * sizeof *disp.band);
    disp.flush = flush;
    flushed = 0;
    game_draw(&g, &disp);
    CHECK(flushed == (long)disp.width * disp.height, "the first frame flushed %ld pixels of %dx%d", flushed,
          disp.width, disp.height);
    /* The same frame again: nothing changed, nothing flushed. */
    flushed = 0;
    game_draw(&g, &disp);
    CHECK(flushed == 0, "an unchanged frame flushed %ld pixels", flushed);
    free(disp.band);
    return 0;
}
