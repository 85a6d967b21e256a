/* test_render.c: drawing only what changed. Every frame drawn as changed
 * areas over the previous one must be the picture a whole redraw gives, at
 * any display size and band height; a scene at rest flushes nothing. */
#include "test.h"
#include "../../firmware/game.h"
#include "../../host/units.h"
#include "../../firmware/render/draw.h"
#include "../../firmware/crc32.h"

#include <stdlib.h>
#include <string.h>

/* A display of its own: the flushed rectangles land in `shown`, checked
 * against the display and the band, and counted. With two bands the flush
 * is a transfer still to be made, as a DMA's would be: the rectangle is
 * copied only when the core asks for its band back (or the frame is
 * over), so that a band drawn into before then shows in the picture. */
static display disp;
static rgb565 *shown, *band;
static long flushed;
static uint32_t sent;        /* what was flushed, row by row: where and the pixels */
static unsigned char *times; /* where not NULL: how often each pixel was flushed */
static struct { int x, y, w, h; const rgb565 *px; } sending[2];
static int nsending;

static void show(int x, int y, int w, int h, const rgb565 *px)
{
    int row;
    CHECK_MSG(x >= 0 && y >= 0 && w >= 1 && h >= 1 && w * h <= disp.width * disp.band_lines && x + w <= disp.width &&
              y + h <= disp.height, "flush of %dx%d at %d,%d on %dx%d in bands of %d", w, h, x, y,
              disp.width, disp.height, disp.band_lines);
    if (x < 0 || y < 0 || w < 1 || x + w > disp.width || y + h > disp.height) return;
    for (row = 0; row < h; row++)
        memcpy(shown + (size_t)(y + row) * (size_t)disp.width + (size_t)x, px + (size_t)row * (size_t)w,
               (size_t)w * sizeof *px);
    flushed += (long)w * h;
    sent = crc32_add_area(sent, x, y, w, h, px);
    for (row = 0; times && row < h; row++) {
        unsigned char *t = times + (size_t)(y + row) * (size_t)disp.width + (size_t)x, *end = t + w;
        for (; t != end; t++) *t = (unsigned char)(*t < 255 ? *t + 1 : 255);
    }
}

static void send_first(void)
{
    show(sending[0].x, sending[0].y, sending[0].w, sending[0].h, sending[0].px);
    sending[0] = sending[1];
    nsending--;
}

static void flush(int x, int y, int w, int h, const rgb565 *px)
{
    CHECK(px == disp.band || (disp.band2 && px == disp.band2));
    if (!disp.band2) {
        show(x, y, w, h, px);
        return;
    }
    /* the band flushed was asked for first, so only the other one can
     * still be going */
    CHECK_MSG(nsending < 2, "a third transfer while two were going");
    if (nsending == 2) send_first();
    sending[nsending].x = x;
    sending[nsending].y = y;
    sending[nsending].w = w;
    sending[nsending].h = h;
    sending[nsending].px = px;
    nsending++;
}

/* The transfers go in order: a band is free once its own has gone. */
static int band_busy(const rgb565 *px)
{
    int i;
    for (i = 0; i < nsending; i++)
        if (sending[i].px == px) {
            send_first();
            return 1;
        }
    return 0;
}

/* The frame's transfers, done. */
static void draw(game *g)
{
    game_draw(g, &disp);
    while (nsending > 0) send_first();
}

/* Points the display at fb (w x h) with a band of `lines` rows, or with
 * two such bands (lines < 0) sent as transfers. */
