/* bench.c: the firmware's benchmark on every QEMU board: the cost of a
 * physics frame (step and AI) in each scene, mean and slowest, of a whole
 * 320 x 240 frame, of drawing only what changed each frame with the
 * pixels that flushes, and the slowest frame after the first, its
 * physics and drawing together, in timer ticks, with the calibration and the
 * empty-measurement overhead that tests/bench_target.sh turns into
 * instructions. */
#include "../board.h"
#include "../hal.h"
#include "../../firmware/game.h"
#include "../../firmware/scene.h"

#define DISPLAY_W 320
#define DISPLAY_H 240
#define BAND_LINES 8
#define BENCH_FRAMES 600     /* per scene, with an impulse every 120 */
#define BENCH_DRAWS 3

static game g;
static rgb565 band[DISPLAY_W * BAND_LINES];

static uint32_t flushed; /* pixels, as a panel would be sent them */
static void flush(int x, int y, int w, int h)
{
    (void)x;
    (void)y;
    flushed += (uint32_t)w * (uint32_t)h;
}

display hal_display(void)
{
    display d = { DISPLAY_W, DISPLAY_H, BAND_LINES, band, flush };
    return d;
}


static void line(const char *what, const char *scene, uint32_t ticks, uint32_t count)
{
    board_write(what);
    board_write(" ");
    board_write(scene);
    board_write(" ");
    board_put_dec(ticks);
    board_write(" ");
    board_put_dec(count);
    board_write("\n");
}

/* Each interval is timed on its own, so none is long enough to wrap. */
static uint32_t since(uint32_t t0) { return (board_ticks() - t0) & board_tick_mask; }

/* The scalar operations the link solve is made of, 1000 calls each, on
 * inputs that change so that nothing is hoisted out of the loop. */
static volatile scalar sink;
static inline Q16_INLINE scalar op(int which, scalar a, scalar b)
{
    return which == 0 ? sc_hypot(a, b) : which == 1 ? sc_muldiv(a, b, sc_add(a, b)) : sc_mul(a, b);
}

static void ops(void)
{
    static const char *const names[3] = { "hypot", "muldiv", "mul" };
    scalar acc = 0;
    uint32_t i, t0, total;
    int k;
    for (k = 0; k < 3; k++) {
        scalar a = SC_INT(37), b = SC_INT(101);
        for (total = 0, i = 0; i < 1000; i++) {
            t0 = board_ticks();
            acc = sc_add(acc, op(k, a, b));
            total += since(t0);
            a = sc_add(a, SC_RATIO(1, 64));
        }
        line("op", names[k], total, 1000);
    }
    sink = acc;
    /* Woody standing: a step with no pass over the sticks (motion, edges,
     * the springs' pass), and one stick pass, the step with one pass less
     * the step with none, over the stick count. */
    {
        static sim_world w0, w1;
        const sim_body *body = &g.world.body[0];
        game_init(&g, 1, SCENE_ragdoll);
        for (i = 0; i < 120; i++) game_step(&g, 0);
        w0 = g.world;
        w1 = g.world;
        t0 = board_ticks();
        world_step(&w0, 0);
        total = since(t0);
        line("op", "step0", total, 1);
        t0 = board_ticks();
        world_step(&w1, 1);
        line("op", "stick", since(t0) - total, (uint32_t)(body->nlinks - body->nsprings));
    }
}

int main(void)
{
    uint32_t i, t0, total;
    int s;
    board_timer_start();
    t0 = board_ticks();
    board_spin(1000000);
    line("calib", "-", since(t0), 2000000);
    for (total = 0, i = 0; i < 1000; i++) {
        t0 = board_ticks();
        total += since(t0);
    }
    line("empty", "-", total, 1000);
    ops();
    for (s = 0; s < SCENE_COUNT; s++) {
        display d = hal_display();
        uint32_t f, draw = 0, changed = 0, pixels = 0, peak = 0, slowest = 0, t, td;
        game_init(&g, 1, (scene_id)s);
        for (total = 0, f = 1; f <= BENCH_FRAMES; f++) {
            uint32_t b = f % 120 == 60 ? BTN_IMPULSE : 0;
            t0 = board_ticks();
            game_step(&g, b);
            t = since(t0);
            total += t;
            if (t > peak) peak = t;
            /* Every frame drawn as a board with a panel would: what changed. */
            flushed = 0;
            t0 = board_ticks();
            game_draw(&g, &d);
            td = since(t0);
            changed += td;
            pixels += flushed;
            /* the first frame draws everything: that is render's */
            if (f > 1 && t + td > slowest) slowest = t + td;
            /* And now and then the whole frame, after the changes. */
            if (f % (BENCH_FRAMES / BENCH_DRAWS) == 0) {
                game_redraw(&g);
                t0 = board_ticks();
                game_draw(&g, &d);
                draw += since(t0);
            }
        }
        line("step", scene_label((scene_id)s), total, BENCH_FRAMES);
        line("peak", scene_label((scene_id)s), peak, 1);
        line("draw", scene_label((scene_id)s), draw, BENCH_DRAWS);
        line("changed", scene_label((scene_id)s), changed, BENCH_FRAMES);
        line("pixels", scene_label((scene_id)s), pixels, BENCH_FRAMES);
        /* two intervals: twice the empty measurement to take off */
        line("slowest", scene_label((scene_id)s), slowest, 1);
    }
    /* Woody held by the head and swung to and fro by the pointer. */
    {
        uint32_t f, peak = 0, t;
        game_init(&g, 1, SCENE_ragdoll);
        for (f = 0; f < 120; f++) game_step(&g, 0);
        game_point_world(&g, g.world.pt[RD_HEAD].pos, 1);
        for (total = 0, f = 1; f <= BENCH_FRAMES; f++) {
            /* 300 units up and 200 to either side, a swing every 4 s */
            int32_t side = (int32_t)(f % 240) - 120;
            game_point_world(&g, v2(SC_INT(512 + (side < 0 ? -side : side) * 2 - 120), SC_INT(700)), 1);
            t0 = board_ticks();
            game_step(&g, 0);
            t = since(t0);
            total += t;
            if (t > peak) peak = t;
        }
        line("grab", "RagDoll", total, BENCH_FRAMES);
        line("grabpeak", "RagDoll", peak, 1);
    }
    board_exit(0);
    return 0;
}
