/* bench_game.c: the benchmark's measurements of the game (bench.h), the
 * same on every board; the display drawn on is the board's. */
#include "bench.h"
#include "../board.h"
#include "../../firmware/game.h"
#include "../../firmware/scene.h"

#define BENCH_FRAMES 600     /* per scene, with an impulse every 120 */
#define BENCH_DRAWS 3
#define CALIB_SPIN 1000000u

static game g;

uint32_t bench_flushed;

/* Instructions per timer tick, times 1000, from the calibration. */
static uint32_t per_tick_x1000;

uint32_t bench_instructions(uint64_t ticks, uint32_t count)
{
    return (uint32_t)(ticks * per_tick_x1000 / 1000u / count);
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
        /* No copy of the world: the same state is made again for the
         * second step, as the boards' RAM holds no second world. */
        const sim_body *body = &g.world.body[0];
        game_init(&g, 1, SCENE_ragdoll);
        for (i = 0; i < 120; i++) game_step(&g, 0);
        t0 = board_ticks();
        world_step(&g.world, 0);
        total = since(t0);
        line("op", "step0", total, 1);
        /* the same state again, the game being deterministic */
        game_init(&g, 1, SCENE_ragdoll);
        for (i = 0; i < 120; i++) game_step(&g, 0);
        t0 = board_ticks();
        world_step(&g.world, 1);
        line("op", "stick", since(t0) - total, (uint32_t)(body->nlinks - body->nsprings));
    }
}

/* The physics and the drawing of each scene on d, as a board with that
 * panel draws every frame: what changed, and now and then the whole. */
static void scenes(const display *d)
{
    uint32_t t0, total;
    int s;
    for (s = 0; s < SCENE_COUNT; s++) {
        uint32_t f, draw = 0, changed = 0, pixels = 0, peak = 0, slowest = 0, t, td;
        game_init(&g, 1, (scene_id)s);
        for (total = 0, f = 1; f <= BENCH_FRAMES; f++) {
            uint32_t b = f % 120 == 60 ? BTN_IMPULSE : 0;
            t0 = board_ticks();
            game_step(&g, b);
            t = since(t0);
            total += t;
            if (t > peak) peak = t;
            bench_flushed = 0;
            t0 = board_ticks();
            game_draw(&g, d);
            td = since(t0);
            changed += td;
            pixels += bench_flushed;
            /* the first frame draws everything: that is render's */
            if (f > 1 && t + td > slowest) slowest = t + td;
            if (f % (BENCH_FRAMES / BENCH_DRAWS) == 0) {
                game_redraw(&g);
                t0 = board_ticks();
                game_draw(&g, d);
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
}

/* Woody held by the head and swung to and fro by the pointer. */
static void grab(void)
{
    uint32_t f, peak = 0, t, t0, total;
    game_init(&g, 1, SCENE_ragdoll);
    for (f = 0; f < 120; f++) game_step(&g, 0);
    /* The press takes the head in a step of its own: a press lands where
     * the pointer is at that step. */
    game_point_world(&g, g.world.pt[RD_HEAD].pos, 1);
    game_step(&g, 0);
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

void bench_game(const display *d)
{
    uint32_t i, t0, total, ticks;
    board_timer_start();
    t0 = board_ticks();
    board_spin(CALIB_SPIN);
    ticks = since(t0);
    per_tick_x1000 = (uint32_t)(2000ull * CALIB_SPIN / ticks);
    line("calib", "-", ticks, 2 * CALIB_SPIN);
    for (total = 0, i = 0; i < 1000; i++) {
        t0 = board_ticks();
        total += since(t0);
    }
    line("empty", "-", total, 1000);
    ops();
    scenes(d);
    grab();
}