static int open_display(rgb565 *fb, int w, int h, int lines)
{
    int two = lines < 0;
    if (two) lines = -lines;
    disp.width = w;
    disp.height = h;
    disp.band_lines = lines;
    disp.flush = flush;
    disp.band_busy = two ? band_busy : 0;
    free(band);
    band = malloc((size_t)w * (size_t)lines * sizeof *band * (two ? 2 : 1));
    disp.band = band;
    disp.band2 = two && band ? band + (size_t)w * (size_t)lines : 0;
    shown = fb;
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
        draw(&g);
        /* The same state drawn whole, from a copy, so g keeps its memory. */
        memcpy(&whole, &g, sizeof g);
        game_redraw(&whole);
        if (!open_display(full, w, h, lines)) goto out;
        draw(&whole);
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
        { 641, 17, 16 }, { 320, 240, -1 }, { 97, 61, -3 }, { 1, 1, -1 },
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
    draw(&g);
    CHECK_EQ(flushed, 160 * 120); /* the first frame: everything */
    for (f = 0; f < 900; f++) game_step(&g, 0);
    draw(&g);
    flushed = 0;
    game_step(&g, 0);
    draw(&g);
    CHECK_MSG(flushed == 0, "Wheel5 at rest after 15 s flushed %ld pixels", flushed);
    CHECK_EQ(g.drawn.nareas, 0);
    /* A knock redraws where the bodies were and went, not the whole frame. */
    game_step(&g, BTN_IMPULSE);
    flushed = 0;
    draw(&g);
    CHECK(flushed > 0 && flushed < 160 * 120);
    free(fb);
    free(band);
    band = NULL;
}

/* What is sent, rectangle by rectangle and row by row, is the same in
 * bands of any height, one or two: only where the rows are cut into
 * bands differs (so a board's CRCs are the host's). */
static void what_is_sent_does_not_depend_on_the_bands(void)
{
    static const int lines[] = { 8, 1, 3, 16, -2, 120 };
    static game g;
    uint32_t first[400];
    rgb565 *fb = malloc(160 * 120 * sizeof *fb);
    int i, f, bad = 0;
    CHECK(fb != NULL);
    for (i = 0; fb && i < (int)(sizeof lines / sizeof lines[0]); i++) {
        if (!open_display(fb, 160, 120, lines[i])) break;
        game_init(&g, 3, SCENE_ragdoll);
        for (f = 0; f < 400; f++) {
            game_step(&g, buttons_at((uint32_t)f));
            sent = crc32_begin();
            draw(&g);
            if (i == 0) first[f] = sent;
            else if (sent != first[f] && bad++ < 3)
                TEST_FAIL("frame %d sent other rows in bands of %d lines than in bands of 8", f, lines[i]);
        }
    }
    CHECK_EQ(bad, 0);
    free(fb);
    free(band);
    band = NULL;
}

/* A whole frame is sent as the shapes' areas and the display's rest
 * around them (render_frame): every pixel of the display once, none twice
 * and none left out, for every scene at rest and moving, at the boards'
 * sizes and an odd one, and with the help shown. */
static void a_whole_frame_sends_each_pixel_once(void)
{
    static const int size[][2] = { { 320, 240 }, { 128, 64 }, { 61, 47 } };
    static game g;
    int i, s, k;
    for (i = 0; i < 3; i++) {
        int w = size[i][0], h = size[i][1];
        size_t n = (size_t)w * (size_t)h, p;
        rgb565 *fb = calloc(n, sizeof *fb);
        times = calloc(n, 1);
        CHECK(fb != NULL && times != NULL);
        if (!fb || !times || !open_display(fb, w, h, 4)) {
            free(fb);
            free(times);
            times = NULL;
            continue;
        }
        for (s = 0; s < SCENE_COUNT; s++) {
            game_init(&g, 1, (scene_id)s);
            for (k = 0; k < 3; k++) {
                int f, bad = 0;
                for (f = 0; f < 40 * k; f++) game_step(&g, f == 1 ? BTN_IMPULSE : k == 2 && f == 70 ? BTN_HELP : 0);
                memset(times, 0, n);
                game_redraw(&g);
                draw(&g);
                for (p = 0; p < n; p++) bad += times[p] != 1;
                CHECK_MSG(bad == 0, "%s at %dx%d, after %d frames: %d pixels sent other than once",
                          scene_label((scene_id)s), w, h, 40 * k, bad);
            }
        }
        free(fb);
        free(times);
        times = NULL;
    }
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
        draw(&g);
        game_step(&g, press[i]);
        flushed = 0;
        draw(&g);
        CHECK_MSG(flushed == 64 * 48, "after button %#x: %ld pixels flushed", (unsigned)press[i], flushed);
        game_step(&g, 0);
    }
    /* A display of another size. */
    draw(&g);
    free(band);
    band = NULL;
    if (!open_display(fb, 48, 64, 8)) {
        free(fb);
        return;
    }
    flushed = 0;
    draw(&g);
    CHECK_EQ(flushed, 48 * 64);
    free(fb);
    free(band);
    band = NULL;
}

