/* lab_variant.c: the lab's runs, written against scalar.h like the physics
 * itself and compiled once per scalar (the Makefile keeps only LAB_API
 * global in each build). Everything outside is doubles (lab.h). */
#include <math.h>
#include <stddef.h>
#include <string.h>
#include "lab.h"

#define TWO_PI 6.283185307179586
#include "../../firmware/config.h"
#include "../../firmware/world.h"
#include "../../firmware/scene.h"
#include "../../firmware/ragdoll.h"
#include "../units.h"

#if SCALAR == SCALAR_Q16
#define LAB_API lab_api_q16
#elif SCALAR == SCALAR_FLOAT
#define LAB_API lab_api_float
#else
#define LAB_API lab_api_double
#endif

static sim_world world;

static sim_solver solver_of(const lab_spec *sp)
{
    sim_solver s = world_solver(sp->iterations);
    s.solve = (uint8_t)sp->solve;
    s.springs = (uint8_t)sp->springs;
    s.substeps = (uint8_t)(sp->substeps > 1 ? sp->substeps : 1);
    s.still = from_units(sp->still);
    if (sp->still_ragdoll < 0) s.still_ragdoll = s.still;
    else if (sp->still_ragdoll > 0) s.still_ragdoll = from_units(sp->still_ragdoll);
    if (sp->no_hold) s.settle = 0;
    s.sweep = (uint8_t)sp->sweep;
    s.walls = (uint8_t)sp->walls;
    s.wall_mass = (uint8_t)sp->wall_mass;
    s.heavy_above = from_units(sp->heavy_above);
    s.extra = (uint8_t)sp->extra;
    s.residual = from_units(sp->residual);
    s.shock = (uint8_t)sp->shock;
    if (sp->over > 0) s.over = from_units(sp->over);
    if (sp->no_rigid) s.rigid = 0;
    return s;
}

static void setup(const lab_spec *sp, rng_state *rng)
{
    int i;
    scene_build(&world, (scene_id)sp->scene, scene_scale(sp->scale_level));
    if (sp->spring_r > 0)
        for (i = 0; i < world.nlinks; i++)
            if (world.ln[i].restitution < STICK_RESTITUTION) world.ln[i].restitution = from_units(sp->spring_r);
    rng_seed(rng, sp->seed);
}

/* The toy's impulse (scene_impulse); with substeps, velocities are per
 * substep. */
static void impulse(const lab_spec *sp, rng_state *rng)
{
    scalar per_step = SC_INT(sp->substeps > 1 ? sp->substeps : 1);
    scene_impulse(&world, rng, sc_div(sc_mul(IMPULSE_SPEED, world.scale), per_step));
}

static void frame(const lab_spec *sp, const sim_solver *s, rng_state *rng, int f)
{
    int b;
    if (sp->impulse_every > 0 && f % sp->impulse_every == sp->impulse_every / 2) impulse(sp, rng);
    world_solve(&world, s);
    for (b = 0; b < world.nbodies; b++) /* as game_step does */
        if (world.body[b].kind == BODY_RAGDOLL) ragdoll_untwist(&world, b);
}

static double dist(int a, int b)
{
    return hypot(units(world.pt[a].pos.x) - units(world.pt[b].pos.x), units(world.pt[a].pos.y) - units(world.pt[b].pos.y));
}

static void record(lab_trace *t, int f)
{
    double smax = 0, srel = 0, ssq = 0, pmax = 0;
    int i, nsticks = 0;
    if (t->xy)
        for (i = 0; i < world.npoints; i++) {
            t->xy[((size_t)f * (size_t)world.npoints + (size_t)i) * 2] = units(world.pt[i].pos.x);
            t->xy[((size_t)f * (size_t)world.npoints + (size_t)i) * 2 + 1] = units(world.pt[i].pos.y);
        }
    for (i = 0; i < world.nlinks; i++) {
        const sim_link *l = &world.ln[i];
        double rest = units(l->rest), err = fabs(dist(l->a, l->b) - rest);
        if (l->restitution == STICK_RESTITUTION) {
            smax = fmax(smax, err);
            srel = fmax(srel, err / rest);
            ssq += (err / rest) * (err / rest);
            nsticks++;
        } else {
            pmax = fmax(pmax, err / rest);
        }
    }
    if (t->stick_max) t->stick_max[f] = smax;
    if (t->stick_rel) t->stick_rel[f] = srel;
    if (t->stick_rms) t->stick_rms[f] = nsticks ? sqrt(ssq / nsticks) : 0;
    if (t->spring_max) t->spring_max[f] = pmax;
    if (t->solves) t->solves[f] = world.solves;
}

