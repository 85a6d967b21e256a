/* stress.c: seeded random button sequences driving the firmware's own game
 * loop, every frame checked against the invariants the core promises at any
 * input a HAL can deliver. Built as Q16.16, float and double, each
 * under ASan and UBSan (Makefile: build/test/stress*).
 *
 * Usage: build/test/stress [SEQUENCES] [FRAMES] [FIRST_SEED]
 * Sequence k is derived from seed FIRST_SEED + k alone (a splitmix64 stream):
 * the game seed, the start scene and scale, and the button stream, frame by
 * frame, so `stress 1 FRAMES SEED` replays one sequence exactly (a shorter
 * FRAMES replays its beginning). The regressions below run first, unless
 * STRESS_NO_REGRESSIONS is set (to replay one sequence on its own).
 *
 * Invariants, one check each (the last line is "N passed, N failed"):
 *   window  every ball wholly inside the window after every frame, with the
 *           edges computed in the scalar as firmware/world/ computes them
 *   finite  every position, old position and impact speed finite (float,
 *           double) or unsaturated (Q16.16: a saturated sum is an overflow
 *           the arithmetic absorbed)
 *   pool    the scene, scale level, point, link and body counts, the body
 *           kinds and their contiguous point and link ranges as the scene
 *           table (firmware/scene.h) builds them: no body is ever lost
 *   stick   once no button has been held for SETTLE_FRAMES (5 s), every
 *           stick of a chain or wheel within STICK_TOLERANCE of its length
 *   bone    the same for the ragdoll's sticks, within BONE_TOLERANCE (its
 *           AI keeps acting while the buttons are quiet, so this covers hops
 *           and flings as well)
 *   storm   in every frame of an impulse storm (the regimes storm_regime
 *           names), every bone within STORM_TOLERANCE, unless the pointer
 *           was down in that frame or the HAND_FRAMES before (those are the
 *           hand's to check)
 *   hand    in every frame with the pointer down, and the HAND_FRAMES
 *           after, every stick of every body within HAND_TOLERANCE, at the
 *           walls too (the worst with a ball of the held body at a wall
 *           since the press is printed apart); and
 *           once settled (as for stick and bone) after the pointer has been
 *           down in the sequence, within HAND_SETTLED
 * Overflow, division by zero and stray memory accesses are the sanitizers'
 * to find; they abort, and the SIGABRT handler names the sequence and frame. */
#include "../../firmware/game.h"
#include "../../firmware/config.h"
#include "../../host/units.h"

#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* Sequences that once found a violation, replayed before any other, each
 * with what it found (they replay only while the stream generator below is
 * unchanged). Those that abort come last, so the others still report.
 * {0, 0, NULL} ends the list. */