/* The balls kept as sprites hold their edge pixels' cover (0..32) where
 * the others hold colours: none may reach the picture as a colour. Those
 * values are blacks with at most a little blue, darker than anything the
 * renderer draws (its darkest, the outlines and the thickest coil, have
 * red and green): so no frame may hold one, at sizes where the sprites
 * take Woody's balls and head (320 x 240), his eyes too (640 x 480), and
 * the chains' balls of either material. */
static void kept_balls_show_no_cover(void)
{
    static const int size[][2] = { { 320, 240 }, { 640, 480 }, { 200, 150 } };
    static game g;
    int i;
    for (i = 0; i < 3; i++) {
        int w = size[i][0], h = size[i][1], bad = 0;
        size_t n = (size_t)w * (size_t)h, k;
        rgb565 *fb = calloc(n, sizeof *fb);
        uint32_t f;
        CHECK(fb != NULL);
        if (!fb || !open_display(fb, w, h, 8)) {
            free(fb);
            return;
        }
        game_init(&g, 5, SCENE_chain2);
        for (f = 1; f <= 600 && !bad; f++) {
            game_step(&g, buttons_at(f));
            draw(&g);
            for (k = 0; k < n && fb[k] > 0x001F; k++) {}
            if (k < n) {
                bad = 1;
                TEST_FAIL("%dx%d, frame %u (scene %d): pixel %d,%d is %04x", w, h, (unsigned)f, g.scene,
                          (int)(k % (size_t)w), (int)(k / (size_t)w), fb[k]);
            }
        }
        CHECK_EQ(bad, 0);
        free(fb);
        free(band);
        band = NULL;
    }
}

static double luma(rgb565 c)
{
    return 0.299 * (c >> 11) * 255.0 / 31 + 0.587 * ((c >> 5) & 63) * 255.0 / 63 + 0.114 * (c & 31) * 255.0 / 31;
}

/* How much of the band around Chain2's spring its coil covers, on a w x h
 * display: the frame against the same frame with the spring's link left
 * out. Returns the share of the band's pixels the wire changes, and in
 * *dark the mean darkening of the band (0 to 1 of full brightness). */
static double coil_cover(int w, int h, double *dark)
{
    static game cg;
    rgb565 *with = calloc((size_t)w * (size_t)h, sizeof *with), *without = calloc((size_t)w * (size_t)h, sizeof *without);
    display d;
    int x, y, n = 0, changed = 0, links;
    double sum = 0;
    *dark = 0;
    game_init(&cg, 1, SCENE_chain2);
    game_step(&cg, 0);
    if (!with || !without || !open_display(with, w, h, 8)) {
        free(with);
        free(without);
        return -1;
    }
    d = disp;
    game_draw(&cg, &d);
    links = cg.world.body[0].nlinks;
    cg.world.body[0].nlinks = 0;
    shown = without;
    game_redraw(&cg);
    game_draw(&cg, &d);
    cg.world.body[0].nlinks = (uint8_t)links;
    /* The band the coil's turns swing across: within 0.8 of a ball's
     * radius of the line between the two balls, away from the balls. */
    {
        double ax = units(cg.world.pt[0].pos.x), ay = units(cg.world.pt[0].pos.y);
        double bx = units(cg.world.pt[1].pos.x), by = units(cg.world.pt[1].pos.y);
        double r = units(cg.world.pt[0].radius), ex = bx - ax, ey = by - ay, ll = ex * ex + ey * ey;
        for (y = 0; y < h; y++)
            for (x = 0; x < w; x++) {
                vec2 wp = render_world_at(&d, x, y);
                double px = units(wp.x) - ax, py = units(wp.y) - ay, t = (px * ex + py * ey) / ll;
                double dx = px - t * ex, dy = py - t * ey, qx = px - ex, qy = py - ey;
                rgb565 p = with[y * w + x], q = without[y * w + x];
                if (t < 0 || t > 1 || dx * dx + dy * dy > 0.64 * r * r || px * px + py * py < 1.44 * r * r ||
                    qx * qx + qy * qy < 1.44 * r * r)
                    continue;
                n++;
                changed += p != q;
                sum += (luma(q) - luma(p)) / 255.0;
            }
    }
    free(with);
    free(without);
    *dark = n ? sum / n : 0;
    return n ? (double)changed / n : -1;
}