static int run(const lab_spec *sp, lab_trace *t)
{
    sim_solver s = solver_of(sp);
    rng_state rng;
    int f;
    setup(sp, &rng);
    record(t, 0);
    for (f = 1; f <= sp->frames; f++) {
        frame(sp, &s, &rng, f);
        record(t, f);
    }
    return world.npoints;
}

static double bench(const lab_spec *sp)
{
    sim_solver s = solver_of(sp);
    rng_state rng;
    double sum = 0;
    int f, i;
    setup(sp, &rng);
    for (f = 1; f <= sp->frames; f++) frame(sp, &s, &rng, f);
    for (i = 0; i < world.npoints; i++) sum += units(world.pt[i].pos.x) + units(world.pt[i].pos.y);
    return sum;
}

static double kinetic(void)
{
    double e = 0;
    int i;
    for (i = 0; i < world.npoints; i++) {
        double vx = units(world.pt[i].pos.x) - units(world.pt[i].old.x);
        double vy = units(world.pt[i].pos.y) - units(world.pt[i].old.y);
        e += (vx * vx + vy * vy) / 2;
    }
    return e;
}

static void spin(int spokes, double turn_per_frame, int frames, int iterations, int solve, double *energy)
{
    sim_solver s = world_solver(iterations);
    double cx = WORLD_W / 2.0, cy = WORLD_H / 2.0, r = WHEEL_RADIUS;
    int i, f;
    s.solve = (uint8_t)solve;
    s.still = 0;
    s.gravity = 0;
    s.damping = SC_INT(1);
    world_clear(&world, SC_INT(1));
    world_begin_body(&world, BODY_STICKS);
    for (i = 0; i < spokes; i++) {
        double a = TWO_PI * i / spokes;
        world_add_point(&world, v2(from_units(cx + r * cos(a)), from_units(cy + r * sin(a))), BALL_RADIUS);
    }
    world_add_point(&world, v2(from_units(cx), from_units(cy)), BALL_RADIUS);
    for (i = 0; i < spokes; i++) {
        world_add_link(&world, (uint8_t)i, (uint8_t)((i + 1) % spokes), STICK_RESTITUTION);
        world_add_link(&world, (uint8_t)i, (uint8_t)spokes, STICK_RESTITUTION);
    }
    /* Spinning at turn_per_frame radians a frame: old = pos rotated back. */
    for (i = 0; i < spokes; i++) {
        double a = TWO_PI * i / spokes - turn_per_frame;
        world.pt[i].old = v2(from_units(cx + r * cos(a)), from_units(cy + r * sin(a)));
    }
    energy[0] = kinetic();
    for (f = 1; f <= frames; f++) {
        world_solve(&world, &s);
        energy[f] = kinetic();
    }
}

static void creep(int scene, int settle, int frames, double out[4])
{
    lab_spec sp = { 0 };
    sim_solver s;
    rng_state rng;
    /* Zeroed for cppcheck, which cannot tell that the loops filling and
     * reading them share one bound. */
    double x0[POOL_POINTS] = { 0 }, y0[POOL_POINTS] = { 0 };
    int f, i;
    sp.scene = scene;
    sp.iterations = SIM_ITERATIONS;
    sp.solve = SIM_LINK_SOLVE;
    sp.springs = SIM_SPRINGS;
    sp.still = units(SIM_CONVERGED);
    s = solver_of(&sp);
    setup(&sp, &rng);
    for (f = 0; f < settle; f++) world_solve(&world, &s);
    for (i = 0; i < world.npoints; i++) {
        x0[i] = units(world.pt[i].pos.x);
        y0[i] = units(world.pt[i].pos.y);
    }
    out[0] = out[1] = out[2] = out[3] = 0;
    for (f = 0; f < frames; f++) {
        world_solve(&world, &s);
        for (i = 0; i < world.npoints; i++) {
            double dx = units(world.pt[i].pos.x) - x0[i], dy = units(world.pt[i].pos.y) - y0[i];
            out[0] = fmax(out[0], dx);
            out[1] = fmax(out[1], 0.0 - dx); /* 0 - 0 is +0, where -0 prints as -0 */
            out[2] = fmax(out[2], dy);
            out[3] = fmax(out[3], 0.0 - dy);
        }
    }
}