static const struct {
    uint64_t seed;
    int frames;
    const char *found;
    int hand;       /* 1: with the pointer's hand, as found (0: from before it) */
} regressions[] = {
    /* bone, all three builds: an impulse every few frames turned Woody's
     * torso inside out at frame 34 (hips swapped sides under the
     * shoulders); no relaxation undoes the knot, and after 300 quiet frames,
     * standing, the shoulder-hip sticks are 14% long and the pelvis 7.8%
     * short, until a relaunch. */
    { 1319, 2000, "twisted torso (all builds)", 0 },
    /* bone, Q16.16 only: the same knot at frame 1072, under an impulse
     * every other frame at scale 1. */
    { 197, 2000, "twisted torso (q16)", 0 },
    /* bone, float and double only: the same knot. */
    { 272, 2000, "twisted torso (float, double)", 0 },
    /* bone: with 11 passes (SIM_ITERATIONS), Woody settled standing with a
     * shin 1.01% (seed 1775, q16, scale 4/5), 1.02% and 1.05% (1107, 3429,
     * double) short; 12 passes keep them within 1%. */
    { 1775, 2000, "settled shin 1.01% short with 11 passes (q16)", 0 },
    { 1107, 2000, "settled shin 1.02% short with 11 passes (double)", 0 },
    { 3429, 2000, "settled shin 1.05% short with 11 passes (double)", 0 },
    /* bone and storm, with Woody's rigid impact and over-relaxed passes
     * (the lab's rule takes 7): with 7 passes, q16, a storm bone over 5%
     * and settled ones over 0.5% in the air; with 9, float, settled ones
     * over 0.5% in the air. 10 passes keep all within. */
    { 1205, 2000, "storm bone over 5% with 7 passes (q16)", 1 },
    { 1914, 2000, "settled bone over 0.5% with 7 passes (q16)", 1 },
    { 4382, 2000, "settled bone over 0.5% with 7 passes (q16)", 1 },
    { 4952, 2000, "settled bone over 0.5% with 9 passes (float)", 1 },
    /* hand, Woody at scale 16/25: snatched by the head from a body moving
     * another way, the hand took the ball's own motion and stopped the rest
     * in a frame (his neck 5.04%, every build; 7.9%, double); the hand now
     * takes the body's. */
    { 2303, 2000, "neck 5.04% in a hand (all builds)", 1 },
    { 1564, 2000, "bone 7.9% in a hand (double)", 1 },
    /* hand, at a wall: the hand pressed the body into a wall that held its
     * other balls (Wheel6's top ball pushed down into the wheel on the
     * floor, 9.7%; Woody 15%, and 31% in the second after the release);
     * the hand now gives way to the walls. */
    { 3, 2000, "wheel crushed on the floor by a hand, 9.7% (q16)", 1 },
    { 36, 2000, "Woody crushed at a wall by a hand, 15% (q16)", 1 },
    { 75, 2000, "Woody crushed at a wall by a hand, 31% after the release (q16)", 1 },
    /* hand, Woody: grabbed by the head as it met the ceiling, his body
     * flying on into it, the neck squeezed 13% (all builds); held by a knee
     * under the ceiling, spun by impulses into it, a thigh 42% long, the
     * held ball put back alone after his rigid impact (q16); dragged by the
     * head at the speed cap, still speeding up, the neck 6.7% long
     * (double). The held ball now counts at a wall, the hand takes all of
     * him back after the impact, and it speeds up no more while the held
     * ball's sticks are strained. */
    { 2234, 2000, "neck 13% short, grabbed at the ceiling (all builds)", 1 },
    { 14483, 2000, "thigh 42% long, held by a knee under the ceiling (q16)", 1 },
    { 2002, 2000, "neck 6.7% long, dragged at the speed cap (double)", 1 },
    /* hand, Woody, where the passes could not keep him whole, each the
     * worst of its build in make stress or its 20,000 sequences: held by a
     * hand, flung on into the top right corner, the neck 7.2% short
     * (double); a shin 5.2% short at a wall (float); swung by a hand, his
     * head into the left wall, his body on after it, the neck 6 to 9%
     * short (all builds); held by a knee, his muscles (the springs pass
     * all their pull to a held one's free end) throwing his hips, a thigh
     * 38% long (double), and so 33% (q16) and 43% (float). The hand now
     * lets him go for a step when the passes leave a stick torn past 3%. */
    { 394, 2000, "neck 7.2% short, flung into a corner by a hand (double)", 1 },
    { 4901, 2000, "shin 5.2% short at a wall (float)", 1 },
    { 6764, 2000, "neck 6-9% short, head swung into a wall (all builds)", 1 },
    { 14251, 2000, "thigh 38% long, hips thrown by his muscles (double)", 1 },
    { 17296, 2000, "thigh 33% long, held along a wall (q16)", 1 },
    { 14021, 2000, "thigh 43% long, held along a wall (float)", 1 },
    /* UBSan, Q16.16, RagDoll at scale level 1: signed overflow in
     * link_fast (link.h), q16_shift_round(e, 12) * r = 32768 * 65536
     * for a stick (r = 1) about 22.5% long, where e rounds to 1/2 but
     * passes the e <= 1/2 test. */
    { 200, 1298, "q16 overflow in link_fast", 0 },
    { 2433, 1738, "q16 overflow in link_fast", 0 },
    { 4918, 1867, "q16 overflow in link_fast", 0 },
    { 0, 0, NULL, 0 },
};

#define SETTLE_FRAMES 300       /* 5 s at 60 Hz with no button held */
#define STICK_TOLERANCE 0.01    /* 1% of the rest length (tests/unit/test_physics.c) */
#define BONE_TOLERANCE 0.005    /* a settled ragdoll's bones: half a percent */
#define STORM_TOLERANCE 0.05   /* 5%: a ragdoll bone in any frame of an impulse storm */
#define HAND_FRAMES 60          /* frames after a release that still count as the hand's */
#define HAND_TOLERANCE 0.05     /* 5%: any stick in the hand's frames */
#define HAND_SETTLED 0.005      /* half a percent: any stick settled after a hand */
#define LINES_PER_KIND 3        /* violation lines printed per sequence and kind */

enum { K_WINDOW, K_FINITE, K_POOL, K_STICK, K_BONE, K_STORM, K_HAND, KINDS };
static const char *const kind_name[KINDS] = { "window", "finite", "pool", "stick", "bone", "storm", "hand" };

#define SCENE_SIZE(id, label, shape, n) \
    { SCENE_POINTS_OF(shape, n), SCENE_LINKS_OF(shape, n), SCENE_BODIES_OF(shape, n) },