/* A coil on a small display (a terminal's picture, a board's panel) is a
 * thinner, lighter wire, so that it darkens the band its turns swing
 * across no more than half as much again as at 640 x 480 (the wire drawn
 * at 1.25 pixels made a blot there: 0.36 at 320 x 240 up to 0.59 at
 * 128 x 64, against 0.19), and from 200 x 150 up leaves part of the band
 * untouched between its turns. */
static void springs_stay_apart_on_small_displays(void)
{
    static const int size[][2] = { { 640, 480 }, { 320, 240 }, { 200, 150 }, { 160, 120 }, { 128, 64 } };
    double full_dark = 0;
    int i;
    for (i = 0; i < 5; i++) {
        double dark, cover = coil_cover(size[i][0], size[i][1], &dark);
        printf("    %dx%d: the coil changes %.0f%% of its band, darkens it by %.2f\n", size[i][0], size[i][1],
               100 * cover, dark);
        CHECK_MSG(cover > 0.05, "%dx%d: no coil (%.2f)", size[i][0], size[i][1], cover);
        if (i == 0) full_dark = dark;
        else CHECK_MSG(dark <= 1.5 * full_dark, "%dx%d: darkens by %.2f, at 640x480 %.2f", size[i][0], size[i][1],
                       dark, full_dark);
        if (size[i][0] >= 200) CHECK_MSG(cover < 0.9, "%dx%d: covers %.2f", size[i][0], size[i][1], cover);
    }
}

/* draw_bar, its rows between the ends and past them, the steep ones'
 * near the centre line, and draw_wood, the steep wooden ones', against
 * the bar's geometry a pixel at a time (bar_pixel): sticks of every
 * direction, width and colour, ends hidden or round, drawn into a whole
 * clip, into a band, and into a clip that cuts their columns. */
#define STICK_W 80
#define STICK_H 72
static rgb565 stick_a[STICK_W * STICK_H], stick_b[STICK_W * STICK_H];
static frame sticks;

static void stick_paint(rgb565 *p)
{
    int i;
    for (i = 0; i < STICK_W * STICK_H; i++) p[i] = (rgb565)((uint32_t)i * 2654435761u >> 16);
}

/* The geometry over the whole clip, not only the stick's box: a box that
 * cuts off a pixel of the stick shows. */
static void stick_by_pixel(const target *t, const bar *b)
{
    int x, y;
    for (y = t->y0; y < t->y1; y++)
        for (x = t->x0; x < t->x1; x++) {
            int32_t px = x * SUB + SUB_HALF - b->ax, py = y * SUB + SUB_HALF - b->ay;
            bar_pixel(b, at(t, x, y), px * b->ux + py * b->uy - b->cut, px * b->uy - py * b->ux);
        }
}

/* 0 when draw_bar (wood: 0) or draw_wood (1) paints the clip x0..x1 - 1,
 * y0..y1 - 1 as the geometry does; else 1, the first pixel that differs
 * told. */
static int stick_differs(const shape *sh, int wood, int x0, int x1, int y0, int y1, int n)
{
    target t = { 0, STICK_W, 0, 0, 0, 0, 0, 0 };
    int i;
    t.x0 = x0;
    t.x1 = x1;
    t.y0 = y0;
    t.y1 = y1;
    stick_paint(stick_a);
    stick_paint(stick_b);
    t.buf = stick_a;
    if (wood) draw_wood(&sticks, &t, sh);
    else draw_bar(&t, &sh->s.b, sh->x0, sh->y0, sh->x1, sh->y1);
    t.buf = stick_b;
    stick_by_pixel(&t, &sh->s.b);
    for (i = 0; i < STICK_W * STICK_H; i++)
        if (stick_a[i] != stick_b[i]) {
            TEST_FAIL("stick %d by %s, clip %d..%d, %d..%d: pixel %d,%d is %04x, its geometry %04x", n,
                      wood ? "draw_wood" : "draw_bar", x0, x1 - 1, y0, y1 - 1, i % STICK_W, i / STICK_W, stick_a[i],
                      stick_b[i]);
            return 1;
        }
    return 0;
}

