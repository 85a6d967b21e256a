/* test_render.c: drawing only what changed. Every frame drawn as changed
 * areas over the previous one must be the picture a whole redraw gives, at
 * any display size and band height; a scene at rest flushes nothing. */
#include "test.h"
#include "../firmware/game.h"

#include <stdlib.h>
#include <string.h>

/* A display of its own: the flushed rectangles land in `frame`, checked
 * against the display and the band, and counted. */
static display disp;
static rgb565 *frame, *band;
static long flushed;

static void flush(int x, int y, int w, int h)
{
    int row;
    CHECK_MSG(x >= 0 && y >= 0 && w >= 1 && h >= 1 && h <= disp.band_lines && x + w <= disp.width &&
              y + h <= disp.height, "flush of %dx%d at %d,%d on %dx%d in bands of %d", w, h, x, y,
              disp.width, disp.height, disp.band_lines);
    if (x < 0 || y < 0 || w < 1 || x + w > disp.width || y + h > disp.height) return;
    for (row = 0; row < h; row++)
        memcpy(frame + (size_t)(y + row) * (size_t)disp.width + (size_t)x, band + (size_t)row * (size_t)w,
               (size_t)w * sizeof *band);
    flushed += (long)w * h;
}

/* Points the display at fb (w x h) with a band of `lines` rows. */
static int open_display(rgb565 *fb, int w, int h, int lines)
{
    disp.width = w;
    disp.height = h;
    disp.band_lines = lines;
    disp.flush = flush;
    free(band);
    band = malloc((size_t)w * (size_t)lines * sizeof *band);
    disp.band = band;
    frame = fb;
    CHECK(band != NULL);
    return band != NULL;
}

/* The buttons of frame f of the test runs: impulses, the help coming and
 * going, restarts, the next scene, and the scale down and up again, so that
 * every scene is walked through with everything that redraws. */
static uint32_t buttons_at(uint32_t f)
{
    uint32_t b = 0;
    if (f % 37 == 5) b |= BTN_IMPULSE;
    if (f % 71 == 20 || f % 71 == 45) b |= BTN_HELP;
    if (f % 83 == 60) b |= BTN_NEXT;
    if (f % 211 == 100) b |= BTN_RESTART;
    if (f % 173 == 130) b |= BTN_SCALE_DOWN;
    if (f % 173 == 160) b |= BTN_SCALE_UP;
    return b;
}

/* Runs `frames` frames of the test script from `scene` on a w x h display
 * with bands of `lines`, drawing every `every`-th frame as changes over the
 * last one drawn and comparing it with the same frame drawn whole. Returns
 * the frames that differed. */
static int changed_matches_full(scene_id scene, int w, int h, int lines, uint32_t frames, uint32_t every)
{
    static game g, whole;
    size_t n = (size_t)w * (size_t)h;
    rgb565 *changed = malloc(n * sizeof *changed), *full = malloc(n * sizeof *full);
    uint32_t f;
    int bad = 0;
    CHECK(changed != NULL && full != NULL);
    if (!changed || !full) goto out;
    game_init(&g, 3, scene);
    for (f = 1; f <= frames; f++) {
        game_step(&g, buttons_at(f));
        if (f % every != 0) continue;
        if (!open_display(changed, w, h, lines)) goto out;
        game_draw(&g, &disp);
        /* The same state drawn whole, from a copy, so g keeps its memory. */
        memcpy(&whole, &g, sizeof g);
        game_redraw(&whole);
        if (!open_display(full, w, h, lines)) goto out;
        game_draw(&whole, &disp);
        if (memcmp(changed, full, n * sizeof *full) != 0) {
            size_t i = 0;
            while (changed[i] == full[i]) i++;
            if (bad++ < 3)
                TEST_FAIL("%dx%d, bands of %d, frame %u (scene %d): pixel %d,%d is %04x drawn as changes, "
                          "%04x drawn whole", w, h, lines, (unsigned)f, g.scene, (int)(i % (size_t)w),
                          (int)(i / (size_t)w), changed[i], full[i]);
        }
    }
out:
    free(changed);
    free(full);
    free(band);
    band = NULL;
    return bad;
}