static double free_fall(double y0, int frames)
{
    sim_solver s = world_solver(SIM_ITERATIONS);
    double g = units(SIM_GRAVITY), d = units(SIM_DAMPING), y = y0, v = 0, worst = 0;
    int f;
    world_clear(&world, SC_INT(1));
    world_begin_body(&world, BODY_STICKS);
    world_add_point(&world, v2(SC_INT(WORLD_W / 2), from_units(y0)), BALL_RADIUS);
    for (f = 1; f <= frames; f++) {
        world_solve(&world, &s);
        v = d * v - g; /* the recurrence in exact arithmetic */
        y += v;
        if (y < units(BALL_RADIUS)) break;
        worst = fmax(worst, fabs(units(world.pt[0].pos.y) - y));
    }
    return worst;
}

static double spring_sag(double length, int iterations, int springs, double r, int frames)
{
    sim_solver s = world_solver(iterations);
    scalar x = SC_INT(WORLD_W / 2);
    int f;
    s.springs = (uint8_t)springs;
    s.still = 0; /* soft springs in every pass would look converged */
    world_clear(&world, SC_INT(1));
    world_begin_body(&world, BODY_SPRINGS);
    world_add_point(&world, v2(x, BALL_RADIUS), BALL_RADIUS);
    world_add_point(&world, v2(x, sc_add(BALL_RADIUS, from_units(length))), BALL_RADIUS);
    world_add_link(&world, 0, 1, from_units(r));
    for (f = 0; f < frames; f++) world_solve(&world, &s);
    return (length - dist(0, 1)) / length;
}

/* ---- the toy's limits (make stability) ---------------------------------- */

_Static_assert(POOL_POINTS <= LAB_PROBE_POINTS, "a lab_probe holds every point");

/* from_d saturated to Q16.16's range, as any Q16.16 input is (a cast out
 * of range is undefined); float and double take the value as it is. */
static scalar from_sat(double x)
{
#if SCALAR == SCALAR_Q16
    double r = x * 65536.0;
    if (!(r < 2147483647.0)) return r > 0 ? Q16_MAX : 0; /* NaN: 0 */
    if (r < -2147483648.0) return Q16_MIN;
    return (scalar)llround(r);
#else
    return (scalar)x;
#endif
}

/* A coordinate at the end of the scalar's range: Q16.16 saturated there. */
static int at_end(scalar x)
{
#if SCALAR == SCALAR_Q16
    return x == Q16_MAX || x == Q16_MIN;
#else
    (void)x;
    return 0;
#endif
}

/* The largest stick error: relative, or in units for sticks under 1 unit. */
static double stick_error(void)
{
    double m = 0;
    int i;
    for (i = 0; i < world.nlinks; i++) {
        const sim_link *l = &world.ln[i];
        double rest = units(l->rest), err = fabs(dist(l->a, l->b) - rest);
        if (l->restitution != STICK_RESTITUTION) continue;
        if (!(err == err)) return NAN; /* fmax would drop it */
        m = fmax(m, rest >= 1 ? err / rest : err);
    }
    return m;
}

/* The world as built, run for `frames` frames of solver s; the end
 * positions are reported less (ox, oy). */