static uint32_t stick_seed = 12345;
static uint32_t stick_next(void)
{
    stick_seed = stick_seed * 1664525u + 1013904223u;
    return stick_seed >> 8;
}

/* Each way of drawing the stick: draw_bar, and draw_wood where it is a
 * steep wooden one; whole, in a band of rows, and cut at both sides. */
static int stick_ways_differ(const shape *sh, int n)
{
    int way, ways = sh->s.b.wout >= 0 ? 2 : 1, bad = 0;
    for (way = 0; way < ways && !bad; way++) {
        int row0 = 1 + (int)(stick_next() % 9), col0 = 1 + (int)(stick_next() % 30);
        bad += stick_differs(sh, way, 0, STICK_W, 0, STICK_H, n);
        if (!bad) bad += stick_differs(sh, way, 0, STICK_W, row0, row0 + 8, n);
        if (!bad) bad += stick_differs(sh, way, col0, col0 + 1 + (int)(stick_next() % 40), 0, STICK_H, n);
    }
    return bad;
}

static void sticks_agree_with_their_geometry(void)
{
    int n, drawn = 0, steep_ones = 0, level = 0, wooden = 0, hidden_ends = 0, by_wood = 0, wide = 0, bad = 0;
    for (n = 0; n < 3000 && bad < 3; n++) {
        spt a, b;
        int32_t hw, cover2 = 0;
        int hide_a, hide_b;
        const shape *sh = &sticks.shapes[0];
        rgb565 colour;
        a.x = (int32_t)(stick_next() % (STICK_W * SUB));
        a.y = (int32_t)(stick_next() % (STICK_H * SUB));
        b.x = (int32_t)(stick_next() % (STICK_W * SUB));
        b.y = (int32_t)(stick_next() % (STICK_H * SUB));
        /* a quarter nearly level: draw_bar's rows over the whole box */
        if (stick_next() % 4 == 0) b.y = a.y + (b.x - a.x) / 20;
        /* an eighth straight up, or nearly */
        else if (stick_next() % 8 == 0) b.x = a.x + (int32_t)(stick_next() % 5) - 2;
        hw = SUB / 2 + (int32_t)(stick_next() % (8 * SUB));
        /* and some wide ones */
        if (stick_next() % 8 == 0) hw = 8 * SUB + (int32_t)(stick_next() % (16 * SUB));
        hide_a = stick_next() % 3 == 0;
        hide_b = stick_next() % 3 == 0;
        if (hide_a || hide_b) {
            int32_t r = hw * 4 / 3 + (int32_t)(stick_next() % (4 * SUB));
            cover2 = disc_cover2(r, rim_lin(r));
        }
        colour = stick_next() % 4 == 0 ? RGB(200, 40, 40) : 0;
        /* whatever add_bar leaves unset shows: a frame's shapes live on
         * the stack */
        memset(&sticks, 0xa5, sizeof sticks);
        sticks.nshapes = 0;
        sticks.cut_hw = -1;
        frame_add_bar(&sticks, a, b, hw, colour, hide_a, hide_b, cover2);
        if (sticks.nshapes != 1) continue;
        drawn++;
        steep_ones += sh->s.b.halfw >= 0;
        level += sh->s.b.halfw < 0;
        wooden += !colour;
        hidden_ends += hide_a || hide_b;
        by_wood += sh->s.b.wout >= 0;
        wide += hw >= 8 * SUB && sh->s.b.wout >= 0;
        bad += stick_ways_differ(sh, n);
    }
    CHECK_MSG(bad > 0 || (drawn > 2000 && steep_ones > 1000 && level > 500 && wooden > 1000 && hidden_ends > 500 &&
                          by_wood > 800 && wide > 80),
              "%d sticks: %d steep, %d level, %d wooden, %d with a hidden end, %d by draw_wood (%d wide)", drawn,
              steep_ones, level, wooden, hidden_ends, by_wood, wide);
}

/* draw_coil into bands of rows is the coil drawn whole, never touches a
 * pixel outside its box, and the box cuts none of it off (drawn again
 * with a box as large as the clip): springs of every direction, stretch,
 * amplitude and wire width, into a clip whose first column and row are
 * not the display's. */