static const struct { int points, links, bodies; } size_of[SCENE_COUNT] = { SCENE_TABLE(SCENE_SIZE) };
#undef SCENE_SIZE

static const char *const pose_name[] = { "airborne", "standing", "on left side", "on right side",
                                         "tipping left", "tipping right", "lying", "twisted" };
#define POSE_TWISTED 7 /* any pose, the torso twisted (below) */
#define POSES 8


/* ---------------------------------------------------------------- PRNG ---- */

static uint64_t splitmix(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15u);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
    return z ^ (z >> 31);
}
static uint32_t rnd32(uint64_t *s) { return (uint32_t)(splitmix(s) >> 32); }
/* lo .. hi inclusive */
static int rnd(uint64_t *s, int lo, int hi) { return lo + (int)(rnd32(s) % (uint32_t)(hi - lo + 1)); }

/* --------------------------------------------------------- the buttons ---- */

/* The regimes that break things, each for a stretch of frames. */
typedef enum {
    R_RANDOM,       /* all 32 bits random every frame, undefined ones too */
    R_SPARSE,       /* random bits, fewer of them (a & b & c) */
    R_STORM,        /* impulses most of all, scale changes, next, restart */
    R_IMPULSE_HELD, /* impulse held every frame: one press, then nothing */
    R_IMPULSE_ALT,  /* impulse every other frame, the fastest presses can come */
    R_IMPULSE_EVERY,/* impulse every n-th frame, n 3..8 */
    R_SCALE_BURST,  /* scale up and down presses in a burst, mid-fall */
    R_SCENE,        /* next and restart presses, sometimes with an impulse */
    R_QUIET,        /* nothing, so bodies settle */
    REGIMES
} regime;
static const char *const regime_name[REGIMES] = { "random", "sparse", "storm", "impulse-held", "impulse-alt",
                                                  "impulse-every", "scale-burst", "scene", "quiet" };
/* The storms of impulses, where the ragdoll's bones are held to STORM_TOLERANCE. */
static int storm_regime(int r) { return r == R_STORM || r == R_IMPULSE_HELD || r == R_IMPULSE_ALT || r == R_IMPULSE_EVERY; }

typedef struct {
    uint64_t rng;
    regime r;
    int left;       /* frames left in this regime */
    int n;          /* its period or gap */
    int t;          /* frames into it */
    uint32_t noise; /* undefined bits (8..31) mixed into its presses */
} stream;

static uint32_t noise_bits(stream *st) { return st->noise ? rnd32(&st->rng) & 0xFFFFFF00u : 0; }

static void new_regime(stream *st)
{
    /* Quiet often and long enough to settle; the rest evenly. */
    int pick = rnd(&st->rng, 0, 11);
    st->r = pick >= 9 ? R_QUIET : (regime)pick;
    st->t = 0;
    st->noise = rnd(&st->rng, 0, 2) == 0;
    switch (st->r) {
    case R_RANDOM: st->left = rnd(&st->rng, 1, 120); break;
    case R_SPARSE: st->left = rnd(&st->rng, 10, 300); break;
    case R_STORM: st->left = rnd(&st->rng, 50, 600); break;
    case R_IMPULSE_HELD: st->left = rnd(&st->rng, 5, 400); break;
    case R_IMPULSE_ALT: st->left = rnd(&st->rng, 20, 1200); break;
    case R_IMPULSE_EVERY: st->left = rnd(&st->rng, 20, 800); st->n = rnd(&st->rng, 3, 8); break;
    case R_SCALE_BURST: st->left = rnd(&st->rng, 10, 300); st->n = rnd(&st->rng, 1, 30); break;
    case R_SCENE: st->left = rnd(&st->rng, 10, 400); st->n = rnd(&st->rng, 1, 60); break;
    case R_QUIET: st->left = rnd(&st->rng, 60, 900); break;
    case REGIMES: break;
    }
}