static void probe_run(const sim_solver *s, int frames, double ox, double oy, double *err, lab_probe *out)
{
    double x0[POOL_POINTS] = { 0 }, y0[POOL_POINTS] = { 0 };   /* zeroed for cppcheck, as above */
    int f, i, last_bad = -1;
    memset(out, 0, sizeof *out);
    out->npoints = world.npoints;
    out->finite = 1;
    for (i = 0; i < world.npoints; i++) {
        x0[i] = units(world.pt[i].pos.x);
        y0[i] = units(world.pt[i].pos.y);
    }
    for (f = 0; f <= frames; f++) {
        double e;
        if (f > 0) world_solve(&world, s);
        e = stick_error();
        if (err) err[f] = e;
        if (!(e <= 0.01)) last_bad = f;
        for (i = 0; i < world.npoints; i++) {
            double x = units(world.pt[i].pos.x), y = units(world.pt[i].pos.y);
            if (!isfinite(x) || !isfinite(y)) out->finite = 0;
            if (at_end(world.pt[i].pos.x) || at_end(world.pt[i].pos.y)) out->saturated = 1;
            out->moved = fmax(out->moved, hypot(x - x0[i], y - y0[i]));
        }
    }
    out->recovered = last_bad < frames ? last_bad + 1 : -1;
    out->stick_end = stick_error();
    out->inside = 1;
    for (i = 0; i < world.npoints; i++) {
        double x = units(world.pt[i].pos.x), y = units(world.pt[i].pos.y), r = units(world.pt[i].radius);
        out->xy[2 * i] = x - ox;
        out->xy[2 * i + 1] = y - oy;
        if (!(x >= r && x <= WORLD_W - r && y >= r && y <= WORLD_H - r)) out->inside = 0;
    }
}

static void range_probe(int kind, double value, int frames, lab_probe *out)
{
    sim_solver s = world_solver(SIM_ITERATIONS);
    double off = 0;
    int b, i;
    if (kind == LAB_RANGE_COORD) {
        /* A 6-spoke stick wheel spinning at 0.05 radians a frame, no
         * gravity, no damping, its centre moved by value along x and y:
         * nothing but the step's arithmetic at those coordinates. The
         * window is a compile-time constant (config.h), so its walls are
         * moved out by value instead, with a negative ball radius: a ball
         * is kept within [r, W - r] (world/walls.c collide_walls), and none reaches it. */
        double cx = WORLD_W / 2.0 + value, cy = WORLD_H / 2.0 + value, r = WHEEL_RADIUS;
        scalar radius = from_sat(-value);
        off = value;
        s.gravity = 0;
        s.damping = SC_INT(1);
        world_clear(&world, SC_INT(1));
        world_begin_body(&world, BODY_STICKS);
        for (i = 0; i < 6; i++) {
            double a = TWO_PI * i / 6;
            world_add_point(&world, v2(from_sat(cx + r * cos(a)), from_sat(cy + r * sin(a))), radius);
            world.pt[i].old = v2(from_sat(cx + r * cos(a - 0.05)), from_sat(cy + r * sin(a - 0.05)));
        }
        world_add_point(&world, v2(from_sat(cx), from_sat(cy)), radius);
        for (i = 0; i < 6; i++) {
            world_add_link(&world, (uint8_t)i, (uint8_t)((i + 1) % 6), STICK_RESTITUTION);
            world_add_link(&world, (uint8_t)i, 6, STICK_RESTITUTION);
        }
    } else {
        /* Wheel6 (a spring wheel and a stick wheel) as the toy builds it,
         * at scale value; or given a speed or a blow of value units per
         * frame, 30 or 60 degrees above the horizontal, with the walls
         * moved out by 2000 units (60 frames at the speed cap cover 1440):
         * a bounce decided one frame apart in two scalars parts them by
         * tens of units (lab accuracy), which would hide the arithmetic. */
        scene_build(&world, SCENE_wheel6, kind == LAB_RANGE_SCALE ? from_sat(value) : SC_INT(1));
        for (b = 0; b < world.nbodies; b++) {
            if (kind == LAB_RANGE_SPEED)
                world_push_rigid(&world, b, v2(from_sat(value * 0.8660254), from_sat(value * 0.5)), 0);
            if (kind == LAB_RANGE_IMPULSE)
                world_hit(&world, b, 0, v2(from_sat(value * 0.5), from_sat(value * 0.8660254)));
        }
        if (kind != LAB_RANGE_SCALE)
            for (i = 0; i < world.npoints; i++) world.pt[i].radius = SC_INT(-2000);
    }
    probe_run(&s, frames, off, off, NULL, out);
}