static int coil_differs(frame *f, const shape *sh, int n)
{
    target whole = { stick_a, STICK_W, 3, 5, 3, 5, 3 + STICK_W, 5 + STICK_H };
    shape big = *sh;
    int i, y0;
    stick_paint(stick_a);
    stick_paint(stick_b);
    draw_coil(f, &whole, sh);
    /* in bands of 1 to 9 rows */
    for (y0 = whole.y0; y0 < whole.y1;) {
        target band_t = whole;
        band_t.buf = stick_b;
        band_t.y0 = y0;
        band_t.y1 = mini(whole.y1, y0 + 1 + (int)(stick_next() % 9));
        draw_coil(f, &band_t, sh);
        y0 = band_t.y1;
    }
    for (i = 0; i < STICK_W * STICK_H; i++) {
        int x = whole.bx + i % STICK_W, y = whole.by + i / STICK_W;
        int inside = x >= sh->x0 && x <= sh->x1 && y >= sh->y0 && y <= sh->y1;
        rgb565 plain = (rgb565)((uint32_t)i * 2654435761u >> 16);
        if (stick_a[i] != stick_b[i] || (!inside && stick_a[i] != plain)) {
            TEST_FAIL("coil %d: pixel %d,%d is %04x whole, %04x in bands, %04x before (box %d,%d..%d,%d)", n, x, y,
                      stick_a[i], stick_b[i], plain, sh->x0, sh->y0, sh->x1, sh->y1);
            return 1;
        }
    }
    big.x0 = whole.x0;
    big.y0 = whole.y0;
    big.x1 = whole.x1 - 1;
    big.y1 = whole.y1 - 1;
    stick_paint(stick_b);
    whole.buf = stick_b;
    draw_coil(f, &whole, &big);
    for (i = 0; i < STICK_W * STICK_H; i++)
        if (stick_a[i] != stick_b[i]) {
            TEST_FAIL("coil %d: its box %d,%d..%d,%d cuts off pixel %d,%d", n, sh->x0, sh->y0, sh->x1, sh->y1,
                      whole.bx + i % STICK_W, whole.by + i / STICK_W);
            return 1;
        }
    return 0;
}

static void coils_are_the_same_in_bands_and_within_their_box(void)
{
    static frame fr;
    int n, drawn = 0, bad = 0, touched = 0;
    for (n = 0; n < 2000 && bad < 3; n++) {
        spt a, b;
        int32_t amp = SUB + (int32_t)(stick_next() % (6 * SUB));
        a.x = 3 * SUB + (int32_t)(stick_next() % (STICK_W * SUB));
        a.y = 5 * SUB + (int32_t)(stick_next() % (STICK_H * SUB));
        b.x = a.x + (int32_t)(stick_next() % (60 * SUB)) - 30 * SUB;
        b.y = a.y + (int32_t)(stick_next() % (60 * SUB)) - 30 * SUB;
        fr.coil_hw = SUB / 2 + (int32_t)(stick_next() % (SUB * 3 / 4 + 1));
        fr.coil_colour = RGB(40, 40, 48);
        fr.nshapes = 0;
        frame_add_coil(&fr, &a, &b, amp, fr.coil_hw);
        if (fr.nshapes != 1) continue;
        drawn++;
        bad += coil_differs(&fr, &fr.shapes[0], n);
        /* whether it drew anything at all */
        stick_paint(stick_b);
        touched += memcmp(stick_a, stick_b, sizeof stick_a) != 0;
    }
    CHECK_MSG(bad > 0 || (drawn > 1900 && touched > 1500), "%d coils drawn, %d of them seen", drawn, touched);
}

TEST_SUITE(render, TEST(springs_stay_apart_on_small_displays), TEST(every_frame_drawn_as_changes_is_the_whole_frame), TEST(a_large_display_too),
           TEST(draws_far_apart_still_match), TEST(a_scene_at_rest_flushes_nothing),
           TEST(what_redraws_everything), TEST(a_whole_frame_sends_each_pixel_once), TEST(what_is_sent_does_not_depend_on_the_bands), TEST(kept_balls_show_no_cover),
           TEST(sticks_agree_with_their_geometry), TEST(coils_are_the_same_in_bands_and_within_their_box));