/* The buttons held on the next frame. */
static uint32_t next_buttons(stream *st)
{
    uint32_t b = 0, r;
    if (st->left == 0) new_regime(st);
    st->left--;
    switch (st->r) {
    case R_RANDOM: b = rnd32(&st->rng); break;
    case R_SPARSE: b = rnd32(&st->rng) & rnd32(&st->rng) & rnd32(&st->rng); break;
    case R_STORM:
        r = rnd32(&st->rng) >> 24;
        if (r < 120) b |= BTN_IMPULSE;
        if (r >= 250) b |= BTN_SCALE_DOWN;
        if (r >= 244 && r < 250) b |= BTN_SCALE_UP;
        if (r == 243) b |= BTN_RESTART;
        if (r == 242) b |= BTN_NEXT;
        if (r == 241) b |= BTN_IMPULSE | BTN_SCALE_UP;
        b |= noise_bits(st);
        break;
    case R_IMPULSE_HELD: b = BTN_IMPULSE | noise_bits(st); break;
    case R_IMPULSE_ALT: b = (st->t % 2 == 0 ? BTN_IMPULSE : 0) | noise_bits(st); break;
    case R_IMPULSE_EVERY: b = (st->t % st->n == 0 ? BTN_IMPULSE : 0) | noise_bits(st); break;
    case R_SCALE_BURST:
        /* a press every gap frames (1: every other frame), either way, some
         * with an impulse on the same frame */
        if (st->t % (st->n + 1) == 0) {
            r = rnd32(&st->rng);
            b = (r & 1 ? BTN_SCALE_UP : BTN_SCALE_DOWN) | (r & 6 ? 0 : BTN_IMPULSE);
            if ((r & 0x18) == 0) b |= BTN_SCALE_UP | BTN_SCALE_DOWN;
        }
        b |= noise_bits(st);
        break;
    case R_SCENE:
        if (st->t % (st->n + 1) == 0) {
            r = rnd32(&st->rng);
            b = (r & 1 ? BTN_NEXT : BTN_RESTART) | (r & 6 ? 0 : BTN_IMPULSE);
            if ((r & 0x18) == 0) b |= BTN_NEXT | BTN_RESTART;
        }
        b |= noise_bits(st);
        break;
    case R_QUIET: b = 0; break;
    case REGIMES: break;
    }
    st->t++;
    return b;
}

/* --------------------------------------------------------- the pointer ---- */

static game g;

/* A hand on the pointer, on a random stream of its own (so the buttons'
 * sequences are those of the stress test before the pointer came): idle,
 * or for a stretch pressing on a ball (or anywhere), dragging it slowly or
 * flinging it, off the window too, and letting go. */
typedef struct {
    uint64_t rng;
    int left;       /* frames left in this stretch */
    int active;     /* this stretch uses the pointer */
    int down;
    int fling;      /* this stretch drags fast */
    double x, y;    /* units */
} hand;

static int pointer_frames;

static void next_pointer(hand *h)
{
    if (h->left-- <= 0) {
        h->active = rnd(&h->rng, 0, 2) == 0;
        h->fling = rnd(&h->rng, 0, 3) == 0;
        h->left = rnd(&h->rng, 10, 600);
        if (!h->active && h->down) {
            h->down = 0;
            game_point_world(&g, g.pointer_at, 0);
        }
    }
    if (!h->active) return;
    pointer_frames++;
    if (!h->down && rnd(&h->rng, 0, 15) == 0) {
        /* on a ball, most often; anywhere, sometimes */
        if (rnd(&h->rng, 0, 3) != 0 && g.world.npoints > 0) {
            const sim_point *p = &g.world.pt[rnd(&h->rng, 0, g.world.npoints - 1)];
            h->x = units(p->pos.x) + rnd(&h->rng, -20, 20);
            h->y = units(p->pos.y) + rnd(&h->rng, -20, 20);
        } else {
            h->x = rnd(&h->rng, -100, WORLD_W + 100);
            h->y = rnd(&h->rng, -100, WORLD_H + 100);
        }
        h->down = 1;
    } else if (h->down) {
        int step = h->fling ? 80 : 6;
        h->x += rnd(&h->rng, -step, step);
        h->y += rnd(&h->rng, -step, step);
        if (h->x < -300 || h->x > WORLD_W + 300) h->x = WORLD_W / 2.0;
        if (h->y < -300 || h->y > WORLD_H + 300) h->y = WORLD_H / 2.0;
        if (rnd(&h->rng, 0, 90) == 0) h->down = 0;
    }
    game_point_world(&g, v2(from_units(h->x), from_units(h->y)), h->down);
}

/* ------------------------------------------------------------- checks ----- */

static int bad_value(scalar v)
{
#if SCALAR == SCALAR_Q16
    return v == Q16_MAX || v == Q16_MIN;
#else
    return !isfinite(v);
#endif
}

/* Woody's torso turned inside out: his hips swapped sides under his
 * shoulders (shoulder to shoulder and hip to hip point opposite ways), a
 * crossed quadrilateral whose sticks no relaxation can bring back to their
 * lengths. A mirror image of the whole body keeps the sign; only this
 * knot changes it. */