static void every_frame_drawn_as_changes_is_the_whole_frame(void)
{
    /* 600 frames walk through all seven scenes (next every 83 frames). */
    static const struct { int w, h, lines; } d[] = {
        { 320, 240, 16 }, { 320, 240, 1 }, { 320, 240, 240 }, { 97, 61, 7 }, { 1, 1, 1 }, { 3, 200, 7 },
        { 641, 17, 16 },
    };
    int i;
    for (i = 0; i < (int)(sizeof d / sizeof d[0]); i++)
        CHECK_EQ(changed_matches_full(SCENE_chain2, d[i].w, d[i].h, d[i].lines, 600, 1), 0);
}

static void a_large_display_too(void)
{
    /* 4096 x 3072, the largest --size: Woody knocked about, the help shown
     * and hidden (frames 5, 20 and 45 of the script), drawn every 5th frame. */
    CHECK_EQ(changed_matches_full(SCENE_ragdoll, 4096, 3072, 16, 50, 5), 0);
}

static void draws_far_apart_still_match(void)
{
    /* The host draws only the frames it is asked for: the changes since a
     * draw many frames ago. */
    CHECK_EQ(changed_matches_full(SCENE_chain2, 320, 240, 8, 900, 97), 0);
}

static void a_scene_at_rest_flushes_nothing(void)
{
    static game g;
    rgb565 *fb = malloc(160 * 120 * sizeof *fb);
    int f;
    CHECK(fb != NULL);
    if (!fb || !open_display(fb, 160, 120, 8)) {
        free(fb);
        return;
    }
    game_init(&g, 1, SCENE_wheel5);
    flushed = 0;
    game_draw(&g, &disp);
    CHECK_EQ(flushed, 160 * 120); /* the first frame: everything */
    for (f = 0; f < 900; f++) game_step(&g, 0);
    game_draw(&g, &disp);
    flushed = 0;
    game_step(&g, 0);
    game_draw(&g, &disp);
    CHECK_MSG(flushed == 0, "Wheel5 at rest after 15 s flushed %ld pixels", flushed);
    CHECK_EQ(g.drawn.nareas, 0);
    /* A knock redraws where the bodies were and went, not the whole frame. */
    game_step(&g, BTN_IMPULSE);
    flushed = 0;
    game_draw(&g, &disp);
    CHECK(flushed > 0 && flushed < 160 * 120);
    free(fb);
    free(band);
    band = NULL;
}

static void what_redraws_everything(void)
{
    static const uint32_t press[] = { BTN_NEXT, BTN_RESTART, BTN_SCALE_DOWN, BTN_SCALE_UP };
    static game g;
    rgb565 *fb = malloc(64 * 48 * sizeof *fb);
    int i;
    CHECK(fb != NULL);
    if (!fb || !open_display(fb, 64, 48, 8)) {
        free(fb);
        return;
    }
    game_init(&g, 1, SCENE_chain3);
    game_step(&g, BTN_SCALE_DOWN); /* so that scale up does something */
    game_step(&g, 0);
    for (i = 0; i < 4; i++) {
        game_draw(&g, &disp);
        game_step(&g, press[i]);
        flushed = 0;
        game_draw(&g, &disp);
        CHECK_MSG(flushed == 64 * 48, "after button %#x: %ld pixels flushed", (unsigned)press[i], flushed);
        game_step(&g, 0);
    }
    /* A display of another size. */
    game_draw(&g, &disp);
    free(band);
    band = NULL;
    if (!open_display(fb, 48, 64, 8)) {
        free(fb);
        return;
    }
    flushed = 0;
    game_draw(&g, &disp);
    CHECK_EQ(flushed, 48 * 64);
    free(fb);
    free(band);
    band = NULL;
}

TEST_SUITE(render, TEST(every_frame_drawn_as_changes_is_the_whole_frame), TEST(a_large_display_too),
           TEST(draws_far_apart_still_match), TEST(a_scene_at_rest_flushes_nothing),
           TEST(what_redraws_everything));