static void degenerate(int kind, int frames, double *stick_err, lab_probe *out)
{
    sim_solver s = world_solver(SIM_ITERATIONS);
    scalar r = BALL_RADIUS, w = SC_INT(WORLD_W), h = SC_INT(WORLD_H);
    int b, i;
    if (kind == LAB_DEGEN_COINCIDENT || kind == LAB_DEGEN_FOLDED || kind == LAB_DEGEN_FOLDED_TILTED) {
        /* Wheel6; the hub is each wheel's last point (scene.c). */
        uint32_t a = kind == LAB_DEGEN_FOLDED_TILTED ? Q16_TURN / 12u : 0;
        vec2 u = v2(sc_cos(a), sc_sin(a));
        scene_build(&world, SCENE_wheel6, SC_INT(1));
        for (b = 0; b < world.nbodies; b++) {
            const sim_body *body = &world.body[b];
            vec2 hub = world.pt[body->first_point + body->npoints - 1].pos, centre = world_centre(&world, b);
            for (i = body->first_point; i < body->first_point + body->npoints; i++) {
                sim_point *p = &world.pt[i];
                vec2 q = centre, d = v2_sub(p->pos, hub);
                if (kind != LAB_DEGEN_COINCIDENT) { /* onto the line through the hub along u */
                    scalar t = sc_add(sc_mul(d.x, u.x), sc_mul(d.y, u.y));
                    q = v2_add(hub, v2(sc_mul(t, u.x), sc_mul(t, u.y)));
                }
                p->pos = p->old = q;
            }
        }
    } else if (kind == LAB_DEGEN_ZERO_LENGTH) {
        world_clear(&world, SC_INT(1));
        world_begin_body(&world, BODY_STICKS);
        for (i = 0; i < 3; i++) world_add_point(&world, v2(SC_INT(WORLD_W / 2), SC_INT(WORLD_H / 2)), r);
        world_add_link(&world, 0, 1, STICK_RESTITUTION);
        world_add_link(&world, 1, 2, STICK_RESTITUTION);
        world_push(&world, 0, v2(SC_INT(10), SC_INT(5)));
    } else if (kind == LAB_DEGEN_STRETCHED) {
        /* Chain2: the spring pair across one diagonal, the sticks across the other. */
        scene_build(&world, SCENE_chain2, SC_INT(1));
        world.pt[0].pos = world.pt[0].old = v2(r, sc_sub(h, r));
        world.pt[1].pos = world.pt[1].old = v2(sc_sub(w, r), r);
        world.pt[2].pos = world.pt[2].old = v2(r, r);
        world.pt[3].pos = world.pt[3].old = v2(sc_sub(w, r), sc_sub(h, r));
    } else {
        world_clear(&world, SC_INT(1));
        world_begin_body(&world, BODY_STICKS);
        world_add_point(&world, v2(r, r), r);
        world_add_point(&world, v2(sc_sub(w, r), sc_sub(h, r)), r);
        world_add_link(&world, 0, 1, STICK_RESTITUTION);
    }
    probe_run(&s, frames, 0, 0, stick_err, out);
}

/* ---- the hand runs ---- */

#define HAND_REST 120   /* frames at rest before the grab */
#define HAND_AFTER 400  /* frames after the release */
#define HAND_SETTLED 300

/* Where script puts the pointer in held frame f (from 0), from where the
 * ball was, (x0, y0); the held frames and the frame of the pointer's last
 * stop. */