static int twisted(const sim_world *w, int b)
{
    const sim_point *p = &w->pt[w->body[b].first_point];
    double sx = units(p[RD_RSHLDR].pos.x) - units(p[RD_LSHLDR].pos.x), sy = units(p[RD_RSHLDR].pos.y) - units(p[RD_LSHLDR].pos.y);
    double hx = units(p[RD_RHIP].pos.x) - units(p[RD_LHIP].pos.x), hy = units(p[RD_RHIP].pos.y) - units(p[RD_LHIP].pos.y);
    return sx * hx + sy * hy < 0;
}

static uint64_t cur_seed;      /* the sequence now running, for messages */
static const char *cur_note;   /* and what it found, if a regression */
static uint32_t cur_frame;
static long long violations[KINDS];
static int printed[KINDS];     /* lines printed in this sequence */
static int seq_failed;
static long long settled_frames[SCENE_COUNT];
static double worst_settled[SCENE_COUNT];           /* largest settled stick strain */
static double worst_bone_pose[POSES];      /* largest settled bone strain by pose */
static long long twisted_frames[2];        /* frames with the torso twisted: any, settled */
static double worst_any[SCENE_COUNT];               /* largest stick strain at any frame */
static int cur_regime, cur_hand;                    /* the frame's regime; the pointer down in it or
                                                     * in the HAND_FRAMES before */
static int had_hand;                                /* the pointer has been down in this sequence */
static int hand_walled;                             /* a ball at a wall since the pointer went down */
static long long hand_frames[2];                    /* the hand's frames: free of walls, walled */
static double worst_hand[3];                        /* largest stick strain in the hand's frames
                                                     * free of walls; settled after a hand; in the
                                                     * hand's frames with a ball at a wall */
static double worst_bone_regime[REGIMES + 1][2];    /* largest bone strain at any frame by regime
                                                     * (REGIMES: the start), without and with the hand */

static void violation(int kind, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static void violation(int kind, const char *fmt, ...)
{
    va_list ap;
    violations[kind]++;
    seq_failed = 1;
    if (printed[kind]++ >= LINES_PER_KIND) return;
    printf("VIOLATION %s: seq %llu frame %u scene %s scale level %d (%.4f): ", kind_name[kind],
           (unsigned long long)cur_seed, (unsigned)cur_frame,
           g.scene < SCENE_COUNT ? scene_label((scene_id)g.scene) : "?", g.scale_level,
           g.scale_level < SCALE_LEVELS ? units(scene_scale(g.scale_level)) : -1.0);
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    putchar('\n');
}

/* The scene's bodies, in the order scene.c builds them. */
static int expected_kind(int scene, int b)
{
    if (scene == SCENE_ragdoll) return BODY_RAGDOLL;
    return b == 0 ? BODY_SPRINGS : BODY_STICKS;
}

/* Returns 0 if the pool is too broken to look at the points and links. */
static int check_pool(const sim_world *w)
{
    int b, i, p = 0, l = 0, ok = 1;
    if (g.scene >= SCENE_COUNT || g.scale_level >= SCALE_LEVELS) {
        violation(K_POOL, "scene %d, scale level %d out of range", g.scene, g.scale_level);
        return 0;
    }
    if (w->npoints != size_of[g.scene].points || w->nlinks != size_of[g.scene].links ||
        w->nbodies != size_of[g.scene].bodies) {
        violation(K_POOL, "%d points, %d links, %d bodies; the scene has %d, %d, %d", w->npoints, w->nlinks,
                  w->nbodies, size_of[g.scene].points, size_of[g.scene].links, size_of[g.scene].bodies);
        return 0;
    }
    if (w->scale != scene_scale(g.scale_level)) {
        violation(K_POOL, "world scale %.6f, level %d's is %.6f", units(w->scale), g.scale_level,
                  units(scene_scale(g.scale_level)));
        ok = 0;
    }
    for (b = 0; b < w->nbodies; b++) {
        const sim_body *body = &w->body[b];
        if (body->first_point != p || body->first_link != l || body->kind != expected_kind(g.scene, b) ||
            body->nsprings > body->nlinks) {
            violation(K_POOL, "body %d: points from %d, links from %d (expected %d, %d), kind %d "
                      "(expected %d), %d springs of %d links", b, body->first_point, body->first_link, p, l,
                      body->kind, expected_kind(g.scene, b), body->nsprings, body->nlinks);
            return 0;
        }
        for (i = body->first_link; i < body->first_link + body->nlinks; i++) {
            const sim_link *ln = &w->ln[i];
            if (ln->a < p || ln->a >= p + body->npoints || ln->b < p || ln->b >= p + body->npoints) {
                violation(K_POOL, "link %d of body %d joins points %d and %d, outside %d..%d", i, b, ln->a,
                          ln->b, p, p + body->npoints - 1);
                return 0;
            }
        }
        p += body->npoints;
        l += body->nlinks;
    }
    if (p != w->npoints || l != w->nlinks) {
        violation(K_POOL, "bodies hold %d points and %d links of %d and %d", p, l, w->npoints, w->nlinks);
        return 0;
    }
    return ok;
}

static int at_wall(const sim_world *w, int b)
{
    const sim_body *body = &w->body[b];
    int i;
    for (i = body->first_point; i < body->first_point + body->npoints; i++) {
        const sim_point *p = &w->pt[i];
        double r = units(p->radius) + 0.5, x = units(p->pos.x), y = units(p->pos.y);
        if (x <= r || y <= r || x >= WORLD_W - r || y >= WORLD_H - r) return 1;
    }
    return 0;
}

static void check_frame(int quiet)
{
    const sim_world *w = &g.world;
    int i, b;
    if (!check_pool(w)) return;
    for (i = 0; i < w->npoints; i++) {
        const sim_point *pt = &w->pt[i];
        scalar r = pt->radius;
        if (bad_value(pt->pos.x) || bad_value(pt->pos.y) || bad_value(pt->old.x) || bad_value(pt->old.y)) {
            violation(K_FINITE, "point %d at (%.6g, %.6g), old (%.6g, %.6g)", i, units(pt->pos.x), units(pt->pos.y),
                      units(pt->old.x), units(pt->old.y));
            continue;
        }
        /* As clamp_to_window (firmware/world/internal.h): r <= x <= W - r, r <= y <= H - r. */
        if (!(pt->pos.x >= r && pt->pos.x <= sc_sub(SC_INT(WORLD_W), r) && pt->pos.y >= r &&
              pt->pos.y <= sc_sub(SC_INT(WORLD_H), r)))
            violation(K_WINDOW, "point %d at (%.6f, %.6f), old (%.6f, %.6f), radius %.6f: outside "
                      "[r, %d - r] x [r, %d - r]", i, units(pt->pos.x), units(pt->pos.y), units(pt->old.x), units(pt->old.y),
                      units(r), WORLD_W, WORLD_H);
    }
    for (b = 0; b < w->nbodies; b++)
        if (bad_value(w->body[b].hit)) violation(K_FINITE, "body %d: impact speed %.6g", b, units(w->body[b].hit));

    for (b = 0; b < w->nbodies; b++) {
        const sim_body *body = &w->body[b];
        int bone = body->kind == BODY_RAGDOLL;
        int pose = bone ? (int)ragdoll_pose_of(w, b) : 0;
        if (bone && twisted(w, b)) {
            pose = POSE_TWISTED;
            twisted_frames[0]++;
            twisted_frames[1] += quiet >= SETTLE_FRAMES;
        }
        for (i = body->first_link; i < body->first_link + body->nlinks; i++) {
            const sim_link *l = &w->ln[i];
            double dx, dy, len, strain;
            if (l->restitution != STICK_RESTITUTION) continue;
            dx = units(w->pt[l->a].pos.x) - units(w->pt[l->b].pos.x);
            dy = units(w->pt[l->a].pos.y) - units(w->pt[l->b].pos.y);
            len = sqrt(dx * dx + dy * dy);
            strain = fabs(len - units(l->rest)) / units(l->rest);
            if (strain > worst_any[g.scene]) worst_any[g.scene] = strain;
            if (bone && strain > worst_bone_regime[cur_regime][cur_hand]) worst_bone_regime[cur_regime][cur_hand] = strain;
            if (bone && !cur_hand && storm_regime(cur_regime) && !(strain <= STORM_TOLERANCE))
                violation(K_STORM, "link %d (points %d-%d) length %.6f, rest %.6f, strain %.5f > %.2f in a storm "
                          "(%s)", i, l->a, l->b, len, units(l->rest), strain, STORM_TOLERANCE, regime_name[cur_regime]);
            if (cur_hand) {
                if (strain > worst_hand[hand_walled ? 2 : 0]) worst_hand[hand_walled ? 2 : 0] = strain;
                if (!(strain <= HAND_TOLERANCE))
                    violation(K_HAND, "link %d (points %d-%d) length %.6f, rest %.6f, strain %.5f > %.2f in the "
                              "hand's frames (%s%s)", i, l->a, l->b, len, units(l->rest), strain, HAND_TOLERANCE,
                              g.world.grabbed == WORLD_NONE ? "let go" : "held",
                              hand_walled ? ", a ball of the held body at a wall since the press" : "");
            }
            if (quiet < SETTLE_FRAMES) continue;
            if (had_hand) {
                if (strain > worst_hand[1]) worst_hand[1] = strain;
                if (!(strain <= HAND_SETTLED))
                    violation(K_HAND, "link %d (points %d-%d) length %.6f, rest %.6f, strain %.5f > %.3f, %d frames "
                              "quiet after a hand", i, l->a, l->b, len, units(l->rest), strain, HAND_SETTLED, quiet);
            }
            if (strain > worst_settled[g.scene]) worst_settled[g.scene] = strain;
            if (bone && strain > worst_bone_pose[pose]) worst_bone_pose[pose] = strain;
            if (!(strain <= (bone ? BONE_TOLERANCE : STICK_TOLERANCE)))
                violation(bone ? K_BONE : K_STICK, "link %d (points %d-%d) length %.6f, rest %.6f, strain "
                          "%.5f > %.3f, %d frames quiet%s%s", i, l->a, l->b, len, units(l->rest), strain,
                          bone ? BONE_TOLERANCE : STICK_TOLERANCE, quiet, bone ? ", " : "", bone ? pose_name[pose] : "");
        }
    }
    if (quiet >= SETTLE_FRAMES) settled_frames[g.scene]++;
}

/* ---------------------------------------------------------- sequences ----- */

/* A sanitizer's report ends the process. Made to end it by abort() (and
 * UBSan to print the stack), so that the handler can flush what was printed
 * and say which sequence and frame it was. */
const char *__ubsan_default_options(void);
const char *__asan_default_options(void);
const char *__ubsan_default_options(void) { return "print_stacktrace=1:abort_on_error=1"; }
const char *__asan_default_options(void) { return "abort_on_error=1"; }

static void on_abort(int sig)
{
    fflush(stdout);
    fprintf(stderr, "stress: died in seq %llu frame %u (%s, scene %s, scale level %d); reproduce: "
            "stress 1 %u %llu%s%s\n", (unsigned long long)cur_seed, (unsigned)cur_frame, SCALAR_NAME,
            g.scene < SCENE_COUNT ? scene_label((scene_id)g.scene) : "?", g.scale_level, (unsigned)cur_frame,
            (unsigned long long)cur_seed, cur_note ? "; regression: " : "", cur_note ? cur_note : "");
    signal(sig, SIG_DFL);
    raise(sig);
}

static long long frames_run, sequences_run;
static long long regime_frames[REGIMES];
static int failed_seeds_shown;
static long long failed_sequences;

static void run_sequence(uint64_t seed, int frames, const char *note, int with_hand)
{
    stream st;
    hand h;
    uint32_t game_seed;
    int scene, level, f, i, quiet = 0, setup = 0, since_hand = HAND_FRAMES + 1;
    memset(&st, 0, sizeof st);
    memset(&h, 0, sizeof h);
    st.rng = seed;
    h.rng = seed ^ 0x5DEECE66Du;
    game_seed = rnd32(&st.rng);
    scene = rnd(&st.rng, 0, SCENE_COUNT - 1);
    level = rnd(&st.rng, 0, SCALE_LEVELS - 1);
    cur_seed = seed;
    cur_note = note;
    cur_frame = 0;
    seq_failed = 0;
    had_hand = 0;
    memset(printed, 0, sizeof printed);
    game_init(&g, game_seed, (scene_id)scene);
    check_frame(0);
    for (f = 1; f <= frames; f++) {
        uint32_t b;
        /* The start scale, pressed as a player would: down, release. */
        cur_regime = REGIMES;
        if (setup < 2 * level) b = setup++ % 2 == 0 ? BTN_SCALE_DOWN : 0;
        else {
            b = next_buttons(&st);
            regime_frames[st.r]++;
            cur_regime = (int)st.r;
        }
        cur_frame = (uint32_t)f;
        /* The regressions replay the sequences that found them, untouched:
         * the hand only where it was there to find them. */
        if (!note || with_hand) next_pointer(&h);
        game_step(&g, b);
        if (g.pointer_down && since_hand > HAND_FRAMES) hand_walled = 0;
        since_hand = g.pointer_down ? 0 : since_hand + 1;
        had_hand |= g.pointer_down;
        if (g.world.grabbed != WORLD_NONE)
            for (i = 0; i < g.world.nbodies; i++) {
                const sim_body *body = &g.world.body[i];
                if (g.world.grabbed >= body->first_point && g.world.grabbed < body->first_point + body->npoints)
                    hand_walled |= at_wall(&g.world, i);
            }
        cur_hand = since_hand <= HAND_FRAMES;
        if (cur_hand) hand_frames[hand_walled]++;
        /* Quiet: no button held and nothing held by the pointer. */
        quiet = b || g.pointer_down ? 0 : quiet + 1;
        check_frame(quiet);
    }
    frames_run += frames;
    sequences_run++;
    failed_sequences += seq_failed;
    if (seq_failed && failed_seeds_shown++ < 10)
        printf("  reproduce: stress 1 %d %llu (game seed %u, start %s at scale level %d)%s%s\n", frames,
               (unsigned long long)seed, (unsigned)game_seed, scene_label((scene_id)scene), level,
               note ? "; regression: " : "", note ? note : "");
}

static int parse(const char *s, unsigned long long max, unsigned long long *out)
{
    char *end;
    if (!s[0] || s[0] == '-') return 0;
    *out = strtoull(s, &end, 10);
    return !*end && *out <= max;
}

static double now(void)
{
    struct timespec ts;
    timespec_get(&ts, TIME_UTC);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

int main(int argc, char **argv)
{
    unsigned long long nseq = 200, nframes = 1000, first = 1;
    double t0 = now();
    int i, passed = 0, failed = 0, nreg = 0;
    long long total = 0, regime_total = 0;
    if (argc > 4 || (argc > 1 && !parse(argv[1], 100000000, &nseq)) ||
        (argc > 2 && (!parse(argv[2], 10000000, &nframes) || nframes == 0)) ||
        (argc > 3 && !parse(argv[3], UINT64_MAX, &first))) {
        fprintf(stderr, "usage: %s [SEQUENCES] [FRAMES (1..10000000)] [FIRST_SEED]\n", argv[0]);
        return 2;
    }
    signal(SIGABRT, on_abort);
    printf("stress %s: %llu sequences of %llu frames from seed %llu%s\n", SCALAR_NAME, nseq, nframes, first,
           getenv("STRESS_NO_REGRESSIONS") ? "" : ", regressions first");
    fflush(stdout);
    if (!getenv("STRESS_NO_REGRESSIONS"))
        for (i = 0; regressions[i].found; i++, nreg++)
            run_sequence(regressions[i].seed, regressions[i].frames, regressions[i].found, regressions[i].hand);
    for (i = 0; (unsigned long long)i < nseq; i++) run_sequence(first + (uint64_t)i, (int)nframes, NULL, 1);

    printf("covered %lld sequences (%d regressions), %lld frames in %.1f s; %lld sequences with a violation\n",
           sequences_run, nreg, frames_run, now() - t0, failed_sequences);
    for (i = 0; i < REGIMES; i++) regime_total += regime_frames[i];
    printf("  frames by regime:");
    for (i = 0; i < REGIMES; i++)
        printf(" %s %.1f%%", regime_name[i], regime_total ? 100.0 * (double)regime_frames[i] / (double)regime_total : 0);
    printf("\n  frames with the pointer in play: %.1f%%", frames_run ? 100.0 * pointer_frames / (double)frames_run : 0);
    printf("\n  settled stick strain, worst (settled frames; worst at any frame):\n");
    for (i = 0; i < SCENE_COUNT; i++)
        printf("    %-8s %.5f (%lld; %.4f)\n", scene_label((scene_id)i), worst_settled[i], settled_frames[i],
               worst_any[i]);
    printf("  settled ragdoll bones, worst by pose:");
    for (i = 0; i < POSES; i++) printf(" %s %.5f%s", pose_name[i], worst_bone_pose[i], i < POSES - 1 ? "," : "");
    printf("\n  ragdoll bones at any frame, worst by regime (without the hand / with it):");
    for (i = 0; i <= REGIMES; i++)
        printf(" %s %.4f / %.4f%s", i < REGIMES ? regime_name[i] : "start", worst_bone_regime[i][0], worst_bone_regime[i][1],
               i < REGIMES ? "," : "");
    printf("\n  sticks in the hand's frames, worst %.4f in %lld free of walls, %.4f in %lld with a held body's ball "
           "at a wall since the press; settled after a hand, worst %.5f", worst_hand[0], hand_frames[0],
           worst_hand[2], hand_frames[1], worst_hand[1]);
    printf("\n  ragdoll torso twisted: %lld frames (%lld settled)", twisted_frames[0], twisted_frames[1]);
    printf("\n  violations:");
    for (i = 0; i < KINDS; i++) {
        printf(" %s %lld", kind_name[i], violations[i]);
        total += violations[i];
        if (violations[i]) failed++;
        else passed++;
    }
    printf("\n");
    /* A settle check that never ran proves nothing. */
    {
        long long sticks = 0;
        for (i = 0; i < SCENE_ragdoll; i++) sticks += settled_frames[i];
        if (sticks == 0 && frames_run >= 2000) printf("  note: no chain or wheel was quiet for %d frames\n", SETTLE_FRAMES);
        if (settled_frames[SCENE_ragdoll] == 0 && frames_run >= 2000)
            printf("  note: the ragdoll was never quiet for %d frames\n", SETTLE_FRAMES);
    }
    printf("%d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