static void hand_pointer(int script, int f, double x0, double y0, double *x, double *y, int *frames, int *stop)
{
    int whirl = script == LAB_HAND_WHIRL || script == LAB_HAND_WHIRL_HAND || script == LAB_HAND_WHIRL_FOOT ||
                script == LAB_HAND_WHEEL;
    if (script == LAB_HAND_CORNER) {
        double k = f < 20 ? (f + 1) / 20.0 : 1;
        *x = x0 + (50 - x0) * k;
        *y = y0 + (718 - y0) * k;
        *frames = 120;
        *stop = 19;
    } else if (whirl) {
        /* out to the circle's right in 20 frames, three turns of 40, still */
        double a = f < 20 ? 0 : TWO_PI * (f < 140 ? f - 19 : 120) / 40.0, k = f < 20 ? (f + 1) / 20.0 : 1;
        *x = x0 + (512 + 200 * cos(a) - x0) * k;
        *y = y0 + (420 + 200 * sin(a) - y0) * k;
        *frames = 200;
        *stop = 139;
    } else {
        /* across the window in one frame, held, and back */
        *x = f < 80 ? 900 : 120;
        *y = 700;
        *frames = 160;
        *stop = 80;
    }
}

static void hand(const lab_spec *sp, int script, lab_hand *out)
{
    static const int scene[LAB_HAND_SCRIPTS] = { SCENE_ragdoll, SCENE_ragdoll, SCENE_ragdoll, SCENE_ragdoll,
                                                  SCENE_ragdoll, SCENE_ragdoll, SCENE_ragdoll, SCENE_chain4,
                                                  SCENE_wheel6 };
    /* Chain4's stick chain starts at point 4, Wheel6's stick wheel at 7. */
    static const int ball[LAB_HAND_SCRIPTS] = { RD_HEAD, RD_HEAD, RD_LHAND, RD_LFOOT, RD_HEAD, RD_LHAND, RD_LFOOT, 4,
                                                 7 };
    lab_spec spec = *sp;
    lab_trace t = { NULL, NULL, NULL, NULL, NULL, NULL };
    sim_solver s;
    rng_state rng;
    double stick[2], x0, y0, x = 0, y = 0, r;
    int f, frames = 1, stop = 0, end;
    spec.scene = scene[script];
    s = solver_of(&spec);
    setup(&spec, &rng);
    world.hand.kind = (uint8_t)spec.hand_kind;
    world.hand.accel = from_units(spec.hand_accel);
    world.hand.passes = (uint8_t)spec.hand_passes;
    memset(out, 0, sizeof *out);
    out->reach = -1;
    for (f = 0; f < HAND_REST; f++) frame(&spec, &s, &rng, 1);
    x0 = units(world.pt[ball[script]].pos.x);
    y0 = units(world.pt[ball[script]].pos.y);
    r = units(world.pt[ball[script]].radius);
    t.stick_max = &stick[0];
    t.stick_rel = &stick[1];
    for (f = 0; f < frames; f++) {
        double bx, by, tx, ty, d;
        hand_pointer(script, f, x0, y0, &x, &y, &frames, &stop);
        world_grab(&world, ball[script], v2(from_units(x), from_units(y)));
        frame(&spec, &s, &rng, 1);
        record(&t, 0);
        out->held_rel = fmax(out->held_rel, stick[1]);
        out->held_units = fmax(out->held_units, stick[0]);
        out->solves += world.solves;
        out->solves_max = fmax(out->solves_max, world.solves);
        bx = units(world.pt[ball[script]].pos.x);
        by = units(world.pt[ball[script]].pos.y);
        tx = fmin(fmax(x, r), WORLD_W - r);
        ty = fmin(fmax(y, r), WORLD_H - r);
        d = hypot(bx - tx, by - ty);
        if (f < stop || d > 1) out->reach = -1;
        else if (out->reach < 0) out->reach = f - stop;
        out->offset = d;
    }
    out->held_frames = frames;
    out->solves /= frames;
    world_release(&world);
    end = HAND_AFTER;
    for (f = 1; f <= end; f++) {
        frame(&spec, &s, &rng, 1);
        record(&t, 0);
        if (f <= 60) out->held_rel = fmax(out->held_rel, stick[1]);
        if (f <= 60) out->held_units = fmax(out->held_units, stick[0]);
        if (f >= HAND_SETTLED) out->settled_rel = fmax(out->settled_rel, stick[1]);
    }
}

const lab_api LAB_API = { SCALAR_NAME, run, bench, spin, creep, free_fall, spring_sag, range_probe, degenerate, hand };
